//! A `[metrics]` entry: the column, the statistic and its window.

use super::values::{finite, table};
use crate::error::{Error, Result};
use crate::sweep::metrics::{Direction, Metric, Stat};
use toml::{Table, Value};

pub(super) fn direction(t: &Table, key: &str) -> Result<Direction> {
    Ok(match t.get("direction").and_then(|d| d.as_str()) {
        None | Some("either") => Direction::Either,
        Some("rising") => Direction::Rising,
        Some("falling") => Direction::Falling,
        Some(d) => {
            return Err(Error::invalid(format!(
                "{key}.direction: \"{d}\" is not rising, falling or either"
            )))
        }
    })
}

pub(super) fn metric(name: &str, v: &Value) -> Result<Metric> {
    let key = format!("metrics.{name}");
    let t = table(v, &key)?;
    for k in t.keys() {
        if ![
            "of",
            "stat",
            "from",
            "to",
            "level",
            "direction",
            "band",
            "tol",
            "target",
            "when",
        ]
        .contains(&k.as_str())
        {
            return Err(Error::invalid(format!("{key}: unknown key \"{k}\"")));
        }
    }
    let of = t
        .get("of")
        .and_then(|o| o.as_str())
        .ok_or_else(|| Error::invalid(format!("{key}: needs of = \"instance.variable\"")))?;
    let opt = |k: &str| -> Result<Option<f64>> {
        t.get(k)
            .map(|x| finite(x, &format!("{key}.{k}")))
            .transpose()
    };
    let stat = match t.get("stat").and_then(|s| s.as_str()).unwrap_or("") {
        "min" => Stat::Min,
        "max" => Stat::Max,
        "peak" => Stat::Peak,
        "mean" => Stat::Mean,
        "rms" => Stat::Rms,
        "final" => Stat::Final,
        "integral" => Stat::Integral,
        "crossing" => Stat::Crossing {
            level: opt("level")?
                .ok_or_else(|| Error::invalid(format!("{key}: crossing needs a level")))?,
            direction: direction(t, &key)?,
        },
        "at_crossing" => Stat::AtCrossing {
            when: t
                .get("when")
                .and_then(|w| w.as_str())
                .ok_or_else(|| {
                    Error::invalid(format!(
                        "{key}: at_crossing needs when = \"instance.variable\" (the column that crosses)"
                    ))
                })?
                .to_string(),
            level: opt("level")?
                .ok_or_else(|| Error::invalid(format!("{key}: at_crossing needs a level")))?,
            direction: direction(t, &key)?,
        },
        "settling" => {
            let band = opt("band")?.unwrap_or(0.02);
            if band <= 0.0 {
                return Err(Error::invalid(format!("{key}.band: must be > 0")));
            }
            Stat::Settling {
                band,
                tol: opt("tol")?,
                target: opt("target")?,
            }
        }
        s => {
            return Err(Error::invalid(format!(
                "{key}.stat: \"{s}\" is not one of min, max, peak, mean, rms, final, crossing, \
                 at_crossing, settling, integral"
            )))
        }
    };
    let (from, to) = (opt("from")?, opt("to")?);
    if let (Some(a), Some(b)) = (from, to) {
        if a > b {
            return Err(Error::invalid(format!(
                "{key}: the window from {a} to {b} is empty"
            )));
        }
    }
    Ok(Metric {
        name: name.to_string(),
        of: of.to_string(),
        stat,
        from,
        to,
    })
}

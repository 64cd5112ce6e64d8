//! `cosim plot` of a study's summary (`cosim sweep`'s summary.csv, first column `index`):
//! a metric against a factor or two metrics against each other (points, one series per value
//! of `--group`, joined in x order; `--pareto` draws the front of the points that no other
//! point beats in both, smaller being better), or a histogram of one column (`--hist`). Only
//! the cases with status ok are drawn.

use crate::plot::{label, range, COLORS};
use cosim::{Error, Result};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::collections::HashMap;
use std::path::Path;

/// What to draw from a summary.
#[derive(Debug, Default, Clone)]
pub struct SummaryPlot {
    pub x: Option<String>,
    pub y: Vec<String>,
    pub group: Option<String>,
    pub pareto: bool,
    pub hist: Option<String>,
    pub bins: usize,
    pub title: Option<String>,
    pub units: HashMap<String, String>,
}

struct Summary {
    names: Vec<String>,
    cells: Vec<Vec<String>>,
}

impl Summary {
    fn col(&self, name: &str, csv: &Path, flag: &str) -> Result<usize> {
        self.names.iter().position(|n| n == name).ok_or_else(|| {
            Error::invalid(format!(
                "{flag} {name}: no such column in {} (columns: {})",
                csv.display(),
                self.names.join(", ")
            ))
        })
    }
    fn numbers(&self, c: usize) -> Vec<f64> {
        self.cells
            .iter()
            .map(|r| r[c].trim().parse::<f64>().unwrap_or(f64::NAN))
            .collect()
    }
}

/// Is `csv` a study summary (first column `index`)?
pub fn is_summary(csv: &Path) -> bool {
    std::fs::File::open(csv)
        .ok()
        .and_then(|f| csv::Reader::from_reader(f).headers().ok().cloned())
        .is_some_and(|h| h.get(0) == Some("index"))
}

fn read(csv: &Path) -> Result<Summary> {
    let file = std::fs::File::open(csv).map_err(|e| Error::io(csv, e))?;
    let mut r = csv::Reader::from_reader(file);
    let bad = |e: csv::Error| Error::invalid(format!("{}: {e}", csv.display()));
    let names: Vec<String> = r.headers().map_err(bad)?.iter().map(String::from).collect();
    let status = names.iter().position(|n| n == "status");
    let mut cells = Vec::new();
    for rec in r.records() {
        let rec = rec.map_err(bad)?;
        let row: Vec<String> = rec.iter().map(String::from).collect();
        if status.is_none_or(|s| row.get(s).map(String::as_str) == Some("ok")) {
            cells.push(row);
        }
    }
    if cells.is_empty() {
        return Err(Error::invalid(format!(
            "{}: no case with status ok to plot",
            csv.display()
        )));
    }
    Ok(Summary { names, cells })
}

/// The points no other point beats in both coordinates (both minimized), in x order.
pub fn pareto_front(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut p: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect();
    p.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let mut front: Vec<(f64, f64)> = Vec::new();
    for q in p {
        if front.last().is_none_or(|l| q.1 < l.1) {
            front.push(q);
        }
    }
    front
}

type Drawn = std::result::Result<(), String>;

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    s: &Summary,
    spec: &SummaryPlot,
    csv: &Path,
) -> Result<Drawn>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    if let Err(e) = root.fill(&WHITE) {
        return Ok(Err(err(e)));
    }
    let root = match &spec.title {
        Some(t) => match root.titled(t, ("sans-serif", 26)) {
            Ok(r) => r,
            Err(e) => return Ok(Err(err(e))),
        },
        None => root.clone(),
    };
    if let Some(h) = &spec.hist {
        let c = s.col(h, csv, "--hist")?;
        let v: Vec<f64> = s.numbers(c).into_iter().filter(|v| v.is_finite()).collect();
        return Ok(histogram(
            &root,
            &v,
            &label(h, &spec.units),
            spec.bins.max(1),
        ));
    }
    let xname = spec.x.as_deref().ok_or_else(|| {
        Error::invalid("plotting a summary: give --x COLUMN and --y COLUMN, or --hist COLUMN")
    })?;
    let x = s.col(xname, csv, "--x")?;
    if spec.y.is_empty() {
        return Err(Error::invalid(
            "plotting a summary: give the metric(s) on the y axis with --y",
        ));
    }
    let ys: Vec<usize> = spec
        .y
        .iter()
        .map(|y| s.col(y, csv, "--y"))
        .collect::<Result<_>>()?;
    let group = spec
        .group
        .as_deref()
        .map(|g| s.col(g, csv, "--group"))
        .transpose()?;
    let xs = s.numbers(x);
    // the series: per y column and group value
    let mut series: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    for &yc in &ys {
        let yv = s.numbers(yc);
        let mut groups: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
        for (r, row) in s.cells.iter().enumerate() {
            let key = group.map(|g| row[g].clone()).unwrap_or_default();
            let slot = match groups.iter().position(|(k, _)| *k == key) {
                Some(p) => p,
                None => {
                    groups.push((key, Vec::new()));
                    groups.len() - 1
                }
            };
            if xs[r].is_finite() && yv[r].is_finite() {
                groups[slot].1.push((xs[r], yv[r]));
            }
        }
        for (key, mut pts) in groups {
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            let name = match (ys.len() > 1, group.is_some()) {
                (true, true) => format!("{} ({}={key})", s.names[yc], s.names[group.unwrap_or(0)]),
                (false, true) => format!("{}={key}", s.names[group.unwrap_or(0)]),
                _ => label(&s.names[yc], &spec.units),
            };
            series.push((name, pts));
        }
    }
    let (x0, x1) = match range(xs.iter().copied(), xname) {
        Ok(r) => r,
        Err(e) => return Ok(Err(e)),
    };
    let all_y = series.iter().flat_map(|(_, p)| p.iter().map(|q| q.1));
    let (y0, y1) = match range(all_y, &spec.y.join(", ")) {
        Ok(r) => r,
        Err(e) => return Ok(Err(e)),
    };
    let mut chart = match ChartBuilder::on(&root)
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(90)
        .build_cartesian_2d(x0..x1, y0..y1)
    {
        Ok(c) => c,
        Err(e) => return Ok(Err(err(e))),
    };
    let y_desc = if ys.len() == 1 {
        label(&s.names[ys[0]], &spec.units)
    } else {
        String::new()
    };
    let x_desc = label(xname, &spec.units);
    if let Err(e) = chart
        .configure_mesh()
        .x_desc(x_desc.as_str())
        .y_desc(y_desc.as_str())
        .label_style(("sans-serif", 14))
        .draw()
    {
        return Ok(Err(err(e)));
    }
    // a scatter of two metrics has no order: points only; against a factor, joined
    let joined = !spec.pareto;
    for (k, (name, pts)) in series.iter().enumerate() {
        let color = COLORS[k % COLORS.len()];
        if joined && pts.len() > 1 {
            if let Err(e) = chart.draw_series(LineSeries::new(pts.clone(), color.stroke_width(1))) {
                return Ok(Err(err(e)));
            }
        }
        match chart.draw_series(pts.iter().map(|&p| Circle::new(p, 3, color.filled()))) {
            Ok(a) => {
                a.label(name.as_str())
                    .legend(move |(x, y)| Circle::new((x + 10, y), 4, color.filled()));
            }
            Err(e) => return Ok(Err(err(e))),
        }
    }
    if spec.pareto {
        let all: Vec<(f64, f64)> = series.iter().flat_map(|(_, p)| p.iter().copied()).collect();
        let front = pareto_front(&all);
        match chart.draw_series(LineSeries::new(front, BLACK.stroke_width(2))) {
            Ok(a) => {
                a.label("Pareto front (both smaller is better)")
                    .legend(|(x, y)| {
                        PathElement::new([(x, y), (x + 20, y)], BLACK.stroke_width(2))
                    });
            }
            Err(e) => return Ok(Err(err(e))),
        }
    }
    if series.len() > 1 || spec.pareto {
        if let Err(e) = chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .draw()
        {
            return Ok(Err(err(e)));
        }
    }
    Ok(root.present().map_err(err))
}

fn histogram<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    v: &[f64],
    what: &str,
    bins: usize,
) -> Drawn
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    if v.is_empty() {
        return Err(format!("{what}: no finite values"));
    }
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let width = if hi > lo {
        (hi - lo) / bins as f64
    } else {
        1.0
    };
    let mut counts = vec![0usize; bins];
    for x in v {
        let b = (((x - lo) / width) as usize).min(bins - 1);
        counts[b] += 1;
    }
    let top = *counts.iter().max().unwrap_or(&1) as f64 * 1.1;
    let mut chart = ChartBuilder::on(root)
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(lo..lo + width * bins as f64, 0.0..top)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(what)
        .y_desc(format!("cases (of {})", v.len()))
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(err)?;
    chart
        .draw_series(counts.iter().enumerate().map(|(b, &n)| {
            let x0 = lo + b as f64 * width;
            Rectangle::new(
                [(x0, 0.0), (x0 + width, n as f64)],
                COLORS[0].mix(0.7).filled(),
            )
        }))
        .map_err(err)?;
    root.present().map_err(err)
}

/// Draw the summary `csv` into `out` (.png or .svg).
pub fn plot(csv: &Path, out: &Path, spec: &SummaryPlot) -> Result<String> {
    let s = read(csv)?;
    plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular())
        .map_err(|_| Error::invalid("the embedded font could not be loaded"))?;
    let header = if spec.title.is_some() { 40 } else { 0 };
    let size = (900, 600 + header);
    crate::cli::check_output(out, &[csv.to_path_buf()])?;
    let ext = out
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    let drawn = match ext.as_str() {
        "png" => draw(
            BitMapBackend::new(out, size).into_drawing_area(),
            &s,
            spec,
            csv,
        )?,
        "svg" => draw(
            SVGBackend::new(out, size).into_drawing_area(),
            &s,
            spec,
            csv,
        )?,
        _ => {
            return Err(Error::invalid(format!(
                "{}: the plot file must end in .png or .svg",
                out.display()
            )))
        }
    };
    drawn.map_err(|e| Error::invalid(format!("{}: cannot draw the plot: {e}", out.display())))?;
    let what = match &spec.hist {
        Some(h) => format!("a histogram of {h}"),
        None => format!(
            "{} against {}",
            spec.y.join(", "),
            spec.x.as_deref().unwrap_or("")
        ),
    };
    Ok(format!(
        "wrote {}: {what}, {} cases from {}",
        out.display(),
        s.cells.len(),
        csv.display()
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pareto_front_keeps_the_undominated() {
        let pts = [
            (1.0, 5.0),
            (2.0, 3.0),
            (3.0, 4.0),
            (4.0, 1.0),
            (2.5, 3.0),
            (5.0, 0.5),
        ];
        assert_eq!(
            pareto_front(&pts),
            vec![(1.0, 5.0), (2.0, 3.0), (4.0, 1.0), (5.0, 0.5)]
        );
    }
}

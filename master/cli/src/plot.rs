//! `cosim plot`: a result CSV drawn as PNG or SVG: series of columns against time (or another
//! column), in one panel (`--y`) or stacked panels (`--panel`), with legend, grid and axis
//! units where known (`--units-from` an FMU or system). The font is embedded (DejaVu Sans),
//! so plotting needs nothing from the system.

use cosim::observer::select::glob_match;
use cosim::{Error, Result};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::collections::HashMap;
use std::path::Path;

pub(crate) const COLORS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
];
const PANEL_HEIGHT: u32 = 300;
const WIDTH: u32 = 1000;
const MAX_PANELS: usize = 12;

/// What to draw.
#[derive(Debug, Default, Clone)]
pub struct PlotSpec {
    /// The x column [default: time].
    pub x: Option<String>,
    /// Globs drawn together in one panel.
    pub y: Vec<String>,
    /// Globs, one stacked panel each.
    pub panels: Vec<String>,
    pub title: Option<String>,
    /// Column name -> unit.
    pub units: HashMap<String, String>,
}

/// A result table: column names and their values (Strings and blanks become NaN).
pub(crate) struct Table {
    pub(crate) names: Vec<String>,
    pub(crate) columns: Vec<Vec<f64>>,
}

pub(crate) fn read(path: &Path) -> Result<Table> {
    let file = std::fs::File::open(path).map_err(|e| Error::io(path, e))?;
    let mut r = csv::Reader::from_reader(file);
    let names: Vec<String> = r
        .headers()
        .map_err(|e| Error::invalid(format!("{}: {e}", path.display())))?
        .iter()
        .map(str::to_string)
        .collect();
    if names.first().map(String::as_str) != Some("time") {
        return Err(Error::invalid(format!(
            "{}: not a result file (the first column must be \"time\")",
            path.display()
        )));
    }
    let mut columns = vec![Vec::new(); names.len()];
    for (i, rec) in r.records().enumerate() {
        let rec = rec.map_err(|e| Error::invalid(format!("{}:{}: {e}", path.display(), i + 2)))?;
        for (c, cell) in columns.iter_mut().zip(rec.iter()) {
            c.push(cell.trim().parse::<f64>().unwrap_or(f64::NAN));
        }
    }
    if columns[0].len() < 2 {
        return Err(Error::invalid(format!(
            "{}: fewer than two rows",
            path.display()
        )));
    }
    Ok(Table { names, columns })
}

/// The axis range of `what` (the finite values, padded); refused when it overflows (the
/// span of +-1e308 is not a float, and the axis could not be divided).
pub(crate) fn range(
    values: impl Iterator<Item = f64>,
    what: &str,
) -> std::result::Result<(f64, f64), String> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return Ok((-1.0, 1.0));
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.5 * lo.abs().max(1e-3)
    };
    let (a, b) = (lo - pad, hi + pad);
    if !(b - a).is_finite() {
        return Err(format!(
            "the values of {what} span {lo:e} to {hi:e}, wider than an axis can hold"
        ));
    }
    Ok((a, b))
}

/// `name [unit]` when the unit is known.
pub(crate) fn label(name: &str, units: &HashMap<String, String>) -> String {
    match units.get(name) {
        Some(u) if !u.is_empty() && u != "1" => format!("{name} [{u}]"),
        _ => name.to_string(),
    }
}

struct Panel {
    caption: String,
    columns: Vec<usize>,
}

fn select(table: &Table, pattern: &str, flag: &str, csv: &Path) -> Result<Vec<usize>> {
    let cols: Vec<usize> = (1..table.names.len())
        .filter(|&i| glob_match(pattern, &table.names[i]))
        .collect();
    if cols.is_empty() {
        return Err(Error::invalid(format!(
            "{flag} {pattern}: matches no column of {} (columns: {})",
            csv.display(),
            table.names[1..].join(", ")
        )));
    }
    Ok(cols)
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    table: &Table,
    x: usize,
    panels: &[Panel],
    spec: &PlotSpec,
) -> std::result::Result<(), String>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(err)?;
    let root = match &spec.title {
        Some(t) => root.titled(t, ("sans-serif", 26)).map_err(err)?,
        None => root,
    };
    let xs = &table.columns[x];
    let (x0, x1) = range(xs.iter().copied(), &table.names[x])?;
    let (x0, x1) = if x == 0 {
        (xs[0], xs[xs.len() - 1])
    } else {
        (x0, x1)
    };
    let x_desc = if x == 0 {
        "time [s]".to_string()
    } else {
        label(&table.names[x], &spec.units)
    };
    for (panel, area) in panels
        .iter()
        .zip(root.split_evenly((panels.len(), 1)).iter())
    {
        let (y0, y1) = range(
            panel
                .columns
                .iter()
                .flat_map(|&c| table.columns[c].iter().copied()),
            &panel.caption,
        )?;
        // one unit for the whole panel goes on the axis
        let units: Vec<Option<&String>> = panel
            .columns
            .iter()
            .map(|&c| spec.units.get(&table.names[c]))
            .collect();
        let y_desc = match units.first() {
            Some(Some(u)) if units.iter().all(|v| v == &Some(*u)) && u.as_str() != "1" => {
                format!("[{u}]")
            }
            _ => String::new(),
        };
        let mut chart = ChartBuilder::on(area)
            .caption(&panel.caption, ("sans-serif", 18))
            .margin(8)
            .x_label_area_size(36)
            .y_label_area_size(84)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(x_desc.as_str())
            .y_desc(y_desc.as_str())
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(err)?;
        for (k, &c) in panel.columns.iter().enumerate() {
            let color = COLORS[k % COLORS.len()];
            let points = xs
                .iter()
                .zip(&table.columns[c])
                .filter(|(a, b)| a.is_finite() && b.is_finite())
                .map(|(a, b)| (*a, *b));
            chart
                .draw_series(LineSeries::new(points, color.stroke_width(2)))
                .map_err(err)?
                .label(label(&table.names[c], &spec.units))
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 20, y)], color.stroke_width(2))
                });
        }
        if panel.columns.len() > 1 {
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .label_font(("sans-serif", 14))
                .draw()
                .map_err(err)?;
        }
    }
    root.present().map_err(err)?;
    Ok(())
}

/// Draw `csv` into `out` (.png or .svg).
pub fn plot(csv: &Path, out: &Path, spec: &PlotSpec) -> Result<String> {
    let table = read(csv)?;
    let x = match &spec.x {
        None => 0,
        Some(name) => table.names.iter().position(|n| n == name).ok_or_else(|| {
            Error::invalid(format!(
                "--x {name}: no such column in {} (columns: {})",
                csv.display(),
                table.names.join(", ")
            ))
        })?,
    };
    let mut panels = Vec::new();
    if !spec.y.is_empty() {
        let mut cols = Vec::new();
        for p in &spec.y {
            for c in select(&table, p, "--y", csv)? {
                if !cols.contains(&c) {
                    cols.push(c);
                }
            }
        }
        panels.push(Panel {
            caption: spec.y.join(", "),
            columns: cols,
        });
    }
    for p in &spec.panels {
        let columns = select(&table, p, "--panel", csv)?;
        let caption = match columns.as_slice() {
            [one] => label(&table.names[*one], &spec.units),
            _ => p.clone(),
        };
        panels.push(Panel { caption, columns });
    }
    if panels.is_empty() {
        panels = (1..table.names.len())
            .filter(|&i| i != x)
            .map(|i| Panel {
                caption: label(&table.names[i], &spec.units),
                columns: vec![i],
            })
            .collect();
    }
    if panels.is_empty() {
        return Err(Error::invalid(format!(
            "{}: no columns to plot",
            csv.display()
        )));
    }
    if panels.len() > MAX_PANELS {
        return Err(Error::invalid(format!(
            "{} columns would make {} panels (at most {MAX_PANELS}): choose with --y or --panel",
            csv.display(),
            panels.len()
        )));
    }
    // ab_glyph looks fonts up by family name; registering again is harmless
    plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular())
        .map_err(|_| Error::invalid("the embedded font could not be loaded"))?;
    let header = if spec.title.is_some() { 40 } else { 0 };
    let size = (WIDTH, PANEL_HEIGHT * panels.len() as u32 + header);
    let ext = out
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    crate::cli::check_output(out, &[csv.to_path_buf()])?;
    let drawn = match ext.as_str() {
        "png" => draw(
            BitMapBackend::new(out, size).into_drawing_area(),
            &table,
            x,
            &panels,
            spec,
        ),
        "svg" => draw(
            SVGBackend::new(out, size).into_drawing_area(),
            &table,
            x,
            &panels,
            spec,
        ),
        _ => {
            return Err(Error::invalid(format!(
                "{}: the plot file must end in .png or .svg",
                out.display()
            )))
        }
    };
    drawn.map_err(|e| Error::invalid(format!("{}: cannot draw the plot: {e}", out.display())))?;
    Ok(format!(
        "wrote {}: {} panel(s) from {}",
        out.display(),
        panels.len(),
        csv.display()
    ))
}

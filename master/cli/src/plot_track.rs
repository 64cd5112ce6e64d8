//! `cosim plot --track` and `cosim plot --animate`: the top view of a TestRun. The driven
//! path is the Vehicle's `Car.x`/`Car.y` columns; the route and the friction patches come
//! from the system (`--system`): the Track parameters (`track`, `straight_length`, `radius`)
//! and the `patches` of its RoadSurface, else the Track of its Driver, drawn with the same
//! `track` and `road` crates the FMUs use. The animation draws the car as a rectangle at
//! `Car.x`/`Car.y`/`Car.Yaw` with the four tyre forces (`Car.Fx*`, `Car.Fy*`, wheel frame;
//! the front ones turned by the steering angle when a `steer` column is recorded).

use crate::plot::{range, read, Table};
use cosim::ssp::SspPackage;
use cosim::system::System;
use cosim::values::Value;
use cosim::{Error, Result};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use road::surface::{Patch, Side, Surface};
use std::path::{Path, PathBuf};
use track::Route;

/// What to draw besides the path.
#[derive(Debug, Clone)]
pub struct TrackSpec {
    /// The system the CSV came from (the route and the patches).
    pub system: Option<PathBuf>,
    /// The column that colours the path [default: the speed Car.v].
    pub color: Option<String>,
    /// A marker every this many seconds (0: none).
    pub markers: f64,
    pub title: Option<String>,
}

/// The animation's settings.
#[derive(Debug, Clone)]
pub struct AnimateSpec {
    pub track: TrackSpec,
    pub fps: u32,
    /// Length of the GIF, s [default: the simulated time, at most 20 s].
    pub duration: Option<f64>,
    /// Width of the view around the car, m.
    pub view: f64,
}

const WHEELS: [&str; 4] = ["fl", "fr", "rl", "rr"];
const GIF_SIZE: (u32, u32) = (640, 480);
/// The longest default animation, s (a 60 s TestRun plays fast-forward).
const MAX_DEFAULT_DURATION: f64 = 20.0;
const MAX_FRAMES: usize = 3000;

/// The car's geometry (the RoadSurface's lf, lr, track_f, track_r when the system has them;
/// else the BMW 5's).
#[derive(Debug, Clone, Copy)]
struct Geometry {
    lf: f64,
    lr: f64,
    track_f: f64,
    track_r: f64,
}

/// The route and the road read from the system.
struct Scene {
    route: Option<Route>,
    patches: Vec<Patch>,
    geometry: Geometry,
}

/// A parameter's value in the system: the command line's override, the SSD's binding, the
/// FMU's start value.
fn parameter(sys: &System, inst: usize, name: &str) -> Option<Value> {
    let md = sys.md(inst);
    let var = md.variables.iter().position(|v| v.name == name)?;
    let bound = sys
        .overrides
        .iter()
        .rev()
        .chain(sys.start_values.iter().rev())
        .find(|(e, _)| e.inst == inst && e.var == var)
        .map(|(_, v)| v.clone());
    bound.or_else(|| {
        use cosim::fmi::model_description::StartValue as S;
        Some(match md.variables[var].start.clone()? {
            S::Real(x) => Value::Real(x),
            S::Integer(i) => Value::Integer(i),
            S::Boolean(b) => Value::Boolean(b),
            S::String(s) => Value::String(s),
        })
    })
}

fn real(sys: &System, inst: usize, name: &str) -> Option<f64> {
    match parameter(sys, inst, name)? {
        Value::Real(x) => Some(x),
        Value::Integer(i) => Some(i as f64),
        _ => None,
    }
}

fn scene(system: &Path) -> Result<Scene> {
    let pkg = SspPackage::open(system)?;
    let sys = System::from_ssp(&pkg, false)?;
    let has = |i: usize, name: &str| sys.md(i).variables.iter().any(|v| v.name == name);
    let n = sys.instances.len();
    // the road module's track (with the patches), else the Driver's
    let road = (0..n).find(|&i| has(i, "track") && has(i, "patches"));
    let with_track = road.or_else(|| (0..n).find(|&i| has(i, "track") && has(i, "radius")));
    let who = |i: usize| format!("{}: {}", system.display(), sys.instances[i].name);
    let route = match with_track {
        None => None,
        Some(i) => {
            let length = real(&sys, i, "straight_length").unwrap_or(200.0);
            let radius = real(&sys, i, "radius").unwrap_or(50.0);
            let route = match parameter(&sys, i, "track") {
                Some(Value::Integer(1)) => Route::oval(length, radius),
                Some(Value::Integer(2)) => Route::figure8(radius),
                Some(Value::Integer(3)) => Route::straight(length),
                Some(Value::Integer(4)) => Route::circle(radius),
                other => Err(format!("track = {other:?} is not a known test track")),
            };
            Some(route.map_err(|e| Error::invalid(format!("{}: {e}", who(i))))?)
        }
    };
    let mut geometry = Geometry {
        lf: 1.4875,
        lr: 1.4875,
        track_f: 1.605,
        track_r: 1.63,
    };
    let mut patches = Vec::new();
    if let Some(i) = road {
        let text = match parameter(&sys, i, "patches") {
            Some(Value::String(s)) => s,
            _ => String::new(),
        };
        patches = Surface::parse(&text, "", "", 0.0)
            .map_err(|e| Error::invalid(format!("{}: patches: {e}", who(i))))?
            .patches;
        for (field, name) in [
            (&mut geometry.lf, "lf"),
            (&mut geometry.lr, "lr"),
            (&mut geometry.track_f, "track_f"),
            (&mut geometry.track_r, "track_r"),
        ] {
            if let Some(v) = real(&sys, i, name).filter(|v| v.is_finite() && *v > 0.0) {
                *field = v;
            }
        }
    }
    Ok(Scene {
        route,
        patches,
        geometry,
    })
}

/// The column named `name`, or `instance.name`.
fn find(table: &Table, name: &str) -> Option<usize> {
    let suffix = format!(".{name}");
    (1..table.names.len())
        .find(|&i| table.names[i] == name)
        .or_else(|| (1..table.names.len()).find(|&i| table.names[i].ends_with(&suffix)))
}

fn need(table: &Table, name: &str, csv: &Path, why: &str) -> Result<usize> {
    find(table, name).ok_or_else(|| {
        Error::invalid(format!(
            "{}: no column {name} (or instance.{name}), needed {why}; record it (e.g. --record 'car.Car.*')",
            csv.display()
        ))
    })
}

/// A perceptually ordered colour map (viridis' end points and three inner stops).
fn colormap(f: f64) -> RGBColor {
    const STOPS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let f = if f.is_finite() {
        f.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = f * (STOPS.len() - 1) as f64;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let w = x - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let mix = |p: f64, q: f64| (p + w * (q - p)).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

fn patch_color(mu: f64) -> RGBAColor {
    // ice blue .. wet teal .. dry grey
    if mu < 0.2 {
        RGBColor(120, 180, 255).mix(0.55)
    } else if mu < 0.6 {
        RGBColor(200, 200, 255).mix(0.6)
    } else if mu < 0.95 {
        RGBColor(60, 160, 170).mix(0.5)
    } else {
        RGBColor(180, 180, 180).mix(0.5)
    }
}

fn patch_name(mu: f64) -> String {
    // the RoadSurface's named surfaces
    let named = [(0.1, "ice"), (0.3, "snow"), (0.82, "wet"), (1.0, "dry")];
    named
        .iter()
        .find(|(m, _)| *m == mu)
        .map_or_else(|| format!("mu={mu}"), |(_, n)| n.to_string())
}

/// Half the road width drawn, m.
const HALF_ROAD: f64 = 3.5;

/// Points of the route from s0 to s1, shifted sideways by `offset` (positive: left).
fn route_points(route: &Route, s0: f64, s1: f64, offset: f64) -> Vec<(f64, f64)> {
    let n = (((s1 - s0) / 0.5).ceil() as usize).clamp(2, 4000);
    (0..=n)
        .map(|k| {
            let p = route.point(s0 + (s1 - s0) * k as f64 / n as f64);
            (
                p.x - offset * p.heading.sin(),
                p.y + offset * p.heading.cos(),
            )
        })
        .collect()
}

/// The strip of the road between the lateral offsets `lo` and `hi` (m, positive: left) from
/// route distance s0 to s1, as quads of at most 2 m (no polygon crosses itself, as one for a
/// whole figure eight would).
fn band(route: &Route, s0: f64, s1: f64, lo: f64, hi: f64) -> Vec<Vec<(f64, f64)>> {
    let a = route_points(route, s0, s1, lo);
    let b = route_points(route, s0, s1, hi);
    let step = ((s1 - s0) / (a.len() - 1) as f64).max(1e-9);
    let per = ((2.0 / step).floor() as usize).max(1);
    let mut quads = Vec::new();
    let mut i = 0;
    while i + 1 < a.len() {
        let j = (i + per).min(a.len() - 1);
        let mut q: Vec<(f64, f64)> = a[i..=j].to_vec();
        q.extend(b[i..=j].iter().rev());
        quads.push(q);
        i = j;
    }
    quads
}

/// The road, the patches and the centre line into `chart`.
fn draw_road<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    scene: &Scene,
    legend: bool,
) -> std::result::Result<(), String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let Some(route) = &scene.route else {
        return Ok(());
    };
    let length = route.length();
    let grey = RGBColor(225, 225, 225);
    chart
        .draw_series(
            band(route, 0.0, length, -HALF_ROAD, HALF_ROAD)
                .into_iter()
                .map(|q| Polygon::new(q, grey.filled())),
        )
        .map_err(e)?;
    let mut named: Vec<String> = Vec::new();
    for p in &scene.patches {
        let (s0, s1) = (p.s0.max(0.0), p.s1.min(length));
        if s1 <= s0 {
            continue;
        }
        let (lo, hi) = match p.side {
            Side::Both => (-HALF_ROAD, HALF_ROAD),
            Side::Left => (0.0, HALF_ROAD),
            Side::Right => (-HALF_ROAD, 0.0),
        };
        let color = patch_color(p.mu);
        let series = chart
            .draw_series(
                band(route, s0, s1, lo, hi)
                    .into_iter()
                    .map(|q| Polygon::new(q, color.filled())),
            )
            .map_err(e)?;
        let side = match p.side {
            Side::Both => "",
            Side::Left => " left",
            Side::Right => " right",
        };
        let name = format!("{}{side} {s0}..{s1} m", patch_name(p.mu));
        if legend && !named.contains(&name) {
            series.label(name.clone()).legend(move |(x, y)| {
                Rectangle::new([(x, y - 5), (x + 18, y + 5)], color.filled())
            });
            named.push(name);
        }
    }
    let centre = chart
        .draw_series(DashedLineSeries::new(
            route_points(route, 0.0, length, 0.0),
            6,
            4,
            RGBColor(120, 120, 120).stroke_width(1),
        ))
        .map_err(e)?;
    if legend {
        centre
            .label(format!(
                "route ({length:.0} m), road {:.0} m wide",
                2.0 * HALF_ROAD
            ))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], RGBColor(120, 120, 120)));
    }
    Ok(())
}

/// Axis ranges with equal scale in x and y for an area of `w` x `h` pixels.
fn equal_ranges(xs: (f64, f64), ys: (f64, f64), w: f64, h: f64) -> ((f64, f64), (f64, f64)) {
    let (cx, cy) = (0.5 * (xs.0 + xs.1), 0.5 * (ys.0 + ys.1));
    let scale = ((xs.1 - xs.0) / w).max((ys.1 - ys.0) / h);
    let (hx, hy) = (0.5 * scale * w, 0.5 * scale * h);
    ((cx - hx, cx + hx), (cy - hy, cy + hy))
}

struct Path2 {
    t: Vec<f64>,
    x: Vec<f64>,
    y: Vec<f64>,
    c: Vec<f64>,
    c_name: String,
}

fn path(table: &Table, csv: &Path, spec: &TrackSpec) -> Result<Path2> {
    let x = need(table, "Car.x", csv, "for the driven path")?;
    let y = need(table, "Car.y", csv, "for the driven path")?;
    let c = match &spec.color {
        Some(name) => table.names.iter().position(|n| n == name).ok_or_else(|| {
            Error::invalid(format!(
                "--color {name}: no such column in {} (columns: {})",
                csv.display(),
                table.names.join(", ")
            ))
        })?,
        None => need(
            table,
            "Car.v",
            csv,
            "to colour the path (or choose --color)",
        )?,
    };
    Ok(Path2 {
        t: table.columns[0].clone(),
        x: table.columns[x].clone(),
        y: table.columns[y].clone(),
        c: table.columns[c].clone(),
        c_name: table.names[c].clone(),
    })
}

fn bounds(p: &Path2, scene: &Scene) -> ((f64, f64), (f64, f64)) {
    let mut xs: Vec<f64> = p.x.clone();
    let mut ys: Vec<f64> = p.y.clone();
    if let Some(route) = &scene.route {
        for (x, y) in route_points(route, 0.0, route.length(), 0.0) {
            xs.push(x);
            ys.push(y);
        }
    }
    let pad = |(a, b): (f64, f64)| (a - HALF_ROAD, b + HALF_ROAD);
    (
        pad(range(xs.into_iter(), "Car.x").unwrap_or((-1.0, 1.0))),
        pad(range(ys.into_iter(), "Car.y").unwrap_or((-1.0, 1.0))),
    )
}

fn draw_track<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    p: &Path2,
    scene: &Scene,
    spec: &TrackSpec,
) -> std::result::Result<(), String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let (w, h) = root.dim_in_pixel();
    let (xs, ys) = bounds(p, scene);
    let margins = (70.0, 60.0 + if spec.title.is_some() { 30.0 } else { 0.0 });
    let (xr, yr) = equal_ranges(xs, ys, w as f64 - margins.0, h as f64 - margins.1);
    let mut builder = ChartBuilder::on(&root);
    builder
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(50);
    if let Some(t) = &spec.title {
        builder.caption(t, ("sans-serif", 20));
    }
    let mut chart = builder
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc("x [m]")
        .y_desc("y [m]")
        .light_line_style(RGBColor(240, 240, 240))
        .label_style(("sans-serif", 13))
        .draw()
        .map_err(e)?;
    draw_road(&mut chart, scene, true)?;
    let (lo, hi) =
        p.c.iter()
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(*v), b.max(*v))
            });
    let frac = |v: f64| if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
    let segments = (1..p.t.len()).filter(|&i| {
        [p.x[i - 1], p.y[i - 1], p.x[i], p.y[i]]
            .iter()
            .all(|v| v.is_finite())
    });
    chart
        .draw_series(segments.map(|i| {
            PathElement::new(
                vec![(p.x[i - 1], p.y[i - 1]), (p.x[i], p.y[i])],
                colormap(frac(0.5 * (p.c[i - 1] + p.c[i]))).stroke_width(3),
            )
        }))
        .map_err(e)?
        .label(format!(
            "path, colour: {} {:.3} (violet) .. {:.3} (yellow)",
            p.c_name,
            lo + 0.0,
            hi + 0.0
        ))
        .legend(|(x, y)| {
            PathElement::new(vec![(x, y), (x + 18, y)], colormap(0.5).stroke_width(3))
        });
    if spec.markers > 0.0 {
        let t0 = p.t[0];
        let mut next = t0;
        let mut marks = Vec::new();
        for i in 0..p.t.len() {
            if p.t[i] >= next - 1e-9 && p.x[i].is_finite() && p.y[i].is_finite() {
                marks.push((p.x[i], p.y[i], p.t[i]));
                next +=
                    spec.markers * ((p.t[i] - next) / spec.markers).floor().max(0.0) + spec.markers;
            }
        }
        chart
            .draw_series(marks.iter().map(|&(x, y, t)| {
                EmptyElement::at((x, y))
                    + Circle::new((0, 0), 4, BLACK.filled())
                    + Text::new(format!("{t:.0} s"), (5, -14), ("sans-serif", 12))
            }))
            .map_err(e)?
            .label(format!("every {} s", spec.markers))
            .legend(|(x, y)| Circle::new((x + 9, y), 4, BLACK.filled()));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 13))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(e)?;
    root.present().map_err(e)?;
    Ok(())
}

fn register_font() -> Result<()> {
    plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular())
        .map_err(|_| Error::invalid("the embedded font could not be loaded"))
}

fn load(csv: &Path, spec: &TrackSpec) -> Result<(Table, Path2, Scene)> {
    let table = read(csv)?;
    let p = path(&table, csv, spec)?;
    let scene = match &spec.system {
        Some(s) => scene(s)?,
        None => Scene {
            route: None,
            patches: Vec::new(),
            geometry: Geometry {
                lf: 1.4875,
                lr: 1.4875,
                track_f: 1.605,
                track_r: 1.63,
            },
        },
    };
    Ok((table, p, scene))
}

fn inputs(csv: &Path, spec: &TrackSpec) -> Vec<PathBuf> {
    std::iter::once(csv.to_path_buf())
        .chain(spec.system.clone())
        .collect()
}

/// `cosim plot --track`: the top view as PNG or SVG.
pub fn plot_track(csv: &Path, out: &Path, spec: &TrackSpec) -> Result<String> {
    if !(spec.markers.is_finite() && spec.markers >= 0.0) {
        return Err(Error::invalid(format!(
            "--markers {}: must be a finite number of seconds >= 0 (0: none)",
            spec.markers
        )));
    }
    let ext = out
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    if ext != "png" && ext != "svg" {
        return Err(Error::invalid(format!(
            "{}: the top view must end in .png or .svg",
            out.display()
        )));
    }
    let (_, p, scene) = load(csv, spec)?;
    register_font()?;
    crate::cli::check_output(out, &inputs(csv, spec))?;
    // the picture's aspect follows the track's (within 1:2 .. 2:1)
    let (xs, ys) = bounds(&p, &scene);
    let aspect = ((ys.1 - ys.0) / (xs.1 - xs.0)).clamp(0.5, 1.0);
    let size = (1000, (1000.0 * aspect).round() as u32 + 60);
    let drawn = if ext == "png" {
        draw_track(
            BitMapBackend::new(out, size).into_drawing_area(),
            &p,
            &scene,
            spec,
        )
    } else {
        draw_track(
            SVGBackend::new(out, size).into_drawing_area(),
            &p,
            &scene,
            spec,
        )
    };
    drawn
        .map_err(|e| Error::invalid(format!("{}: cannot draw the top view: {e}", out.display())))?;
    Ok(format!(
        "wrote {}: top view of {} ({}){}",
        out.display(),
        csv.display(),
        if scene.route.is_some() {
            format!("route, {} patch(es)", scene.patches.len())
        } else {
            "no route: give --system".to_string()
        },
        ""
    ))
}

/// The row at or just before `t` (rows are in time order).
fn row_at(t: &[f64], at: f64) -> usize {
    t.partition_point(|v| *v <= at).saturating_sub(1)
}

/// `cosim plot --animate`: the car moving along the track, as a GIF.
pub fn animate(csv: &Path, out: &Path, spec: &AnimateSpec) -> Result<String> {
    let ext = out
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    if ext != "gif" {
        return Err(Error::invalid(format!(
            "--animate {}: the animation must end in .gif",
            out.display()
        )));
    }
    if !(spec.view.is_finite() && spec.view > 0.0) {
        return Err(Error::invalid(format!(
            "--view {}: must be a finite width > 0 (m)",
            spec.view
        )));
    }
    let (table, p, scene) = load(csv, &spec.track)?;
    let yaw = need(&table, "Car.Yaw", csv, "for the car's heading")?;
    let mut forces = Vec::new();
    for w in WHEELS {
        let fx = need(&table, &format!("Car.Fx{w}"), csv, "for the tyre forces")?;
        let fy = need(&table, &format!("Car.Fy{w}"), csv, "for the tyre forces")?;
        forces.push((fx, fy));
    }
    let steer = find(&table, "steer");
    let span = p.t[p.t.len() - 1] - p.t[0];
    let duration = spec.duration.unwrap_or(span.min(MAX_DEFAULT_DURATION));
    if !(duration.is_finite() && duration > 0.0) {
        return Err(Error::invalid(format!(
            "--duration {duration}: must be a finite number of seconds > 0"
        )));
    }
    let frames = (duration * spec.fps as f64).round() as usize;
    if frames == 0 || frames > MAX_FRAMES {
        return Err(Error::invalid(format!(
            "--duration {duration} at --fps {} makes {frames} frames (1 to {MAX_FRAMES})",
            spec.fps
        )));
    }
    register_font()?;
    crate::cli::check_output(out, &inputs(csv, &spec.track))?;
    // the arrows: the largest tyre force of the run is a quarter of the view long
    let fmax = forces
        .iter()
        .flat_map(|&(fx, fy)| {
            table.columns[fx]
                .iter()
                .zip(&table.columns[fy])
                .map(|(a, b)| a.hypot(*b))
        })
        .filter(|f| f.is_finite())
        .fold(1.0, f64::max);
    let per_newton = 0.25 * spec.view / fmax;
    let delay_ms = (1000.0 / spec.fps as f64).round() as u32;
    let root = BitMapBackend::gif(out, GIF_SIZE, delay_ms)
        .map_err(|e| Error::invalid(format!("{}: {e}", out.display())))?
        .into_drawing_area();
    let draw = || -> std::result::Result<(), String> {
        let e = |e: DrawingAreaErrorKind<_>| e.to_string();
        for k in 0..frames {
            let at = p.t[0] + span * k as f64 / (frames.max(2) - 1) as f64;
            let i = row_at(&p.t, at);
            let (cx, cy, psi) = (p.x[i], p.y[i], table.columns[yaw][i]);
            root.fill(&WHITE).map_err(e)?;
            let (w, h) = (GIF_SIZE.0 as f64 - 60.0, GIF_SIZE.1 as f64 - 70.0);
            let half = 0.5 * spec.view;
            let (xr, yr) = equal_ranges(
                (cx - half, cx + half),
                (cy - half * h / w, cy + half * h / w),
                w,
                h,
            );
            let mut chart = ChartBuilder::on(&root)
                .margin(8)
                .caption(
                    format!(
                        "{}t = {:.2} s, {} = {:.2}",
                        spec.track
                            .title
                            .as_ref()
                            .map(|t| format!("{t}: "))
                            .unwrap_or_default(),
                        p.t[i],
                        p.c_name,
                        p.c[i]
                    ),
                    ("sans-serif", 16),
                )
                .x_label_area_size(25)
                .y_label_area_size(35)
                .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
                .map_err(e)?;
            chart
                .configure_mesh()
                .light_line_style(RGBColor(240, 240, 240))
                .label_style(("sans-serif", 11))
                .draw()
                .map_err(e)?;
            draw_road(&mut chart, &scene, false)?;
            // the path so far
            chart
                .draw_series(LineSeries::new(
                    (0..=i)
                        .filter(|&j| p.x[j].is_finite() && p.y[j].is_finite())
                        .map(|j| (p.x[j], p.y[j])),
                    RGBColor(31, 119, 180).stroke_width(2),
                ))
                .map_err(e)?;
            let g = scene.geometry;
            let (c, s) = (psi.cos(), psi.sin());
            let world = |(lx, ly): (f64, f64)| (cx + c * lx - s * ly, cy + s * lx + c * ly);
            let half_width = 0.5 * g.track_f.max(g.track_r) + 0.15;
            let body: Vec<(f64, f64)> = [
                (g.lf + 0.9, half_width),
                (-g.lr - 1.0, half_width),
                (-g.lr - 1.0, -half_width),
                (g.lf + 0.9, -half_width),
            ]
            .into_iter()
            .map(world)
            .collect();
            chart
                .draw_series(std::iter::once(Polygon::new(
                    body.clone(),
                    RGBColor(214, 39, 40).mix(0.35).filled(),
                )))
                .map_err(e)?;
            let mut outline = body.clone();
            outline.push(body[0]);
            chart
                .draw_series(LineSeries::new(
                    outline,
                    RGBColor(214, 39, 40).stroke_width(2),
                ))
                .map_err(e)?;
            let delta = steer.map_or(0.0, |sc| table.columns[sc][i]);
            let wheels = [
                (g.lf, 0.5 * g.track_f, delta),
                (g.lf, -0.5 * g.track_f, delta),
                (-g.lr, 0.5 * g.track_r, 0.0),
                (-g.lr, -0.5 * g.track_r, 0.0),
            ];
            for (&(fx, fy), &(lx, ly, d)) in forces.iter().zip(&wheels) {
                let (fx, fy) = (table.columns[fx][i], table.columns[fy][i]);
                if !(fx.is_finite() && fy.is_finite()) {
                    continue;
                }
                let a = psi + d;
                let from = world((lx, ly));
                let to = (
                    from.0 + per_newton * (fx * a.cos() - fy * a.sin()),
                    from.1 + per_newton * (fx * a.sin() + fy * a.cos()),
                );
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        vec![from, to],
                        BLACK.stroke_width(2),
                    )))
                    .map_err(e)?;
                chart
                    .draw_series(std::iter::once(Circle::new(to, 3, BLACK.filled())))
                    .map_err(e)?;
            }
            root.present().map_err(e)?;
        }
        Ok(())
    };
    draw().map_err(|e| {
        Error::invalid(format!("{}: cannot draw the animation: {e}", out.display()))
    })?;
    Ok(format!(
        "wrote {}: {frames} frames of {}x{} at {} fps ({:.2} s) from {}",
        out.display(),
        GIF_SIZE.0,
        GIF_SIZE.1,
        spec.fps,
        frames as f64 / spec.fps as f64,
        csv.display()
    ))
}

//! The scenario figure, as SVG and PNG (plotters): row 1 the outputs (adaptive,
//! baseline, reference r), row 2 the tracking errors e = y − y_m, row 3 the rotor
//! thrusts of both runs and the adaptive run's estimates k_f and diag K_r.
//! Text needs a TrueType font (plotters' ab_glyph backend has none built in): the
//! first of a few system paths is registered; without one the figure is drawn
//! without any text (no captions, no tick labels) rather than not at all.

use plotters::coord::Shift;
use plotters::prelude::*;
use rotorproof_sim::{OUTPUT_NAMES, Run};
use std::path::Path;
use std::sync::OnceLock;

const FONTS: [&str; 3] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
];

/// Registers a system font once; whether text can be drawn.
fn fonts() -> bool {
    static OK: OnceLock<bool> = OnceLock::new();
    *OK.get_or_init(|| {
        FONTS.iter().any(|p| match std::fs::read(p) {
            Ok(bytes) => plotters::style::register_font(
                "sans-serif",
                FontStyle::Normal,
                Box::leak(bytes.into_boxed_slice()),
            )
            .is_ok(),
            Err(_) => false,
        })
    })
}

const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

/// One curve: name, color, points.
struct Curve {
    name: String,
    color: RGBColor,
    points: Vec<(f64, f64)>,
}

fn curve(
    run: &Run,
    name: String,
    color: RGBColor,
    f: impl Fn(&rotorproof_sim::Sample) -> f64,
) -> Curve {
    Curve {
        name,
        color,
        points: run
            .samples
            .iter()
            .map(|s| (s.t, f(s)))
            .filter(|p| p.1.is_finite())
            .collect(),
    }
}

fn range(curves: &[Curve]) -> (f64, f64, f64, f64) {
    let pts = curves.iter().flat_map(|c| c.points.iter());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (x, y) in pts {
        (x0, x1, y0, y1) = (x0.min(*x), x1.max(*x), y0.min(*y), y1.max(*y));
    }
    if x0 > x1 {
        return (0.0, 1.0, -1.0, 1.0);
    }
    // A flat signal still gets a visible band.
    let pad = ((y1 - y0) * 0.05)
        .max(1e-3 * y0.abs().max(y1.abs()))
        .max(1e-6);
    (x0, x1.max(x0 + 1e-9), y0 - pad, y1 + pad)
}

fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    curves: &[Curve],
    text: bool,
) -> Result<(), String> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let (x0, x1, y0, y1) = range(curves);
    let mut b = ChartBuilder::on(area);
    b.margin(6)
        .x_label_area_size(if text { 22 } else { 0 })
        .y_label_area_size(if text { 48 } else { 0 });
    if text {
        b.caption(title, ("sans-serif", 14));
    }
    let mut chart = b.build_cartesian_2d(x0..x1, y0..y1).map_err(err)?;
    let mut mesh = chart.configure_mesh();
    // No minor grid: it doubles the PNG size and adds nothing to the curves.
    mesh.x_labels(5)
        .y_labels(5)
        .label_style(("sans-serif", 11))
        .light_line_style(WHITE);
    if !text {
        mesh.disable_x_axis().disable_y_axis();
    }
    mesh.draw().map_err(err)?;
    for c in curves {
        let s = chart
            .draw_series(LineSeries::new(
                c.points.iter().copied(),
                c.color.stroke_width(1),
            ))
            .map_err(err)?;
        if text {
            let color = c.color;
            s.label(c.name.clone())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 14, y)], color));
        }
    }
    if text && curves.len() > 1 {
        chart
            .configure_series_labels()
            .label_font(("sans-serif", 10))
            .background_style(WHITE.mix(0.7))
            .border_style(BLACK.mix(0.3))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(err)?;
    }
    Ok(())
}

/// Estimate indices grouped by the name before '[' (k_f, K_r, lambda, chi), in order.
fn estimate_groups(names: &[String]) -> Vec<(String, Vec<usize>)> {
    let mut groups: Vec<(String, Vec<usize>)> = Vec::new();
    for (k, n) in names.iter().enumerate() {
        let g = n.split('[').next().unwrap_or(n).to_string();
        match groups.iter_mut().find(|(name, _)| *name == g) {
            Some((_, ks)) => ks.push(k),
            None => groups.push((g, vec![k])),
        }
    }
    groups
}

fn draw_on<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    title: &str,
    rotors: usize,
    a: &Run,
    b: &Run,
) -> Result<(), String> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let text = fonts();
    root.fill(&WHITE).map_err(err)?;
    let root = if text {
        root.titled(title, ("sans-serif", 18)).map_err(err)?
    } else {
        root
    };
    let areas = root.split_evenly((3, 4));
    let (blue, red, black) = (PALETTE[0], PALETTE[1], RGBColor(0, 0, 0));
    for (i, name) in OUTPUT_NAMES.iter().enumerate() {
        let outputs = [
            curve(a, "r".into(), black, |s| s.r[i]),
            curve(b, "baseline".into(), red, |s| s.y[i]),
            curve(a, "adaptive".into(), blue, |s| s.y[i]),
        ];
        panel(
            &areas[i],
            &format!("{name} (m or rad) vs t (s)"),
            &outputs,
            text,
        )?;
        let errors = [
            curve(b, "baseline".into(), red, |s| s.y[i] - s.y_m[i]),
            curve(a, "adaptive".into(), blue, |s| s.y[i] - s.y_m[i]),
        ];
        panel(
            &areas[4 + i],
            &format!("e = y - y_m, {name}"),
            &errors,
            text,
        )?;
    }
    let thrusts = |run: &Run| {
        (0..rotors)
            .map(|j| curve(run, format!("u{}", j + 1), PALETTE[j % 8], |s| s.u[j]))
            .collect::<Vec<_>>()
    };
    panel(&areas[8], "rotor thrusts (N), adaptive", &thrusts(a), text)?;
    panel(&areas[9], "rotor thrusts (N), baseline", &thrusts(b), text)?;
    for (area, (group, ks)) in areas[10..].iter().zip(estimate_groups(&a.estimate_names)) {
        let curves: Vec<Curve> = ks
            .iter()
            .enumerate()
            .map(|(i, &k)| {
                curve(a, a.estimate_names[k].clone(), PALETTE[i % 8], |s| {
                    s.estimates[k]
                })
            })
            .collect();
        panel(
            area,
            &format!("estimates {group} (adaptive)"),
            &curves,
            text,
        )?;
    }
    root.present().map_err(err)
}

/// Writes `plot.svg` and `plot.png` into `dir`.
pub fn draw(dir: &Path, title: &str, rotors: usize, a: &Run, b: &Run) -> Result<(), String> {
    let size = (1400, 840);
    let svg = dir.join("plot.svg");
    draw_on(
        SVGBackend::new(&svg, size).into_drawing_area(),
        title,
        rotors,
        a,
        b,
    )
    .map_err(|e| format!("{}: {e}", svg.display()))?;
    let png = dir.join("plot.png");
    draw_on(
        BitMapBackend::new(&png, size).into_drawing_area(),
        title,
        rotors,
        a,
        b,
    )
    .map_err(|e| format!("{}: {e}", png.display()))
}

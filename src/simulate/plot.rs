//! The scenario figure, as SVG and PNG (plotters): row 1 the outputs (adaptive,
//! baseline, reference r), row 2 the tracking errors e = y − y_m, row 3 the rotor
//! thrusts of both runs and the adaptive run's estimates k_f and diag K_r. Every
//! panel names its unit and its time axis; legends sit in a column beside the
//! plot, never on the curves; tick labels carry the decimals their axis needs.
//! Text needs a TrueType font (plotters' ab_glyph backend has none built in): the
//! first of a few system paths is registered; without one the figure is drawn
//! without any text (no captions, no tick labels) rather than not at all.

use plotters::coord::Shift;
use plotters::prelude::*;
use rotorproof_engine::{OUTPUT_NAMES, Run, Sample};
use std::path::Path;
use std::sync::OnceLock;

const FONTS: [&str; 3] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
];

/// Registers a system font once; whether text can be drawn.
pub(crate) fn fonts() -> bool {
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

/// The unit of each output of [`OUTPUT_NAMES`]: positions in metres, the yaw in radians.
const OUTPUT_UNITS: [&str; 4] = ["m", "m", "m", "rad"];

pub(crate) const PALETTE: [RGBColor; 8] = [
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

fn curve(run: &Run, name: String, color: RGBColor, f: impl Fn(&Sample) -> f64) -> Curve {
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

/// Tick text with as many decimals as the axis span needs (trailing zeros
/// dropped), and never "-0": a tick at zero reads "0" whatever its rounding sign.
pub(crate) fn tick(v: f64, span: f64) -> String {
    let step = span / 5.0;
    let decimals = if step > 0.0 && step.is_finite() {
        (-step.log10().floor()).max(0.0) as usize + 2
    } else {
        2
    };
    let s = format!("{v:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        &s
    };
    if s == "-0" { "0".into() } else { s.to_string() }
}

/// Width of the legend column right of a panel's plot, in pixels.
const LEGEND_WIDTH: u32 = 72;
/// Height of one legend row, in pixels.
const LEGEND_ROW: i32 = 13;

/// The legend in its own column beside the plot, so it never covers a curve; when
/// the column is too short the last row says how many entries are left out.
fn legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    curves: &[Curve],
) -> Result<(), String> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let (_, height) = area.dim_in_pixel();
    let fits = ((height as i32 - 2 * LEGEND_ROW) / LEGEND_ROW).max(1) as usize;
    let shown = if curves.len() > fits {
        fits - 1
    } else {
        curves.len()
    };
    let font = ("sans-serif", 10).into_font();
    for (k, c) in curves.iter().take(shown).enumerate() {
        let y = LEGEND_ROW + k as i32 * LEGEND_ROW;
        area.draw(&PathElement::new(
            vec![(4, y), (18, y)],
            c.color.stroke_width(2),
        ))
        .map_err(err)?;
        area.draw(&Text::new(c.name.clone(), (22, y - 5), font.clone()))
            .map_err(err)?;
    }
    if shown < curves.len() {
        let y = LEGEND_ROW + shown as i32 * LEGEND_ROW;
        let more = format!("+{} more", curves.len() - shown);
        area.draw(&Text::new(more, (22, y - 5), font))
            .map_err(err)?;
    }
    Ok(())
}

fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    curves: &[Curve],
    text: bool,
) -> Result<(), String> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let (x0, x1, y0, y1) = range(curves);
    let area = if text {
        area.titled(title, ("sans-serif", 14)).map_err(err)?
    } else {
        area.clone()
    };
    let plot = if text && curves.len() > 1 {
        let (width, _) = area.dim_in_pixel();
        let (plot, side) = area.split_horizontally(width.saturating_sub(LEGEND_WIDTH));
        legend(&side, curves)?;
        plot
    } else {
        area
    };
    let mut b = ChartBuilder::on(&plot);
    b.margin(6)
        .x_label_area_size(if text { 34 } else { 0 })
        .y_label_area_size(if text { 52 } else { 0 });
    let mut chart = b.build_cartesian_2d(x0..x1, y0..y1).map_err(err)?;
    let (x_tick, y_tick) = (|v: &f64| tick(*v, x1 - x0), |v: &f64| tick(*v, y1 - y0));
    let mut mesh = chart.configure_mesh();
    // No minor grid: it doubles the PNG size and adds nothing to the curves.
    mesh.x_labels(5)
        .y_labels(5)
        .x_label_formatter(&x_tick)
        .y_label_formatter(&y_tick)
        .x_desc("t (s)")
        .label_style(("sans-serif", 11))
        .axis_desc_style(("sans-serif", 11))
        .light_line_style(WHITE);
    if !text {
        mesh.disable_x_axis().disable_y_axis();
    }
    mesh.draw().map_err(err)?;
    for c in curves {
        chart
            .draw_series(LineSeries::new(
                c.points.iter().copied(),
                c.color.stroke_width(1),
            ))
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
        let unit = OUTPUT_UNITS[i];
        panel(&areas[i], &format!("{name} ({unit})"), &outputs, text)?;
        let errors = [
            curve(b, "baseline".into(), red, |s| s.y[i] - s.y_m[i]),
            curve(a, "adaptive".into(), blue, |s| s.y[i] - s.y_m[i]),
        ];
        panel(
            &areas[4 + i],
            &format!("e = y − y_m, {name} ({unit})"),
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

#[cfg(test)]
mod tests {
    use super::tick;

    #[test]
    fn ticks_have_the_decimals_their_span_needs_and_no_negative_zero() {
        assert_eq!(tick(-1e-12, 0.02), "0");
        assert_eq!(tick(-0.0, 2.0), "0");
        assert_eq!(tick(0.5, 2.0), "0.5");
        assert_eq!(tick(-0.005, 0.0175), "-0.005");
        assert_eq!(tick(-0.00004, 4e-5), "-0.00004");
        assert_eq!(tick(-0.00001, 4e-5), "-0.00001");
        assert_eq!(tick(100.0, 120.0), "100");
        assert_eq!(tick(0.30000000000000004, 1.0), "0.3");
    }
}

//! The text of `campaign` (the engine flies the runs and writes campaign.json and
//! the replay files) and its figures: the histogram of the adaptive/baseline
//! final-error ratio (histogram.svg, histogram.png) and the worst compensable
//! run (worst/plot.svg, worst/plot.png, drawn as `simulate` draws a scenario).

use crate::simulate::plot::{self, PALETTE};
use crate::text::fit;
use plotters::coord::Shift;
use plotters::prelude::*;
use rotorproof_engine::{
    Bin, CampaignDocument, CampaignReport, Distribution, Group, MarginBin, ShardReport, WorstReason,
};
use std::path::Path;

/// Draws the histogram and, when there is one, the worst compensable run into `out`.
pub fn figures(out: &Path, r: &CampaignReport) -> Result<(), String> {
    let size = (1000, 520);
    let svg = out.join("histogram.svg");
    histogram_on(SVGBackend::new(&svg, size).into_drawing_area(), &r.document)
        .map_err(|e| format!("{}: {e}", svg.display()))?;
    let png = out.join("histogram.png");
    histogram_on(
        BitMapBackend::new(&png, size).into_drawing_area(),
        &r.document,
    )
    .map_err(|e| format!("{}: {e}", png.display()))?;
    if let Some(w) = &r.worst_flight {
        let dir = out.join("worst");
        std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        plot::draw(&dir, &w.title, w.rotors, &w.adaptive, &w.baseline)?;
    }
    Ok(())
}

/// What a shard wrote, one line.
pub fn shard_line(r: &ShardReport) -> String {
    let s = &r.shard;
    fit(&format!(
        "campaign shard {} of {}: runs {} to {} of {}, wrote {}\n",
        s.index,
        s.count,
        s.first,
        s.end - 1,
        r.runs,
        r.file.display()
    ))
}

/// At most this many unbounded runs per group are printed (campaign.json lists them all).
const PRINTED_UNBOUNDED: usize = 10;

/// "< 0.01", "0.01–0.03", …, "≥ 10".
fn bin_label(b: &Bin) -> String {
    match (b.lo, b.hi) {
        (None, Some(hi)) => format!("< {hi}"),
        (Some(lo), Some(hi)) => format!("{lo}–{hi}"),
        (Some(lo), None) => format!("≥ {lo}"),
        (None, None) => "all".into(),
    }
}

fn histogram_on<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    r: &CampaignDocument,
) -> Result<(), String> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let text = plot::fonts();
    root.fill(&WHITE).map_err(err)?;
    let s = &r.statistics;
    let groups = [
        ("compensable", &s.compensable, PALETTE[0]),
        ("not compensable", &s.not_compensable, PALETTE[1]),
    ];
    let bins = &s.compensable.final_ratio.histogram;
    let top = groups
        .iter()
        .flat_map(|(_, g, _)| g.final_ratio.histogram.iter().map(|b| b.count))
        .max()
        .unwrap_or(0)
        .max(1) as f64
        * 1.1;
    let mut b = ChartBuilder::on(&root);
    if text {
        let title = format!(
            "adaptive / baseline final error, {} runs of {}",
            r.settings.runs, r.settings.controller
        );
        b.caption(title, ("sans-serif", 16));
    }
    b.margin(12)
        .x_label_area_size(if text { 40 } else { 0 })
        .y_label_area_size(if text { 50 } else { 0 });
    let n = bins.len();
    let mut chart = b
        .build_cartesian_2d((0..n).into_segmented(), 0f64..top)
        .map_err(err)?;
    let label = |v: &SegmentValue<usize>| match v {
        SegmentValue::CenterOf(i) => bins.get(*i).map(bin_label).unwrap_or_default(),
        _ => String::new(),
    };
    let y_tick = |v: &f64| plot::tick(*v, top);
    let mut mesh = chart.configure_mesh();
    mesh.x_labels(n)
        .x_label_formatter(&label)
        .y_label_formatter(&y_tick)
        .y_desc("runs")
        .x_desc("adaptive / baseline of max_i final |e_i|")
        .label_style(("sans-serif", 10))
        .axis_desc_style(("sans-serif", 11))
        .light_line_style(WHITE);
    if !text {
        mesh.disable_x_axis().disable_y_axis();
    }
    mesh.draw().map_err(err)?;
    for (k, (name, g, color)) in groups.iter().enumerate() {
        // Compensable runs filled, the others outlined over the same bins.
        let style = if k == 0 {
            color.mix(0.7).filled()
        } else {
            color.stroke_width(2)
        };
        let bars = g.final_ratio.histogram.iter().enumerate();
        let bars = bars.filter(|(_, b)| b.count > 0).map(|(i, b)| {
            Rectangle::new(
                [
                    (SegmentValue::Exact(i), 0.0),
                    (SegmentValue::Exact(i + 1), b.count as f64),
                ],
                style,
            )
        });
        let series = chart.draw_series(bars).map_err(err)?;
        if text {
            let c = *color;
            series
                .label(format!("{name} ({} runs)", g.runs))
                .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 12, y + 5)], c.filled()));
        }
    }
    if text {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .border_style(BLACK)
            .background_style(WHITE.mix(0.9))
            .label_font(("sans-serif", 11))
            .draw()
            .map_err(err)?;
    }
    root.present().map_err(err)
}

fn number(x: Option<f64>) -> String {
    match x {
        Some(x) if x != 0.0 && (x.abs() < 1e-3 || x.abs() >= 1e4) => format!("{x:.3e}"),
        Some(x) => format!("{x:.4}"),
        None => "-".into(),
    }
}

fn fraction(k: usize, g: &Group, f: Option<f64>) -> String {
    match f {
        Some(f) => format!("{f:.3} ({k}/{})", g.runs),
        None => "-".into(),
    }
}

fn quantiles(d: &Distribution) -> String {
    format!(
        "{} / {} / {} / {} / {} ({} runs)",
        number(d.min),
        number(d.p10),
        number(d.median),
        number(d.p90),
        number(d.max),
        d.count
    )
}

/// "[0.9, 0.95)", "≥ 1.2", "none".
fn margin_label(b: &MarginBin) -> String {
    match (b.lo, b.hi) {
        (Some(lo), Some(hi)) => format!("[{lo}, {hi})"),
        (Some(lo), None) => format!("≥ {lo}"),
        _ => "none".into(),
    }
}

/// Bounded and accepted fractions by the verdict's margin s* (compensable iff s* < 1).
fn margins(bins: &[MarginBin]) -> String {
    let mut t = "by margin s* (compensable iff s* < 1; none: no scale of the ranges suffices):\n"
        .to_string();
    t += &format!(
        "  {:<14}{:>6}  {:<18}{:<18}{:<18}{}\n",
        "s*", "runs", "bounded: adaptive", "baseline", "flight stack", "accepted"
    );
    for b in bins.iter().filter(|b| b.runs > 0) {
        let f = |k: usize| format!("{:.3} ({k})", k as f64 / b.runs as f64);
        t += &format!(
            "  {:<14}{:>6}  {:<18}{:<18}{:<18}{}\n",
            margin_label(b),
            b.runs,
            f(b.bounded),
            f(b.baseline_bounded),
            f(b.flight_stack_bounded),
            f(b.accepted)
        );
    }
    t
}

/// The printed summary, 100 columns wide.
pub fn table(report: &CampaignReport, out: &Path) -> String {
    let r = &report.document;
    let st = &r.settings;
    let mut t = format!(
        "campaign: {} on {}, {} runs of {} s, seed {}\n",
        st.controller, st.model_file, st.runs, st.horizon, st.seed
    );
    let b = &st.acceptance;
    t += &format!(
        "  accepted = bounded (|x| <= {}) and final |e| <= z_E {}, y_E {}, x_E {}, psi {} over the last {} s\n",
        b.bound,
        number(b.final_error.as_ref().and_then(|f| f.z_e)),
        number(b.final_error.as_ref().and_then(|f| f.y_e)),
        number(b.final_error.as_ref().and_then(|f| f.x_e)),
        number(b.final_error.as_ref().and_then(|f| f.psi)),
        b.window
    );
    t += "  runs grouped by the exact verdict for the plant each flew (campaign.json: verdict_rule)\n";
    for (name, g) in [
        ("compensable", &r.statistics.compensable),
        ("not compensable", &r.statistics.not_compensable),
    ] {
        t += &group_rows(name, g, st.detection_delay);
    }
    t += &margins(&r.statistics.by_margin);
    t += &worst_rows(r, out);
    let worst = if report.worst_flight.is_some() {
        ", worst/plot.svg, worst/plot.png"
    } else {
        ""
    };
    t += &format!(
        "every compensable run bounded: {}\nwrote in {}: campaign.json, histogram.svg, histogram.png{worst}, replay/ ({} files)\n",
        if r.all_compensable_bounded {
            "yes"
        } else {
            "NO"
        },
        out.display(),
        r.worst.len()
    );
    fit(&t)
}

/// One group's line and, when it has runs, its fractions and ratio quantiles.
fn group_rows(name: &str, g: &Group, detection_delay: f64) -> String {
    let mut t = format!(
        "{name}: {} runs ({} drawn as controls)\n",
        g.runs, g.sampled_as_control
    );
    if g.runs == 0 {
        return t;
    }
    let row = |label: &str, v: String| format!("  {label:<36}{v}\n");
    t += &row(
        "bounded (adaptive)",
        fraction(g.bounded, g, g.bounded_fraction),
    );
    t += &row(
        "bounded (baseline)",
        fraction(
            g.baseline_bounded,
            g,
            Some(g.baseline_bounded as f64 / g.runs as f64),
        ),
    );
    t += &row(
        &format!("bounded (flight stack, {detection_delay} s)"),
        fraction(g.flight_stack_bounded, g, g.flight_stack_bounded_fraction),
    );
    t += &row(
        "accepted (adaptive)",
        fraction(g.accepted, g, g.accepted_fraction),
    );
    t += &row(
        "adaptive final < baseline final",
        fraction(g.adaptive_better, g, g.adaptive_better_fraction),
    );
    t += &row(
        "  among runs with a failure",
        match g.adaptive_better_with_failure_fraction {
            Some(f) => format!(
                "{f:.3} ({}/{})",
                g.adaptive_better_with_failure, g.with_failure
            ),
            None => "-".into(),
        },
    );
    t += &row(
        "final ratio min/p10/median/p90/max",
        quantiles(&g.final_ratio),
    );
    t += &row("RMS ratio min/p10/median/p90/max", quantiles(&g.rms_ratio));
    t
}

/// The worst runs with their replay files (at most [`PRINTED_UNBOUNDED`] unbounded ones
/// per group, then a count).
fn worst_rows(r: &CampaignDocument, out: &Path) -> String {
    let mut t =
        "worst runs (replay: rotorproof simulate MODEL FILE, campaign.json has each command):\n"
            .to_string();
    let mut unbounded_shown = [0usize; 2];
    for w in &r.worst {
        let k = usize::from(w.group != "compensable");
        if w.reason == WorstReason::Unbounded {
            unbounded_shown[k] += 1;
            if unbounded_shown[k] > PRINTED_UNBOUNDED {
                continue;
            }
        }
        let why = match w.reason {
            WorstReason::Unbounded => "unbounded".to_string(),
            WorstReason::Ratio => format!("ratio {}", number(w.final_ratio)),
        };
        let file = Path::new(&w.replay)
            .strip_prefix(out)
            .map_or_else(|_| w.replay.clone(), |p| p.display().to_string());
        t += &format!(
            "  {:<16}run {:<6} seed {:<21}{:<17}{file}\n",
            w.group, w.index, w.seed, why
        );
    }
    let groups = [&r.statistics.compensable, &r.statistics.not_compensable];
    for (k, (name, g)) in ["compensable", "not compensable"]
        .iter()
        .zip(groups)
        .enumerate()
    {
        let unbounded = g.runs - g.bounded;
        if unbounded > PRINTED_UNBOUNDED {
            t += &format!(
                "  … {unbounded} unbounded {name} runs in all; campaign.json lists {} with replays\n",
                unbounded_shown[k]
            );
        }
    }
    t
}

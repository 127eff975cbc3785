//! The text of `simulate` (the engine flies the scenario and writes the CSV
//! files and summary.json) and its figure (plot.svg, plot.png, drawn here).

pub(crate) mod plot;

use crate::text::fit;
use rotorproof_engine::{Metrics, PerOutput, SimulateReport, SimulateSummary};
use std::path::Path;

/// Draws the figure of both runs into `out`.
pub fn plot(out: &Path, r: &SimulateReport) -> Result<(), String> {
    plot::draw(out, &r.summary.scenario, r.rotors, &r.adaptive, &r.baseline)
}

/// The printed summary, 100 columns wide.
pub fn table(r: &SimulateReport, out: &Path) -> String {
    fit(&metrics_table(
        &r.summary,
        &r.adaptive.metrics,
        &r.baseline.metrics,
        out,
    ))
}

/// A bound per output in the order of the runs' metrics (z_E, y_E, x_E, ψ); the scenario
/// reader admits finite bounds only.
fn bounds(p: &PerOutput) -> [f64; 4] {
    [p.z_e, p.y_e, p.x_e, p.psi].map(|v| v.unwrap_or(f64::NAN))
}

fn metrics_table(summary: &SimulateSummary, a: &Metrics, b: &Metrics, out: &Path) -> String {
    let fmt4 = |v: &[f64; 4]| v.iter().map(|x| format!("{x:>10.4}")).collect::<String>();
    let mut t = format!(
        "scenario: {}\n  controller {}, {} s, plant step {} s\n  flown: {}\n",
        summary.scenario, summary.controller, summary.horizon, summary.plant_step, summary.flown
    );
    t += &format!(
        "{:<26}{:>10}{:>10}{:>10}{:>10}\n",
        "e = y - y_m", "z_E", "y_E", "x_E", "psi"
    );
    for (label, m) in [("adaptive", a), ("baseline", b)] {
        t += &format!("{:<26}{}\n", format!("{label} RMS"), fmt4(&m.rms_error));
        t += &format!(
            "{:<26}{}\n",
            format!("{label} final (last {} s)", summary.acceptance.window),
            fmt4(&m.final_error)
        );
    }
    if let Some(bound) = &summary.acceptance.final_error {
        t += &format!("{:<26}{}\n", "acceptance bound", fmt4(&bounds(bound)));
    }
    t += &format!("{:<26}{:>14}{:>14}\n", "", "adaptive", "baseline");
    t += &format!(
        "{:<26}{:>14.3}{:>14.3}\n",
        "peak thrust (N)", a.peak_thrust, b.peak_thrust
    );
    t += &format!(
        "{:<26}{:>14.3}{:>14.3}\n",
        "time in saturation (s)", a.saturation_time, b.saturation_time
    );
    let bounded = |m: &Metrics| match m.diverged_at {
        None => "yes".to_string(),
        Some(t) => format!("no (t={t:.2})"),
    };
    t += &format!("{:<26}{:>14}{:>14}\n", "bounded", bounded(a), bounded(b));
    t += &format!(
        "{:<26}{:>14}{:>14}\n",
        "controller faults", a.controller_faults, b.controller_faults
    );
    t += &format!(
        "acceptance (adaptive): {}\n",
        if summary.accepted { "passed" } else { "FAILED" }
    );
    t += &format!(
        "wrote in {}: summary.json, adaptive.csv, baseline.csv, plot.svg, plot.png\n",
        out.display()
    );
    t
}

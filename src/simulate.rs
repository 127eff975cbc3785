//! The text of `simulate` (the engine flies the scenario and writes the CSV
//! files and summary.json) and its figure (plot.svg, plot.png, drawn here).

pub(crate) mod plot;

use crate::report::fit;
use rotorproof_engine::{SimulateReport, SimulateSummary};
use rotorproof_sim::{Metrics, Scenario};
use std::path::Path;

/// Draws the figure of both runs into `out`.
pub fn plot(out: &Path, r: &SimulateReport) -> Result<(), String> {
    plot::draw(out, &r.scenario.name, r.rotors, &r.adaptive, &r.baseline)
}

/// The printed summary, 100 columns wide.
pub fn table(r: &SimulateReport, out: &Path) -> String {
    fit(&metrics_table(
        &r.scenario,
        &r.summary,
        &r.adaptive.metrics,
        &r.baseline.metrics,
        out,
    ))
}

fn metrics_table(
    s: &Scenario,
    summary: &SimulateSummary,
    a: &Metrics,
    b: &Metrics,
    out: &Path,
) -> String {
    let fmt4 = |v: &[f64; 4]| v.iter().map(|x| format!("{x:>10.4}")).collect::<String>();
    let mut t = format!(
        "scenario: {}\n  controller {}, {} s, plant step {} s\n  flown: {}\n",
        s.name, summary.controller, s.horizon, s.plant_step, summary.flown
    );
    t += &format!(
        "{:<26}{:>10}{:>10}{:>10}{:>10}\n",
        "e = y - y_m", "z_E", "y_E", "x_E", "psi"
    );
    for (label, m) in [("adaptive", a), ("baseline", b)] {
        t += &format!("{:<26}{}\n", format!("{label} RMS"), fmt4(&m.rms_error));
        t += &format!(
            "{:<26}{}\n",
            format!("{label} final (last {} s)", s.acceptance.window),
            fmt4(&m.final_error)
        );
    }
    if let Some(bound) = &s.acceptance.final_error {
        t += &format!("{:<26}{}\n", "acceptance bound", fmt4(bound));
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

//! `simulate`: a scenario file run on the nonlinear plant (crates/sim) with a
//! generated controller crate in the loop — its adaptive law and, on the same
//! scenario, its non-adaptive baseline (`Gains::ZERO`: the nominal controller
//! with Θ(0)) — then plots, CSV, summary.json and a printed table.

mod plot;
mod registry;

use crate::cli::SimulateArgs;
use crate::{Exit, print_out};
use rotorproof_sim::{
    Metrics, OUTPUT_NAMES, Plant, Run, Scenario, compensable_patterns, first_noncompensable,
    simulate,
};
use serde_json::{Value, json};
use std::io::IsTerminal;

/// CSV names of x_p (3.10).
const STATE_NAMES: [&str; 12] = [
    "x_E", "y_E", "z_E", "xdot_E", "ydot_E", "zdot_E", "phi", "theta", "psi", "p", "q", "r",
];
use std::path::Path;

/// Runs the command; every bad input is one line on stderr and exit 2.
pub fn run(args: &SimulateArgs) -> Exit {
    match execute(args) {
        Ok(exit) => exit,
        Err(e) => {
            eprintln!("error: {e}");
            Exit::BadInput
        }
    }
}

fn read(path: &Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))
}

fn load(args: &SimulateArgs) -> Result<(rotorproof_airframe::Airframe, Scenario), String> {
    let airframe = rotorproof_airframe::parse_model(&read(&args.model)?)
        .map_err(|e| format!("{}: {e}", args.model.display()))?;
    let mut scenario = Scenario::parse(&read(&args.scenario)?)
        .map_err(|e| format!("{}: {e}", args.scenario.display()))?;
    if let Some(t) = args.horizon {
        scenario
            .set_horizon(t, "--horizon")
            .map_err(|e| e.to_string())?;
    }
    let in_scenario = |e: rotorproof_json::PathError| format!("{}: {e}", args.scenario.display());
    scenario
        .check_against(airframe.rotor_count())
        .map_err(in_scenario)?;
    check_model_name(args, &scenario)?;
    Ok((airframe, scenario))
}

/// A scenario that names its model must be run on that model (compared by file name).
fn check_model_name(args: &SimulateArgs, s: &Scenario) -> Result<(), String> {
    let Some(expected) = &s.model else {
        return Ok(());
    };
    let name = |p: &Path| p.file_name().map(|n| n.to_string_lossy().to_string());
    if name(Path::new(expected)) == name(&args.model) {
        return Ok(());
    }
    Err(format!(
        "{}: model: the scenario is written for {expected}, not {}",
        args.scenario.display(),
        args.model.display()
    ))
}

fn refuse_noncompensable(
    args: &SimulateArgs,
    a: &rotorproof_airframe::Airframe,
    s: &Scenario,
) -> Result<(), String> {
    let in_scenario = |e: rotorproof_json::PathError| format!("{}: {e}", args.scenario.display());
    let Some((set, t)) = first_noncompensable(a, &s.failures).map_err(in_scenario)? else {
        return Ok(());
    };
    let set_text = |v: &[usize]| {
        format!(
            "{{{}}}",
            v.iter().map(usize::to_string).collect::<Vec<_>>().join(",")
        )
    };
    let ok: Vec<String> = compensable_patterns(a, set.len())
        .iter()
        .map(|p| set_text(p))
        .collect();
    let msg = format!(
        "{}: failures: the failed rotors {} (from t = {t} s) are not compensable on {} (compensable: {})",
        args.scenario.display(),
        set_text(&set),
        a.name,
        ok.join(" ")
    );
    if args.allow_noncompensable {
        eprintln!("warning: {msg}; simulating anyway (--allow-noncompensable)");
        return Ok(());
    }
    Err(format!(
        "{msg}; pass --allow-noncompensable to simulate anyway"
    ))
}

fn execute(args: &SimulateArgs) -> Result<Exit, String> {
    let (airframe, scenario) = load(args)?;
    refuse_noncompensable(args, &airframe, &scenario)?;
    let unlinked = || {
        format!(
            "{}: controller: controller crate {} is not linked into this build (linked: {})",
            args.scenario.display(),
            scenario.controller,
            registry::LINKED.join(", ")
        )
    };
    let mut adaptive = registry::controller(&scenario.controller, true).ok_or_else(unlinked)?;
    let mut baseline = registry::controller(&scenario.controller, false).ok_or_else(unlinked)?;
    let plant = Plant::new(&airframe, &scenario.overrides)
        .map_err(|e| format!("{}: {e}", args.model.display()))?;
    let in_scenario = |e: rotorproof_json::PathError| format!("{}: {e}", args.scenario.display());
    let a = simulate(
        &plant,
        &scenario,
        adaptive.as_mut(),
        &mut progress("adaptive"),
    )
    .map_err(in_scenario)?;
    let b = simulate(
        &plant,
        &scenario,
        baseline.as_mut(),
        &mut progress("baseline"),
    )
    .map_err(in_scenario)?;
    write_outputs(args, &scenario, &plant, &a, &b)?;
    let accepted = a.metrics.accepts(&scenario);
    if !a.metrics.covers_window(&scenario) {
        let (ran, window) = (a.metrics.simulated, scenario.acceptance.window);
        eprintln!(
            "acceptance: the adaptive run simulated {ran} s, less than the acceptance window of {window} s: not accepted"
        );
    }
    print_out(&table(
        &scenario, &a.metrics, &b.metrics, accepted, &args.out,
    ));
    Ok(if accepted { Exit::Ok } else { Exit::Failed })
}

/// A progress line on stderr, only when stderr is a terminal.
fn progress(label: &'static str) -> impl FnMut(f64) {
    let tty = std::io::stderr().is_terminal() && !crate::cli::globals().quiet;
    let mut last = -1i64;
    move |f| {
        let pct = (f * 100.0) as i64;
        if tty && pct / 10 != last / 10 {
            last = pct;
            eprint!("\r{label}: {pct:3}%");
            if pct >= 90 {
                eprint!("\r\x1b[K");
            }
        }
    }
}

fn write_outputs(
    args: &SimulateArgs,
    s: &Scenario,
    plant: &Plant,
    a: &Run,
    b: &Run,
) -> Result<(), String> {
    let dir = &args.out;
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let write = |name: &str, text: String| {
        std::fs::write(dir.join(name), text)
            .map_err(|e| format!("{}: {e}", dir.join(name).display()))
    };
    write("adaptive.csv", csv(a))?;
    write("baseline.csv", csv(b))?;
    let summary = summary_json(args, s, &a.metrics, &b.metrics);
    write(
        "summary.json",
        serde_json::to_string_pretty(&summary).expect("JSON values serialize") + "\n",
    )?;
    plot::draw(dir, &s.name, plant.rotors(), a, b)
}

fn csv(run: &Run) -> String {
    let n = run.samples.first().map_or(0, |s| s.u.len());
    let mut head: Vec<String> = vec!["t".into()];
    head.extend(STATE_NAMES.iter().map(|x| x.to_string()));
    for p in ["y", "y_m", "r"] {
        head.extend(OUTPUT_NAMES.iter().map(|o| format!("{p}_{o}")));
    }
    head.extend((1..=n).map(|j| format!("u_{j}")));
    head.extend(run.estimate_names.iter().cloned());
    let mut out = head.join(",") + "\n";
    for s in &run.samples {
        let mut row = vec![format!("{:.4}", s.t)];
        row.extend(
            s.x.iter()
                .chain(&s.y)
                .chain(&s.y_m)
                .chain(&s.r)
                .chain(&s.u)
                .chain(&s.estimates)
                .map(|v| format!("{v:.6e}")),
        );
        out += &(row.join(",") + "\n");
    }
    out
}

fn per_output(v: &[f64; 4]) -> Value {
    let finite = |x: f64| if x.is_finite() { json!(x) } else { Value::Null };
    Value::Object(
        OUTPUT_NAMES
            .iter()
            .zip(v)
            .map(|(n, x)| (n.to_string(), finite(*x)))
            .collect(),
    )
}

fn metrics_json(m: &Metrics) -> Value {
    json!({
        "rms_error": per_output(&m.rms_error),
        "rms_reference_error": per_output(&m.rms_reference_error),
        "final_error": per_output(&m.final_error),
        "peak_thrust": m.peak_thrust,
        "saturation_time": m.saturation_time,
        "bounded": m.bounded,
        "diverged_at": m.diverged_at,
        "controller_faults": m.controller_faults,
        "simulated": m.simulated,
    })
}

fn summary_json(args: &SimulateArgs, s: &Scenario, a: &Metrics, b: &Metrics) -> Value {
    json!({
        "scenario": s.name,
        "scenario_file": args.scenario.display().to_string(),
        "model_file": args.model.display().to_string(),
        "controller": s.controller,
        "horizon": s.horizon,
        "plant_step": s.plant_step,
        "note": s.note,
        "error_definition": "e = y - y_m (reference model output); final_error = max |e| over the last acceptance.window seconds",
        "acceptance": { "window": s.acceptance.window, "final_error": s.acceptance.final_error.map(|f| per_output(&f)), "bound": s.acceptance.bound },
        "accepted": a.accepts(s),
        "adaptive": metrics_json(a),
        "baseline": metrics_json(b),
    })
}

fn table(s: &Scenario, a: &Metrics, b: &Metrics, accepted: bool, out: &Path) -> String {
    let fmt4 = |v: &[f64; 4]| v.iter().map(|x| format!("{x:>10.4}")).collect::<String>();
    let mut t = format!(
        "scenario: {} (controller {}, {} s, plant step {} s)\n",
        s.name, s.controller, s.horizon, s.plant_step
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
        if accepted { "passed" } else { "FAILED" }
    );
    t += &format!(
        "wrote {0}/summary.json, {0}/adaptive.csv, {0}/baseline.csv, {0}/plot.svg, {0}/plot.png\n",
        out.display()
    );
    t
}

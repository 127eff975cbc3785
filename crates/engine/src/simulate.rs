//! `simulate`: a scenario file run on the nonlinear plant (crates/sim) with a
//! generated controller crate in the loop — its adaptive law and, on the same
//! scenario, its non-adaptive baseline (`Gains::ZERO`: the nominal controller
//! with Θ(0)). The crate is the scenario's `controller` or the request's
//! (`--controller`), linked or rebuilt as the reference law ([`ControllerSource`]).
//! The engine writes `adaptive.csv`, `baseline.csv` and `summary.json` under the
//! request's `out`; the report keeps both runs for the binary's plot.

pub(crate) mod flight_stack;
pub(crate) mod source;

use crate::input::Format;
use crate::progress::Fraction;
use crate::{EngineError, Outcome, Progress};
use rotorproof_sim::{
    Metrics, OUTPUT_NAMES, Plant, Registry, Run, Scenario, compensable_patterns,
    first_noncompensable,
};
use serde::Serialize;
use std::path::{Path, PathBuf};

pub use source::ControllerSource;

/// CSV names of x_p (3.10).
const STATE_NAMES: [&str; 12] = [
    "x_E", "y_E", "z_E", "xdot_E", "ydot_E", "zdot_E", "phi", "theta", "psi", "p", "q", "r",
];

/// What `simulate` is asked.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulateRequest {
    pub model: PathBuf,
    pub scenario: PathBuf,
    /// The directory for the CSV files and summary.json (created).
    pub out: PathBuf,
    /// Seconds; shortens (or lengthens) the scenario's horizon.
    pub horizon: Option<f64>,
    /// Simulate even when a failed set is not compensable (with a warning).
    pub allow_noncompensable: bool,
    /// A linked package name or a generated crate's directory, in place of the
    /// scenario's `controller` (see [`ControllerSource::resolve`]).
    pub controller: Option<String>,
    /// Fly the reference law rebuilt from the crate's metadata even when it is linked.
    pub reference_law: bool,
}

/// The outcome of `simulate`: the summary (summary.json) and both runs (plain data).
pub struct SimulateReport {
    /// `Ok` when the adaptive run meets the scenario's acceptance.
    pub outcome: Outcome,
    pub summary: SimulateSummary,
    pub adaptive: Run,
    pub baseline: Run,
    /// The plant's rotor count (the plot's thrust panel).
    pub rotors: usize,
    /// Diagnostics for stderr (a non-compensable set flown anyway, a run
    /// shorter than the acceptance window).
    pub warnings: Vec<String>,
}

/// summary.json.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct SimulateSummary {
    pub acceptance: Acceptance,
    /// Whether the adaptive run meets the acceptance.
    pub accepted: bool,
    pub adaptive: RunMetrics,
    pub baseline: RunMetrics,
    /// The controller crate's package name.
    pub controller: String,
    pub error_definition: String,
    /// What flew: the linked crate, or the reference law rebuilt from the crate's metadata.
    pub flown: String,
    pub horizon: f64,
    pub model_file: String,
    pub note: String,
    pub plant_step: f64,
    /// The scenario's name.
    pub scenario: String,
    pub scenario_file: String,
    /// The exact verdict for the plant the adaptive run flew.
    pub verdict: crate::VerdictDoc,
}

/// The scenario's acceptance.
#[derive(Debug, Clone, Serialize, serde::Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Acceptance {
    pub bound: f64,
    pub final_error: Option<PerOutput>,
    pub window: f64,
}

/// One value per output (null where not finite).
#[derive(Debug, Clone, Serialize, serde::Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PerOutput {
    pub psi: Option<f64>,
    #[serde(rename = "x_E")]
    pub x_e: Option<f64>,
    #[serde(rename = "y_E")]
    pub y_e: Option<f64>,
    #[serde(rename = "z_E")]
    pub z_e: Option<f64>,
}

impl PerOutput {
    /// From values in the order of `OUTPUT_NAMES` (z_E, y_E, x_E, ψ).
    pub(crate) fn of(v: &[f64; 4]) -> PerOutput {
        const { assert!(OUTPUT_NAMES.len() == 4) };
        let finite = |x: f64| x.is_finite().then_some(x);
        PerOutput {
            z_e: finite(v[0]),
            y_e: finite(v[1]),
            x_e: finite(v[2]),
            psi: finite(v[3]),
        }
    }
}

/// One run's metrics.
#[derive(Debug, Clone, Serialize, serde::Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RunMetrics {
    pub bounded: bool,
    pub controller_faults: u32,
    pub diverged_at: Option<f64>,
    pub final_error: PerOutput,
    #[serde(deserialize_with = "crate::non_finite::f64_or_null")]
    pub peak_thrust: f64,
    pub rms_error: PerOutput,
    pub rms_reference_error: PerOutput,
    pub saturation_time: f64,
    pub simulated: f64,
}

impl RunMetrics {
    pub(crate) fn of(m: &Metrics) -> RunMetrics {
        RunMetrics {
            bounded: m.bounded,
            controller_faults: m.controller_faults,
            diverged_at: m.diverged_at,
            final_error: PerOutput::of(&m.final_error),
            peak_thrust: m.peak_thrust,
            rms_error: PerOutput::of(&m.rms_error),
            rms_reference_error: PerOutput::of(&m.rms_reference_error),
            saturation_time: m.saturation_time,
            simulated: m.simulated,
        }
    }
}

fn read(path: &Path, format: Format) -> Result<String, EngineError> {
    crate::input::read_text(path, format)
}

fn load(req: &SimulateRequest) -> Result<(rotorproof_airframe::Airframe, Scenario), EngineError> {
    let airframe = rotorproof_airframe::parse_model(&read(&req.model, Format::Model)?)
        .map_err(|e| EngineError::Input(format!("{}: {e}", req.model.display())))?;
    let mut scenario = Scenario::parse(&read(&req.scenario, Format::Scenario)?)
        .map_err(|e| EngineError::Input(format!("{}: {e}", req.scenario.display())))?;
    if let Some(t) = req.horizon {
        scenario
            .set_horizon(t, "horizon")
            .map_err(EngineError::input)?;
    }
    scenario
        .check_against(airframe.rotor_count())
        .map_err(|e| in_scenario(req, e))?;
    check_model_name(req, &scenario)?;
    Ok((airframe, scenario))
}

fn in_scenario(req: &SimulateRequest, e: rotorproof_json::PathError) -> EngineError {
    EngineError::Input(format!("{}: {e}", req.scenario.display()))
}

/// A scenario that names its model must be run on that model (compared by file name).
fn check_model_name(req: &SimulateRequest, s: &Scenario) -> Result<(), EngineError> {
    let Some(expected) = &s.model else {
        return Ok(());
    };
    let name = |p: &Path| p.file_name().map(|n| n.to_string_lossy().to_string());
    if name(Path::new(expected)) == name(&req.model) {
        return Ok(());
    }
    Err(EngineError::Input(format!(
        "{}: model: the scenario is written for {expected}, not {}",
        req.scenario.display(),
        req.model.display()
    )))
}

/// Refuses a non-compensable failed set (or, when allowed, a warning).
fn refuse_noncompensable(
    req: &SimulateRequest,
    a: &rotorproof_airframe::Airframe,
    s: &Scenario,
) -> Result<Option<String>, EngineError> {
    let Some((set, t)) = first_noncompensable(a, &s.failures).map_err(|e| in_scenario(req, e))?
    else {
        return Ok(None);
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
        req.scenario.display(),
        set_text(&set),
        a.name,
        ok.join(" ")
    );
    if req.allow_noncompensable {
        return Ok(Some(format!(
            "{msg}; allow_noncompensable is set: simulating anyway"
        )));
    }
    Err(EngineError::Input(format!(
        "{msg}; allow_noncompensable would simulate anyway"
    )))
}

/// Flies the scenario adaptive and as its baseline, and writes the CSV files
/// and summary.json; a linked controller is looked up in `registry`.
pub fn simulate(
    req: &SimulateRequest,
    registry: &dyn Registry,
    progress: &dyn Progress,
) -> Result<SimulateReport, EngineError> {
    let (airframe, scenario) = load(req)?;
    let mut warnings: Vec<String> = refuse_noncompensable(req, &airframe, &scenario)?
        .into_iter()
        .collect();
    let source = controller_source(req, registry, &scenario)?;
    let mut adaptive = source.build(true)?;
    let mut baseline = source.build(false)?;
    let plant = Plant::new(&airframe, &scenario.overrides)
        .map_err(|e| EngineError::Input(format!("{}: {e}", req.model.display())))?;
    let run = |task: &str, ctrl: &mut dyn rotorproof_sim::Controller| {
        let mut f = Fraction::begin(progress, task);
        let r = rotorproof_sim::simulate(&plant, &scenario, ctrl, &mut |x| f.at(x));
        progress.finish();
        r.map_err(|e| in_scenario(req, e))
    };
    let a = run("adaptive", adaptive.as_mut())?;
    let b = run("baseline", baseline.as_mut())?;
    let accepted = a.metrics.accepts(&scenario);
    if !a.metrics.covers_window(&scenario) {
        let (ran, window) = (a.metrics.simulated, scenario.acceptance.window);
        warnings.push(format!(
            "acceptance: the adaptive run simulated {ran} s, less than the acceptance window of {window} s: not accepted"
        ));
    }
    let verdict = crate::VerdictDoc::of(
        &crate::label(&airframe, &scenario, &a)?,
        &crate::label(&airframe, &scenario, &b)?,
    );
    let summary = summary(req, &scenario, &source, (&a.metrics, &b.metrics), verdict);
    write_outputs(&req.out, &summary, &a, &b)?;
    Ok(SimulateReport {
        outcome: Outcome::of(accepted),
        summary,
        adaptive: a,
        baseline: b,
        rotors: plant.rotors(),
        warnings,
    })
}

/// `--controller`, else the scenario's `controller` (errors then name that field).
fn controller_source<'r>(
    req: &SimulateRequest,
    registry: &'r dyn Registry,
    s: &Scenario,
) -> Result<ControllerSource<'r>, EngineError> {
    match &req.controller {
        Some(spec) => ControllerSource::resolve(registry, spec, &req.model, req.reference_law),
        None => ControllerSource::resolve_as(
            registry,
            &format!("{}: controller", req.scenario.display()),
            &s.controller,
            &req.model,
            req.reference_law,
        ),
    }
}

fn write_outputs(
    dir: &Path,
    summary: &SimulateSummary,
    a: &Run,
    b: &Run,
) -> Result<(), EngineError> {
    std::fs::create_dir_all(dir).map_err(|e| EngineError::io(dir, e))?;
    let write = |name: &str, text: String| {
        std::fs::write(dir.join(name), text).map_err(|e| EngineError::io(&dir.join(name), e))
    };
    write("adaptive.csv", csv(a))?;
    write("baseline.csv", csv(b))?;
    let json = serde_json::to_string_pretty(summary).map_err(EngineError::input)?;
    write("summary.json", json + "\n")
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

fn summary(
    req: &SimulateRequest,
    s: &Scenario,
    c: &ControllerSource,
    (a, b): (&Metrics, &Metrics),
    verdict: crate::VerdictDoc,
) -> SimulateSummary {
    SimulateSummary {
        acceptance: Acceptance {
            bound: s.acceptance.bound,
            final_error: s.acceptance.final_error.as_ref().map(PerOutput::of),
            window: s.acceptance.window,
        },
        accepted: a.accepts(s),
        adaptive: RunMetrics::of(a),
        baseline: RunMetrics::of(b),
        controller: c.package().to_string(),
        error_definition: "e = y - y_m (reference model output); final_error = max |e| over the last acceptance.window seconds".into(),
        flown: c.flown(),
        horizon: s.horizon,
        model_file: req.model.display().to_string(),
        note: s.note.clone(),
        plant_step: s.plant_step,
        scenario: s.name.clone(),
        scenario_file: req.scenario.display().to_string(),
        verdict,
    }
}

//! `campaign`: many randomised scenarios (rotorproof-campaign's sampler) flown
//! on the nonlinear plant, each adaptive and as the frozen baseline, in parallel
//! on the caller's pool and collected in run order, so the report does not
//! depend on the thread count. Each run flies the scenario its replay file
//! holds (the sampled scenario written as a scenario file and read back), so
//! `simulate MODEL replay/run-IDX.json` measures exactly what the campaign
//! recorded. Each run is labelled by the exact verdict for the plant it flew
//! (`rotorproof_sim::flown_verdict`: the mismatch, the failure types, the
//! thrusts its locked rotors held), and the statistics group runs by that label.
//! The engine writes `campaign.json` and the worst runs' replay
//! files under the request's `out`; the binary draws the figures.

use crate::simulate::flight_stack::FlightStack;
use crate::simulate::source::ControllerSource;
use crate::simulate::{Acceptance, PerOutput, RunMetrics};
use crate::verdict::{VerdictDoc, label};
use crate::{EngineError, Outcome, Progress};
use rayon::prelude::*;
use rotorproof_airframe::Airframe;
use rotorproof_campaign::{
    Draw, Errors, Patterns, Ranges, RunResult, Sampler, Statistics, WorstReason, ratio, run_seed,
    statistics,
};
use rotorproof_failures::{analyze, default_max_failures};
use rotorproof_sim::{
    FailureKind, MAX_HORIZON, Metrics, OUTPUT_NAMES, Plant, Registry, Run, Scenario, Signal,
};
use serde::Serialize;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// The most runs a campaign may ask for.
pub const MAX_RUNS: usize = 100_000;
/// The default horizon of a campaign run, seconds.
pub const DEFAULT_HORIZON: f64 = 30.0;
/// The shortest horizon of a campaign run, seconds (room for its failures and manoeuvre at 1 ms).
pub const MIN_HORIZON: f64 = 0.01;
/// The flight-stack arm's default failure-detection delay, seconds.
pub const DEFAULT_DETECTION_DELAY: f64 = 0.1;
/// The longest detection delay, seconds.
pub const MAX_DETECTION_DELAY: f64 = 10.0;

/// What `campaign` is asked.
#[derive(Debug, Clone, PartialEq)]
pub struct CampaignRequest {
    pub model: PathBuf,
    /// The controller (a linked crate's package name).
    pub controller: String,
    /// 1..=`MAX_RUNS`.
    pub runs: usize,
    pub seed: u64,
    /// The directory for campaign.json and replay/ (created).
    pub out: PathBuf,
    /// Seconds per run, in [`MIN_HORIZON`, `MAX_HORIZON`].
    pub horizon: f64,
    /// The flight-stack arm knows of a failure this long after it, in [0, `MAX_DETECTION_DELAY`].
    pub detection_delay: f64,
    /// How campaign.json spells the command that replays a worst run.
    pub replay: ReplayWords,
}

/// The words of a replay command (the caller's: the binary gives its program, subcommand
/// and flags); the default names the request fields.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ReplayWords {
    /// The command before its arguments, which fly a model and a scenario file.
    pub simulate: String,
    /// The option of `SimulateRequest::out`.
    pub out: String,
    /// The option of `SimulateRequest::allow_noncompensable`.
    pub allow_noncompensable: String,
}

impl Default for ReplayWords {
    fn default() -> ReplayWords {
        ReplayWords {
            simulate: "simulate".into(),
            out: "out".into(),
            allow_noncompensable: "allow_noncompensable".into(),
        }
    }
}

/// What `campaign` returns: campaign.json's document, the verdict and the worst flight.
#[derive(Debug, Clone)]
pub struct CampaignReport {
    pub document: CampaignDocument,
    /// `Ok` when every compensable run's adaptive run stayed bounded.
    pub outcome: Outcome,
    /// The worst compensable run flown again with its samples (the figure), if any.
    pub worst_flight: Option<WorstFlight>,
}

/// The campaign: campaign.json.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct CampaignDocument {
    pub settings: CampaignSettings,
    /// Every run, in run order.
    pub runs: Vec<CampaignRun>,
    pub statistics: Statistics,
    /// The worst runs of both groups, each with its replay file and command.
    pub worst: Vec<WorstRun>,
    /// Every compensable run's adaptive run stayed bounded (exit 0, else 1).
    pub all_compensable_bounded: bool,
}

/// A run flown again for its figure (plain data).
#[derive(Debug, Clone)]
pub struct WorstFlight {
    pub index: usize,
    pub title: String,
    pub rotors: usize,
    pub adaptive: Run,
    pub baseline: Run,
}

/// The three arms of one run.
struct Arms {
    adaptive: Run,
    baseline: Run,
    flight_stack: Run,
}

/// What was asked and the fixed rules of the campaign.
#[derive(Debug, Clone, Serialize, serde::Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CampaignSettings {
    pub model_file: String,
    pub controller: String,
    /// How the controller was resolved.
    pub flown: String,
    pub runs: usize,
    pub seed: u64,
    pub seed_rule: String,
    pub horizon: f64,
    /// The flight-stack arm's detection delay (s) and what that arm is.
    pub detection_delay: f64,
    pub flight_stack_rule: String,
    pub plant_step: f64,
    pub record_every: f64,
    pub acceptance: Acceptance,
    pub error_definition: String,
    /// How each run's exact verdict is decided.
    pub verdict_rule: String,
    pub ratio_definition: String,
    /// The hover thrust per rotor h = m·g/n of the design (N), the unit of the failure thrusts.
    pub hover_thrust: f64,
    /// The analysis depth K: patterns of 1..=K failed rotors.
    pub max_failures: usize,
    pub compensable_patterns: Vec<Vec<usize>>,
    pub noncompensable_patterns: Vec<Vec<usize>>,
    pub ranges: Ranges,
}

/// One run: what was sampled and what was measured.
#[derive(Debug, Clone, Serialize, serde::Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CampaignRun {
    pub index: usize,
    pub seed: u64,
    /// A control run (its failed set is not compensable).
    pub control: bool,
    /// The failed rotors (from 1), in failure order.
    pub failed: Vec<usize>,
    pub failures: Vec<FailureDoc>,
    /// The exact verdict for the plant the adaptive run flew.
    pub verdict: VerdictDoc,
    pub plant_overrides: OverridesDoc,
    pub manoeuvre: ManoeuvreDoc,
    pub sensor_noise: NoiseDoc,
    /// The adaptive run met the acceptance.
    pub accepted: bool,
    pub adaptive: RunMetrics,
    pub baseline: RunMetrics,
    pub flight_stack: RunMetrics,
    pub adaptive_error: Errors,
    pub baseline_error: Errors,
    pub flight_stack_error: Errors,
    /// adaptive/baseline of the final and RMS scalar errors (null: undefined).
    pub final_ratio: Option<f64>,
    pub rms_ratio: Option<f64>,
}

/// One failure as flown.
#[derive(Debug, Clone, Serialize, serde::Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FailureDoc {
    pub rotor: usize,
    pub time: f64,
    /// loss_of_effectiveness, lock_in_place or loss_of_control.
    #[serde(rename = "type")]
    pub kind: String,
    /// loss_of_effectiveness: the delivered fraction.
    pub k: Option<f64>,
    /// lock_in_place: the held thrust (null: the thrust at the failure instant).
    pub value: Option<f64>,
    /// loss_of_control: u0 + amplitude·sin(omega·t + phase) (amplitude null: u0 alone).
    pub u0: Option<f64>,
    pub amplitude: Option<f64>,
    pub omega: Option<f64>,
    pub phase: Option<f64>,
}

/// The plant's parameter mismatch (the controller keeps its design).
#[derive(Debug, Clone, Serialize, serde::Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct OverridesDoc {
    pub mass_scale: f64,
    pub inertia_scale: f64,
    pub cm_scale: f64,
}

/// The reference: 0 until `from`, then one signal per output.
#[derive(Debug, Clone, Serialize, serde::Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ManoeuvreDoc {
    pub from: f64,
    pub outputs: Vec<SignalDoc>,
}

/// One output's reference after `from`.
#[derive(Debug, Clone, Serialize, serde::Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SignalDoc {
    pub output: String,
    /// constant (`value`, 0 for none) or sine (`amplitude`·sin(`omega`·(t − from))).
    pub kind: String,
    pub value: Option<f64>,
    pub amplitude: Option<f64>,
    pub omega: Option<f64>,
}

/// The sensor noise of the run (Gaussian, σ per state group).
#[derive(Debug, Clone, Serialize, serde::Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct NoiseDoc {
    pub noise_seed: u64,
    /// s: every σ is s times the range's largest.
    pub scale: f64,
    pub position: f64,
    pub velocity: f64,
    pub attitude: f64,
    pub rate: f64,
}

/// A worst run with its replay.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct WorstRun {
    /// compensable or control.
    pub group: String,
    pub index: usize,
    pub seed: u64,
    pub reason: WorstReason,
    pub final_ratio: Option<f64>,
    /// The scenario file that flies this run again.
    pub replay: String,
    /// The command that flies it and writes its summary.json (same metrics as here).
    pub command: String,
}

/// One run flown: its draw and its arms' metrics.
struct Flown {
    draw: Draw,
    verdict: VerdictDoc,
    accepted: bool,
    adaptive: Metrics,
    baseline: Metrics,
    flight_stack: Metrics,
}

/// Everything the runs share.
pub(crate) struct Setup<'r> {
    airframe: Airframe,
    sampler: Sampler,
    source: ControllerSource<'r>,
    seed: u64,
    detection_delay: f64,
}

fn input(e: impl std::fmt::Display) -> EngineError {
    EngineError::Input(e.to_string())
}

fn check(req: &CampaignRequest) -> Result<(), EngineError> {
    if !(1..=MAX_RUNS).contains(&req.runs) {
        return Err(input(format!(
            "runs: must lie in 1..={MAX_RUNS} (got {})",
            req.runs
        )));
    }
    if !(0.0..=MAX_DETECTION_DELAY).contains(&req.detection_delay) {
        return Err(input(format!(
            "detection_delay: must lie in [0, {MAX_DETECTION_DELAY}] seconds (got {})",
            req.detection_delay
        )));
    }
    if !(MIN_HORIZON..=MAX_HORIZON).contains(&req.horizon) {
        return Err(input(format!(
            "horizon: must lie in [{MIN_HORIZON}, {MAX_HORIZON}] seconds (got {})",
            req.horizon
        )));
    }
    Ok(())
}

pub(crate) fn setup<'r>(
    req: &CampaignRequest,
    registry: &'r dyn Registry,
) -> Result<Setup<'r>, EngineError> {
    check(req)?;
    let text = crate::input::read_text(&req.model, crate::input::Format::Model)?;
    let airframe = rotorproof_airframe::parse_model(&text)
        .map_err(|e| input(format!("{}: {e}", req.model.display())))?;
    let analysis = analyze(&airframe, default_max_failures(&airframe))
        .map_err(|e| input(format!("{}: {e}", req.model.display())))?;
    let patterns = Patterns::of(&analysis);
    if !patterns.hovers {
        return Err(input(format!(
            "{}: the intact airframe cannot hover (its empty failure pattern is not compensable)",
            req.model.display()
        )));
    }
    let source = ControllerSource::resolve(registry, &req.controller, &req.model, false)?;
    let sampler = Sampler::new(
        &airframe,
        patterns,
        Ranges::DEFAULT,
        req.horizon,
        source.package(),
        Some(req.model.display().to_string()),
    );
    Ok(Setup {
        airframe,
        sampler,
        source,
        seed: req.seed,
        detection_delay: req.detection_delay,
    })
}

/// The draw of run `index` as its scenario file's text and the scenario read back from it.
fn replayable(s: &Setup, index: usize) -> Result<(Draw, String, Scenario), EngineError> {
    let draw = s.sampler.draw(index, run_seed(s.seed, index));
    let text = draw.scenario.to_json();
    let scenario = Scenario::parse(&text)
        .map_err(|e| input(format!("horizon: run {index}'s scenario: {e}")))?;
    Ok((draw, text, scenario))
}

/// Flies `scenario` adaptive, as the baseline and as the flight stack flies the baseline.
fn fly_arms(s: &Setup, scenario: &Scenario) -> Result<Arms, EngineError> {
    let plant = Plant::new(&s.airframe, &scenario.overrides).map_err(input)?;
    let fly = |mut c: Box<dyn rotorproof_sim::Controller>| -> Result<Run, EngineError> {
        rotorproof_sim::simulate(&plant, scenario, c.as_mut(), &mut |_| {})
            .map_err(|e| input(format!("{}: {e}", scenario.name)))
    };
    let stack = FlightStack::new(
        s.source.build(false)?,
        &s.airframe,
        &scenario.failures,
        s.detection_delay,
    );
    Ok(Arms {
        adaptive: fly(s.source.build(true)?)?,
        baseline: fly(s.source.build(false)?)?,
        flight_stack: fly(Box::new(stack))?,
    })
}

fn fly_one(s: &Setup, index: usize) -> Result<Flown, EngineError> {
    let (draw, _, scenario) = replayable(s, index)?;
    let arms = fly_arms(s, &scenario)?;
    let verdict = VerdictDoc::of(
        &label(&s.airframe, &scenario, &arms.adaptive)?,
        &label(&s.airframe, &scenario, &arms.baseline)?,
    );
    Ok(Flown {
        verdict,
        accepted: arms.adaptive.metrics.accepts(&scenario),
        draw,
        adaptive: arms.adaptive.metrics,
        baseline: arms.baseline.metrics,
        flight_stack: arms.flight_stack.metrics,
    })
}

/// The runs `range` of the campaign, in parallel chunks (the progress advances between
/// chunks), as their documents in run order.
pub(crate) fn fly_all(
    s: &Setup,
    range: Range<usize>,
    progress: &dyn Progress,
) -> Result<Vec<CampaignRun>, EngineError> {
    progress.begin("campaign runs", range.len() as u64);
    let chunk = 8 * rayon::current_num_threads().max(1);
    let mut out = Vec::with_capacity(range.len());
    for start in range.clone().step_by(chunk) {
        let end = (start + chunk).min(range.end);
        let flown: Vec<Flown> = (start..end)
            .into_par_iter()
            .map(|i| fly_one(s, i))
            .collect::<Result<_, _>>()?;
        out.extend(flown.iter().map(run_doc));
        progress.advance((end - start) as u64);
    }
    progress.finish();
    Ok(out)
}

/// What the statistics see of a run: all of it is in its document.
fn result(r: &CampaignRun) -> RunResult {
    RunResult {
        index: r.index,
        seed: r.seed,
        control: r.control,
        compensable: r.verdict.compensable,
        min_scale: r.verdict.min_scale,
        failed: !r.failed.is_empty(),
        accepted: r.accepted,
        adaptive: r.adaptive_error.clone(),
        baseline: r.baseline_error.clone(),
        flight_stack: r.flight_stack_error.clone(),
    }
}

fn failure_doc(f: &rotorproof_sim::Failure) -> FailureDoc {
    let mut d = FailureDoc {
        rotor: f.rotor + 1,
        time: f.time,
        kind: String::new(),
        k: None,
        value: None,
        u0: None,
        amplitude: None,
        omega: None,
        phase: None,
    };
    match &f.kind {
        FailureKind::LossOfEffectiveness { k } => {
            d.kind = "loss_of_effectiveness".into();
            d.k = Some(*k);
        }
        FailureKind::LockInPlace { value } => {
            d.kind = "lock_in_place".into();
            d.value = *value;
        }
        FailureKind::LossOfControl { u0, terms } => {
            d.kind = "loss_of_control".into();
            d.u0 = Some(*u0);
            if let Some(t) = terms.first() {
                (d.amplitude, d.omega, d.phase) = (Some(t.amplitude), Some(t.omega), Some(t.phase));
            }
        }
    }
    d
}

fn manoeuvre_doc(s: &Scenario) -> ManoeuvreDoc {
    let seg = s
        .reference
        .segments
        .last()
        .expect("a reference has a segment");
    let outputs = OUTPUT_NAMES
        .iter()
        .zip(&seg.outputs)
        .map(|(name, sig)| {
            let (kind, value, amplitude, omega) = match sig {
                Signal::Const(c) => ("constant", Some(*c), None, None),
                Signal::Sine {
                    amplitude, omega, ..
                } => ("sine", None, Some(*amplitude), Some(*omega)),
                Signal::Ramp { value, .. } => ("ramp", Some(*value), None, None),
            };
            SignalDoc {
                output: name.to_string(),
                kind: kind.into(),
                value,
                amplitude,
                omega,
            }
        })
        .collect();
    ManoeuvreDoc {
        from: seg.from,
        outputs,
    }
}

fn run_doc(f: &Flown) -> CampaignRun {
    use rotorproof_field::OrderedField;
    let s = &f.draw.scenario;
    let (adaptive, baseline) = (Errors::of(&f.adaptive), Errors::of(&f.baseline));
    let n = s.sensor_noise.as_ref().expect("sampled runs have noise");
    let o = &s.overrides;
    CampaignRun {
        index: f.draw.index,
        seed: f.draw.seed,
        control: f.draw.control,
        failed: f.draw.failed.clone(),
        failures: s.failures.iter().map(failure_doc).collect(),
        verdict: f.verdict.clone(),
        plant_overrides: OverridesDoc {
            mass_scale: o.mass_scale.to_f64(),
            inertia_scale: o.inertia_scale.to_f64(),
            cm_scale: o.cm_scale.to_f64(),
        },
        manoeuvre: manoeuvre_doc(s),
        sensor_noise: NoiseDoc {
            noise_seed: n.seed,
            scale: f.draw.noise_scale,
            position: n.position,
            velocity: n.velocity,
            attitude: n.attitude,
            rate: n.rate,
        },
        accepted: f.accepted,
        adaptive: RunMetrics::of(&f.adaptive),
        baseline: RunMetrics::of(&f.baseline),
        flight_stack: RunMetrics::of(&f.flight_stack),
        final_ratio: ratio(adaptive.final_error, baseline.final_error),
        rms_ratio: ratio(adaptive.rms_error, baseline.rms_error),
        adaptive_error: adaptive,
        baseline_error: baseline,
        flight_stack_error: Errors::of(&f.flight_stack),
    }
}

pub(crate) fn settings(req: &CampaignRequest, s: &Setup) -> CampaignSettings {
    let p = s.sampler.patterns();
    let r = s.sampler.ranges();
    let acc = Acceptance {
        bound: r.bound,
        final_error: Some(PerOutput::of(&r.final_error)),
        window: r.window.min(req.horizon),
    };
    CampaignSettings {
        model_file: req.model.display().to_string(),
        controller: s.source.package().to_string(),
        flown: s.source.flown(),
        runs: req.runs,
        seed: req.seed,
        seed_rule:
            "run i's seed is output i (from 0) of SplitMix64 seeded with the campaign seed; \
                    the run's scenario is drawn from a SplitMix64 stream seeded with its run seed"
                .into(),
        horizon: req.horizon,
        detection_delay: req.detection_delay,
        flight_stack_rule: "the frozen baseline; from each failure's time plus the detection \
                            delay on, its command read back as a wrench (C_a·u) and re-allocated \
                            as PX4's allocator does on a detected motor failure: the failed \
                            rotors' columns removed, the minimum-norm pseudo-inverse of the \
                            rest, desaturated with yaw first, thrust shifted, roll/pitch last"
            .into(),
        plant_step: 0.0005,
        record_every: 0.01,
        acceptance: acc,
        error_definition:
            "scalar error = max over outputs of |e_i|, e = y - y_m; final = over the \
                           last acceptance.window seconds (null when unbounded), rms = max over \
                           outputs of RMS(e_i) over the run"
                .into(),
        verdict_rule: "a run is compensable when the plant it flew is: the intact plant and \
                       every failed set as reached hold the mismatched hover wrench strictly \
                       inside what the working rotors give (a loss of effectiveness scales its \
                       rotor's range, a locked rotor adds its held thrust, a loss of control its \
                       signal's range, decided at both ends); exact in Q(sqrt2, sqrt3)"
            .into(),
        ratio_definition: "adaptive / baseline of a scalar error; 1 when both are 0; null when \
                           either run is unbounded or only the baseline's is 0"
            .into(),
        hover_thrust: s.sampler.hover_thrust(),
        max_failures: p.depth,
        compensable_patterns: p.compensable().map(|q| q.failed()).collect(),
        noncompensable_patterns: p.noncompensable().map(|q| q.failed()).collect(),
        ranges: r.clone(),
    }
}

pub(crate) fn write(path: &Path, text: &str) -> Result<(), EngineError> {
    std::fs::write(path, text).map_err(|e| EngineError::io(path, e))
}

/// Writes each worst run's replay file (drawn again from its seed) and names its command.
fn replays(
    req: &CampaignRequest,
    s: &Setup,
    stats: &Statistics,
) -> Result<Vec<WorstRun>, EngineError> {
    let dir = req.out.join("replay");
    let mut out = Vec::new();
    for (group, g) in [
        ("compensable", &stats.compensable),
        ("not_compensable", &stats.not_compensable),
    ] {
        for w in &g.worst {
            std::fs::create_dir_all(&dir).map_err(|e| EngineError::io(&dir, e))?;
            let file = dir.join(format!("run-{}.json", w.index));
            let (draw, text, _) = replayable(s, w.index)?;
            write(&file, &text)?;
            // simulate's gate judges the failed set as stopped rotors, as the sampler did.
            let words = &req.replay;
            let allow = if draw.control {
                format!(" {}", words.allow_noncompensable)
            } else {
                String::new()
            };
            out.push(WorstRun {
                group: group.into(),
                index: w.index,
                seed: w.seed,
                reason: w.reason,
                final_ratio: w.final_ratio,
                replay: file.display().to_string(),
                command: format!(
                    "{} {} {} {} {}{allow}",
                    words.simulate,
                    req.model.display(),
                    file.display(),
                    words.out,
                    dir.join(format!("run-{}", w.index)).display()
                ),
            });
        }
    }
    Ok(out)
}

/// The worst compensable run flown again, recording its samples.
fn worst_flight(s: &Setup, stats: &Statistics) -> Result<Option<WorstFlight>, EngineError> {
    let Some(w) = stats.compensable.worst.first() else {
        return Ok(None);
    };
    let (_, _, scenario) = replayable(s, w.index)?;
    let arms = fly_arms(s, &scenario)?;
    Ok(Some(WorstFlight {
        index: w.index,
        title: scenario.name.clone(),
        rotors: s.airframe.rotor_count(),
        adaptive: arms.adaptive,
        baseline: arms.baseline,
    }))
}

/// Samples, flies and summarises the campaign (the controller looked up in `registry`);
/// writes campaign.json and the replays.
pub fn campaign(
    req: &CampaignRequest,
    registry: &dyn Registry,
    progress: &dyn Progress,
) -> Result<CampaignReport, EngineError> {
    let s = setup(req, registry)?;
    let runs = fly_all(&s, 0..req.runs, progress)?;
    summarise(req, &s, runs)
}

/// The campaign of every run's document, in run order: statistics, replays, the worst
/// flight flown again; writes campaign.json and the replays.
pub(crate) fn summarise(
    req: &CampaignRequest,
    s: &Setup,
    runs: Vec<CampaignRun>,
) -> Result<CampaignReport, EngineError> {
    let results: Vec<RunResult> = runs.iter().map(result).collect();
    let stats = statistics(&results);
    std::fs::create_dir_all(&req.out).map_err(|e| EngineError::io(&req.out, e))?;
    let worst = replays(req, s, &stats)?;
    let bounded = stats.compensable.bounded == stats.compensable.runs;
    let worst_flight = worst_flight(s, &stats)?;
    let document = CampaignDocument {
        settings: settings(req, s),
        runs,
        statistics: stats,
        worst,
        all_compensable_bounded: bounded,
    };
    let json = serde_json::to_string_pretty(&document).map_err(input)? + "\n";
    write(&req.out.join("campaign.json"), &json)?;
    Ok(CampaignReport {
        document,
        outcome: Outcome::of(bounded),
        worst_flight,
    })
}

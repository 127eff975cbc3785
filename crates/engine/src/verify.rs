//! `verify`: load an airframe, decide every failure pattern, analyse the
//! envelope, check the model's stated expectations (and prove a stated K_p
//! sign pattern over the `prove` families), and describe it all as one
//! serde document.
//!
//! The document's structs list their fields in alphabetical order: the JSON
//! is byte-identical to the one the binary used to assemble with `json!`
//! (whose maps were sorted), so consumers diffing outputs see no change.

use crate::input::{Format, read_text};
use crate::{EngineError, KfConvention, Outcome, Progress, Source};
use rayon::prelude::*;
use rotorproof_airframe::{Airframe, builtin, parse_model};
use rotorproof_design::{
    Compensation, ConditionReport, ResolvedAngle, analyze_envelope, compensate_envelope,
    thrust_lag_compensator,
};
use rotorproof_failures::{
    DistributorCheck, FailureAnalysis, Lattice, Outputs, Pattern, PatternVerdict, Policy,
    Threshold, Unreachable, allocation, analyze, analyze_outputs, check_distributor,
    default_max_failures, hover_failure, is_valid_fraction, sign_pattern,
};
use rotorproof_field::{OrderedField, Q, Q23};
use rotorproof_matrix::Matrix;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// What `verify` is asked.
#[derive(Debug, Clone, PartialEq)]
pub struct VerifyRequest {
    pub source: Source,
    /// Patterns of up to K failed rotors; `None`: n − 4.
    pub max_failures: Option<usize>,
    /// Per-rotor thrust limit in N overriding the model's (announced in the notes).
    pub f_max: Option<Q>,
    /// Reversible motors: f_min = −FRAC·f_max on every rotor (PX4's
    /// CA_REV_THR_FRAC), applied after `f_max`.
    pub reversible: Option<Q>,
    /// Include Λ_σ of every compensable pattern in the document.
    pub allocations: bool,
    /// Include the lock-in-place intervals and boxes.
    pub lock_in_place: bool,
    /// Decide every single failure under this flight-stack failure policy.
    pub policy: Option<crate::policy::PolicyRequest>,
    pub kf_convention: KfConvention,
}

impl VerifyRequest {
    /// The defaults of `rotorproof verify SOURCE`.
    pub fn new(source: Source) -> VerifyRequest {
        VerifyRequest {
            source,
            max_failures: None,
            f_max: None,
            reversible: None,
            allocations: false,
            lock_in_place: false,
            policy: None,
            kf_convention: KfConvention::Moving,
        }
    }
}

/// Everything `verify` found: the analyses (for renderers that need exact
/// values) and the [`VerifyDocument`] they serialize to (`verify --json`).
#[derive(Serialize, schemars::JsonSchema)]
pub struct VerifyReport {
    /// `Ok` when the aircraft hovers, every envelope condition is feasible and
    /// every stated expectation holds; else `Failed`.
    #[serde(skip)]
    pub outcome: Outcome,
    #[serde(skip)]
    pub airframe: Airframe,
    /// "built-in", or the model file as given.
    #[serde(skip)]
    pub source: String,
    #[serde(skip)]
    pub analysis: FailureAnalysis,
    #[serde(skip)]
    pub lattice: Lattice,
    /// Why the aircraft cannot hover with every rotor working (`lattice.hovers`
    /// false); `None` when it hovers.
    #[serde(skip)]
    pub hover_failure: Option<Unreachable>,
    #[serde(skip)]
    pub distributor: Option<DistributorCheck>,
    /// The MRAC design conditions at every condition of the envelope.
    #[serde(skip)]
    pub conditions: Vec<ConditionReport>,
    /// W_c = diag(1/(s+2)², 1, 1, 1) across the envelope; `None` without conditions.
    #[serde(skip)]
    pub compensation: Option<Compensation>,
    /// Stated expectations the mathematics contradicts (with the proof's).
    #[serde(skip)]
    pub broken_expectations: Vec<String>,
    #[serde(skip)]
    pub notes: Vec<String>,
    #[serde(skip)]
    pub kf_convention: KfConvention,
    /// The JSON of `verify --json`.
    #[serde(flatten)]
    pub document: VerifyDocument,
}

impl VerifyReport {
    /// Computes every pattern's exact threshold text, in parallel (serializing
    /// would compute them one by one).
    pub fn resolve_exact(&self) {
        let full = self.document.failures.patterns.par_iter();
        let free = self
            .document
            .yaw_free
            .patterns
            .par_iter()
            .map(|p| &p.verdict);
        full.chain(free).for_each(|p| {
            if let Some(t) = &p.min_thrust_to_weight {
                t.get();
            }
        });
    }

    /// The verdict is honest only for an aircraft that hovers and can be at
    /// every envelope condition; otherwise `verify` fails.
    pub fn flyable(&self) -> bool {
        self.lattice.hovers && self.conditions.iter().all(ConditionReport::feasible)
    }

    /// "cannot hover: …" for an aircraft that cannot hover with every rotor working.
    pub fn hover_line(&self) -> Option<String> {
        self.document.hover_failure.clone()
    }
}

/// The output of `verify --json` (docs/verify-output.md: "What `verify` reports").
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct VerifyDocument {
    pub airframe: AirframeDoc,
    /// W_c = diag(1/(s+2)², 1, 1, 1) across the envelope; null without conditions.
    pub compensation: Option<CompensationDoc>,
    pub conditions: Vec<ConditionDoc>,
    /// The distributor C_d against every compensable pattern; null when C_a has rank < 4.
    pub distributor: Option<DistributorDoc>,
    pub effectiveness: EffectivenessDoc,
    pub expectations: ExpectationsDoc,
    pub failures: FailuresDoc,
    /// "cannot hover: …; no failure analysis applies" (with why), or null.
    pub hover_failure: Option<String>,
    pub hovers: bool,
    /// Failed rotors locked at a thrust rather than stopped (only when asked for).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lock_in_place: Option<crate::lock_in_place::LockInPlaceDoc>,
    pub notes: Vec<String>,
    /// Every single failure under a flight-stack policy (only when asked for).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub policy: Option<crate::policy::PolicyDoc>,
    /// How the decisions were made: the interval filter and its exact fallbacks.
    pub stats: StatsDoc,
    /// What thrust-to-weight survives k failures, and what the model's motors survive.
    pub survival: SurvivalDoc,
    /// The same patterns with yaw given up (decided also when all four
    /// outputs cannot be held without failures).
    pub yaw_free: crate::yaw_free::YawFreeDoc,
}

/// "cannot hover: WHY", for an aircraft whose intact pattern is not compensable.
pub(crate) fn cannot_hover(hover_failure: Option<&Unreachable>) -> String {
    let why = hover_failure.map_or(
        "the hover wrench is not inside what the rotors can produce".into(),
        ToString::to_string,
    );
    format!("cannot hover: {why}")
}

/// Counters of the filtered failure analysis (the same on every machine and
/// for every `--jobs`: they count decisions, not time).
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct StatsDoc {
    /// Decisions (the facet attaining a threshold, an ACAI's sign) settled by
    /// interval arithmetic alone.
    pub filtered: u64,
    /// Decisions the intervals could not settle, made in exact arithmetic
    /// (exact ties between facets; distances exactly 0 or too close to 0).
    pub exact_fallbacks: u64,
    /// Patterns decided "not compensable at any motor size" because a subset
    /// of their failed rotors already is (each pattern's `by_subset`).
    pub by_subset: u64,
    /// Signs of the distributor table's minors the intervals could not
    /// settle, computed exactly (0 without a distributor).
    pub distributor_exact_fallbacks: u64,
}

/// The designer's summary: the exact least thrust-to-weight n·max f_max/(m·g)
/// (motor ranges scaled together) at which every pattern of at most k failed
/// rotors is compensable, and the depth the model's own motors survive.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct SurvivalDoc {
    /// k = 0 ..= max_failures.
    pub any: Vec<SurvivalRow>,
    /// The model's own n·max f_max/(m·g); null without a thrust limit.
    pub model_thrust_to_weight: Option<ExactValue>,
    /// Which of its inputs ("mass", "f_max") an importer took from its defaults.
    pub model_thrust_to_weight_defaults: Vec<String>,
    /// The most failures k such that every pattern of at most k failed rotors
    /// is compensable with the model's motors; null when it cannot hover.
    pub survives: Option<usize>,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct SurvivalRow {
    pub failures: usize,
    /// Compensable for every pattern of at most `failures` failed rotors iff the
    /// thrust-to-weight exceeds this; null: never (at no motor size).
    pub min_thrust_to_weight: Option<ExactValue>,
}

/// A rotor's thrust range in N (exact decimal text).
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct ThrustRangeDoc {
    pub f_max: String,
    pub f_min: String,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct AirframeDoc {
    /// Spins from rotor 1 (`P`, `N`).
    pub arrangement: String,
    /// The thrust limit in N common to every rotor (exact decimal text), or
    /// null (none, or rotors differ: see `thrust_ranges`).
    pub f_max: Option<String>,
    pub g: String,
    pub mass: String,
    pub name: String,
    pub resolution_note: Option<String>,
    /// The dissertation name the arrangement was resolved from, or null.
    pub resolved_from: Option<String>,
    pub rotors: usize,
    /// "built-in", or the model file.
    pub source: String,
    /// Each rotor's [f_min, f_max] when they differ between rotors or some
    /// motor reverses; else null.
    pub thrust_ranges: Option<Vec<ThrustRangeDoc>>,
}

/// An element of Q(√2, √3): exact text and the nearest double.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct ExactValue {
    pub exact: String,
    pub value: f64,
}

impl ExactValue {
    pub fn of(x: &Q23) -> ExactValue {
        ExactValue {
            exact: x.to_string(),
            value: x.to_f64(),
        }
    }
}

/// A pattern's threshold in the document: serialized as an [`ExactValue`],
/// whose canonical text (one inverse in Q(√2,√3), long for irregular frames)
/// is computed when first asked for, so that a report rendered as tables does
/// not pay for 65,000 of them. [`VerifyReport::resolve_exact`] computes them
/// all in parallel before serializing.
#[derive(Debug, Clone)]
pub struct LazyExact {
    threshold: Threshold,
    value: std::sync::OnceLock<ExactValue>,
}

impl LazyExact {
    fn new(threshold: &Threshold) -> LazyExact {
        LazyExact {
            threshold: threshold.clone(),
            value: std::sync::OnceLock::new(),
        }
    }

    /// The exact text and the nearest double.
    pub fn get(&self) -> &ExactValue {
        self.value
            .get_or_init(|| ExactValue::of(&self.threshold.value()))
    }
}

impl Serialize for LazyExact {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.get().serialize(s)
    }
}

/// Rationals: exact texts and the nearest doubles.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct ExactList {
    pub exact: Vec<String>,
    pub value: Vec<f64>,
}

impl ExactList {
    fn of(xs: &[Q]) -> ExactList {
        ExactList {
            exact: xs.iter().map(Q::to_string).collect(),
            value: xs.iter().map(Q::to_f64).collect(),
        }
    }
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct EffectivenessDoc {
    /// C_a, exact, rows as named in `rows`, a column per rotor.
    pub matrix: Vec<Vec<String>>,
    pub rows: Vec<String>,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct FailuresDoc {
    /// Null when the aircraft cannot hover.
    pub closed_under_subsets: Option<bool>,
    /// Compensable patterns by number of failed rotors.
    pub counts: BTreeMap<String, usize>,
    pub longest_safe_sequence: Option<Vec<usize>>,
    pub max_failures: usize,
    pub minimal_uncompensable: Vec<Vec<usize>>,
    pub patterns: Vec<PatternDoc>,
    pub tolerates_any: Option<usize>,
}

/// One failure pattern's verdict.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct PatternDoc {
    pub acai: f64,
    /// Λ_σ (with `--allocations`, compensable patterns only; null when it
    /// does not exist).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub allocation: Option<Option<Vec<Vec<String>>>>,
    pub compensable: bool,
    pub compensable_unlimited: bool,
    /// The failed rotors, from 1.
    pub failed: Vec<usize>,
    /// The least n·f_max/(m·g) above which the pattern is compensable.
    #[schemars(with = "Option<ExactValue>")]
    pub min_thrust_to_weight: Option<LazyExact>,
    pub rank: usize,
    /// Set when the pattern was decided not compensable at any motor size by
    /// monotonicity: these failed rotors (a subset) already are not.
    pub by_subset: Option<Vec<usize>>,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct DistributorDoc {
    pub matrix: Vec<Vec<String>>,
    pub right_inverse: bool,
    pub rows: Vec<DistributorRowDoc>,
    /// "model" or "minimum-norm right inverse of C_a".
    pub source: String,
    /// Null without a compensable pattern (vacuous, not true).
    pub uniform_signs: Option<bool>,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct DistributorRowDoc {
    /// det(C_a(I − σ)·C_d).
    pub det: ExactValue,
    pub failed: Vec<usize>,
    /// Leading principal minors of K_p·C_a(I − σ)·C_d at hover.
    pub minor_signs: String,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct ExpectationsDoc {
    pub broken: Vec<String>,
}

/// (A1)–(A4) of the linearization at a condition.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct AssumptionsDoc {
    #[serde(rename = "A1_minimum_phase")]
    pub a1_minimum_phase: bool,
    #[serde(rename = "A2_detectable")]
    pub a2_detectable: bool,
    #[serde(rename = "A2_stabilizable")]
    pub a2_stabilizable: bool,
    #[serde(rename = "A3_full_rank")]
    pub a3_full_rank: bool,
    #[serde(rename = "A4_minors_nonzero")]
    pub a4_minors_nonzero: bool,
}

/// One envelope condition.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct ConditionDoc {
    pub all_assumptions_hold: bool,
    pub assumptions: AssumptionsDoc,
    pub distributor: Option<ConditionDistributorDoc>,
    pub feasible: bool,
    pub infeasible_reason: Option<String>,
    pub interactor: Vec<Vec<String>>,
    pub interactor_diagonal: bool,
    pub interactor_error: Option<String>,
    pub interactor_row_degrees: Vec<usize>,
    pub kind: String,
    pub kp: KpDoc,
    pub kp_minor_signs: String,
    pub kp_minors: ExactList,
    pub name: String,
    pub nominal: Option<NominalDoc>,
    pub notes: Vec<String>,
    pub operating_point: OperatingPointDoc,
    pub outputs: Vec<String>,
    pub trim: TrimDoc,
    pub zero_polynomial: String,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct ConditionDistributorDoc {
    pub interactor_diagonal: bool,
    pub kp_minor_signs: String,
    pub right_inverse: bool,
    pub same_interactor: bool,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct KpDoc {
    pub exact: Vec<Vec<String>>,
    pub value: Vec<Vec<f64>>,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct NominalDoc {
    pub closed_loop_is_reference_model: bool,
    pub ds_signs: String,
    /// k_f* of the convention `kf_convention`; null with a pole at 0.
    pub kf: Option<Vec<String>>,
    pub kf_convention: String,
    pub kr: Vec<Vec<String>>,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct OperatingPointDoc {
    pub angles: AnglesDoc,
    /// (ẋ_E, ẏ_E, ż_E) in m/s.
    pub velocity: ExactList,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct AnglesDoc {
    pub phi: AngleDoc,
    pub psi: AngleDoc,
    pub theta: AngleDoc,
}

/// An angle as analysed: t = tan(α/2) exact, and whether it is the one asked for.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct AngleDoc {
    pub degrees: f64,
    pub exact: bool,
    pub half_tan: String,
    pub radians: f64,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct TrimDoc {
    pub inputs: Vec<String>,
    /// C_d·u_o, or null without a distributor.
    pub rotor_thrusts: Option<Vec<String>>,
    pub u: ExactList,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct CompensationDoc {
    pub compensator: Vec<String>,
    pub conditions: Vec<CompensatedDoc>,
    pub uniform_diagonal: bool,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct CompensatedDoc {
    pub interactor: Vec<Vec<String>>,
    pub interactor_diagonal: bool,
    pub kpc: KpcDoc,
    pub kpc_minor_signs: String,
    pub name: String,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct KpcDoc {
    pub exact: Vec<Vec<String>>,
}

/// The airframe and where it came from ("built-in", or the file as given).
pub fn load(source: &Source) -> Result<(Airframe, String), EngineError> {
    match source {
        Source::Builtin { frame, arrangement } => builtin(frame, arrangement)
            .map(|a| (a, "built-in".to_string()))
            .map_err(EngineError::input),
        Source::File(path) => {
            let shown = path.display().to_string();
            let text = read_text(path, Format::Model)?;
            parse_model(&text)
                .map(|a| (a, shown.clone()))
                .map_err(|e| EngineError::Input(format!("{shown}: {e}")))
        }
    }
}

/// A model file's airframe.
pub(crate) fn load_file(path: &std::path::Path) -> Result<Airframe, EngineError> {
    load(&Source::File(PathBuf::from(path))).map(|(a, _)| a)
}

/// Runs `verify`.
pub fn verify(req: &VerifyRequest, progress: &dyn Progress) -> Result<VerifyReport, EngineError> {
    let (mut airframe, source) = load(&req.source)?;
    let mut notes = Vec::new();
    if let Some(alias) = &airframe.resolved_from {
        notes.push(format!(
            "note: '{}' resolved to {}: {}",
            alias.written,
            airframe.arrangement(),
            alias.note
        ));
    }
    if let Some(f) = &req.f_max {
        notes.push(format!(
            "note: thrust limit f_max = {f} N per rotor on every rotor (requested)"
        ));
    }
    if let Some(r) = &req.reversible {
        notes.push(format!(
            "note: reversible motors (requested): f_min = -{} * f_max on every rotor",
            r.to_decimal_string()
        ));
    }
    airframe
        .set_thrust_range(req.f_max.as_ref(), req.reversible.as_ref())
        .map_err(|e| {
            let field = if req.reversible.is_some() {
                "reversible"
            } else {
                "f_max"
            };
            EngineError::Input(format!("{field}: {}", e.0))
        })?;
    let max_failures = req
        .max_failures
        .unwrap_or_else(|| default_max_failures(&airframe));
    // The failures crate decides the patterns in one call: the task is one step.
    progress.begin("deciding the failure patterns", 1);
    let analysis = analyze(&airframe, max_failures).map_err(EngineError::input)?;
    let yaw_free =
        analyze_outputs(&airframe, max_failures, Outputs::YawFree).map_err(EngineError::input)?;
    progress.advance(1);
    if let Some(Policy::ReverseOpposite { fraction }) = req.policy.as_ref().map(|p| &p.policy)
        && !is_valid_fraction(fraction)
    {
        return Err(EngineError::Input(format!(
            "policy: the reverse fraction must lie in (0, 1] (got {})",
            fraction.to_decimal_string()
        )));
    }
    let lattice = Lattice::new(&analysis);
    let hover_failure = hover_failure(&airframe, &analysis);
    let distributor = check_distributor(&airframe, &analysis);
    progress.begin("analysing the envelope's conditions", 2);
    let conditions =
        analyze_envelope(&airframe).map_err(|e| EngineError::Input(format!("{source}: {e}")))?;
    progress.advance(1);
    let compensation = if conditions.is_empty() {
        None
    } else {
        Some(
            compensate_envelope(&conditions, &thrust_lag_compensator())
                .map_err(|e| EngineError::Input(format!("{source}: {e}")))?,
        )
    };
    progress.advance(1);
    let mut broken_expectations = check_expectations(&airframe, &analysis, &lattice);
    broken_expectations.extend(check_envelope_expectations(&airframe, &conditions));
    // A stated sign pattern must also be proved over the families of `prove`
    // (which are operating conditions only of an aircraft that hovers).
    if lattice.hovers {
        broken_expectations.extend(crate::prove::proof_expectations(&airframe, progress)?);
    } else {
        broken_expectations.extend(unflyable_proof(&airframe));
    }
    progress.finish();
    let mut report = VerifyReport {
        outcome: Outcome::Ok,
        document: document(
            &airframe,
            &source,
            &analysis,
            &yaw_free,
            &lattice,
            hover_failure.as_ref(),
            distributor.as_ref(),
            &conditions,
            compensation.as_ref(),
            &broken_expectations,
            &notes,
            req,
        ),
        airframe,
        source,
        analysis,
        lattice,
        hover_failure,
        distributor,
        conditions,
        compensation,
        broken_expectations,
        notes,
        kf_convention: req.kf_convention,
    };
    report.outcome = Outcome::of(report.broken_expectations.is_empty() && report.flyable());
    Ok(report)
}

/// `{1,4} {2,5}`, or "none".
pub fn sets(sets: &[Vec<usize>]) -> String {
    let s: Vec<String> = sets
        .iter()
        .map(|r| Pattern::from_failed(r).to_string())
        .collect();
    if s.is_empty() {
        "none".into()
    } else {
        s.join(" ")
    }
}

/// The envelope's stated signs and verdicts against every condition.
fn check_envelope_expectations(a: &Airframe, conditions: &[ConditionReport]) -> Vec<String> {
    let want = &a.envelope.expect;
    let mut broken = Vec::new();
    for c in conditions {
        if let Some(signs) = &want.kp_minor_signs
            && c.minor_signs != *signs
        {
            broken.push(format!(
                "expected K_p minor signs {signs} at '{}', found {}",
                c.name, c.minor_signs
            ));
        }
        if let Some(hold) = want.assumptions_hold
            && c.assumptions.all_hold() != hold
        {
            let failing: Vec<&str> = c
                .assumptions
                .named()
                .iter()
                .filter(|(_, v)| !v)
                .map(|(k, _)| *k)
                .collect();
            let failing = if failing.is_empty() {
                None
            } else {
                Some(format!("{} fail", failing.join(", ")))
            };
            let found = match (&c.infeasible, failing) {
                (None, None) => "all hold".to_string(),
                (None, Some(f)) => f,
                (Some(why), None) => format!("the trim infeasible ({why})"),
                (Some(why), Some(f)) => format!("the trim infeasible ({why}) and {f}"),
            };
            broken.push(format!(
                "expected (A1)-(A4) {} at '{}', found {found}",
                if hold { "to hold" } else { "to fail" },
                c.name
            ));
        }
    }
    broken
}

/// The model's stated counts and minimal sets against what was proved.
fn check_expectations(a: &Airframe, analysis: &FailureAnalysis, lattice: &Lattice) -> Vec<String> {
    let counts: BTreeMap<usize, usize> = analysis.counts().into_iter().collect();
    let mut broken = Vec::new();
    for (&k, &want) in &a.expect.compensable_counts {
        match counts.get(&k) {
            Some(&got) if got == want => {}
            Some(&got) => broken.push(format!(
                "expected {want} compensable patterns with {k} failed rotors, found {got}"
            )),
            None => broken.push(format!(
                "expected counts for {k} failed rotors, but only patterns up to {} failures were analysed",
                analysis.max_failures
            )),
        }
    }
    if let Some(want) = &a.expect.minimal_uncompensable {
        let mut got: Vec<Vec<usize>> = lattice
            .minimal_uncompensable
            .iter()
            .map(|p| p.failed())
            .collect();
        let mut want = want.clone();
        got.sort();
        want.sort();
        if got != want {
            broken.push(format!(
                "expected minimal non-compensable sets {}, found {}",
                sets(&want),
                sets(&got)
            ));
        }
    }
    broken
}

/// For a model stating `envelope.expect.kp_minor_signs` whose aircraft cannot
/// hover: the proof over the hover and cruise families is not attempted, since
/// those are no operating conditions of it; the expectation is not met.
fn unflyable_proof(a: &Airframe) -> Vec<String> {
    a.envelope.expect.kp_minor_signs.iter().map(|signs| {
        format!("expected K_p minor signs {signs} not proved over the hover and cruise families: the aircraft cannot hover, so they are not operating conditions (rotorproof prove)")
    }).collect()
}

fn matrix_doc(m: &Matrix<Q23>) -> Vec<Vec<String>> {
    (0..m.rows())
        .map(|i| (0..m.cols()).map(|j| m[(i, j)].to_string()).collect())
        .collect()
}

pub(crate) fn pattern_doc(v: &PatternVerdict, ca: &Matrix<Q23>, allocations: bool) -> PatternDoc {
    PatternDoc {
        acai: v.acai,
        allocation: (allocations && v.compensable)
            .then(|| allocation(ca, v.pattern).map(|m| matrix_doc(&m))),
        compensable: v.compensable,
        compensable_unlimited: v.compensable_unlimited,
        failed: v.pattern.failed(),
        min_thrust_to_weight: v.min_thrust_to_weight.as_ref().map(LazyExact::new),
        rank: v.rank,
        by_subset: v.by_subset.map(|p| p.failed()),
    }
}

fn angle_doc(a: &ResolvedAngle) -> AngleDoc {
    AngleDoc {
        degrees: a.degrees(),
        exact: a.exact,
        half_tan: a.half_tan.to_string(),
        radians: a.radians(),
    }
}

fn condition_doc(c: &ConditionReport, kf: KfConvention) -> ConditionDoc {
    let [phi, theta, psi] = &c.attitude;
    let a = &c.assumptions;
    ConditionDoc {
        all_assumptions_hold: a.all_hold(),
        assumptions: AssumptionsDoc {
            a1_minimum_phase: a.minimum_phase,
            a2_detectable: a.detectable,
            a2_stabilizable: a.stabilizable,
            a3_full_rank: a.full_rank,
            a4_minors_nonzero: a.minors_nonzero,
        },
        distributor: c.distributor.as_ref().map(|d| ConditionDistributorDoc {
            interactor_diagonal: d.diagonal,
            kp_minor_signs: d.kp_minor_signs.clone(),
            right_inverse: d.right_inverse,
            same_interactor: d.same_interactor,
        }),
        feasible: c.feasible(),
        infeasible_reason: c.infeasible.as_ref().map(ToString::to_string),
        interactor: c.interactor_strings.clone(),
        interactor_diagonal: c.diagonal(),
        interactor_error: c.interactor_error.clone(),
        interactor_row_degrees: c.row_degrees(),
        kind: c.kind.to_string(),
        kp: KpDoc {
            exact: c.kp_exact.clone(),
            value: c.kp_value.clone(),
        },
        kp_minor_signs: c.minor_signs.clone(),
        kp_minors: ExactList::of(&c.minors),
        name: c.name.clone(),
        nominal: c.nominal.as_ref().map(|n| NominalDoc {
            closed_loop_is_reference_model: n.closed_loop_is_reference_model,
            ds_signs: n.ds_signs.clone(),
            kf: match kf {
                KfConvention::Moving => n.kf_exact.clone(),
                KfConvention::Text => n.kf_text_exact.clone(),
            },
            kf_convention: kf.name().to_string(),
            kr: n.kr_exact.clone(),
        }),
        notes: c.notes.clone(),
        operating_point: OperatingPointDoc {
            angles: AnglesDoc {
                phi: angle_doc(phi),
                psi: angle_doc(psi),
                theta: angle_doc(theta),
            },
            velocity: ExactList::of(&c.velocity),
        },
        outputs: c.output_names.clone(),
        trim: TrimDoc {
            inputs: c.input_names.clone(),
            rotor_thrusts: c
                .rotor_thrusts
                .as_ref()
                .map(|f| f.iter().map(ToString::to_string).collect()),
            u: ExactList::of(&c.trim_inputs),
        },
        zero_polynomial: c.zero_polynomial.to_string(),
    }
}

fn compensation_doc(c: &Compensation) -> CompensationDoc {
    CompensationDoc {
        compensator: c.compensator.clone(),
        conditions: c
            .conditions
            .iter()
            .map(|k| CompensatedDoc {
                interactor: k.interactor_strings.clone(),
                interactor_diagonal: k.diagonal,
                kpc: KpcDoc {
                    exact: k.kpc_exact.clone(),
                },
                kpc_minor_signs: k.kpc_minor_signs.clone(),
                name: k.name.clone(),
            })
            .collect(),
        uniform_diagonal: c.uniform_diagonal,
    }
}

#[allow(clippy::too_many_arguments)]
fn document(
    a: &Airframe,
    source: &str,
    analysis: &FailureAnalysis,
    yaw_free: &FailureAnalysis,
    lattice: &Lattice,
    hover_failure: Option<&Unreachable>,
    distributor: Option<&DistributorCheck>,
    conditions: &[ConditionReport],
    compensation: Option<&Compensation>,
    broken: &[String],
    notes: &[String],
    req: &VerifyRequest,
) -> VerifyDocument {
    let ca = a.effectiveness();
    let hover_line = (!lattice.hovers).then(|| {
        format!(
            "{}; no failure analysis applies",
            cannot_hover(hover_failure)
        )
    });
    VerifyDocument {
        airframe: AirframeDoc {
            arrangement: a.arrangement(),
            f_max: a.uniform_f_max().map(Q::to_decimal_string),
            g: a.g.to_decimal_string(),
            mass: a.mass.to_decimal_string(),
            name: a.name.clone(),
            resolution_note: a.resolved_from.as_ref().map(|r| r.note.clone()),
            resolved_from: a.resolved_from.as_ref().map(|r| r.written.clone()),
            rotors: a.rotor_count(),
            source: source.to_string(),
            thrust_ranges: a.has_per_rotor_limits().then(|| {
                a.rotors
                    .iter()
                    .map(|r| ThrustRangeDoc {
                        f_max: r
                            .f_max
                            .as_ref()
                            .map_or_else(String::new, Q::to_decimal_string),
                        f_min: r.f_min.to_decimal_string(),
                    })
                    .collect()
            }),
        },
        compensation: compensation.map(compensation_doc),
        conditions: conditions
            .iter()
            .map(|c| condition_doc(c, req.kf_convention))
            .collect(),
        distributor: distributor.map(|d| DistributorDoc {
            matrix: matrix_doc(&d.distributor),
            right_inverse: d.right_inverse,
            rows: d
                .rows
                .iter()
                .map(|r| DistributorRowDoc {
                    det: ExactValue::of(&r.det),
                    failed: r.pattern.failed(),
                    minor_signs: sign_pattern(&r.minor_signs),
                })
                .collect(),
            source: if a.distributor.is_some() {
                "model"
            } else {
                "minimum-norm right inverse of C_a"
            }
            .to_string(),
            uniform_signs: (!d.rows.is_empty()).then_some(d.uniform_signs),
        }),
        effectiveness: EffectivenessDoc {
            matrix: matrix_doc(&ca),
            rows: rotorproof_airframe::WRENCH_ROWS_4
                .iter()
                .map(|r| r.to_string())
                .collect(),
        },
        expectations: ExpectationsDoc {
            broken: broken.to_vec(),
        },
        failures: FailuresDoc {
            closed_under_subsets: lattice.closed_under_subsets,
            counts: analysis
                .counts()
                .into_iter()
                .map(|(k, c)| (k.to_string(), c))
                .collect(),
            longest_safe_sequence: lattice.longest_safe_sequence.map(|p| p.failed()),
            max_failures: analysis.max_failures,
            minimal_uncompensable: lattice
                .minimal_uncompensable
                .iter()
                .map(|p| p.failed())
                .collect(),
            patterns: analysis
                .verdicts
                .iter()
                .map(|p| pattern_doc(p, &ca, req.allocations))
                .collect(),
            tolerates_any: lattice.tolerates_any,
        },
        hover_failure: hover_line,
        hovers: lattice.hovers,
        lock_in_place: (req.lock_in_place && lattice.hovers)
            .then(|| crate::lock_in_place::lock_in_place_doc(a, analysis)),
        notes: notes.to_vec(),
        policy: req.policy.as_ref().map(|p| crate::policy::policy_doc(a, p)),
        stats: StatsDoc {
            filtered: analysis.stats.filtered,
            exact_fallbacks: analysis.stats.exact_fallbacks,
            by_subset: analysis.stats.by_subset,
            distributor_exact_fallbacks: distributor.map_or(0, |d| d.exact_fallbacks as u64),
        },
        survival: survival_doc(a, analysis),
        yaw_free: crate::yaw_free::yaw_free_doc(a, analysis, yaw_free),
    }
}

pub(crate) fn survival_doc(a: &Airframe, analysis: &FailureAnalysis) -> SurvivalDoc {
    let s = analysis.survival();
    SurvivalDoc {
        any: s
            .thresholds
            .iter()
            .enumerate()
            .map(|(k, t)| SurvivalRow {
                failures: k,
                min_thrust_to_weight: t.as_ref().map(ExactValue::of),
            })
            .collect(),
        model_thrust_to_weight: model_thrust_to_weight(a).as_ref().map(ExactValue::of),
        model_thrust_to_weight_defaults: crate::import::defaulted_inputs(&a.description)
            .into_iter()
            .map(String::from)
            .collect(),
        survives: s.survives,
    }
}

/// The model's n·max f_max/(m·g), or `None` without a thrust limit.
pub fn model_thrust_to_weight(a: &Airframe) -> Option<Q23> {
    let top = a.largest_f_max()?;
    Some(Q23::from(
        top * Q::from(a.rotor_count() as i64) / (a.mass.clone() * a.g.clone()),
    ))
}

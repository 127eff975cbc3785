//! `verify`: load an airframe, decide every failure pattern, analyse the
//! envelope, check the model's stated expectations (and prove a stated K_p
//! sign pattern over the `prove` families), and describe it all as one
//! serde document.
//!
//! The document holds everything the text tables show (the binary renders
//! them from it alone); its structs list their fields in alphabetical order,
//! so the JSON's keys are sorted. What the analyses found in their own types
//! stays inside the engine ([`Findings`], for the page of `report`).

use crate::exact::{ExactList, ExactValue};
use crate::input::load;
use crate::patterns::{
    PatternDoc, SurvivalDoc, TallyDoc, cannot_hover, matrix_doc, pattern_doc, sets, survival_doc,
};
use crate::{EngineError, KfConvention, Outcome, Progress, Source};
use rayon::prelude::*;
use rotorproof_airframe::Airframe;
use rotorproof_design::{
    Compensation, ConditionReport, ResolvedAngle, analyze_envelope, compensate_envelope,
    thrust_lag_compensator,
};
use rotorproof_failures::{
    DistributorCheck, FailureAnalysis, Lattice, Outputs, Policy, Unreachable, analyze,
    analyze_outputs, check_distributor, default_max_failures, hover_failure, is_valid_fraction,
    sign_pattern,
};
use rotorproof_field::{OrderedField, Q, Q23};
use rotorproof_matrix::Matrix;
use serde::Serialize;
use std::collections::BTreeMap;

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

/// What `verify` found: the [`VerifyDocument`] (`verify --json`, and all the
/// text tables show) and the verdict drawn from it.
#[derive(Serialize, schemars::JsonSchema)]
pub struct VerifyReport {
    /// `Ok` when the aircraft hovers, every envelope condition is feasible and
    /// every stated expectation holds; else `Failed` ([`VerifyDocument::outcome`]).
    #[serde(skip)]
    pub outcome: Outcome,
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
}

impl VerifyDocument {
    /// The verdict is honest only for an aircraft that hovers and can be at
    /// every envelope condition, and `verify` holds a model to what it states.
    pub fn outcome(&self) -> Outcome {
        let flyable = self.hovers && self.conditions.iter().all(|c| c.feasible);
        Outcome::of(flyable && self.expectations.broken.is_empty())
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
    /// How many of `conditions` the rotors cannot hold (not `feasible`).
    pub infeasible_conditions: usize,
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

/// A rotor's thrust range in N (exact decimal text).
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct ThrustRangeDoc {
    pub f_max: String,
    pub f_min: String,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct AirframeDoc {
    /// Each rotor's arm angle from x_B, counter-clockwise, in degrees in
    /// [0, 360), rotor 1 first (doubles: display only).
    pub arm_degrees: Vec<f64>,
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
    /// Analysed and compensable patterns by number of failed rotors, k = 0 ..= max_failures.
    pub tallies: Vec<TallyDoc>,
    pub tolerates_any: Option<usize>,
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
    /// `kf` with its decimal texts and doubles; null where `kf` is.
    pub kf_values: Option<ExactList>,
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
    /// The rotors whose thrust in `rotor_thrusts` lies outside their [f_min, f_max].
    pub outside_range: Vec<RotorThrustDoc>,
    /// C_d·u_o, or null without a distributor.
    pub rotor_thrusts: Option<Vec<String>>,
    pub u: ExactList,
}

/// A rotor's thrust in N: its exact decimal text when it is rational and
/// terminates, else exact.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct RotorThrustDoc {
    pub rotor: usize,
    pub thrust: String,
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

/// What `verify` computed, in the analyses' own types: for the engine's
/// consumers that need more than the document (the page draws the rotors).
pub(crate) struct Findings {
    /// With the request's thrust range applied.
    pub airframe: Airframe,
    /// "built-in", or the model file as given.
    pub source: String,
    pub analysis: FailureAnalysis,
    /// The same patterns with yaw given up.
    pub yaw_free: FailureAnalysis,
    pub lattice: Lattice,
    /// Why the aircraft cannot hover with every rotor working; `None` when it hovers.
    pub hover_failure: Option<Unreachable>,
    pub distributor: Option<DistributorCheck>,
    /// The MRAC design conditions at every condition of the envelope.
    pub conditions: Vec<ConditionReport>,
    /// W_c = diag(1/(s+2)², 1, 1, 1) across the envelope; `None` without conditions.
    pub compensation: Option<Compensation>,
    /// Stated expectations the mathematics contradicts (with the proof's).
    pub broken_expectations: Vec<String>,
    pub notes: Vec<String>,
}

/// Runs `verify`.
pub fn verify(req: &VerifyRequest, progress: &dyn Progress) -> Result<VerifyReport, EngineError> {
    find(req, progress).map(|f| report_of(&f, req))
}

/// The report of what `verify` found.
pub(crate) fn report_of(f: &Findings, req: &VerifyRequest) -> VerifyReport {
    let document = document(f, req);
    VerifyReport {
        outcome: document.outcome(),
        document,
    }
}

/// The notes on what the request changed in the model, or how it was read.
fn request_notes(airframe: &Airframe, req: &VerifyRequest) -> Vec<String> {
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
    notes
}

/// The model with the request's thrust range.
fn requested_airframe(req: &VerifyRequest) -> Result<(Airframe, String, Vec<String>), EngineError> {
    let (mut airframe, source) = load(&req.source)?;
    let notes = request_notes(&airframe, req);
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
    Ok((airframe, source, notes))
}

/// Decides every pattern, analyses the envelope and checks the model's expectations.
pub(crate) fn find(req: &VerifyRequest, progress: &dyn Progress) -> Result<Findings, EngineError> {
    let (airframe, source, notes) = requested_airframe(req)?;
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
    Ok(Findings {
        airframe,
        source,
        analysis,
        yaw_free,
        lattice,
        hover_failure,
        distributor,
        conditions,
        compensation,
        broken_expectations,
        notes,
    })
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

fn angle_doc(a: &ResolvedAngle) -> AngleDoc {
    AngleDoc {
        degrees: a.degrees(),
        exact: a.exact,
        half_tan: a.half_tan.to_string(),
        radians: a.radians(),
    }
}

/// The rotors whose trim thrust C_d·u_o lies outside their [f_min, f_max].
fn outside_range(a: &Airframe, c: &ConditionReport) -> Vec<RotorThrustDoc> {
    let Some(f) = &c.rotor_thrusts else {
        return Vec::new();
    };
    f.iter()
        .zip(&a.rotors)
        .enumerate()
        .filter(|(_, (x, r))| {
            **x < Q23::from(r.f_min.clone())
                || r.f_max.as_ref().is_some_and(|t| **x > Q23::from(t.clone()))
        })
        .map(|(j, (x, _))| RotorThrustDoc {
            rotor: j + 1,
            thrust: x
                .to_q()
                .map_or_else(|| x.to_string(), |q| q.to_decimal_string()),
        })
        .collect()
}

/// k_f* with decimals and doubles, from its exact texts; `None` if one is not a rational.
fn kf_values(kf: Option<&Vec<String>>) -> Option<ExactList> {
    let q: Result<Vec<Q>, _> = kf?.iter().map(|x| Q::parse(x)).collect();
    q.ok().map(|q| ExactList::of(&q))
}

fn condition_doc(airframe: &Airframe, c: &ConditionReport, kf: KfConvention) -> ConditionDoc {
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
        nominal: c.nominal.as_ref().map(|n| {
            let chosen = match kf {
                KfConvention::Moving => &n.kf_exact,
                KfConvention::Text => &n.kf_text_exact,
            };
            NominalDoc {
                closed_loop_is_reference_model: n.closed_loop_is_reference_model,
                ds_signs: n.ds_signs.clone(),
                kf: chosen.clone(),
                kf_convention: kf.name().to_string(),
                kf_values: kf_values(chosen.as_ref()),
                kr: n.kr_exact.clone(),
            }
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
            outside_range: outside_range(airframe, c),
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

/// Each rotor's arm angle from x_B in degrees, counter-clockwise (display only).
fn arm_degrees(a: &Airframe) -> Vec<f64> {
    a.rotors
        .iter()
        .map(|r| {
            r.y.to_f64()
                .atan2(r.x.to_f64())
                .to_degrees()
                .rem_euclid(360.0)
        })
        .collect()
}

fn airframe_doc(a: &Airframe, source: &str) -> AirframeDoc {
    AirframeDoc {
        arm_degrees: arm_degrees(a),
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
    }
}

fn distributor_doc(d: &DistributorCheck, from_model: bool) -> DistributorDoc {
    DistributorDoc {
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
        source: if from_model {
            "model"
        } else {
            "minimum-norm right inverse of C_a"
        }
        .to_string(),
        uniform_signs: (!d.rows.is_empty()).then_some(d.uniform_signs),
    }
}

fn failures_doc(f: &Findings, ca: &Matrix<Q23>, allocations: bool) -> FailuresDoc {
    let (analysis, lattice) = (&f.analysis, &f.lattice);
    FailuresDoc {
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
            .map(|p| pattern_doc(p, ca, allocations))
            .collect(),
        tallies: analysis
            .tallies()
            .into_iter()
            .enumerate()
            .map(|(k, [compensable, analysed])| TallyDoc {
                analysed,
                compensable,
                failed: k,
            })
            .collect(),
        tolerates_any: lattice.tolerates_any,
    }
}

fn document(f: &Findings, req: &VerifyRequest) -> VerifyDocument {
    let a = &f.airframe;
    let (analysis, lattice, distributor) = (&f.analysis, &f.lattice, f.distributor.as_ref());
    let ca = a.effectiveness();
    let hover_line = (!lattice.hovers).then(|| {
        format!(
            "{}; no failure analysis applies",
            cannot_hover(f.hover_failure.as_ref())
        )
    });
    VerifyDocument {
        airframe: airframe_doc(a, &f.source),
        compensation: f.compensation.as_ref().map(compensation_doc),
        conditions: f
            .conditions
            .iter()
            .map(|c| condition_doc(a, c, req.kf_convention))
            .collect(),
        distributor: distributor.map(|d| distributor_doc(d, a.distributor.is_some())),
        effectiveness: EffectivenessDoc {
            matrix: matrix_doc(&ca),
            rows: rotorproof_airframe::WRENCH_ROWS_4
                .iter()
                .map(|r| r.to_string())
                .collect(),
        },
        expectations: ExpectationsDoc {
            broken: f.broken_expectations.clone(),
        },
        failures: failures_doc(f, &ca, req.allocations),
        hover_failure: hover_line,
        hovers: lattice.hovers,
        infeasible_conditions: f.conditions.iter().filter(|c| !c.feasible()).count(),
        lock_in_place: (req.lock_in_place && lattice.hovers)
            .then(|| crate::lock_in_place::lock_in_place_doc(a, analysis)),
        notes: f.notes.clone(),
        policy: req.policy.as_ref().map(|p| crate::policy::policy_doc(a, p)),
        stats: StatsDoc {
            filtered: analysis.stats.filtered,
            exact_fallbacks: analysis.stats.exact_fallbacks,
            by_subset: analysis.stats.by_subset,
            distributor_exact_fallbacks: distributor.map_or(0, |d| d.exact_fallbacks as u64),
        },
        survival: survival_doc(a, analysis),
        yaw_free: crate::yaw_free::yaw_free_doc(a, analysis, &f.yaw_free),
    }
}

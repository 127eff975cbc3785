//! The parts of verify's document that its sections share: a failure
//! pattern's verdict, the tallies by number of failed rotors and the survival
//! thresholds, and the airframe's own thrust-to-weight.

use crate::exact::{ExactValue, LazyExact};
use rotorproof_airframe::Airframe;
use rotorproof_failures::{FailureAnalysis, Pattern, PatternVerdict, Unreachable, allocation};
use rotorproof_field::{Q, Q23};
use rotorproof_matrix::Matrix;
use serde::Serialize;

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

/// The patterns of k failed rotors: how many were analysed, how many are compensable.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct TallyDoc {
    pub analysed: usize,
    pub compensable: usize,
    pub failed: usize,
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

pub(crate) fn matrix_doc(m: &Matrix<Q23>) -> Vec<Vec<String>> {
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

/// The tallies of `patterns` for k = 0 up to the most failed rotors among them.
pub(crate) fn tallies<'a>(patterns: impl IntoIterator<Item = &'a PatternDoc>) -> Vec<TallyDoc> {
    let mut t: Vec<TallyDoc> = Vec::new();
    for p in patterns {
        let k = p.failed.len();
        while t.len() <= k {
            t.push(TallyDoc {
                analysed: 0,
                compensable: 0,
                failed: t.len(),
            });
        }
        t[k].compensable += usize::from(p.compensable);
        t[k].analysed += 1;
    }
    t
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

/// "cannot hover: WHY", for an aircraft whose intact pattern is not compensable.
pub(crate) fn cannot_hover(hover_failure: Option<&Unreachable>) -> String {
    let why = hover_failure.map_or(
        "the hover wrench is not inside what the rotors can produce".into(),
        ToString::to_string,
    );
    format!("cannot hover: {why}")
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

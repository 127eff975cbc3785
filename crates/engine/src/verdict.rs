//! The exact verdict for the plant a flight actually flew (`campaign` labels
//! its runs with it, `simulate` reports it in summary.json): the scenario's
//! mismatch and failure types, and the thrusts its locked rotors held.

use crate::EngineError;
use rotorproof_airframe::Airframe;
use rotorproof_sim::{FlownVerdict, Run, Scenario, flown_verdict};
use serde::Serialize;

/// The exact verdict for the plant a run flew (decided in Q(√2,√3); the
/// margins shown in f64).
#[derive(Debug, Clone, Serialize, serde::Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct VerdictDoc {
    /// Every stretch of the run (the intact plant, then each failed set as it
    /// was reached) holds its hover wrench strictly inside what its working rotors give.
    pub compensable: bool,
    /// s*: the least scale of the working rotors' ranges at which every stretch
    /// is compensable (compensable iff s* < 1); null when no scale suffices.
    pub min_scale: Option<f64>,
    /// The least ACAI over the stretches (signed; null when infinite).
    #[serde(deserialize_with = "crate::non_finite::f64_or_null")]
    pub acai: f64,
    /// The deciding stretch: the first that is not compensable, else the one of largest s*.
    pub worst_from: f64,
    pub worst_failed: Vec<usize>,
    /// Why the deciding stretch is not compensable.
    pub reason: Option<String>,
    /// The baseline flew the same plant but for the thrusts its locked rotors
    /// held; its own verdict.
    pub baseline_compensable: bool,
}

impl VerdictDoc {
    pub(crate) fn of(adaptive: &FlownVerdict, baseline: &FlownVerdict) -> VerdictDoc {
        use rotorproof_field::OrderedField;
        let worst = adaptive.worst();
        VerdictDoc {
            compensable: adaptive.compensable(),
            min_scale: adaptive
                .stretches
                .iter()
                .map(|s| s.verdict.min_scale.as_ref().map(OrderedField::to_f64))
                .collect::<Option<Vec<f64>>>()
                .map(|v| v.into_iter().fold(0.0, f64::max)),
            acai: adaptive
                .stretches
                .iter()
                .map(|s| s.verdict.acai)
                .fold(f64::INFINITY, f64::min),
            worst_from: worst.map_or(0.0, |w| w.time),
            worst_failed: worst.map(|w| w.failed.clone()).unwrap_or_default(),
            reason: worst.and_then(|w| w.verdict.reason.as_ref().map(ToString::to_string)),
            baseline_compensable: baseline.compensable(),
        }
    }
}

/// The exact verdict for the plant `run` flew.
pub fn label(a: &Airframe, scenario: &Scenario, run: &Run) -> Result<FlownVerdict, EngineError> {
    flown_verdict(a, &scenario.overrides, &scenario.failures, &run.lock_values)
        .map_err(|e| EngineError::Input(format!("{}: {e}", scenario.name)))
}

//! Refusing scenarios the exact failure analysis calls hopeless: every set of
//! failed rotors the scenario reaches (in the order the failures happen) must be
//! compensable by crates/failures' `analyze`. Every failure type counts as a
//! failed rotor (σ_j = 1 in (3.43)), since the design must cope with the rotor's
//! column being lost whatever the failed rotor then does.

use crate::failure::{Failure, FailureState};
use rotorproof_airframe::Airframe;
use rotorproof_failures::{Pattern, analyze};
use rotorproof_json::PathError;

/// The first failed set that is not compensable, as rotors from 1 and the time it is reached.
pub fn first_noncompensable(
    a: &Airframe,
    failures: &[Failure],
) -> Result<Option<(Vec<usize>, f64)>, PathError> {
    let mut times: Vec<f64> = failures.iter().map(|f| f.time).collect();
    times.sort_by(f64::total_cmp);
    let largest = FailureState::failed_by(failures, f64::INFINITY).len();
    let analysis = analyze(a, largest.min(a.rotor_count()))
        .map_err(|e| PathError::new("failures", e.to_string()))?;
    for t in times {
        let failed: Vec<usize> = FailureState::failed_by(failures, t)
            .iter()
            .map(|r| r + 1)
            .collect();
        let p = Pattern::from_failed(&failed);
        let ok = analysis
            .verdicts
            .iter()
            .any(|v| v.pattern == p && v.compensable);
        if !ok {
            let mut sorted = failed.clone();
            sorted.sort();
            return Ok(Some((sorted, t)));
        }
    }
    Ok(None)
}

/// The compensable patterns (rotors from 1), for the error message.
pub fn compensable_patterns(a: &Airframe, max: usize) -> Vec<Vec<usize>> {
    analyze(a, max.min(a.rotor_count()))
        .map(|an| {
            an.verdicts
                .iter()
                .filter(|v| v.compensable)
                .map(|v| v.pattern.failed())
                .collect()
        })
        .unwrap_or_default()
}

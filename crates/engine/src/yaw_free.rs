//! verify's yaw-free section: every pattern decided with T_z free — the hover
//! (F_z, T_x, T_y) = (m·g, 0, 0) held, the vehicle spinning — its threshold,
//! the survival thresholds, and for each pattern that hovers only this way
//! the yaw torques it holds, the least of them, and the steady yaw rate the
//! rotational drag gives for it (J·ν̇ = T − c_r·ν: r = T_z/c_r).

use crate::exact::ExactValue;
use crate::patterns::{PatternDoc, SurvivalDoc, TallyDoc, pattern_doc, survival_doc, tallies};
use rayon::prelude::*;
use rotorproof_airframe::Airframe;
use rotorproof_failures::{FailureAnalysis, thrust_ranges, yaw_torque};
use rotorproof_field::{Field, Q23};
use serde::Serialize;

/// The yaw torques held at hover by a pattern that hovers only with yaw given up.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct YawDoc {
    /// The least and the most T_z (N·m) at hover with the model's motors;
    /// null: unbounded (no thrust limit).
    pub torque_min: Option<ExactValue>,
    pub torque_max: Option<ExactValue>,
    /// The T_z of least magnitude (signed).
    pub least_torque: ExactValue,
    /// least_torque / c_r (rad/s, positive: about +z_B); null when c_r = 0
    /// (no steady rate: the spin grows without bound).
    pub steady_yaw_rate: Option<ExactValue>,
}

/// One pattern with yaw given up: `compensable` means it hovers yaw free;
/// `rank` is the rank of the rows F_z, T_x, T_y of C_a(I − σ).
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct YawFreePatternDoc {
    #[serde(flatten)]
    pub verdict: PatternDoc,
    /// For a pattern compensable yaw free but not in full, with the model's motors.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub yaw: Option<YawDoc>,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct YawFreeDoc {
    pub definition: String,
    pub patterns: Vec<YawFreePatternDoc>,
    /// The patterns compensable yaw free but not in full, with the model's motors.
    pub yaw_only: Vec<Vec<usize>>,
    /// Survival thresholds with yaw given up.
    pub survival: SurvivalDoc,
    /// Analysed patterns and those that hover yaw free, by number of failed rotors.
    pub tallies: Vec<TallyDoc>,
}

const DEFINITION: &str = "(F_z, T_x, T_y) = (m·g, 0, 0) strictly inside what the working rotors \
                          produce, T_z free";

/// The section from the two analyses of the same patterns (`full`: four
/// outputs; `free`: yaw given up).
pub fn yaw_free_doc(a: &Airframe, full: &FailureAnalysis, free: &FailureAnalysis) -> YawFreeDoc {
    let ca = a.effectiveness();
    let w = a.hover_wrench();
    // The four-output analysis's facets: built once per airframe.
    let table = &full.table;
    let ranges = thrust_ranges(a);
    let c_r = Q23::from(a.c_r.clone());
    let yaw: Vec<Option<YawDoc>> = free
        .verdicts
        .par_iter()
        .zip(&full.verdicts)
        .map(|(v, f)| {
            if !v.compensable || f.compensable {
                return None;
            }
            let t = yaw_torque(&ca, table, &w, ranges.as_ref(), v.pattern)?;
            let least = t.least();
            Some(YawDoc {
                torque_min: t.lo.as_ref().map(ExactValue::of),
                torque_max: t.hi.as_ref().map(ExactValue::of),
                steady_yaw_rate: (!c_r.is_zero())
                    .then(|| ExactValue::of(&(least.clone() / c_r.clone()))),
                least_torque: ExactValue::of(&least),
            })
        })
        .collect();
    let patterns: Vec<YawFreePatternDoc> = free
        .verdicts
        .iter()
        .zip(&yaw)
        .map(|(v, yaw)| YawFreePatternDoc {
            verdict: pattern_doc(v, &ca, false),
            yaw: yaw.clone(),
        })
        .collect();
    YawFreeDoc {
        definition: DEFINITION.to_string(),
        tallies: tallies(patterns.iter().map(|p| &p.verdict)),
        yaw_only: free
            .verdicts
            .iter()
            .zip(&yaw)
            .filter(|(_, y)| y.is_some())
            .map(|(v, _)| v.pattern.failed())
            .collect(),
        patterns,
        survival: survival_doc(a, free),
    }
}

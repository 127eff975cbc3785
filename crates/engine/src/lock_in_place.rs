//! verify's lock-in-place section: a failed rotor stuck at a thrust (Ch. 8's
//! loss of control with a constant), not stopped. For every rotor, the exact
//! interval of lock thrusts within its range for which the airframe stays
//! compensable; for every pattern compensable as stopped rotors (two or more,
//! within the depth), whether it stays compensable locked anywhere in the
//! rotors' whole ranges (decided at the box's corners by convexity).

use crate::exact::ExactValue;
use rayon::prelude::*;
use rotorproof_airframe::Airframe;
use rotorproof_failures::{
    End, FailureAnalysis, Fixed, LockInterval, LockedPlant, decide_locked, lock_interval,
    thrust_ranges,
};
use rotorproof_field::{Field, Q, Q23};
use serde::Serialize;

/// One end of an interval of lock thrusts (N).
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct EndDoc {
    /// Null: unbounded (a rotor without a thrust limit).
    pub thrust: Option<ExactValue>,
    /// The end itself is a good lock thrust (an end of the rotor's range);
    /// an open end is where the wrench crosses a facet of the attainable set.
    pub closed: bool,
}

/// One rotor's lock thrusts.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct LockRotorDoc {
    /// From 1.
    pub rotor: usize,
    /// The rotor's range [f_min, f_max] (f_max null: unlimited).
    pub f_min: ExactValue,
    pub f_max: Option<ExactValue>,
    /// The compensable lock thrusts, null when there are none.
    pub interval: Option<[EndDoc; 2]>,
    /// Locked at 0 = stopped: the single failure's verdict.
    pub stopped: bool,
    /// Locked at the hover trim m·g/n.
    pub at_trim: bool,
    /// Compensable locked anywhere in its range.
    pub anywhere: bool,
}

/// Whether a failed set stays compensable locked anywhere in its rotors' ranges.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct LockBoxDoc {
    pub failed: Vec<usize>,
    pub anywhere: bool,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct LockInPlaceDoc {
    pub definition: String,
    /// The hover trim per rotor m·g/n (N).
    pub trim: ExactValue,
    pub rotors: Vec<LockRotorDoc>,
    /// Patterns of two or more rotors compensable as stopped (null without
    /// thrust limits: an unlimited range has no corners).
    pub boxes: Option<Vec<LockBoxDoc>>,
    /// How many `boxes` there are and how many of them are compensable locked
    /// anywhere; null where `boxes` is.
    pub box_counts: Option<LockBoxCounts>,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct LockBoxCounts {
    pub anywhere: usize,
    pub sets: usize,
}

fn end_doc(e: &End) -> EndDoc {
    EndDoc {
        thrust: e.value.as_ref().map(ExactValue::of),
        closed: e.closed,
    }
}

fn anywhere(iv: &LockInterval) -> bool {
    iv.interval
        .as_ref()
        .is_some_and(|(lo, hi)| lo.closed && hi.closed && hi.value.is_some())
}

fn rotor_doc(a: &Airframe, iv: &LockInterval, trim: &Q23) -> LockRotorDoc {
    let r = &a.rotors[iv.rotor];
    LockRotorDoc {
        rotor: iv.rotor + 1,
        f_min: ExactValue::of(&Q23::from(r.f_min.clone())),
        f_max: r.f_max.clone().map(|f| ExactValue::of(&Q23::from(f))),
        interval: iv
            .interval
            .as_ref()
            .map(|(lo, hi)| [end_doc(lo), end_doc(hi)]),
        stopped: iv.contains(&Q23::zero()),
        at_trim: iv.contains(trim),
        anywhere: anywhere(iv),
    }
}

/// The box of a pattern's rotors each anywhere in its range.
fn box_doc(a: &Airframe, failed: Vec<usize>) -> LockBoxDoc {
    let fixed = failed
        .iter()
        .map(|&r| {
            let rotor = &a.rotors[r - 1];
            Fixed {
                rotor: r - 1,
                lo: Q23::from(rotor.f_min.clone()),
                hi: Q23::from(rotor.f_max.clone().expect("boxes need thrust limits")),
            }
        })
        .collect();
    let v = decide_locked(&LockedPlant {
        ca: a.effectiveness(),
        wrench: a.hover_wrench(),
        ranges: thrust_ranges(a),
        lost: vec![],
        fixed,
    });
    LockBoxDoc {
        failed,
        anywhere: v.compensable,
    }
}

pub fn lock_in_place_doc(a: &Airframe, analysis: &FailureAnalysis) -> LockInPlaceDoc {
    let ca = a.effectiveness();
    let w = a.hover_wrench();
    let ranges = thrust_ranges(a);
    let trim = Q23::from(a.mass.clone() * a.g.clone() / Q::from(a.rotor_count() as i64));
    let rotors = (0..a.rotor_count())
        .into_par_iter()
        .map(|i| rotor_doc(a, &lock_interval(&ca, &w, ranges.as_ref(), &[], i), &trim))
        .collect();
    let boxes: Option<Vec<LockBoxDoc>> = ranges.as_ref().map(|_| {
        let sets: Vec<Vec<usize>> = analysis
            .verdicts
            .iter()
            .filter(|v| v.compensable && v.pattern.len() >= 2)
            .map(|v| v.pattern.failed())
            .collect();
        sets.into_par_iter().map(|f| box_doc(a, f)).collect()
    });
    let box_counts = boxes.as_ref().map(|b| LockBoxCounts {
        anywhere: b.iter().filter(|b| b.anywhere).count(),
        sets: b.len(),
    });
    LockInPlaceDoc {
        definition: "a failed rotor locked at thrust t keeps delivering t; compensable iff the \
                     hover wrench minus the locked rotors' wrenches lies strictly inside what \
                     the working rotors give; open ends are facet crossings"
            .into(),
        trim: ExactValue::of(&trim),
        rotors,
        boxes,
        box_counts,
    }
}

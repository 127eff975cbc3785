//! Flight-stack failure policies: what a policy does to the rotors after a
//! single failure, and the exact verdicts of the configuration it leaves.
//!
//! PX4's `CA_FAILURE_MODE` (1: also stop the rotor opposite the failed one;
//! 2: let that rotor reverse, down to −FRAC·f_max) names as "opposite" the
//! counter-rotating rotor closest to the failed rotor's antipode (−x, −y).
//! It is found here by exact squared distances; a tie or no counter-rotating
//! rotor leaves no opposite, and the policy does not apply to that failure.

use crate::analysis::{Outputs, Pattern, PatternVerdict, decide_pattern};
use rotorproof_airframe::Airframe;
use rotorproof_field::{Field, Q, Q23};
use std::fmt;

/// What the flight stack does to the opposite rotor after a failure.
#[derive(Clone, Debug, PartialEq)]
pub enum Policy {
    /// Remove the failed rotor and stop its opposite.
    StopOpposite,
    /// Remove the failed rotor and let its opposite reverse to
    /// −`fraction`·f_max (its range becomes [−fraction·f_max, f_max]).
    ReverseOpposite { fraction: Q },
}

/// Why a failure has no opposite rotor. Rotors from 1.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum NoOpposite {
    /// Every other rotor spins the same way as the failed one.
    NoCounterRotating,
    /// These counter-rotating rotors are equally near the antipode.
    Tie(Vec<usize>),
}

impl fmt::Display for NoOpposite {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NoOpposite::NoCounterRotating => write!(f, "no rotor spins the other way"),
            NoOpposite::Tie(r) => {
                let r: Vec<String> = r.iter().map(usize::to_string).collect();
                write!(
                    f,
                    "rotors {} are equally near the antipode",
                    r.join(" and ")
                )
            }
        }
    }
}

/// One single failure under a policy. Rotors from 1.
#[derive(Clone, Debug)]
pub struct PolicyCase {
    pub failed: usize,
    pub opposite: Result<usize, NoOpposite>,
    /// The configuration's verdicts, all four outputs and yaw given up;
    /// `None` without an opposite.
    pub full: Option<PatternVerdict>,
    pub yaw_free: Option<PatternVerdict>,
}

/// The counter-rotating rotor nearest the antipode of rotor `i` (from 0), from 1.
pub fn opposite(a: &Airframe, i: usize) -> Result<usize, NoOpposite> {
    let (x, y) = (&a.rotors[i].x, &a.rotors[i].y);
    let spin = a.rotors[i].spin;
    let mut best: Option<(Q23, Vec<usize>)> = None;
    for (j, r) in a.rotors.iter().enumerate().filter(|(_, r)| r.spin != spin) {
        let (dx, dy) = (r.x.clone() + x.clone(), r.y.clone() + y.clone());
        let d = dx.mul_ref(&dx) + dy.mul_ref(&dy);
        match &mut best {
            Some((b, js)) if d == *b => js.push(j + 1),
            Some((b, _)) if d > *b => {}
            _ => best = Some((d, vec![j + 1])),
        }
    }
    match best {
        None => Err(NoOpposite::NoCounterRotating),
        Some((_, js)) if js.len() == 1 => Ok(js[0]),
        Some((_, js)) => Err(NoOpposite::Tie(js)),
    }
}

/// The airframe and failed set the policy leaves after rotor `i` (from 0)
/// fails, its opposite `o` (from 1) found. `None`: a reversal of a rotor
/// without a thrust limit, which has no −fraction·f_max.
pub fn configuration(
    a: &Airframe,
    policy: &Policy,
    i: usize,
    o: usize,
) -> Option<(Airframe, Pattern)> {
    match policy {
        Policy::StopOpposite => Some((a.clone(), Pattern::from_failed(&[i + 1, o]))),
        Policy::ReverseOpposite { fraction } => {
            let mut b = a.clone();
            let r = &mut b.rotors[o - 1];
            let top = r.f_max.clone()?;
            let reverse = -(fraction.clone() * top);
            if reverse < r.f_min {
                r.f_min = reverse;
            }
            Some((b, Pattern::from_failed(&[i + 1])))
        }
    }
}

/// Every single failure of `a` under `policy`.
pub fn apply_policy(a: &Airframe, policy: &Policy) -> Vec<PolicyCase> {
    (0..a.rotor_count())
        .map(|i| {
            let opposite = opposite(a, i);
            let leaves = opposite
                .as_ref()
                .ok()
                .and_then(|&o| configuration(a, policy, i, o));
            let decide = |outputs| leaves.as_ref().map(|(b, p)| decide_pattern(b, *p, outputs));
            PolicyCase {
                failed: i + 1,
                full: decide(Outputs::All),
                yaw_free: decide(Outputs::YawFree),
                opposite,
            }
        })
        .collect()
}

/// A reverse fraction that means something: 0 < fraction ≤ 1.
pub fn is_valid_fraction(fraction: &Q) -> bool {
    *fraction > Q::zero() && *fraction <= Q::one()
}

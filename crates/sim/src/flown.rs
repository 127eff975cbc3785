//! The exact verdict for the plant a run actually flew, not for its failed set
//! alone: the mismatched mass (the hover wrench) and c_m (the yaw row of C_a),
//! a loss of effectiveness as the rotor's range scaled by k, a rotor locked in
//! place as its held thrust (an offset in wrench space), a loss of control as
//! the range of thrusts its signal sweeps (decided at both ends by convexity),
//! a stopped rotor as a lost column. Every failed set the run passes through,
//! and the intact plant before the first failure, must be compensable.
//!
//! The floats of a scenario are exact dyadic rationals, so the verdict is
//! exact for the numbers flown. A signal's sweep is taken as its full range
//! [c − Σ|a_k|, c + Σ|a_k|] (clipped to the rotor's range): a run shorter than
//! a period may not reach an end, and is then judged on more than it flew.

use crate::failure::{Failure, FailureKind};
use crate::plant::{PlantOverrides, scaled_c_m};
use rotorproof_airframe::Airframe;
use rotorproof_failures::{Fixed, LockedPlant, LockedVerdict, decide_locked, thrust_ranges};
use rotorproof_field::{Field, Q, Q23};
use rotorproof_json::PathError;

/// The verdict of one stretch of the run: from `time` on, with `failed` (rotors from 1).
#[derive(Clone, Debug, PartialEq)]
pub struct Stretch {
    pub time: f64,
    pub failed: Vec<usize>,
    pub verdict: LockedVerdict,
}

/// The verdict of a whole run: compensable iff every stretch is.
#[derive(Clone, Debug, PartialEq)]
pub struct FlownVerdict {
    pub stretches: Vec<Stretch>,
}

impl FlownVerdict {
    pub fn compensable(&self) -> bool {
        self.stretches.iter().all(|s| s.verdict.compensable)
    }

    /// The stretch with the least margin: the first not compensable, else the
    /// one with the largest s* (the least ACAI without ranges).
    pub fn worst(&self) -> Option<&Stretch> {
        if let Some(s) = self.stretches.iter().find(|s| !s.verdict.compensable) {
            return Some(s);
        }
        self.stretches.iter().reduce(|a, b| {
            let worse = match (&a.verdict.min_scale, &b.verdict.min_scale) {
                (Some(x), Some(y)) => y > x,
                _ => b.verdict.acai < a.verdict.acai,
            };
            if worse { b } else { a }
        })
    }
}

fn exact(x: f64, field: &str) -> Result<Q, PathError> {
    Q::from_f64_exact(x).ok_or_else(|| PathError::new(field, format!("{x} is not finite")))
}

/// `x` clipped to the rotor's range [lo, hi] (`hi` None: unlimited).
fn clip(x: Q, lo: &Q, hi: Option<&Q>) -> Q {
    let x = if x < *lo { lo.clone() } else { x };
    match hi {
        Some(h) if x > *h => h.clone(),
        _ => x,
    }
}

/// What the failure leaves of its rotor at a stretch: a range factor or a
/// thrust box; `NotReached` for a lock the run never got to (no held thrust).
enum Left {
    Scaled(Q),
    Box(Q, Q),
    NotReached,
}

fn left(a: &Airframe, f: &Failure, lock: Option<f64>, i: usize) -> Result<Left, PathError> {
    let field = format!("failures[{i}]");
    let r = &a.rotors[f.rotor];
    let cl = |x: Q| clip(x, &r.f_min, r.f_max.as_ref());
    Ok(match &f.kind {
        FailureKind::LossOfEffectiveness { k } => Left::Scaled(exact(*k, &field)?),
        FailureKind::LockInPlace { value } => {
            let Some(held) = value.or(lock) else {
                return Ok(Left::NotReached);
            };
            let t = cl(exact(held, &field)?);
            Left::Box(t.clone(), t)
        }
        FailureKind::LossOfControl { u0, terms } => {
            let mut c = exact(*u0, &field)?;
            let mut swing = Q::zero();
            for s in terms {
                if s.omega == 0.0 {
                    c = c + exact(s.amplitude * s.phase.sin(), &field)?;
                } else {
                    swing = swing + exact(s.amplitude.abs(), &field)?;
                }
            }
            Left::Box(cl(c.clone() - swing.clone()), cl(c + swing))
        }
    })
}

/// The plant from `time` on: the last failure of each rotor that is active by then wins.
fn plant_at(
    a: &Airframe,
    flown: &Airframe,
    failures: &[Failure],
    locks: &[Option<f64>],
    time: f64,
) -> Result<Option<(LockedPlant, Vec<usize>)>, PathError> {
    let n = a.rotor_count();
    let mut by_rotor: Vec<Option<usize>> = vec![None; n];
    for (i, f) in failures.iter().enumerate().filter(|(_, f)| f.time <= time) {
        let later = by_rotor[f.rotor].is_none_or(|j| failures[j].time <= f.time);
        if later {
            by_rotor[f.rotor] = Some(i);
        }
    }
    let mut ranges = thrust_ranges(flown).map(|r| (r.lo().to_vec(), r.hi().to_vec()));
    let mut fixed = Vec::new();
    let mut failed = Vec::new();
    for (j, i) in by_rotor.iter().enumerate() {
        let Some(i) = *i else { continue };
        failed.push(j + 1);
        match left(a, &failures[i], locks.get(i).copied().flatten(), i)? {
            Left::Scaled(k) => {
                if let Some((lo, hi)) = &mut ranges {
                    let k = Q23::from(k);
                    lo[j] = lo[j].mul_ref(&k);
                    hi[j] = hi[j].mul_ref(&k);
                }
            }
            Left::Box(l, h) => fixed.push(Fixed {
                rotor: j,
                lo: Q23::from(l),
                hi: Q23::from(h),
            }),
            Left::NotReached => return Ok(None),
        }
    }
    let m = flown.mass.clone() * flown.g.clone();
    let plant = LockedPlant {
        ca: flown.effectiveness(),
        wrench: [Q23::from(m), Q23::zero(), Q23::zero(), Q23::zero()],
        ranges: ranges.map(|(lo, hi)| rotorproof_failures::wrench_set::Ranges::new(lo, hi)),
        lost: vec![],
        fixed,
    };
    Ok(Some((plant, failed)))
}

/// Decides every stretch of a run on the plant it flew: `locks` are the
/// thrusts its lock-in-place failures held ([`crate::Run::lock_values`]);
/// the stretches after a lock the run never reached were not flown.
pub fn flown_verdict(
    a: &Airframe,
    o: &PlantOverrides,
    failures: &[Failure],
    locks: &[Option<f64>],
) -> Result<FlownVerdict, PathError> {
    let mut flown = scaled_c_m(a, &o.cm_scale);
    flown.mass = flown.mass.clone() * o.mass_scale.clone();
    let mut times: Vec<f64> = failures.iter().map(|f| f.time).collect();
    times.sort_by(f64::total_cmp);
    times.dedup();
    let mut stretches = Vec::new();
    for time in std::iter::once(f64::NEG_INFINITY).chain(times) {
        let Some((plant, failed)) = plant_at(a, &flown, failures, locks, time)? else {
            break;
        };
        stretches.push(Stretch {
            time: time.max(0.0),
            failed,
            verdict: decide_locked(&plant),
        });
    }
    Ok(FlownVerdict { stretches })
}

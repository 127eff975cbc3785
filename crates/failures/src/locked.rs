//! Rotors that no longer follow their commands but still push: a rotor
//! locked in place (a constant thrust t), or running away between two
//! thrusts (a loss of control with a known signal). Such a rotor is not a
//! lost column: its thrust is an offset t·a_j in wrench space, and the working
//! rotors must produce w − Σ t_j·a_j strictly inside their attainable set.
//!
//! Convexity decides boxes at their corners: the set of offsets T for which
//! w − C_fixed·T lies in the (open, convex) interior of the working rotors'
//! set Z is convex, so a box of lock values is inside it iff every corner is.
//! For one locked rotor the set of lock thrusts is an interval whose ends are
//! where the line w − t·a_i crosses a facet of Z: along facet normal ξ,
//! −L < ξ·w − t·(ξ·a_i) < U, each an open half-line in t with its end in the
//! field. The decision at each corner is [`unreachable`](fn@crate::unreachable),
//! the one every other verdict uses; the least range scale s* and the ACAI of
//! the worst corner are the margins.

use crate::analysis::Pattern;
use crate::attainable::{Unreachable, unreachable};
use crate::wrench_set::{FacetTable, Ranges, acai, cone_interior, extents, min_scale, sides};
use rotorproof_field::{Field, OrderedField, Q23, Sign};
use rotorproof_matrix::Matrix;

/// A rotor (from 0) whose delivered thrust is some value in [lo, hi]
/// whatever it is commanded: lo = hi for a lock in place.
#[derive(Clone, Debug, PartialEq)]
pub struct Fixed {
    pub rotor: usize,
    pub lo: Q23,
    pub hi: Q23,
}

/// The question for a plant as it is flown: its effectiveness C_a (4 × n),
/// the wrench it must hold, the ranges of the rotors that follow their
/// commands (`None`: [0, ∞)), and the rotors that do not.
#[derive(Clone, Debug)]
pub struct LockedPlant {
    pub ca: Matrix<Q23>,
    pub wrench: [Q23; 4],
    pub ranges: Option<Ranges>,
    /// Rotors that deliver nothing controllable and nothing at all (stopped).
    pub lost: Vec<usize>,
    pub fixed: Vec<Fixed>,
}

/// The exact verdict for a [`LockedPlant`], with its margins at the worst corner.
#[derive(Clone, Debug, PartialEq)]
pub struct LockedVerdict {
    /// Every corner's wrench strictly inside the working rotors' set.
    pub compensable: bool,
    /// The rank of the working rotors' columns.
    pub rank: usize,
    /// The least scale s of the working ranges at which every corner is
    /// inside (compensable iff s* < 1); `None` when no scale suffices or
    /// there are no ranges.
    pub min_scale: Option<Q23>,
    /// The least ACAI over the corners (signed, the magnitude in f64).
    pub acai: f64,
    /// Why the worst corner is not inside, when one is not.
    pub reason: Option<Unreachable>,
    /// How many corners were decided.
    pub corners: usize,
}

impl LockedPlant {
    fn working(&self) -> Vec<bool> {
        let mut w = vec![true; self.ca.cols()];
        for j in self.lost.iter().chain(self.fixed.iter().map(|f| &f.rotor)) {
            w[*j] = false;
        }
        w
    }

    fn pattern(&self) -> Pattern {
        let w = self.working();
        Pattern((0..w.len()).filter(|&j| !w[j]).fold(0, |m, j| m | 1 << j))
    }

    /// The wrench the working rotors must give at each corner of the fixed box.
    fn corner_wrenches(&self) -> Vec<[Q23; 4]> {
        let mut out = vec![self.wrench.clone()];
        for f in &self.fixed {
            let ends: Vec<&Q23> = if f.lo == f.hi {
                vec![&f.lo]
            } else {
                vec![&f.lo, &f.hi]
            };
            out = out
                .iter()
                .flat_map(|w| ends.iter().map(move |t| offset(w, &self.ca, f.rotor, t)))
                .collect();
        }
        out
    }
}

/// w − t·a_j.
fn offset(w: &[Q23; 4], ca: &Matrix<Q23>, j: usize, t: &Q23) -> [Q23; 4] {
    std::array::from_fn(|i| w[i].clone() - ca[(i, j)].mul_ref(t))
}

fn working_rank(ca: &Matrix<Q23>, working: &[bool]) -> usize {
    let cols: Vec<usize> = (0..ca.cols()).filter(|&j| working[j]).collect();
    if cols.is_empty() {
        return 0;
    }
    ca.select_columns(&cols).rank()
}

/// Decides the plant exactly at every corner of its fixed rotors' box.
pub fn decide_locked(p: &LockedPlant) -> LockedVerdict {
    let working = p.working();
    let pattern = p.pattern();
    let corners = p.corner_wrenches();
    let rank = working_rank(&p.ca, &working);
    let mut v = LockedVerdict {
        compensable: true,
        rank,
        min_scale: p.ranges.as_ref().map(|_| Q23::zero()),
        acai: f64::INFINITY,
        reason: None,
        corners: corners.len(),
    };
    let unit = Ranges::unit(p.ca.cols());
    for w in &corners {
        if let Some(why) = unreachable(&p.ca, pattern, w, p.ranges.as_ref()) {
            v.compensable = false;
            v.reason.get_or_insert(why);
        }
        if rank < 4 {
            v.acai = 0.0;
            v.min_scale = None;
            continue;
        }
        let table = FacetTable::new(&p.ca, w);
        let shape = p.ranges.as_ref().unwrap_or(&unit);
        v.acai = v.acai.min(acai(&table, &working, p.ranges.as_ref(), shape));
        v.min_scale = match (&v.min_scale, cone_interior(&table, &working, shape)) {
            (Some(best), true) => Some(best.clone().max(min_scale(&table, &working, shape))),
            _ => None,
        };
    }
    if !v.acai.is_finite() {
        v.acai = 0.0;
    }
    v
}

/// One end of an interval of thrusts: `None` is +∞ (an unlimited rotor).
#[derive(Clone, Debug, PartialEq)]
pub struct End {
    pub value: Option<Q23>,
    pub closed: bool,
}

/// The lock thrusts of one rotor for which the airframe stays compensable:
/// `None` when there are none, else the interval between `lo` and `hi`.
#[derive(Clone, Debug, PartialEq)]
pub struct LockInterval {
    /// The rotor, from 0.
    pub rotor: usize,
    pub interval: Option<(End, End)>,
}

impl LockInterval {
    /// Whether lock thrust `t` keeps the airframe compensable.
    pub fn contains(&self, t: &Q23) -> bool {
        let Some((lo, hi)) = &self.interval else {
            return false;
        };
        let lo_v = lo.value.as_ref().expect("a lower end is finite");
        let above = if lo.closed { t >= lo_v } else { t > lo_v };
        let below = match &hi.value {
            None => true,
            Some(h) if hi.closed => t <= h,
            Some(h) => t < h,
        };
        above && below
    }
}

/// c0 + t·c1 > 0 for every t of the interval.
struct HalfLine {
    c0: Q23,
    c1: Q23,
}

/// The half-lines in t that keep w − t·a_i inside along each facet of the
/// working rotors (every rotor but i and `lost`).
fn half_lines(
    table: &FacetTable,
    working: &[bool],
    ranges: Option<&Ranges>,
    unit: &Ranges,
    i: usize,
) -> Vec<HalfLine> {
    let mut out = Vec::new();
    for f in table.spanned_by(working) {
        let (b, d) = (&f.at_hover, &f.dots[i]);
        match ranges {
            Some(r) => {
                let (up, down) = extents(f, working, r);
                // ξ·w − t·d < U and ξ·w − t·d > −L.
                out.push(HalfLine {
                    c0: up - b.clone(),
                    c1: d.clone(),
                });
                out.push(HalfLine {
                    c0: b.clone() + down,
                    c1: -d.clone(),
                });
            }
            None => match sides(f, working, unit) {
                // A supporting facet of the cone: the wrench must lie on its inner side.
                (true, false) => out.push(HalfLine {
                    c0: b.clone(),
                    c1: -d.clone(),
                }),
                (false, true) => out.push(HalfLine {
                    c0: -b.clone(),
                    c1: d.clone(),
                }),
                _ => {}
            },
        }
    }
    out
}

/// The exact set of lock thrusts of rotor `i` (from 0), within its range
/// [f_min_i, f_max_i] (`ranges`; `None`: [0, ∞)), for which the wrench `w`
/// stays strictly inside what the other working rotors produce; rotors in
/// `lost` give nothing.
pub fn lock_interval(
    ca: &Matrix<Q23>,
    w: &[Q23; 4],
    ranges: Option<&Ranges>,
    lost: &[usize],
    i: usize,
) -> LockInterval {
    let mut working = vec![true; ca.cols()];
    working[i] = false;
    for j in lost {
        working[*j] = false;
    }
    let empty = LockInterval {
        rotor: i,
        interval: None,
    };
    if working_rank(ca, &working) < 4 {
        return empty;
    }
    let mut lo = End {
        value: Some(ranges.map_or_else(Q23::zero, |r| r.lo()[i].clone())),
        closed: true,
    };
    let mut hi = End {
        value: ranges.map(|r| r.hi()[i].clone()),
        closed: true,
    };
    let unit = Ranges::unit(ca.cols());
    let table = FacetTable::new(ca, w);
    for h in half_lines(&table, &working, ranges, &unit, i) {
        match h.c1.sign() {
            Sign::Zero if h.c0.sign() != Sign::Positive => return empty,
            Sign::Zero => {}
            // t > −c0/c1.
            Sign::Positive => tighten_lo(&mut lo, -h.c0 / h.c1),
            // t < −c0/c1.
            Sign::Negative => tighten_hi(&mut hi, -h.c0 / h.c1),
        }
    }
    let lo_v = lo.value.as_ref().expect("a lower end is finite");
    let nonempty = hi.value.as_ref().is_none_or(|h| lo_v < h);
    LockInterval {
        rotor: i,
        interval: nonempty.then_some((lo, hi)),
    }
}

/// An open lower bound `x` (t > x).
fn tighten_lo(lo: &mut End, x: Q23) {
    let cur = lo.value.as_ref().expect("a lower end is finite");
    if x >= *cur {
        *lo = End {
            value: Some(x),
            closed: false,
        };
    }
}

/// An open upper bound `x` (t < x).
fn tighten_hi(hi: &mut End, x: Q23) {
    if hi.value.as_ref().is_none_or(|cur| x <= *cur) {
        *hi = End {
            value: Some(x),
            closed: false,
        };
    }
}

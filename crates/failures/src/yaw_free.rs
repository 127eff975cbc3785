//! Yaw given up: the yaw torques T_z a pattern can hold while it holds the
//! hover (F_z, T_x, T_y) = (m·g, 0, 0).
//!
//! The wrenches (m·g, 0, 0, t) form a line; its points inside the attainable
//! set Z (closed) are an interval of t. With rank 4, Z is the intersection of
//! the slabs −L ≤ ξ·x ≤ U over the facet directions ξ of the working rotors
//! (the cone: the half-spaces of its supporting facets), so the interval is
//! cut out by one linear inequality in t per side: exact ends in Q(√2,√3).
//! With rank 3, T_z is a fixed linear function of (F_z, T_x, T_y) on the
//! span of the working columns, and the interval is one point.

use crate::analysis::Pattern;
use crate::wrench_set::{Facet, FacetTable, Ranges, extents, sides};
use rotorproof_field::{Field, Interval, OrderedField, Q23, Sign};
use rotorproof_matrix::Matrix;

/// The closed interval of yaw torques held at hover; an end `None` is
/// unbounded (thrust without a limit).
#[derive(Clone, Debug, PartialEq)]
pub struct YawTorque {
    pub lo: Option<Q23>,
    pub hi: Option<Q23>,
}

impl YawTorque {
    /// The torque of least magnitude in the interval: 0 when it holds 0,
    /// otherwise the nearer end (signed).
    pub fn least(&self) -> Q23 {
        match (&self.lo, &self.hi) {
            (Some(l), _) if l.is_positive() => l.clone(),
            (_, Some(h)) if h.is_negative() => h.clone(),
            _ => Q23::zero(),
        }
    }
}

/// The yaw torques of the line's points in the attainable set of the rotors
/// working in `p`, the table built once per airframe from C_a (4 × n) and the
/// hover wrench `w`. `None` when the line misses the set. Requires the
/// pattern to hold (F_z, T_x, T_y) = (w_0, w_1, w_2), which fixes rank ≥ 3.
pub fn yaw_torque(
    ca: &Matrix<Q23>,
    table: &FacetTable,
    w: &[Q23; 4],
    ranges: Option<&Ranges>,
    p: Pattern,
) -> Option<YawTorque> {
    let working: Vec<bool> = (0..ca.cols()).map(|j| p.0 >> j & 1 == 0).collect();
    let spans_4 = table.spanned_by(&working).any(|f| {
        f.dot_signs
            .iter()
            .zip(&working)
            .any(|(s, on)| *on && *s != Sign::Zero)
    });
    if !spans_4 {
        return determined(ca, &working, w).map(|t| YawTorque {
            lo: Some(t.clone()),
            hi: Some(t),
        });
    }
    let unit = Ranges::unit(ca.cols());
    let mut lower = Vec::new();
    let mut upper = Vec::new();
    for f in table.spanned_by(&working) {
        for side in sides_of(f, &working, ranges, &unit) {
            let c = Cut {
                f,
                side,
                working: &working,
                ranges,
                w,
            };
            match c.c1_sign() {
                Sign::Zero if c.violated() => return None,
                Sign::Zero => {}
                Sign::Positive => lower.push(c),
                Sign::Negative => upper.push(c),
            }
        }
    }
    let lo = extreme(&lower, true);
    let hi = extreme(&upper, false);
    match (&lo, &hi) {
        (Some(l), Some(h)) if l > h => None,
        _ => Some(YawTorque { lo, hi }),
    }
}

/// Which inequality of a facet: below U, above −L, or the inner side of a
/// supporting facet of the cone (`true`: ξ·x ≥ 0, `false`: ξ·x ≤ 0).
#[derive(Clone, Copy)]
enum Side {
    Up,
    Down,
    Inner(bool),
}

fn sides_of(f: &Facet, working: &[bool], ranges: Option<&Ranges>, unit: &Ranges) -> Vec<Side> {
    match ranges {
        Some(_) => vec![Side::Up, Side::Down],
        None => match sides(f, working, unit) {
            (true, false) => vec![Side::Inner(true)],
            (false, true) => vec![Side::Inner(false)],
            _ => Vec::new(),
        },
    }
}

/// One inequality c0 + c1·t ≥ 0 on the line (w_0, w_1, w_2, t).
struct Cut<'a> {
    f: &'a Facet,
    side: Side,
    working: &'a [bool],
    ranges: Option<&'a Ranges>,
    w: &'a [Q23; 4],
}

impl Cut<'_> {
    /// c1 is ±ξ_3, so its sign is exact without arithmetic.
    fn c1_sign(&self) -> Sign {
        let s = self.f.yaw_sign;
        let flip = |s: Sign| match s {
            Sign::Positive => Sign::Negative,
            Sign::Negative => Sign::Positive,
            Sign::Zero => Sign::Zero,
        };
        match self.side {
            Side::Down | Side::Inner(true) => s,
            Side::Up | Side::Inner(false) => flip(s),
        }
    }

    /// (c0, c1) exactly: b + c·t ≤ U, b + c·t ≥ −L, or ±(b + c·t) ≥ 0, with
    /// b = ξ·(w_0, w_1, w_2, 0) and c = ξ_3.
    fn exact(&self) -> (Q23, Q23) {
        let f = self.f;
        let b = f.at_hover.clone() - f.normal[3].mul_ref(&self.w[3]);
        let c = f.normal[3].clone();
        let extent = || extents(f, self.working, self.ranges.expect("a limited side"));
        match self.side {
            Side::Up => (extent().0 - b, -c),
            Side::Down => (b + extent().1, c),
            Side::Inner(true) => (b, c),
            Side::Inner(false) => (-b, -c),
        }
    }

    /// (c0, c1) enclosed; `None` when the wrench holds a yaw torque (the
    /// tables' ξ·w then includes it: exact only).
    fn enclosed(&self) -> Option<(Interval, Interval)> {
        if !self.w[3].is_zero() {
            return None;
        }
        let f = self.f;
        let (b, c) = (f.at_hover_iv, f.yaw_iv);
        let extent = || {
            let r = self.ranges.expect("a limited side");
            r.extents_iv(&f.dots_iv, &f.dot_signs, self.working)
        };
        Some(match self.side {
            Side::Up => (extent().0 - b, -c),
            Side::Down => (b + extent().1, c),
            Side::Inner(true) => (b, c),
            Side::Inner(false) => (-b, -c),
        })
    }

    /// With c1 = 0: whether c0 ≥ 0 fails.
    fn violated(&self) -> bool {
        match self.enclosed().map(|(c0, _)| c0.sign()) {
            Some(Some(Sign::Positive)) => false,
            Some(Some(Sign::Negative)) => true,
            _ => self.exact().0.is_negative(),
        }
    }

    /// The bound −c0/c1 on t, enclosed; `None` when the enclosures cannot
    /// divide (c1's enclosure touches 0).
    fn bound_iv(&self) -> Option<Interval> {
        let (c0, c1) = self.enclosed()?;
        if c1.lo() > 0.0 {
            Some((-c0).div_positive(c1))
        } else if c1.hi() < 0.0 {
            Some(c0.div_positive(-c1))
        } else {
            None
        }
    }

    fn bound(&self) -> Q23 {
        let (c0, c1) = self.exact();
        -c0 / c1
    }
}

/// The greatest lower bound (`greatest`) or the least upper bound of the
/// cuts, exactly: only the cuts whose enclosure may attain it are divided
/// exactly (the filter of the thresholds, for the yaw torques).
fn extreme(cuts: &[Cut], greatest: bool) -> Option<Q23> {
    let bounds: Vec<Option<Interval>> = cuts.iter().map(Cut::bound_iv).collect();
    let known = bounds.iter().flatten();
    let best = if greatest {
        known.map(|b| b.lo()).fold(f64::NEG_INFINITY, f64::max)
    } else {
        known.map(|b| b.hi()).fold(f64::INFINITY, f64::min)
    };
    let may_attain = |b: &Option<Interval>| {
        b.is_none_or(|b| {
            if greatest {
                b.hi() >= best
            } else {
                b.lo() <= best
            }
        })
    };
    cuts.iter()
        .zip(&bounds)
        .filter(|(_, b)| may_attain(b))
        .map(|(c, _)| c.bound())
        .reduce(|a, b| if (b > a) == greatest { b } else { a })
}

/// Rank 3: the yaw row of the working columns is λ·(the first three rows);
/// T_z = λ·(w_0, w_1, w_2) for every wrench they produce.
fn determined(ca: &Matrix<Q23>, working: &[bool], w: &[Q23; 4]) -> Option<Q23> {
    let cols: Vec<usize> = (0..ca.cols()).filter(|&j| working[j]).collect();
    let sub = ca.select_columns(&cols);
    let lhs = sub.select_rows(&[0, 1, 2]).transpose();
    let rhs = Matrix::column(sub.row(3).to_vec());
    let lambda = lhs.solve_any(&rhs)?;
    Some((0..3).fold(Q23::zero(), |acc, i| acc + lambda[(i, 0)].mul_ref(&w[i])))
}

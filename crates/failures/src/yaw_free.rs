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
use crate::wrench_set::{FacetTable, Ranges, extents, sides};
use rotorproof_field::{Field, OrderedField, Q23, Sign};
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
    let mut lo: Option<Q23> = None;
    let mut hi: Option<Q23> = None;
    for f in table.spanned_by(&working) {
        // ξ·(w_0, w_1, w_2, 0) + t·ξ_3 within the facet's bounds.
        let b = f.at_hover.clone() - f.normal[3].mul_ref(&w[3]);
        let c = &f.normal[3];
        for (c0, c1) in bounds(f, &working, ranges, &unit, b, c) {
            // c0 + c1·t ≥ 0.
            match c1.sign() {
                Sign::Zero if c0.is_negative() => return None,
                Sign::Zero => {}
                Sign::Positive => raise(&mut lo, -c0 / c1),
                Sign::Negative => lower(&mut hi, -c0 / c1),
            }
        }
    }
    match (&lo, &hi) {
        (Some(l), Some(h)) if l > h => None,
        _ => Some(YawTorque { lo, hi }),
    }
}

/// The inequalities c0 + c1·t ≥ 0 one facet imposes on t.
fn bounds(
    f: &crate::wrench_set::Facet,
    working: &[bool],
    ranges: Option<&Ranges>,
    unit: &Ranges,
    b: Q23,
    c: &Q23,
) -> Vec<(Q23, Q23)> {
    match ranges {
        // b + c·t ≤ U and b + c·t ≥ −L.
        Some(r) => {
            let (up, down) = extents(f, working, r);
            vec![(up - b.clone(), -c.clone()), (b + down, c.clone())]
        }
        // A supporting facet of the cone: the point on its inner side.
        None => match sides(f, working, unit) {
            (true, false) => vec![(b, c.clone())],
            (false, true) => vec![(-b, -c.clone())],
            _ => Vec::new(),
        },
    }
}

fn raise(lo: &mut Option<Q23>, x: Q23) {
    if lo.as_ref().is_none_or(|cur| x > *cur) {
        *lo = Some(x);
    }
}

fn lower(hi: &mut Option<Q23>, x: Q23) {
    if hi.as_ref().is_none_or(|cur| x < *cur) {
        *hi = Some(x);
    }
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

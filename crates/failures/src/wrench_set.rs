//! The attainable wrench set of a set of working rotors, and whether the hover
//! wrench lies strictly inside it.
//!
//! With thrusts u_j ∈ [0, T] the set is the zonotope Z_T = {A·u}; without a
//! limit it is the cone {A·u : u ≥ 0}. When A (4 × k) has rank 4, every facet of
//! Z_T is parallel to a hyperplane spanned by three independent columns, with
//! normal ξ (the generalised cross product, ξ·v = det[v a_i a_j a_l]). Along ξ,
//! Z_T spans [−T·N, T·P] with P = Σ max(0, ξ·a_j), N = Σ max(0, −ξ·a_j), so
//! w is interior iff −T·N < ξ·w < T·P for every such ξ (Du, Quan & Cai 2015,
//! the ACAI construction). All of this is exact: ξ, P, N and ξ·w lie in
//! Q(√2,√3); only the Euclidean norm of ξ, used for the ACAI distance, is not,
//! and it never enters a decision.

use rotorproof_field::{Field, OrderedField, Q23, Sign};
use rotorproof_matrix::Matrix;

/// One candidate facet direction: the normal of the hyperplane spanned by
/// three rotors' columns, with its products against every rotor's column.
#[derive(Clone, Debug)]
pub struct Facet {
    pub spanned_by: [usize; 3],
    /// ξ·a_j for every rotor j (0-based, all rotors of the airframe).
    pub dots: Vec<Q23>,
    pub dot_signs: Vec<Sign>,
    /// ξ·w for the hover wrench w.
    pub at_hover: Q23,
    /// ‖ξ‖ in floating point, for the ACAI distance only.
    pub norm_f64: f64,
}

/// Every facet direction of the full rotor set, computed once per airframe and
/// shared by all failure patterns (a pattern uses the facets its working rotors span).
#[derive(Clone, Debug)]
pub struct FacetTable {
    pub facets: Vec<Facet>,
}

fn det3(m: [[&Q23; 3]; 3]) -> Q23 {
    let minor = |a: &Q23, b: &Q23, c: &Q23, d: &Q23| a.mul_ref(d) - b.mul_ref(c);
    m[0][0].mul_ref(&minor(m[1][1], m[1][2], m[2][1], m[2][2]))
        - m[0][1].mul_ref(&minor(m[1][0], m[1][2], m[2][0], m[2][2]))
        + m[0][2].mul_ref(&minor(m[1][0], m[1][1], m[2][0], m[2][1]))
}

/// ξ_r = (−1)^r · det of the 3 × 3 minor without row r, so that ξ·v = det[v a b c].
fn normal(a: &[Q23; 4], b: &[Q23; 4], c: &[Q23; 4]) -> [Q23; 4] {
    std::array::from_fn(|r| {
        let rows: Vec<usize> = (0..4).filter(|&i| i != r).collect();
        let m = [0, 1, 2].map(|k| [&a[rows[k]], &b[rows[k]], &c[rows[k]]]);
        let d = det3(m);
        if r % 2 == 0 { d } else { -d }
    })
}

fn dot(x: &[Q23; 4], y: &[Q23; 4]) -> Q23 {
    (0..4).fold(Q23::zero(), |acc, i| acc + x[i].mul_ref(&y[i]))
}

impl FacetTable {
    /// All triples of rotors with independent columns of `ca` (4 × n).
    pub fn new(ca: &Matrix<Q23>, hover: &[Q23; 4]) -> FacetTable {
        let n = ca.cols();
        let cols: Vec<[Q23; 4]> = (0..n)
            .map(|j| std::array::from_fn(|i| ca[(i, j)].clone()))
            .collect();
        let mut facets = Vec::new();
        for i in 0..n {
            for j in i + 1..n {
                for k in j + 1..n {
                    let xi = normal(&cols[i], &cols[j], &cols[k]);
                    if xi.iter().all(Q23::is_zero) {
                        continue;
                    }
                    let dots: Vec<Q23> = cols.iter().map(|c| dot(&xi, c)).collect();
                    let norm2: f64 = xi.iter().map(|x| x.to_f64().powi(2)).sum();
                    facets.push(Facet {
                        spanned_by: [i, j, k],
                        dot_signs: dots.iter().map(Q23::sign).collect(),
                        dots,
                        at_hover: dot(&xi, hover),
                        norm_f64: norm2.sqrt(),
                    });
                }
            }
        }
        FacetTable { facets }
    }

    /// The facets whose spanning rotors all work (`working[j]` for rotor j).
    pub fn spanned_by<'a>(&'a self, working: &'a [bool]) -> impl Iterator<Item = &'a Facet> + 'a {
        self.facets
            .iter()
            .filter(move |f| f.spanned_by.iter().all(|&r| working[r]))
    }
}

/// How the working rotors' products with ξ split: any positive, any negative.
pub(crate) fn sides(f: &Facet, working: &[bool]) -> (bool, bool) {
    let mut pos = false;
    let mut neg = false;
    for (s, _) in f.dot_signs.iter().zip(working).filter(|(_, w)| **w) {
        pos |= *s == Sign::Positive;
        neg |= *s == Sign::Negative;
    }
    (pos, neg)
}

/// P and N of the facet over the working rotors, exactly.
pub(crate) fn extents(f: &Facet, working: &[bool]) -> (Q23, Q23) {
    let mut p = Q23::zero();
    let mut n = Q23::zero();
    for ((d, s), _) in f
        .dots
        .iter()
        .zip(&f.dot_signs)
        .zip(working)
        .filter(|(_, w)| **w)
    {
        match s {
            Sign::Positive => p = p + d.clone(),
            Sign::Negative => n = n - d.clone(),
            Sign::Zero => {}
        }
    }
    (p, n)
}

/// The hover wrench is interior to the cone of the working rotors (no thrust limit).
/// Requires rank 4, which the caller establishes.
pub fn cone_interior(table: &FacetTable, working: &[bool]) -> bool {
    table.spanned_by(working).all(|f| cone_side_ok(f, working))
}

/// The plane of `f` does not separate the wrench from the working columns.
pub(crate) fn cone_side_ok(f: &Facet, working: &[bool]) -> bool {
    let (pos, neg) = sides(f, working);
    match f.at_hover.sign() {
        Sign::Positive => pos,
        Sign::Negative => neg,
        Sign::Zero => pos && neg,
    }
}

/// A positive fraction num/den with both parts positive, compared exactly.
#[derive(Clone, Debug)]
struct Ratio {
    num: Q23,
    den: Q23,
}

impl Ratio {
    fn exceeds(&self, other: &Ratio) -> bool {
        self.num.mul_ref(&other.den) > other.num.mul_ref(&self.den)
    }
}

/// The infimum T* of per-rotor thrust limits T for which the hover wrench is
/// interior to Z_T (compensable iff T > T*). Requires `cone_interior`.
/// Along ξ the constraints are T·P > ξ·w (when ξ·w > 0) and T·N > −ξ·w (when < 0).
pub fn min_thrust_limit(table: &FacetTable, working: &[bool]) -> Q23 {
    let mut best: Option<Ratio> = None;
    for f in table.spanned_by(working) {
        let b = &f.at_hover;
        let r = match b.sign() {
            Sign::Zero => continue,
            Sign::Positive => Ratio {
                num: b.clone(),
                den: extents(f, working).0,
            },
            Sign::Negative => Ratio {
                num: -b.clone(),
                den: extents(f, working).1,
            },
        };
        if best.as_ref().is_none_or(|cur| r.exceeds(cur)) {
            best = Some(r);
        }
    }
    best.map_or_else(Q23::zero, |r| r.num / r.den)
}

/// Signed distance from the hover wrench to the boundary of the attainable set:
/// its sign exact, its magnitude in f64 (ACAI of Du, Quan & Cai; the cone's own
/// supporting facets when there is no thrust limit). Requires rank 4.
pub fn acai(table: &FacetTable, working: &[bool], f_max: Option<&Q23>) -> f64 {
    let mut worst: Option<f64> = None;
    for f in table.spanned_by(working) {
        for (margin, valid) in facet_margins(f, working, f_max) {
            if valid {
                let v = signed_f64(&margin) / f.norm_f64;
                worst = Some(worst.map_or(v, |w| w.min(v)));
            }
        }
    }
    worst.unwrap_or(0.0)
}

/// The double nearest an exact value, with its exact sign (0 stays exactly 0).
fn signed_f64(x: &Q23) -> f64 {
    let m = x.to_f64().abs();
    match x.sign() {
        Sign::Negative => -m,
        Sign::Zero => 0.0,
        Sign::Positive => m,
    }
}

/// The unnormalised distances to the two sides of Z_T along ξ (T·P − ξ·w and
/// ξ·w + T·N), or, without a limit, to the cone's supporting facet when ξ is one.
fn facet_margins(f: &Facet, working: &[bool], f_max: Option<&Q23>) -> [(Q23, bool); 2] {
    let b = f.at_hover.clone();
    match f_max {
        Some(t) => {
            let (p, n) = extents(f, working);
            [(t.mul_ref(&p) - b.clone(), true), (b + t.mul_ref(&n), true)]
        }
        None => {
            let (pos, neg) = sides(f, working);
            [(b.clone(), !neg && pos), (-b, !pos && neg)]
        }
    }
}

//! The attainable wrench set of a set of working rotors, and whether the hover
//! wrench lies strictly inside it.
//!
//! With thrusts u_j ∈ [l_j, h_j] (l_j ≤ 0 < h_j; l_j < 0 for a reversible
//! motor) the set is the zonotope Z = {A·u}; without a limit it is the cone
//! {A·u : u ≥ 0}. When A (4 × k) has rank 4, every facet of Z is parallel to a
//! hyperplane spanned by three independent columns, with normal ξ (the
//! generalised cross product, ξ·v = det[v a_i a_j a_l]). Along ξ, Z spans
//! [−L, U] with U = Σ max(d_j·l_j, d_j·h_j) and L = −Σ min(d_j·l_j, d_j·h_j),
//! d_j = ξ·a_j, so w is interior iff −L < ξ·w < U for every such ξ (Du, Quan &
//! Cai 2015, the ACAI construction, with per-rotor ranges).
//!
//! Motor size is a scale s on every range, [s·l_j, s·h_j] ("bigger motors of
//! the same kind": a reversible motor keeps its reverse fraction). Because
//! 0 ∈ [l_j, h_j], the sets s·Z grow with s, and w is interior to s·Z iff
//! s·(−L) < ξ·w < s·U for every ξ, so the least s is a maximum of ratios. The
//! cone is the unit range [0, 1] scaled without bound. All of this is exact: ξ,
//! U, L and ξ·w lie in Q(√2,√3); only the Euclidean norm of ξ, used for the ACAI
//! distance, is not, and it never enters a decision.

use rotorproof_field::{Field, Interval, OrderedField, Q23, Sign};
use rotorproof_matrix::Matrix;
use std::ops::{Add, Mul, Neg, Sub};

/// The thrust range [lo_j, hi_j] of every rotor (0-based, all rotors of the
/// airframe), lo_j ≤ 0 < hi_j.
#[derive(Clone, Debug, PartialEq)]
pub struct Ranges {
    lo: Vec<Q23>,
    hi: Vec<Q23>,
    /// lo_j < 0, kept so that sign-only decisions need no arithmetic.
    reverses: Vec<bool>,
    /// The hi_j common to every rotor when none reverses (identical motors):
    /// the extents are then that factor times sums of products, one
    /// multiplication instead of one per rotor.
    common: Option<Q23>,
    /// Enclosures of lo, hi and common, for the filter.
    lo_iv: Vec<Interval>,
    hi_iv: Vec<Interval>,
    common_iv: Option<Interval>,
}

impl Ranges {
    /// The ranges [lo_j, hi_j]; the caller guarantees lo_j ≤ 0 < hi_j (a
    /// validated airframe does).
    pub fn new(lo: Vec<Q23>, hi: Vec<Q23>) -> Ranges {
        let reverses: Vec<bool> = lo.iter().map(Q23::is_negative).collect();
        let common = (!reverses.iter().any(|r| *r) && hi.windows(2).all(|w| w[0] == w[1]))
            .then(|| hi.first().cloned())
            .flatten();
        Ranges {
            lo_iv: lo.iter().map(Q23::to_interval).collect(),
            hi_iv: hi.iter().map(Q23::to_interval).collect(),
            common_iv: common.as_ref().map(Q23::to_interval),
            lo,
            hi,
            reverses,
            common,
        }
    }

    /// The upper ends hi_j.
    pub fn hi(&self) -> &[Q23] {
        &self.hi
    }

    /// The lower ends lo_j.
    pub fn lo(&self) -> &[Q23] {
        &self.lo
    }

    /// [0, 1] for each of `n` rotors: the shape of the cone, and the unit in
    /// which a threshold of uniform motors is a thrust in newtons.
    pub fn unit(n: usize) -> Ranges {
        Ranges::uniform(n, &Q23::one())
    }

    /// [0, f_max] for each of `n` rotors.
    pub fn uniform(n: usize, f_max: &Q23) -> Ranges {
        Ranges::new(vec![Q23::zero(); n], vec![f_max.clone(); n])
    }

    /// Whether (U > 0, L > 0) for products with these signs, from signs
    /// alone (every hi_j > 0): U gains from d_j > 0, and from d_j < 0 on a
    /// reversible rotor (lo_j < 0); L the other way round.
    pub fn sides(&self, signs: &[Sign], working: &[bool]) -> (bool, bool) {
        let mut pos = false;
        let mut neg = false;
        for j in (0..signs.len()).filter(|&j| working[j]) {
            let reverses = self.reverses[j];
            match signs[j] {
                Sign::Positive => {
                    pos = true;
                    neg |= reverses;
                }
                Sign::Negative => {
                    neg = true;
                    pos |= reverses;
                }
                Sign::Zero => {}
            }
        }
        (pos, neg)
    }

    /// The most and the least of Σ d_j·u_j over the working rotors' ranges:
    /// (U, L) with the set spanning [−L, U] along the direction with products d.
    pub fn extents(&self, dots: &[Q23], signs: &[Sign], working: &[bool]) -> (Q23, Q23) {
        let mut up = Q23::zero();
        let mut down = Q23::zero();
        let rotors = (0..dots.len()).filter(|&j| working[j] && signs[j] != Sign::Zero);
        if let Some(c) = &self.common {
            for j in rotors {
                match signs[j] {
                    Sign::Positive => up = up + dots[j].clone(),
                    _ => down = down - dots[j].clone(),
                }
            }
            return if c.is_one() {
                (up, down)
            } else {
                (c.mul_ref(&up), c.mul_ref(&down))
            };
        }
        for j in rotors {
            let d = &dots[j];
            let (far, near) = match signs[j] {
                Sign::Positive => (&self.hi[j], &self.lo[j]),
                _ => (&self.lo[j], &self.hi[j]),
            };
            // d > 0: U gains d·hi, L gains −d·lo; d < 0 the other way round.
            if !far.is_zero() {
                up = up + d.mul_ref(far);
            }
            if !near.is_zero() {
                down = down - d.mul_ref(near);
            }
        }
        (up, down)
    }

    /// Enclosures of (U, L) from enclosures of the products: [`Ranges::extents`]
    /// in interval arithmetic, the same sums in the same order.
    pub fn extents_iv(
        &self,
        dots: &[Interval],
        signs: &[Sign],
        working: &[bool],
    ) -> (Interval, Interval) {
        let mut up = Interval::ZERO;
        let mut down = Interval::ZERO;
        let rotors = (0..dots.len()).filter(|&j| working[j] && signs[j] != Sign::Zero);
        if let Some(c) = self.common_iv {
            for j in rotors {
                match signs[j] {
                    Sign::Positive => up = up + dots[j],
                    _ => down = down - dots[j],
                }
            }
            return (c * up, c * down);
        }
        for j in rotors {
            let (far, near) = match signs[j] {
                Sign::Positive => (self.hi_iv[j], self.lo_iv[j]),
                _ => (self.lo_iv[j], self.hi_iv[j]),
            };
            up = up + dots[j] * far;
            down = down - dots[j] * near;
        }
        (up, down)
    }
}

/// One candidate facet direction: a hyperplane spanned by rotors' columns,
/// with its normal's products against every rotor's column. Triples spanning
/// the same hyperplane share one facet (the columns of all rotors with one
/// spin lie in T_z = ±c_m·F_z, so every frame has such hyperplanes, and a
/// symmetric frame many more), which removes exact ties between facets.
#[derive(Clone, Debug)]
pub struct Facet {
    /// The first triple (rotors from 0) that spans the hyperplane; a pair in
    /// a [`FacetTable::yaw_free`] table.
    pub spanned_by: Vec<usize>,
    /// Every independent triple (pair) of rotors spanning it, as bit masks:
    /// the facet counts for a pattern when one of them works.
    pub spans: Vec<u32>,
    /// Bit j set when rotor j's column lies on the hyperplane (ξ·a_j = 0).
    pub zero_mask: u32,
    /// The normal ξ (yaw entry 0 in a yaw-free table).
    pub normal: [Q23; 4],
    /// ξ's yaw entry ξ_3 enclosed, and its exact sign.
    pub yaw_iv: Interval,
    pub yaw_sign: Sign,
    /// ξ·a_j for every rotor j (0-based, all rotors of the airframe).
    pub dots: Vec<Q23>,
    pub dot_signs: Vec<Sign>,
    /// Enclosures of `dots`, for the filter.
    pub dots_iv: Vec<Interval>,
    /// ξ·w for the hover wrench w.
    pub at_hover: Q23,
    pub at_hover_sign: Sign,
    pub at_hover_iv: Interval,
    /// ‖ξ‖ in floating point, for the ACAI distance only.
    pub norm_f64: f64,
}

impl Facet {
    /// Working rotors spanning the hyperplane (rotors from 0).
    pub fn spanning(&self, working: &[bool]) -> Option<Vec<usize>> {
        self.spans.iter().find_map(|&t| {
            let r: Vec<usize> = (0..working.len()).filter(|&j| t >> j & 1 == 1).collect();
            r.iter().all(|&j| working[j]).then_some(r)
        })
    }
}

/// Every facet direction of the full rotor set, computed once per airframe and
/// shared by all failure patterns (a pattern uses the facets its working rotors span).
#[derive(Clone, Debug)]
pub struct FacetTable {
    pub facets: Vec<Facet>,
}

/// What the normal's formula needs: exact values and enclosures alike.
trait Ring:
    Clone + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self>
{
    fn nought() -> Self;
}

impl Ring for Q23 {
    fn nought() -> Q23 {
        Field::zero()
    }
}

impl Ring for Interval {
    fn nought() -> Interval {
        Interval::ZERO
    }
}

/// The 2 × 2 minors a[p]·b[q] − a[q]·b[p] of two columns, rows p < q, shared
/// by every normal through those two columns.
fn minors2<T: Ring>(a: &[T; 4], b: &[T; 4]) -> [[T; 4]; 4] {
    std::array::from_fn(|p| {
        std::array::from_fn(|q| {
            if p < q {
                a[p].clone() * b[q].clone() - a[q].clone() * b[p].clone()
            } else {
                T::nought()
            }
        })
    })
}

/// ξ_r = (−1)^r · det of the 3 × 3 minor of [a b c] without row r, so that
/// ξ·v = det[v a b c]; each 3 × 3 determinant expanded along c, over the
/// shared minors `m` of (a, b).
fn normal<T: Ring>(m: &[[T; 4]; 4], c: &[T; 4]) -> [T; 4] {
    std::array::from_fn(|r| {
        let s: Vec<usize> = (0..4).filter(|&i| i != r).collect();
        let term = |x: usize, p: usize, q: usize| c[x].clone() * m[p][q].clone();
        let d = term(s[0], s[1], s[2]) - term(s[1], s[0], s[2]) + term(s[2], s[0], s[1]);
        if r % 2 == 0 { d } else { -d }
    })
}

/// a × b in the first three rows (the yaw entry 0), so that ξ·c = det[c a b]
/// there.
fn cross(a: &[Q23; 4], b: &[Q23; 4]) -> [Q23; 4] {
    let m = |p: usize, q: usize| a[p].mul_ref(&b[q]) - a[q].mul_ref(&b[p]);
    [m(1, 2), m(2, 0), m(0, 1), Q23::zero()]
}

fn dot(x: &[Q23; 4], y: &[Q23; 4]) -> Q23 {
    (0..4).fold(Q23::zero(), |acc, i| acc + x[i].mul_ref(&y[i]))
}

/// The facet spanned by rotors i < j < k, `None` when their columns are dependent.
fn facet(
    cols: &[[Q23; 4]],
    m: &[[Q23; 4]; 4],
    [i, j, k]: [usize; 3],
    hover: &[Q23; 4],
) -> Option<Facet> {
    let xi = normal(m, &cols[k]);
    facet_of_normal(cols, xi, &[i, j, k], hover)
}

/// The facet with normal `xi` through the columns `spanned_by`, `None` when
/// `xi` is zero (the columns are dependent).
fn facet_of_normal(
    cols: &[[Q23; 4]],
    xi: [Q23; 4],
    spanned_by: &[usize],
    hover: &[Q23; 4],
) -> Option<Facet> {
    if xi.iter().all(Q23::is_zero) {
        return None;
    }
    // ξ·a vanishes for the spanning columns.
    let dots: Vec<Q23> = (0..cols.len())
        .map(|l| {
            if spanned_by.contains(&l) {
                Q23::zero()
            } else {
                dot(&xi, &cols[l])
            }
        })
        .collect();
    let dots_iv: Vec<Interval> = dots.iter().map(Q23::to_interval).collect();
    let norm2: f64 = xi.iter().map(|x| x.to_f64().powi(2)).sum();
    let at_hover = dot(&xi, hover);
    let at_hover_iv = at_hover.to_interval();
    let yaw_iv = xi[3].to_interval();
    let sign = |x: &Q23, iv: Interval| iv.sign().unwrap_or_else(|| x.sign());
    let dot_signs: Vec<Sign> = dots
        .iter()
        .zip(&dots_iv)
        .map(|(d, iv)| sign(d, *iv))
        .collect();
    Some(Facet {
        spanned_by: spanned_by.to_vec(),
        spans: vec![spanned_by.iter().fold(0, |m, l| m | 1 << l)],
        zero_mask: (0..dot_signs.len())
            .filter(|&l| dot_signs[l] == Sign::Zero)
            .fold(0, |m, l| m | 1 << l),
        dot_signs,
        dots_iv,
        dots,
        at_hover_sign: sign(&at_hover, at_hover_iv),
        at_hover_iv,
        at_hover,
        norm_f64: norm2.sqrt(),
        yaw_iv,
        yaw_sign: sign(&xi[3], yaw_iv),
        normal: xi,
    })
}

impl FacetTable {
    /// One facet per hyperplane spanned by three independent columns of `ca`
    /// (4 × n), in the order of the first triple spanning it. A triple whose
    /// rotors all lie on a known facet's hyperplane spans that hyperplane when
    /// independent, which its normal's enclosure shows without exact work.
    pub fn new(ca: &Matrix<Q23>, hover: &[Q23; 4]) -> FacetTable {
        let n = ca.cols();
        let cols: Vec<[Q23; 4]> = (0..n)
            .map(|j| std::array::from_fn(|i| ca[(i, j)].clone()))
            .collect();
        let cols_iv: Vec<[Interval; 4]> = cols
            .iter()
            .map(|c| c.each_ref().map(Q23::to_interval))
            .collect();
        let mut facets: Vec<Facet> = Vec::new();
        for i in 0..n {
            for j in i + 1..n {
                let m_iv = minors2(&cols_iv[i], &cols_iv[j]);
                let mut m: Option<[[Q23; 4]; 4]> = None;
                for k in j + 1..n {
                    let t: u32 = 1 << i | 1 << j | 1 << k;
                    let known = facets.iter().position(|f| f.zero_mask & t == t);
                    let Some(h) = known else {
                        let m = m.get_or_insert_with(|| minors2(&cols[i], &cols[j]));
                        facets.extend(facet(&cols, m, [i, j, k], hover));
                        continue;
                    };
                    let certain = normal(&m_iv, &cols_iv[k])
                        .iter()
                        .any(|x| x.sign().is_some_and(|s| s != Sign::Zero));
                    let independent = certain || {
                        let m = m.get_or_insert_with(|| minors2(&cols[i], &cols[j]));
                        !normal(m, &cols[k]).iter().all(Q23::is_zero)
                    };
                    if independent {
                        facets[h].spans.push(t);
                    }
                }
            }
        }
        FacetTable { facets }
    }

    /// The facets of the yaw-free question: the projection of the attainable
    /// set onto (F_z, T_x, T_y), T_z left free. Its facets are planes spanned
    /// by two independent projected columns, with normal ξ = a_i × a_j
    /// (ξ·v = det[v a_i a_j] in those rows), stored with a zero yaw entry so
    /// that every product and extent is the one of the full table's code.
    pub fn yaw_free(ca: &Matrix<Q23>, hover: &[Q23; 4]) -> FacetTable {
        let n = ca.cols();
        let cols: Vec<[Q23; 4]> = (0..n)
            .map(|j| {
                std::array::from_fn(|i| {
                    if i < 3 {
                        ca[(i, j)].clone()
                    } else {
                        Q23::zero()
                    }
                })
            })
            .collect();
        let mut facets: Vec<Facet> = Vec::new();
        for i in 0..n {
            for j in i + 1..n {
                let xi = cross(&cols[i], &cols[j]);
                if xi.iter().all(Q23::is_zero) {
                    continue;
                }
                let t: u32 = 1 << i | 1 << j;
                match facets.iter().position(|f| f.zero_mask & t == t) {
                    Some(h) => facets[h].spans.push(t),
                    None => facets.extend(facet_of_normal(&cols, xi, &[i, j], hover)),
                }
            }
        }
        FacetTable { facets }
    }

    /// The facets whose spanning rotors all work (`working[j]` for rotor j).
    pub fn spanned_by<'a>(&'a self, working: &'a [bool]) -> impl Iterator<Item = &'a Facet> + 'a {
        let failed = working
            .iter()
            .enumerate()
            .filter(|(_, w)| !**w)
            .fold(0u32, |m, (j, _)| m | 1 << j);
        self.facets
            .iter()
            .filter(move |f| f.spans.iter().any(|t| t & failed == 0))
    }
}

/// (U, L) of the facet over the working rotors' ranges, exactly: the set
/// spans [−L, U] along ξ.
pub(crate) fn extents(f: &Facet, working: &[bool], ranges: &Ranges) -> (Q23, Q23) {
    ranges.extents(&f.dots, &f.dot_signs, working)
}

/// Whether the ranges, scaled up without bound, reach past both sides of the
/// facet: (U > 0, L > 0). For the unit range: some product positive, some negative.
pub(crate) fn sides(f: &Facet, working: &[bool], shape: &Ranges) -> (bool, bool) {
    shape.sides(&f.dot_signs, working)
}

/// The hover wrench is interior to s·Z for some scale s (for f_min = 0: to
/// the cone of the working rotors, thrusts in [0, ∞)). Requires rank 4, which
/// the caller establishes.
pub fn cone_interior(table: &FacetTable, working: &[bool], shape: &Ranges) -> bool {
    table
        .spanned_by(working)
        .all(|f| cone_side_ok(f, working, shape))
}

/// The plane of `f` does not separate the wrench from every scaled set.
pub(crate) fn cone_side_ok(f: &Facet, working: &[bool], shape: &Ranges) -> bool {
    let (pos, neg) = sides(f, working, shape);
    match f.at_hover_sign {
        Sign::Positive => pos,
        Sign::Negative => neg,
        Sign::Zero => pos && neg,
    }
}

/// A positive fraction num/den with both parts positive, compared exactly.
pub(crate) struct Ratio {
    pub(crate) num: Q23,
    pub(crate) den: Q23,
}

impl Ratio {
    pub(crate) fn exceeds(&self, other: &Ratio) -> bool {
        self.num.mul_ref(&other.den) > other.num.mul_ref(&self.den)
    }
}

/// The constraint facet `f` puts on the scale: s > ratio, with the ratio's
/// exact parts (None when ξ·w = 0 constrains nothing).
pub(crate) fn exact_ratio(f: &Facet, working: &[bool], shape: &Ranges) -> Option<Ratio> {
    let (up, down) = extents(f, working, shape);
    match f.at_hover_sign {
        Sign::Zero => None,
        Sign::Positive => Some(Ratio {
            num: f.at_hover.clone(),
            den: up,
        }),
        Sign::Negative => Some(Ratio {
            num: -f.at_hover.clone(),
            den: down,
        }),
    }
}

/// The infimum s* of scales s for which the hover wrench is interior to
/// s·Z(`shape`) (compensable iff s > s*). Requires `cone_interior`. Along ξ
/// the constraints are s·U > ξ·w (when ξ·w > 0) and s·L > −ξ·w (when < 0).
/// For the unit shape s* is the least uniform thrust limit T*, in newtons.
pub fn min_scale(table: &FacetTable, working: &[bool], shape: &Ranges) -> Q23 {
    let mut best: Option<Ratio> = None;
    for r in table
        .spanned_by(working)
        .filter_map(|f| exact_ratio(f, working, shape))
    {
        if best.as_ref().is_none_or(|cur| r.exceeds(cur)) {
            best = Some(r);
        }
    }
    best.map_or_else(Q23::zero, |r| r.num / r.den)
}

/// The double nearest an exact value, with its exact sign (0 stays exactly 0).
pub(crate) fn signed_f64(x: &Q23) -> f64 {
    let m = x.to_f64().abs();
    match x.sign() {
        Sign::Negative => -m,
        Sign::Zero => 0.0,
        Sign::Positive => m,
    }
}

/// Signed distance from the hover wrench to the boundary of the attainable set:
/// its sign exact, its magnitude in f64 (ACAI of Du, Quan & Cai; the cone's own
/// supporting facets when there is no thrust limit). Requires rank 4.
/// `shape`: the ranges, or the unit range when there is no limit.
pub fn acai(table: &FacetTable, working: &[bool], ranges: Option<&Ranges>, shape: &Ranges) -> f64 {
    let mut worst: Option<f64> = None;
    for f in table.spanned_by(working) {
        for (margin, valid) in facet_margins(f, working, ranges, shape) {
            if valid {
                let v = signed_f64(&margin) / f.norm_f64;
                worst = Some(worst.map_or(v, |w| w.min(v)));
            }
        }
    }
    worst.unwrap_or(0.0)
}

/// The unnormalised distances to the two sides of Z along ξ (U − ξ·w and
/// ξ·w + L), or, without a limit, to the cone's supporting facet when ξ is one.
fn facet_margins(
    f: &Facet,
    working: &[bool],
    ranges: Option<&Ranges>,
    shape: &Ranges,
) -> [(Q23, bool); 2] {
    let b = f.at_hover.clone();
    match ranges {
        Some(r) => {
            let (up, down) = extents(f, working, r);
            [(up - b.clone(), true), (b + down, true)]
        }
        None => {
            let (pos, neg) = sides(f, working, shape);
            [(b.clone(), !neg && pos), (-b, !pos && neg)]
        }
    }
}

//! Routh–Hurwitz and the half-plane root split against polynomials built
//! from known roots, plus independent low-degree criteria.

use crate::common;

use common::*;
use proptest::prelude::*;
use rotorproof_field::testing::small_nonzero_q;
use rotorproof_field::{Field, OrderedField, Q, Q23};
use rotorproof_poly::{
    HalfPlaneRoots, NotHurwitz, Poly, RatFn, count_rhp_roots, half_plane_roots, routh_array,
    routh_hurwitz,
};

fn pos_q() -> impl Strategy<Value = Q> {
    (1i64..=20, 1i64..=6).prop_map(|(n, d)| Q::new(n, d))
}

/// A factor with a known root location, and how many roots it puts where.
#[derive(Clone, Debug)]
enum Factor {
    /// s + a, a > 0
    StableReal(Q),
    /// s² + bs + c, b, c > 0
    StableQuad(Q, Q),
    /// s − a, a > 0
    UnstableReal(Q),
    /// s² − bs + c, b, c > 0
    UnstableQuad(Q, Q),
    /// s
    Origin,
    /// s² + c, c > 0: ±i√c
    AxisPair(Q),
    /// s² − a², a > 0: one root on each side
    MirrorPair(Q),
}

impl Factor {
    fn poly(&self) -> Poly<Q> {
        let one = Q::one();
        let z = Q::zero();
        match self {
            Factor::StableReal(a) => Poly::from_coeffs(vec![a.clone(), one]),
            Factor::StableQuad(b, c) => Poly::from_coeffs(vec![c.clone(), b.clone(), one]),
            Factor::UnstableReal(a) => Poly::from_coeffs(vec![-a.clone(), one]),
            Factor::UnstableQuad(b, c) => Poly::from_coeffs(vec![c.clone(), -b.clone(), one]),
            Factor::Origin => Poly::x(),
            Factor::AxisPair(c) => Poly::from_coeffs(vec![c.clone(), z, one]),
            Factor::MirrorPair(a) => Poly::from_coeffs(vec![-(a * a), z, one]),
        }
    }

    /// (left, axis, right)
    fn split(&self) -> (usize, usize, usize) {
        match self {
            Factor::StableReal(_) => (1, 0, 0),
            Factor::StableQuad(..) => (2, 0, 0),
            Factor::UnstableReal(_) => (0, 0, 1),
            Factor::UnstableQuad(..) => (0, 0, 2),
            Factor::Origin => (0, 1, 0),
            Factor::AxisPair(_) => (0, 2, 0),
            Factor::MirrorPair(_) => (1, 0, 1),
        }
    }
}

fn stable_factor() -> impl Strategy<Value = Factor> {
    prop_oneof![
        pos_q().prop_map(Factor::StableReal),
        (pos_q(), pos_q()).prop_map(|(b, c)| Factor::StableQuad(b, c)),
    ]
}

fn any_factor() -> impl Strategy<Value = Factor> {
    prop_oneof![
        3 => stable_factor(),
        1 => pos_q().prop_map(Factor::UnstableReal),
        1 => (pos_q(), pos_q()).prop_map(|(b, c)| Factor::UnstableQuad(b, c)),
        1 => Just(Factor::Origin),
        1 => pos_q().prop_map(Factor::AxisPair),
        1 => pos_q().prop_map(Factor::MirrorPair),
    ]
}

/// A factor with a root of nonnegative real part.
fn bad_factor() -> impl Strategy<Value = Factor> {
    prop_oneof![
        pos_q().prop_map(Factor::UnstableReal),
        (pos_q(), pos_q()).prop_map(|(b, c)| Factor::UnstableQuad(b, c)),
        Just(Factor::Origin),
        pos_q().prop_map(Factor::AxisPair),
        pos_q().prop_map(Factor::MirrorPair),
        // s² + c is also the b = 0 edge of s² − bs + c.
    ]
}

fn build(factors: &[Factor], k: &Q) -> Poly<Q> {
    factors
        .iter()
        .map(Factor::poly)
        .product::<Poly<Q>>()
        .scale(k)
}

fn expected_split(factors: &[Factor]) -> HalfPlaneRoots {
    let (l, a, r) = factors
        .iter()
        .map(Factor::split)
        .fold((0, 0, 0), |acc, s| (acc.0 + s.0, acc.1 + s.1, acc.2 + s.2));
    HalfPlaneRoots {
        left: l,
        imaginary_axis: a,
        right: r,
    }
}

fn assert_certificate<F: OrderedField>(p: &Poly<F>, column: &[F]) {
    let n = p.degree().expect("nonzero");
    assert_eq!(column.len(), n + 1);
    let lead = p.leading_coeff().expect("nonzero").sign();
    assert!(
        column.iter().all(|c| c.sign() == lead),
        "column {column:?} for {p}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn products_of_stable_factors_are_hurwitz(
        factors in prop::collection::vec(stable_factor(), 0..5),
        k in small_nonzero_q(),
    ) {
        let p = build(&factors, &k);
        let v = routh_hurwitz(&p);
        prop_assert!(v.is_hurwitz(), "{} : {:?}", p, v);
        assert_certificate(&p, &v.first_column);
        prop_assert_eq!(count_rhp_roots(&p), Some(0));
    }

    #[test]
    fn one_bad_factor_spoils_it(
        factors in prop::collection::vec(stable_factor(), 0..4),
        bad in bad_factor(),
        k in small_nonzero_q(),
    ) {
        let mut all = factors;
        all.push(bad);
        let p = build(&all, &k);
        let v = routh_hurwitz(&p);
        prop_assert!(!v.is_hurwitz(), "{} : {:?}", p, v);
    }

    #[test]
    fn half_plane_split_matches_construction(
        factors in prop::collection::vec(any_factor(), 0..5),
        repeat in 0usize..2,
        k in small_nonzero_q(),
    ) {
        let mut all = factors.clone();
        if repeat == 1 && !factors.is_empty() {
            all.push(factors[0].clone()); // a repeated factor
        }
        let p = build(&all, &k);
        let expected = expected_split(&all);
        prop_assert_eq!(half_plane_roots(&p), Some(expected), "p = {}", p);
        let v = routh_hurwitz(&p);
        prop_assert_eq!(v.is_hurwitz(), expected.imaginary_axis == 0 && expected.right == 0);
        // Where the classical array is regular, its sign changes count the RHP roots.
        if let Some(NotHurwitz::SignChanges { changes }) = v.obstruction {
            prop_assert_eq!(changes, expected.right);
            prop_assert_eq!(expected.imaginary_axis, 0);
        }
    }

    /// Independent criterion: s³ + as² + bs + c is Hurwitz iff a, b, c > 0 and ab > c.
    #[test]
    fn cubic_criterion(a in -5i64..8, b in -5i64..8, c in -5i64..8, k in small_nonzero_q()) {
        let p = pq(&[c, b, a, 1]).scale(&k);
        let expected = a > 0 && b > 0 && c > 0 && a * b > c;
        let v = routh_hurwitz(&p);
        prop_assert_eq!(v.is_hurwitz(), expected, "{}", p);
        if expected {
            assert_certificate(&p, &v.first_column);
        }
    }

    /// Q(√2,√3) roots: products of (s + a) with a > 0 in Q23 are Hurwitz,
    /// and replacing one root by its mirror image breaks it.
    #[test]
    fn q23_known_roots(raw in prop::collection::vec((0i64..=3, 0i64..=2, 0i64..=2), 1..4)) {
        let roots: Vec<Q23> = raw
            .iter()
            .map(|&(a, b, c)| Q23::new(Q::from(a), Q::from(b), Q::from(c), Q::zero()))
            .filter(|r| r.is_positive())
            .collect();
        prop_assume!(!roots.is_empty());
        let p: Poly<Q23> = roots.iter().map(|a| lin(&-a.clone())).product();
        let v = routh_hurwitz(&p);
        prop_assert!(v.is_hurwitz());
        assert_certificate(&p, &v.first_column);
        let flipped = p.div_exact(&lin(&-roots[0].clone())).expect("factor") * lin(&roots[0]);
        prop_assert!(!routh_hurwitz(&flipped).is_hurwitz());
        prop_assert_eq!(count_rhp_roots(&flipped), Some(1));
    }
}

#[test]
fn low_degrees() {
    let v = routh_hurwitz(&pq(&[5]));
    assert!(v.is_hurwitz());
    assert_eq!(v.first_column, vec![qi(5)]);
    assert!(routh_hurwitz(&pq(&[1, 1])).is_hurwitz());
    assert!(routh_hurwitz(&pq(&[-1, -1])).is_hurwitz());
    assert_eq!(
        routh_hurwitz(&pq(&[-1, 1])).obstruction,
        Some(NotHurwitz::CoefficientSign { index: 0 })
    );
    assert_eq!(
        routh_hurwitz(&pq(&[0, 1])).obstruction,
        Some(NotHurwitz::CoefficientSign { index: 0 })
    );
    let z = routh_hurwitz(&Poly::<Q>::zero());
    assert_eq!(z.obstruction, Some(NotHurwitz::ZeroPolynomial));
    assert_eq!(half_plane_roots(&Poly::<Q>::zero()), None);
    assert_eq!(
        half_plane_roots(&pq(&[3])),
        Some(HalfPlaneRoots {
            left: 0,
            imaginary_axis: 0,
            right: 0
        })
    );
}

#[test]
fn hand_computed_arrays() {
    // s³ + 2s² + 3s + 4: rows [1, 3], [2, 4], [(2·3 − 1·4)/2 = 1], [4].
    let v = routh_hurwitz(&pq(&[4, 3, 2, 1]));
    assert!(v.is_hurwitz());
    assert_eq!(v.first_column, vec![qi(1), qi(2), qi(1), qi(4)]);
    // s³ + s² + s + 2: third entry (1 − 2)/1 = −1, two sign changes = two RHP roots.
    let p = pq(&[2, 1, 1, 1]);
    let v = routh_hurwitz(&p);
    assert_eq!(v.first_column, vec![qi(1), qi(1), qi(-1), qi(2)]);
    assert_eq!(v.obstruction, Some(NotHurwitz::SignChanges { changes: 2 }));
    assert_eq!(count_rhp_roots(&p), Some(2));
    // (s² + 1)(s² + s + 1) = s⁴ + s³ + 2s² + s + 1: positive coefficients, but
    // rows [1, 2, 1], [1, 1], [1, 1], [0]: a zero in the first column (roots ±i).
    let p = pq(&[1, 1, 2, 1, 1]);
    let v = routh_hurwitz(&p);
    assert_eq!(v.first_column, vec![qi(1), qi(1), qi(1), qi(0)]);
    assert_eq!(
        v.obstruction,
        Some(NotHurwitz::ZeroInFirstColumn { row: 3 })
    );
    assert_eq!(
        half_plane_roots(&p),
        Some(HalfPlaneRoots {
            left: 2,
            imaginary_axis: 2,
            right: 0
        })
    );
    // s² + 1: zero s-coefficient.
    assert_eq!(
        routh_hurwitz(&pq(&[1, 0, 1])).obstruction,
        Some(NotHurwitz::CoefficientSign { index: 1 })
    );
    assert_eq!(
        routh_array(&pq(&[1, 0, 1])).rows,
        vec![vec![qi(1), qi(1)], vec![qi(0)]]
    );
    assert!(!routh_array(&pq(&[1, 0, 1])).is_complete());
    assert!(routh_array(&pq(&[4, 3, 2, 1])).is_complete());
}

/// (s + √2)(s + √3) = s² + (√2 + √3)s + √6: column [1, √2 + √3, √6].
#[test]
fn q23_example() {
    let (r2, r3) = (Q23::sqrt2(), Q23::sqrt3());
    let p = lin(&-r2.clone()) * lin(&-r3.clone());
    let v = routh_hurwitz(&p);
    assert!(v.is_hurwitz());
    assert_eq!(
        v.first_column,
        vec![Q23::one(), r2.clone() + r3.clone(), Q23::sqrt6()]
    );
    let q = lin(&r2) * lin(&-r3.clone());
    assert!(!routh_hurwitz(&q).is_hurwitz());
    assert_eq!(
        half_plane_roots(&q),
        Some(HalfPlaneRoots {
            left: 1,
            imaginary_axis: 0,
            right: 1
        })
    );
    // s² + √2 s + √3 (complex pair, Re = −√2/2).
    assert!(
        routh_hurwitz(&Poly::from_coeffs(vec![r3.clone(), r2.clone(), Q23::one()])).is_hurwitz()
    );
    // s² − (√3 − √2)s + 1: complex pair with Re = (√3 − √2)/2 > 0.
    let bad = Poly::from_coeffs(vec![Q23::one(), r2 - r3, Q23::one()]);
    assert_eq!(count_rhp_roots(&bad), Some(2));
}

/// The array works over Q(m): s³ + ms² + 2s + 1 has first column [1, m, (2m − 1)/m, 1].
#[test]
fn symbolic_first_column() {
    let m = RatFn::<Q>::x();
    let c = |n: i64| RatFn::<Q>::from_i64(n);
    let p = Poly::from_coeffs(vec![c(1), c(2), m.clone(), c(1)]);
    let array = routh_array(&p);
    assert!(array.is_complete());
    let third = RatFn::new(pq(&[-1, 2]), pq(&[0, 1])).expect("nonzero");
    assert_eq!(array.first_column(), vec![c(1), m, third, c(1)]);
}

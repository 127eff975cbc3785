//! (iv) The LDS decomposition K_p = L_s·D_s·S.

use crate::common;

use common::*;
use proptest::prelude::*;
use rotorproof_field::testing::small_q;
use rotorproof_field::{Field, OrderedField, Q, Sign};
use rotorproof_interactor::{
    LdsError, lds, lds_with_scale, leading_minors, left_interactor, sign_pattern,
};
use rotorproof_matrix::Matrix;
use rotorproof_multipoly::RatFunc;

fn assert_lds_q(kp: &Matrix<Q>, gammas: &[Q]) {
    let d = lds(kp, gammas).expect("all minors nonzero");
    assert_eq!(d.reconstruct(), *kp);
    assert!(d.ls.is_unit_lower_triangular());
    assert!(d.s.is_symmetric());
    assert!(d.s.is_positive_definite());
    // D_s = diag(sign(Δ_k/Δ_{k−1})·γ_k).
    let minors = kp.leading_principal_minors();
    for k in 0..minors.len() {
        let prev = if k == 0 {
            Q::one()
        } else {
            minors[k - 1].clone()
        };
        let sign = (minors[k].clone() / prev).sign();
        assert_eq!(d.ds[k].sign(), sign);
        assert_eq!(d.ds[k].abs(), gammas[k]);
    }
}

/// The hover K_p at ψ with tan(ψ/2) = 1/2: Δ = (+, −, −, −), so the
/// ratios Δ_k/Δ_{k−1} — the signs of D_s — are (+, −, +, +).
#[test]
fn hover_kp_lds() {
    let p = QuadParams::numeric();
    let (sin, cos) = half_angle(&q(1, 2));
    let sys = quad_hover(&p, &sin, &cos);
    let x = left_interactor(sys.a(), sys.b(), sys.c()).unwrap();
    assert_lds_q(&x.kp, &[qi(1), qi(1), qi(1), qi(1)]);
    assert_lds_q(&x.kp, &[q(1, 3), qi(5), q(7, 2), qi(2)]);
    let d = lds(&x.kp, &vec![qi(1); 4]).unwrap();
    assert_eq!(
        d.ds_signs(),
        vec![
            Sign::Positive,
            Sign::Negative,
            Sign::Positive,
            Sign::Positive
        ]
    );
    assert_eq!(sign_pattern(&leading_minors(&x.kp).unwrap()), "+---");
}

#[test]
fn lds_errors() {
    let k = mat::<Q>(&[&[0, 1], &[1, 0]]);
    assert_eq!(lds(&k, &[qi(1), qi(1)]), Err(LdsError::ZeroMinor { k: 1 }));
    let singular = mat::<Q>(&[&[1, 2], &[2, 4]]);
    assert_eq!(
        lds(&singular, &[qi(1), qi(1)]),
        Err(LdsError::ZeroMinor { k: 2 })
    );
    let k = mat::<Q>(&[&[2, 1], &[1, -3]]);
    assert_eq!(
        lds(&k, &[qi(1), qi(0)]),
        Err(LdsError::NonPositiveGamma { k: 2 })
    );
    assert_eq!(
        lds(&k, &[qi(1)]),
        Err(LdsError::WrongLength {
            expected: 2,
            found: 1
        })
    );
    assert_eq!(
        lds_with_scale(&k, &[qi(0), qi(1)]),
        Err(LdsError::ZeroScale { k: 1 })
    );
    let rect = mat::<Q>(&[&[1, 2]]);
    assert_eq!(
        lds(&rect, &[qi(1)]),
        Err(LdsError::NotSquare { rows: 1, cols: 2 })
    );
}

/// With a prescribed D_s of the wrong signs S is still symmetric and the
/// identity still holds, but S is indefinite (Sylvester's law of inertia).
#[test]
fn wrong_signs_give_an_indefinite_s() {
    let k = mat::<Q>(&[&[2, 1], &[1, -3]]); // d = (2, −7/2)
    let d = lds_with_scale(&k, &[qi(1), qi(1)]).unwrap();
    assert_eq!(d.reconstruct(), k);
    assert!(d.s.is_symmetric());
    assert!(!d.s.is_positive_definite());
}

/// Symbolically: the hover K_p over Q(m, J, t) with D_s = diag(1, −1, 1, 1)
/// (the signs when cos ψ > 0) decomposes exactly with a symmetric S.
#[test]
fn symbolic_hover_lds() {
    let v = RatFunc::var;
    let p = QuadParams::symbolic();
    let (sin, cos) = half_angle(&v("t"));
    let kp = hover_kp(&p, &sin, &cos);
    let ds = [
        RatFunc::one(),
        -RatFunc::one(),
        RatFunc::one(),
        RatFunc::one(),
    ];
    let d = lds_with_scale(&kp, &ds).unwrap();
    // Compared through differences: equality of functions does not depend
    // on both sides being fully reduced (RatFunc addition can currently
    // return an unreduced sum, e.g. (J_x·t + J_y·t)/(J_xJ_y(t²+1)) − t/(J_y(t²+1))).
    let same = |x: &Matrix<RatFunc>, y: &Matrix<RatFunc>| (x - y).is_zero();
    assert!(same(&d.reconstruct(), &kp));
    assert!(d.ls.is_unit_lower_triangular());
    assert!(same(&d.s, &d.s.transpose()));
}

fn kp_strategy(n: usize) -> impl Strategy<Value = Matrix<Q>> {
    proptest::collection::vec(small_q(), n * n)
        .prop_map(move |v| Matrix::from_row_major(n, n, v).unwrap())
}

fn positive_q() -> impl Strategy<Value = Q> {
    (1i64..=30, 1i64..=7).prop_map(|(a, b)| Q::new(a, b))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn lds_identity_random(
        k in kp_strategy(4),
        gammas in proptest::collection::vec(positive_q(), 4),
    ) {
        prop_assume!(k.leading_principal_minors().iter().all(|d| !d.is_zero()));
        assert_lds_q(&k, &gammas);
    }

    #[test]
    fn lds_rejects_exactly_the_zero_minors(k in kp_strategy(3)) {
        let minors = k.leading_principal_minors();
        match lds(&k, &[Q::one(), Q::one(), Q::one()]) {
            Ok(_) => prop_assert!(minors.iter().all(|d| !d.is_zero())),
            Err(LdsError::ZeroMinor { k: i }) => {
                prop_assert!(minors[i - 1].is_zero());
                prop_assert!(minors[..i - 1].iter().all(|d| !d.is_zero()));
            }
            Err(e) => prop_assert!(false, "unexpected {:?}", e),
        }
    }
}

//! Half-angle angles: exactness, the degree approximation, and the two ways
//! to linearize at an angle whose t is irrational (ψ = 30°).

use crate::common;

use common::*;
use rotorproof_dynamics::{Angle, Condition, Drag, DynamicsError, Model, linearize};
use rotorproof_field::{Field, Q};
use rotorproof_multipoly::RatFunc;

#[test]
fn sine_and_cosine_lie_on_the_unit_circle() {
    for a in [
        Angle::symbol("t_a").expect("free"),
        t(3, 7),
        t(-5, 2),
        Angle::zero(),
    ] {
        let (s, c) = (a.sin(), a.cos());
        assert!(same(&(&s * &s + &c * &c), &RatFunc::one()), "{a}");
    }
    let a = t(1, 3);
    let x = 2.0 * (1.0f64 / 3.0).atan();
    assert!(close(x.sin(), num(&a.sin())) && close(x.cos(), num(&a.cos())));
    assert!(close(x.tan(), num(&a.tan().expect("not 90°"))));
    assert!(t(1, 1).tan().is_none(), "tan 90° has a pole");
    assert_eq!(Angle::zero().to_string(), "0");
    assert_eq!(t(1, 20).to_string(), "2*atan(1/20)");
}

/// The denominator of a rational as printed ("n/d" or "n").
fn denominator(q: &Q) -> u64 {
    q.to_string()
        .split_once('/')
        .map_or(1, |(_, d)| d.parse().expect("digits"))
}

#[test]
fn degrees_are_approximated_by_bounded_rationals() {
    // Exact where tan(α/2) is rational.
    assert_eq!(Angle::from_degrees_approx(90.0, 10).expect("ok"), t(1, 1));
    assert_eq!(Angle::from_degrees_approx(-90.0, 10).expect("ok"), t(-1, 1));
    assert_eq!(
        Angle::from_degrees_approx(0.0, 10).expect("ok"),
        Angle::zero()
    );
    // 30°: t = 2 − √3 = 0.2679..., irrational; the approximation improves with the bound.
    let mut last_err = f64::INFINITY;
    for bound in [10u64, 100, 1000, 100_000] {
        let a = Angle::from_degrees_approx(30.0, bound).expect("ok");
        let tq = a.half_tan().as_constant().expect("rational");
        assert!(denominator(&tq) <= bound);
        let err = (a.degrees_f64().expect("rational") - 30.0).abs();
        assert!(err <= last_err, "bound {bound}: {err} > {last_err}");
        last_err = err;
    }
    assert!(last_err < 1e-6);
    // The best approximation of 2 − √3 with denominator ≤ 100 is the
    // semiconvergent 26/97 (error 9.2045e-5), just ahead of the convergent
    // 15/56 (9.2050e-5); brute force over all n/d agrees.
    assert_eq!(
        Angle::from_degrees_approx(30.0, 100).expect("ok"),
        t(26, 97)
    );
    // Near ±180° t is huge; large bounds must not overflow.
    for deg in [179.999_999, -179.999_999, 1e-9, 89.999_999_9] {
        let a = Angle::from_degrees_approx(deg, 1 << 40).expect("in range");
        assert!(
            (a.degrees_f64().expect("rational") - deg).abs() < 1e-3,
            "{deg}"
        );
    }
    for (deg, bound) in [(180.0, 10), (-200.0, 10), (f64::NAN, 10), (30.0, 0)] {
        assert!(matches!(
            Angle::from_degrees_approx(deg, bound),
            Err(DynamicsError::InvalidAngle { .. })
        ));
    }
}

/// Hover at ψ ≈ 30°: linearizing with symbolic t and substituting the
/// rational stand-in gives the same exact matrices as linearizing at the
/// stand-in directly, and both match finite differences.
#[test]
fn hover_at_thirty_degrees_two_ways() {
    let model = Model::under_actuated(Drag::Absolute)
        .with_params(&numeric_params())
        .expect("valid");
    let approx = Angle::from_degrees_approx(30.0, 1000).expect("ok");
    let tq = approx.half_tan().as_constant().expect("rational");
    let direct = linearize(&model, &Condition::hover(approx)).expect("ok");
    let symbolic = linearize(
        &model,
        &Condition::hover(Angle::symbol("t_psi").expect("free")),
    )
    .expect("ok");
    let substituted = symbolic.substitute_q("t_psi", &tq).expect("no pole");
    assert_eq!(substituted.x_o, direct.x_o);
    for (x, y) in substituted.a.as_slice().iter().zip(direct.a.as_slice()) {
        assert!(same(x, y));
    }
    assert_matches_fd(&direct, false, Drag::Absolute);
    let g = numeric_p().g;
    assert!(
        (num(&direct.a[(3, 6)]) - g * 0.5).abs() < 1e-5,
        "g·sin 30° within the approximation"
    );
}

/// Substituting a symbol where a denominator vanishes is an error, not a panic.
#[test]
fn substituting_into_a_pole_is_an_error() {
    let lin = linearize(
        &Model::under_actuated(Drag::Absolute),
        &Condition::cruise_x(Angle::symbol("t_theta").expect("free")),
    )
    .expect("ok");
    let e = lin.substitute_q("t_theta", &Q::from(1)).unwrap_err();
    assert!(matches!(e, DynamicsError::Singular { .. }), "{e}");
    assert!(
        lin.substitute_q("t_theta", &Q::new(1, 2))
            .expect("no pole")
            .is_trim()
    );
    assert!(matches!(
        lin.substitute("t_theta", &var("theta")),
        Err(DynamicsError::ReservedName { .. })
    ));
}

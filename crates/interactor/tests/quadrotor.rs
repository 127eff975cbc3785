//! (iii) The small-angle quadrotor linearisations of `common` as toy inputs.
//!
//! Hover at yaw ψ, outputs (z, y, x, ψ), inputs (F_z, T_x, T_y, T_z):
//! z̈ = F_z/m − …, so row z has relative degree 2 with limit row (1/m, 0, 0, 0);
//! ÿ = g(Sψ·θ − Cψ·φ) − …, φ̈ = T_x/J_x − …, θ̈ = T_y/J_y − …, so row y has
//! relative degree 4 with limit (0, −gCψ/J_x, gSψ/J_y, 0); likewise row x
//! (ẍ = g(Cψ·θ + Sψ·φ)) has (0, gSψ/J_x, gCψ/J_y, 0); ψ̈ = T_z/J_z − … gives
//! (0, 0, 0, 1/J_z). The middle 2×2 block has determinant −g²/(J_xJ_y) ≠ 0,
//! so every first limit row is independent: ξ_m is diagonal and
//! Δ_1 = 1/m, Δ_2 = −gCψ/(mJ_x), Δ_3 = −g²/(mJ_xJ_y), Δ_4 = Δ_3/J_z.
//! The pattern is "+---" exactly when cos ψ > 0.
//!
//! Where this derivation differs from the dissertation's printed matrices it
//! follows (3.1)–(3.9): the drag rows are −(c_t/m)·v (not −c_t·v), at pitch
//! ∂ÿ/∂φ = −g/Cθ (not −g), T_z does not reach y at pitch (the r-terms of φ̇
//! and ψ̇ cancel in ÿ), and the compensated/raised gains below are what the
//! Markov parameters give.

use crate::common;

use common::*;
use rotorproof_field::{Field, Q, Q23};
use rotorproof_interactor::{
    Interactor, StateSpace, left_interactor, minors_nonzero, transfer_matrix_by_elimination,
    verify_interactor,
};
use rotorproof_matrix::Matrix;
use rotorproof_multipoly::{RatFunc, Var};
use rotorproof_poly::Poly;
use std::collections::BTreeMap;

fn hover_xi<F: Field>() -> Matrix<Poly<F>> {
    let l = lin(&F::one());
    Matrix::from_fn(4, 4, |i, j| {
        if i != j {
            Poly::zero()
        } else {
            l.pow(if i == 0 || i == 3 { 2 } else { 4 })
        }
    })
}

fn interactor<F: Field>(sys: &StateSpace<F>) -> Interactor<F> {
    left_interactor(sys.a(), sys.b(), sys.c()).expect("the quadrotor G(s) has full rank")
}

#[test]
fn hover_over_q() {
    let p = QuadParams::numeric();
    let (sin, cos) = half_angle(&q(1, 2)); // (4/5, 3/5)
    let sys = quad_hover(&p, &sin, &cos);
    let x = interactor(&sys);
    assert!(x.diagonal);
    assert_eq!(x.xi, hover_xi());
    assert_eq!(x.row_degrees, vec![2, 4, 4, 2]);
    assert_eq!(x.kp, hover_kp(&p, &sin, &cos));
    assert_eq!(x.sign_pattern(), "+---");
    let g = transfer_matrix_by_elimination(sys.a(), sys.b(), sys.c()).unwrap();
    assert_eq!(g, sys.transfer_matrix());
    let check = x.check(&g);
    assert!(check.is_valid(), "{check:?}");
}

/// cos ψ < 0 flips Δ_2 only; cos ψ = 0 (ψ = π/2) makes Δ_2 = 0, so (A4)
/// fails although K_p stays nonsingular (det = −g²/(mJ_xJ_yJ_z)).
#[test]
fn hover_sign_pattern_depends_on_cos_psi() {
    let p = QuadParams::numeric();
    let (sin, cos) = half_angle(&qi(2)); // (4/5, −3/5)
    let x = interactor(&quad_hover(&p, &sin, &cos));
    assert_eq!(x.sign_pattern(), "++--");
    let (sin, cos) = half_angle(&qi(1)); // (1, 0)
    let x = interactor(&quad_hover(&p, &sin, &cos));
    assert_eq!(x.sign_pattern(), "+0--");
    assert!(x.full_rank());
    assert!(!minors_nonzero(&x.kp));
    let det =
        -(p.g.clone() * p.g.clone()) / (p.m.clone() * p.jx.clone() * p.jy.clone() * p.jz.clone());
    assert_eq!(x.kp.determinant(), det);
}

/// ψ = π/6 and 5π/6 exactly, over Q(√2, √3).
#[test]
fn hover_over_q23() {
    let p = QuadParams::numeric().map(|x| Q23::from(x.clone()));
    let half = Q23::from(q(1, 2));
    let cos = Q23::sqrt3() * half.clone();
    let x = interactor(&quad_hover(&p, &half, &cos));
    assert!(x.diagonal);
    assert_eq!(x.kp, hover_kp(&p, &half, &cos));
    assert_eq!(x.sign_pattern(), "+---");
    let x = interactor(&quad_hover(&p, &half, &-cos));
    assert_eq!(x.sign_pattern(), "++--");
}

/// Symbolically in m, J_x, J_y, J_z, c_t, c_r and t = tan(ψ/2): the same
/// diagonal ξ_m for every parameter value, and the minors of the derivation.
#[test]
fn hover_symbolic() {
    let p = QuadParams::symbolic();
    let t = RatFunc::var("t");
    let (sin, cos) = half_angle(&t);
    let sys = quad_hover(&p, &sin, &cos);
    let x = interactor(&sys);
    assert!(x.diagonal);
    assert_eq!(x.xi, hover_xi());
    assert_eq!(x.kp, hover_kp(&p, &sin, &cos));
    let g2 = p.g.clone() * p.g.clone();
    let expected = vec![
        RatFunc::one() / p.m.clone(),
        -(p.g.clone() * cos.clone()) / (p.m.clone() * p.jx.clone()),
        -g2.clone() / (p.m.clone() * p.jx.clone() * p.jy.clone()),
        -g2 / (p.m.clone() * p.jx.clone() * p.jy.clone() * p.jz.clone()),
    ];
    assert_eq!(x.minors(), expected);
    // Specialising the symbolic K_p reproduces the numeric one at t = 1/2.
    let num = QuadParams::numeric();
    let point: BTreeMap<Var, Q> = [
        ("m", num.m.clone()),
        ("J_x", num.jx.clone()),
        ("J_y", num.jy.clone()),
        ("J_z", num.jz.clone()),
        ("c_t", num.ct.clone()),
        ("c_r", num.cr.clone()),
        ("t", q(1, 2)),
    ]
    .into_iter()
    .map(|(k, v)| (Var::new(k), v))
    .collect();
    let at_point = x.kp.map(|e| e.eval(&point).expect("no pole at the point"));
    let (ns, nc) = half_angle(&q(1, 2));
    assert_eq!(at_point, hover_kp(&num, &ns, &nc));
}

/// The RatFn-based audit of the symbolic interactor, over Q(m, J, c, t)(s).
#[test]
fn hover_symbolic_limit_check() {
    let p = QuadParams::symbolic();
    let (sin, cos) = half_angle(&RatFunc::var("t"));
    let sys = quad_hover(&p, &sin, &cos);
    let x = interactor(&sys);
    let check = verify_interactor(sys.a(), sys.b(), sys.c(), &x).unwrap();
    assert!(check.is_valid(), "{check:?}");
}

/// Uniform motion along x_E at pitch θ (see `quad_pitch`). Row z has limit
/// (Cθ/m, 0, 0, 0); row x (ẍ = gθ + (Sθ/m)F_z − …) has (Sθ/m, 0, 0, 0) =
/// Tθ·(row z): cancelling leaves w = x − Tθ·z with ẅ = g(1 + Tθ²)θ − …, of
/// relative degree 4 through T_y, so ξ_3 = (s+1)⁴(e_3 − Tθ·e_1) with limit
/// (0, 0, g/(Cθ²J_y), 0). Row y: ÿ = −(g/Cθ)φ + gTθ·ψ − … with φ̇ = p + Tθ·r,
/// ψ̇ = r/Cθ, so the r-terms cancel and the limit is (0, −g/(CθJ_x), 0, 0).
/// Row ψ: ψ̈ = ṙ/Cθ, limit (0, 0, 0, 1/(CθJ_z)).
fn pitch_expected<F: Field>(p: &QuadParams<F>, sin: &F, cos: &F) -> (Matrix<Poly<F>>, Matrix<F>) {
    let tan = sin.clone() / cos.clone();
    let l4 = lin(&F::one()).pow(4);
    let l2 = lin(&F::one()).pow(2);
    let z = Poly::zero;
    let xi = Matrix::from_rows(vec![
        vec![l2.clone(), z(), z(), z()],
        vec![z(), l4.clone(), z(), z()],
        vec![l4.scale(&-tan), z(), l4.clone(), z()],
        vec![z(), z(), z(), l2],
    ])
    .unwrap();
    let kp = Matrix::diag(vec![
        cos.clone() / p.m.clone(),
        -(p.g.clone() / (cos.clone() * p.jx.clone())),
        p.g.clone() / (cos.clone() * cos.clone() * p.jy.clone()),
        F::one() / (cos.clone() * p.jz.clone()),
    ]);
    (xi, kp)
}

#[test]
fn pitch_needs_a_non_diagonal_interactor() {
    let p = QuadParams::numeric();
    let (sin, cos) = half_angle(&q(1, 3)); // (3/5, 4/5), Tθ = 3/4
    let sys = quad_pitch(&p, &sin, &cos);
    let x = interactor(&sys);
    assert!(!x.diagonal);
    let (xi, kp) = pitch_expected(&p, &sin, &cos);
    assert_eq!(x.xi, xi);
    assert_eq!(x.kp, kp);
    assert_eq!(x.sign_pattern(), "+---");
    let check = x.check(&transfer_matrix_by_elimination(sys.a(), sys.b(), sys.c()).unwrap());
    assert!(check.is_valid(), "{check:?}");
}

#[test]
fn pitch_symbolic() {
    let p = QuadParams::symbolic();
    let (sin, cos) = half_angle(&RatFunc::var("t"));
    let x = interactor(&quad_pitch(&p, &sin, &cos));
    let (xi, kp) = pitch_expected(&p, &sin, &cos);
    assert_eq!(x.xi, xi);
    assert_eq!(x.kp, kp);
}

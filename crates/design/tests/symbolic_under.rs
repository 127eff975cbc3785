//! The under-actuated quadrotor of Ch. 4 with every parameter and the
//! operating angle symbolic (t = tan(angle/2)): ξ_m and K_p as the
//! derivation gives them, and the signs of the minors decided exactly by
//! certificate under m, J_x, J_y, J_z, g > 0 and t ∈ (−1, 1).

use crate::common;

use common::*;
use rotorproof_design::{certified_pattern, certify_sign};
use rotorproof_dynamics::RatFunc;
use rotorproof_dynamics::{Angle, Condition};
use rotorproof_field::{Field, Sign};

fn t_sym(name: &str) -> Angle {
    Angle::symbol(name).expect("not a model variable")
}

/// Done-when 1: general hover (4.1) with ψ symbolic.
#[test]
fn hover_with_symbolic_yaw() {
    let x = interactor(&under(), &Condition::hover(t_sym("t")));
    assert!(x.diagonal);
    assert!(same_poly_matrix(&x.xi, &diag_xi(&[2, 4, 4, 2])));
    assert_eq!(x.row_degrees, vec![2, 4, 4, 2]);
    let (s, c, _) = trig(&v("t"));
    let (m, g, jx, jy, jz) = (v("m"), v("g"), v("J_x"), v("J_y"), v("J_z"));
    let z = RatFunc::zero;
    // (4.11), entry by entry.
    let kp = matrix(vec![
        vec![r(1) / m.clone(), z(), z(), z()],
        vec![
            z(),
            -(g.clone() * c.clone() / jx.clone()),
            g.clone() * s.clone() / jy.clone(),
            z(),
        ],
        vec![
            z(),
            g.clone() * s / jx.clone(),
            g.clone() * c.clone() / jy.clone(),
            z(),
        ],
        vec![z(), z(), z(), r(1) / jz.clone()],
    ]);
    assert!(same_matrix(&x.kp, &kp), "K_p = {}", x.kp);
    let minors = x.minors();
    let g2 = g.clone() * g.clone();
    let expected = [
        r(1) / m.clone(),
        -(g.clone() * c / (m.clone() * jx.clone())),
        -(g2.clone() / (m.clone() * jx.clone() * jy.clone())),
        -(g2 / (m * jx * jy * jz)),
    ];
    assert!(minors.iter().zip(&expected).all(|(a, b)| same(a, b)));
    // (4.12) for every ψ in (−90°, 90°), i.e. t in (−1, 1), certified.
    assert_eq!(certified_pattern(&minors, &POSITIVE, &["t"]), "+---");
    // Without the range of t, cos ψ changes sign: Δ_2 is honestly undecided.
    assert_eq!(certified_pattern(&minors, &POSITIVE, &[]), "+?--");
}

/// Vertical motion (4.13) at a symbolic climb rate: ξ_m is (4.22), but the
/// trim thrust is m·(g + c_t·ż_o) (drag acts on the climb), so the tilt
/// gains are (g + c_t·ż_o)/J, not the g/J of (4.23), which holds at ż_o = 0
/// (its (4.14) takes u = m·g). The signs are those of (4.24) whenever the
/// thrust is positive; certified here for a climb (ż_o > 0).
#[test]
fn vertical_climb_with_symbolic_rate() {
    let x = interactor(&under(), &Condition::vertical_climb(v("zdot_o")));
    assert!(x.diagonal);
    assert!(same_poly_matrix(&x.xi, &diag_xi(&[2, 4, 4, 2])));
    let (m, g, jx, jy, jz) = (v("m"), v("g"), v("J_x"), v("J_y"), v("J_z"));
    let lift = g.clone() + v("c_t") * v("zdot_o");
    let z = RatFunc::zero;
    let kp = matrix(vec![
        vec![r(1) / m, z(), z(), z()],
        vec![z(), -(lift.clone() / jx), z(), z()],
        vec![z(), z(), lift / jy, z()],
        vec![z(), z(), z(), r(1) / jz],
    ]);
    assert!(same_matrix(&x.kp, &kp), "K_p = {}", x.kp);
    let climbing = [&POSITIVE[..], &["c_t", "zdot_o"]].concat();
    assert_eq!(certified_pattern(&x.minors(), &climbing, &[]), "+---");
    // A descent faster than g/c_t would need negative thrust: not certified.
    assert_eq!(certified_pattern(&x.minors()[..2], &POSITIVE, &[]), "+?");
}

/// Done-when 2: uniform motion along x_E (4.25) with θ symbolic. Row 3 of
/// ξ_m is −tanθ·(s+1)⁴ in column 1, as (4.38) prints; K_p is what the
/// Markov parameters give (compared with (4.39) by the audit).
#[test]
fn cruise_x_with_symbolic_pitch() {
    let x = interactor(&under(), &Condition::cruise_x(t_sym("t")));
    assert!(!x.diagonal);
    let (_, c, tan) = trig(&v("t"));
    let mut xi = diag_xi(&[2, 4, 4, 2]);
    xi[(2, 0)] = lin_pow::<RatFunc>(4).scale(&-tan);
    assert!(same_poly_matrix(&x.xi, &xi), "ξ_m = {}", x.xi);
    let (m, g, jx, jy, jz) = (v("m"), v("g"), v("J_x"), v("J_y"), v("J_z"));
    let z = RatFunc::zero;
    let kp = matrix(vec![
        vec![c.clone() / m, z(), z(), z()],
        vec![z(), -(g.clone() / (c.clone() * jx)), z(), z()],
        vec![z(), z(), g / (c.clone() * c.clone() * jy), z()],
        vec![z(), z(), z(), r(1) / (c * jz)],
    ]);
    assert!(same_matrix(&x.kp, &kp), "K_p = {}", x.kp);
    assert_eq!(certified_pattern(&x.minors(), &POSITIVE, &["t"]), "+---");
}

/// Uniform motion along y_E (4.40) with φ symbolic: row 2 of ξ_m has
/// tanφ·(s+1)⁴ in column 1, as (4.52) prints.
#[test]
fn cruise_y_with_symbolic_roll() {
    let x = interactor(&under(), &Condition::cruise_y(t_sym("t")));
    assert!(!x.diagonal);
    let (s, c, tan) = trig(&v("t"));
    let mut xi = diag_xi(&[2, 4, 4, 2]);
    xi[(1, 0)] = lin_pow::<RatFunc>(4).scale(&tan);
    assert!(same_poly_matrix(&x.xi, &xi), "ξ_m = {}", x.xi);
    let (m, g, jx, jy, jz) = (v("m"), v("g"), v("J_x"), v("J_y"), v("J_z"));
    let z = RatFunc::zero;
    let kp = matrix(vec![
        vec![c.clone() / m, z(), z(), z()],
        vec![z(), -(g.clone() / (c.clone() * c.clone() * jx)), z(), z()],
        vec![z(), z(), g / (c.clone() * jy.clone()), z()],
        vec![z(), z(), s / jy, c / jz],
    ]);
    assert!(same_matrix(&x.kp, &kp), "K_p = {}", x.kp);
    assert_eq!(certified_pattern(&x.minors(), &POSITIVE, &["t"]), "+---");
}

/// The certificate itself: decided where it must be, undecided otherwise.
#[test]
fn certificates_are_sufficient_never_guesses() {
    let (_, c, _) = trig(&v("t"));
    assert_eq!(certify_sign(&c, &[], &["t"]), Some(Sign::Positive));
    assert_eq!(certify_sign(&-c.clone(), &[], &["t"]), Some(Sign::Negative));
    assert_eq!(certify_sign(&c, &[], &[]), None);
    // 1 − m changes sign for m > 0: undecided.
    assert_eq!(certify_sign(&(r(1) - v("m")), &["m"], &[]), None);
    // A variable not known positive: undecided.
    assert_eq!(certify_sign(&v("c_t"), &["m"], &[]), None);
    assert_eq!(certify_sign(&RatFunc::zero(), &[], &[]), Some(Sign::Zero));
    assert_eq!(
        certify_sign(&(v("m") * v("g") + r(3)), &["m", "g"], &[]),
        Some(Sign::Positive)
    );
}

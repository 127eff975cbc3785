//! The symbolic models against the printed nonlinear equations, and the
//! chain-rule derivative with respect to an angle.

#![allow(clippy::needless_range_loop)]

use crate::common;

use common::*;
use rotorproof_dynamics::{Drag, INPUT_NAMES, Model, STATE_NAMES};
use rotorproof_field::Field;
use rotorproof_multipoly::{RatFunc, Var};

/// (3.1)–(3.9) exactly as printed (per-mass drag) in the trig variables.
#[test]
fn under_actuated_model_is_the_printed_one() {
    let m = Model::under_actuated(Drag::PerMass);
    let [sf, cf, st, ct, sp, cp] =
        ["S_phi", "C_phi", "S_theta", "C_theta", "S_psi", "C_psi"].map(var);
    let [xd, yd, zd, p, q, r] = ["xdot_E", "ydot_E", "zdot_E", "p", "q", "r"].map(var);
    let [mass, jx, jy, jz, c_t, c_r, g] = ["m", "J_x", "J_y", "J_z", "c_t", "c_r", "g"].map(var);
    let [fz, tx, ty, tz] = ["F_z", "T_x", "T_y", "T_z"].map(var);
    let tt = &st / &ct;
    let expected = [
        xd.clone(),
        yd.clone(),
        zd.clone(),
        (&sf * &sp + &cf * &st * &cp) * &fz / &mass - &c_t / &mass * &xd,
        (&cf * &st * &sp - &sf * &cp) * &fz / &mass - &c_t / &mass * &yd,
        &cf * &ct * &fz / &mass - &g - &c_t / &mass * &zd,
        &p + &q * &sf * &tt + &r * &cf * &tt,
        &q * &cf - &r * &sf,
        (&q * &sf + &r * &cf) / &ct,
        &q * &r * ((&jy - &jz) / &jx) - &c_r * &p / &jx + &tx / &jx,
        &p * &r * ((&jz - &jx) / &jy) - &c_r * &q / &jy + &ty / &jy,
        &p * &q * ((&jx - &jy) / &jz) - &c_r * &r / &jz + &tz / &jz,
    ];
    assert_same(m.f(), &expected);
    assert_eq!(m.input_names(), INPUT_NAMES[2..].to_vec());
    assert_eq!(m.state_names(), STATE_NAMES.to_vec());
    assert_eq!(m.output_names(), ["z_E", "y_E", "x_E", "psi"]);
    // Absolute drag differs only in the drag terms.
    let a = Model::under_actuated(Drag::Absolute);
    assert!(same(
        &(&a.f()[3] - &m.f()[3]),
        &(&c_t / &mass * &xd - &c_t * &xd)
    ));
}

/// (3.17)–(3.19): the full rotation (2.7) applied to (F_x, F_y, F_z).
#[test]
fn fully_actuated_translation_is_the_printed_one() {
    let m = Model::fully_actuated(Drag::PerMass);
    let [sf, cf, st, ct, sp, cp] =
        ["S_phi", "C_phi", "S_theta", "C_theta", "S_psi", "C_psi"].map(var);
    let [fx, fy, fz, mass, c_t, g] = ["F_x", "F_y", "F_z", "m", "c_t", "g"].map(var);
    let [xd, yd, zd] = ["xdot_E", "ydot_E", "zdot_E"].map(var);
    let k = |v: &RatFunc| &c_t / &mass * v;
    let expected = [
        &ct * &cp * &fx / &mass
            + (&sf * &st * &cp - &cf * &sp) * &fy / &mass
            + (&sf * &sp + &cf * &st * &cp) * &fz / &mass
            - k(&xd),
        &ct * &sp * &fx / &mass
            + (&cf * &cp + &sf * &st * &sp) * &fy / &mass
            + (&cf * &st * &sp - &sf * &cp) * &fz / &mass
            - k(&yd),
        -(&st * &fx / &mass) + &sf * &ct * &fy / &mass + &cf * &ct * &fz / &mass - &g - k(&zd),
    ];
    assert_same(&m.f()[3..6], &expected);
    let under = Model::under_actuated(Drag::PerMass);
    assert_same(&m.f()[6..], &under.f()[6..]);
    assert_eq!(
        m.output_names(),
        ["x_E", "y_E", "z_E", "phi", "theta", "psi"]
    );
}

/// Replaces every trig variable by the half-angle forms of symbols t_*.
fn on_circle(r: &RatFunc) -> RatFunc {
    let mut out = r.clone();
    for (s, c, tn) in [
        ("S_phi", "C_phi", "t_phi"),
        ("S_theta", "C_theta", "t_theta"),
        ("S_psi", "C_psi", "t_psi"),
    ] {
        let t = var(tn);
        let d = RatFunc::one() + &t * &t;
        let sin = rq(2, 1) * &t / &d;
        let cos = (RatFunc::one() - &t * &t) / &d;
        out = out.substitute_ratfunc(&Var::new(s), &sin).expect("no pole");
        out = out.substitute_ratfunc(&Var::new(c), &cos).expect("no pole");
    }
    out
}

/// The derivation ∂/∂θ + C_θ·∂/∂S_θ − S_θ·∂/∂C_θ gives, on the unit circle,
/// ∂φ̇/∂θ = (q·S_φ + r·C_φ)/C_θ² and ∂ψ̇/∂θ = S_θ·(q·S_φ + r·C_φ)/C_θ².
#[test]
fn angle_derivative_uses_the_chain_rule() {
    let jac = Model::under_actuated(Drag::Absolute).state_jacobian();
    let [sf, cf, st, ct] = ["S_phi", "C_phi", "S_theta", "C_theta"].map(var);
    let [q, r] = ["q", "r"].map(var);
    let w = &q * &sf + &r * &cf;
    let dphi = &w / (&ct * &ct);
    let dpsi = &st * &w / (&ct * &ct);
    assert!(same(&on_circle(&jac[(6, 7)]), &on_circle(&dphi)));
    assert!(same(&on_circle(&jac[(8, 7)]), &on_circle(&dpsi)));
    // ∂θ̇/∂φ = −q·S_φ − r·C_φ holds even before using S² + C² = 1.
    assert!(same(&jac[(7, 6)], &-(&q * &sf + &r * &cf)));
}

/// (2.13) is the inverse of (2.11): W_η · ∂η̇/∂ν = I on the unit circle.
#[test]
fn euler_rate_map_inverts_w_eta() {
    let jac = Model::under_actuated(Drag::Absolute).state_jacobian();
    let [sf, cf, st, ct] = ["S_phi", "C_phi", "S_theta", "C_theta"].map(var);
    let (o, z) = (RatFunc::one(), RatFunc::zero());
    let w = [
        [o.clone(), z.clone(), -st.clone()],
        [z.clone(), cf.clone(), &sf * &ct],
        [z, -sf.clone(), &cf * &ct],
    ];
    for i in 0..3 {
        for j in 0..3 {
            let entry: RatFunc = (0..3).map(|k| &w[i][k] * &jac[(6 + k, 9 + j)]).sum();
            let expected = if i == j {
                RatFunc::one()
            } else {
                RatFunc::zero()
            };
            assert!(same(&on_circle(&entry), &expected), "({i},{j}): {entry}");
        }
    }
}

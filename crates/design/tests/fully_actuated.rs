//! Done-when 3: the fully actuated model (3.17)–(3.25), inputs
//! (F_x, F_y, F_z, T_x, T_y, T_z), outputs (x, y, z, φ, θ, ψ), at hover, yaw,
//! pitch and roll (§4.2): every output has relative degree 2 and K_p = C·A·B
//! is nonsingular, so ξ_m = (s+1)²·I, with minor signs "++++++" — at sample
//! rational angles with numeric parameters (over Q, where (A1)–(A4) are
//! decided too) and symbolically with the signs certified.

use crate::common;

use common::*;
use rotorproof_design::{certified_pattern, default_shift};
use rotorproof_dynamics::{Angle, Condition, Drag, Model, Param, Params, RatFunc, linearize};
use rotorproof_field::Q;
use rotorproof_interactor::{StateSpace, design_conditions};
use rotorproof_matrix::Matrix;

fn numeric_model() -> Model {
    let p = Params::symbolic()
        .with(Param::Mass, q(2, 1))
        .with(Param::Jx, q(1, 200))
        .with(Param::Jy, q(1, 200))
        .with(Param::Jz, q(9, 1000))
        .with(Param::Ct, q(1, 4))
        .with(Param::Cr, q(1, 1000))
        .with(Param::Gravity, q(49, 5));
    Model::fully_actuated(Drag::Absolute)
        .with_params(&p)
        .expect("valid parameters")
}

fn conditions(t: impl Fn(usize) -> Angle) -> Vec<Condition> {
    vec![
        Condition::full_hover(),
        Condition::full_yaw(t(0)),
        Condition::full_pitch(t(1)),
        Condition::full_roll(t(2)),
    ]
}

fn to_q(m: &Matrix<RatFunc>) -> Matrix<Q> {
    m.map(|x| x.as_constant().expect("numeric model"))
}

#[test]
fn numeric_hover_yaw_pitch_roll() {
    let model = numeric_model();
    for ts in [[q(1, 3), q(-1, 5), q(2, 7)], [q(-3, 4), q(9, 10), q(-1, 2)]] {
        for cond in conditions(|i| Angle::from_half_tan(ts[i].clone())) {
            let lin = linearize(&model, &cond).expect("trims");
            let sys = StateSpace::new(to_q(&lin.a), to_q(&lin.b), to_q(&lin.c)).expect("shapes");
            let r = design_conditions(&sys, &default_shift()).expect("square");
            let x = r.interactor.as_ref().expect("full rank");
            assert!(x.diagonal, "{}", cond.name);
            assert!(
                same_poly_matrix(&x.xi, &diag_xi::<Q>(&[2; 6])),
                "{}",
                cond.name
            );
            assert_eq!(r.sign_pattern, "++++++", "{} at {ts:?}", cond.name);
            assert!(r.all_hold(), "{}: {r:?}", cond.name);
        }
    }
}

#[test]
fn symbolic_hover_yaw_pitch_roll() {
    let model = Model::fully_actuated(Drag::Absolute);
    let names = ["t_psi", "t_theta", "t_phi"];
    for cond in conditions(|i| Angle::symbol(names[i]).expect("free")) {
        let x = interactor(&model, &cond);
        assert!(x.diagonal, "{}", cond.name);
        assert!(
            same_poly_matrix(&x.xi, &diag_xi::<RatFunc>(&[2; 6])),
            "{}",
            cond.name
        );
        assert_eq!(
            certified_pattern(&x.minors(), &POSITIVE, &names),
            "++++++",
            "{}",
            cond.name
        );
    }
}

//! Trims: solved by the crate, checked here against f = 0 and against the
//! trim relations the equations imply.

use crate::common;

use common::*;
use rotorproof_dynamics::{
    Angle, Condition, Drag, DynamicsError, Model, Param, Params, linearize, steady_residual, trim,
};
use rotorproof_field::{Field, Q};
use rotorproof_multipoly::RatFunc;

fn sym(name: &str) -> Angle {
    Angle::symbol(name).expect("not reserved")
}

fn under_conditions(symbolic: bool) -> Vec<Condition> {
    let (a, b, c) = if symbolic {
        (sym("t_phi"), sym("t_theta"), sym("t_psi"))
    } else {
        (t(1, 7), t(-1, 5), t(2, 9))
    };
    let zdot = if symbolic { var("zdot_o") } else { rq(-3, 2) };
    vec![
        Condition::hover(c.clone()),
        Condition::vertical_climb(zdot),
        Condition::cruise_x(b.clone()),
        Condition::cruise_y(a.clone()),
        Condition::fixed_attitude(a, b, c),
    ]
}

fn full_conditions(symbolic: bool) -> Vec<Condition> {
    let (a, b, c) = if symbolic {
        (sym("t_phi"), sym("t_theta"), sym("t_psi"))
    } else {
        (t(1, 7), t(-1, 5), t(2, 9))
    };
    vec![
        Condition::full_hover(),
        Condition::full_yaw(c.clone()),
        Condition::full_pitch(b.clone()),
        Condition::full_roll(a.clone()),
        Condition::full_attitude(a, b, c),
    ]
}

fn models(full: bool) -> Vec<(Drag, Model)> {
    [Drag::Absolute, Drag::PerMass]
        .into_iter()
        .map(|d| {
            (
                d,
                if full {
                    Model::fully_actuated(d)
                } else {
                    Model::under_actuated(d)
                },
            )
        })
        .collect()
}

/// (i) f(x_o, u_o) = 0 exactly at every condition, symbolic and numeric.
#[test]
fn every_condition_is_an_exact_equilibrium() {
    for full in [false, true] {
        for (drag, base) in models(full) {
            for symbolic in [true, false] {
                let model = if symbolic {
                    base.clone()
                } else {
                    base.with_params(&numeric_params()).expect("valid")
                };
                let conds = if full {
                    full_conditions(symbolic)
                } else {
                    under_conditions(symbolic)
                };
                for cond in conds {
                    let tr = trim(&model, &cond).unwrap_or_else(|e| panic!("{}: {e}", cond.name));
                    let f = steady_residual(&model, &tr.x_o, &tr.u_o).expect("evaluates");
                    assert!(
                        f.iter().all(Field::is_zero),
                        "{} ({drag:?}): f = {f:?}",
                        cond.name
                    );
                    let lin = linearize(&model, &cond).expect("linearizes");
                    assert!(lin.is_trim());
                    if !symbolic {
                        // Independently: the f64 equations vanish at the trim too.
                        let x = state_f64(&tr.x_o);
                        let u: Vec<f64> = tr.u_o.iter().map(num).collect();
                        let r = f_nl(&x, &u, &numeric_p(), full, drag);
                        assert!(
                            r[3..].iter().all(|v| v.abs() < 1e-9),
                            "{}: f64 residual {r:?}",
                            cond.name
                        );
                        assert!(
                            (0..3).all(|i| r[i] == x[3 + i]),
                            "{}: position rates {r:?}",
                            cond.name
                        );
                    }
                }
            }
        }
    }
}

/// tan(2·atan t) = 2t/(1 − t²), computed here with exact rationals.
fn tan_of(tq: &Q) -> Q {
    Q::from(2) * tq.clone() / (Q::from(1) - tq.clone() * tq.clone())
}

/// (iv) Cruise along x_E at θ = 2·atan(1/20): the speed is g·tanθ/c_t with
/// absolute drag and m·g·tanθ/c_t with per-mass drag (the printed (4.27)).
#[test]
fn cruise_x_speed_follows_the_drag_convention() {
    let tq = Q::new(1, 20);
    let tan = tan_of(&tq);
    assert_eq!(tan, Q::new(40, 399));
    let (g, c_t, m) = (var("g"), var("c_t"), var("m"));
    let cond = Condition::cruise_x(Angle::from_half_tan(tq.clone()));
    let speed = |drag| {
        trim(&Model::under_actuated(drag), &cond)
            .expect("trims")
            .x_o
            .velocity[0]
            .clone()
    };
    let tan_r = RatFunc::constant(tan);
    assert_same(&[speed(Drag::Absolute)], &[&g * &tan_r / &c_t]);
    assert_same(&[speed(Drag::PerMass)], &[&m * &g * &tan_r / &c_t]);
    // Thrust m·g/cosθ with cosθ = (1 − t²)/(1 + t²) = 399/401, either drag.
    let tr = trim(&Model::under_actuated(Drag::Absolute), &cond).expect("trims");
    assert_same(&tr.u_o[..1], &[&m * &g * rq(401, 399)]);
    // And numerically against real trigonometry.
    let model = Model::under_actuated(Drag::Absolute)
        .with_params(&numeric_params())
        .expect("valid");
    let v = num(&trim(&model, &cond).expect("trims").x_o.velocity[0]);
    let p = numeric_p();
    assert!(close(p.g * (2.0 * 0.05f64.atan()).tan() / p.ct, v));
}

/// The climb trim carries the drag: F_z = m·(g + c_t·ż_o) (absolute) or
/// m·g + c_t·ż_o (per mass). The dissertation's (4.14) prints m·g, which is the
/// trim only for ż_o = 0.
#[test]
fn vertical_climb_thrust_includes_drag() {
    let (g, c_t, m, zd) = (var("g"), var("c_t"), var("m"), var("zdot_o"));
    let cond = Condition::vertical_climb(zd.clone());
    let fz = |drag| {
        trim(&Model::under_actuated(drag), &cond)
            .expect("trims")
            .u_o[0]
            .clone()
    };
    assert_same(&[fz(Drag::Absolute)], &[&m * (&g + &c_t * &zd)]);
    assert_same(&[fz(Drag::PerMass)], &[&m * &g + &c_t * &zd]);
    assert!(!same(&fz(Drag::Absolute), &(&m * &g)));
}

/// Cruise along y_E: ẏ_o = −g·tanφ_o/c_t (the roll tilts thrust toward −y_E).
#[test]
fn cruise_y_speed() {
    let tq = Q::new(1, 10);
    let cond = Condition::cruise_y(Angle::from_half_tan(tq.clone()));
    let tr = trim(&Model::under_actuated(Drag::Absolute), &cond).expect("trims");
    let expected = -(var("g") * RatFunc::constant(tan_of(&tq)) / var("c_t"));
    assert_same(&tr.x_o.velocity[1..2], &[expected]);
    assert!(tr.x_o.velocity[0].is_zero() && tr.x_o.velocity[2].is_zero());
}

/// (vi, trim half) Fully actuated hover at any attitude: the body force F
/// satisfies R·F = (0, 0, m·g) — checked with R built here in f64 — and the
/// torques vanish; at pitch θ exactly F = m·g·(−sinθ, 0, cosθ).
#[test]
fn fully_actuated_force_is_weight_in_earth_frame() {
    let model = Model::fully_actuated(Drag::Absolute)
        .with_params(&numeric_params())
        .expect("valid");
    let p = numeric_p();
    for cond in full_conditions(false) {
        let tr = trim(&model, &cond).expect("trims");
        let [phi, th, psi] = [0, 1, 2].map(|i| angle_f64(&tr.x_o.attitude[i]));
        let (sf, cf, st, ct, sp, cp) = (
            phi.sin(),
            phi.cos(),
            th.sin(),
            th.cos(),
            psi.sin(),
            psi.cos(),
        );
        let r = [
            [ct * cp, sf * st * cp - cf * sp, sf * sp + cf * st * cp],
            [ct * sp, cf * cp + sf * st * sp, cf * st * sp - sf * cp],
            [-st, sf * ct, cf * ct],
        ];
        let f: Vec<f64> = tr.u_o.iter().map(num).collect();
        let earth: Vec<f64> = (0..3)
            .map(|i| (0..3).map(|k| r[i][k] * f[k]).sum())
            .collect();
        assert!(
            earth[0].abs() < 1e-12 && earth[1].abs() < 1e-12,
            "{}: {earth:?}",
            cond.name
        );
        assert!(close(p.m * p.g, earth[2]), "{}: {earth:?}", cond.name);
        assert!(f[3..].iter().all(|x| *x == 0.0));
    }
    let tt = var("t_theta");
    let one_t2 = RatFunc::one() + &tt * &tt;
    let (s, c) = (
        rq(2, 1) * &tt / &one_t2,
        (RatFunc::one() - &tt * &tt) / &one_t2,
    );
    let tr = trim(
        &Model::fully_actuated(Drag::Absolute),
        &Condition::full_pitch(sym("t_theta")),
    )
    .expect("trims");
    let mg = var("m") * var("g");
    assert_same(&tr.u_o[..3], &[-(&mg * &s), RatFunc::zero(), &mg * &c]);
}

#[test]
fn unreachable_and_ambiguous_conditions_are_errors() {
    // An under-actuated vehicle cannot hover pitched: its thrust has a horizontal part.
    let e = trim(
        &Model::under_actuated(Drag::Absolute),
        &Condition::full_pitch(t(1, 5)),
    )
    .unwrap_err();
    assert!(matches!(e, DynamicsError::NoTrim { .. }), "{e}");
    // A fully actuated vehicle can cruise at any speed at θ: the trim is a family.
    let e = trim(
        &Model::fully_actuated(Drag::Absolute),
        &Condition::cruise_x(t(1, 5)),
    )
    .unwrap_err();
    assert!(
        matches!(
            e,
            DynamicsError::TrimUnderdetermined {
                unknowns: 7,
                rank: 6,
                ..
            }
        ),
        "{e}"
    );
    // θ = 90° (t = 1): T_θ and 1/C_θ have poles.
    let e = trim(
        &Model::under_actuated(Drag::Absolute),
        &Condition::cruise_x(t(1, 1)),
    )
    .unwrap_err();
    assert!(matches!(e, DynamicsError::Singular { .. }), "{e}");
    // Without drag nothing balances the horizontal thrust of a pitched vehicle.
    let no_drag = Model::under_actuated(Drag::Absolute)
        .with_params(&Params::symbolic().with(Param::Ct, Q::from(0)))
        .expect("valid");
    let e = trim(&no_drag, &Condition::cruise_x(t(1, 5))).unwrap_err();
    assert!(matches!(e, DynamicsError::NoTrim { .. }), "{e}");
    assert!(trim(&no_drag, &Condition::hover(t(1, 5))).is_ok());
}

#[test]
fn bad_symbols_and_parameters_are_rejected() {
    assert!(matches!(
        Angle::symbol("phi"),
        Err(DynamicsError::ReservedName { .. })
    ));
    assert!(matches!(
        Angle::symbol("C_theta"),
        Err(DynamicsError::ReservedName { .. })
    ));
    let zero_mass = Params::symbolic().with(Param::Mass, Q::from(0));
    let e = Model::under_actuated(Drag::Absolute)
        .with_params(&zero_mass)
        .unwrap_err();
    assert!(
        matches!(e, DynamicsError::InvalidParameter { param: "m", .. }),
        "{e}"
    );
    let uses_state = Params::symbolic().with_expr(Param::Ct, var("p"));
    assert!(
        Model::under_actuated(Drag::Absolute)
            .with_params(&uses_state)
            .is_err()
    );
    // J_y := J_x is fine while J_x stays symbolic, but not once J_x is replaced.
    let tied = Params::symbolic().with_expr(Param::Jy, var("J_x"));
    assert!(
        Model::under_actuated(Drag::Absolute)
            .with_params(&tied)
            .is_ok()
    );
    let stale = tied.with(Param::Jx, Q::from(2));
    assert!(matches!(
        Model::under_actuated(Drag::Absolute).with_params(&stale),
        Err(DynamicsError::ParameterCycle { .. })
    ));
    let bad_climb = Condition::vertical_climb(var("zdot_E"));
    assert!(matches!(
        trim(&Model::under_actuated(Drag::Absolute), &bad_climb),
        Err(DynamicsError::ReservedName { .. })
    ));
}

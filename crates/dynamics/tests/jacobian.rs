//! Jacobians: against central differences of an independent f64
//! transcription of the nonlinear equations, and the entries where the
//! derivative disagrees with the dissertation's printed linear models.

use crate::common;

use common::*;
use rotorproof_dynamics::{
    Angle, Condition, Drag, Linearization, Model, State, linearize, linearize_at,
};
use rotorproof_field::{Field, Q};
use rotorproof_multipoly::RatFunc;

fn sym(name: &str) -> Angle {
    Angle::symbol(name).expect("not reserved")
}

/// sin and cos of 2·atan(t) for a symbolic t, written out here.
fn sin_cos(t: &str) -> (RatFunc, RatFunc) {
    let t = var(t);
    let d = RatFunc::one() + &t * &t;
    (rq(2, 1) * &t / &d, (RatFunc::one() - &t * &t) / &d)
}

fn numeric(drag: Drag, full: bool) -> Model {
    let m = if full {
        Model::fully_actuated(drag)
    } else {
        Model::under_actuated(drag)
    };
    m.with_params(&numeric_params()).expect("valid")
}

/// The 3×3 block A[rows][cols].
fn block(lin: &Linearization, r0: usize, c0: usize) -> Vec<Vec<RatFunc>> {
    (0..3)
        .map(|i| (0..3).map(|j| lin.a[(r0 + i, c0 + j)].clone()).collect())
        .collect()
}

#[track_caller]
fn assert_block(found: &[Vec<RatFunc>], expected: [[RatFunc; 3]; 3]) {
    for (f, e) in found.iter().zip(&expected) {
        assert_same(f, e);
    }
}

/// (ii) A, B and the offset at every condition, both models and drags.
#[test]
fn jacobians_match_finite_differences_at_every_condition() {
    let (a, b, c) = (t(1, 7), t(-1, 5), t(2, 9));
    for drag in [Drag::Absolute, Drag::PerMass] {
        let under = numeric(drag, false);
        for cond in [
            Condition::hover(c.clone()),
            Condition::vertical_climb(rq(-3, 2)),
            Condition::cruise_x(b.clone()),
            Condition::cruise_y(a.clone()),
            Condition::fixed_attitude(a.clone(), b.clone(), c.clone()),
        ] {
            assert_matches_fd(&linearize(&under, &cond).expect("linearizes"), false, drag);
        }
        let full = numeric(drag, true);
        for cond in [
            Condition::full_hover(),
            Condition::full_yaw(c.clone()),
            Condition::full_pitch(b.clone()),
            Condition::full_roll(a.clone()),
        ] {
            assert_matches_fd(&linearize(&full, &cond).expect("linearizes"), true, drag);
        }
    }
}

/// (ii) Away from any equilibrium — nonzero rates exercise A_s and A_r, and
/// the offset f(x_o, u_o) is the constant term of (3.14).
#[test]
fn jacobians_match_finite_differences_off_trim() {
    let state = State {
        position: [rq(1, 1), rq(-2, 1), rq(5, 1)],
        velocity: [rq(1, 3), rq(-1, 2), rq(1, 5)],
        attitude: [t(1, 4), t(-1, 3), t(3, 5)],
        rates: [rq(1, 2), rq(-1, 3), rq(2, 7)],
    };
    for drag in [Drag::Absolute, Drag::PerMass] {
        let lin = linearize_at(
            &numeric(drag, false),
            &state,
            &[rq(16, 1), rq(1, 10), rq(-1, 20), rq(1, 30)],
        )
        .expect("linearizes");
        assert!(!lin.is_trim());
        assert_matches_fd(&lin, false, drag);
        let u = [
            rq(1, 2),
            rq(-1, 3),
            rq(15, 1),
            rq(1, 10),
            rq(-1, 20),
            rq(1, 30),
        ];
        assert_matches_fd(
            &linearize_at(&numeric(drag, true), &state, &u).expect("linearizes"),
            true,
            drag,
        );
    }
}

/// (iii) Hover with symbolic ψ: the (ẍ, ÿ) rows of A over (Δφ, Δθ, Δψ) are
/// g·(sinψ, cosψ, 0) and g·(−cosψ, sinψ, 0). The symbolic form is compared
/// with sin/cos of the half-angle written here, and each entry is confirmed
/// by finite differences at several ψ.
#[test]
fn hover_with_symbolic_yaw() {
    let lin = linearize(
        &Model::under_actuated(Drag::Absolute),
        &Condition::hover(sym("t_psi")),
    )
    .expect("ok");
    let (s, c) = sin_cos("t_psi");
    let g = var("g");
    let att = block(&lin, 3, 6);
    assert_same(&att[0], &[&g * &s, &g * &c, RatFunc::zero()]);
    assert_same(&att[1], &[-(&g * &c), &g * &s, RatFunc::zero()]);
    assert_same(
        &att[2],
        &[RatFunc::zero(), RatFunc::zero(), RatFunc::zero()],
    );
    assert_same(&lin.u_o[..1], &[var("m") * &g]);
    for (n, d) in [(1, 3), (-2, 5), (7, 8), (0, 1)] {
        let mut at = lin.substitute_q("t_psi", &Q::new(n, d)).expect("no pole");
        for (name, value) in [
            ("m", M),
            ("J_x", JX),
            ("J_y", JY),
            ("J_z", JZ),
            ("c_t", CT),
            ("c_r", CR),
            ("g", G),
        ] {
            at = at.substitute_q(name, &qq(value)).expect("no pole");
        }
        assert_matches_fd(&at, false, Drag::Absolute);
        let psi = 2.0 * (n as f64 / d as f64).atan();
        let gf = numeric_p().g;
        assert!(
            close(gf * psi.sin(), num(&at.a[(3, 6)])) && close(-gf * psi.cos(), num(&at.a[(4, 6)]))
        );
    }
}

/// (v) The Δφ column at a general fixed attitude. The derivative of
/// ÿ = (C_φS_θS_ψ − S_φC_ψ)·F_z/m with respect to φ is
/// −(C_φC_ψ + S_φS_θS_ψ)·F_z/m; the dissertation's A_t (printed in §3.2.1,
/// §3.2.2 and §4.1.3, and used for (4.28), (4.42)) has −(C_θC_ψ + S_φS_θS_ψ):
/// C_θ where the derivative gives C_φ. At the trim F_z/m = g/(C_φC_θ).
#[test]
fn fixed_attitude_phi_column_has_c_phi_not_c_theta() {
    let cond = Condition::fixed_attitude(sym("t_phi"), sym("t_theta"), sym("t_psi"));
    let lin = linearize(&Model::under_actuated(Drag::Absolute), &cond).expect("ok");
    let ((sf, cf), (st, ct), (sp, cp)) = (sin_cos("t_phi"), sin_cos("t_theta"), sin_cos("t_psi"));
    let k = var("g") / (&cf * &ct);
    let derivative = -(&cf * &cp + &sf * &st * &sp) * &k;
    let printed = -(&ct * &cp + &sf * &st * &sp) * &k;
    assert!(same(&lin.a[(4, 6)], &derivative), "{}", lin.a[(4, 6)]);
    assert!(!same(&lin.a[(4, 6)], &printed));
    // The rest of the column agrees with the printed A_t: ∂ẍ/∂φ, ∂z̈/∂φ,
    // and A_s = 0 (zero rates).
    assert!(same(&lin.a[(3, 6)], &((&cf * &sp - &sf * &st * &cp) * &k)));
    assert!(same(&lin.a[(5, 6)], &(-(&sf * &ct) * &k)));
    assert!((6..12).all(|i| lin.a[(i, 6)].is_zero()));
    // Numerically at φ = 2·atan(1/7), θ = 2·atan(−1/5), ψ = 2·atan(2/9).
    let (a, b, c) = (t(1, 7), t(-1, 5), t(2, 9));
    let num_lin = linearize(
        &numeric(Drag::Absolute, false),
        &Condition::fixed_attitude(a, b, c),
    )
    .expect("ok");
    assert_matches_fd(&num_lin, false, Drag::Absolute);
}

/// The same entry at the §4.1.2 cruise conditions: ∂ÿ/∂φ is −g/C_θo along x_E
/// (printed −g in (4.28)) and −g along y_E (printed −g/C_φo in (4.42)).
#[test]
fn cruise_phi_entries_follow_the_derivative() {
    let g = var("g");
    let lin = linearize(
        &Model::under_actuated(Drag::Absolute),
        &Condition::cruise_x(sym("t_theta")),
    )
    .expect("ok");
    let (_, ct) = sin_cos("t_theta");
    assert!(same(&lin.a[(4, 6)], &-(&g / &ct)));
    assert!(!same(&lin.a[(4, 6)], &-g.clone()));
    let lin = linearize(
        &Model::under_actuated(Drag::Absolute),
        &Condition::cruise_y(sym("t_phi")),
    )
    .expect("ok");
    let (_, cf) = sin_cos("t_phi");
    assert!(same(&lin.a[(4, 6)], &-g.clone()));
    assert!(!same(&lin.a[(4, 6)], &-(&g / &cf)));
}

/// Vertical climb: the attitude block scales with the trim thrust,
/// F_z/m = g + c_t·ż_o, not g as printed in (4.15).
#[test]
fn vertical_climb_attitude_block_scales_with_thrust() {
    let zd = var("zdot_o");
    let lin = linearize(
        &Model::under_actuated(Drag::Absolute),
        &Condition::vertical_climb(zd.clone()),
    )
    .expect("ok");
    let k = var("g") + var("c_t") * &zd;
    let z = RatFunc::zero;
    assert_block(
        &block(&lin, 3, 6),
        [
            [z(), k.clone(), z()],
            [-k.clone(), z(), z()],
            [z(), z(), z()],
        ],
    );
}

/// (vi) Fully actuated hovers: f = 0 (checked in trim.rs) and B has rank 6,
/// with symbolic angles and parameters. Also the attitude blocks the
/// derivative gives when the body force is R⁻¹·(0, 0, m·g): perturbing an
/// Euler angle rotates the weight-cancelling force about that angle's axis,
/// so ∂(R·F)/∂α = (axis_α × e_z)·m·g and ψ never tilts it. At pitch θ that is
/// [[0, g, 0], [−g·C_θ, 0, 0], 0], not (4.107)'s [[0, g, 0], [−g, 0, g·T_θ],
/// [0, −g·T_θ, 0]]; at roll φ it is [[0, g, 0], [−g, 0, 0], 0], not (4.129)'s
/// [[0, g, g·T_φ], [−g/C_φ, 0, 0], [−g·T_φ, 0, 0]].
#[test]
fn fully_actuated_hovers() {
    let model = Model::fully_actuated(Drag::Absolute);
    let g = var("g");
    let z = RatFunc::zero;
    for cond in [
        Condition::full_hover(),
        Condition::full_yaw(sym("t_psi")),
        Condition::full_pitch(sym("t_theta")),
        Condition::full_roll(sym("t_phi")),
        Condition::full_attitude(sym("t_phi"), sym("t_theta"), sym("t_psi")),
    ] {
        let lin = linearize(&model, &cond).expect("ok");
        assert!(lin.is_trim(), "{}", cond.name);
        assert_eq!(lin.b.rank(), 6, "{}", cond.name);
    }
    let pitch = linearize(&model, &Condition::full_pitch(sym("t_theta"))).expect("ok");
    let (_, ct) = sin_cos("t_theta");
    assert_block(
        &block(&pitch, 3, 6),
        [
            [z(), g.clone(), z()],
            [-(&g * &ct), z(), z()],
            [z(), z(), z()],
        ],
    );
    let roll = linearize(&model, &Condition::full_roll(sym("t_phi"))).expect("ok");
    assert_block(
        &block(&roll, 3, 6),
        [
            [z(), g.clone(), z()],
            [-g.clone(), z(), z()],
            [z(), z(), z()],
        ],
    );
    // B_t = R/m is a full 3×3 block (not the 3×1 column printed in (4.111)).
    let (st, ct) = sin_cos("t_theta");
    let m = var("m");
    assert_same(
        &[
            pitch.b[(3, 0)].clone(),
            pitch.b[(3, 2)].clone(),
            pitch.b[(5, 0)].clone(),
        ],
        &[&ct / &m, &st / &m, -(&st / &m)],
    );
}

#[test]
fn drag_option_sets_the_velocity_block() {
    for (drag, expected) in [
        (Drag::Absolute, -var("c_t")),
        (Drag::PerMass, -(var("c_t") / var("m"))),
    ] {
        let lin = linearize(
            &Model::under_actuated(drag),
            &Condition::hover(Angle::zero()),
        )
        .expect("ok");
        for i in 0..3 {
            assert!(same(&lin.a[(3 + i, 3 + i)], &expected));
            assert!(same(&lin.a[(i, 3 + i)], &RatFunc::one()));
        }
    }
}

/// C selects (z_E, y_E, x_E, ψ) and (x_E, y_E, z_E, φ, θ, ψ).
#[test]
fn outputs_are_the_chosen_states() {
    let check = |model: Model, picks: &[usize]| {
        let lin = linearize(&model, &Condition::hover(Angle::zero())).expect("ok");
        assert_eq!(lin.c.shape(), (picks.len(), 12));
        for (i, &k) in picks.iter().enumerate() {
            for j in 0..12 {
                assert!(same(
                    &lin.c[(i, j)],
                    &if j == k {
                        RatFunc::one()
                    } else {
                        RatFunc::zero()
                    }
                ));
            }
            assert_eq!(lin.output_names[i], lin.state_names[k]);
        }
    };
    check(Model::under_actuated(Drag::Absolute), &[2, 1, 0, 8]);
    check(Model::fully_actuated(Drag::Absolute), &[0, 1, 2, 6, 7, 8]);
}

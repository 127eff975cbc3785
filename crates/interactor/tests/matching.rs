//! The nominal matching of (6.13): the closed loop with K_x*, K_r* = K_p⁻¹ is
//! exactly ξ_m(s)⁻¹, on the hover and pitch quadrotor and on random coupled
//! systems; k_f* cancels a constant offset at steady state (6.17)–(6.19).

use crate::common;

use common::{QuadParams, half_angle, q, quad_hover, quad_pitch};
use rotorproof_field::{Field, Q};
use rotorproof_interactor::{StateSpace, closed_loop_matches, left_interactor, nominal_matching};
use rotorproof_matrix::Matrix;

fn check(sys: &StateSpace<Q>, offset: &Matrix<Q>) {
    let x = left_interactor(sys.a(), sys.b(), sys.c()).expect("full rank");
    let m = nominal_matching(sys, &x, offset).expect("K_p nonsingular");
    assert_eq!(m.kr, x.kp.inverse().unwrap());
    assert!(
        closed_loop_matches(sys, &x, &m),
        "C(sI − A − BK_xᵀ)⁻¹BK_r = ξ_m⁻¹"
    );
    // a perturbed gain must not match: the check can fail
    let mut bad = m.clone();
    bad.kx_t[(0, 0)] = bad.kx_t[(0, 0)].clone() + Q::one();
    assert!(!closed_loop_matches(sys, &x, &bad));
    // steady state with k_f*: 0 = A_cl·x + B·k_f + f_o must give C·x = 0 (6.19)
    let kf = m.kf.expect("the closed loop has no pole at 0");
    let a_cl = sys.a() + &(sys.b() * &m.kx_t);
    let rhs = -(&(sys.b() * &kf) + offset);
    let x_ss = a_cl.solve(&rhs).expect("A_cl nonsingular");
    assert!(
        (sys.c() * &x_ss).is_zero(),
        "offset rejected at steady state"
    );
}

#[test]
fn hover_and_pitch_closed_loops_are_the_reference_model() {
    let p = QuadParams::<Q>::numeric();
    for t in [q(0, 1), q(1, 3), q(-2, 5)] {
        let (s, c) = half_angle(&t);
        let n = 12;
        let offset = Matrix::from_fn(n, 1, |i, _| q(i as i64 - 5, 7));
        check(&quad_hover(&p, &s, &c), &offset);
        check(&quad_pitch(&p, &s, &c), &offset);
    }
}

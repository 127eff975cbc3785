//! (vi) Diagonal input compensation W_c = diag(1/(s+2)², 1, 1, 1).

use crate::common;

use common::*;
use rotorproof_field::{Field, Q};
use rotorproof_interactor::{
    CompensatorError, compensate, design_conditions, lag, left_interactor, realize_diagonal,
    series_with_compensator, sign_pattern,
};
use rotorproof_matrix::Matrix;
use rotorproof_poly::{Poly, RatFn};

fn wc() -> Vec<RatFn<Q>> {
    vec![lag(&qi(2), 2), RatFn::one(), RatFn::one(), RatFn::one()]
}

/// The realisation of 1/(s+2)² is the companion form of (7.26):
/// A_c = [[0, 1], [−4, −4]], B_c = e_2, C_c = e_1ᵀ, no feedthrough.
#[test]
fn realisation_of_the_lag() {
    let r = realize_diagonal(&wc()).unwrap();
    assert_eq!(r.a, mat(&[&[0, 1], &[-4, -4]]));
    assert_eq!(r.b, mat(&[&[0, 0, 0, 0], &[1, 0, 0, 0]]));
    assert_eq!(r.c, mat(&[&[1, 0], &[0, 0], &[0, 0], &[0, 0]]));
    assert_eq!(r.d, Matrix::diag(vec![qi(0), qi(1), qi(1), qi(1)]));
    // Biproper entries get a feedthrough: (s+3)/(s+1) = 1 + 2/(s+1).
    let r = realize_diagonal(&[ratfn(&[3, 1], &[1, 1])]).unwrap();
    assert_eq!(
        (r.a, r.b, r.c, r.d),
        (mat(&[&[-1]]), mat(&[&[1]]), mat(&[&[2]]), mat(&[&[1]]))
    );
}

#[test]
fn compensator_errors() {
    assert_eq!(
        realize_diagonal(&[ratfn(&[0, 0, 1], &[1, 1])]),
        Err(CompensatorError::Improper { index: 0 })
    );
    assert_eq!(
        realize_diagonal(&[RatFn::one(), RatFn::<Q>::zero()]),
        Err(CompensatorError::Zero { index: 1 })
    );
    let p = QuadParams::numeric();
    let (sin, cos) = half_angle(&q(1, 2));
    let sys = quad_hover(&p, &sin, &cos);
    assert_eq!(
        series_with_compensator(&sys, &wc()[..3]),
        Err(CompensatorError::WrongLength {
            inputs: 4,
            found: 3
        })
    );
    assert_eq!(
        compensate::<Q>(&[], &wc(), &qi(1)),
        Err(CompensatorError::NoConditions)
    );
}

/// The series connection's transfer matrix is G(s)·W_c(s).
#[test]
fn series_connection_multiplies_transfer_matrices() {
    let p = QuadParams::numeric();
    let (sin, cos) = half_angle(&q(1, 2));
    let sys = quad_hover(&p, &sin, &cos);
    let comp = series_with_compensator(&sys, &wc()).unwrap();
    assert_eq!(comp.states(), 14);
    let w = Matrix::diag(wc());
    assert_eq!(comp.transfer_matrix(), &sys.transfer_matrix() * &w);
}

/// Row 1 (z, driven by F_z with relative degree 2) becomes relative degree 4:
/// lim (s+1)⁴·1/(s+2)²·G_11 = lim s²·G_11 = 1/m, so K_pc = K_p at hover.
/// At pitch (see the quadrotor tests) the compensated row z is
/// z⁽⁴⁾ = (Cθ/m)·v_1 − gTθ·T_y/J_y + …, row x is (Sθ/m)·v_1 + g·T_y/J_y + …,
/// whose 2×2 block has determinant g/(mJ_yCθ) ≠ 0: the interactor becomes
/// diagonal and the same as at hover.
#[test]
fn compensation_makes_the_interactor_uniform_and_diagonal() {
    let p = QuadParams::numeric();
    let (sy, cy) = half_angle(&q(1, 2));
    let (st, ct) = half_angle(&q(1, 3));
    let hover = quad_hover(&p, &sy, &cy);
    let pitch = quad_pitch(&p, &st, &ct);
    // Uncompensated the two interactors differ (pitch is not diagonal).
    let xh = left_interactor(hover.a(), hover.b(), hover.c()).unwrap();
    let xp = left_interactor(pitch.a(), pitch.b(), pitch.c()).unwrap();
    assert!(xh.diagonal && !xp.diagonal);

    let report = compensate(&[hover.clone(), pitch.clone()], &wc(), &qi(1)).unwrap();
    assert!(report.uniform_diagonal);
    let l = lin(&qi(1));
    let xi = Matrix::from_fn(4, 4, |i, j| {
        if i != j {
            Poly::zero()
        } else {
            l.pow(if i == 3 { 2 } else { 4 })
        }
    });
    for x in &report.interactors {
        let x = x.as_ref().unwrap();
        assert_eq!(x.xi, xi);
        assert_eq!(x.row_degrees, vec![4, 4, 4, 2]);
        assert_eq!(x.sign_pattern(), "+---");
    }
    assert_eq!(report.kpc(0), Some(&xh.kp));
    let tan = st.clone() / ct.clone();
    let z = Q::zero;
    let kpc_pitch = Matrix::from_rows(vec![
        vec![
            ct.clone() / p.m.clone(),
            z(),
            -(p.g.clone() * tan) / p.jy.clone(),
            z(),
        ],
        vec![z(), -(p.g.clone() / (ct.clone() * p.jx.clone())), z(), z()],
        vec![st / p.m.clone(), z(), p.g.clone() / p.jy.clone(), z()],
        vec![z(), z(), z(), Q::one() / (ct.clone() * p.jz.clone())],
    ])
    .unwrap();
    assert_eq!(report.kpc(1), Some(&kpc_pitch));
    // The compensated plants still satisfy (A1)–(A4) (C1, C2, C4, C5).
    for (i, sys) in report.compensated.iter().enumerate() {
        let r = design_conditions(sys, &qi(1)).unwrap();
        assert!(r.all_hold(), "condition {i}: {r:?}");
        assert_eq!(sign_pattern(&r.minors), "+---");
        let check = report.interactors[i]
            .as_ref()
            .unwrap()
            .check(&sys.transfer_matrix());
        assert!(check.is_valid(), "{check:?}");
    }
}

/// Without a compensator (W_c = I) the same set is not uniform.
#[test]
fn identity_compensator_keeps_the_mismatch() {
    let p = QuadParams::numeric();
    let (sy, cy) = half_angle(&q(1, 2));
    let (st, ct) = half_angle(&q(1, 3));
    let set = [quad_hover(&p, &sy, &cy), quad_pitch(&p, &st, &ct)];
    let report = compensate(
        &set,
        &[RatFn::one(), RatFn::one(), RatFn::one(), RatFn::one()],
        &qi(1),
    )
    .unwrap();
    assert!(!report.uniform_diagonal);
    assert_eq!(report.compensated[0], set[0]);
}

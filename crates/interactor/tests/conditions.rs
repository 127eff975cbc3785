//! (v) Zero polynomials and (A1)–(A4) on systems with known zeros and hidden modes.

use crate::common;

use common::*;
use proptest::prelude::*;
use rotorproof_field::{Field, Q};
use rotorproof_interactor::{
    ZeroError, controllability_split, design_conditions, is_detectable, is_minimum_phase,
    is_stabilizable, uncontrollable_polynomial, unobservable_polynomial, zero_polynomial,
};
use rotorproof_poly::{Poly, RatFn};

fn poly(c: &[i64]) -> Poly<Q> {
    Poly::from_coeffs(c.iter().map(|&x| Q::from(x)).collect())
}

/// z(s) = det(sI − A)·det G(s) (Schur complement). For the minimal SISO
/// realisation of (s + 3)/((s + 1)(s + 2)) that is s + 3.
#[test]
fn siso_zero() {
    let sys = realize_entries(&[vec![ratfn(&[3, 1], &[2, 3, 1])]]);
    let z = zero_polynomial(sys.a(), sys.b(), sys.c()).unwrap();
    assert_eq!(z, poly(&[3, 1]));
    assert!(is_minimum_phase(&z));
    let sys = realize_entries(&[vec![ratfn(&[-1, 1], &[2, 3, 1])]]);
    let z = zero_polynomial(sys.a(), sys.b(), sys.c()).unwrap();
    assert_eq!(z, poly(&[-1, 1]));
    assert!(!is_minimum_phase(&z));
}

/// G = [[1/(s+1), 0], [1/(s+2), 1/(s+1)²]] realised with χ = (s+1)³(s+2):
/// det G = 1/(s+1)³, so z = s + 2 — a MIMO zero at a pole of another entry.
#[test]
fn mimo_zero() {
    let g = vec![
        vec![ratfn(&[1], &[1, 1]), RatFn::zero()],
        vec![ratfn(&[1], &[2, 1]), ratfn(&[1], &[1, 2, 1])],
    ];
    let sys = realize_entries(&g);
    assert_eq!(
        zero_polynomial(sys.a(), sys.b(), sys.c()).unwrap(),
        poly(&[2, 1])
    );
    let report = design_conditions(&sys, &qi(1)).unwrap();
    assert!(report.all_hold(), "{report:?}");
    assert_eq!(report.sign_pattern, "++");
}

/// A singular G has z ≡ 0, which is not minimum phase (no (A1)).
#[test]
fn singular_g_has_zero_polynomial_zero() {
    let g = vec![
        vec![ratfn(&[1], &[1, 1]), ratfn(&[1], &[2, 1])],
        vec![ratfn(&[2], &[1, 1]), ratfn(&[2], &[2, 1])],
    ];
    let sys = realize_entries(&g);
    let z = zero_polynomial(sys.a(), sys.b(), sys.c()).unwrap();
    assert!(z.is_zero());
    let report = design_conditions(&sys, &qi(1)).unwrap();
    assert!(!report.minimum_phase && report.interactor.is_err() && !report.minors_nonzero);
    assert!(!report.all_hold());
}

#[test]
fn zero_polynomial_needs_a_square_system() {
    let a = mat::<Q>(&[&[0, 1], &[0, 0]]);
    let b = mat::<Q>(&[&[0], &[1]]);
    let c = mat::<Q>(&[&[1, 0], &[0, 1]]);
    assert_eq!(
        zero_polynomial(&a, &b, &c),
        Err(ZeroError::NotSquare {
            outputs: 2,
            inputs: 1
        })
    );
}

/// The hover quadrotor: Σ k_i = 12 = n, so deg z = n − Σ k_i = 0 and
/// z = lim s¹² det G = det K_p = −g²/(mJ_xJ_yJ_z): no finite zeros. All 12
/// states are controllable and observable, so (A1)–(A4) hold at cos ψ > 0.
#[test]
fn hover_design_conditions() {
    let p = QuadParams::numeric();
    let (sin, cos) = half_angle(&q(1, 2));
    let sys = quad_hover(&p, &sin, &cos);
    let r = design_conditions(&sys, &qi(1)).unwrap();
    let det =
        -(p.g.clone() * p.g.clone()) / (p.m.clone() * p.jx.clone() * p.jy.clone() * p.jz.clone());
    assert_eq!(r.zero_polynomial, Poly::constant(det));
    assert!(r.minimum_phase);
    assert_eq!(r.uncontrollable_polynomial, Poly::one());
    assert_eq!(r.unobservable_polynomial, Poly::one());
    assert!(r.all_hold());
    assert_eq!(r.sign_pattern, "+---");
    // At ψ = π/2 only (A4) fails.
    let (sin, cos) = half_angle(&qi(1));
    let r = design_conditions(&quad_hover(&p, &sin, &cos), &qi(1)).unwrap();
    assert!(r.minimum_phase && r.stabilizable && r.detectable && r.interactor.is_ok());
    assert!(!r.minors_nonzero);
}

/// A = diag(−1, 2), B = e_1: the mode 2 is uncontrollable, not stabilizable;
/// A = diag(2, −3), B = e_1: the hidden mode −3 is stable, stabilizable
/// although A itself is unstable.
#[test]
fn diagonal_hidden_modes() {
    let b = mat::<Q>(&[&[1], &[0]]);
    let a = mat::<Q>(&[&[-1, 0], &[0, 2]]);
    assert_eq!(uncontrollable_polynomial(&a, &b).unwrap(), poly(&[-2, 1]));
    assert!(!is_stabilizable(&a, &b).unwrap());
    let a = mat::<Q>(&[&[2, 0], &[0, -3]]);
    assert_eq!(uncontrollable_polynomial(&a, &b).unwrap(), poly(&[3, 1]));
    assert!(is_stabilizable(&a, &b).unwrap());
    // Duality: with C = e_1ᵀ the same modes are unobservable.
    let c = b.transpose();
    assert_eq!(unobservable_polynomial(&a, &c).unwrap(), poly(&[3, 1]));
    assert!(is_detectable(&a, &c).unwrap());
}

/// A hidden mode in a skewed basis: Â = [[1, 5], [0, −4]], B̂ = e_1, and
/// A = T·Â·T⁻¹, B = T·B̂ with T = [[1, 1], [1, 2]]. The uncontrollable
/// mode is −4, so (A, B) is stabilizable; (Aᵀ, Bᵀ) is its dual, detectable
/// with unobservable polynomial s + 4.
#[test]
fn skewed_hidden_mode() {
    let t = mat::<Q>(&[&[1, 1], &[1, 2]]);
    let ti = t.inverse().unwrap();
    let a = &(&t * &mat::<Q>(&[&[1, 5], &[0, -4]])) * &ti;
    let b = &t * &mat::<Q>(&[&[1], &[0]]);
    assert_eq!(uncontrollable_polynomial(&a, &b).unwrap(), poly(&[4, 1]));
    assert!(is_stabilizable(&a, &b).unwrap());
    let (at, c) = (a.transpose(), b.transpose());
    assert_eq!(unobservable_polynomial(&at, &c).unwrap(), poly(&[4, 1]));
    assert!(is_detectable(&at, &c).unwrap());
    // Moving the hidden mode to +4 breaks both.
    let a = &(&t * &mat::<Q>(&[&[1, 5], &[0, 4]])) * &ti;
    assert!(!is_stabilizable(&a, &b).unwrap());
    assert!(!is_detectable(&a.transpose(), &c).unwrap());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    /// Interpolated z(s) equals det(sI − A)·det G(s) computed over Q(s).
    #[test]
    fn zero_polynomial_is_chi_times_det_g(sys in common::random_system(4, 2, 2)) {
        let z = zero_polynomial(sys.a(), sys.b(), sys.c()).unwrap();
        let chi = Poly::from_coeffs(sys.a().characteristic_polynomial_coeffs());
        let via_g = RatFn::from_poly(chi) * sys.transfer_matrix().determinant();
        prop_assert_eq!(RatFn::from_poly(z), via_g);
    }

    /// The change of basis is block triangular, its blocks' characteristic
    /// polynomials multiply to A's, and the hidden block has size n − rank.
    #[test]
    fn controllability_split_is_exact(sys in common::random_system(4, 1, 1)) {
        let split = controllability_split(sys.a(), sys.b()).unwrap();
        let n = 4;
        let r = split.rank;
        for i in r..n {
            for j in 0..r {
                prop_assert!(split.transformed[(i, j)].is_zero());
            }
        }
        prop_assert_eq!(split.uncontrollable_polynomial.degree(), Some(n - r));
        let top: Vec<usize> = (0..r).collect();
        let a11 = split.transformed.submatrix(&top, &top);
        let chi11 = Poly::from_coeffs(a11.characteristic_polynomial_coeffs());
        let chi = Poly::from_coeffs(sys.a().characteristic_polynomial_coeffs());
        prop_assert_eq!(chi11 * split.uncontrollable_polynomial.clone(), chi);
        prop_assert!(!split.basis.determinant().is_zero());
    }
}

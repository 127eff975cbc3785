//! Property (c) for the MRAC family: along the continuous-time law the crates
//! integrate ([`law_rates`]: (7.55)–(7.57) = (9.45)–(9.47)), the Lyapunov function
//! (7.59) = (9.49),
//!   V = ½ (Σ θ̃_iᵀ θ̃_i / γ_l + tr[Ψ̃ᵀ Ψ̃] / γ_ψ + tr[Θ̃ S Θ̃ᵀ] / γ_θ),
//! never increases: with ε from the error model (9.50),
//!   ε = [0, θ̃_iᵀ η_i] + Ψ̃ ξ + D_s S Θ̃ᵀ ζ,
//! V̇ = −εᵀε/m² ≤ 0 for random parameter errors and signals, at the shipped designs'
//! exact D_s and S (S is checked symmetric positive definite exactly first).

use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;
use rotorproof_airframe::parse_model;
use rotorproof_codegen::{LawSignals, MracDesign, Options, ReferenceGains, Scheme, law_rates};
use rotorproof_field::{OrderedField, Q};
use rotorproof_matrix::Matrix;
use std::sync::OnceLock;

pub(crate) fn design(model: &str, pole: i64) -> MracDesign {
    let text = std::fs::read_to_string(format!("{}/../../{model}", env!("CARGO_MANIFEST_DIR")))
        .expect("model");
    let mut o = Options::new(model, &text, Scheme::Mrac, "x");
    o.shift = Q::from(pole);
    o.mrac_design(&parse_model(&text).expect("model parses"))
        .expect("design")
}

fn quad_design() -> &'static MracDesign {
    static D: OnceLock<MracDesign> = OnceLock::new();
    D.get_or_init(|| design("models/quad-x.json", 1))
}

fn hexa_design() -> &'static MracDesign {
    static D: OnceLock<MracDesign> = OnceLock::new();
    D.get_or_init(|| design("models/hexa-nnppnp.json", 8))
}

/// S = Sᵀ and every leading principal minor positive: S ≻ 0, exactly.
fn positive_definite(s: &Matrix<Q>) -> bool {
    let n = s.rows();
    let symmetric = (0..n).all(|i| (0..n).all(|j| s[(i, j)] == s[(j, i)]));
    symmetric
        && (1..=n).all(|k| {
            Matrix::from_fn(k, k, |i, j| s[(i, j)].clone())
                .determinant()
                .is_positive()
        })
}

pub(crate) fn dense(m: &Matrix<Q>) -> DMatrix<f64> {
    DMatrix::from_fn(m.rows(), m.cols(), |i, j| m[(i, j)].to_f64())
}

/// V̇ along the law and −εᵀε/m², for the given errors and signals; `law_sign`
/// multiplies the D_s the law uses (1: the design's).
fn v_dot(
    d: &MracDesign,
    g: ReferenceGains,
    errs: &[f64],
    sig: &[f64],
    law_sign: f64,
) -> (f64, f64) {
    let (m, p) = (d.outputs(), d.regressor_states() + d.outputs() + 1);
    let (s, ds) = (
        dense(&d.s),
        DVector::from_iterator(m, d.ds.iter().map(Q::to_f64)),
    );
    let mut it = errs.iter().copied();
    let mut lower = DMatrix::from_fn(m, m, |_, _| it.next().unwrap_or(0.0));
    lower.fill_upper_triangle(0.0, 0);
    let psi_t = DMatrix::from_fn(m, m, |_, _| it.next().unwrap_or(0.0));
    let theta_t = DMatrix::from_fn(m, p, |_, _| it.next().unwrap_or(0.0));
    let mut it = sig.iter().copied();
    let e_bar = DVector::from_fn(m, |_, _| it.next().unwrap_or(0.0));
    let zeta = DVector::from_fn(p, |_, _| it.next().unwrap_or(0.0));
    let xi = DVector::from_fn(m, |_, _| it.next().unwrap_or(0.0));
    // θ̃_iᵀη_i = (θ̃_l ē)_i: the strictly lower triangle sees ē_j for j < i only.
    let eps = &lower * &e_bar + &psi_t * &xi + DMatrix::from_diagonal(&ds) * &s * &theta_t * &zeta;
    let eta2: f64 = (1..m)
        .map(|i| (0..i).map(|j| e_bar[j] * e_bar[j]).sum::<f64>())
        .sum();
    let m2 = 1.0 + zeta.norm_squared() + xi.norm_squared() + eta2;
    let r = law_rates(
        &(&ds * law_sign),
        g,
        &LawSignals {
            eps: &eps,
            e_bar: &e_bar,
            zeta: &zeta,
            xi: &xi,
            m2,
        },
        None,
    );
    // The true parameters are constant, so d/dt of an error is the estimate's rate.
    let v = (lower.component_mul(&r.theta_l)).sum() / g.l
        + (psi_t.component_mul(&r.psi)).sum() / g.psi
        + (&theta_t.transpose() * &s * &r.theta_t).trace() / g.theta;
    (v, -eps.norm_squared() / m2)
}

#[test]
fn shipped_designs_have_a_positive_definite_s() {
    for (model, pole) in [
        ("models/quad-x.json", 1),
        ("models/hexa-nnppnp.json", 8),
        ("models/octo-nnppnnpp.json", 8),
    ] {
        let d = design(model, pole);
        assert!(
            positive_definite(&d.s),
            "{model}: S is not symmetric positive definite"
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn lyapunov_function_never_increases(
        errs in prop::collection::vec(-5.0..5.0f64, 4 * 4 * 2 + 4 * 17),
        sig in prop::collection::vec(-10.0..10.0f64, 4 + 17 + 4),
        g in (0.1..50.0f64, 0.1..50.0f64, 0.1..50.0f64),
        hexa in any::<bool>(),
    ) {
        let d = if hexa { hexa_design() } else { quad_design() };
        let gains = ReferenceGains { theta: g.0, l: g.1, psi: g.2, ..ReferenceGains::uniform(1.0) };
        let (v, want) = v_dot(d, gains, &errs, &sig, 1.0);
        prop_assert!(v <= 1e-12, "V̇ = {v} > 0");
        prop_assert!((v - want).abs() <= 1e-9 * (1.0 + want.abs()), "V̇ = {v}, −εᵀε/m² = {want}");
    }
}

/// The check has teeth: a law with the wrong sign of D_s makes the same V increase.
#[test]
fn a_wrong_sign_of_ds_is_caught() {
    let d = design("models/quad-x.json", 1);
    let g = ReferenceGains::uniform(1.0);
    let errs: Vec<f64> = (0..4 * 4 * 2 + 4 * 17)
        .map(|k| {
            if k >= 32 {
                0.3 * ((k % 7) as f64 - 3.0)
            } else {
                0.0
            }
        })
        .collect();
    let sig: Vec<f64> = (0..25).map(|k| ((k % 5) as f64 - 2.0) * 0.7).collect();
    let (v, _) = v_dot(&d, g, &errs, &sig, -1.0);
    assert!(v > 0.0, "V̇ = {v} should be positive with a flipped D_s");
}

//! The robust modifications (crates/codegen/src/robust.rs) keep the Lyapunov function
//! (7.59) = (9.49) in check where the plain law's V̇ = −εᵀε/m² no longer holds, because
//! the estimation error carries a modelling error d: ε = ε*(x̃) + d.
//! - dead zone: V̇ ≤ 0 whenever |d|/m ≤ d₀;
//! - switching σ: V̇ ≤ |d|²/(4m²) − Σ_b σ_b·(‖δ_b‖² − ‖δ_b‖·‖δ*_b‖) (δ = x − x₀,
//!   δ* = x* − x₀, the norms of V), so V decreases far from x₀: ultimately bounded;
//! - projection: onto a convex set holding x*, never farther from x* in V's metric,
//!   and Ψ's diagonal keeps the signs of D_s.
//!
//! Each check fails for a deliberately wrong sign (the tests at the end).

use crate::mrac_lyapunov::{dense, design};
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;
use rotorproof_codegen::robust::{project_box, project_s_ball, radii, s_norm, switching_sigma};
use rotorproof_codegen::{Deviations, LawSignals, MracDesign, ReferenceGains, law_rates};
use rotorproof_field::{OrderedField, Q};
use std::sync::OnceLock;

fn hexa() -> &'static MracDesign {
    static D: OnceLock<MracDesign> = OnceLock::new();
    D.get_or_init(|| design("models/hexa-nnppnp.json", 8))
}

/// Three blocks (θ_l strictly lower, Ψ, Θᵀ) from a flat list.
fn blocks(d: &MracDesign, v: &[f64]) -> Deviations {
    let (m, p) = (d.outputs(), d.regressor_states() + d.outputs() + 1);
    let mut it = v.iter().copied().chain(std::iter::repeat(0.0));
    let mut theta_l = DMatrix::from_fn(m, m, |_, _| it.next().unwrap());
    theta_l.fill_upper_triangle(0.0, 0);
    let psi = DMatrix::from_fn(m, m, |_, _| it.next().unwrap());
    let theta_t = DMatrix::from_fn(m, p, |_, _| it.next().unwrap());
    Deviations {
        theta_l,
        psi,
        theta_t,
    }
}

fn sub(a: &Deviations, b: &Deviations) -> Deviations {
    Deviations {
        theta_l: &a.theta_l - &b.theta_l,
        psi: &a.psi - &b.psi,
        theta_t: &a.theta_t - &b.theta_t,
    }
}

/// The block norms of V: Frobenius for θ_l and Ψ, the S-norm for Θᵀ.
fn norms(x: &Deviations, s: &DMatrix<f64>) -> [f64; 3] {
    [x.theta_l.norm(), x.psi.norm(), s_norm(&x.theta_t, s)]
}

/// One instant: parameter errors x̃, deviations δ from the initial estimates, the
/// signals, a modelling error d; returns (V̇, |d|²/m², m²).
struct Instant {
    err: Deviations,
    dev: Deviations,
    e_bar: DVector<f64>,
    zeta: DVector<f64>,
    xi: DVector<f64>,
    d: DVector<f64>,
}

fn instant(d: &MracDesign, err: &[f64], dev: &[f64], sig: &[f64], dist: &[f64]) -> Instant {
    let (m, p) = (d.outputs(), d.regressor_states() + d.outputs() + 1);
    let mut it = sig.iter().copied().chain(std::iter::repeat(0.0));
    Instant {
        err: blocks(d, err),
        dev: blocks(d, dev),
        e_bar: DVector::from_fn(m, |_, _| it.next().unwrap()),
        zeta: DVector::from_fn(p, |_, _| it.next().unwrap()),
        xi: DVector::from_fn(m, |_, _| it.next().unwrap()),
        d: DVector::from_iterator(
            m,
            dist.iter().copied().chain(std::iter::repeat(0.0)).take(m),
        ),
    }
}

/// V̇ along the law with leakage `sigma` per block (None: no leakage), D_s times `law_sign`.
fn v_dot(
    d: &MracDesign,
    g: ReferenceGains,
    x: &Instant,
    sigma: Option<[f64; 3]>,
    law_sign: f64,
) -> (f64, f64, f64) {
    let m = d.outputs();
    let (s, ds) = (
        dense(&d.s),
        DVector::from_iterator(m, d.ds.iter().map(Q::to_f64)),
    );
    let e = &x.err;
    let eps = &e.theta_l * &x.e_bar
        + &e.psi * &x.xi
        + DMatrix::from_diagonal(&ds) * &s * &e.theta_t * &x.zeta
        + &x.d;
    let eta2: f64 = (1..m)
        .map(|i| (0..i).map(|j| x.e_bar[j].powi(2)).sum::<f64>())
        .sum();
    let m2 = 1.0 + x.zeta.norm_squared() + x.xi.norm_squared() + eta2;
    let signals = LawSignals {
        eps: &eps,
        e_bar: &x.e_bar,
        zeta: &x.zeta,
        xi: &x.xi,
        m2,
    };
    let r = law_rates(&(&ds * law_sign), g, &signals, sigma.map(|s| (&x.dev, s)));
    let v = e.theta_l.component_mul(&r.theta_l).sum() / g.l
        + e.psi.component_mul(&r.psi).sum() / g.psi
        + (e.theta_t.transpose() * &s * &r.theta_t).trace() / g.theta;
    (v, x.d.norm_squared() / m2, m2)
}

fn gains(g: (f64, f64, f64), dead_zone: f64, sigma: f64) -> ReferenceGains {
    ReferenceGains {
        theta: g.0,
        l: g.1,
        psi: g.2,
        dead_zone,
        sigma,
        ..ReferenceGains::uniform(1.0)
    }
}

const LEN: usize = 4 * 4 * 2 + 4 * 25;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Dead zone: with |d|/m ≤ d₀, V never increases.
    #[test]
    fn dead_zone_keeps_v_nonincreasing(
        err in prop::collection::vec(-5.0..5.0f64, LEN),
        sig in prop::collection::vec(-10.0..10.0f64, 4 + 25 + 4),
        dir in prop::collection::vec(-1.0..1.0f64, 4),
        frac in 0.0..1.0f64,
        d0 in 1e-4..1.0f64,
        g in (0.1..50.0f64, 0.1..50.0f64, 0.1..50.0f64),
    ) {
        let d = hexa();
        let mut x = instant(d, &err, &[], &sig, &dir);
        let (_, _, m2) = v_dot(d, gains(g, d0, 0.0), &x, None, 1.0);
        // Scale d to |d|/m = frac·d₀.
        let n = x.d.norm().max(1e-300);
        x.d *= frac * d0 * m2.sqrt() / n;
        let (v, _, _) = v_dot(d, gains(g, d0, 0.0), &x, None, 1.0);
        prop_assert!(v <= 1e-9, "V̇ = {v} > 0 with |d|/m = {} ≤ d₀ = {d0}", frac * d0);
    }

    /// Switching σ: V̇ ≤ |d|²/(4m²) − Σ_b σ_b (‖δ_b‖² − ‖δ_b‖‖δ*_b‖) for every σ_b ≥ 0,
    /// and with M₀ ≥ ‖δ*‖ (the switching rule) the leakage never makes V̇ exceed |d|²/(4m²).
    #[test]
    fn switching_sigma_bounds_v_dot(
        err in prop::collection::vec(-5.0..5.0f64, LEN),
        dev in prop::collection::vec(-20.0..20.0f64, LEN),
        sig in prop::collection::vec(-10.0..10.0f64, 4 + 25 + 4),
        dist in prop::collection::vec(-3.0..3.0f64, 4),
        sigma0 in 0.01..10.0f64,
        g in (0.1..50.0f64, 0.1..50.0f64, 0.1..50.0f64),
    ) {
        let d = hexa();
        let s = dense(&d.s);
        let x = instant(d, &err, &dev, &sig, &dist);
        // δ* = δ − x̃ (x̃ = x − x*, δ = x − x₀).
        let star = sub(&x.dev, &x.err);
        let (dn, sn) = (norms(&x.dev, &s), norms(&star, &s));
        let m0: [f64; 3] = std::array::from_fn(|b| sn[b] * 1.01);
        let sigma: [f64; 3] = std::array::from_fn(|b| switching_sigma(sigma0, dn[b] * dn[b], m0[b]));
        let (v, d2, _) = v_dot(d, gains(g, 0.0, sigma0), &x, Some(sigma), 1.0);
        let pull: f64 = (0..3).map(|b| sigma[b] * (dn[b] * dn[b] - dn[b] * sn[b])).sum();
        prop_assert!(pull >= -1e-9, "the leakage pulls away: {pull}");
        let tol = 1e-9 * (1.0 + v.abs() + pull.abs());
        prop_assert!(v <= d2 / 4.0 - pull + tol, "V̇ = {v} > |d|²/4m² − pull = {}", d2 / 4.0 - pull);
    }

    /// Projection onto the convex set: never farther from any x* in the set (V's
    /// metric, block by block), and Ψ's diagonal on the side of D_s afterwards.
    #[test]
    fn projection_is_nonexpansive_toward_the_set(
        start in prop::collection::vec(-50.0..50.0f64, LEN),
        inside in prop::collection::vec(-1.0..1.0f64, LEN),
        radius in 0.1..5.0f64,
    ) {
        let d = hexa();
        let (s, ds) = (dense(&d.s), DVector::from_iterator(4, d.ds.iter().map(Q::to_f64)));
        let x0 = nominal(d);
        let r = radii(radius, &x0.theta_l, &x0.psi, &x0.theta_t, &s);
        let star = point_in_set(&x0, &blocks(d, &inside), &ds, &s, r);
        let mut x = blocks(d, &start);
        let before = norms(&sub(&x, &star), &s);
        project(&mut x, &x0, &ds, &s, r, 1.0);
        let after = norms(&sub(&x, &star), &s);
        for b in 0..3 {
            prop_assert!(after[b] <= before[b] * (1.0 + 1e-12) + 1e-12, "block {b}: {} > {}", after[b], before[b]);
        }
        for i in 0..4 {
            prop_assert!(x.psi[(i, i)] * ds[i] >= 0.0, "Psi[{i}][{i}] = {} against D_s", x.psi[(i, i)]);
        }
    }
}

/// The initial estimates (x₀) of the hexa design.
fn nominal(d: &MracDesign) -> Deviations {
    Deviations {
        theta_l: dense(&d.theta0()),
        psi: dense(&d.psi0()),
        theta_t: dense(&d.theta_t0(0)),
    }
}

/// A point of the convex set from `u` in [−1, 1]: within the boxes (Ψ's diagonal on the
/// side of D_s) and the S-ball.
fn point_in_set(
    x0: &Deviations,
    u: &Deviations,
    ds: &DVector<f64>,
    s: &DMatrix<f64>,
    r: [f64; 3],
) -> Deviations {
    let mut p = Deviations {
        theta_l: &x0.theta_l + &u.theta_l * r[0],
        psi: &x0.psi + &u.psi * r[1],
        theta_t: x0.theta_t.clone(),
    };
    project_box(&mut p.psi, &x0.psi, r[1], Some(ds));
    let dir = &u.theta_t;
    let n = s_norm(dir, s).max(1e-300);
    p.theta_t = &x0.theta_t + dir * (r[2] * u.theta_t[(0, 0)].abs() / n);
    p
}

/// The projection of the crates; `side` −1 puts Ψ's diagonal on the wrong side.
fn project(
    x: &mut Deviations,
    x0: &Deviations,
    ds: &DVector<f64>,
    s: &DMatrix<f64>,
    r: [f64; 3],
    side: f64,
) {
    project_box(&mut x.theta_l, &x0.theta_l, r[0], None);
    project_box(&mut x.psi, &x0.psi, r[1], Some(&(ds * side)));
    project_s_ball(&mut x.theta_t, &x0.theta_t, s, r[2]);
}

/// A small deterministic generator for the counterexample searches.
fn uniform(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
}

fn draw(seed: &mut u64, n: usize, scale: f64) -> Vec<f64> {
    (0..n).map(|_| scale * uniform(seed)).collect()
}

/// Teeth: the dead zone with the wrong sign of D_s lets V increase, and so does a dead
/// zone smaller than the modelling error.
#[test]
fn dead_zone_checks_catch_a_wrong_sign_and_a_small_zone() {
    let d = hexa();
    let mut seed = 7;
    let (mut flipped, mut small) = (false, false);
    for _ in 0..2000 {
        let sig = draw(&mut seed, 33, 10.0);
        let x = instant(d, &draw(&mut seed, LEN, 5.0), &[], &sig, &[]);
        let (v, _, _) = v_dot(d, gains((1.0, 1.0, 1.0), 1e-3, 0.0), &x, None, -1.0);
        flipped |= v > 0.0;
        // Small parameter errors and a large modelling error: ε ≈ d.
        let (err, dist) = (draw(&mut seed, LEN, 1e-4), draw(&mut seed, 4, 1.0));
        let x = instant(d, &err, &[], &sig, &dist);
        let (v, d2, _) = v_dot(d, gains((1.0, 1.0, 1.0), 1e-3, 0.0), &x, None, 1.0);
        small |= v > 0.0 && d2.sqrt() > 1e-3;
    }
    assert!(flipped, "a flipped D_s under the dead zone never raised V");
    assert!(small, "a dead zone below |d|/m never raised V");
}

/// Teeth: leakage of the wrong sign (away from x₀) breaks the σ bound.
#[test]
fn sigma_check_catches_a_wrong_sign() {
    let d = hexa();
    let s = dense(&d.s);
    let mut seed = 11;
    let caught = (0..2000).any(|_| {
        // x̃ = δ/1000: the estimate just beyond x*, on the far side from x₀.
        let dev = draw(&mut seed, LEN, 20.0);
        let err: Vec<f64> = dev.iter().map(|v| v * 1e-3).collect();
        let x = instant(d, &err, &dev, &draw(&mut seed, 33, 10.0), &[]);
        let dn = norms(&x.dev, &s);
        let sn = norms(&sub(&x.dev, &x.err), &s);
        let sigma = [1.0; 3];
        let (v, d2, _) = v_dot(
            d,
            gains((1.0, 1.0, 1.0), 0.0, 1.0),
            &x,
            Some(sigma.map(|v| -v)),
            1.0,
        );
        let pull: f64 = (0..3)
            .map(|b| sigma[b] * (dn[b] * dn[b] - dn[b] * sn[b]))
            .sum();
        v > d2 / 4.0 - pull + 1e-9
    });
    assert!(caught, "leakage away from x0 was never caught");
}

/// Teeth: a projection that puts Ψ's diagonal on the wrong side of D_s moves away from
/// the true parameters.
#[test]
fn projection_check_catches_a_wrong_side() {
    let d = hexa();
    let (s, ds) = (
        dense(&d.s),
        DVector::from_iterator(4, d.ds.iter().map(Q::to_f64)),
    );
    let x0 = nominal(d);
    let r = radii(1.0, &x0.theta_l, &x0.psi, &x0.theta_t, &s);
    let mut seed = 13;
    let caught = (0..2000).any(|_| {
        let star = point_in_set(&x0, &blocks(d, &draw(&mut seed, LEN, 1.0)), &ds, &s, r);
        let mut x = blocks(d, &draw(&mut seed, LEN, 50.0));
        let before = sub(&x, &star).psi.norm();
        project(&mut x, &x0, &ds, &s, r, -1.0);
        sub(&x, &star).psi.norm() > before * (1.0 + 1e-9)
    });
    assert!(
        caught,
        "a projection onto the wrong side of D_s was never caught"
    );
}

/// The projection radii and S are what the crates bake: S ≻ 0 exactly for the design.
#[test]
fn design_s_is_the_metric_and_positive_definite() {
    let d = hexa();
    let n = d.s.rows();
    assert!((1..=n).all(|k| {
        rotorproof_matrix::Matrix::from_fn(k, k, |i, j| d.s[(i, j)].clone())
            .determinant()
            .is_positive()
    }));
}

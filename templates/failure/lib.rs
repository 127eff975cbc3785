{{ banner }}
//! Adaptive actuator failure compensation for a known plant (dissertation Ch. 8) for
//! {{ model }} at the operating condition "{{ condition }}", in discrete time. Owns: the
//! controller state (estimates χ, λ, Υ, the basis θ(t) and the filter states) and one
//! step of the law. Invariants: `#![no_std]`, no allocation, fixed-size arrays, no
//! panics; a non-finite input or result leaves the state untouched, holds the last
//! command and raises the fault flag. Does not know: the nonlinear plant, which rotor
//! failed (that is what it adapts to), the trim (x, r and the command are deviations
//! from the trim of the condition: the rotor thrusts are `TRIM_ROTOR` + command).
//!
//! Plant (8.1): ẋ = A x + B w, w = C_a u, y = C x, u = (I − σ) v + σ ū (8.10).
//! Per step, with ω = [x; r], θ(t) = (1, sin ω_1 t, cos ω_1 t, …) and T = `SAMPLE_TIME`:
//! - v = Σ_i χ_i Λ_i Θ*ᵀ ω + Υ θ (8.31), with the estimates before this step's update;
//! - y = C x, y_m = W_m\[r] (8.3), e = y − y_m, ē = K_p⁻¹ ξ_m h\[e] (8.40);
//! - η = h\[ω] (8.44), ζ = h\[θ] (8.45), ξ = Σ_i χ_i Λ_i Θ*ᵀ η + Υ ζ − h\[v] (8.43);
//! - ε = ē + C_a λ ξ, λ = diag(λ_j) (8.41)–(8.42), m² = 1 + ξᵀξ + ηᵀη + ζᵀζ (8.51);
//! - explicit Euler for (8.48)–(8.50): λ_j ← λ_j − T γ_λ (C_aᵀε)_j ξ_j / m²,
//!   χ_i ← χ_i − T γ_χ (Λ_i Θ*ᵀ η)ᵀ C_aᵀ ε / m² (the text's (8.49) writes λ̇_i for χ̇_i),
//!   Υ ← Υ − T γ_Υ C_aᵀ ε ζᵀ / m².
//!
//! Initial estimates: χ_0 = 1 (no failure), χ_i = 0 otherwise; λ = I (λ estimates
//! I − σ: the error model (8.46) is ε = C_a(λ − (I − σ))ξ + C_a(I − σ)(Σ χ̃_i Λ_i Θ*ᵀ η
//! + Υ̃ ζ)); Υ = 0. With all gains zero this is the nominal no-failure law (8.8).
//!
//! Simplified (documented): f_h(s) = (s + a)^K with the interactor's own a, so
//! ξ_m(s)h(s) = diag(1/(s + a)^(K − k_i)); every filter is a chain of first-order lags
//! discretised by zero-order hold; θ(t) advances by a rotation through ω_k T each
//! sample (cos, sin baked in; renormalised to the unit circle), starting at t = 0 on
//! `new`/`reset`; equal gains γ_λj = γ_λ, γ_χi = γ_χ; no projection. The Lyapunov
//! argument (8.52)–(8.54) covers these laws only without failure (σ = 0, and with the
//! χ weight 1/γ_χ in place of tr(I − σ)/γ_χ): see the generator's audit test.
//!
//! Priority allocation (`Gains::allocate`, on in `Gains::DEFAULT` and `Gains::ZERO`): when
//! TRIM_ROTOR + v leaves [`F_MIN`, `F_MAX`], the command is split into its wrench
//! w = C_a v and its null-space part v − Λ_0 w (the part a compensated pattern lives
//! in, since C_a Λ_i = I for every pattern), the base TRIM_ROTOR + v − Λ_0 w is clipped
//! into the ranges, and w is allocated about it along the columns of Λ_0 by
//! [`desaturate`]: yaw given up first, then the total thrust shifted, roll and pitch
//! scaled only when no thrust attains them; the command is v itself whenever it fits.
//! The law's h\[v\] in ξ (8.43) filters the command returned, the one the rotors get:
//! the plant is driven by it, so the error model (8.46) holds with it while v is cut.
//!
//! Command shaping (`Gains::shape`, on in `Gains::DEFAULT` and `Gains::ZERO`): the
//! reference r reaches the law through a rate limiter, each channel moving toward the
//! requested value by at most `RATE_LIMIT`·T per sample (from 0 at `new`/`reset`), so
//! the wrench the reference model asks for, K_p⁻¹·y_m^(k), stays within a quarter of the
//! intact airframe's margin at the trim (the constant's doc and
//! crates/codegen/src/shaping.rs give the derivation). y_m, e and ω all use the shaped r.

#![no_std]
#![forbid(unsafe_code)]

pub mod constants;

use constants::{
    BASIS_COS_T, BASIS_SIN_T, CA, EBAR_AD, EBAR_BD, EBAR_CD, EBAR_DD, GAMMA_CHI, GAMMA_LAMBDA,
    GAMMA_UPSILON, H_AD, H_BD, H_CD, H_DD, K, KP_INV, LAMBDAS, M, N, NF, NPAT, NR, P, PLANT_C, Q,
    R_SCALE, REF_AD, REF_BD, REF_CD, REF_DD, SAMPLE_TIME, THETA_STAR_T,
};
use constants::{F_MAX, F_MIN, RATE_LIMIT, TRIM_ROTOR};

/// The allocation's directions: Λ_0, column k moves wrench axis k alone (C_a Λ_0 = I).
const ALLOC_D: [[f64; M]; NR] = LAMBDAS[0];

/// Commands `step` returns: one thrust deviation per rotor (from `TRIM_ROTOR`).
pub const OUT: usize = NR;

/// Adaptation gains γ_λ, γ_χ, γ_Υ of (8.48)–(8.50); all zero freezes the estimates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    pub lambda: f64,
    pub chi: f64,
    pub upsilon: f64,
    /// The priority allocation into [F_MIN, F_MAX] (false: v as it is, the plant clips).
    pub allocate: bool,
    /// The reference rate-limited to `RATE_LIMIT` (command shaping).
    pub shape: bool,
}

impl Gains {
    /// The generated defaults `GAMMA_LAMBDA`, `GAMMA_CHI`, `GAMMA_UPSILON`, shaped and allocated.
    pub const DEFAULT: Gains = Gains {
        lambda: GAMMA_LAMBDA,
        chi: GAMMA_CHI,
        upsilon: GAMMA_UPSILON,
        allocate: true,
        shape: true,
    };
    /// No adaptation: the nominal no-failure controller v = Λ_0 Θ*ᵀ ω (8.8), shaped and
    /// allocated.
    pub const ZERO: Gains = Gains {
        lambda: 0.0,
        chi: 0.0,
        upsilon: 0.0,
        allocate: true,
        shape: true,
    };
}

/// The signals of the last accepted step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Signals {
    pub y: [f64; M],
    pub y_m: [f64; M],
    pub e: [f64; M],
    pub e_bar: [f64; M],
    pub epsilon: [f64; M],
    pub xi: [f64; NR],
    pub eta: [f64; P],
    pub zeta: [f64; Q],
    pub theta: [f64; Q],
    pub m2: f64,
}

impl Signals {
    const ZERO: Signals = Signals {
        y: [0.0; M],
        y_m: [0.0; M],
        e: [0.0; M],
        e_bar: [0.0; M],
        epsilon: [0.0; M],
        xi: [0.0; NR],
        eta: [0.0; P],
        zeta: [0.0; Q],
        theta: [0.0; Q],
        m2: 1.0,
    };
}

/// (sin, cos) of ω_k t at t = 0.
const BASIS0: [[f64; 2]; NF] = [[0.0, 1.0]; NF];

/// The adaptive controller: estimates, filter states, basis, last command.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Controller {
    gains: Gains,
    chi: [f64; NPAT],
    lambda: [f64; NR],
    upsilon: [[f64; Q]; NR],
    basis: [[f64; 2]; NF],
    ref_z: [[f64; K]; M],
    ebar_z: [[f64; K]; M],
    eta_z: [[f64; K]; P],
    zeta_z: [[f64; K]; Q],
    hv_z: [[f64; K]; NR],
    signals: Signals,
    /// The shaped reference of the last sample (command shaping).
    r_shaped: [f64; M],
    u_last: [f64; NR],
    fault: bool,
    faults: u32,
}

impl Default for Controller {
    fn default() -> Self {
        Self::new()
    }
}

/// χ(0): pattern 0 (no failure) indicated.
const fn chi0() -> [f64; NPAT] {
    let mut chi = [0.0; NPAT];
    chi[0] = 1.0;
    chi
}

impl Controller {
    /// χ_0 = 1, λ = I, Υ = 0, filters at rest, t = 0, default gains.
    pub const fn new() -> Self {
        Self::with_gains(Gains::DEFAULT)
    }

    pub const fn with_gains(gains: Gains) -> Self {
        Controller {
            gains,
            chi: chi0(),
            lambda: [1.0; NR],
            upsilon: [[0.0; Q]; NR],
            basis: BASIS0,
            ref_z: [[0.0; K]; M],
            ebar_z: [[0.0; K]; M],
            eta_z: [[0.0; K]; P],
            zeta_z: [[0.0; K]; Q],
            hv_z: [[0.0; K]; NR],
            signals: Signals::ZERO,
            r_shaped: [0.0; M],
            u_last: [0.0; NR],
            fault: false,
            faults: 0,
        }
    }

{% include "common/guard.rs" %}
    /// χ_i, the estimated indicators of (8.28).
    pub fn chi(&self) -> &[f64; NPAT] {
        &self.chi
    }

    /// λ_j, the estimate of the diagonal of I − σ (8.42).
    pub fn lambda(&self) -> &[f64; NR] {
        &self.lambda
    }

    /// Υ (NR × Q) of (8.32).
    pub fn upsilon(&self) -> &[[f64; Q]; NR] {
        &self.upsilon
    }

    /// Overwrites the estimates χ, λ, Υ (a supervisor's warm start, or the ideal
    /// values of (8.29) in a test); filters, basis and the last command are kept.
    /// Non-finite values are refused: nothing changes and `false` is returned.
    pub fn set_estimates(
        &mut self,
        chi: &[f64; NPAT],
        lambda: &[f64; NR],
        upsilon: &[[f64; Q]; NR],
    ) -> bool {
        if !(all_finite(chi) && all_finite(lambda) && upsilon.iter().all(all_finite)) {
            return false;
        }
        self.chi = *chi;
        self.lambda = *lambda;
        self.upsilon = *upsilon;
        true
    }

    /// θ(t) = (1, sin ω_1 t, cos ω_1 t, …) at the current sample.
    fn theta(&self) -> [f64; Q] {
        let mut theta = [1.0; Q];
        for (k, sc) in self.basis.iter().enumerate() {
            theta[1 + 2 * k] = sc[0];
            theta[2 + 2 * k] = sc[1];
        }
        theta
    }

    /// t ← t + T for the basis (see `rotate`).
    fn rotate_basis(&mut self) {
        self.basis = rotate(&self.basis);
    }

    /// Σ_i χ_i Λ_i a for a wrench-space vector a (length M).
    fn allocate(&self, a: &[f64; M]) -> [f64; NR] {
        let mut out = [0.0; NR];
        for (chi, lambda) in self.chi.iter().zip(&LAMBDAS) {
            for (o, row) in out.iter_mut().zip(lambda) {
                *o += chi * dot(row, a);
            }
        }
        out
    }

    fn advance(&mut self, x: &[f64; N], r: &[f64; M]) -> [f64; NR] {
        let r = &scale_reference(&self.shape(r));
        let omega = regressor(x, r);
        let theta = self.theta();
        let v = add(
            &self.allocate(&mat_vec(&THETA_STAR_T, &omega)),
            &mat_vec(&self.upsilon, &theta),
        );
        let y = mat_vec(&PLANT_C, x);
        let y_m = bank_step(&REF_AD, &REF_BD, &REF_CD, &REF_DD, &mut self.ref_z, r);
        let e = sub(&y, &y_m);
        let xi_m_h_e = bank_step(&EBAR_AD, &EBAR_BD, &EBAR_CD, &EBAR_DD, &mut self.ebar_z, &e);
        let e_bar = mat_vec(&KP_INV, &xi_m_h_e);
        let eta = h_step(&mut self.eta_z, &omega);
        let zeta = h_step(&mut self.zeta_z, &theta);
        let v = if self.gains.allocate { allocate(&v) } else { v };
        let h_v = h_step(&mut self.hv_z, &v);
        let theta_eta = mat_vec(&THETA_STAR_T, &eta);
        let xi = sub(
            &add(&self.allocate(&theta_eta), &mat_vec(&self.upsilon, &zeta)),
            &h_v,
        );
        let mut lambda_xi = xi;
        for (l, g) in lambda_xi.iter_mut().zip(&self.lambda) {
            *l *= g;
        }
        let epsilon = add(&e_bar, &mat_vec(&CA, &lambda_xi));
        let m2 = 1.0 + dot(&xi, &xi) + dot(&eta, &eta) + dot(&zeta, &zeta);
        self.adapt(&epsilon, &xi, &theta_eta, &zeta, m2);
        self.rotate_basis();
        self.signals = Signals {
            y,
            y_m,
            e,
            e_bar,
            epsilon,
            xi,
            eta,
            zeta,
            theta,
            m2,
        };
        v
    }

    /// Command shaping: each channel of the shaped reference moves toward r by at most
    /// RATE_LIMIT·T (r itself when `Gains::shape` is off).
    fn shape(&mut self, r: &[f64; M]) -> [f64; M] {
        if !self.gains.shape {
            return *r;
        }
        for ((s, r), rho) in self.r_shaped.iter_mut().zip(r).zip(&RATE_LIMIT) {
            let most = rho * SAMPLE_TIME;
            *s += (r - *s).max(-most).min(most);
        }
        self.r_shaped
    }

    /// Explicit Euler steps of (8.48)–(8.50).
    fn adapt(
        &mut self,
        epsilon: &[f64; M],
        xi: &[f64; NR],
        theta_eta: &[f64; M],
        zeta: &[f64; Q],
        m2: f64,
    ) {
        let step = SAMPLE_TIME / m2;
        // C_aᵀ ε: one entry per rotor.
        let mut ca_eps = [0.0; NR];
        for (j, c) in ca_eps.iter_mut().enumerate() {
            *c = CA.iter().zip(epsilon).map(|(row, e)| row[j] * e).sum();
        }
        for (chi, lambda_i) in self.chi.iter_mut().zip(&LAMBDAS) {
            let grad: f64 = lambda_i
                .iter()
                .zip(&ca_eps)
                .map(|(row, c)| dot(row, theta_eta) * c)
                .sum();
            *chi -= step * self.gains.chi * grad;
        }
        for ((l, c), x) in self.lambda.iter_mut().zip(&ca_eps).zip(xi) {
            *l -= step * self.gains.lambda * c * x;
        }
        for (row, c) in self.upsilon.iter_mut().zip(&ca_eps) {
            for (u, z) in row.iter_mut().zip(zeta) {
                *u -= step * self.gains.upsilon * c * z;
            }
        }
    }

    fn is_finite(&self) -> bool {
        all_finite(&self.chi)
            && all_finite(&self.lambda)
            && self.upsilon.iter().all(all_finite)
            && self.basis.iter().all(all_finite)
            && self.ref_z.iter().all(all_finite)
            && self.ebar_z.iter().all(all_finite)
            && self.eta_z.iter().all(all_finite)
            && self.zeta_z.iter().all(all_finite)
            && self.hv_z.iter().all(all_finite)
            && self.signals.m2.is_finite()
            && all_finite(&self.signals.epsilon)
    }
}

/// ω = [x; r] (8.31).
fn regressor(x: &[f64; N], r: &[f64; M]) -> [f64; P] {
    let mut omega = [0.0; P];
    for (o, v) in omega.iter_mut().zip(x.iter().chain(r)) {
        *o = *v;
    }
    omega
}

/// The priority allocation of the command v (crate doc): v itself when TRIM_ROTOR + v
/// is inside the ranges; else w = C_a v allocated about the clipped base
/// TRIM_ROTOR + v − Λ_0 w, minus TRIM_ROTOR.
fn allocate(v: &[f64; NR]) -> [f64; NR] {
    let thrust = add(&TRIM_ROTOR, v);
    if inside(&thrust) {
        return *v;
    }
    let w = mat_vec(&CA, v);
    let base = sub(&thrust, &mat_vec(&ALLOC_D, &w));
    sub(&desaturate(&base, &w), &TRIM_ROTOR)
}

{% include "common/allocate.rs" %}

{% include "common/filters.rs" %}

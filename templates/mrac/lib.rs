{{ banner }}
//! State-feedback output-tracking MRAC (dissertation Ch. 6–7) for {{ model }} at the
//! operating condition "{{ condition }}", in discrete time. Owns: the controller state
//! (estimates Θ, θ_i, Ψ and the filter states) and one step of the law. Invariants:
//! `#![no_std]`, no allocation, fixed-size arrays, no panics; a non-finite input or
//! result leaves the state untouched, holds the last command and raises the fault
//! flag. Does not know: the nonlinear plant, failures, the trim (x, r, u and y are
//! deviations from the trim of the condition).
//!
//! Per step, with ω = [x; r; 1] and T = `SAMPLE_TIME`:
//! - u = Θᵀω = K_xᵀx + K_r r + k_f (6.20), with the estimates before this step's update;
//! - y = C x, y_m = W_m[r] (6.11), e = y − y_m (7.41);
//! - ē = ξ_m h[e] (7.48), ζ = h[ω] (7.53), ξ = Θᵀζ − h[Θᵀω] (7.52), η_i = (ē_1 … ē_{i−1}) (7.49);
//! - ε = ē + [0, θ_iᵀη_i] + Ψξ (7.51), m² = 1 + ζᵀζ + ξᵀξ + Σ η_iᵀη_i (7.58);
//! - explicit Euler for (7.55)–(7.57): θ_i ← θ_i − T·γ_l·ε_i·η_i/m²,
//!   Θᵀ ← Θᵀ − T·γ_θ·D_s·ε·ζᵀ/m², Ψ ← Ψ − T·γ_ψ·ε·ξᵀ/m².
//!
//! Simplified (documented): f_h(s) = (s + a)^K with the interactor's own a, so
//! ξ_m(s)h(s) = diag(1/(s + a)^(K − k_i)); every filter (W_m, ξ_m h, h) is a chain
//! of first-order lags discretised by zero-order hold, which treats its input as
//! constant over a sample; Γ_θi = γ_l·I and Γ = γ_ψ·I are scalar; no projection;
//! the input compensator W_c of Ch. 7 is not included (ξ_m is diagonal here).

#![no_std]
#![forbid(unsafe_code)]

pub mod constants;

use constants::{
    DS, EBAR_AD, EBAR_BD, EBAR_CD, EBAR_DD, GAMMA_L, GAMMA_PSI, GAMMA_THETA, H_AD, H_BD, H_CD,
    H_DD, K, M, N, P, PLANT_C, PSI0, REF_AD, REF_BD, REF_CD, REF_DD, SAMPLE_TIME, THETA_L0,
    THETA_T0,
};

/// Adaptation gains γ_θ, γ_l, γ_ψ of (7.55)–(7.57); all zero freezes the estimates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    pub theta: f64,
    pub l: f64,
    pub psi: f64,
}

impl Gains {
    /// The generated defaults `GAMMA_THETA`, `GAMMA_L`, `GAMMA_PSI`.
    pub const DEFAULT: Gains = Gains {
        theta: GAMMA_THETA,
        l: GAMMA_L,
        psi: GAMMA_PSI,
    };
    /// No adaptation: the nominal controller (6.12) with Θ(0).
    pub const ZERO: Gains = Gains {
        theta: 0.0,
        l: 0.0,
        psi: 0.0,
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
    pub xi: [f64; M],
    pub zeta: [f64; P],
    pub m2: f64,
}

impl Signals {
    const ZERO: Signals = Signals {
        y: [0.0; M],
        y_m: [0.0; M],
        e: [0.0; M],
        e_bar: [0.0; M],
        epsilon: [0.0; M],
        xi: [0.0; M],
        zeta: [0.0; P],
        m2: 1.0,
    };
}

/// The adaptive controller: estimates, filter states, last command.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Controller {
    gains: Gains,
    theta_t: [[f64; P]; M],
    theta_l: [[f64; M]; M],
    psi: [[f64; M]; M],
    ref_z: [[f64; K]; M],
    ebar_z: [[f64; K]; M],
    zeta_z: [[f64; K]; P],
    hu_z: [[f64; K]; M],
    signals: Signals,
    u_last: [f64; M],
    fault: bool,
    faults: u32,
}

impl Default for Controller {
    fn default() -> Self {
        Self::new()
    }
}

impl Controller {
    /// Θ(0), θ_i(0), Ψ(0) from the nominal design, filters at rest, default gains.
    pub const fn new() -> Self {
        Self::with_gains(Gains::DEFAULT)
    }

    pub const fn with_gains(gains: Gains) -> Self {
        Controller {
            gains,
            theta_t: THETA_T0,
            theta_l: THETA_L0,
            psi: PSI0,
            ref_z: [[0.0; K]; M],
            ebar_z: [[0.0; K]; M],
            zeta_z: [[0.0; K]; P],
            hu_z: [[0.0; K]; M],
            signals: Signals::ZERO,
            u_last: [0.0; M],
            fault: false,
            faults: 0,
        }
    }

    /// Back to [`Controller::with_gains`] with the current gains.
    pub fn reset(&mut self) {
        *self = Self::with_gains(self.gains);
    }

    /// One sample: the command u for state x and reference r. A non-finite x or r,
    /// or a step whose result would not be finite, changes nothing but the fault
    /// flag and returns the last command.
    pub fn step(&mut self, x: &[f64; N], r: &[f64; M]) -> [f64; M] {
        if all_finite(x) && all_finite(r) {
            let mut next = *self;
            let u = next.advance(x, r);
            if all_finite(&u) && next.is_finite() {
                next.u_last = u;
                next.fault = false;
                *self = next;
                return u;
            }
        }
        self.fault = true;
        self.faults = self.faults.saturating_add(1);
        self.u_last
    }

    /// Θᵀ = [K_xᵀ | K_r | k_f] (M × P).
    pub fn theta_t(&self) -> &[[f64; P]; M] {
        &self.theta_t
    }

    /// θ_i of (7.55) as the strictly lower triangle of an M × M matrix.
    pub fn theta_l(&self) -> &[[f64; M]; M] {
        &self.theta_l
    }

    /// Ψ of (7.57).
    pub fn psi(&self) -> &[[f64; M]; M] {
        &self.psi
    }

    pub fn signals(&self) -> &Signals {
        &self.signals
    }

    pub fn gains(&self) -> Gains {
        self.gains
    }

    /// The last command returned.
    pub fn last_command(&self) -> [f64; M] {
        self.u_last
    }

    /// The last step was rejected (non-finite input or result).
    pub fn fault(&self) -> bool {
        self.fault
    }

    /// Rejected steps since `new` or `reset` (saturating).
    pub fn fault_count(&self) -> u32 {
        self.faults
    }

    fn advance(&mut self, x: &[f64; N], r: &[f64; M]) -> [f64; M] {
        let omega = regressor(x, r);
        let y = mat_vec(&PLANT_C, x);
        let y_m = bank_step(&REF_AD, &REF_BD, &REF_CD, &REF_DD, &mut self.ref_z, r);
        let e = sub(&y, &y_m);
        let e_bar = bank_step(&EBAR_AD, &EBAR_BD, &EBAR_CD, &EBAR_DD, &mut self.ebar_z, &e);
        let zeta = h_step(&mut self.zeta_z, &omega);
        let u = mat_vec(&self.theta_t, &omega);
        let h_u = h_step(&mut self.hu_z, &u);
        let xi = sub(&mat_vec(&self.theta_t, &zeta), &h_u);
        let epsilon = add(
            &add(&e_bar, &mat_vec(&self.theta_l, &e_bar)),
            &mat_vec(&self.psi, &xi),
        );
        let m2 = 1.0 + dot(&zeta, &zeta) + dot(&xi, &xi) + eta_norm2(&e_bar);
        self.adapt(&epsilon, &e_bar, &zeta, &xi, m2);
        self.signals = Signals {
            y,
            y_m,
            e,
            e_bar,
            epsilon,
            xi,
            zeta,
            m2,
        };
        u
    }

    /// Explicit Euler steps of (7.55)–(7.57).
    fn adapt(
        &mut self,
        epsilon: &[f64; M],
        e_bar: &[f64; M],
        zeta: &[f64; P],
        xi: &[f64; M],
        m2: f64,
    ) {
        let step = SAMPLE_TIME / m2;
        for (i, ((l_row, (t_row, p_row)), (eps, ds))) in self
            .theta_l
            .iter_mut()
            .zip(self.theta_t.iter_mut().zip(self.psi.iter_mut()))
            .zip(epsilon.iter().zip(&DS))
            .enumerate()
        {
            // η_i holds ē_j for j < i only: θ_i stays strictly lower triangular.
            for (l, eb) in l_row.iter_mut().zip(e_bar).take(i) {
                *l -= step * self.gains.l * eps * eb;
            }
            for (t, z) in t_row.iter_mut().zip(zeta) {
                *t -= step * self.gains.theta * ds * eps * z;
            }
            for (p, x) in p_row.iter_mut().zip(xi) {
                *p -= step * self.gains.psi * eps * x;
            }
        }
    }

    fn is_finite(&self) -> bool {
        self.theta_t.iter().all(all_finite)
            && self.theta_l.iter().all(all_finite)
            && self.psi.iter().all(all_finite)
            && self.ref_z.iter().all(all_finite)
            && self.ebar_z.iter().all(all_finite)
            && self.zeta_z.iter().all(all_finite)
            && self.hu_z.iter().all(all_finite)
            && self.signals.m2.is_finite()
            && all_finite(&self.signals.epsilon)
    }
}

{% include "common/filters.rs" %}

{{ banner }}
{%- if rotors %}
//! Adaptive MRAC with the control distributor C_d (dissertation Ch. 9) for {{ model }}
//! at the operating condition "{{ condition }}", in discrete time: the rotor commands
//! are v = C_d·u_c (9.8) with u_c = Θᵀω (9.27), ω = [x; r; β; 1] (9.28), and the
//! adaptive laws (9.45)–(9.48) update Θ, θ_i, Ψ without knowing which rotor failed,
//! when, or how. Owns: the controller state (estimates, filter states, the basis
//! oscillators) and one step of the law. Invariants: `#![no_std]`, no allocation,
//! fixed-size arrays, no panics; a non-finite input or result leaves the state
//! untouched, holds the last command and raises the fault flag. Does not know: the
//! nonlinear plant, which rotors have failed, the trim (x, r, u_c, v and y are
//! deviations from the trim; rotor thrusts are `TRIM_ROTOR` + v).
{%- else %}
//! State-feedback output-tracking MRAC (dissertation Ch. 6–7) for {{ model }} at the
//! operating condition "{{ condition }}", in discrete time. Owns: the controller state
//! (estimates Θ, θ_i, Ψ and the filter states) and one step of the law. Invariants:
//! `#![no_std]`, no allocation, fixed-size arrays, no panics; a non-finite input or
//! result leaves the state untouched, holds the last command and raises the fault
//! flag. Does not know: the nonlinear plant, failures, the trim (x, r, u and y are
//! deviations from the trim of the condition).
{%- endif %}
//!
//! Per step, with ω = [x; r; β; 1] (β(t) = (sin ω_k t, cos ω_k t)_k, `NB` = 0 in
//! Ch. 7) and T = `SAMPLE_TIME`:
//! - u = Θᵀω = K_xᵀx + K_r r + K_β β + k_f (6.20), (9.27), with the estimates before
//!   this step's update;
//! - y = C x, y_m = W_m\[r] (6.11), e = y − y_m (7.41);
//! - ē = ξ_m h\[e] (7.48), ζ = h\[ω] (7.53), ξ = Θᵀζ − h\[Θᵀω] (7.52), η_i = (ē_1 … ē_{i−1}) (7.49);
//! - ε = ē + [0, θ_iᵀη_i] + Ψξ (7.51), m² = 1 + ζᵀζ + ξᵀξ + Σ η_iᵀη_i (7.58);
//! - explicit Euler for (7.55)–(7.57) = (9.45)–(9.47): θ_i ← θ_i − T·γ_l·ε_i·η_i/m²,
//!   Θᵀ ← Θᵀ − T·γ_θ·D_s·ε·ζᵀ/m², Ψ ← Ψ − T·γ_ψ·ε·ξᵀ/m²;
//! - the robust modifications (each a field of `Gains`; `Gains::UNMODIFIED` is the
//!   dissertation's gradient law above; this crate's defaults are in `Gains::DEFAULT`):
//!   - dead zone: the three gradient terms are scaled by f = max(0, 1 − d₀²m²/|ε|²), so
//!     nothing adapts while |ε|/m ≤ d₀ (`DEAD_ZONE`). With ε = ε* + d, d a bounded
//!     modelling error (sampling, the nonlinear plant, noise), V̇ = −f·εᵀ(ε − d)/m² ≤ 0
//!     whenever |d|/m ≤ d₀: V of (7.59) never increases;
//!   - switching σ-modification: each block x ∈ {θ_l, Ψ, Θᵀ} also moves by
//!     −T·γ·σ_s·(x − x₀), σ_s = σ₀·clamp(‖x − x₀‖²/M₀² − 1, 0, 1) (`SIGMA`, M₀ = R/2 of
//!     the block, Θᵀ in the S-norm of V). For M₀ ≥ ‖x* − x₀‖ the leakage never increases V,
//!     and outside √2·M₀ it makes V decrease against any bounded d: the estimates are
//!     ultimately bounded;
//!   - projection: after the step, θ_l and Ψ are clamped to boxes of half-width R around
//!     their initial values, Ψ's diagonal kept on the side of D_s (Ψ* = D_s·S with S ≻ 0
//!     has sign(ψ*_ii) = sign(d_i): the sign the law relies on), and Θᵀ is scaled back
//!     onto the S-ball ‖Θᵀ − Θᵀ(0)‖_S ≤ R (`RADII`). Each is the orthogonal projection,
//!     in V's metric, onto a convex set; if the set holds the true parameters, it never
//!     increases V;
//!   - saturation-aware estimation error: ξ = Θᵀζ − h\[u_d\] with the virtual command the
//!     rotors deliver, u_d = u + C_a·(v_sat − v), v_sat the rotor command clipped to
//!     [`F_MIN`, `F_MAX`] (rotor-commanding crates without W_c). The plant is driven by
//!     u_d, so (7.54) holds exactly while saturated: the clipped part of the command is
//!     not read as a parameter error and the law does not wind up.
{%- if rotors %}
//!
//! Priority allocation (`Gains::allocate`, on in `Gains::DEFAULT`): the rotor thrusts are
//! [`desaturate`]\(`TRIM_ROTOR`, u_c\) − `TRIM_ROTOR` instead of C_d·u_c: equal to it whenever
//! TRIM_ROTOR + C_d·u_c lies in [`F_MIN`, `F_MAX`]; otherwise always inside, with yaw given
//! up first, then the total thrust shifted, and roll and pitch scaled only when no
//! thrust attains them (PX4's sequential desaturation, each step solved exactly; a fixed
//! number of passes, no iteration). The saturation-aware error then reads the allocated
//! thrusts as v_sat: the law sees the command the rotors deliver.
//!
//! Command shaping (`Gains::shape`, on in `Gains::DEFAULT` and `Gains::ZERO`): the
//! reference r reaches the law through a rate limiter, each channel moving toward the
//! requested value by at most `RATE_LIMIT`·T per sample (from 0 at `new`/`reset`), so
//! the wrench the reference model asks for, K_p⁻¹·y_m^(k), stays within a quarter of the
//! intact airframe's margin at the trim (the constant's doc and
//! crates/codegen/src/shaping.rs give the derivation). y_m, e and ω all use the shaped r.
{%- endif %}
//!
//! The arguments for Θᵀ use the design's S; under a failure S* differs and the margins
//! M₀, R must cover √κ(S*S⁻¹)·‖Θ* − Θ₀‖_S (stated, not checked at run time).
//!
//! Simplified (documented): f_h(s) = (s + a)^K with the interactor's own a, so
//! ξ_m(s)h(s) = diag(1/(s + a)^(K − k_i)); every filter (W_m, ξ_m h, h) is a chain
//! of first-order lags discretised by zero-order hold, which treats its input as
//! constant over a sample; Γ_θi = γ_l·I and Γ = γ_ψ·I are scalar.
{%- if compensator %}
//! The input compensator W_c(s) = diag(1/(s + 2)², 1, 1, 1) of (7.11) runs inside the
//! controller on its own command, u = W_c\[u_c]; its states x_c are in ω, and the
//! design is for G(s)·W_c(s), whose ξ_m is diagonal and the same at hover and cruise.
{%- else %}
//! No input compensator W_c (the design's ξ_m is diagonal without one).
{%- endif %}

#![no_std]
#![forbid(unsafe_code)]

pub mod constants;

use constants::{
    BASIS_COS_T, BASIS_SIN_T, DEAD_ZONE, DS, EBAR_AD, EBAR_BD, EBAR_CD, EBAR_DD, GAMMA_L,
    GAMMA_PSI, GAMMA_THETA, H_AD, H_BD, H_CD, H_DD, K, M, N, NC, NF, P, PLANT_C, PSI0, R_SCALE,
    RADII, REF_AD, REF_BD, REF_CD, REF_DD, S_LDS, SAMPLE_TIME, SATURATION_AWARE, SIGMA, THETA_L0,
    THETA_T0,
};
{%- if compensator %}
use constants::{COMP_AD, COMP_BD, COMP_C, COMP_D};
{%- endif %}
{%- if rotors %}
use constants::{CA, CD, F_MAX, F_MIN, NR, RATE_LIMIT, TRIM_ROTOR};

/// The allocation's directions: column k of C_d moves wrench axis k alone (C_a·C_d = I).
const ALLOC_D: [[f64; M]; NR] = CD;

/// Commands `step` returns: one thrust deviation per rotor, v = C_d·u_c (9.8).
pub const OUT: usize = NR;
{%- else %}

/// Commands `step` returns: the wrench deviation (F_z, T_x, T_y, T_z).
pub const OUT: usize = M;
{%- endif %}

/// Adaptation gains γ_θ, γ_l, γ_ψ of (7.55)–(7.57) (all zero freezes the estimates)
/// and the robust modifications (see the crate doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    pub theta: f64,
    pub l: f64,
    pub psi: f64,
    /// d₀ of the dead zone on |ε|/m (0: none).
    pub dead_zone: f64,
    /// σ₀ of the switching σ-modification (0: none).
    pub sigma: f64,
    /// Project onto the convex set of radii `RADII` (which keeps the signs of D_s).
    pub projection: bool,
    /// The estimation error uses the delivered (clipped) rotor thrusts.
    pub saturation_aware: bool,
    /// Rotor crates: the priority allocation into [F_MIN, F_MAX] (false: the command is
    /// C_d·u_c as it is and the plant clips); no effect on a wrench crate.
    pub allocate: bool,
    /// Rotor crates: the reference rate-limited to `RATE_LIMIT` (command shaping); no
    /// effect on a wrench crate.
    pub shape: bool,
}

impl Gains {
    /// The generated defaults: `GAMMA_*` and the modifications the crate was generated with.
    pub const DEFAULT: Gains = Gains {
        theta: GAMMA_THETA,
        l: GAMMA_L,
        psi: GAMMA_PSI,
        dead_zone: DEAD_ZONE,
        sigma: SIGMA,
        projection: RADII[0] > 0.0,
        saturation_aware: SATURATION_AWARE,
        allocate: true,
        shape: true,
    };
    /// The dissertation's gradient law (7.55)–(7.57) with the generated gains, unmodified,
    /// its reference unshaped and its command unallocated.
    pub const UNMODIFIED: Gains = Gains {
        dead_zone: 0.0,
        sigma: 0.0,
        projection: false,
        saturation_aware: false,
        allocate: false,
        shape: false,
        ..Gains::DEFAULT
    };
    /// No adaptation: the nominal controller (6.12) with Θ(0), its reference shaped and
    /// its command allocated.
    pub const ZERO: Gains = Gains {
        theta: 0.0,
        l: 0.0,
        psi: 0.0,
        allocate: true,
        shape: true,
        ..Gains::UNMODIFIED
    };
}

/// The signals of the last accepted step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Signals {
    /// The regressor ω = [x; x_c; r; β; 1] of this step.
    pub omega: [f64; P],
    /// The virtual command u = Θᵀω (before any compensator or distributor).
    pub u: [f64; M],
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
        omega: [0.0; P],
        u: [0.0; M],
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
    /// (sin ω_k t, cos ω_k t) at the next sample.
    basis: [[f64; 2]; NF],
    /// The compensator's state x_c (empty without W_c).
    comp_z: [f64; NC],
    signals: Signals,
    /// The shaped reference of the last sample (command shaping).
    r_shaped: [f64; M],
    u_last: [f64; OUT],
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
            basis: [[0.0, 1.0]; NF],
            comp_z: [0.0; NC],
            signals: Signals::ZERO,
            r_shaped: [0.0; M],
            u_last: [0.0; OUT],
            fault: false,
            faults: 0,
        }
    }

{% include "common/guard.rs" %}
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

    fn advance(&mut self, x: &[f64; N], r: &[f64; M]) -> [f64; OUT] {
        let r = &scale_reference(&self.shape(r));
        let omega = regressor(x, &self.comp_z, r, &self.basis);
        self.basis = rotate(&self.basis);
        let y = mat_vec(&PLANT_C, x);
        let y_m = bank_step(&REF_AD, &REF_BD, &REF_CD, &REF_DD, &mut self.ref_z, r);
        let e = sub(&y, &y_m);
        let e_bar = bank_step(&EBAR_AD, &EBAR_BD, &EBAR_CD, &EBAR_DD, &mut self.ebar_z, &e);
        let zeta = h_step(&mut self.zeta_z, &omega);
        let u = mat_vec(&self.theta_t, &omega);
        let applied = compensate(&mut self.comp_z, &u);
        let v = command(&applied);
        let out = if self.gains.allocate {
            allocate(&v, &applied)
        } else {
            v
        };
        let delivered = if self.gains.saturation_aware {
            delivered(&u, &v, &out)
        } else {
            u
        };
        let h_u = h_step(&mut self.hu_z, &delivered);
        let xi = sub(&mat_vec(&self.theta_t, &zeta), &h_u);
        let epsilon = add(
            &add(&e_bar, &mat_vec(&self.theta_l, &e_bar)),
            &mat_vec(&self.psi, &xi),
        );
        let m2 = 1.0 + dot(&zeta, &zeta) + dot(&xi, &xi) + eta_norm2(&e_bar);
        self.adapt(&epsilon, &e_bar, &zeta, &xi, m2);
        self.signals = Signals {
            omega,
            u,
            y,
            y_m,
            e,
            e_bar,
            epsilon,
            xi,
            zeta,
            m2,
        };
        out
    }

{%- if rotors %}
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
{%- else %}
    /// A wrench crate does not shape its reference.
    fn shape(&mut self, r: &[f64; M]) -> [f64; M] {
        self.r_shaped = *r;
        *r
    }
{%- endif %}

    /// Explicit Euler steps of (7.55)–(7.57) with the dead zone and the σ leakage, then
    /// the projection.
    fn adapt(
        &mut self,
        epsilon: &[f64; M],
        e_bar: &[f64; M],
        zeta: &[f64; P],
        xi: &[f64; M],
        m2: f64,
    ) {
        let g = self.gains;
        let step = SAMPLE_TIME * dead_zone_factor(dot(epsilon, epsilon), m2, g.dead_zone) / m2;
        let [s_l, s_p, s_t] = self.leakage().map(|s| SAMPLE_TIME * s);
        let rows = (self.theta_l.iter_mut().zip(&THETA_L0))
            .zip(self.theta_t.iter_mut().zip(&THETA_T0))
            .zip(self.psi.iter_mut().zip(&PSI0));
        for (i, ((((l_row, l0), (t_row, t0)), (p_row, p0)), (eps, ds))) in
            rows.zip(epsilon.iter().zip(&DS)).enumerate()
        {
            // η_i holds ē_j for j < i only: θ_i stays strictly lower triangular.
            for ((l, l0), eb) in l_row.iter_mut().zip(l0).zip(e_bar).take(i) {
                *l -= g.l * (step * eps * eb + s_l * (*l - l0));
            }
            for ((t, t0), z) in t_row.iter_mut().zip(t0).zip(zeta) {
                *t -= g.theta * (step * ds * eps * z + s_t * (*t - t0));
            }
            for ((p, p0), x) in p_row.iter_mut().zip(p0).zip(xi) {
                *p -= g.psi * (step * eps * x + s_p * (*p - p0));
            }
        }
        if g.projection {
            self.project();
        }
    }

    /// σ_s of θ_l, Ψ and Θᵀ at the current estimates (M₀ = R/2; fixed σ without radii).
    fn leakage(&self) -> [f64; 3] {
        let d = [
            dist2(&self.theta_l, &THETA_L0),
            dist2(&self.psi, &PSI0),
            s_dist2(&self.theta_t),
        ];
        core::array::from_fn(|b| switching_sigma(self.gains.sigma, d[b], RADII[b] / 2.0))
    }

    /// Onto the convex set: θ_l and Ψ boxes (Ψ's diagonal on the side of D_s), Θᵀ the S-ball.
    fn project(&mut self) {
        for (row, row0) in self.theta_l.iter_mut().zip(&THETA_L0) {
            for (v, v0) in row.iter_mut().zip(row0) {
                *v = v.clamp(v0 - RADII[0], v0 + RADII[0]);
            }
        }
        for (i, (row, row0)) in self.psi.iter_mut().zip(&PSI0).enumerate() {
            for (j, (v, v0)) in row.iter_mut().zip(row0).enumerate() {
                let (mut lo, mut hi) = (v0 - RADII[1], v0 + RADII[1]);
                if i == j && DS[i] > 0.0 {
                    lo = lo.max(0.0);
                } else if i == j {
                    hi = hi.min(0.0);
                }
                *v = v.clamp(lo, hi);
            }
        }
        let n2 = s_dist2(&self.theta_t);
        if n2 > RADII[2] * RADII[2] {
            let k = RADII[2] / sqrt(n2);
            for (row, row0) in self.theta_t.iter_mut().zip(&THETA_T0) {
                for (v, v0) in row.iter_mut().zip(row0) {
                    *v = v0 + (*v - v0) * k;
                }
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
            && all_finite(&self.comp_z)
            && self.signals.m2.is_finite()
            && all_finite(&self.signals.epsilon)
    }
}

/// ω = [x; x_c; r; β; 1] (6.20), (9.28).
fn regressor(x: &[f64; N], xc: &[f64; NC], r: &[f64; M], basis: &[[f64; 2]; NF]) -> [f64; P] {
    let mut omega = [1.0; P];
    let beta = basis.iter().flatten();
    for (o, v) in omega
        .iter_mut()
        .zip(x.iter().chain(xc).chain(r).chain(beta))
    {
        *o = *v;
    }
    omega
}

{%- if compensator %}
/// u = W_c\[u_c] (7.11): y = C_c x_c + D_c u_c, then x_c ← Ad x_c + Bd u_c.
fn compensate(z: &mut [f64; NC], u_c: &[f64; M]) -> [f64; M] {
    let y = add(&mat_vec(&COMP_C, z), &mat_vec(&COMP_D, u_c));
    *z = add(&mat_vec(&COMP_AD, z), &mat_vec(&COMP_BD, u_c));
    y
}
{%- else %}
/// No input compensator: the command is u itself.
fn compensate(_z: &mut [f64; NC], u_c: &[f64; M]) -> [f64; M] {
    *u_c
}
{%- endif %}
{%- if rotors %}
{%- if compensator %}
/// With W_c between u and the rotors the clipped thrusts are not a virtual command:
/// the estimation error keeps u.
fn delivered(u: &[f64; M], _v: &[f64; OUT], _out: &[f64; OUT]) -> [f64; M] {
    *u
}
{%- else %}
/// u + C_a·(v_sat − v): the virtual command the rotors deliver, v the distributed
/// command C_d·u, v_sat the thrusts TRIM_ROTOR + `out` clipped to [F_MIN, F_MAX] (`out`
/// the allocated command, or v itself without allocation; u when nothing is cut).
fn delivered(u: &[f64; M], v: &[f64; OUT], out: &[f64; OUT]) -> [f64; M] {
    let cut: [f64; OUT] = core::array::from_fn(|j| {
        (TRIM_ROTOR[j] + out[j]).clamp(F_MIN[j], F_MAX[j]) - TRIM_ROTOR[j] - v[j]
    });
    add(u, &mat_vec(&CA, &cut))
}
{%- endif %}

/// v = C_d·u_c (9.8): the distributor shares the virtual command among the rotors.
fn command(u: &[f64; M]) -> [f64; OUT] {
    mat_vec(&CD, u)
}

/// The priority allocation of the command v = C_d·u_c: v itself when TRIM_ROTOR + v is
/// inside the ranges, else [`desaturate`]\(TRIM_ROTOR, u_c\) − TRIM_ROTOR.
fn allocate(v: &[f64; OUT], u_c: &[f64; M]) -> [f64; OUT] {
    if inside(&add(&TRIM_ROTOR, v)) {
        return *v;
    }
    sub(&desaturate(&TRIM_ROTOR, u_c), &TRIM_ROTOR)
}

{% include "common/allocate.rs" %}
{%- else %}
/// A wrench crate does not know the rotors (the plant clips): u is what it knows.
fn delivered(u: &[f64; M], _v: &[f64; OUT], _out: &[f64; OUT]) -> [f64; M] {
    *u
}

/// A wrench crate has no rotors to allocate among.
fn allocate(v: &[f64; OUT], _u_c: &[f64; M]) -> [f64; OUT] {
    *v
}

/// The virtual command is the wrench deviation itself.
fn command(u: &[f64; M]) -> [f64; OUT] {
    *u
}
{%- endif %}

/// The dead-zone factor max(0, 1 − d₀²m²/|ε|²) (1 without a dead zone).
fn dead_zone_factor(eps2: f64, m2: f64, d0: f64) -> f64 {
    let inside = d0 * d0 * m2;
    if d0 <= 0.0 {
        1.0
    } else if eps2 > inside {
        1.0 - inside / eps2
    } else {
        0.0
    }
}

/// σ₀·clamp(‖x − x₀‖²/M₀² − 1, 0, 1); M₀ = 0: the fixed σ₀.
fn switching_sigma(sigma: f64, dist2: f64, m0: f64) -> f64 {
    if sigma <= 0.0 {
        0.0
    } else if m0 <= 0.0 {
        sigma
    } else {
        sigma * (dist2 / (m0 * m0) - 1.0).clamp(0.0, 1.0)
    }
}

/// ‖x − x₀‖² (Frobenius).
fn dist2<const R: usize, const C: usize>(x: &[[f64; C]; R], x0: &[[f64; C]; R]) -> f64 {
    let d = x.iter().flatten().zip(x0.iter().flatten());
    d.map(|(a, b)| (a - b) * (a - b)).sum()
}

/// ‖Θᵀ − Θᵀ(0)‖²_S = tr(Xᵀ S X), X = Θᵀ − Θᵀ(0): the metric of Θ in V (7.59).
fn s_dist2(theta_t: &[[f64; P]; M]) -> f64 {
    let mut sum = 0.0;
    for j in 0..P {
        let x: [f64; M] = core::array::from_fn(|i| theta_t[i][j] - THETA_T0[i][j]);
        sum += dot(&x, &mat_vec(&S_LDS, &x));
    }
    sum
}

/// √x by Newton's method from a power-of-two guess (`no_std` has no `f64::sqrt`):
/// within an ulp or two for positive finite x, which is all the projection's scale needs.
pub fn sqrt(x: f64) -> f64 {
    if x.is_nan() || x < 0.0 {
        return f64::NAN;
    }
    if x == 0.0 || x.is_infinite() {
        return x;
    }
    // Halving the exponent gives a guess within a factor of 2.
    let mut y = f64::from_bits(((x.to_bits() >> 1) + (1023u64 << 51)) & !(1u64 << 63));
    for _ in 0..6 {
        y = 0.5 * (y + x / y);
    }
    y
}

/// Σ_{i=2..M} η_iᵀη_i: ē_j (0-based) appears in η_i for the M − 1 − j rows below it.
fn eta_norm2(e_bar: &[f64; M]) -> f64 {
    e_bar
        .iter()
        .enumerate()
        .map(|(j, v)| (M - 1 - j) as f64 * v * v)
        .sum()
}

{% include "common/filters.rs" %}

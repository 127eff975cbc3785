//! The robust modifications of the MRAC-family laws (Ioannou & Sun, *Robust Adaptive
//! Control*, §8.5): a dead zone on the normalised estimation error, a switching
//! σ-modification and a projection onto a convex set that keeps the signs of D_s in
//! Ψ's diagonal, plus the per-channel balance of ē and the saturation-aware estimation
//! error.
//! Written once here for the reference law and the Lyapunov tests; the generated
//! crates carry the same few lines in `no_std` form (templates/mrac/lib.rs).
//!
//! With V = ½(Σ θ̃_iᵀθ̃_i/γ_l + tr Ψ̃ᵀΨ̃/γ_ψ + tr Θ̃ S Θ̃ᵀ/γ_θ) (7.59) and an estimation
//! error ε = ε* + d carrying a bounded modelling error d (sampling, the nonlinear
//! plant, noise), the gradient law gives V̇ = −εᵀ(ε − d)/m², which is not sign-definite:
//! - dead zone: the gradient is scaled by f = max(0, 1 − d₀²m²/|ε|²); where f > 0,
//!   |ε|/m > d₀, so V̇ = −f·εᵀ(ε − d)/m² ≤ −f·|ε|/m·(|ε| − |d|)/m ≤ 0 whenever |d|/m ≤ d₀;
//! - switching σ: each block x (θ_l, Ψ, Θ) leaks toward its initial value x₀ with
//!   σ_s = σ₀·clamp(‖x − x₀‖²/M₀² − 1, 0, 1) in V's metric (S for Θ). If M₀ ≥ ‖x* − x₀‖,
//!   σ_s·⟨x̃, x − x₀⟩ ≥ 0, so the leakage never increases V, and beyond √2·M₀ it gives
//!   V̇ ≤ −σ₀(‖x − x₀‖² − ‖x − x₀‖·‖x* − x₀‖) + |d|²/(4m²): ultimately bounded;
//! - projection: after each step every block is projected orthogonally (in V's metric)
//!   onto a convex set C ∋ x*: θ_l and Ψ onto boxes (elementwise clamps, with Ψ's
//!   diagonal kept on the side of D_s: Ψ* = D_s S, S ≻ 0, has sign(Ψ*_ii) = sign(d_i)),
//!   Θᵀ onto the S-ball ‖Θᵀ − Θᵀ₀‖_S ≤ R (radial). A projection onto a convex set
//!   containing x* never increases ‖x − x*‖, so it never increases V.
//!
//! The metric of Θ is the design's S (the LDS of the nominal K_p); under a failure or a
//! parameter error the true S* differs and the σ and projection arguments need the
//! margins M₀, R ≥ √κ(S*S⁻¹)·‖Θ* − Θ₀‖_S (stated, not checked at run time).

use nalgebra::{DMatrix, DVector};

/// `generate --law`: which preset the modifications start from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Law {
    /// [`Robust::DEFAULT`].
    Robust,
    /// [`Robust::DISSERTATION`]: (7.55)–(7.57) as the text writes them.
    Dissertation,
}

impl Law {
    pub fn preset(self) -> Robust {
        match self {
            Law::Robust => Robust::DEFAULT,
            Law::Dissertation => Robust::DISSERTATION,
        }
    }
}

/// The modifications a crate bakes as its defaults (`Gains::DEFAULT`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Robust {
    /// d₀ of the dead zone on |ε|/m; 0: off.
    pub dead_zone: f64,
    /// σ₀ of the switching σ-modification; 0: off.
    pub sigma: f64,
    /// R: the projection radius, relative to each block's nominal size (at least 1);
    /// 0: no projection (and σ then leaks with M₀ = 0, the fixed σ-modification).
    pub radius: f64,
    /// Balanced channels: ē scaled per row by a^(K − k_i) (crate::design::ebar_scale),
    /// so every row of ε has the same DC gain from its tracking error, and the γ_i of D_s
    /// (7.43) chosen so that every row of Θ adapts at the same rate (the slowest row's).
    pub balance: bool,
    /// The estimation error uses the thrusts the rotors deliver, clipped to
    /// \[f_min, f_max\], instead of the command: ξ = Θᵀζ − h\[C_a·v_sat\]. The error model
    /// (7.54) then holds exactly while saturated (the clipped part of the command is
    /// not a parameter error), so the law does not wind up. Rotor-commanding crates
    /// without W_c only.
    pub saturation_aware: bool,
}

impl Robust {
    /// The dissertation's law (7.55)–(7.57): no modification.
    pub const DISSERTATION: Robust = Robust {
        dead_zone: 0.0,
        sigma: 0.0,
        radius: 0.0,
        balance: false,
        saturation_aware: false,
    };
    /// The defaults of `generate --law robust` (docs/controllers.md, "Robust adaptation": the
    /// measurements that chose them).
    pub const DEFAULT: Robust = Robust {
        dead_zone: 1e-3,
        sigma: 0.1,
        radius: 4.0,
        balance: true,
        saturation_aware: true,
    };

    /// Whether anything differs from the dissertation's law.
    pub fn is_modified(&self) -> bool {
        *self != Robust::DISSERTATION
    }
}

/// The dead-zone factor f = max(0, 1 − d₀²m²/|ε|²) (1 without a dead zone).
pub fn dead_zone_factor(eps_norm2: f64, m2: f64, d0: f64) -> f64 {
    if d0 <= 0.0 {
        return 1.0;
    }
    let inside = d0 * d0 * m2;
    if eps_norm2 > inside {
        1.0 - inside / eps_norm2
    } else {
        0.0
    }
}

/// The switching σ_s for a block at squared distance `dist2` from its initial value:
/// σ₀·clamp(‖x − x₀‖²/M₀² − 1, 0, 1) (0 within M₀, σ₀ beyond √2·M₀; squared so that the
/// `no_std` crates need no square root); M₀ = 0 is the fixed σ-modification.
pub fn switching_sigma(sigma: f64, dist2: f64, m0: f64) -> f64 {
    if sigma <= 0.0 {
        0.0
    } else if m0 <= 0.0 {
        sigma
    } else {
        sigma * (dist2 / (m0 * m0) - 1.0).clamp(0.0, 1.0)
    }
}

/// ‖X‖_S = √tr(Xᵀ S X) for X of M rows.
pub fn s_norm(x: &DMatrix<f64>, s: &DMatrix<f64>) -> f64 {
    (x.transpose() * s * x).trace().max(0.0).sqrt()
}

/// The absolute radii R of θ_l, Ψ and Θᵀ (`RADII` of a crate): `radius`·max(size of
/// x₀, 1), the size the largest entry for the boxes and ‖Θᵀ(0)‖_S for the ball; all 0
/// without projection.
pub fn radii(
    radius: f64,
    theta_l0: &DMatrix<f64>,
    psi0: &DMatrix<f64>,
    theta_t0: &DMatrix<f64>,
    s: &DMatrix<f64>,
) -> [f64; 3] {
    [max_abs(theta_l0), max_abs(psi0), s_norm(theta_t0, s)].map(|n| radius * n.max(1.0))
}

/// Θᵀ onto the S-ball of radius `r` around Θᵀ₀ (radial: S-orthogonal).
pub fn project_s_ball(x: &mut DMatrix<f64>, x0: &DMatrix<f64>, s: &DMatrix<f64>, r: f64) {
    let dev = &*x - x0;
    let n = s_norm(&dev, s);
    if n > r {
        *x = x0 + dev * (r / n);
    }
}

/// Elementwise clamp onto [x₀ − b, x₀ + b]; with `signs`, Ψ's diagonal kept on the
/// side of D_s (sign(d_i)·ψ_ii ≥ 0): the box ∩ half-spaces is a box.
pub fn project_box(x: &mut DMatrix<f64>, x0: &DMatrix<f64>, b: f64, signs: Option<&DVector<f64>>) {
    for i in 0..x.nrows() {
        for j in 0..x.ncols() {
            let (mut lo, mut hi) = (x0[(i, j)] - b, x0[(i, j)] + b);
            if let Some(d) = signs.filter(|_| i == j) {
                if d[i] > 0.0 {
                    lo = lo.max(0.0);
                } else {
                    hi = hi.min(0.0);
                }
            }
            if lo <= hi {
                x[(i, j)] = x[(i, j)].clamp(lo, hi);
            }
        }
    }
}

/// The largest absolute entry (a block's nominal size for a box).
pub fn max_abs(x: &DMatrix<f64>) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}

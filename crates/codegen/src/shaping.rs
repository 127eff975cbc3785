//! Command shaping: the rate limit of each reference channel, derived exactly from the
//! intact airframe's thrust margins at the design trim, so that the reference model
//! never asks the rotors for more than they can give.
//!
//! The argument, per output channel i with W_m,ii = a^k/(s + a)^k (k = k_i; the crates
//! feed diag(a^k_i)·r into 1/(s + a)^k):
//! 1. tracking y_m asks, through the plant's high-frequency gain, for the wrench
//!    deviation u = K_p⁻¹·(y_m^(k_1), …, y_m^(k_M)) (ξ_m = diag((s + a)^k_i) and
//!    ξ_m K_p-matching, (6.11)–(6.12)), on top of what the state feedback needs;
//! 2. for r starting at 0, y_m^(k) = h^(k−1) ∗ ṙ with h(t) = a^k t^(k−1) e^(−at)/(k − 1)!
//!    the impulse response of W_m (h and its first k − 2 derivatives vanish at 0), and
//!    h^(k−1)(t) = a^k·L_(k−1)(at)·e^(−at) (Rodrigues' formula for the Laguerre
//!    polynomial L_(k−1)), whose L¹ norm is a^(k−1)·∫|L_(k−1)(x)|e^(−x)dx ≤ a^(k−1)
//!    (Cauchy–Schwarz with ∫L_n²e^(−x)dx = 1 = ∫e^(−x)dx); hence |y_m^(k)| ≤ a^(k−1)·sup|ṙ|;
//! 3. the margins: rotor j has headroom h_j = min(f_max,j − t_j, t_j − f_min,j) at the
//!    trim thrusts t = D·u_o (D the crate's distributor: C_d, or Λ_0 of the failure
//!    scheme); giving each of the four wrench axes a quarter of it, the box
//!    |u_i| ≤ m_i = ¼·min_j h_j/|D_ji| maps into the ranges (Σ_i |D_ji|·m_i ≤ h_j);
//! 4. with V_i = λ·|K_p,ii|·m_i, λ ≤ 1 the largest factor with Σ_l |(K_p⁻¹)_il|·V_l ≤ m_i
//!    for every i (λ = 1 when K_p is diagonal, as at hover), the rate limit
//!    ρ_i = V_i / a^(k_i − 1) keeps u inside the box whenever |ṙ_i| ≤ ρ_i.
//!
//! Everything is exact (Q(√2, √3)) and rounded once; the remaining three quarters of the
//! margin per axis pair are left to the state feedback, disturbances and failures.

use crate::design::MracDesign;
use crate::{CodegenError, Value};
use rotorproof_field::{Field, OrderedField, Q, Q23};
use rotorproof_matrix::Matrix;

/// The rate limits ρ_i (outputs y per second) for distributor `d` (n × 4), trim
/// thrusts `trim` and ranges `f_min`, `f_max` (`None`: no upper limit).
pub fn rate_limits(
    m: &MracDesign,
    d: &Matrix<Q23>,
    trim: &[Q23],
    f_min: &[Q],
    f_max: &[Option<Q>],
) -> Result<Vec<Q23>, CodegenError> {
    let n = d.rows();
    let headroom: Vec<Q23> = (0..n)
        .map(|j| {
            let below = trim[j].clone() - Q23::from(f_min[j].clone());
            match &f_max[j] {
                Some(hi) => below.min(Q23::from(hi.clone()) - trim[j].clone()),
                None => below,
            }
        })
        .collect();
    if let Some(j) = (0..n).find(|&j| !headroom[j].is_positive()) {
        return Err(CodegenError(format!(
            "rotor {}: its trim thrust is at a limit of its range: no margin to shape the reference by",
            j + 1
        )));
    }
    let quarter = Q23::from(Q::from(1) / Q::from(4));
    let box_: Vec<Q23> = (0..d.cols())
        .map(|i| {
            (0..n)
                .filter(|&j| !d[(j, i)].is_zero())
                .map(|j| headroom[j].clone() / d[(j, i)].abs())
                .min()
                .map(|r| r * quarter.clone())
                .ok_or_else(|| CodegenError(format!("wrench axis {i}: no rotor moves it")))
        })
        .collect::<Result<_, _>>()?;
    let kp = |i: usize, l: usize| Q23::from(m.kp[(i, l)].clone());
    let kp_inv = |i: usize, l: usize| Q23::from(m.kr[(i, l)].clone());
    let outputs = m.outputs();
    let v: Vec<Q23> = (0..outputs)
        .map(|i| kp(i, i).abs() * box_[i].clone())
        .collect();
    let mut lambda = Q23::one();
    for (i, mi) in box_.iter().enumerate().take(outputs) {
        let used = (0..outputs).fold(Q23::zero(), |s, l| s + kp_inv(i, l).abs() * v[l].clone());
        if used > *mi {
            lambda = lambda.min(mi.clone() / used);
        }
    }
    let a = Q23::from(m.shift.clone());
    Ok((0..outputs)
        .map(|i| {
            let power = (1..m.row_degrees[i]).fold(Q23::one(), |p, _| p * a.clone());
            lambda.clone() * v[i].clone() / power
        })
        .collect())
}

/// The RATE_LIMIT constant of a crate: its doc says how it was derived.
pub(crate) fn rate_limit_constant(limits: &[Q23], src: &crate::Source<'_>) -> crate::Constant {
    let value = Value::List(
        limits
            .iter()
            .map(|q| Value::Leaf(crate::literal::float(crate::literal::nearest_f64(q))))
            .collect(),
    );
    crate::Constant {
        name: "RATE_LIMIT".into(),
        doc: vec![
            "Command shaping: the largest rate (output units per second: m/s for z_E, y_E, x_E, rad/s for".into(),
            "psi) at which each reference channel moves; the controller follows r at most this fast.".into(),
            "Derived exactly (crates/codegen/src/shaping.rs) from the intact airframe at the design trim:".into(),
            "rho_i = lambda |K_p,ii| m_i / a^(k_i - 1), m_i = 1/4 min_j h_j / |D_ji| (h_j the thrust headroom".into(),
            "min(f_max - t_j, t_j - f_min) of rotor j, D the distributor), so |y_m^(k_i)| <= a^(k_i - 1) rho_i".into(),
            "and the wrench K_p^-1 y_m^(k) the reference asks for stays within a quarter of each axis' margin.".into(),
            src.line("eqs. (6.11)-(6.12), the model's thrust ranges"),
        ],
        ty: format!("[f64; {}]", limits.len()),
        value,
        exact: None,
    }
}

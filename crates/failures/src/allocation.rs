//! Control allocation Λ_σ per compensable pattern, and the fixed distributor
//! C_d of Ch. 9 checked against every compensable pattern.

use crate::analysis::{FailureAnalysis, Pattern};
use rotorproof_airframe::Airframe;
use rotorproof_field::{Field, OrderedField, Q23, Sign};
use rotorproof_matrix::Matrix;

/// C_a(I − σ): the effectiveness matrix with the failed rotors' columns zeroed.
pub fn masked_effectiveness(ca: &Matrix<Q23>, p: Pattern) -> Matrix<Q23> {
    Matrix::from_fn(ca.rows(), ca.cols(), |i, j| {
        if p.0 >> j & 1 == 1 {
            Q23::zero()
        } else {
            ca[(i, j)].clone()
        }
    })
}

/// The minimum-norm Λ_σ with C_a(I − σ)·Λ_σ = I: Λ = Bᵀ(BBᵀ)⁻¹ for B = C_a(I − σ),
/// whose rows for failed rotors are zero because B's columns are. `None` when
/// rank B < 4.
pub fn allocation(ca: &Matrix<Q23>, p: Pattern) -> Option<Matrix<Q23>> {
    masked_effectiveness(ca, p).right_inverse_min_norm()
}

/// The distributor: the model's own C_d, or the minimum-norm right inverse of C_a.
pub fn distributor(a: &Airframe) -> Option<Matrix<Q23>> {
    a.distributor
        .clone()
        .or_else(|| allocation(&a.effectiveness(), Pattern(0)))
}

/// The high-frequency gain at the special hover condition (ψ = 0), input
/// (F_z, T_x, T_y, T_z), output (z_E, y_E, x_E, ψ). Each output is a chain of
/// integrators behind one input: z̈ = F_z/m; ÿ ≈ −g·φ with J_x·φ̈ ≈ T_x; ẍ ≈ g·θ
/// with J_y·θ̈ ≈ T_y; J_z·ψ̈ ≈ T_z (drag terms only lower the order), so
/// K_p = diag(1/m, −g/J_x, g/J_y, 1/J_z). A stand-in until the linearization
/// crate computes K_p from the Markov parameters.
pub fn hover_high_frequency_gain(a: &Airframe) -> Matrix<Q23> {
    let q = |x: rotorproof_field::Q| Q23::from(x);
    let [jx, jy, jz] = a.inertia.clone();
    Matrix::diag(vec![
        q(a.mass.clone()).inv().expect("mass is positive"),
        -(q(a.g.clone()) / q(jx)),
        q(a.g.clone()) / q(jy),
        q(jz).inv().expect("J_z is positive"),
    ])
}

/// One row of the distributor table (the dissertation's Prop. 4).
#[derive(Clone, Debug)]
pub struct DistributorRow {
    pub pattern: Pattern,
    /// det(C_a(I − σ)·C_d).
    pub det: Q23,
    /// Signs of the leading principal minors of K_p·C_a(I − σ)·C_d.
    pub minor_signs: Vec<Sign>,
}

/// The distributor checked against every compensable pattern.
#[derive(Clone, Debug)]
pub struct DistributorCheck {
    pub distributor: Matrix<Q23>,
    /// C_a·C_d = I (what a distributor must satisfy without failures).
    pub right_inverse: bool,
    pub rows: Vec<DistributorRow>,
    /// Whether every compensable pattern has the same minor sign pattern.
    pub uniform_signs: bool,
}

/// "+---" from signs.
pub fn sign_pattern(signs: &[Sign]) -> String {
    signs.iter().map(|s| s.symbol()).collect()
}

pub fn check_distributor(a: &Airframe, analysis: &FailureAnalysis) -> Option<DistributorCheck> {
    let ca = a.effectiveness();
    let cd = distributor(a)?;
    let kp = hover_high_frequency_gain(a);
    let rows: Vec<DistributorRow> = analysis
        .compensable()
        .map(|v| {
            let m = &masked_effectiveness(&ca, v.pattern) * &cd;
            let minors = (&kp * &m).leading_principal_minors();
            DistributorRow {
                pattern: v.pattern,
                det: m.determinant(),
                minor_signs: minors.iter().map(Q23::sign).collect(),
            }
        })
        .collect();
    let uniform_signs = rows
        .windows(2)
        .all(|w| w[0].minor_signs == w[1].minor_signs);
    let right_inverse = (&ca * &cd) == Matrix::identity(4);
    Some(DistributorCheck {
        distributor: cd,
        right_inverse,
        rows,
        uniform_signs,
    })
}

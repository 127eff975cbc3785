//! One input compensator W_c(s) (7.11) for the whole envelope: whether it
//! makes every ξ_m the same diagonal matrix, and the compensated gains K_pc.

use crate::analysis::{ConditionReport, default_shift};
use crate::display::{matrix_strings, poly_matrix_strings};
use rotorproof_field::{Field, Q};
use rotorproof_interactor::{compensate, lag, sign_pattern};
use rotorproof_json::PathError;
use rotorproof_poly::RatFn;

/// W_c(s) = diag(1/(s+2)², 1, 1, 1) on (F_z, T_x, T_y, T_z): delays F_z to
/// the relative degree 4 of the translational rows, so the F_z coupling of a
/// tilted thrust no longer needs an off-diagonal interactor entry.
pub fn thrust_lag_compensator() -> Vec<RatFn<Q>> {
    vec![
        lag(&Q::from(2), 2),
        RatFn::one(),
        RatFn::one(),
        RatFn::one(),
    ]
}

/// The compensated plant at one condition.
#[derive(Clone, Debug, PartialEq)]
pub struct CompensatedCondition {
    pub name: String,
    pub diagonal: bool,
    /// ξ_m of G·W_c as exact strings; empty when it has none.
    pub interactor_strings: Vec<Vec<String>>,
    pub kpc_exact: Vec<Vec<String>>,
    pub kpc_minor_signs: String,
}

/// W_c applied at every condition.
#[derive(Clone, Debug, PartialEq)]
pub struct Compensation {
    /// The diagonal of W_c, as strings ("1/(s^2 + 4s + 4)").
    pub compensator: Vec<String>,
    /// Every ξ_m exists, is diagonal and all are identical.
    pub uniform_diagonal: bool,
    pub conditions: Vec<CompensatedCondition>,
}

/// Compensates every condition of `reports` with the same W_c = diag(`w`).
pub fn compensate_envelope(
    reports: &[ConditionReport],
    w: &[RatFn<Q>],
) -> Result<Compensation, PathError> {
    let plants: Vec<_> = reports.iter().map(|r| r.plant.clone()).collect();
    let c = compensate(&plants, w, &default_shift())
        .map_err(|e| PathError::new("compensator", e.to_string()))?;
    let conditions = reports
        .iter()
        .zip(&c.interactors)
        .map(|(r, x)| match x {
            Ok(x) => CompensatedCondition {
                name: r.name.clone(),
                diagonal: x.diagonal,
                interactor_strings: poly_matrix_strings(&x.xi, &x.shift),
                kpc_exact: matrix_strings(&x.kp),
                kpc_minor_signs: sign_pattern(&x.minors()),
            },
            Err(_) => CompensatedCondition {
                name: r.name.clone(),
                diagonal: false,
                interactor_strings: Vec::new(),
                kpc_exact: Vec::new(),
                kpc_minor_signs: String::new(),
            },
        })
        .collect();
    Ok(Compensation {
        compensator: w.iter().map(ToString::to_string).collect(),
        uniform_diagonal: c.uniform_diagonal,
        conditions,
    })
}

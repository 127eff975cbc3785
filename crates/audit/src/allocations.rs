//! Printed allocations Λ_i of Ch. 3 and 8 with the design rule (8.13),
//! C_a(I − σ_i)Λ_i = I, checked for the text's own C_a and for the derived
//! one (d = c_m = 1). Exact entries must give I exactly; entries printed as
//! decimals to k places are allowed the rounding they carry: row i of
//! C_a(I − σ)Λ − I may be off by at most ½·10⁻ᵏ·Σ_j |C_a(i, j)| over the
//! working rotors j (an exact bound, compared exactly).

use crate::finding::{Finding, finding, str_of};
use rotorproof_airframe::builtin;
use rotorproof_failures::{Pattern, allocation, masked_effectiveness};
use rotorproof_field::{Field, OrderedField, Q, Q23};
use rotorproof_matrix::Matrix;
use serde_json::Value;

/// The largest entry of |C_a(I − σ)Λ − I| over its allowance, if any exceeds it.
fn off_by(
    ca: &Matrix<Q23>,
    p: Pattern,
    lambda: &Matrix<Q23>,
    places: Option<u32>,
) -> Option<String> {
    let r = &masked_effectiveness(ca, p) * lambda;
    let id = Matrix::<Q23>::identity(r.rows());
    let half = places.map(|k| Q23::from(Q::new(1, 2) / Field::pow(&Q::from(10), k)));
    for i in 0..r.rows() {
        let allow = match &half {
            None => Q23::zero(),
            Some(h) => {
                (0..ca.cols())
                    .filter(|j| p.0 >> j & 1 == 0)
                    .fold(Q23::zero(), |s, j| s + ca[(i, j)].abs())
                    * h.clone()
            }
        };
        for k in 0..r.cols() {
            let dev = (r[(i, k)].clone() - id[(i, k)].clone()).abs();
            if dev > allow {
                return Some(format!(
                    "entry ({}, {}) is off by {:.2e} (allowed {:.2e})",
                    i + 1,
                    k + 1,
                    dev.to_f64(),
                    allow.to_f64()
                ));
            }
        }
    }
    None
}

/// One claim of the `allocations` list.
pub(crate) fn allocation_claim(
    c: &Value,
    text_matrices: &[(String, Matrix<Q23>)],
) -> Result<Finding, String> {
    let a = builtin(&str_of(c, "frame")?, &str_of(c, "arrangement")?).map_err(|e| e.to_string())?;
    let derived = a
        .normalized_effectiveness()
        .ok_or("claims: regular airframe")?;
    let failed = crate::finding::rotors(&c["failed"]);
    let p = Pattern::from_failed(&failed);
    let lambda = crate::finding::matrix_of(&c["matrix"])?;
    let places = c["decimal_places"].as_u64().map(|k| k as u32);
    let own_eq = str_of(c, "text_effectiveness")?;
    let own = text_matrices
        .iter()
        .find(|(e, _)| *e == own_eq)
        .map(|(_, m)| m)
        .ok_or(format!("claims: no matrix {own_eq}"))?;
    let mut d = Vec::new();
    if let Some(e) = off_by(own, p, &lambda, places) {
        d.push(format!("with the C_a of {own_eq}, C_a(I − σ)Λ ≠ I: {e}"));
    }
    if let Some(e) = off_by(&derived, p, &lambda, places) {
        d.push(format!("with the derived C_a, C_a(I − σ)Λ ≠ I: {e}"));
    }
    let note = if allocation(&derived, p).as_ref() == Some(&lambda) {
        "; it is the minimum-norm one"
    } else {
        ""
    };
    let how = if places.is_some() {
        " to the printed digits"
    } else {
        ""
    };
    finding(
        c,
        d,
        &format!("C_a(I − σ)Λ = I{how} for the C_a of {own_eq} and the derived C_a{note}"),
    )
}

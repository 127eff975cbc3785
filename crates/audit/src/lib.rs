//! The seed audit: every place where what the dissertation prints (transcribed
//! as data in models/dissertation/claims.json) differs from what rotorproof
//! derives from the geometry and the equations, with the equation number.
//!
//! Invariants: a claim is only ever compared with a derivation, never used as
//! an expected value; every comparison is exact (Q(√2,√3), rational
//! functions), but for printed decimals, which are compared with half a unit
//! of their last digit (at a rational point of a rigorous enclosure of a
//! printed angle, far narrower than the digits); a finding is `Agrees`, `Differs` (each
//! differing entry listed) or `NotCheckable` (the reason), never a guess.
//!
//! Kinds (one module each): C_a, determinants, right inverses and
//! allocations (`effectiveness`, `allocations`); Ch. 5 lists; ξ_m, K_p and sign
//! claims (`interactors`); linearization blocks, trims, G(s) and the (7.26)
//! layout (`linearization`); sign ranges such as §6.1.1's, decided by the
//! prover (`ranges`); Propositions 1–3 and (7.19) (`propositions`); the
//! numeric K_pc, A, B of §7.4 (`numeric`); the Ch. 8–9 claims (`failure8`).
//!
//! This crate deliberately knows nothing of printing or the command line, and
//! nothing of how the derivations are made: it asks the airframe, failure and
//! design crates for them (the interactor claims of Ch. 4 and §7.2 are
//! compared with the symbolic derivation of [`rotorproof_design`]) and asks
//! the prover ([`rotorproof_proof`]) for sign proofs over ranges and the
//! condition families ([`rotorproof_families`]) for the failure minors.

mod allocations;
mod effectiveness;
mod expr;
mod failure8;
mod finding;
mod interactors;
mod linearization;
mod numeric;
mod propositions;
mod ranges;

pub use finding::{Finding, Verdict};

use finding::{matrix_of, str_of};
use rotorproof_field::Q23;
use rotorproof_matrix::Matrix;
use serde_json::Value;

/// The transcribed claims, built into the binary.
pub const CLAIMS: &str = include_str!("../../../models/dissertation/claims.json");

/// Audits the built-in claims.
pub fn audit() -> Result<Vec<Finding>, String> {
    audit_claims(CLAIMS)
}

/// Audits claims given as JSON text.
pub fn audit_claims(text: &str) -> Result<Vec<Finding>, String> {
    let v: Value = rotorproof_json::parse(text, &rotorproof_json::Limits::INPUT)
        .map_err(|e| format!("claims: {e}"))?;
    let list = |key: &str| v[key].as_array().cloned().unwrap_or_default();
    let text_matrices: Vec<(String, Matrix<Q23>)> = list("effectiveness")
        .iter()
        .map(|c| Ok((str_of(c, "equation")?, matrix_of(&c["matrix"])?)))
        .collect::<Result<_, String>>()?;
    let mut out = Vec::new();
    for c in list("effectiveness") {
        out.push(effectiveness::effectiveness(&c)?);
    }
    out.extend(effectiveness::consistency(&text_matrices));
    for c in list("determinants") {
        out.push(effectiveness::determinant(&c)?);
    }
    for c in list("right_inverses") {
        out.push(effectiveness::right_inverse(&c, &text_matrices)?);
    }
    let distributors: Vec<(String, Matrix<Q23>)> = list("right_inverses")
        .iter()
        .map(|c| Ok((str_of(c, "equation")?, matrix_of(&c["matrix"])?)))
        .collect::<Result<_, String>>()?;
    for c in list("allocations") {
        out.push(crate::allocations::allocation_claim(&c, &text_matrices)?);
    }
    for c in list("determinant_tables") {
        out.push(effectiveness::determinant_table(
            &c,
            &text_matrices,
            &distributors,
        )?);
    }
    for c in list("compensable_lists") {
        out.push(effectiveness::compensable_list(&c)?);
    }
    for c in list("interactors") {
        out.push(crate::interactors::interactor_claim(&c)?);
    }
    for c in list("linearizations") {
        out.push(crate::linearization::linearization_claim(&c)?);
    }
    for c in list("layouts") {
        out.push(crate::linearization::layout_claim(&c)?);
    }
    for c in list("sign_ranges") {
        out.push(crate::ranges::sign_range_claim(&c)?);
    }
    for c in list("numeric_gains") {
        out.push(crate::numeric::numeric_gain_claim(&c)?);
    }
    for c in list("failure_compensation") {
        out.push(crate::failure8::failure_claim(&c)?);
    }
    for c in list("numeric_states") {
        out.push(crate::numeric::numeric_state_claim(&c)?);
    }
    for c in list("propositions") {
        out.push(crate::propositions::proposition_claim(&c)?);
    }
    for c in list("pending") {
        let details = vec![format!("not checkable yet: {}", str_of(&c, "reason")?)];
        out.push(Finding {
            equation: str_of(&c, "equation")?,
            what: str_of(&c, "what")?,
            verdict: Verdict::NotCheckable,
            details,
        });
    }
    Ok(out)
}

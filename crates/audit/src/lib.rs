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
//! allocations (`claims`, `allocations`); Ch. 5 lists; ξ_m, K_p and sign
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
mod claims;
mod expr;
mod failure8;
mod interactors;
mod linearization;
mod numeric;
mod propositions;
mod ranges;

pub use claims::{CLAIMS, Finding, Verdict, audit, audit_claims};

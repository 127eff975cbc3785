//! The seed audit: every place where what the dissertation prints (transcribed
//! as data in models/dissertation/claims.json) differs from what rotorproof
//! derives from the geometry and the equations, with the equation number.
//!
//! Invariants: a claim is only ever compared with a derivation, never used as
//! an expected value; every comparison is exact (Q(√2,√3)); a finding says
//! "agrees" or lists each differing entry.
//!
//! This crate deliberately knows nothing of printing or the command line, and
//! nothing of how the derivations are made: it asks the airframe, failure and
//! design crates for them (the interactor claims of Ch. 4 and §7.2 are
//! compared with the symbolic derivation of [`rotorproof_design`]).

mod allocations;
mod claims;
mod expr;
mod failure8;
mod interactors;
mod linearization;
mod numeric;
mod propositions;
mod ranges;

pub use claims::{audit, audit_claims, Finding, Verdict, CLAIMS};

//! Controller crates generated from the exact design. Owns: turning an airframe's
//! analysed operating condition into the source files of a `#![no_std]` controller
//! crate — the `mrac` scheme of Ch. 6–7, the `failure` scheme of Ch. 8 (Λ_i, χ_i,
//! λ, Υ) and the `distributed` scheme of Ch. 9 (C_d and β(t)) — every constant
//! computed exactly first and only then rounded to the nearest f64 (the matrix
//! exponentials of the zero-order hold, computed in f64 by nalgebra, are the one
//! documented exception), the robust modifications of the MRAC-family laws baked as
//! the crate's defaults ([`robust`]: dead zone, switching σ, projection keeping the
//! signs of D_s, balanced channels, saturation-aware error, each with its Lyapunov
//! argument), the priority allocation of the rotor-commanding crates' output
//! ([`allocate`]: inside the thrust ranges, yaw given up first), and the same laws once
//! more with dynamic matrices ([`MracReference`]) for the property tests, the
//! benchmarks and `simulate --controller`.
//! Invariants: output is a pure function of the [`Options`] (model text and file
//! name, scheme, condition, sample time, patterns, basis): deterministic, byte for
//! byte; every file opens with the `@generated` banner; a pattern the failure
//! analysis calls non-compensable is refused, never generated.
//! Does not know: the file system or the command line (the CLI writes the files),
//! the nonlinear plant and the simulator.

pub mod allocate;
mod bank;
mod c_api;
mod constant;
mod design;
mod discrete;
mod distributed;
mod failure;
mod files;
mod generate;
mod literal;
mod metadata;
mod mrac;
mod options;
mod reference;
pub mod robust;
pub mod shaping;

pub use c_api::{C_API_SOURCE, c_api_header};
pub use constant::{Constant, Source, Value};
pub use design::{MracDesign, mrac_design};
pub use discrete::{Realization, lag_chain, zoh};
pub use distributed::{DistributedDesign, distributed_constants, distributed_design};
pub use failure::{
    DEFAULT_GAINS as FAILURE_DEFAULT_GAINS, FailureDesign, FailureGains, FailureReference,
    failure_design,
};
pub use files::generated_banner;
pub use generate::generate;
pub use literal::{fnv1a64, nearest_f64, rust_f64};
pub use metadata::{Recorded, parse_patterns};
pub use mrac::mrac_constants;
pub use options::{
    BASIS_MAX_LEN, BASIS_RANGE, GAMMA_MAX, Options, POLE_LIMIT, ROBUST_MAX, SAMPLE_TIME_RANGE,
};
pub use reference::{
    Deviations, LawRates, LawSignals, MracReference, ReferenceGains, ReferenceStep, law_rates,
};
pub use robust::Robust;

use std::fmt;

/// The adaptive schemes `generate` knows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scheme {
    /// State-feedback output-tracking MRAC with D_s (Ch. 6–7).
    Mrac,
    /// Adaptive failure compensation for a known plant: Λ_i, χ_i, λ, Υ (Ch. 8).
    Failure,
    /// Distributor C_d and MRAC with the failure signal basis β(t) (Ch. 9).
    Distributed,
}

/// Every scheme, in the order help texts list them.
pub const SCHEMES: [Scheme; 3] = [Scheme::Mrac, Scheme::Failure, Scheme::Distributed];

impl Scheme {
    pub fn parse(s: &str) -> Result<Scheme, CodegenError> {
        SCHEMES.into_iter().find(|k| k.name() == s).ok_or_else(|| {
            let names: Vec<&str> = SCHEMES.iter().map(|k| k.name()).collect();
            CodegenError(format!(
                "unknown scheme {} (schemes: {})",
                rotorproof_field::quote(s),
                names.join(", ")
            ))
        })
    }

    pub fn name(self) -> &'static str {
        match self {
            Scheme::Mrac => "mrac",
            Scheme::Failure => "failure",
            Scheme::Distributed => "distributed",
        }
    }
}

/// Why a controller cannot be generated: one line, for the CLI.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CodegenError(pub String);

impl fmt::Display for CodegenError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for CodegenError {}

//! Rotor failures: which failure patterns σ a multirotor can compensate, how
//! much control authority remains (ACAI), how large the motors must be for a
//! pattern to become compensable, the allocation Λ_σ for each compensable
//! pattern, the fixed distributor C_d of Ch. 9 checked against all of them,
//! and the failure lattice (minimal non-compensable sets, DOT export). The
//! same exact test decides whether any wrench (a trim) is strictly inside what
//! the rotors produce, with the reason when it is not ([`unreachable`](fn@unreachable)); an
//! aircraft whose empty pattern is not compensable cannot hover
//! ([`hover_failure`]), and its lattice then claims nothing ([`Lattice::hovers`]).
//!
//! Invariants: every decision (rank, compensable or not, a threshold, a sign)
//! is exact: read from an outward-rounded interval enclosure when it excludes
//! the alternative (module `filter`, counted in [`FilterStats`]), otherwise
//! made in Q(√2,√3); thresholds are exact fractions ([`Threshold`]); results
//! do not depend on the number of rayon threads (parallel loops collect in
//! order); a pattern with a one-smaller subset not compensable at any size is
//! not either (`by_subset`); "compensable" means the hover wrench
//! (m·g, 0, 0, 0) lies strictly inside the set of wrenches the working rotors
//! can produce with thrusts in their ranges [f_min_j, f_max_j] (or [0, ∞)). The ACAI is the only
//! floating-point output, and it is exactly 0.0 when the exact distance is zero.
//! Patterns number rotors from 1, as the dissertation does.
//!
//! This crate deliberately knows nothing of file formats, printing, the command
//! line or the linearized dynamics (the hover K_p it uses is the documented
//! special-hover gain until the interactor analysis provides it).

mod allocation;
mod analysis;
mod attainable;
mod filter;
mod lattice;
mod locked;
mod policy;
pub mod wrench_set;
mod yaw_free;

pub use allocation::{
    DistributorCheck, DistributorRow, allocation, check_distributor, distributor,
    hover_high_frequency_gain, masked_effectiveness, sign_pattern,
};
pub use analysis::{
    AnalysisError, FailureAnalysis, Outputs, Pattern, PatternVerdict, Survival, analyze,
    analyze_outputs, decide_pattern, default_max_failures, patterns_of_size, thrust_ranges,
};
pub use attainable::{Unreachable, hover_failure, unreachable};
pub use filter::{FilterStats, Threshold};
pub use lattice::Lattice;
pub use locked::{
    End, Fixed, LockInterval, LockedPlant, LockedVerdict, decide_locked, lock_interval,
};
pub use policy::{
    NoOpposite, Policy, PolicyCase, apply_policy, configuration, is_valid_fraction, opposite,
};
pub use wrench_set::{FacetTable, Ranges};
pub use yaw_free::{YawTorque, yaw_torque};

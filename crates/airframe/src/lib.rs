//! Airframe models: what a multirotor is (rotor geometry and spins, each
//! rotor's motor — c_m and thrust range [f_min, f_max] —, mass, inertia, drag,
//! the operating envelope its controller must cover, the designer's stated
//! expectations), read from model files (JSON) or built from a named family
//! (`quad`, `hexa`, `octo`,
//! `dodeca` and an arrangement string), and the exact effectiveness matrix C_a
//! derived from that geometry.
//!
//! Invariants: every physical number is an exact rational (decimals in a model
//! file are read exactly, never through a double); rotor positions and thrust
//! directions are exact in Q(√2,√3) (explicit positions and distributor
//! entries may be written as `verify` prints such numbers, "5√2/8"); a
//! constructed [`Airframe`] has been validated (4..=16 rotors; positive mass,
//! inertia, c_m, g and thrust limits; a thrust limit on every rotor or on none;
//! f_min ≤ 0, and negative only with an f_max), so later stages never re-check
//! it. Coincident hubs are allowed: a coaxial pair is two columns of C_a that
//! differ only in the yaw entry. [`ModelFile`] writes an airframe with explicit
//! geometry back as a model file that [`parse_model`] reads to the same
//! rotors (and, through [`EnvelopeFile`], the same operating conditions). A
//! bad model yields a [`rotorproof_json::PathError`] naming the JSON path and
//! the problem. Names the dissertation uses for arrangements resolve to the real arrangement with a visible
//! [`Alias`] note; nothing the user wrote is changed silently. Envelope
//! conditions are kept exactly as written (degrees, half-angle tangents,
//! speeds); turning them into exact operating points is the design stage's job.
//!
//! This crate deliberately knows nothing of failures, control laws, printing or
//! the command line; serde_json appears only at the model-file boundary.

mod effectiveness;
mod family;
mod model;
mod parse;
mod write;

pub use effectiveness::{WRENCH_ROWS_4, WRENCH_ROWS_6, wrench_rows};
pub use family::{FAMILIES, builtin, family_rotor_count, resolve_arrangement};
pub use model::{
    Airframe, Alias, AngleSpec, ConditionKind, CruiseSpec, DEFAULT_MAX_DENOMINATOR, DegreeRange,
    Envelope, EnvelopeExpectations, Expectations, MAX_DENOMINATOR_LIMIT, MAX_ROTORS, MIN_ROTORS,
    OperatingCondition, ProofEnvelope, Rotor, Spin, ThrustRangeError,
};
pub use parse::parse_model;
pub use write::{
    ConditionFile, Drag, EnvelopeFile, Frame, Inertia, ModelFile, PerRotor, Position, exact_q,
    exact_q23,
};

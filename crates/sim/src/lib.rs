//! Nonlinear closed-loop simulation of a multirotor (issue 7). Owns: a compiled
//! f64 evaluator of the project's symbolic under-actuated model (3.1)–(3.9)
//! (crates/dynamics, with the airframe's numbers from crates/design; nothing is
//! re-transcribed), rotor-level actuation w = C_a·u with thrust saturation
//! u_j ∈ [f_min,j, f_max,j], the failure model (3.43)–(3.51), fixed-step RK4, the
//! zero-order hold of a sampled controller, scenario files and the measurements
//! of a run (RMS and final tracking error, peak thrust, time in saturation,
//! boundedness), optional sensor noise on the state the controller sees, from a
//! seeded generator of its own ([`SplitMix64`]). Invariants: deterministic (fixed
//! steps; the only pseudo-randomness is the scenario's seeded noise); the
//! controller's sample time is a whole number of plant steps; bad scenario input
//! is a [`rotorproof_json::PathError`] naming the JSON path, never a panic. Does not know: any
//! particular controller (it drives the [`Controller`] trait and defines the [`Registry`]
//! lookup that rotorproof-controllers implements for the generated crates), files, plots,
//! printing or command-line arguments.

mod compensable;
mod eval;
pub mod failure;
mod flown;
pub mod noise;
mod plant;
pub mod reference;
mod registry;
mod rk4;
mod run;
mod scenario;
mod write;

pub use compensable::{compensable_patterns, first_noncompensable};
pub use eval::Compiled;
pub use failure::{Failure, FailureKind, FailureState, Sine};
pub use flown::{FlownVerdict, Stretch, flown_verdict};
pub use noise::{Distribution, SensorNoise, SplitMix64, mix64};
pub use plant::{INPUTS, Plant, PlantOverrides, STATES};
pub use reference::{Reference, Segment, Signal};
pub use registry::{NoneLinked, Registry};
pub use rk4::rk4_step;
pub use run::{Command, Controller, Metrics, Recording, Run, Sample, simulate, simulate_with};
pub use scenario::{Acceptance, MAX_HORIZON, MAX_NOISE_STD, OUTPUT_NAMES, Scenario};

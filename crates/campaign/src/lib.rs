//! Randomised simulation campaigns (issue 15): the sampler that turns an
//! airframe, its exact failure analysis, stated [`Ranges`] and a run seed into
//! a [`rotorproof_sim::Scenario`] (a failure pattern, failure times and types,
//! a parameter mismatch, a small reference manoeuvre, sensor noise), and the
//! [`Statistics`] of the flown runs (bounded and accepted fractions, the
//! adaptive/baseline error ratios, the worst runs), grouped by the exact verdict
//! for the plant each run flew and binned by its margin.
//!
//! Invariants: a draw is a pure function of (airframe, analysis, ranges, horizon,
//! run seed) — its only randomness is a [`SplitMix64`](rotorproof_sim::SplitMix64)
//! stream seeded by the run seed, and the run seed a fixed mix of the campaign
//! seed and the run index ([`run_seed`]); every compensable run's failed sets, in
//! the order they fail, are compensable by the analysis as stopped rotors, and every control run's
//! full set is not (the sampler's intent; the statistics use the exact verdict for the flown plant); every sampled value lies in its stated range. The statistics
//! depend on the runs in their order only.
//!
//! Deliberately does not know: files, the controllers, how runs are flown or in
//! parallel (the engine flies them), printing or plots.

mod sample;
mod stats;

pub use sample::{Draw, Patterns, Ranges, Sampler, run_seed};
pub use stats::{
    Bin, Distribution, Errors, Group, MarginBin, RunResult, Statistics, Worst, WorstReason,
    histogram_edges, margin_edges, quantile, ratio, statistics,
};

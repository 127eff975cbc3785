//! The integration tests of rotorproof-sim, one binary (one link instead of
//! one per file): each module is one topic.

mod closed_loop;
mod scenario_errors;

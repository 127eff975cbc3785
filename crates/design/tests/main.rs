//! The integration tests of rotorproof-design, one binary (one link instead of
//! one per file): each module is one topic.

mod common;
mod compensator;
mod envelope;
mod feasibility;
mod fully_actuated;
mod symbolic_attitude;
mod symbolic_under;

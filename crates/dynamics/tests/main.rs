//! The integration tests of rotorproof-dynamics, one binary (one link instead of
//! one per file): each module is one topic.

mod angle;
mod common;
mod effectiveness;
mod jacobian;
mod model;
mod trim;

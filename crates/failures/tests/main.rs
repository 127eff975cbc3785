//! The integration tests of rotorproof-failures, one binary (one link instead of
//! one per file): each module is one topic.

mod allocation_and_lattice;
mod attainable;
mod filtered;
mod locked;
mod ranges;
mod yaw_free;

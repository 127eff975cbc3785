//! The integration tests of rotorproof-arrangements, one binary: each module is one topic.

mod ch5;
mod objective;
mod symmetry;

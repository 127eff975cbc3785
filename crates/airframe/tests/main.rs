//! The integration tests of rotorproof-airframe, one binary: each module is one topic.

mod envelope;
mod motors;

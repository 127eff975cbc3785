//! The integration tests of rotorproof-px4, one binary: each module is one topic.

mod hostile;
mod read;
mod roundtrip;

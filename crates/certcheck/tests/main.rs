//! The integration tests of rotorproof-certcheck, one binary (one link instead of
//! one per file): each module is one topic.

mod hostile;
mod tamper;

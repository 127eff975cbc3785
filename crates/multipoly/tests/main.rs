//! The integration tests of rotorproof-multipoly, one binary (one link instead of
//! one per file): each module is one topic.

mod common;
mod determinant;
mod gcd;
mod mpoly;
mod ratfunc;

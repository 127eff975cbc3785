//! The integration tests of rotorproof-poly, one binary (one link instead of
//! one per file): each module is one topic.

mod common;
mod poly_algebra;
mod ratfn;
mod real_roots;
mod routh;

//! The integration tests of rotorproof-matrix, one binary (one link instead of
//! one per file): each module is one topic.

mod basics;
mod charpoly;
mod common;
mod determinant;
mod elimination;
mod generic;
mod ldu;
mod numeric;
mod rational_functions;

//! One test binary for the crate (links once); each file is a module.
mod angle;
mod bernstein;
mod certificate;
mod layering;

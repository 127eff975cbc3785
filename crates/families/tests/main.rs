//! One test binary for the crate (links once); each file is a module.
mod certificate;
mod complete;
mod families;

//! The controllers a binary links, looked up by package name. The simulator and the
//! engine know only this trait; the crate that links the generated controller crates
//! implements it, so regenerating one recompiles that crate and the binary alone.

use crate::Controller;

/// The generated controller crates compiled into a binary. `Sync`: campaigns fly runs
/// on a thread pool that shares one registry.
pub trait Registry: Sync {
    /// Package names of the linked crates, in a fixed order.
    fn linked(&self) -> &[&'static str];
    /// The Cargo.toml the linked crate `name` was compiled from (its recorded options).
    fn manifest(&self, name: &str) -> Option<&'static str>;
    /// A fresh controller of the linked crate `name`: adaptive (default gains), or its
    /// baseline (adaptation gains zero: Θ(0) frozen).
    fn controller(&self, name: &str, adaptive: bool) -> Option<Box<dyn Controller>>;
}

/// A registry that links nothing: every controller is rebuilt from its crate's metadata.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoneLinked;

impl Registry for NoneLinked {
    fn linked(&self) -> &[&'static str] {
        &[]
    }

    fn manifest(&self, _: &str) -> Option<&'static str> {
        None
    }

    fn controller(&self, _: &str, _: bool) -> Option<Box<dyn Controller>> {
        None
    }
}

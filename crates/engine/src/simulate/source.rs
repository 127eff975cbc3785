//! Where a flown controller comes from. STAND-IN (issue 15, campaign helper):
//! only linked package names, through the registry; the real module (another
//! helper's) replaces this file at merge with the same interface.

use super::registry;
use crate::EngineError;
use std::path::Path;

/// A resolved controller: builds fresh adaptive or baseline instances on any thread.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ControllerSource {
    package: String,
}

impl ControllerSource {
    /// `spec` is a linked package name; `model` and `force_reference` are not
    /// used by this stand-in (a reference law is refused).
    pub fn resolve(
        spec: &str,
        model: &Path,
        force_reference: bool,
    ) -> Result<ControllerSource, EngineError> {
        let _ = model;
        if force_reference {
            return Err(EngineError::Input(
                "--controller: the reference law is not available in this build".into(),
            ));
        }
        if !registry::LINKED.contains(&spec) {
            return Err(EngineError::Input(format!(
                "--controller: controller crate {} is not linked into this build (linked: {})",
                rotorproof_field::quote(spec),
                registry::LINKED.join(", ")
            )));
        }
        Ok(ControllerSource {
            package: spec.to_string(),
        })
    }

    /// The package name a scenario file names.
    pub fn package(&self) -> &str {
        &self.package
    }

    /// A fresh controller: adaptive, or its frozen baseline.
    pub fn build(
        &self,
        adaptive: bool,
    ) -> Result<Box<dyn rotorproof_sim::Controller>, EngineError> {
        registry::controller(&self.package, adaptive).ok_or_else(|| {
            EngineError::Input(format!("controller crate {} is not linked", self.package))
        })
    }

    /// What was flown, for reports.
    pub fn flown(&self) -> String {
        format!("{} (linked crate)", self.package)
    }
}

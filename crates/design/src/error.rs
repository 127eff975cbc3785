//! The one error type: which condition of the envelope (as a JSON path of
//! the model file) could not be analysed, and why.

use std::fmt;

/// A condition that cannot be analysed, at a path such as
/// `envelope.conditions[3].speed`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DesignError {
    pub path: String,
    pub problem: String,
}

impl DesignError {
    pub fn new(path: impl Into<String>, problem: impl Into<String>) -> DesignError {
        DesignError {
            path: path.into(),
            problem: problem.into(),
        }
    }
}

impl fmt::Display for DesignError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.path.is_empty() {
            write!(f, "{}", self.problem)
        } else {
            write!(f, "{}: {}", self.path, self.problem)
        }
    }
}

impl std::error::Error for DesignError {}

/// The JSON path of condition `i` of the envelope.
pub(crate) fn condition_path(i: usize) -> String {
    format!("envelope.conditions[{i}]")
}

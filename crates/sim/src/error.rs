//! The one error type: a JSON path (empty when the problem is not in a file) and the problem.

use std::fmt;

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SimError {
    pub path: String,
    pub problem: String,
}

impl SimError {
    pub fn new(path: impl Into<String>, problem: impl Into<String>) -> SimError {
        SimError {
            path: path.into(),
            problem: problem.into(),
        }
    }
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.path.is_empty() {
            write!(f, "{}", self.problem)
        } else {
            write!(f, "{}: {}", self.path, self.problem)
        }
    }
}

impl std::error::Error for SimError {}

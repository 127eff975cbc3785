//! [`PathError`]: the one error type of rotorproof's input (models, scenarios,
//! certificates, the envelope analysis): where in the document, and what.

/// A problem at a JSON path such as `frame.regular.arm_length` or
/// `failures[1].k`; the path is empty when the problem is not at one place
/// (the whole document, a command-line value). Shown as `path: problem`.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{path}{}{problem}", separator(.path))]
pub struct PathError {
    pub path: String,
    pub problem: String,
}

impl PathError {
    pub fn new(path: impl Into<String>, problem: impl Into<String>) -> PathError {
        PathError {
            path: path.into(),
            problem: problem.into(),
        }
    }
}

fn separator(path: &str) -> &'static str {
    if path.is_empty() { "" } else { ": " }
}

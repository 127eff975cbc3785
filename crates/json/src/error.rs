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

    /// The same problem one level further out: `families[3]` + `minors[0]: …`
    /// gives `families[3].minors[0]: …` (an index joins without a dot).
    pub fn within(self, outer: &str) -> PathError {
        let path = match (outer.is_empty(), self.path.is_empty()) {
            (true, _) => self.path,
            (false, true) => outer.to_string(),
            (false, false) if self.path.starts_with('[') => format!("{outer}{}", self.path),
            (false, false) => format!("{outer}.{}", self.path),
        };
        PathError { path, ..self }
    }
}

fn separator(path: &str) -> &'static str {
    if path.is_empty() { "" } else { ": " }
}

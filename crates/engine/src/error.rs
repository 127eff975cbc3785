//! The one error type of the engine.

/// What stops a request before it has a verdict: bad input (a model,
/// scenario or certificate that does not parse, a request value out of
/// range, an unlinked controller, …) or a file that cannot be read or
/// written. Always one line, naming the file and the field; the binary
/// prints it on stderr and exits 2.
#[derive(Debug, thiserror::Error)]
pub enum EngineError {
    /// A file cannot be read or written (`what` is "cannot read: " or "").
    #[error("{path}: {what}{source}")]
    Io {
        path: String,
        what: &'static str,
        #[source]
        source: std::io::Error,
    },
    /// Bad input, with the file and JSON path it concerns in the text
    /// (the model, design and simulator errors, by their Display).
    #[error("{0}")]
    Input(String),
}

impl EngineError {
    /// A bad-input error from anything displayable.
    pub fn input(e: impl std::fmt::Display) -> EngineError {
        EngineError::Input(e.to_string())
    }

    /// `path: cannot read: …`.
    pub(crate) fn read(path: &std::path::Path, source: std::io::Error) -> EngineError {
        EngineError::Io {
            path: path.display().to_string(),
            what: "cannot read: ",
            source,
        }
    }

    /// `path: …` (no verb; the io error says what failed).
    pub(crate) fn io(path: &std::path::Path, source: std::io::Error) -> EngineError {
        EngineError::Io {
            path: path.display().to_string(),
            what: "",
            source,
        }
    }
}

impl From<String> for EngineError {
    fn from(s: String) -> EngineError {
        EngineError::Input(s)
    }
}

impl From<&str> for EngineError {
    fn from(s: &str) -> EngineError {
        EngineError::Input(s.to_string())
    }
}

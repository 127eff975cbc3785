//! The exit code of a run and how an engine error becomes one: one line on stderr naming
//! the flag the user typed, exit 2.

use rotorproof_engine::{EngineError, Outcome};

/// Exit codes: 0 verified, 1 a stated expectation or proof failed, 2 bad input.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Exit {
    Ok = 0,
    Failed = 1,
    BadInput = 2,
}

impl From<Outcome> for Exit {
    fn from(o: Outcome) -> Exit {
        match o {
            Outcome::Ok => Exit::Ok,
            Outcome::Failed => Exit::Failed,
            Outcome::BadInput => Exit::BadInput,
        }
    }
}

/// Request fields an engine error may start with, and the flag that sets each.
/// An engine message names request fields where its `; `-separated clauses open
/// (`sample_time: …`); the user typed their flags (`--sample-time: …`), as the command's
/// clap definition spells them.
pub(crate) fn in_flags(message: &str) -> String {
    message
        .split("; ")
        .map(clause_in_flags)
        .collect::<Vec<_>>()
        .join("; ")
}

fn clause_in_flags(message: &str) -> String {
    let end = message.find([':', ' ']).unwrap_or(message.len());
    let (field, rest) = message.split_at(end);
    let is_field = !field.is_empty()
        && field
            .bytes()
            .all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'_');
    match is_field.then(|| crate::cli::flag_of(field)).flatten() {
        Some(flag) => format!("{flag}{rest}"),
        None => message.to_string(),
    }
}

/// An engine error: one line on stderr, exit 2.
pub(crate) fn bad(e: &EngineError) -> Exit {
    eprintln!("error: {}", in_flags(&e.to_string()));
    Exit::BadInput
}

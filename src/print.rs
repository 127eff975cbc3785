//! Writing to stdout and stderr: a closed pipe ends the output quietly, never in a panic.

use crate::text;

/// Writes to stdout; a closed pipe (`| head`) is not an error worth a panic.
pub(crate) fn print_out(text: &str) {
    use std::io::Write;
    let _ = std::io::stdout().lock().write_all(text.as_bytes());
}

/// Writes to stderr; a closed pipe is not an error either.
pub(crate) fn print_err(text: &str) {
    use std::io::Write;
    let _ = std::io::stderr().lock().write_all(text.as_bytes());
}

/// Notes for stderr, one `note: …` each, wrapped at 100 columns.
pub(crate) fn notes_text(notes: &[String]) -> String {
    let text: String = notes.iter().map(|n| format!("note: {n}\n")).collect();
    text::fit(&text)
}

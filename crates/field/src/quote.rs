//! Quoting user input in error messages: at most [`QUOTE_CHARS`] characters,
//! control characters escaped, so an error about a 10 MB value is still one
//! short line.

/// The most characters of user text an error message quotes.
pub const QUOTE_CHARS: usize = 80;
/// The most characters of one user-written key in a JSON path (real keys are
/// at most about 20 characters).
pub const KEY_CHARS: usize = 32;

/// `s` in at most [`QUOTE_CHARS`] characters: whole when it fits, else its
/// start, "…" and its full length ("1234… (10000000 bytes)"); control
/// characters escaped so that the message stays one line.
pub fn shorten(s: &str) -> String {
    cut(s, QUOTE_CHARS)
}

/// A key for a JSON path: `s` in at most [`KEY_CHARS`] characters, as [`shorten`].
pub fn shorten_key(s: &str) -> String {
    cut(s, KEY_CHARS)
}

fn cut(s: &str, max: usize) -> String {
    // Escape lazily: only the first max + 1 characters are ever looked at.
    let escaped: Vec<char> = s
        .chars()
        .flat_map(|c| {
            if c.is_control() {
                c.escape_default().collect()
            } else {
                vec![c]
            }
        })
        .take(max + 1)
        .collect();
    if escaped.len() <= max {
        return escaped.into_iter().collect();
    }
    let tail = format!("… ({} bytes)", s.len());
    let head: String = escaped[..max.saturating_sub(tail.chars().count())]
        .iter()
        .collect();
    head + &tail
}

/// `'s'` shortened as by [`shorten`]; every error that quotes user input uses this.
pub fn quote(s: &str) -> String {
    format!("'{}'", shorten(s))
}

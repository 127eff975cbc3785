//! Quoting user input in error messages: at most [`QUOTE_CHARS`] characters,
//! control characters escaped, so an error about a 10 MB value is still one
//! short line.

/// The most characters of user text an error message quotes.
pub const QUOTE_CHARS: usize = 80;

/// `s` in at most [`QUOTE_CHARS`] characters: whole when it fits, else its
/// start, "…" and its full length ("1234… (10000000 bytes)"); control
/// characters escaped so that the message stays one line.
pub fn shorten(s: &str) -> String {
    // Escape lazily: only the first QUOTE_CHARS + 1 characters are ever looked at.
    let escaped: Vec<char> = s
        .chars()
        .flat_map(|c| if c.is_control() { c.escape_default().collect() } else { vec![c] })
        .take(QUOTE_CHARS + 1)
        .collect();
    if escaped.len() <= QUOTE_CHARS {
        return escaped.into_iter().collect();
    }
    let tail = format!("… ({} bytes)", s.len());
    let head: String = escaped[..QUOTE_CHARS - tail.chars().count()].iter().collect();
    head + &tail
}

/// `'s'` shortened as by [`shorten`]; every error that quotes user input uses this.
pub fn quote(s: &str) -> String {
    format!("'{}'", shorten(s))
}

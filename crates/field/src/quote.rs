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

/// Two texts that differ, each quoted around their first difference: whole when both
/// are short, else a window that opens a few characters before the first character
/// where they differ, so that two long values with a common start still read apart.
pub fn quote_difference(a: &str, b: &str) -> (String, String) {
    const WIDTH: usize = QUOTE_CHARS / 2;
    let (ca, cb): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    if ca.len() <= WIDTH && cb.len() <= WIDTH {
        return (quote(a), quote(b));
    }
    let first = ca
        .iter()
        .zip(&cb)
        .position(|(x, y)| x != y)
        .unwrap_or(ca.len().min(cb.len()));
    let start = first.saturating_sub(8);
    let window = |c: &[char]| {
        let (from, to) = (start.min(c.len()), (start + WIDTH).min(c.len()));
        let body: String = c[from..to].iter().collect();
        let open = if from > 0 { "…" } else { "" };
        let close = if to < c.len() { "…" } else { "" };
        format!("'{open}{}{close}'", cut(&body, QUOTE_CHARS))
    };
    (window(&ca), window(&cb))
}

/// `'s'` shortened as by [`shorten`]; every error that quotes user input uses this.
pub fn quote(s: &str) -> String {
    format!("'{}'", shorten(s))
}

#[cfg(test)]
mod difference_tests {
    use super::quote_difference;

    #[test]
    fn long_texts_with_a_common_start_are_quoted_where_they_differ() {
        let common = "x".repeat(200);
        let (a, b) = quote_difference(&format!("{common}+1"), &format!("{common}-1"));
        assert_ne!(a, b);
        assert!(a.contains("+1") && b.contains("-1"), "{a} {b}");
        assert!(a.starts_with("'…") && a.chars().count() < 60, "{a}");
        assert_eq!(quote_difference("ab", "ac"), ("'ab'".into(), "'ac'".into()));
    }
}

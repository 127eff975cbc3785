//! Where a key is written: the line of an object key reached by a path of keys, for
//! diagnostics that point into a file (CI annotations). The text is one the strict
//! reader accepted; anything else simply has no position.

/// The 1-based line on which the key `path.last()` of the object at `path[..n-1]` is
/// written (keys only, no array indices); `None` when the path is absent or the text is
/// not JSON.
pub fn key_line(text: &str, path: &[&str]) -> Option<usize> {
    let mut s = Scanner {
        b: text.as_bytes(),
        i: 0,
    };
    let at = s.find(path)?;
    Some(1 + s.b[..at].iter().filter(|&&c| c == b'\n').count())
}

struct Scanner<'a> {
    b: &'a [u8],
    i: usize,
}

impl Scanner<'_> {
    fn ws(&mut self) {
        while matches!(self.b.get(self.i), Some(b' ' | b'\t' | b'\n' | b'\r')) {
            self.i += 1;
        }
    }

    /// At a value: the offset of the key `path[0]` of this object (descending for the
    /// rest of the path).
    fn find(&mut self, path: &[&str]) -> Option<usize> {
        let (first, rest) = path.split_first()?;
        self.ws();
        if self.b.get(self.i) != Some(&b'{') {
            return None;
        }
        self.i += 1;
        loop {
            self.ws();
            match self.b.get(self.i)? {
                b'}' => return None,
                b',' => {
                    self.i += 1;
                    continue;
                }
                b'"' => {}
                _ => return None,
            }
            let at = self.i;
            let key = self.string()?;
            self.ws();
            if self.b.get(self.i) != Some(&b':') {
                return None;
            }
            self.i += 1;
            if key == *first {
                return if rest.is_empty() {
                    Some(at)
                } else {
                    self.find(rest)
                };
            }
            self.skip_value()?;
        }
    }

    /// A string at its opening quote, its escapes decoded (enough for key comparison).
    fn string(&mut self) -> Option<String> {
        self.i += 1;
        let start = self.i;
        let mut escaped = false;
        while let Some(&c) = self.b.get(self.i) {
            self.i += 1;
            match c {
                b'\\' => {
                    escaped = true;
                    self.i += 1;
                }
                b'"' => {
                    let raw = std::str::from_utf8(&self.b[start..self.i - 1]).ok()?;
                    return Some(if escaped {
                        serde_json::from_str(&format!("\"{raw}\"")).ok()?
                    } else {
                        raw.to_string()
                    });
                }
                _ => {}
            }
        }
        None
    }

    /// Skips one value (strings respected, brackets balanced).
    fn skip_value(&mut self) -> Option<()> {
        self.ws();
        let mut depth = 0usize;
        loop {
            match *self.b.get(self.i)? {
                b'"' => {
                    self.string()?;
                }
                b'{' | b'[' => {
                    depth += 1;
                    self.i += 1;
                }
                b'}' | b']' if depth == 0 => return Some(()),
                b'}' | b']' => {
                    depth -= 1;
                    self.i += 1;
                }
                b',' if depth == 0 => return Some(()),
                _ => self.i += 1,
            }
            if depth == 0 && matches!(self.b.get(self.i), Some(b',' | b'}' | b']')) {
                return Some(());
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::key_line;

    #[test]
    fn a_nested_key_is_found_on_its_own_line_past_decoys() {
        let text = "{\n  \"a\": {\"expect\": 1},\n  \"s\": \"}\\\"expect\",\n  \"envelope\": {\n    \
                    \"conditions\": [{\"expect\": {}}],\n    \"expect\": {\n      \
                    \"kp_minor_signs\": \"+---\"\n    }\n  }\n}\n";
        assert!(crate::parse(text, &crate::Limits::INPUT).is_ok());
        assert_eq!(
            key_line(text, &["envelope", "expect", "kp_minor_signs"]),
            Some(7)
        );
        assert_eq!(key_line(text, &["envelope", "expect"]), Some(6));
        assert_eq!(key_line(text, &["envelope"]), Some(4));
        assert_eq!(key_line(text, &["envelope", "missing"]), None);
        assert_eq!(key_line(text, &["s", "x"]), None);
        assert_eq!(key_line("not json", &["a"]), None);
    }

    #[test]
    fn an_escaped_key_matches_its_decoded_text() {
        assert_eq!(key_line("{\"x\":1,\n\"k\\u0065y\":2}", &["key"]), Some(2));
    }
}

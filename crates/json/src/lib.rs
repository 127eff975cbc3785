//! The one strict JSON reader behind every rotorproof input file (models,
//! scenarios, certificates, the audit claims), the one error type of every
//! input ([`PathError`]: a JSON path and the problem), and the one typed
//! walker ([`Node`], [`Obj`]) that the model and scenario readers are written
//! with.
//!
//! The reader builds a `serde_json::Value` (the workspace's
//! `arbitrary_precision` keeps every number's text exactly as written) but,
//! unlike `serde_json::from_str`, it rejects duplicate keys (which serde_json
//! resolves last-wins, silently), bounds the total input size and the nesting
//! depth before they cost memory or stack, and reports every problem as one
//! line naming the JSON path (`frame.regular.arm_length`, `failures[1]`).
//! Quoted input in errors is shortened by [`rotorproof_field::quote`].
//!
//! The walker reads a value as the type a format wants: exact numbers (JSON
//! numbers or numeric strings, and the printed forms of Q(√2, √3)) within
//! [`rotorproof_field::NumberLimits::INPUT`], strings, arrays, objects whose
//! unread keys are "unknown field" errors. It knows no file format: which
//! keys exist and what they mean is the model's and the scenario's business.

use rotorproof_field::{quote, shorten, shorten_key};
use serde_json::{Map, Number, Value};
use std::str::FromStr;

mod error;
mod position;
mod walk;

pub use error::PathError;
pub use position::key_line;
pub use walk::{Node, Obj, join, kind};

/// How much one input file may ask of the reader.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Total size of the text, bytes.
    pub max_bytes: usize,
    /// Containers (objects/arrays) nested inside each other.
    pub max_depth: usize,
}

impl Limits {
    /// Model files, scenarios and the claims file: real ones are a few kB.
    pub const INPUT: Limits = Limits {
        max_bytes: 4 << 20,
        max_depth: 32,
    };
    /// Certificates: the octocopter ones are about 1 MB; 16 rotors more.
    pub const CERTIFICATE: Limits = Limits {
        max_bytes: 256 << 20,
        max_depth: 64,
    };
}

/// Parses `text` strictly; see the crate documentation.
pub fn parse(text: &str, limits: &Limits) -> Result<Value, PathError> {
    if text.len() > limits.max_bytes {
        let problem = format!(
            "the input is {} bytes; the limit is {} bytes",
            text.len(),
            limits.max_bytes
        );
        return Err(PathError::new("", problem));
    }
    let mut p = Parser {
        s: text.as_bytes(),
        text,
        i: 0,
        limits: *limits,
        path: Vec::new(),
    };
    let v = p.value()?;
    p.ws();
    if p.i < p.s.len() {
        return Err(p.fail("unexpected text after the JSON value"));
    }
    Ok(v)
}

enum Seg {
    Key(String),
    Index(usize),
}

struct Parser<'a> {
    s: &'a [u8],
    text: &'a str,
    i: usize,
    limits: Limits,
    path: Vec<Seg>,
}

impl Parser<'_> {
    /// The current path, `a.b[2].c`, shortened like any quoted input.
    fn path(&self) -> String {
        let mut out = String::new();
        for seg in &self.path {
            match seg {
                Seg::Key(k) if out.is_empty() => out.push_str(&shorten_key(k)),
                Seg::Key(k) => {
                    out.push('.');
                    out.push_str(&shorten_key(k));
                }
                Seg::Index(i) => out.push_str(&format!("[{i}]")),
            }
        }
        if out.chars().count() > 120 {
            shorten(&out)
        } else {
            out
        }
    }

    fn last_key(&self) -> &str {
        match self.path.last() {
            Some(Seg::Key(k)) => k,
            _ => "",
        }
    }

    fn fail(&self, problem: &str) -> PathError {
        let line = 1 + self.s[..self.i.min(self.s.len())]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        let col = self.i
            - self.s[..self.i.min(self.s.len())]
                .iter()
                .rposition(|&b| b == b'\n')
                .map_or(0, |p| p + 1)
            + 1;
        PathError {
            path: self.path(),
            problem: format!("not valid JSON: {problem} at line {line} column {col}"),
        }
    }

    fn ws(&mut self) {
        while let Some(b' ' | b'\t' | b'\n' | b'\r') = self.s.get(self.i) {
            self.i += 1;
        }
    }

    fn peek(&self) -> Option<u8> {
        self.s.get(self.i).copied()
    }

    fn eat(&mut self, b: u8) -> bool {
        self.ws();
        let hit = self.peek() == Some(b);
        if hit {
            self.i += 1;
        }
        hit
    }

    fn value(&mut self) -> Result<Value, PathError> {
        self.ws();
        match self.peek() {
            None => Err(self.fail("unexpected end of input")),
            Some(b'{') => self.nested(Parser::object),
            Some(b'[') => self.nested(Parser::array),
            Some(b'"') => self.string().map(Value::String),
            Some(b'-' | b'0'..=b'9') => self.number(),
            Some(_) => self.literal(),
        }
    }

    /// A container, one level deeper.
    fn nested(&mut self, f: fn(&mut Self) -> Result<Value, PathError>) -> Result<Value, PathError> {
        if self.path.len() >= self.limits.max_depth {
            return Err(PathError {
                path: self.path(),
                problem: format!("nested deeper than {} levels", self.limits.max_depth),
            });
        }
        self.i += 1;
        f(self)
    }

    fn object(&mut self) -> Result<Value, PathError> {
        let mut map = Map::new();
        if self.eat(b'}') {
            return Ok(Value::Object(map));
        }
        loop {
            self.ws();
            if self.peek() != Some(b'"') {
                return Err(self.fail("expected a key (a string)"));
            }
            let key = self.string()?;
            self.path.push(Seg::Key(key));
            if map.contains_key(self.last_key()) {
                let problem = format!(
                    "duplicate key {} (each key may appear once per object)",
                    quote(self.last_key())
                );
                return Err(PathError {
                    path: self.path(),
                    problem,
                });
            }
            if !self.eat(b':') {
                return Err(self.fail("expected ':'"));
            }
            let v = self.value()?;
            let Some(Seg::Key(key)) = self.path.pop() else {
                unreachable!("pushed a key")
            };
            map.insert(key, v);
            if self.eat(b'}') {
                return Ok(Value::Object(map));
            }
            if !self.eat(b',') {
                return Err(self.fail("expected ',' or '}'"));
            }
        }
    }

    fn array(&mut self) -> Result<Value, PathError> {
        let mut items = Vec::new();
        if self.eat(b']') {
            return Ok(Value::Array(items));
        }
        loop {
            self.path.push(Seg::Index(items.len()));
            items.push(self.value()?);
            self.path.pop();
            if self.eat(b']') {
                return Ok(Value::Array(items));
            }
            if !self.eat(b',') {
                return Err(self.fail("expected ',' or ']'"));
            }
        }
    }

    fn literal(&mut self) -> Result<Value, PathError> {
        for (word, v) in [
            ("true", Value::Bool(true)),
            ("false", Value::Bool(false)),
            ("null", Value::Null),
        ] {
            if self.s[self.i..].starts_with(word.as_bytes()) {
                self.i += word.len();
                return Ok(v);
            }
        }
        Err(self.fail("expected a value"))
    }

    /// A JSON number; its text is kept as written.
    fn number(&mut self) -> Result<Value, PathError> {
        let start = self.i;
        self.skip(b"-");
        let int_start = self.i;
        if self.digits() == 0 || (self.s[int_start] == b'0' && self.i - int_start > 1) {
            return Err(self.fail("malformed number"));
        }
        if self.skip(b".") && self.digits() == 0 {
            return Err(self.fail("malformed number"));
        }
        if self.skip(b"eE") {
            self.skip(b"+-");
            if self.digits() == 0 {
                return Err(self.fail("malformed number"));
            }
        }
        let text = &self.text[start..self.i];
        Number::from_str(text)
            .map(Value::Number)
            .map_err(|_| self.fail(&format!("malformed number {}", quote(text))))
    }

    fn skip(&mut self, any_of: &[u8]) -> bool {
        let hit = self.peek().is_some_and(|b| any_of.contains(&b));
        if hit {
            self.i += 1;
        }
        hit
    }

    fn digits(&mut self) -> usize {
        let start = self.i;
        while self.peek().is_some_and(|b| b.is_ascii_digit()) {
            self.i += 1;
        }
        self.i - start
    }

    /// A string starting at the opening quote; escapes decoded.
    fn string(&mut self) -> Result<String, PathError> {
        self.i += 1;
        let mut out = String::new();
        loop {
            let run = self.i;
            while self
                .peek()
                .is_some_and(|b| b != b'"' && b != b'\\' && b >= 0x20)
            {
                self.i += 1;
            }
            // Only ASCII bytes stop the run, so it ends on a character boundary.
            out.push_str(&self.text[run..self.i]);
            match self.peek() {
                None => return Err(self.fail("unterminated string")),
                Some(b'"') => {
                    self.i += 1;
                    return Ok(out);
                }
                Some(b'\\') => {
                    self.i += 1;
                    out.push(self.escape()?);
                }
                Some(_) => return Err(self.fail("control character in a string")),
            }
        }
    }

    fn escape(&mut self) -> Result<char, PathError> {
        let Some(b) = self.peek() else {
            return Err(self.fail("unterminated string"));
        };
        self.i += 1;
        Ok(match b {
            b'"' => '"',
            b'\\' => '\\',
            b'/' => '/',
            b'b' => '\u{8}',
            b'f' => '\u{c}',
            b'n' => '\n',
            b'r' => '\r',
            b't' => '\t',
            b'u' => return self.unicode(),
            _ => return Err(self.fail("unknown escape")),
        })
    }

    /// `\uXXXX`, a surrogate pair when the first is a high surrogate.
    fn unicode(&mut self) -> Result<char, PathError> {
        let hi = self.hex4()?;
        let code = if (0xD800..0xDC00).contains(&hi) {
            if !(self.skip(b"\\") && self.skip(b"u")) {
                return Err(self.fail("lone surrogate in \\u escape"));
            }
            let lo = self.hex4()?;
            if !(0xDC00..0xE000).contains(&lo) {
                return Err(self.fail("lone surrogate in \\u escape"));
            }
            0x10000 + ((hi - 0xD800) << 10) + (lo - 0xDC00)
        } else {
            hi
        };
        char::from_u32(code).ok_or_else(|| self.fail("lone surrogate in \\u escape"))
    }

    fn hex4(&mut self) -> Result<u32, PathError> {
        let digits = self
            .s
            .get(self.i..self.i + 4)
            .and_then(|h| std::str::from_utf8(h).ok());
        let v = digits.and_then(|h| {
            u32::from_str_radix(h, 16)
                .ok()
                .filter(|_| h.bytes().all(|b| b.is_ascii_hexdigit()))
        });
        let v = v.ok_or_else(|| self.fail("bad \\u escape"))?;
        self.i += 4;
        Ok(v)
    }
}

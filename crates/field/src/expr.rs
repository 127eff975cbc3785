//! Exact expressions in Q(√2, √3): "(8 + sqrt3)/44", "-3*√3/26 - 1/13",
//! "0.2*sqrt6", and every form [`Q23`]'s `Display` prints ("5√3/6",
//! "3/16 + √2/32", "-√6"), so a printed value reads back to itself.
//!
//! Grammar: sum := term (('+'|'-') term)*; term := unary (('*'|'/') unary)*;
//! unary := '-'* atom; atom := number radical? | radical | '(' sum ')';
//! radical := sqrt2 | sqrt3 | sqrt6 | √2 | √3 | √6 (a number directly
//! followed by a radical multiplies it: "5√3" is 5·√3).
//! Numbers are exact decimals; every operation is exact. The text is bounded
//! ([`Q23::parse_within`]): its length, each number (as [`Q::parse_within`])
//! and the nesting of parentheses, so no accepted text is costly to read.

use crate::{Field, NumberLimits, ParseRationalError, Q, Q23};

/// Parentheses nested deeper than this are refused (recursion is bounded).
const MAX_NESTING: usize = 16;

struct Parser<'a> {
    s: &'a str,
    pos: usize,
    depth: usize,
    limits: &'a NumberLimits,
}

impl Parser<'_> {
    fn err(&self, why: &str) -> ParseRationalError {
        ParseRationalError(format!(
            "{} is not an exact number: {why} at position {}",
            crate::quote(self.s),
            self.pos
        ))
    }

    fn skip_ws(&mut self) {
        while self.s[self.pos..].starts_with(char::is_whitespace) {
            self.pos += self.s[self.pos..].chars().next().map_or(1, char::len_utf8);
        }
    }

    fn eat(&mut self, tok: &str) -> bool {
        self.skip_ws();
        if self.s[self.pos..].starts_with(tok) {
            self.pos += tok.len();
            true
        } else {
            false
        }
    }

    fn sum(&mut self) -> Result<Q23, ParseRationalError> {
        let mut acc = self.term()?;
        loop {
            if self.eat("+") {
                acc = acc + self.term()?;
            } else if self.eat("-") {
                acc = acc - self.term()?;
            } else {
                return Ok(acc);
            }
        }
    }

    fn term(&mut self) -> Result<Q23, ParseRationalError> {
        let mut acc = self.unary()?;
        loop {
            if self.eat("*") {
                acc = acc * self.unary()?;
            } else if self.eat("/") {
                let d = self.unary()?;
                acc = acc
                    .checked_div(&d)
                    .ok_or_else(|| self.err("division by zero"))?;
            } else {
                return Ok(acc);
            }
        }
    }

    fn unary(&mut self) -> Result<Q23, ParseRationalError> {
        let mut negate = false;
        while self.eat("-") {
            negate = !negate;
        }
        let v = self.atom()?;
        Ok(if negate { -v } else { v })
    }

    /// √2, √3 or √6 (also spelt sqrt2, …) right here, without white space.
    fn radical(&mut self) -> Option<Q23> {
        for (names, value) in [
            (["sqrt2", "√2"], Q23::sqrt2()),
            (["sqrt3", "√3"], Q23::sqrt3()),
            (["sqrt6", "√6"], Q23::sqrt6()),
        ] {
            if let Some(n) = names.iter().find(|n| self.s[self.pos..].starts_with(**n)) {
                self.pos += n.len();
                return Some(value);
            }
        }
        None
    }

    fn atom(&mut self) -> Result<Q23, ParseRationalError> {
        if self.eat("(") {
            if self.depth == MAX_NESTING {
                return Err(self.err(&format!("parentheses nested deeper than {MAX_NESTING}")));
            }
            self.depth += 1;
            let v = self.sum()?;
            self.depth -= 1;
            return if self.eat(")") {
                Ok(v)
            } else {
                Err(self.err("missing ')'"))
            };
        }
        self.skip_ws();
        if let Some(r) = self.radical() {
            return Ok(r);
        }
        let rest = &self.s[self.pos..];
        let len = rest
            .find(|c: char| !(c.is_ascii_digit() || c == '.'))
            .unwrap_or(rest.len());
        if len == 0 {
            return Err(self.err("expected a number, √2, √3, √6 or '('"));
        }
        let q = Q23::from(Q::parse_within(&rest[..len], self.limits)?);
        self.pos += len;
        // "5√3": a coefficient written against its radical, as Display prints it.
        Ok(match self.radical() {
            Some(r) => q * r,
            None => q,
        })
    }
}

impl Q23 {
    /// Parses an exact expression such as "(8 + sqrt3)/44", "-3*√3/26" or
    /// "5√3/6", within the generous [`NumberLimits::DEFAULT`].
    pub fn parse(s: &str) -> Result<Q23, ParseRationalError> {
        Q23::parse_within(s, &NumberLimits::DEFAULT)
    }

    /// [`Q23::parse`] with the text bounded: at most four numbers' worth of
    /// characters (4 × `max_len`, one per coordinate of a printed value),
    /// every number within `limits`, parentheses nested at most 16 deep.
    pub fn parse_within(s: &str, limits: &NumberLimits) -> Result<Q23, ParseRationalError> {
        let max_len = 4 * limits.max_len;
        if s.len() > max_len {
            return Err(ParseRationalError(format!(
                "{} is not an exact number: longer than {max_len} characters",
                crate::quote(s)
            )));
        }
        let mut p = Parser {
            s,
            pos: 0,
            depth: 0,
            limits,
        };
        let v = p.sum()?;
        p.skip_ws();
        if p.pos == s.len() {
            Ok(v)
        } else {
            Err(p.err("unexpected text"))
        }
    }
}

//! Exact expressions in Q(√2, √3): "(8 + sqrt3)/44", "-3*√3/26 - 1/13", "0.2*sqrt6".
//!
//! Grammar: sum := term (('+'|'-') term)*; term := unary (('*'|'/') unary)*;
//! unary := '-' unary | atom; atom := number | sqrt2 | sqrt3 | sqrt6 | √2 | √3 | √6 | '(' sum ')'.
//! Numbers are exact decimals; every operation is exact.

use crate::{Field, ParseRationalError, Q, Q23};

struct Parser<'a> {
    s: &'a str,
    pos: usize,
}

impl Parser<'_> {
    fn err(&self, why: &str) -> ParseRationalError {
        ParseRationalError(format!(
            "'{}' is not an exact expression: {why} at position {}",
            self.s, self.pos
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
        if self.eat("-") {
            return Ok(-self.unary()?);
        }
        self.atom()
    }

    fn atom(&mut self) -> Result<Q23, ParseRationalError> {
        if self.eat("(") {
            let v = self.sum()?;
            return if self.eat(")") {
                Ok(v)
            } else {
                Err(self.err("missing ')'"))
            };
        }
        for (names, value) in [
            (["sqrt2", "√2"], Q23::sqrt2()),
            (["sqrt3", "√3"], Q23::sqrt3()),
            (["sqrt6", "√6"], Q23::sqrt6()),
        ] {
            if names.iter().any(|n| self.eat(n)) {
                return Ok(value);
            }
        }
        self.skip_ws();
        let rest = &self.s[self.pos..];
        let len = rest
            .find(|c: char| !(c.is_ascii_digit() || c == '.'))
            .unwrap_or(rest.len());
        if len == 0 {
            return Err(self.err("expected a number, sqrt2, sqrt3, sqrt6 or '('"));
        }
        let q = Q::parse(&rest[..len])?;
        self.pos += len;
        Ok(Q23::from(q))
    }
}

impl Q23 {
    /// Parses an exact expression such as "(8 + sqrt3)/44" or "-3*√3/26".
    pub fn parse(s: &str) -> Result<Q23, ParseRationalError> {
        let mut p = Parser { s, pos: 0 };
        let v = p.sum()?;
        p.skip_ws();
        if p.pos == s.len() {
            Ok(v)
        } else {
            Err(p.err("unexpected text"))
        }
    }
}

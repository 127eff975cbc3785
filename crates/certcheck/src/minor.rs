//! Reads a stated minor ("(980*t_psi^2 - 980)/(t_psi^2 + 1)", the multipoly
//! crate's printed form) back into a numerator and a denominator, so that a
//! minor is compared with the proof's polynomials, or with a model's minor,
//! by exact equality of rational functions: N·d = n·D (no gcd, no printing).
//!
//! Grammar: minor := side ("/" side)?; side := "(" poly ")" | poly;
//! poly := "-"? term ((" + " | " - ") term)*; term := q | q "*" mono | mono;
//! mono := var ("^" int)? ("*" var ("^" int)?)*. A "/" after digits that is
//! followed by a digit belongs to the rational.

use crate::strict::Check;
use crate::strict::Limits;
use rotorproof_field::Q;
use rotorproof_multipoly::{MPoly, Monomial, RatFunc, Var};

/// Characters of one stated minor.
pub const MINOR_CHARS: usize = 1 << 20;

struct Parser<'a> {
    s: &'a [u8],
    at: usize,
}

impl Parser<'_> {
    fn peek(&self) -> Option<u8> {
        self.s.get(self.at).copied()
    }

    fn eat(&mut self, lit: &str) -> bool {
        let ok = self.s[self.at..].starts_with(lit.as_bytes());
        if ok {
            self.at += lit.len();
        }
        ok
    }

    fn fail<T>(&self, what: &str) -> Check<T> {
        Err(format!("not a minor: {what} at character {}", self.at))
    }

    fn digits(&mut self) -> Option<&str> {
        let start = self.at;
        while self.peek().is_some_and(|b| b.is_ascii_digit()) {
            self.at += 1;
        }
        (self.at > start).then(|| std::str::from_utf8(&self.s[start..self.at]).unwrap_or("0"))
    }

    fn rational(&mut self) -> Check<Option<Q>> {
        let Some(n) = self.digits().map(str::to_string) else {
            return Ok(None);
        };
        let mut text = n;
        if self.peek() == Some(b'/') && self.s.get(self.at + 1).is_some_and(u8::is_ascii_digit) {
            self.at += 1;
            text = format!("{text}/{}", self.digits().unwrap_or("1"));
        }
        if text.len() > Limits::NUMBER_CHARS {
            return self.fail("number too large");
        }
        Q::parse(&text)
            .map(Some)
            .map_err(|e| format!("not a minor: {e}"))
    }

    fn var(&mut self) -> Option<String> {
        let start = self.at;
        while self
            .peek()
            .is_some_and(|b| b.is_ascii_alphanumeric() || b == b'_')
        {
            if self.at == start && self.peek().is_some_and(|b| b.is_ascii_digit()) {
                return None;
            }
            self.at += 1;
        }
        (self.at > start).then(|| String::from_utf8_lossy(&self.s[start..self.at]).into_owned())
    }

    fn mono(&mut self) -> Check<Monomial> {
        let mut factors = Vec::new();
        loop {
            let Some(v) = self.var() else {
                return self.fail("expected a variable");
            };
            let mut e = 1u64;
            if self.eat("^") {
                let d = self.digits().unwrap_or("");
                e = d
                    .parse()
                    .ok()
                    .filter(|&e| e <= Limits::DEGREE)
                    .ok_or_else(|| "not a minor: bad or too large exponent".to_string())?;
            }
            factors.push((Var::new(&v), e as u32));
            if !(self.peek() == Some(b'*')
                && self
                    .s
                    .get(self.at + 1)
                    .is_some_and(|b| b.is_ascii_alphabetic() || *b == b'_'))
            {
                return Ok(Monomial::new(factors));
            }
            self.at += 1;
        }
    }

    fn term(&mut self) -> Check<(Monomial, Q)> {
        match self.rational()? {
            Some(c) if self.eat("*") => Ok((self.mono()?, c)),
            Some(c) => Ok((Monomial::one(), c)),
            None => Ok((self.mono()?, Q::from(1))),
        }
    }

    fn poly(&mut self) -> Check<MPoly> {
        let mut neg = self.eat("-");
        let mut terms = Vec::new();
        loop {
            let (m, c) = self.term()?;
            terms.push((m, if neg { -c } else { c }));
            if self.eat(" + ") {
                neg = false;
            } else if self.eat(" - ") {
                neg = true;
            } else {
                return Ok(MPoly::from_terms(terms));
            }
        }
    }

    fn side(&mut self) -> Check<MPoly> {
        if self.eat("(") {
            let p = self.poly()?;
            if !self.eat(")") {
                return self.fail("expected ')'");
            }
            Ok(p)
        } else {
            self.poly()
        }
    }
}

/// A stated minor as numerator / denominator (not reduced).
#[derive(Clone, Debug)]
pub struct Minor {
    pub numer: MPoly,
    pub denom: MPoly,
}

impl Minor {
    /// Equality of rational functions: N·d = n·D.
    pub fn equals(&self, n: &MPoly, d: &MPoly) -> bool {
        &self.numer * d == n * &self.denom
    }

    /// Equality with a rational function.
    pub fn equals_ratfunc(&self, r: &RatFunc) -> bool {
        self.equals(r.numer(), r.denom())
    }
}

/// The minor a string states.
pub(crate) fn parse(s: &str) -> Check<Minor> {
    if s.len() > MINOR_CHARS {
        return Err(format!(
            "minor too large ({} characters, limit {MINOR_CHARS})",
            s.len()
        ));
    }
    let mut p = Parser {
        s: s.as_bytes(),
        at: 0,
    };
    let num = p.side()?;
    let den = if p.eat("/") { p.side()? } else { MPoly::one() };
    if p.at != s.len() {
        return p.fail("unexpected text");
    }
    if den.is_zero() {
        return Err("not a minor: zero denominator".into());
    }
    Ok(Minor {
        numer: num,
        denom: den,
    })
}

/// The stated `minor` is the function `n / d`.
pub(crate) fn check_is(minor: &str, n: &MPoly, d: &MPoly) -> Check<()> {
    if parse(minor)?.equals(n, d) {
        return Ok(());
    }
    let rebuilt =
        RatFunc::new(n.clone(), d.clone()).map_or_else(|| "?".to_string(), |r| r.to_string());
    let (rebuilt, minor) = rotorproof_field::quote_difference(&rebuilt, minor);
    Err(format!(
        "the stored polynomials give {rebuilt}, not the minor {minor}"
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn printed_minors_read_back_to_themselves() {
        let (x, y) = (RatFunc::var("t_psi"), RatFunc::var("J_x"));
        let c = |n, d| RatFunc::constant(Q::new(n, d));
        let samples = [
            c(-1920800000, 9),
            (x.clone() * x.clone() * c(980, 1) - c(980, 1)) / (x.clone() * x.clone() + c(1, 1)),
            c(1, 2) / (x.clone() * y.clone() + c(3, 1)),
            c(3, 2) * x.clone() / y.clone(),
            (x.clone() - y.clone() * y.clone() * c(-7, 3)) / (y.clone() * y.clone()),
        ];
        for r in samples {
            let text = r.to_string();
            assert!(parse(&text).expect(&text).equals_ratfunc(&r), "{text}");
            assert!(
                !parse(&text)
                    .expect(&text)
                    .equals_ratfunc(&(r.clone() + c(1, 1))),
                "{text}"
            );
        }
    }

    #[test]
    fn garbage_is_an_error() {
        for s in [
            "",
            "(",
            "x^",
            "x^99999999999",
            "1/0",
            "x +",
            "(x)/(0)",
            "x y",
        ] {
            assert!(parse(s).is_err(), "{s}");
        }
    }
}

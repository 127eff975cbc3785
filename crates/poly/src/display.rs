//! Human-readable formatting: `s^2 - (1/2)s + 3/4`, `(√2)s + (1 + √3)`.
//!
//! Coefficients are only known through their `Display`, so the layout works on
//! the strings: a leading '-' on a single-token coefficient becomes a binary
//! minus, anything that is not a plain integer is parenthesised before the
//! variable, and multi-term coefficients are parenthesised everywhere.

use crate::Poly;
use rotorproof_field::Field;
use std::fmt;

/// `Display` adapter returned by [`Poly::display_with`].
pub struct PolyDisplay<'a, F> {
    poly: &'a Poly<F>,
    var: &'a str,
}

impl<F: Field> Poly<F> {
    /// Formats with the given variable name instead of `s`.
    pub fn display_with<'a>(&'a self, var: &'a str) -> PolyDisplay<'a, F> {
        PolyDisplay { poly: self, var }
    }
}

fn is_single_token(s: &str) -> bool {
    !s.contains(' ')
}

fn is_plain_integer(s: &str) -> bool {
    !s.is_empty() && s.chars().all(|c| c.is_ascii_digit())
}

/// Splits a coefficient into (negative?, magnitude text).
fn split_sign(text: &str) -> (bool, &str) {
    match text.strip_prefix('-') {
        Some(rest) if is_single_token(rest) && !rest.is_empty() => (true, rest),
        _ => (false, text),
    }
}

impl<F: Field> fmt::Display for PolyDisplay<'_, F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let terms: Vec<(usize, &F)> = self
            .poly
            .coeffs()
            .iter()
            .enumerate()
            .rev()
            .filter(|(_, c)| !c.is_zero())
            .collect();
        if terms.is_empty() {
            return write!(f, "0");
        }
        let alone = terms.len() == 1;
        for (i, (k, c)) in terms.iter().enumerate() {
            let text = c.to_string();
            let (neg, mag) = split_sign(&text);
            match (i == 0, neg) {
                (true, true) => write!(f, "-")?,
                (true, false) => {}
                (false, true) => write!(f, " - ")?,
                (false, false) => write!(f, " + ")?,
            }
            if *k == 0 {
                if is_single_token(mag) || alone {
                    write!(f, "{mag}")?;
                } else {
                    write!(f, "({mag})")?;
                }
                continue;
            }
            if mag != "1" {
                if is_plain_integer(mag) {
                    write!(f, "{mag}")?;
                } else {
                    write!(f, "({mag})")?;
                }
            }
            write!(f, "{}", self.var)?;
            if *k > 1 {
                write!(f, "^{k}")?;
            }
        }
        Ok(())
    }
}

impl<F: Field> fmt::Display for Poly<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&self.display_with("s"), f)
    }
}

/// Debug shows the same text as Display, which is what test failures need.
impl<F: Field> fmt::Debug for Poly<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Poly({self})")
    }
}

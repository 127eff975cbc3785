//! A compiled f64 evaluator of the model's rational functions: the exact
//! numerator and denominator are flattened once into (coefficient, powers)
//! terms over a fixed variable slot table, stored in flat arrays (one
//! coefficient and one factor range per term), so each evaluation is a few
//! multiplications, allocates nothing and never touches big rationals. The
//! arithmetic is the same sequence for every input: each term is its coefficient
//! times its factors' powers left to right, the terms are summed in order, and
//! the numerator is divided by the denominator unless that is the constant 1
//! (x / 1 = x exactly, so skipping it changes no bit).

use rotorproof_field::OrderedField;
use rotorproof_json::PathError;
use rotorproof_multipoly::{MPoly, RatFunc};

/// One factor of a monomial: a slot and its exponent.
#[derive(Clone, Copy, Debug)]
struct Factor {
    slot: u32,
    exp: i32,
}

impl Factor {
    #[inline]
    fn value(self, values: &[f64]) -> f64 {
        let v = values[self.slot as usize];
        // powi(1) is v itself; the call is kept for higher powers so their rounding is powi's.
        if self.exp == 1 { v } else { v.powi(self.exp) }
    }
}

/// Term i has coefficient `coeffs[i]` and factors `factors[ends[i − 1]..ends[i]]`.
#[derive(Clone, Debug)]
struct Poly {
    coeffs: Vec<f64>,
    ends: Vec<u32>,
    factors: Vec<Factor>,
}

impl Poly {
    fn compile(p: &MPoly, slots: &[String], what: &str) -> Result<Poly, PathError> {
        let mut out = Poly {
            coeffs: Vec::new(),
            ends: Vec::new(),
            factors: Vec::new(),
        };
        for (mono, c) in p.terms() {
            for (v, e) in mono.factors() {
                let slot = slot_of(slots, v.name(), what)?;
                out.factors.push(Factor {
                    slot: slot as u32,
                    exp: *e as i32,
                });
            }
            out.coeffs.push(c.to_f64());
            out.ends.push(out.factors.len() as u32);
        }
        Ok(out)
    }

    #[inline]
    fn eval(&self, values: &[f64]) -> f64 {
        let mut start = 0;
        self.coeffs
            .iter()
            .zip(&self.ends)
            .map(|(&c, &end)| {
                let factors = &self.factors[start..end as usize];
                start = end as usize;
                factors.iter().fold(c, |acc, f| acc * f.value(values))
            })
            .sum()
    }

    /// Exactly the constant 1.
    fn is_one(&self) -> bool {
        self.coeffs == [1.0] && self.factors.is_empty()
    }

    fn uses(&self, slot: usize) -> bool {
        self.factors.iter().any(|f| f.slot as usize == slot)
    }
}

fn slot_of(slots: &[String], name: &str, what: &str) -> Result<usize, PathError> {
    slots.iter().position(|s| s == name).ok_or_else(|| {
        PathError::new(
            "",
            format!(
                "{what} mentions '{name}', which has no numeric value (a parameter left symbolic?)"
            ),
        )
    })
}

/// A rational function compiled against a slot table.
#[derive(Clone, Debug)]
pub struct Compiled {
    num: Poly,
    den: Poly,
    /// The denominator is the constant 1: no division.
    polynomial: bool,
}

impl Compiled {
    /// Every variable of `r` must be one of `slots`.
    pub fn new(r: &RatFunc, slots: &[String], what: &str) -> Result<Compiled, PathError> {
        let den = Poly::compile(r.denom(), slots, what)?;
        Ok(Compiled {
            num: Poly::compile(r.numer(), slots, what)?,
            polynomial: den.is_one(),
            den,
        })
    }

    /// The value at `values` (indexed by slot); a zero denominator gives ±inf or NaN,
    /// which the simulation reports as divergence rather than hiding.
    #[inline]
    pub fn eval(&self, values: &[f64]) -> f64 {
        let n = self.num.eval(values);
        if self.polynomial {
            n
        } else {
            n / self.den.eval(values)
        }
    }

    /// Whether the function mentions slot `slot`.
    pub fn uses(&self, slot: usize) -> bool {
        self.num.uses(slot) || self.den.uses(slot)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn evaluates_a_rational_function() {
        let (x, y) = (RatFunc::var("x"), RatFunc::var("y"));
        let r = (&x * &x + RatFunc::from(3) * &y) / (RatFunc::from(2) + &y);
        let slots = vec!["x".to_string(), "y".to_string()];
        let c = Compiled::new(&r, &slots, "test").unwrap();
        assert!((c.eval(&[2.0, 1.0]) - 7.0 / 3.0).abs() < 1e-15);
        assert!(c.uses(0) && c.uses(1));
    }

    #[test]
    fn powers_and_polynomials() {
        let (x, y) = (RatFunc::var("x"), RatFunc::var("y"));
        let slots = vec!["x".to_string(), "y".to_string(), "z".to_string()];
        let r = RatFunc::from(2) * &x * &x * &x * &y - &y + RatFunc::from(1);
        let c = Compiled::new(&r, &slots, "test").unwrap();
        let (a, b) = (1.5f64, -0.75f64);
        assert!((c.eval(&[a, b, 9.0]) - (2.0 * a.powi(3) * b - b + 1.0)).abs() < 1e-14);
        assert!(!c.uses(2));
        let d = Compiled::new(&(r / (&x * &x)), &slots, "test").unwrap();
        assert!((d.eval(&[a, b, 0.0]) - (2.0 * a * b - b / (a * a) + 1.0 / (a * a))).abs() < 1e-14);
    }

    #[test]
    fn unknown_variable_is_an_error() {
        let r = RatFunc::var("m");
        let e = Compiled::new(&r, &["x".to_string()], "f[0]").unwrap_err();
        assert!(e.to_string().contains("'m'"), "{e}");
    }
}

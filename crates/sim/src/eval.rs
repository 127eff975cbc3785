//! A compiled f64 evaluator of the model's rational functions: the exact
//! numerator and denominator are flattened once into (coefficient, powers)
//! terms over a fixed variable slot table, so each evaluation is a few
//! multiplications and never touches big rationals.

use rotorproof_field::OrderedField;
use rotorproof_json::PathError;
use rotorproof_multipoly::{MPoly, RatFunc};

/// One monomial: coefficient and (slot, exponent) factors.
#[derive(Clone, Debug)]
struct Term {
    coeff: f64,
    powers: Vec<(usize, i32)>,
}

#[derive(Clone, Debug)]
struct Poly {
    terms: Vec<Term>,
}

impl Poly {
    fn compile(p: &MPoly, slots: &[String], what: &str) -> Result<Poly, PathError> {
        let terms = p
            .terms()
            .map(|(mono, c)| {
                let powers = mono
                    .factors()
                    .iter()
                    .map(|(v, e)| slot_of(slots, v.name(), what).map(|s| (s, *e as i32)))
                    .collect::<Result<Vec<_>, _>>()?;
                Ok(Term {
                    coeff: c.to_f64(),
                    powers,
                })
            })
            .collect::<Result<Vec<_>, PathError>>()?;
        Ok(Poly { terms })
    }

    fn eval(&self, values: &[f64]) -> f64 {
        self.terms
            .iter()
            .map(|t| {
                t.powers
                    .iter()
                    .fold(t.coeff, |acc, &(s, e)| acc * values[s].powi(e))
            })
            .sum()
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
}

impl Compiled {
    /// Every variable of `r` must be one of `slots`.
    pub fn new(r: &RatFunc, slots: &[String], what: &str) -> Result<Compiled, PathError> {
        Ok(Compiled {
            num: Poly::compile(r.numer(), slots, what)?,
            den: Poly::compile(r.denom(), slots, what)?,
        })
    }

    /// The value at `values` (indexed by slot); a zero denominator gives ±inf or NaN,
    /// which the simulation reports as divergence rather than hiding.
    pub fn eval(&self, values: &[f64]) -> f64 {
        self.num.eval(values) / self.den.eval(values)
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
    }

    #[test]
    fn unknown_variable_is_an_error() {
        let r = RatFunc::var("m");
        let e = Compiled::new(&r, &["x".to_string()], "f[0]").unwrap_err();
        assert!(e.to_string().contains("'m'"), "{e}");
    }
}

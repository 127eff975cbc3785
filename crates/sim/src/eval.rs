//! A compiled f64 evaluator of the model's rational functions: the exact
//! numerators and denominators are flattened once into (coefficient, factors)
//! terms over a fixed variable slot table, so each evaluation is a few
//! multiplications and never touches big rationals.
//!
//! Layout: every factor is an index into a table of [`TABLE`] values (the
//! caller's slots, the constant 1, then each power above the first that some term
//! uses, computed once per evaluation); a term holds up to [`WIDTH`] factors inline
//! (longer ones continue in chunks padded with the constant 1) and names the sum
//! it belongs to (function i's numerator or denominator); the terms of all
//! functions lie in one array walked once. An evaluation allocates nothing, chases
//! no pointer and has no per-function loop. The arithmetic is the same sequence
//! for every input and is that of the plain reading: each term is its coefficient
//! times its factors' powers left to right (v¹ is v, a higher power is `powi`;
//! v·1 = v exactly), each sum adds its terms in order from the empty sum of
//! `Iterator::sum`, and the numerator is divided by the denominator unless that is
//! the constant 1 (x / 1 = x exactly).

use rotorproof_field::OrderedField;
use rotorproof_json::PathError;
use rotorproof_multipoly::{MPoly, RatFunc};

/// Entries of the value table: slots, the constant 1 and the powers (the
/// plant uses 23: small enough to build on the stack at every evaluation).
pub(crate) const TABLE: usize = 32;
/// The values a tape reads: the caller writes the slots, the tape the rest.
pub(crate) type Table = [f64; TABLE];
/// Functions of one tape (the plant's f has 12).
const FUNCTIONS: usize = 16;
/// Sums of one tape: numerator i at i, denominator i at FUNCTIONS + i.
const SUMS: usize = 2 * FUNCTIONS;
/// Factors in a term's head; longer terms continue in further chunks.
const WIDTH: usize = 4;

type Chunk = [u8; WIDTH];

/// Table index → always in bounds (indices are checked when compiled).
#[inline(always)]
fn at(table: &Table, i: u8) -> f64 {
    table[i as usize % TABLE]
}

#[derive(Clone, Copy, Debug)]
struct Term {
    coeff: f64,
    /// The first `width` entries are the factors (the rest the constant 1).
    head: Chunk,
    /// Factors in the head, or `LONG`: the head is full and the term goes on in
    /// `chunks[more]`, each chunk padded with the constant 1.
    width: u8,
    /// The sum it is added to.
    sum: u8,
    more: (u32, u32),
}

/// `Term::width` of a term with more than `WIDTH` factors.
const LONG: u8 = u8::MAX;

impl Term {
    /// coeff·f₁·f₂·… left to right; the branch on the width follows the same
    /// pattern at every evaluation, so it is predicted.
    #[inline(always)]
    fn value(&self, table: &Table, chunks: &[Chunk]) -> f64 {
        let (c, f) = (self.coeff, |k: usize| at(table, self.head[k]));
        match self.width {
            0 => c,
            1 => c * f(0),
            2 => c * f(0) * f(1),
            3 => c * f(0) * f(1) * f(2),
            4 => c * f(0) * f(1) * f(2) * f(3),
            _ => self.long(table, chunks),
        }
    }

    #[cold]
    fn long(&self, table: &Table, chunks: &[Chunk]) -> f64 {
        let head = self.head.iter().fold(self.coeff, |a, &i| a * at(table, i));
        chunks[self.more.0 as usize..self.more.1 as usize]
            .iter()
            .fold(head, |acc, chunk| {
                chunk.iter().fold(acc, |a, &i| a * at(table, i))
            })
    }
}

/// A power v^e (e ≥ 2) of slot `base`, stored at table index `at`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Power {
    base: u8,
    exp: i32,
    at: u8,
}

/// A vector of at most 16 rational functions compiled against one slot table.
#[derive(Clone, Debug)]
pub(crate) struct Tape {
    slots: usize,
    powers: Vec<Power>,
    /// Every function's numerator and denominator terms, each sum's in order.
    terms: Vec<Term>,
    chunks: Vec<Chunk>,
    /// Per function: whether it has a denominator other than the constant 1.
    divides: Vec<bool>,
    /// Slots some function mentions.
    used: Vec<bool>,
    /// The empty sum of `Iterator::sum` (−0 or +0), where every sum starts.
    zero: f64,
}

fn too_big(what: &str, problem: String) -> PathError {
    PathError::new("", format!("{what}: {problem}"))
}

impl Tape {
    /// Every variable of every function must be one of `slots`; `what` names
    /// function i as `what[i]` in errors.
    pub(crate) fn new(rs: &[RatFunc], slots: &[String], what: &str) -> Result<Tape, PathError> {
        if slots.len() >= TABLE || rs.len() > FUNCTIONS {
            return Err(too_big(
                what,
                format!(
                    "{} variables and {} functions, the evaluator holds {} and {FUNCTIONS}",
                    slots.len(),
                    rs.len(),
                    TABLE - 1
                ),
            ));
        }
        let mut t = Tape {
            slots: slots.len(),
            powers: Vec::new(),
            terms: Vec::new(),
            chunks: Vec::new(),
            divides: Vec::new(),
            used: vec![false; slots.len()],
            zero: std::iter::empty::<f64>().sum(),
        };
        for (i, r) in rs.iter().enumerate() {
            let name = format!("{what}[{i}]");
            t.poly(r.numer(), i, slots, &name)?;
            let divides = !r.denom().is_one();
            if divides {
                t.poly(r.denom(), FUNCTIONS + i, slots, &name)?;
            }
            t.divides.push(divides);
        }
        Ok(t)
    }

    /// The table index of the constant 1.
    fn one(&self) -> u8 {
        self.slots as u8
    }

    /// The table index holding slot `base` to the power `exp`.
    fn factor(&mut self, base: usize, exp: u32, what: &str) -> Result<u8, PathError> {
        self.used[base] = true;
        if exp == 1 {
            return Ok(base as u8);
        }
        let (base, exp) = (base as u8, exp as i32);
        if let Some(p) = self.powers.iter().find(|p| (p.base, p.exp) == (base, exp)) {
            return Ok(p.at);
        }
        let at = self.slots + 1 + self.powers.len();
        if at >= TABLE {
            return Err(too_big(
                what,
                format!("more distinct powers than the evaluator's table of {TABLE} holds"),
            ));
        }
        self.powers.push(Power {
            base,
            exp,
            at: at as u8,
        });
        Ok(at as u8)
    }

    /// Appends the terms of `p`, added to sum `sum`.
    fn poly(
        &mut self,
        p: &MPoly,
        sum: usize,
        slots: &[String],
        what: &str,
    ) -> Result<(), PathError> {
        for (mono, c) in p.terms() {
            let mut factors = Vec::new();
            for (v, e) in mono.factors() {
                let slot = slot_of(slots, v.name(), what)?;
                factors.push(self.factor(slot, *e, what)?);
            }
            let one = self.one();
            let mut chunks = factors.chunks(WIDTH).map(|c| {
                let mut out = [one; WIDTH];
                out[..c.len()].copy_from_slice(c);
                out
            });
            let head = chunks.next().unwrap_or([one; WIDTH]);
            let first = self.chunks.len() as u32;
            self.chunks.extend(chunks);
            self.terms.push(Term {
                coeff: c.to_f64(),
                head,
                width: if factors.len() > WIDTH {
                    LONG
                } else {
                    factors.len() as u8
                },
                sum: sum as u8,
                more: (first, self.chunks.len() as u32),
            });
        }
        Ok(())
    }

    pub(crate) fn len(&self) -> usize {
        self.divides.len()
    }

    /// Whether some function mentions slot `slot`.
    pub(crate) fn uses(&self, slot: usize) -> bool {
        self.used.get(slot).copied().unwrap_or(false)
    }

    /// The functions at `values` (indexed by slot; at least as many as the
    /// slot table) into `out`.
    pub(crate) fn eval(&self, values: &[f64], out: &mut [f64]) {
        let mut table = [0.0; TABLE];
        table[..self.slots].copy_from_slice(&values[..self.slots]);
        self.eval_in(&mut table, out);
    }

    /// The functions at the slot values in `table[..slots]` into `out` (the
    /// rest of the table is overwritten); a zero denominator gives ±inf or NaN,
    /// which the simulation reports as divergence rather than hiding.
    #[inline(always)]
    pub(crate) fn eval_in(&self, table: &mut Table, out: &mut [f64]) {
        table[self.slots % TABLE] = 1.0;
        for p in &self.powers {
            table[p.at as usize % TABLE] = at(table, p.base).powi(p.exp);
        }
        let table = &*table;
        let mut sums = [self.zero; SUMS];
        for t in &self.terms {
            sums[t.sum as usize % SUMS] += t.value(table, &self.chunks);
        }
        for (i, (o, &divides)) in out.iter_mut().zip(&self.divides).enumerate() {
            *o = if divides {
                sums[i] / sums[FUNCTIONS + i]
            } else {
                sums[i]
            };
        }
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
    tape: Tape,
}

impl Compiled {
    /// Every variable of `r` must be one of `slots`.
    pub fn new(r: &RatFunc, slots: &[String], what: &str) -> Result<Compiled, PathError> {
        let tape = Tape::new(std::slice::from_ref(r), slots, what)?;
        Ok(Compiled { tape })
    }

    /// The value at `values` (indexed by slot); a zero denominator gives ±inf or NaN,
    /// which the simulation reports as divergence rather than hiding.
    pub fn eval(&self, values: &[f64]) -> f64 {
        let mut out = [0.0];
        self.tape.eval(values, &mut out);
        out[0]
    }

    /// Whether the function mentions slot `slot`.
    pub fn uses(&self, slot: usize) -> bool {
        self.tape.uses(slot)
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
    fn long_terms_and_shared_powers() {
        // x³·y·z²·u·v·w has six factors (a head and one more chunk); x³ and z² are tabled once.
        let names = ["x", "y", "z", "u", "v", "w"];
        let v: Vec<RatFunc> = names.iter().map(|n| RatFunc::var(*n)).collect();
        let long = &v[0] * &v[0] * &v[0] * &v[1] * &v[2] * &v[2] * &v[3] * &v[4] * &v[5];
        let other = RatFunc::from(3) * &v[0] * &v[0] * &v[0] - &v[2] * &v[2];
        let slots: Vec<String> = names.iter().map(|n| n.to_string()).collect();
        let t = Tape::new(&[long, other.clone(), other / &long_den(&v)], &slots, "f").unwrap();
        assert_eq!(t.powers.len(), 2, "{:?}", t.powers);
        // Dyadic values: every product and sum below is exact.
        let x = [2.0, -3.0, 0.5, 1.5, -4.0, 0.25];
        let mut out = [0.0; 3];
        t.eval(&x, &mut out);
        let long = 8.0 * -3.0 * 0.25 * 1.5 * -4.0 * 0.25;
        let other = 3.0 * 8.0 - 0.25;
        assert_eq!(out, [long, other, other / (2.0 * 0.5 + 1.0)]);
        assert!((0..6).all(|s| t.uses(s)) && !t.uses(6));
    }

    fn long_den(v: &[RatFunc]) -> RatFunc {
        &v[0] * &v[2] + RatFunc::from(1)
    }

    #[test]
    fn a_tape_holds_at_most_sixteen_functions() {
        let x = RatFunc::var("x");
        let slots = ["x".to_string()];
        let rs: Vec<RatFunc> = (1..=16).map(|k| RatFunc::from(k) * &x).collect();
        let t = Tape::new(&rs, &slots, "f").unwrap();
        let mut out = [0.0; 16];
        t.eval(&[0.5], &mut out);
        assert!(
            out.iter()
                .enumerate()
                .all(|(k, v)| *v == (k + 1) as f64 * 0.5)
        );
        let more: Vec<RatFunc> = (1..=17).map(RatFunc::from).collect();
        let e = Tape::new(&more, &slots, "f").unwrap_err();
        assert!(e.to_string().contains("17 functions"), "{e}");
    }

    #[test]
    fn unknown_variable_is_an_error() {
        let r = RatFunc::var("m");
        let e = Compiled::new(&r, &["x".to_string()], "f[0]").unwrap_err();
        assert!(e.to_string().contains("'m'"), "{e}");
    }
}

//! Sparse multivariate polynomials over Q in named variables.

use crate::gcd::zgcd;
use crate::sparse::{Sparse, from_integer, q_content, q_unit, to_integer};
use crate::var::{Monomial, Var};
use rotorproof_field::{Field, Q};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt;
use std::iter::{Product, Sum};
use std::ops::{Add, AddAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// A polynomial over Q in named variables.
///
/// Canonical: terms sorted by decreasing monomial (graded lex, see
/// [`Monomial`]), no zero coefficients, so `==` is equality of polynomials
/// and `Hash` is consistent with it.
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct MPoly(pub(crate) Sparse<Q>);

impl Default for MPoly {
    fn default() -> MPoly {
        MPoly::zero()
    }
}

/// The polynomial consisting of the single variable `name`.
pub fn var(name: &str) -> MPoly {
    MPoly::var(Var::new(name))
}

/// The greatest common divisor over Q, normalised: integer coefficients with
/// gcd 1 and a positive leading coefficient (leading in the graded-lex order
/// of [`Monomial`]). `gcd(0, 0) = 0`, `gcd(a, 0) = a.normalized()`, and the
/// gcd is 1 when either operand is a nonzero constant.
pub fn gcd(a: &MPoly, b: &MPoly) -> MPoly {
    if a.is_zero() {
        return b.normalized();
    }
    if b.is_zero() {
        return a.normalized();
    }
    if a.is_constant() || b.is_constant() {
        return MPoly::one();
    }
    if a == b {
        return a.normalized();
    }
    let (_, za) = to_integer(&a.0);
    let (_, zb) = to_integer(&b.0);
    MPoly(from_integer(&zgcd(&za, &zb)))
}

/// The least common multiple, normalised like [`gcd`] (zero if either is zero).
pub fn lcm(a: &MPoly, b: &MPoly) -> MPoly {
    if a.is_zero() || b.is_zero() {
        return MPoly::zero();
    }
    let g = gcd(a, b);
    // g divides b, so the quotient exists.
    let bq = b.div_exact(&g).unwrap_or_else(|| b.clone());
    (a * &bq).normalized()
}

impl MPoly {
    pub fn zero() -> MPoly {
        MPoly(Sparse::zero())
    }

    pub fn one() -> MPoly {
        MPoly::constant(Q::one())
    }

    pub fn constant(c: Q) -> MPoly {
        MPoly(Sparse::constant(c))
    }

    pub fn var(v: impl Into<Var>) -> MPoly {
        MPoly(Sparse::term(Monomial::power(v.into(), 1), Q::one()))
    }

    /// `c * m`.
    pub fn monomial(m: Monomial, c: Q) -> MPoly {
        MPoly(Sparse::term(m, c))
    }

    /// The sum of the given terms, in any order, repeats allowed.
    pub fn from_terms(terms: impl IntoIterator<Item = (Monomial, Q)>) -> MPoly {
        MPoly(Sparse::from_terms(terms.into_iter().collect()))
    }

    /// The terms, leading (largest) monomial first.
    pub fn terms(&self) -> impl DoubleEndedIterator<Item = (&Monomial, &Q)> + ExactSizeIterator {
        self.0.terms.iter().map(|(m, c)| (m, c))
    }

    pub fn num_terms(&self) -> usize {
        self.0.terms.len()
    }

    /// The coefficient of `m` (zero when absent).
    pub fn coeff(&self, m: &Monomial) -> Q {
        self.0
            .terms
            .binary_search_by(|(n, _)| m.cmp(n))
            .map_or_else(|_| Q::zero(), |i| self.0.terms[i].1.clone())
    }

    /// The largest term in the graded-lex order.
    pub fn leading_term(&self) -> Option<(&Monomial, &Q)> {
        self.0.leading().map(|(m, c)| (m, c))
    }

    /// The coefficient of the leading term (zero for the zero polynomial).
    pub fn leading_coeff(&self) -> Q {
        self.0.leading().map_or_else(Q::zero, |(_, c)| c.clone())
    }

    pub fn is_zero(&self) -> bool {
        self.0.is_zero()
    }

    pub fn is_one(&self) -> bool {
        self.as_constant().is_some_and(|c| c.is_one())
    }

    pub fn is_constant(&self) -> bool {
        self.0.is_constant()
    }

    /// The value of a constant polynomial.
    pub fn as_constant(&self) -> Option<Q> {
        self.is_constant().then(|| self.0.constant_coeff())
    }

    /// The coefficient of the monomial 1.
    pub fn constant_coeff(&self) -> Q {
        self.0.constant_coeff()
    }

    pub fn degree_in(&self, v: &Var) -> u32 {
        self.0.degree_in(v)
    }

    /// Total degree (0 for constants, including zero).
    pub fn total_degree(&self) -> u32 {
        self.0.total_degree()
    }

    /// The variables that actually occur.
    pub fn variables(&self) -> BTreeSet<Var> {
        self.0.variables()
    }

    /// The coefficients as a polynomial in `v`: entry `i` multiplies `v^i`
    /// (empty for zero; the entries do not contain `v`).
    pub fn coeffs_in(&self, v: &Var) -> Vec<MPoly> {
        self.0.coeffs_in(v).into_iter().map(MPoly).collect()
    }

    /// `sum coeffs[i] * v^i`; coefficients may contain `v`.
    pub fn from_coeffs_in(v: &Var, coeffs: &[MPoly]) -> MPoly {
        let x = MPoly::var(v.clone());
        coeffs
            .iter()
            .rev()
            .fold(MPoly::zero(), |acc, c| acc * &x + c)
    }

    pub fn scale(&self, c: &Q) -> MPoly {
        MPoly(self.0.scale(c))
    }

    pub fn pow(&self, e: u32) -> MPoly {
        MPoly(self.0.pow(e))
    }

    /// The value at a point; `None` when a variable that occurs has no value.
    pub fn eval(&self, point: &BTreeMap<Var, Q>) -> Option<Q> {
        let mut acc = Q::zero();
        for (m, c) in &self.0.terms {
            let mut t = c.clone();
            for (v, e) in m.factors() {
                t = t * point.get(v)?.pow(*e);
            }
            acc = acc + t;
        }
        Some(acc)
    }

    /// `self` with `v := x`.
    pub fn substitute(&self, v: &Var, x: &Q) -> MPoly {
        MPoly(self.0.eval_var(v, x))
    }

    /// `self` with every variable of `point` replaced by its value (others kept).
    pub fn substitute_all(&self, point: &BTreeMap<Var, Q>) -> MPoly {
        let terms = self.0.terms.iter().map(|(m, c)| {
            let mut coeff = c.clone();
            let mut rest = Vec::new();
            for (v, e) in m.factors() {
                match point.get(v) {
                    Some(x) => coeff = coeff * x.pow(*e),
                    None => rest.push((v.clone(), *e)),
                }
            }
            (Monomial::from_sorted(rest), coeff)
        });
        MPoly(Sparse::from_terms(terms.collect()))
    }

    /// `self` with `v := p` (Horner in `v`; `p` may itself contain `v`).
    pub fn substitute_poly(&self, v: &Var, p: &MPoly) -> MPoly {
        let coeffs = self.coeffs_in(v);
        coeffs
            .iter()
            .rev()
            .fold(MPoly::zero(), |acc, c| acc * p + c)
    }

    /// The partial derivative with respect to `v`.
    pub fn derivative(&self, v: &Var) -> MPoly {
        let terms = self.0.terms.iter().filter_map(|(m, c)| {
            let (e, rest) = m.split(v);
            (e > 0).then(|| {
                (
                    rest.mul(&Monomial::power(v.clone(), e - 1)),
                    c * &Q::from(e as i64),
                )
            })
        });
        MPoly(Sparse::from_terms(terms.collect()))
    }

    /// The positive rational `c` such that `self / c` has coprime integer
    /// coefficients (zero for the zero polynomial).
    pub fn content(&self) -> Q {
        q_content(&self.0)
    }

    /// `self / content()`: coprime integer coefficients, sign kept.
    pub fn primitive_part(&self) -> MPoly {
        let c = self.content();
        if c.is_zero() || c.is_one() {
            return self.clone();
        }
        self.scale(&(Q::one() / c))
    }

    /// The unit normal form: `primitive_part()` with the sign making the
    /// leading coefficient positive. Associates (`a` and `q·a`, `q ∈ Q*`)
    /// have the same normal form; zero stays zero.
    pub fn normalized(&self) -> MPoly {
        MPoly(from_integer(&to_integer(&self.0).1))
    }

    /// The unit `u` with `self == u * self.normalized()` (zero for zero).
    pub fn unit(&self) -> Q {
        q_unit(&self.0)
    }

    /// Exact division: `Some(q)` with `self == q * d`, `None` if `d` does not
    /// divide `self` (or `d` is zero).
    pub fn div_exact(&self, d: &MPoly) -> Option<MPoly> {
        if let Some(c) = d.as_constant() {
            return c.inv().map(|ci| self.scale(&ci));
        }
        self.0.div_exact(&d.0).map(MPoly)
    }

    pub fn gcd(&self, other: &MPoly) -> MPoly {
        gcd(self, other)
    }

    /// Exactly `self - other` on borrowed operands.
    fn sub_ref(&self, other: &MPoly) -> MPoly {
        MPoly(self.0.sub(&other.0))
    }
}

impl From<Q> for MPoly {
    fn from(c: Q) -> MPoly {
        MPoly::constant(c)
    }
}

impl From<i64> for MPoly {
    fn from(n: i64) -> MPoly {
        MPoly::constant(Q::from(n))
    }
}

impl From<Var> for MPoly {
    fn from(v: Var) -> MPoly {
        MPoly::var(v)
    }
}

impl From<Monomial> for MPoly {
    fn from(m: Monomial) -> MPoly {
        MPoly::monomial(m, Q::one())
    }
}

macro_rules! mpoly_binop {
    ($tr:ident, $m:ident, $atr:ident, $am:ident, $imp:expr) => {
        impl<'a> $tr<&'a MPoly> for &'a MPoly {
            type Output = MPoly;
            fn $m(self, rhs: &'a MPoly) -> MPoly {
                let f: fn(&MPoly, &MPoly) -> MPoly = $imp;
                f(self, rhs)
            }
        }
        impl $tr<MPoly> for MPoly {
            type Output = MPoly;
            fn $m(self, rhs: MPoly) -> MPoly {
                (&self).$m(&rhs)
            }
        }
        impl<'a> $tr<&'a MPoly> for MPoly {
            type Output = MPoly;
            fn $m(self, rhs: &'a MPoly) -> MPoly {
                (&self).$m(rhs)
            }
        }
        impl<'a> $tr<MPoly> for &'a MPoly {
            type Output = MPoly;
            fn $m(self, rhs: MPoly) -> MPoly {
                self.$m(&rhs)
            }
        }
        impl $atr<MPoly> for MPoly {
            fn $am(&mut self, rhs: MPoly) {
                *self = (&*self).$m(&rhs);
            }
        }
        impl<'a> $atr<&'a MPoly> for MPoly {
            fn $am(&mut self, rhs: &'a MPoly) {
                *self = (&*self).$m(rhs);
            }
        }
    };
}

mpoly_binop!(Add, add, AddAssign, add_assign, |a, b| MPoly(a.0.add(&b.0)));
mpoly_binop!(Sub, sub, SubAssign, sub_assign, |a, b| a.sub_ref(b));
mpoly_binop!(Mul, mul, MulAssign, mul_assign, |a, b| MPoly(a.0.mul(&b.0)));

impl Neg for MPoly {
    type Output = MPoly;
    fn neg(self) -> MPoly {
        MPoly(self.0.neg())
    }
}

impl Neg for &MPoly {
    type Output = MPoly;
    fn neg(self) -> MPoly {
        MPoly(self.0.neg())
    }
}

impl Sum for MPoly {
    fn sum<I: Iterator<Item = MPoly>>(iter: I) -> MPoly {
        iter.fold(MPoly::zero(), |a, b| a + b)
    }
}

impl Product for MPoly {
    fn product<I: Iterator<Item = MPoly>>(iter: I) -> MPoly {
        iter.fold(MPoly::one(), |a, b| a * b)
    }
}

/// `2*J_x^2*m - 3/2*t + 1`: leading term first, `*` between factors.
impl fmt::Display for MPoly {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_zero() {
            return f.write_str("0");
        }
        for (i, (m, c)) in self.0.terms.iter().enumerate() {
            let neg = *c < Q::zero();
            match (i, neg) {
                (0, true) => f.write_str("-")?,
                (0, false) => {}
                (_, true) => f.write_str(" - ")?,
                (_, false) => f.write_str(" + ")?,
            }
            let abs = if neg { -c.clone() } else { c.clone() };
            if m.is_one() {
                write!(f, "{abs}")?;
            } else if abs.is_one() {
                write!(f, "{m}")?;
            } else {
                write!(f, "{abs}*{m}")?;
            }
        }
        Ok(())
    }
}

impl fmt::Debug for MPoly {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

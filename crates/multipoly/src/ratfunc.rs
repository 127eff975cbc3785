//! The field Q(x1, ..., xk) of rational functions in named parameters.

use crate::mpoly::{MPoly, gcd};
use crate::var::Var;
use rotorproof_field::{Field, Q};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt;
use std::iter::{Product, Sum};
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A rational function `numer / denom` over Q.
///
/// Canonical form: `gcd(numer, denom) = 1` and `denom` is in unit normal
/// form ([`MPoly::normalized`]: coprime integer coefficients, positive
/// leading coefficient in graded-lex order), the rational scale living in the
/// numerator; zero is `0/1`. Two reduced representations of the same function
/// differ by a unit of Q, which the normalisation removes, so `==` (and
/// `Hash`) is equality of functions however the value was computed.
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct RatFunc {
    num: MPoly,
    den: MPoly,
}

/// Divides both by their gcd (skipping the work when one side is constant).
fn cancel(a: &MPoly, b: &MPoly) -> (MPoly, MPoly) {
    if a.is_constant() || b.is_constant() {
        return (a.clone(), b.clone());
    }
    let g = gcd(a, b);
    if g.is_constant() {
        return (a.clone(), b.clone());
    }
    // g divides both by construction.
    (
        a.div_exact(&g).unwrap_or_else(|| a.clone()),
        b.div_exact(&g).unwrap_or_else(|| b.clone()),
    )
}

/// `a / g` for a `g` known to divide `a`.
fn quo(a: &MPoly, g: &MPoly) -> MPoly {
    if g.is_one() {
        return a.clone();
    }
    a.div_exact(g).unwrap_or_else(|| a.clone())
}

impl RatFunc {
    /// Already canonical (coprime, normalised denominator).
    fn raw(num: MPoly, den: MPoly) -> RatFunc {
        debug_assert!(!den.is_zero());
        if num.is_zero() {
            return RatFunc::zero();
        }
        RatFunc { num, den }
    }

    /// Coprime, denominator nonzero but not yet normalised: dividing both
    /// sides by the denominator's unit makes it normal.
    fn from_coprime(num: MPoly, den: MPoly) -> RatFunc {
        if num.is_zero() {
            return RatFunc::zero();
        }
        let u = den.unit();
        if u.is_one() {
            return RatFunc { num, den };
        }
        let inv = Q::one() / u;
        RatFunc {
            num: num.scale(&inv),
            den: den.scale(&inv),
        }
    }

    /// `num / den` in lowest terms; `None` when `den` is zero.
    pub fn new(num: MPoly, den: MPoly) -> Option<RatFunc> {
        if den.is_zero() {
            return None;
        }
        let (n, d) = cancel(&num, &den);
        Some(RatFunc::from_coprime(n, d))
    }

    pub fn constant(c: Q) -> RatFunc {
        RatFunc::raw(MPoly::constant(c), MPoly::one())
    }

    pub fn var(v: impl Into<Var>) -> RatFunc {
        RatFunc::raw(MPoly::var(v), MPoly::one())
    }

    pub fn from_poly(p: MPoly) -> RatFunc {
        RatFunc::raw(p, MPoly::one())
    }

    pub fn numer(&self) -> &MPoly {
        &self.num
    }

    pub fn denom(&self) -> &MPoly {
        &self.den
    }

    pub fn into_parts(self) -> (MPoly, MPoly) {
        (self.num, self.den)
    }

    /// A polynomial (denominator 1).
    pub fn is_polynomial(&self) -> bool {
        self.den.is_one()
    }

    pub fn as_polynomial(&self) -> Option<&MPoly> {
        self.is_polynomial().then_some(&self.num)
    }

    pub fn is_constant(&self) -> bool {
        self.den.is_one() && self.num.is_constant()
    }

    /// The value of a constant function.
    pub fn as_constant(&self) -> Option<Q> {
        if self.den.is_one() {
            self.num.as_constant()
        } else {
            None
        }
    }

    pub fn variables(&self) -> BTreeSet<Var> {
        let mut vs = self.num.variables();
        vs.extend(self.den.variables());
        vs
    }

    /// The value at a point: `None` at a pole (denominator zero) or when a
    /// variable that occurs has no value.
    pub fn eval(&self, point: &BTreeMap<Var, Q>) -> Option<Q> {
        let d = self.den.eval(point)?;
        if d.is_zero() {
            return None;
        }
        Some(self.num.eval(point)? / d)
    }

    /// `self` with `v := x`; `None` if the denominator vanishes identically
    /// there (a pole along the whole hyperplane `v = x`).
    pub fn substitute(&self, v: &Var, x: &Q) -> Option<RatFunc> {
        if self.num.degree_in(v) == 0 && self.den.degree_in(v) == 0 {
            return Some(self.clone());
        }
        // Even with a `v`-free denominator the numerator's image may share
        // a factor with it ((v + y)/y at v = 0 is 1), so reduce.
        RatFunc::new(self.num.substitute(v, x), self.den.substitute(v, x))
    }

    /// `self` with every variable of `point` replaced by its value (others
    /// kept); `None` if the denominator vanishes identically.
    pub fn substitute_all(&self, point: &BTreeMap<Var, Q>) -> Option<RatFunc> {
        RatFunc::new(
            self.num.substitute_all(point),
            self.den.substitute_all(point),
        )
    }

    /// `self` with `v := r`; `None` if the denominator becomes zero.
    pub fn substitute_ratfunc(&self, v: &Var, r: &RatFunc) -> Option<RatFunc> {
        self.substitute_many(&BTreeMap::from([(v.clone(), r.clone())]))
    }

    /// Simultaneous substitution `v := map[v]` for every variable in `map`
    /// (replacements are not substituted into each other); `None` if the
    /// denominator becomes zero.
    ///
    /// With `r_v = p_v/q_v`, a polynomial of degree `d_v` in each `v` becomes
    /// `P^h / prod q_v^d_v` where `P^h` replaces each `v^e` by
    /// `p_v^e q_v^(d_v - e)`, so the whole substitution costs polynomial
    /// arithmetic and a single final gcd.
    pub fn substitute_many(&self, map: &BTreeMap<Var, RatFunc>) -> Option<RatFunc> {
        let subs: Vec<(&Var, &RatFunc)> = map
            .iter()
            .filter(|(v, _)| self.num.degree_in(v) > 0 || self.den.degree_in(v) > 0)
            .collect();
        if subs.is_empty() {
            return Some(self.clone());
        }
        let dn: Vec<u32> = subs.iter().map(|(v, _)| self.num.degree_in(v)).collect();
        let dd: Vec<u32> = subs.iter().map(|(v, _)| self.den.degree_in(v)).collect();
        let mut den = homogenised(&self.den, &subs, &dd);
        if den.is_zero() {
            return None;
        }
        let mut num = homogenised(&self.num, &subs, &dn);
        for (i, (_, r)) in subs.iter().enumerate() {
            let k = dn[i].min(dd[i]);
            num *= r.den.pow(dd[i] - k);
            den *= r.den.pow(dn[i] - k);
        }
        RatFunc::new(num, den)
    }

    /// The partial derivative `(n' d - n d') / d^2`, reduced.
    pub fn derivative(&self, v: &Var) -> RatFunc {
        let dn = self.num.derivative(v);
        if self.den.degree_in(v) == 0 {
            // n'/d may still cancel: d/dv (v*y + 1)/y = y/y.
            let (n, d) = cancel(&dn, &self.den);
            return RatFunc::from_coprime(n, d);
        }
        let dd = self.den.derivative(v);
        // With g = gcd(d, d'), d = g e, d' = g f and gcd(e, f) = 1, the
        // derivative is (n' e - n f) / (d e); a prime dividing e and the
        // numerator would divide n f, impossible, so only g can cancel.
        let g = gcd(&self.den, &dd);
        let e = quo(&self.den, &g);
        let num = &dn * &e - &self.num * &quo(&dd, &g);
        if num.is_zero() {
            return RatFunc::zero();
        }
        let den = &self.den * &e;
        let h = gcd(&num, &g);
        RatFunc::from_coprime(quo(&num, &h), quo(&den, &h))
    }

    fn add_impl(&self, o: &RatFunc) -> RatFunc {
        if self.is_zero() {
            return o.clone();
        }
        if o.is_zero() {
            return self.clone();
        }
        match (self.den.is_one(), o.den.is_one()) {
            (true, true) => return RatFunc::raw(&self.num + &o.num, MPoly::one()),
            // gcd(a + c·b, b) = gcd(a, b) = 1: no cancellation possible.
            (false, true) => {
                return RatFunc::raw(&self.num + &(&o.num * &self.den), self.den.clone());
            }
            (true, false) => return RatFunc::raw(&o.num + &(&self.num * &o.den), o.den.clone()),
            (false, false) => {}
        }
        if self.den == o.den {
            let num = &self.num + &o.num;
            if num.is_zero() {
                return RatFunc::zero();
            }
            let (n, d) = cancel(&num, &self.den);
            return RatFunc::from_coprime(n, d);
        }
        // a/b + c/d with b = g b', d = g d': (a d' + c b') / (g b' d'); the
        // numerator is coprime to b' d', so only g can cancel.
        let g = gcd(&self.den, &o.den);
        let b1 = quo(&self.den, &g);
        let d1 = quo(&o.den, &g);
        let num = &self.num * &d1 + &o.num * &b1;
        if num.is_zero() {
            return RatFunc::zero();
        }
        let den = &self.den * &d1;
        if g.is_constant() {
            return RatFunc::from_coprime(num, den);
        }
        let h = gcd(&num, &g);
        RatFunc::from_coprime(quo(&num, &h), quo(&den, &h))
    }

    fn mul_impl(&self, o: &RatFunc) -> RatFunc {
        if self.is_zero() || o.is_zero() {
            return RatFunc::zero();
        }
        if let Some(c) = self.as_constant() {
            return RatFunc::raw(o.num.scale(&c), o.den.clone());
        }
        if let Some(c) = o.as_constant() {
            return RatFunc::raw(self.num.scale(&c), self.den.clone());
        }
        // (a/b)(c/d) = (a/g1)(c/g2) / ((b/g2)(d/g1)), g1 = gcd(a, d), g2 = gcd(c, b).
        let (a, d) = cancel(&self.num, &o.den);
        let (c, b) = cancel(&o.num, &self.den);
        RatFunc::from_coprime(a * c, b * d)
    }

    /// The reciprocal, `None` for zero.
    pub fn recip(&self) -> Option<RatFunc> {
        if self.is_zero() {
            return None;
        }
        Some(RatFunc::from_coprime(self.den.clone(), self.num.clone()))
    }

    /// Integer powers, negative ones through the reciprocal (`None` for 0^-k).
    pub fn powi(&self, e: i32) -> Option<RatFunc> {
        if e >= 0 {
            Some(Field::pow(self, e.unsigned_abs()))
        } else {
            self.recip().map(|r| Field::pow(&r, e.unsigned_abs()))
        }
    }
}

/// `P^h`: every `v^e` of `poly` replaced by `p_v^e q_v^(d_v - e)` for the
/// substitutions `v := p_v/q_v` with the given degrees `d_v`, one variable at
/// a time by Horner's rule on its coefficients.
fn homogenised(poly: &MPoly, subs: &[(&Var, &RatFunc)], degs: &[u32]) -> MPoly {
    let Some(((v, r), rest)) = subs.split_first() else {
        return poly.clone();
    };
    let (p, q) = (&r.num, &r.den);
    let coeffs = poly.coeffs_in(v);
    let n = degs[0] as usize;
    let mut q_powers = Vec::with_capacity(n + 1);
    q_powers.push(MPoly::one());
    for i in 0..n {
        let next = &q_powers[i] * q;
        q_powers.push(next);
    }
    // acc_k = acc_(k+1) * p + c_k * q^(n-k) ends at sum c_k p^k q^(n-k).
    let mut acc = MPoly::zero();
    for k in (0..=n).rev() {
        acc = &acc * p;
        if let Some(c) = coeffs.get(k).filter(|c| !c.is_zero()) {
            acc += homogenised(c, rest, &degs[1..]) * &q_powers[n - k];
        }
    }
    acc
}

impl Field for RatFunc {
    fn zero() -> RatFunc {
        RatFunc {
            num: MPoly::zero(),
            den: MPoly::one(),
        }
    }
    fn one() -> RatFunc {
        RatFunc::constant(Q::one())
    }
    fn is_zero(&self) -> bool {
        self.num.is_zero()
    }
    fn is_one(&self) -> bool {
        self.den.is_one() && self.num.is_one()
    }
    fn from_q(q: &Q) -> RatFunc {
        RatFunc::constant(q.clone())
    }
    fn inv(&self) -> Option<RatFunc> {
        self.recip()
    }
    fn add_ref(&self, rhs: &RatFunc) -> RatFunc {
        self.add_impl(rhs)
    }
    fn sub_ref(&self, rhs: &RatFunc) -> RatFunc {
        self.add_impl(&-rhs)
    }
    fn mul_ref(&self, rhs: &RatFunc) -> RatFunc {
        self.mul_impl(rhs)
    }
    fn checked_div(&self, rhs: &RatFunc) -> Option<RatFunc> {
        rhs.recip().map(|r| self.mul_impl(&r))
    }
    /// Powers of a reduced fraction stay reduced, and powers of a normal
    /// denominator stay normal (Gauss's lemma): no gcd needed.
    fn pow(&self, e: u32) -> RatFunc {
        if e == 0 {
            return RatFunc::one();
        }
        RatFunc::raw(self.num.pow(e), self.den.pow(e))
    }
}

impl Default for RatFunc {
    fn default() -> RatFunc {
        RatFunc::zero()
    }
}

impl From<Q> for RatFunc {
    fn from(c: Q) -> RatFunc {
        RatFunc::constant(c)
    }
}

impl From<i64> for RatFunc {
    fn from(n: i64) -> RatFunc {
        RatFunc::constant(Q::from(n))
    }
}

impl From<MPoly> for RatFunc {
    fn from(p: MPoly) -> RatFunc {
        RatFunc::from_poly(p)
    }
}

impl From<Var> for RatFunc {
    fn from(v: Var) -> RatFunc {
        RatFunc::var(v)
    }
}

macro_rules! ratfunc_binop {
    ($tr:ident, $m:ident, $imp:expr) => {
        impl<'a> $tr<&'a RatFunc> for &'a RatFunc {
            type Output = RatFunc;
            fn $m(self, rhs: &'a RatFunc) -> RatFunc {
                let f: fn(&RatFunc, &RatFunc) -> RatFunc = $imp;
                f(self, rhs)
            }
        }
        impl $tr<RatFunc> for RatFunc {
            type Output = RatFunc;
            fn $m(self, rhs: RatFunc) -> RatFunc {
                (&self).$m(&rhs)
            }
        }
        impl<'a> $tr<&'a RatFunc> for RatFunc {
            type Output = RatFunc;
            fn $m(self, rhs: &'a RatFunc) -> RatFunc {
                (&self).$m(rhs)
            }
        }
        impl<'a> $tr<RatFunc> for &'a RatFunc {
            type Output = RatFunc;
            fn $m(self, rhs: RatFunc) -> RatFunc {
                self.$m(&rhs)
            }
        }
    };
}

ratfunc_binop!(Add, add, |a, b| a.add_impl(b));
ratfunc_binop!(Sub, sub, |a, b| a.add_impl(&-b));
ratfunc_binop!(Mul, mul, |a, b| a.mul_impl(b));
// Division by zero panics, like integer division (see `Field`); use
// `checked_div` or `recip` when the divisor may vanish.
ratfunc_binop!(Div, div, |a, b| match b.recip() {
    Some(r) => a.mul_impl(&r),
    None => panic!("RatFunc division by zero"),
});

impl Neg for RatFunc {
    type Output = RatFunc;
    fn neg(self) -> RatFunc {
        RatFunc {
            num: -self.num,
            den: self.den,
        }
    }
}

impl Neg for &RatFunc {
    type Output = RatFunc;
    fn neg(self) -> RatFunc {
        RatFunc {
            num: -&self.num,
            den: self.den.clone(),
        }
    }
}

impl Sum for RatFunc {
    fn sum<I: Iterator<Item = RatFunc>>(iter: I) -> RatFunc {
        iter.fold(RatFunc::zero(), |a, b| a + b)
    }
}

impl Product for RatFunc {
    fn product<I: Iterator<Item = RatFunc>>(iter: I) -> RatFunc {
        iter.fold(RatFunc::one(), |a, b| a * b)
    }
}

/// `numer` alone for polynomials, else `numer/denom` with a side in
/// parentheses when it has several terms (or, for the denominator, several
/// factors), e.g. `c_t*l/J_x`, `(m + 1)/(J_x*J_y)`.
impl fmt::Display for RatFunc {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.den.is_one() {
            return write!(f, "{}", self.num);
        }
        if self.num.num_terms() > 1 {
            write!(f, "({})", self.num)?;
        } else {
            write!(f, "{}", self.num)?;
        }
        let single_factor = self.den.num_terms() == 1
            && self
                .den
                .leading_term()
                .is_some_and(|(m, c)| c.is_one() && m.factors().len() == 1);
        if single_factor {
            write!(f, "/{}", self.den)
        } else {
            write!(f, "/({})", self.den)
        }
    }
}

impl fmt::Debug for RatFunc {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

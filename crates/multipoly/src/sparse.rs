//! Sparse polynomials over a generic exact coefficient ring: the shared core of
//! the public [`crate::MPoly`] (coefficients in Q) and the integer polynomials
//! the gcd works with (BigInt coefficients avoid rational normalisation costs).

use crate::coef::{Coef, subtract_term};
use crate::packed::{self, DivPlan, Packing};
use crate::var::{Monomial, Var};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};
use rotorproof_field::{Field, Q};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Debug;

/// Below this many term products the packing set-up costs more than it saves.
const PACKED_MIN_PRODUCTS: usize = 24;

/// Terms sorted by strictly decreasing monomial, no zero coefficients: canonical.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub(crate) struct Sparse<C> {
    pub terms: Vec<(Monomial, C)>,
}

impl<C: Coef> Sparse<C> {
    pub fn zero() -> Self {
        Sparse { terms: Vec::new() }
    }

    pub fn constant(c: C) -> Self {
        Self::term(Monomial::one(), c)
    }

    pub fn term(m: Monomial, c: C) -> Self {
        if c.is_zero() {
            Self::zero()
        } else {
            Sparse {
                terms: vec![(m, c)],
            }
        }
    }

    /// Canonicalises any list of terms (sorts, merges repeats, drops zeros).
    pub fn from_terms(mut terms: Vec<(Monomial, C)>) -> Self {
        terms.sort_by(|a, b| b.0.cmp(&a.0));
        let mut out: Vec<(Monomial, C)> = Vec::with_capacity(terms.len());
        for (m, c) in terms {
            match out.last_mut() {
                Some((lm, lc)) if *lm == m => *lc = lc.add(&c),
                _ => {
                    if let Some((_, lc)) = out.last()
                        && lc.is_zero()
                    {
                        out.pop();
                    }
                    out.push((m, c));
                }
            }
        }
        if let Some((_, lc)) = out.last()
            && lc.is_zero()
        {
            out.pop();
        }
        Sparse { terms: out }
    }

    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    pub fn is_constant(&self) -> bool {
        self.terms.is_empty() || (self.terms.len() == 1 && self.terms[0].0.is_one())
    }

    /// The coefficient of the monomial 1.
    pub fn constant_coeff(&self) -> C {
        match self.terms.last() {
            Some((m, c)) if m.is_one() => c.clone(),
            _ => C::zero(),
        }
    }

    pub fn leading(&self) -> Option<&(Monomial, C)> {
        self.terms.first()
    }

    pub fn neg(&self) -> Self {
        Sparse {
            terms: self
                .terms
                .iter()
                .map(|(m, c)| (m.clone(), c.neg()))
                .collect(),
        }
    }

    /// Merges two canonical term lists, combining with `f` on shared monomials.
    fn merge(&self, other: &Self, negate_other: bool) -> Self {
        let (a, b) = (&self.terms, &other.terms);
        let mut out = Vec::with_capacity(a.len() + b.len());
        let (mut i, mut j) = (0, 0);
        let take_b = |c: &C| if negate_other { c.neg() } else { c.clone() };
        while i < a.len() && j < b.len() {
            match a[i].0.cmp(&b[j].0) {
                std::cmp::Ordering::Greater => {
                    out.push(a[i].clone());
                    i += 1;
                }
                std::cmp::Ordering::Less => {
                    out.push((b[j].0.clone(), take_b(&b[j].1)));
                    j += 1;
                }
                std::cmp::Ordering::Equal => {
                    let c = if negate_other {
                        a[i].1.sub(&b[j].1)
                    } else {
                        a[i].1.add(&b[j].1)
                    };
                    if !c.is_zero() {
                        out.push((a[i].0.clone(), c));
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        out.extend(a[i..].iter().cloned());
        out.extend(b[j..].iter().map(|(m, c)| (m.clone(), take_b(c))));
        Sparse { terms: out }
    }

    pub fn add(&self, other: &Self) -> Self {
        self.merge(other, false)
    }

    pub fn sub(&self, other: &Self) -> Self {
        self.merge(other, true)
    }

    pub fn scale(&self, c: &C) -> Self {
        if c.is_zero() {
            return Self::zero();
        }
        Sparse {
            terms: self
                .terms
                .iter()
                .map(|(m, d)| (m.clone(), d.mul(c)))
                .filter(|(_, d)| !d.is_zero())
                .collect(),
        }
    }

    /// Multiplication by `c * m`; a monomial order is compatible with
    /// multiplication, so the terms stay sorted.
    pub fn mul_term(&self, m: &Monomial, c: &C) -> Self {
        if c.is_zero() {
            return Self::zero();
        }
        Sparse {
            terms: self
                .terms
                .iter()
                .map(|(n, d)| (n.mul(m), d.mul(c)))
                .filter(|(_, d)| !d.is_zero())
                .collect(),
        }
    }

    pub fn mul(&self, other: &Self) -> Self {
        let (small, big) = if self.terms.len() <= other.terms.len() {
            (self, other)
        } else {
            (other, self)
        };
        match small.terms.len() {
            0 => Self::zero(),
            1 => big.mul_term(&small.terms[0].0, &small.terms[0].1),
            n if n * big.terms.len() >= PACKED_MIN_PRODUCTS
                && let Some(pk) = Packing::for_product(&small.terms, &big.terms) =>
            {
                Sparse {
                    terms: packed::mul(&small.terms, &big.terms, &pk),
                }
            }
            _ => {
                let mut prods = Vec::with_capacity(small.terms.len() * big.terms.len());
                for (m, c) in &small.terms {
                    for (n, d) in &big.terms {
                        prods.push((m.mul(n), c.mul(d)));
                    }
                }
                Self::from_terms(prods)
            }
        }
    }

    pub fn pow(&self, e: u32) -> Self {
        rotorproof_field::pow_by_squaring(self, e, Self::constant(C::one()), |a, b| a.mul(b))
    }

    pub fn degree_in(&self, v: &Var) -> u32 {
        self.terms
            .iter()
            .map(|(m, _)| m.exponent(v))
            .max()
            .unwrap_or(0)
    }

    pub fn total_degree(&self) -> u32 {
        self.terms
            .iter()
            .map(|(m, _)| m.degree())
            .max()
            .unwrap_or(0)
    }

    pub fn variables(&self) -> BTreeSet<Var> {
        self.terms
            .iter()
            .flat_map(|(m, _)| m.variables().cloned())
            .collect()
    }

    /// The largest power of each variable dividing every term.
    pub fn monomial_content(&self) -> Monomial {
        let mut it = self.terms.iter();
        let Some((first, _)) = it.next() else {
            return Monomial::one();
        };
        it.fold(
            first.clone(),
            |g, (m, _)| if g.is_one() { g } else { g.gcd(m) },
        )
    }

    /// Divides every term by a monomial known to divide all of them.
    pub fn div_monomial(&self, m: &Monomial) -> Option<Self> {
        let terms = self
            .terms
            .iter()
            .map(|(n, c)| n.div(m).map(|q| (q, c.clone())))
            .collect::<Option<Vec<_>>>()?;
        Some(Sparse { terms })
    }

    /// The coefficients as a polynomial in `v`: entry `i` multiplies `v^i`.
    /// Removing a common factor `v^i` keeps the monomial order, so each
    /// coefficient comes out sorted.
    pub fn coeffs_in(&self, v: &Var) -> Vec<Self> {
        let mut out: Vec<Self> = vec![Self::zero(); self.degree_in(v) as usize + 1];
        for (m, c) in &self.terms {
            let (e, rest) = m.split(v);
            out[e as usize].terms.push((rest, c.clone()));
        }
        if self.is_zero() {
            out.clear();
        }
        out
    }

    /// Inverse of [`Sparse::coeffs_in`].
    pub fn from_coeffs_in(v: &Var, coeffs: &[Self]) -> Self {
        let mut terms = Vec::new();
        for (i, c) in coeffs.iter().enumerate() {
            let p = Monomial::power(v.clone(), i as u32);
            terms.extend(c.terms.iter().map(|(m, d)| (m.mul(&p), d.clone())));
        }
        // Monomials are distinct (different powers of v), so only sorting is needed.
        let mut s = Sparse { terms };
        s.terms.sort_by(|a, b| b.0.cmp(&a.0));
        s
    }

    /// The coefficients with respect to the variables in `set`: grouping the
    /// terms by their power product over `set`.
    pub fn coeffs_wrt(&self, set: &BTreeSet<Var>) -> Vec<Self> {
        let mut groups: BTreeMap<Monomial, Vec<(Monomial, C)>> = BTreeMap::new();
        for (m, c) in &self.terms {
            let (inside, rest) = m.split_set(set);
            groups.entry(inside).or_default().push((rest, c.clone()));
        }
        // Each group inherits the sorted order (common factor removed).
        groups.into_values().map(|terms| Sparse { terms }).collect()
    }

    /// Substitutes the value `x` for `v`.
    pub fn eval_var(&self, v: &Var, x: &C) -> Self {
        let deg = self.degree_in(v) as usize;
        if deg == 0 {
            return self.clone();
        }
        let mut powers = Vec::with_capacity(deg + 1);
        powers.push(C::one());
        for i in 0..deg {
            let next = powers[i].mul(x);
            powers.push(next);
        }
        let terms = self.terms.iter().map(|(m, c)| {
            let (e, rest) = m.split(v);
            (rest, c.mul(&powers[e as usize]))
        });
        Self::from_terms(terms.collect())
    }

    /// Exact division: the `q` with `self == q * d`, if any.
    ///
    /// Division by leading terms in the monomial order: when `d` divides
    /// `self`, every remainder is a multiple of `d`, so its leading term is
    /// divisible by that of `d`; the first failure proves non-divisibility.
    pub fn div_exact(&self, d: &Self) -> Option<Self> {
        let (lm, lc) = d.leading()?.clone();
        if self.is_zero() {
            return Some(Self::zero());
        }
        if d.terms.len() == 1 {
            let terms = self
                .terms
                .iter()
                .map(|(m, c)| Some((m.div(&lm)?, c.div_exact(&lc)?)))
                .collect::<Option<Vec<_>>>()?;
            return Some(Sparse { terms });
        }
        if d.total_degree() > self.total_degree() {
            return None;
        }
        match Packing::for_division(&self.terms, &d.terms) {
            DivPlan::Packed(pk, cap) => {
                return packed::div_exact(&self.terms, &d.terms, &pk, cap)
                    .map(|terms| Sparse { terms });
            }
            DivPlan::NotDivisible => return None,
            DivPlan::General => {}
        }
        let mut rem: BTreeMap<Monomial, C> = self.terms.iter().cloned().collect();
        let mut quot = Vec::new();
        while let Some((m, c)) = rem.pop_last() {
            let qm = m.div(&lm)?;
            let qc = c.div_exact(&lc)?;
            for (dm, dc) in &d.terms[1..] {
                let key = dm.mul(&qm);
                let sub = dc.mul(&qc);
                subtract_term(&mut rem, key, &sub);
            }
            quot.push((qm, qc));
        }
        Some(Sparse { terms: quot })
    }
}

/// The integer polynomials the gcd works with.
pub(crate) type Z = Sparse<BigInt>;

impl Sparse<BigInt> {
    /// The gcd of the coefficients (positive; zero for the zero polynomial).
    pub fn int_content(&self) -> BigInt {
        let mut g = <BigInt as Zero>::zero();
        for (_, c) in &self.terms {
            g = g.gcd(c);
            if g.is_one() {
                break;
            }
        }
        g
    }

    /// `self` divided by its integer content, sign kept.
    pub fn int_primitive(&self) -> Self {
        let g = self.int_content();
        if Zero::is_zero(&g) || g.is_one() {
            return self.clone();
        }
        Sparse {
            terms: self
                .terms
                .iter()
                .map(|(m, c)| (m.clone(), c / &g))
                .collect(),
        }
    }

    /// Integer-primitive with a positive leading coefficient: the unit normal form.
    pub fn normalized(&self) -> Self {
        let p = self.int_primitive();
        match p.leading() {
            Some((_, c)) if c.is_negative() => p.neg(),
            _ => p,
        }
    }

    pub fn max_norm(&self) -> BigInt {
        self.terms
            .iter()
            .map(|(_, c)| c.abs())
            .max()
            .unwrap_or_default()
    }
}

/// Rational polynomial → (scale, integer polynomial) with `p = scale * z`,
/// `z` integer-primitive with a positive leading coefficient.
pub(crate) fn to_integer(p: &Sparse<Q>) -> (Q, Sparse<BigInt>) {
    let (num, den) = content_parts(p);
    if Zero::is_zero(&num) {
        return (<Q as Field>::zero(), Sparse::zero());
    }
    let negative = p.leading().is_some_and(|(_, c)| c.numer().is_negative());
    // c / (±num/den) = ±(c.numer / num) * (den / c.denom), both exact.
    let terms = p
        .terms
        .iter()
        .map(|(m, c)| {
            let z = (c.numer() / &num) * (&den / c.denom());
            (m.clone(), if negative { -z } else { z })
        })
        .collect();
    let unit = Q::new(if negative { -num } else { num }, den);
    (unit, Sparse { terms })
}

pub(crate) fn from_integer(z: &Sparse<BigInt>) -> Sparse<Q> {
    Sparse {
        terms: z
            .terms
            .iter()
            .map(|(m, c)| (m.clone(), Q::from(c.clone())))
            .collect(),
    }
}

/// The positive rational `c` with `p / c` integer and primitive: gcd of the
/// numerators over lcm of the denominators (zero for the zero polynomial).
/// The unit `u` with `p / u` in unit normal form (zero for zero).
pub(crate) fn q_unit(p: &Sparse<Q>) -> Q {
    let (num, den) = content_parts(p);
    if Zero::is_zero(&num) {
        return <Q as Field>::zero();
    }
    let negative = p.leading().is_some_and(|(_, c)| c.numer().is_negative());
    Q::new(if negative { -num } else { num }, den)
}

pub(crate) fn q_content(p: &Sparse<Q>) -> Q {
    let (num, den) = content_parts(p);
    if Zero::is_zero(&num) {
        <Q as Field>::zero()
    } else {
        Q::new(num, den)
    }
}

/// (gcd of the numerators, lcm of the denominators).
fn content_parts(p: &Sparse<Q>) -> (BigInt, BigInt) {
    let mut num = <BigInt as Zero>::zero();
    let mut den = <BigInt as One>::one();
    for (_, c) in &p.terms {
        if !num.is_one() {
            num = num.gcd(&c.numer());
        }
        if !c.denom().is_one() {
            den = den.lcm(&c.denom());
        }
    }
    (num, den)
}

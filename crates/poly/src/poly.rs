//! The dense univariate polynomial type and its coefficient-level operations.

use rotorproof_field::{Field, Q};

/// A polynomial `c₀ + c₁s + … + cₙsⁿ` over a field, coefficients low to high.
///
/// Always trimmed: the last stored coefficient is nonzero and the zero
/// polynomial stores nothing, so the derived `==` is polynomial equality.
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct Poly<F> {
    c: Vec<F>,
}

impl<F: Field> Default for Poly<F> {
    fn default() -> Self {
        Poly::zero()
    }
}

impl<F: Field> Poly<F> {
    pub fn zero() -> Self {
        Poly { c: Vec::new() }
    }

    pub fn one() -> Self {
        Poly::constant(F::one())
    }

    pub fn constant(c: F) -> Self {
        Poly::from_coeffs(vec![c])
    }

    /// The variable itself, `s`.
    pub fn x() -> Self {
        Poly::monomial(F::one(), 1)
    }

    /// `c·sᵏ`.
    pub fn monomial(c: F, k: usize) -> Self {
        if c.is_zero() {
            return Poly::zero();
        }
        let mut v = vec![F::zero(); k];
        v.push(c);
        Poly { c: v }
    }

    /// From coefficients low to high; trailing zeros are dropped.
    pub fn from_coeffs(mut c: Vec<F>) -> Self {
        while c.last().is_some_and(F::is_zero) {
            c.pop();
        }
        Poly { c }
    }

    /// The monic polynomial `Π (s − rᵢ)`, one factor per listed root.
    pub fn from_roots(roots: &[F]) -> Self {
        roots.iter().fold(Poly::one(), |acc, r| {
            acc.mul_ref(&Poly::from_coeffs(vec![-r.clone(), F::one()]))
        })
    }

    /// The image of a rational polynomial under `Q ⊂ F`.
    pub fn from_q_poly(p: &Poly<Q>) -> Self {
        p.map(F::from_q)
    }

    /// Applies `f` to every coefficient (a ring map when `f` is one).
    pub fn map<G: Field>(&self, f: impl FnMut(&F) -> G) -> Poly<G> {
        Poly::from_coeffs(self.c.iter().map(f).collect())
    }

    /// Coefficients low to high, without trailing zeros.
    pub fn coeffs(&self) -> &[F] {
        &self.c
    }

    pub fn into_coeffs(self) -> Vec<F> {
        self.c
    }

    pub fn is_zero(&self) -> bool {
        self.c.is_empty()
    }

    /// True for the zero polynomial and for nonzero constants.
    pub fn is_constant(&self) -> bool {
        self.c.len() <= 1
    }

    /// `None` for the zero polynomial, whose degree is conventionally −∞.
    pub fn degree(&self) -> Option<usize> {
        self.c.len().checked_sub(1)
    }

    pub fn leading_coeff(&self) -> Option<&F> {
        self.c.last()
    }

    /// The coefficient of `sᵏ` (zero beyond the degree).
    pub fn coeff(&self, k: usize) -> F {
        self.c.get(k).cloned().unwrap_or_else(F::zero)
    }

    pub fn is_monic(&self) -> bool {
        self.leading_coeff().is_some_and(F::is_one)
    }

    /// `self / lc(self)`; the zero polynomial stays zero.
    pub fn monic(&self) -> Self {
        match self.leading_coeff().and_then(F::inv) {
            Some(inv) => self.scale(&inv),
            None => Poly::zero(),
        }
    }

    /// `k·self`.
    pub fn scale(&self, k: &F) -> Self {
        if k.is_zero() {
            return Poly::zero();
        }
        // A nonzero scalar cannot create trailing zeros in a field.
        Poly {
            c: self.c.iter().map(|a| a.mul_ref(k)).collect(),
        }
    }

    /// `sᵏ·self`.
    pub fn mul_x_pow(&self, k: usize) -> Self {
        if self.is_zero() {
            return Poly::zero();
        }
        let mut v = vec![F::zero(); k];
        v.extend(self.c.iter().cloned());
        Poly { c: v }
    }

    pub fn add_ref(&self, rhs: &Self) -> Self {
        let n = self.c.len().max(rhs.c.len());
        Poly::from_coeffs(
            (0..n)
                .map(|i| self.coeff(i).add_ref(&rhs.coeff(i)))
                .collect(),
        )
    }

    pub fn sub_ref(&self, rhs: &Self) -> Self {
        let n = self.c.len().max(rhs.c.len());
        Poly::from_coeffs(
            (0..n)
                .map(|i| self.coeff(i).sub_ref(&rhs.coeff(i)))
                .collect(),
        )
    }

    /// Schoolbook product; degrees here are small, so no Karatsuba.
    pub fn mul_ref(&self, rhs: &Self) -> Self {
        if self.is_zero() || rhs.is_zero() {
            return Poly::zero();
        }
        let mut v = vec![F::zero(); self.c.len() + rhs.c.len() - 1];
        for (i, a) in self.c.iter().enumerate() {
            if a.is_zero() {
                continue;
            }
            for (j, b) in rhs.c.iter().enumerate() {
                v[i + j] = v[i + j].add_ref(&a.mul_ref(b));
            }
        }
        // The leading product of two nonzero field elements is nonzero.
        Poly { c: v }
    }

    pub fn neg_ref(&self) -> Self {
        Poly {
            c: self.c.iter().map(|a| -a.clone()).collect(),
        }
    }

    /// `selfᵉ` by repeated squaring (`self⁰ = 1`, also for zero).
    pub fn pow(&self, e: u32) -> Self {
        rotorproof_field::pow_by_squaring(self, e, Poly::one(), Self::mul_ref)
    }

    /// The formal derivative (exact: the field has characteristic zero).
    pub fn derivative(&self) -> Self {
        Poly::from_coeffs(
            self.c
                .iter()
                .enumerate()
                .skip(1)
                .map(|(k, a)| a.mul_ref(&F::from_i64(k as i64)))
                .collect(),
        )
    }

    /// `self(x)` by Horner's rule.
    pub fn eval(&self, x: &F) -> F {
        self.c
            .iter()
            .rev()
            .fold(F::zero(), |acc, a| acc.mul_ref(x).add_ref(a))
    }

    /// `self(q(s))`, Horner's rule over polynomials.
    pub fn compose(&self, q: &Self) -> Self {
        self.c.iter().rev().fold(Poly::zero(), |acc, a| {
            acc.mul_ref(q).add_ref(&Poly::constant(a.clone()))
        })
    }

    /// Same as [`Poly::compose`]: evaluation at a polynomial.
    pub fn eval_poly(&self, q: &Self) -> Self {
        self.compose(q)
    }

    /// `self(s + a)`, by Horner's rule with the linear factor (O(n²) field ops).
    pub fn taylor_shift(&self, a: &F) -> Self {
        let n = self.c.len();
        let mut v: Vec<F> = Vec::with_capacity(n);
        // Invariant: v holds the partial Horner value in the shifted variable.
        for coef in self.c.iter().rev() {
            // v ← v·(s + a) + coef
            let mut next = vec![F::zero(); v.len() + 1];
            for (i, b) in v.iter().enumerate() {
                next[i + 1] = next[i + 1].add_ref(b);
                next[i] = next[i].add_ref(&b.mul_ref(a));
            }
            next[0] = next[0].add_ref(coef);
            v = next;
        }
        Poly::from_coeffs(v)
    }

    /// `self(−s)`: mirrors the roots through the origin.
    pub fn reflect(&self) -> Self {
        Poly {
            c: self
                .c
                .iter()
                .enumerate()
                .map(|(k, a)| if k % 2 == 1 { -a.clone() } else { a.clone() })
                .collect(),
        }
    }
}

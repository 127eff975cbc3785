//! Division with remainder and everything built on it: gcd, Bézout
//! coefficients, square-free parts. F[s] is Euclidean, so all of it is exact.

use crate::Poly;
use rotorproof_field::Field;

impl<F: Field> Poly<F> {
    /// `(q, r)` with `self = q·d + r` and `deg r < deg d`; `None` when `d = 0`.
    pub fn div_rem(&self, d: &Self) -> Option<(Self, Self)> {
        let lc_inv = d
            .leading_coeff()?
            .inv()
            .expect("a trimmed leading coefficient is nonzero");
        let dn = d.coeffs().len() - 1;
        let mut r: Vec<F> = self.coeffs().to_vec();
        if r.len() <= dn {
            return Some((Poly::zero(), self.clone()));
        }
        let mut q = vec![F::zero(); r.len() - dn];
        // Cancel the top coefficient of r one degree at a time.
        for k in (0..q.len()).rev() {
            let t = r[k + dn].mul_ref(&lc_inv);
            if t.is_zero() {
                continue;
            }
            for (j, dj) in d.coeffs().iter().enumerate() {
                r[k + j] = r[k + j].sub_ref(&t.mul_ref(dj));
            }
            q[k] = t;
        }
        // The cancelled top entries are exactly zero; from_coeffs trims them.
        r.truncate(dn);
        Some((Poly::from_coeffs(q), Poly::from_coeffs(r)))
    }

    /// `self / d` when `d` divides `self` exactly; `None` otherwise (or for `d = 0`).
    pub fn div_exact(&self, d: &Self) -> Option<Self> {
        let (q, r) = self.div_rem(d)?;
        r.is_zero().then_some(q)
    }

    /// True when `d` divides `self` (every polynomial divides 0, only 0 divides by 0).
    pub fn is_divisible_by(&self, d: &Self) -> bool {
        if d.is_zero() {
            return self.is_zero();
        }
        self.div_exact(d).is_some()
    }

    /// The monic greatest common divisor; `gcd(0, 0) = 0`.
    ///
    /// Remainders are made monic at each step, which keeps coefficient growth
    /// down over Q and is harmless over any field.
    pub fn gcd(&self, other: &Self) -> Self {
        let (mut a, mut b) = (self.monic(), other.monic());
        while !b.is_zero() {
            let (_, r) = a.div_rem(&b).expect("b is nonzero inside the loop");
            a = b;
            b = r.monic();
        }
        a
    }

    /// `(g, u, v)` with `u·self + v·other = g = gcd(self, other)`, `g` monic
    /// (or all zero when both inputs are zero).
    pub fn extended_gcd(&self, other: &Self) -> (Self, Self, Self) {
        // Invariant: r0 = u0·self + v0·other and r1 = u1·self + v1·other.
        let (mut r0, mut r1) = (self.clone(), other.clone());
        let (mut u0, mut u1) = (Poly::one(), Poly::zero());
        let (mut v0, mut v1) = (Poly::zero(), Poly::one());
        while !r1.is_zero() {
            let (q, r) = r0.div_rem(&r1).expect("r1 is nonzero inside the loop");
            let u = u0.sub_ref(&q.mul_ref(&u1));
            let v = v0.sub_ref(&q.mul_ref(&v1));
            (r0, r1) = (r1, r);
            (u0, u1) = (u1, u);
            (v0, v1) = (v1, v);
        }
        match r0.leading_coeff().and_then(F::inv) {
            Some(k) => (r0.scale(&k), u0.scale(&k), v0.scale(&k)),
            None => (Poly::zero(), Poly::zero(), Poly::zero()),
        }
    }

    /// The monic polynomial with the same roots, each simple: `p / gcd(p, p')`.
    /// Zero for zero, one for a nonzero constant.
    pub fn square_free_part(&self) -> Self {
        if self.is_zero() {
            return Poly::zero();
        }
        let g = self.gcd(&self.derivative());
        self.div_exact(&g)
            .expect("the gcd divides its operand")
            .monic()
    }

    /// True when no root is repeated (`gcd(p, p') = 1`); false for zero.
    pub fn is_square_free(&self) -> bool {
        !self.is_zero() && self.gcd(&self.derivative()).degree() == Some(0)
    }

    /// Yun's square-free factorisation: monic, pairwise coprime, square-free
    /// `fᵢ` with multiplicities `mᵢ` (increasing) such that
    /// `self = lc(self)·Π fᵢ^mᵢ`. Empty for constants and zero.
    pub fn square_free_decomposition(&self) -> Vec<(Self, usize)> {
        if self.is_constant() {
            return Vec::new();
        }
        let d = self.derivative();
        let a0 = self.gcd(&d);
        let mut b = self.div_exact(&a0).expect("gcd divides p");
        let c = d.div_exact(&a0).expect("gcd divides p'");
        let mut dd = c.sub_ref(&b.derivative());
        let mut out = Vec::new();
        let mut i = 1;
        // Yun: bᵢ is the product of the factors of multiplicity ≥ i.
        while !b.is_constant() {
            let a = b.gcd(&dd);
            let nb = b.div_exact(&a).expect("gcd divides b");
            let nc = dd.div_exact(&a).expect("gcd divides d");
            if !a.is_constant() {
                out.push((a, i));
            }
            dd = nc.sub_ref(&nb.derivative());
            b = nb;
            i += 1;
        }
        out
    }
}

//! The field of rational functions F(s), kept in lowest terms.

use crate::Poly;
use rotorproof_field::{Field, Q};
use std::fmt;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A rational function `num/den` over `F`, canonical: `gcd(num, den) = 1`,
/// `den` monic, and zero is `0/1`. Canonical form is unique, so the derived
/// `==` is equality of functions.
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct RatFn<F> {
    num: Poly<F>,
    den: Poly<F>,
}

impl<F: Field> RatFn<F> {
    /// `num/den` in lowest terms; `None` when `den = 0`.
    pub fn new(num: Poly<F>, den: Poly<F>) -> Option<Self> {
        (!den.is_zero()).then(|| Self::reduce(num, den))
    }

    /// Caller guarantees `den ≠ 0`.
    fn reduce(num: Poly<F>, den: Poly<F>) -> Self {
        let g = num.gcd(&den);
        let n = num.div_exact(&g).expect("the gcd divides the numerator");
        let d = den.div_exact(&g).expect("the gcd divides the denominator");
        let k = d
            .leading_coeff()
            .and_then(F::inv)
            .expect("a nonzero denominator stays nonzero after removing a common factor");
        RatFn {
            num: n.scale(&k),
            den: d.scale(&k),
        }
    }

    pub fn from_poly(p: Poly<F>) -> Self {
        RatFn {
            num: p,
            den: Poly::one(),
        }
    }

    pub fn constant(c: F) -> Self {
        Self::from_poly(Poly::constant(c))
    }

    /// The variable `s` as a rational function.
    pub fn x() -> Self {
        Self::from_poly(Poly::x())
    }

    pub fn numer(&self) -> &Poly<F> {
        &self.num
    }

    /// Monic.
    pub fn denom(&self) -> &Poly<F> {
        &self.den
    }

    pub fn into_parts(self) -> (Poly<F>, Poly<F>) {
        (self.num, self.den)
    }

    /// True when the denominator is 1.
    pub fn is_polynomial(&self) -> bool {
        self.den.is_constant()
    }

    /// `r(x)`; `None` at a pole. In lowest terms a zero of the denominator is
    /// never a zero of the numerator, so there are no removable singularities.
    pub fn eval(&self, x: &F) -> Option<F> {
        self.num.eval(x).checked_div(&self.den.eval(x))
    }

    /// `deg den − deg num`; `None` for the zero function.
    pub fn relative_degree(&self) -> Option<i64> {
        let n = self.num.degree()? as i64;
        let d = self.den.degree().expect("the denominator is nonzero") as i64;
        Some(d - n)
    }

    /// `lc(num)/lc(den)` (= `lc(num)`, the denominator being monic); `None` for zero.
    pub fn leading_ratio(&self) -> Option<F> {
        let d = self
            .den
            .leading_coeff()
            .expect("the denominator is nonzero");
        self.num.leading_coeff()?.checked_div(d)
    }

    /// The high-frequency gain `lim_{s→∞} s^ρ·r(s)` with ρ the relative
    /// degree: the entries interactor matrices are built from. `None` for zero.
    pub fn high_frequency_coeff(&self) -> Option<F> {
        self.leading_ratio()
    }

    /// `lim_{s→∞} sᵏ·r(s)`: zero when `k` is below the relative degree, the
    /// leading ratio when equal, `None` when the limit diverges.
    pub fn limit_at_infinity(&self, k: i64) -> Option<F> {
        let Some(rho) = self.relative_degree() else {
            return Some(F::zero());
        };
        match k.cmp(&rho) {
            std::cmp::Ordering::Less => Some(F::zero()),
            std::cmp::Ordering::Equal => self.leading_ratio(),
            std::cmp::Ordering::Greater => None,
        }
    }

    /// `deg num ≤ deg den` (zero is proper).
    pub fn is_proper(&self) -> bool {
        self.relative_degree().is_none_or(|r| r >= 0)
    }

    /// `deg num < deg den` (zero is strictly proper).
    pub fn is_strictly_proper(&self) -> bool {
        self.relative_degree().is_none_or(|r| r > 0)
    }

    /// `deg num = deg den`, i.e. proper with an invertible value at infinity.
    pub fn is_biproper(&self) -> bool {
        self.relative_degree() == Some(0)
    }

    /// `(num'·den − num·den')/den²`.
    pub fn derivative(&self) -> Self {
        let n = self
            .num
            .derivative()
            .mul_ref(&self.den)
            .sub_ref(&self.num.mul_ref(&self.den.derivative()));
        Self::reduce(n, self.den.mul_ref(&self.den))
    }

    /// Formats with the given variable name instead of `s`.
    pub fn display_with<'a>(&'a self, var: &'a str) -> RatFnDisplay<'a, F> {
        RatFnDisplay { r: self, var }
    }

    fn add_impl(&self, rhs: &Self) -> Self {
        // a/b + c/d over the lcm b·(d/g): keeps the intermediate degrees low.
        let g = self.den.gcd(&rhs.den);
        let b1 = self.den.div_exact(&g).expect("gcd divides b");
        let d1 = rhs.den.div_exact(&g).expect("gcd divides d");
        let num = self.num.mul_ref(&d1).add_ref(&rhs.num.mul_ref(&b1));
        Self::reduce(num, self.den.mul_ref(&d1))
    }

    fn sub_impl(&self, rhs: &Self) -> Self {
        self.add_impl(&rhs.neg_impl())
    }

    fn neg_impl(&self) -> Self {
        RatFn {
            num: self.num.neg_ref(),
            den: self.den.clone(),
        }
    }

    fn mul_impl(&self, rhs: &Self) -> Self {
        if self.is_zero() || rhs.is_zero() {
            return Self::zero();
        }
        // Cross-cancel: with both inputs in lowest terms the result already is,
        // and quotients of monic polynomials by monic gcds stay monic.
        let g1 = self.num.gcd(&rhs.den);
        let g2 = rhs.num.gcd(&self.den);
        let a = self.num.div_exact(&g1).expect("gcd divides");
        let d = rhs.den.div_exact(&g1).expect("gcd divides");
        let c = rhs.num.div_exact(&g2).expect("gcd divides");
        let b = self.den.div_exact(&g2).expect("gcd divides");
        RatFn {
            num: a.mul_ref(&c),
            den: b.mul_ref(&d),
        }
    }

    fn inv_impl(&self) -> Option<Self> {
        let k = self
            .num
            .leading_coeff()?
            .inv()
            .expect("a trimmed leading coefficient is nonzero");
        Some(RatFn {
            num: self.den.scale(&k),
            den: self.num.scale(&k),
        })
    }
}

impl<F: Field> Field for RatFn<F> {
    fn zero() -> Self {
        Self::from_poly(Poly::zero())
    }
    fn one() -> Self {
        Self::from_poly(Poly::one())
    }
    fn is_zero(&self) -> bool {
        self.num.is_zero()
    }
    fn from_q(q: &Q) -> Self {
        Self::constant(F::from_q(q))
    }
    fn inv(&self) -> Option<Self> {
        self.inv_impl()
    }
    fn add_ref(&self, rhs: &Self) -> Self {
        self.add_impl(rhs)
    }
    fn sub_ref(&self, rhs: &Self) -> Self {
        self.sub_impl(rhs)
    }
    fn mul_ref(&self, rhs: &Self) -> Self {
        self.mul_impl(rhs)
    }
}

impl<F: Field> Default for RatFn<F> {
    fn default() -> Self {
        Self::zero()
    }
}

impl<F: Field> From<Poly<F>> for RatFn<F> {
    fn from(p: Poly<F>) -> Self {
        Self::from_poly(p)
    }
}

/// Division by the zero function panics, as the [`Field`] contract says; use
/// [`Field::checked_div`] when the divisor comes from data.
fn div_impl<F: Field>(a: &RatFn<F>, b: &RatFn<F>) -> RatFn<F> {
    a.mul_impl(&b.inv_impl().expect("RatFn: division by the zero function"))
}

macro_rules! forward_binop {
    ($tr:ident, $m:ident, $f:expr) => {
        impl<F: Field> $tr for RatFn<F> {
            type Output = RatFn<F>;
            fn $m(self, rhs: RatFn<F>) -> RatFn<F> {
                $f(&self, &rhs)
            }
        }
        impl<'a, F: Field> $tr<&'a RatFn<F>> for &'a RatFn<F> {
            type Output = RatFn<F>;
            fn $m(self, rhs: &'a RatFn<F>) -> RatFn<F> {
                $f(self, rhs)
            }
        }
        impl<'a, F: Field> $tr<&'a RatFn<F>> for RatFn<F> {
            type Output = RatFn<F>;
            fn $m(self, rhs: &'a RatFn<F>) -> RatFn<F> {
                $f(&self, rhs)
            }
        }
        impl<'a, F: Field> $tr<RatFn<F>> for &'a RatFn<F> {
            type Output = RatFn<F>;
            fn $m(self, rhs: RatFn<F>) -> RatFn<F> {
                $f(self, &rhs)
            }
        }
    };
}
forward_binop!(Add, add, RatFn::add_impl);
forward_binop!(Sub, sub, RatFn::sub_impl);
forward_binop!(Mul, mul, RatFn::mul_impl);
forward_binop!(Div, div, div_impl);

impl<F: Field> Neg for RatFn<F> {
    type Output = RatFn<F>;
    fn neg(self) -> RatFn<F> {
        self.neg_impl()
    }
}

impl<F: Field> Neg for &RatFn<F> {
    type Output = RatFn<F>;
    fn neg(self) -> RatFn<F> {
        self.neg_impl()
    }
}

/// `Display` adapter returned by [`RatFn::display_with`].
pub struct RatFnDisplay<'a, F> {
    r: &'a RatFn<F>,
    var: &'a str,
}

impl<F: Field> fmt::Display for RatFnDisplay<'_, F> {
    /// `(s + 2)/(s^2 + 3s + 1)`; a polynomial prints without a denominator.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let num = self.r.num.display_with(self.var).to_string();
        if self.r.is_polynomial() {
            return write!(f, "{num}");
        }
        let den = self.r.den.display_with(self.var).to_string();
        let wrap = |s: &str, extra: bool| {
            if s.contains(' ') || extra {
                format!("({s})")
            } else {
                s.to_string()
            }
        };
        let den_extra = den.contains('^') || den.contains('(');
        write!(f, "{}/{}", wrap(&num, false), wrap(&den, den_extra))
    }
}

impl<F: Field> fmt::Display for RatFn<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&self.display_with("s"), f)
    }
}

impl<F: Field> fmt::Debug for RatFn<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

//! Arbitrary-precision rationals.

use crate::{Field, OrderedField, Sign};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::fmt;
use std::ops::{Add, Div, Mul, Neg, Sub};
use std::str::FromStr;

/// A rational number, always reduced with a positive denominator.
#[derive(Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct Q(BigRational);

/// Why a string is not an exact rational.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseRationalError(pub String);

impl fmt::Display for ParseRationalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.0)
    }
}

impl std::error::Error for ParseRationalError {}

impl Q {
    pub fn new(num: impl Into<BigInt>, den: impl Into<BigInt>) -> Q {
        let den = den.into();
        assert!(!den.is_zero(), "Q::new: zero denominator");
        Q(BigRational::new(num.into(), den))
    }

    pub fn from_big(r: BigRational) -> Q {
        Q(r)
    }

    pub fn as_big(&self) -> &BigRational {
        &self.0
    }

    pub fn numer(&self) -> &BigInt {
        self.0.numer()
    }

    pub fn denom(&self) -> &BigInt {
        self.0.denom()
    }

    pub fn is_integer(&self) -> bool {
        self.0.is_integer()
    }

    /// The largest integer not above `self`.
    pub fn floor(&self) -> BigInt {
        self.0.floor().to_integer()
    }

    /// The exact value of a finite double (every finite double is a dyadic rational).
    pub fn from_f64_exact(x: f64) -> Option<Q> {
        BigRational::from_float(x).map(Q)
    }

    /// Parses an exact decimal or fraction: "3", "-0.225", "1.5e-3", "9/40".
    /// Decimals are read exactly ("0.1" is 1/10), never through a double.
    pub fn parse(s: &str) -> Result<Q, ParseRationalError> {
        let t = s.trim();
        let bad = |why: &str| ParseRationalError(format!("'{s}' is not an exact number: {why}"));
        if t.is_empty() {
            return Err(bad("empty"));
        }
        if let Some((n, d)) = t.split_once('/') {
            let n = Q::parse(n)?;
            let d = Q::parse(d)?;
            if d.is_zero() {
                return Err(bad("zero denominator"));
            }
            return Ok(n / d);
        }
        let (mantissa, exp) = match t.find(['e', 'E']) {
            Some(i) => {
                let e: i32 = t[i + 1..].parse().map_err(|_| bad("bad exponent"))?;
                if e.unsigned_abs() > 4096 {
                    return Err(bad("exponent out of range"));
                }
                (&t[..i], e)
            }
            None => (t, 0),
        };
        let (neg, digits) = match mantissa.strip_prefix('-') {
            Some(rest) => (true, rest),
            None => (false, mantissa.strip_prefix('+').unwrap_or(mantissa)),
        };
        let (int_part, frac_part) = digits.split_once('.').unwrap_or((digits, ""));
        if int_part.is_empty() && frac_part.is_empty() {
            return Err(bad("no digits"));
        }
        if !int_part.chars().chain(frac_part.chars()).all(|c| c.is_ascii_digit()) {
            return Err(bad("unexpected character"));
        }
        let all: String = format!("{int_part}{frac_part}");
        let n = BigInt::from_str(if all.is_empty() { "0" } else { &all })
            .map_err(|_| bad("bad digits"))?;
        let scale = exp - frac_part.len() as i32;
        let ten = BigInt::from(10);
        let mut q = BigRational::from_integer(n);
        if scale >= 0 {
            q *= BigRational::from_integer(num_traits::pow(ten, scale as usize));
        } else {
            q /= BigRational::from_integer(num_traits::pow(ten, (-scale) as usize));
        }
        Ok(Q(if neg { -q } else { q }))
    }
}

impl Q {
    /// The exact decimal expansion ("9.8", "-0.0025") when the denominator
    /// has no prime factors but 2 and 5; otherwise the fraction ("1/3").
    pub fn to_decimal_string(&self) -> String {
        let den = self.0.denom().clone();
        let (mut rest, mut digits) = (den.clone(), 0u32);
        let (two, five) = (BigInt::from(2), BigInt::from(5));
        let zero = BigInt::zero();
        for p in [&two, &five] {
            let mut count = 0;
            while (&rest % p) == zero {
                rest /= p;
                count += 1;
            }
            digits = digits.max(count);
        }
        if !rest.is_one() || digits == 0 {
            return self.to_string();
        }
        let scaled = (self.0.clone() * BigRational::from_integer(num_traits::pow(BigInt::from(10), digits as usize))).to_integer();
        let neg = scaled.is_negative();
        let text = scaled.abs().to_string();
        let width = digits as usize + 1;
        let padded = format!("{text:0>width$}");
        let (int, frac) = padded.split_at(padded.len() - digits as usize);
        format!("{}{int}.{frac}", if neg { "-" } else { "" })
    }
}

impl FromStr for Q {
    type Err = ParseRationalError;
    fn from_str(s: &str) -> Result<Q, ParseRationalError> {
        Q::parse(s)
    }
}

impl From<i64> for Q {
    fn from(n: i64) -> Q {
        Q(BigRational::from_integer(n.into()))
    }
}

impl From<i32> for Q {
    fn from(n: i32) -> Q {
        Q::from(n as i64)
    }
}

impl From<BigInt> for Q {
    fn from(n: BigInt) -> Q {
        Q(BigRational::from_integer(n))
    }
}

impl fmt::Display for Q {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.0.is_integer() {
            write!(f, "{}", self.0.numer())
        } else {
            write!(f, "{}/{}", self.0.numer(), self.0.denom())
        }
    }
}

impl fmt::Debug for Q {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

macro_rules! forward_binop {
    ($tr:ident, $m:ident) => {
        impl $tr for Q {
            type Output = Q;
            fn $m(self, rhs: Q) -> Q {
                Q(self.0.$m(rhs.0))
            }
        }
        impl<'a> $tr<&'a Q> for &'a Q {
            type Output = Q;
            fn $m(self, rhs: &'a Q) -> Q {
                Q((&self.0).$m(&rhs.0))
            }
        }
        impl<'a> $tr<&'a Q> for Q {
            type Output = Q;
            fn $m(self, rhs: &'a Q) -> Q {
                Q(self.0.$m(&rhs.0))
            }
        }
        impl<'a> $tr<Q> for &'a Q {
            type Output = Q;
            fn $m(self, rhs: Q) -> Q {
                Q((&self.0).$m(rhs.0))
            }
        }
    };
}
forward_binop!(Add, add);
forward_binop!(Sub, sub);
forward_binop!(Mul, mul);
forward_binop!(Div, div);

impl Neg for Q {
    type Output = Q;
    fn neg(self) -> Q {
        Q(-self.0)
    }
}

impl Field for Q {
    fn zero() -> Q {
        Q(BigRational::zero())
    }
    fn one() -> Q {
        Q(BigRational::one())
    }
    fn is_zero(&self) -> bool {
        self.0.is_zero()
    }
    fn is_one(&self) -> bool {
        self.0.is_one()
    }
    fn from_q(q: &Q) -> Q {
        q.clone()
    }
    fn inv(&self) -> Option<Q> {
        (!self.is_zero()).then(|| Q(self.0.recip()))
    }
    fn add_ref(&self, rhs: &Q) -> Q {
        self + rhs
    }
    fn sub_ref(&self, rhs: &Q) -> Q {
        self - rhs
    }
    fn mul_ref(&self, rhs: &Q) -> Q {
        self * rhs
    }
}

impl OrderedField for Q {
    fn sign(&self) -> Sign {
        if self.0.is_zero() {
            Sign::Zero
        } else if self.0.is_positive() {
            Sign::Positive
        } else {
            Sign::Negative
        }
    }
    fn to_f64(&self) -> f64 {
        self.0.to_f64().unwrap_or(f64::NAN)
    }
}

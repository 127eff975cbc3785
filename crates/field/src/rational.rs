//! Arbitrary-precision rationals with a small-integer fast path.
//!
//! A value whose reduced numerator and denominator fit in i64 is always stored
//! as `Small` (arithmetic in i128, no allocation); any other as `Big`. The
//! representation is canonical, so derived equality and hashing are equality
//! and hashing of values. The bench `crates/field/benches/rational.rs` measures
//! what this buys over plain `BigRational`.

use crate::{Field, OrderedField, Sign};
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::cmp::Ordering;
use std::fmt;
use std::hash::{Hash, Hasher};
use std::ops::{Add, Div, Mul, Neg, Sub};
use std::str::FromStr;

#[derive(Clone)]
enum Repr {
    /// numerator, denominator > 0, coprime.
    Small(i64, i64),
    /// Never a value that fits `Small`. Boxed so that a `Q` is 24 bytes:
    /// exact values are mostly small, and tables of them are large.
    Big(Box<BigRational>),
}

/// A rational number, always reduced with a positive denominator.
#[derive(Clone)]
pub struct Q(Repr);

/// Why a string is not an exact rational.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseRationalError(pub String);

/// Bounds on the text of one exact number, so that reading it (and every
/// computation with it) stays cheap: the total length, the significant digits
/// of a mantissa (numerator and denominator each), and the decimal exponent.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NumberLimits {
    pub max_len: usize,
    pub max_digits: usize,
    pub max_exponent: u32,
}

impl NumberLimits {
    /// Every number a user writes (model files, scenarios, command-line flags):
    /// generous for real airframes (masses, inertias and coefficients written
    /// to 40 significant digits, scaled by up to 10^±30).
    pub const INPUT: NumberLimits = NumberLimits {
        max_len: 60,
        max_digits: 40,
        max_exponent: 30,
    };
    /// The default of [`Q::parse`] (certificates, claims, internal text): large
    /// but finite, so no text can ask for an unbounded power of ten.
    pub const DEFAULT: NumberLimits = NumberLimits {
        max_len: 4096,
        max_digits: 4096,
        max_exponent: 4096,
    };
}

/// An unsigned-or-signed decimal "-12.5e3" (no '/') within `limits`.
fn decimal(t: &str, limits: &NumberLimits) -> Result<BigRational, String> {
    if t.is_empty() {
        return Err("empty".into());
    }
    let (mantissa, exp) = match t.find(['e', 'E']) {
        Some(i) => {
            let e: i32 = t[i + 1..].parse().map_err(|_| "bad exponent".to_string())?;
            if e.unsigned_abs() > limits.max_exponent {
                return Err(format!("exponent beyond ±{}", limits.max_exponent));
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
        return Err("no digits".into());
    }
    if !int_part
        .bytes()
        .chain(frac_part.bytes())
        .all(|c| c.is_ascii_digit())
    {
        return Err("unexpected character".into());
    }
    let all = format!("{int_part}{frac_part}");
    let significant = all.trim_start_matches('0');
    if significant.len() > limits.max_digits {
        return Err(format!(
            "more than {} significant digits",
            limits.max_digits
        ));
    }
    let n = BigInt::from_str(if significant.is_empty() {
        "0"
    } else {
        significant
    })
    .map_err(|_| "bad digits".to_string())?;
    // |scale| ≤ max_exponent + max_len: bounded by the checks above.
    let scale = exp as i64 - frac_part.len() as i64;
    let power = BigRational::from_integer(num_traits::pow(
        BigInt::from(10),
        scale.unsigned_abs() as usize,
    ));
    let q = BigRational::from_integer(n);
    let q = if scale >= 0 { q * power } else { q / power };
    Ok(if neg { -q } else { q })
}

impl fmt::Display for ParseRationalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.0)
    }
}

impl std::error::Error for ParseRationalError {}

/// Binary gcd, written once for both widths: most reductions of the small
/// fast path fit 64 bits, where shifts and subtractions are several times
/// cheaper than in 128.
macro_rules! binary_gcd {
    ($name:ident, $t:ty) => {
        fn $name(mut a: $t, mut b: $t) -> $t {
            if a == 0 {
                return b;
            }
            if b == 0 {
                return a;
            }
            let shift = (a | b).trailing_zeros();
            a >>= a.trailing_zeros();
            loop {
                b >>= b.trailing_zeros();
                if a > b {
                    std::mem::swap(&mut a, &mut b);
                }
                b -= a;
                if b == 0 {
                    return a << shift;
                }
            }
        }
    };
}

binary_gcd!(gcd_u64, u64);
binary_gcd!(gcd_u128, u128);

/// |n|/|d| reduced, in 64-bit arithmetic when both fit (no 128-bit division).
fn reduce_u128(n: u128, d: u128) -> (u128, u128) {
    if n <= u64::MAX as u128 && d <= u64::MAX as u128 {
        let (n, d) = (n as u64, d as u64);
        let g = gcd_u64(n, d);
        return if g == 1 {
            (n as u128, d as u128)
        } else {
            ((n / g) as u128, (d / g) as u128)
        };
    }
    let g = gcd_u128(n, d);
    if g == 1 { (n, d) } else { (n / g, d / g) }
}

impl Q {
    /// n/d from i128 parts (d ≠ 0), reduced, small when it fits.
    fn from_i128(n: i128, d: i128) -> Q {
        debug_assert!(d != 0);
        let negative = (n < 0) != (d < 0);
        let (n, d) = reduce_u128(n.unsigned_abs(), d.unsigned_abs());
        // i64 holds −2^63 but not 2^63: the canonical Small range, exactly.
        let fits = if negative {
            n <= 1 << 63
        } else {
            n <= i64::MAX as u128
        };
        if fits && d <= i64::MAX as u128 {
            let n = if negative {
                (n as i128).wrapping_neg() as i64
            } else {
                n as i64
            };
            return Q(Repr::Small(n, d as i64));
        }
        let n = BigInt::from(n);
        let n = if negative { -n } else { n };
        Q(Repr::Big(Box::new(BigRational::new_raw(
            n,
            BigInt::from(d),
        ))))
    }

    /// The canonical form of a reduced big rational.
    pub fn from_big(r: BigRational) -> Q {
        match (r.numer().to_i64(), r.denom().to_i64()) {
            (Some(n), Some(d)) => Q(Repr::Small(n, d)),
            _ => Q(Repr::Big(Box::new(r))),
        }
    }

    pub fn new(num: impl Into<BigInt>, den: impl Into<BigInt>) -> Q {
        let den = den.into();
        assert!(!den.is_zero(), "Q::new: zero denominator");
        Q::from_big(BigRational::new(num.into(), den))
    }

    pub fn to_big(&self) -> BigRational {
        match &self.0 {
            Repr::Small(n, d) => BigRational::new_raw((*n).into(), (*d).into()),
            Repr::Big(r) => (**r).clone(),
        }
    }

    pub fn numer(&self) -> BigInt {
        match &self.0 {
            Repr::Small(n, _) => (*n).into(),
            Repr::Big(r) => r.numer().clone(),
        }
    }

    pub fn denom(&self) -> BigInt {
        match &self.0 {
            Repr::Small(_, d) => (*d).into(),
            Repr::Big(r) => r.denom().clone(),
        }
    }

    /// An interval enclosing the rational: exact for 0 and for integers
    /// below 2^53; otherwise the nearest double two ulps outwards (a small
    /// value divides two exact doubles, rounding once; a big one converts
    /// through num-rational, whose error is below an ulp).
    pub fn to_interval(&self) -> crate::Interval {
        use crate::Interval;
        match &self.0 {
            Repr::Small(n, 1) if n.unsigned_abs() < 1 << 53 => Interval::point(*n as f64),
            _ => {
                let x = OrderedField::to_f64(self);
                if x.is_finite() {
                    Interval::around(x, 2)
                } else {
                    Interval::ENTIRE
                }
            }
        }
    }

    /// Numerator and denominator both fit 64 bits (the fast path's values).
    pub fn is_small(&self) -> bool {
        matches!(self.0, Repr::Small(..))
    }

    /// Bits of the numerator's magnitude plus bits of the denominator: how
    /// long the value's text is, within a factor (0 is 1 bit).
    pub fn size_bits(&self) -> u64 {
        match &self.0 {
            Repr::Small(n, d) => {
                u64::from(64 - n.unsigned_abs().leading_zeros()) + u64::from(64 - d.leading_zeros())
            }
            Repr::Big(r) => r.numer().bits() + r.denom().bits(),
        }
    }

    pub fn is_integer(&self) -> bool {
        match &self.0 {
            Repr::Small(_, d) => *d == 1,
            Repr::Big(r) => r.is_integer(),
        }
    }

    /// The largest integer not above `self`.
    pub fn floor(&self) -> BigInt {
        match &self.0 {
            Repr::Small(n, d) => n.div_floor(d).into(),
            Repr::Big(r) => r.floor().to_integer(),
        }
    }

    /// The exact value of a finite double (every finite double is a dyadic rational).
    pub fn from_f64_exact(x: f64) -> Option<Q> {
        BigRational::from_float(x).map(Q::from_big)
    }

    /// Parses an exact decimal or fraction: "3", "-0.225", "1.5e-3", "9/40",
    /// within the generous [`NumberLimits::DEFAULT`]. Decimals are read exactly
    /// ("0.1" is 1/10), never through a double.
    pub fn parse(s: &str) -> Result<Q, ParseRationalError> {
        Q::parse_within(s, &NumberLimits::DEFAULT)
    }

    /// [`Q::parse`] with the text bounded by `limits`, checked before any
    /// arithmetic, so no accepted text costs more than a few hundred digits.
    pub fn parse_within(s: &str, limits: &NumberLimits) -> Result<Q, ParseRationalError> {
        let bad = |why: String| {
            ParseRationalError(format!("{} is not an exact number: {why}", crate::quote(s)))
        };
        let t = s.trim();
        if t.len() > limits.max_len {
            return Err(bad(format!("longer than {} characters", limits.max_len)));
        }
        let mut halves = t.split('/');
        let (n, d) = (halves.next().unwrap_or(""), halves.next());
        if halves.next().is_some() {
            return Err(bad("more than one '/'".into()));
        }
        let n = decimal(n.trim(), limits).map_err(bad)?;
        let Some(d) = d else {
            return Ok(Q::from_big(n));
        };
        let d = decimal(d.trim(), limits).map_err(|why| bad(format!("denominator: {why}")))?;
        if d.is_zero() {
            return Err(bad("zero denominator".into()));
        }
        Ok(Q::from_big(n / d))
    }

    /// The exact decimal expansion ("9.8", "-0.0025") when the denominator
    /// has no prime factors but 2 and 5; otherwise the fraction ("1/3").
    pub fn to_decimal_string(&self) -> String {
        let mut rest = self.denom();
        let mut digits = 0u32;
        for p in [BigInt::from(2), BigInt::from(5)] {
            let mut count = 0;
            while (&rest % &p).is_zero() {
                rest /= &p;
                count += 1;
            }
            digits = digits.max(count);
        }
        if !rest.is_one() || digits == 0 {
            return self.to_string();
        }
        let scaled = (self.to_big()
            * BigRational::from_integer(num_traits::pow(BigInt::from(10), digits as usize)))
        .to_integer();
        let text = scaled.abs().to_string();
        let width = digits as usize + 1;
        let padded = format!("{text:0>width$}");
        let (int, frac) = padded.split_at(padded.len() - digits as usize);
        format!(
            "{}{int}.{frac}",
            if scaled.is_negative() { "-" } else { "" }
        )
    }

    fn add_impl(&self, rhs: &Q) -> Q {
        match (&self.0, &rhs.0) {
            (Repr::Small(0, _), _) => rhs.clone(),
            (_, Repr::Small(0, _)) => self.clone(),
            (Repr::Small(a, b), Repr::Small(c, d)) => {
                if b == d {
                    Q::from_i128(*a as i128 + *c as i128, *b as i128)
                } else {
                    Q::from_i128(
                        *a as i128 * *d as i128 + *c as i128 * *b as i128,
                        *b as i128 * *d as i128,
                    )
                }
            }
            _ => Q::from_big(self.to_big() + rhs.to_big()),
        }
    }

    fn mul_impl(&self, rhs: &Q) -> Q {
        match (&self.0, &rhs.0) {
            (Repr::Small(0, _), _) | (_, Repr::Small(0, _)) => Q(Repr::Small(0, 1)),
            (Repr::Small(1, 1), _) => rhs.clone(),
            (_, Repr::Small(1, 1)) => self.clone(),
            (Repr::Small(a, b), Repr::Small(c, d)) => {
                Q::from_i128(*a as i128 * *c as i128, *b as i128 * *d as i128)
            }
            _ => Q::from_big(self.to_big() * rhs.to_big()),
        }
    }

    fn div_impl(&self, rhs: &Q) -> Q {
        assert!(!rhs.is_zero(), "Q: division by zero");
        match (&self.0, &rhs.0) {
            (Repr::Small(a, b), Repr::Small(c, d)) => {
                Q::from_i128(*a as i128 * *d as i128, *b as i128 * *c as i128)
            }
            _ => Q::from_big(self.to_big() / rhs.to_big()),
        }
    }
}

impl PartialEq for Q {
    fn eq(&self, other: &Q) -> bool {
        match (&self.0, &other.0) {
            (Repr::Small(a, b), Repr::Small(c, d)) => a == c && b == d,
            (Repr::Big(x), Repr::Big(y)) => x == y,
            _ => false,
        }
    }
}

impl Eq for Q {}

impl Hash for Q {
    fn hash<H: Hasher>(&self, h: &mut H) {
        match &self.0 {
            Repr::Small(n, d) => (0u8, n, d).hash(h),
            Repr::Big(r) => (1u8, r).hash(h),
        }
    }
}

impl Ord for Q {
    fn cmp(&self, other: &Q) -> Ordering {
        match (&self.0, &other.0) {
            (Repr::Small(a, b), Repr::Small(c, d)) => {
                (*a as i128 * *d as i128).cmp(&(*c as i128 * *b as i128))
            }
            _ => self.to_big().cmp(&other.to_big()),
        }
    }
}

impl PartialOrd for Q {
    fn partial_cmp(&self, other: &Q) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Default for Q {
    fn default() -> Q {
        Q(Repr::Small(0, 1))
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
        Q(Repr::Small(n, 1))
    }
}

impl From<i32> for Q {
    fn from(n: i32) -> Q {
        Q::from(n as i64)
    }
}

impl From<BigInt> for Q {
    fn from(n: BigInt) -> Q {
        Q::from_big(BigRational::from_integer(n))
    }
}

impl From<BigRational> for Q {
    fn from(r: BigRational) -> Q {
        Q::from_big(r)
    }
}

impl fmt::Display for Q {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.0 {
            Repr::Small(n, 1) => write!(f, "{n}"),
            Repr::Small(n, d) => write!(f, "{n}/{d}"),
            Repr::Big(r) if r.is_integer() => write!(f, "{}", r.numer()),
            Repr::Big(r) => write!(f, "{}/{}", r.numer(), r.denom()),
        }
    }
}

impl fmt::Debug for Q {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

macro_rules! forward_binop {
    ($tr:ident, $m:ident, $imp:ident) => {
        impl $tr for Q {
            type Output = Q;
            fn $m(self, rhs: Q) -> Q {
                self.$imp(&rhs)
            }
        }
        impl<'a> $tr<&'a Q> for &'a Q {
            type Output = Q;
            fn $m(self, rhs: &'a Q) -> Q {
                self.$imp(rhs)
            }
        }
        impl<'a> $tr<&'a Q> for Q {
            type Output = Q;
            fn $m(self, rhs: &'a Q) -> Q {
                self.$imp(rhs)
            }
        }
        impl<'a> $tr<Q> for &'a Q {
            type Output = Q;
            fn $m(self, rhs: Q) -> Q {
                self.$imp(&rhs)
            }
        }
    };
}
forward_binop!(Add, add, add_impl);
forward_binop!(Mul, mul, mul_impl);
forward_binop!(Div, div, div_impl);

impl Sub for Q {
    type Output = Q;
    fn sub(self, rhs: Q) -> Q {
        self.add_impl(&-rhs)
    }
}

impl<'a> Sub<&'a Q> for &'a Q {
    type Output = Q;
    fn sub(self, rhs: &'a Q) -> Q {
        self.add_impl(&-rhs.clone())
    }
}

impl<'a> Sub<&'a Q> for Q {
    type Output = Q;
    fn sub(self, rhs: &'a Q) -> Q {
        self.add_impl(&-rhs.clone())
    }
}

impl Sub<Q> for &Q {
    type Output = Q;
    fn sub(self, rhs: Q) -> Q {
        self.add_impl(&-rhs)
    }
}

impl Neg for Q {
    type Output = Q;
    fn neg(self) -> Q {
        match self.0 {
            Repr::Small(n, d) => match n.checked_neg() {
                Some(m) => Q(Repr::Small(m, d)),
                None => Q::from_big(-BigRational::new_raw(n.into(), d.into())),
            },
            Repr::Big(r) => Q::from_big(-*r),
        }
    }
}

impl Field for Q {
    fn zero() -> Q {
        Q::default()
    }
    fn one() -> Q {
        Q(Repr::Small(1, 1))
    }
    fn is_zero(&self) -> bool {
        matches!(self.0, Repr::Small(0, _))
    }
    fn is_one(&self) -> bool {
        matches!(self.0, Repr::Small(1, 1))
    }
    fn from_q(q: &Q) -> Q {
        q.clone()
    }
    fn inv(&self) -> Option<Q> {
        (!self.is_zero()).then(|| Q::one().div_impl(self))
    }
    fn add_ref(&self, rhs: &Q) -> Q {
        self.add_impl(rhs)
    }
    fn sub_ref(&self, rhs: &Q) -> Q {
        self - rhs
    }
    fn mul_ref(&self, rhs: &Q) -> Q {
        self.mul_impl(rhs)
    }
}

impl OrderedField for Q {
    fn sign(&self) -> Sign {
        match &self.0 {
            Repr::Small(n, _) => Sign::from_ordering(n.cmp(&0)),
            Repr::Big(r) if r.is_positive() => Sign::Positive,
            Repr::Big(r) if r.is_negative() => Sign::Negative,
            Repr::Big(_) => Sign::Zero,
        }
    }
    fn to_f64(&self) -> f64 {
        match &self.0 {
            Repr::Small(n, d) if n.unsigned_abs() < 1 << 53 && *d < 1 << 53 => {
                *n as f64 / *d as f64
            }
            _ => self.to_big().to_f64().unwrap_or(f64::NAN),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The small fast path and the big path agree on the canonical form at
    /// the edges of i64, so `==` stays mathematical equality.
    #[test]
    fn canonical_at_the_i64_edges() {
        let big = |n: i128, d: i128| Q::from_big(BigRational::new(n.into(), d.into()));
        let min = i64::MIN as i128;
        let cases = [
            (min, 1),
            (-min, 1),
            (min, -1),
            (min * 2, 2),
            (i64::MAX as i128, 1),
            (3, min),
            (1, -min),
            (-(1 << 70), 1 << 70),
            ((1 << 64) * 3, (1 << 64) * 6),
            (0, -7),
            (u64::MAX as i128, (u64::MAX as i128) * 2),
        ];
        for (n, d) in cases {
            assert_eq!(Q::from_i128(n, d), big(n, d), "{n}/{d}");
        }
    }
}

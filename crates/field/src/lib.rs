//! Exact scalar fields: the [`Field`] trait every algorithm in rotorproof is
//! written over, the rationals [`Q`] (arbitrary precision, on num-rational) and
//! the real field [`Q23`] = Q(√2, √3) with basis 1, √2, √3, √6, which makes the
//! regular quad/hexa/octo/dodeca geometries exact ([`trig`]).
//!
//! Invariants: every value is exact and canonical (rationals are reduced with a
//! positive denominator; a `Q23` is its four rational coordinates), so `==` is
//! mathematical equality and `is_zero` is an exact zero test. Signs and order
//! of real fields ([`OrderedField`]) are decided exactly by case analysis on
//! squares, never by floating point; `to_f64` exists for display only.
//!
//! This crate deliberately knows nothing of polynomials, matrices or aircraft.

mod expr;
mod interval;
mod q23;
mod quote;
mod rational;
pub mod trig;

#[cfg(feature = "testing")]
pub mod testing;

pub use interval::Interval;
pub use q23::Q23;
pub use quote::{KEY_CHARS, QUOTE_CHARS, quote, quote_difference, shorten, shorten_key};
pub use rational::{NumberLimits, ParseRationalError, Q};

use std::fmt;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// The sign of an exact real number.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Sign {
    Negative,
    Zero,
    Positive,
}

impl Sign {
    /// The sign of a product of numbers with signs `self` and `other`.
    pub fn times(self, other: Sign) -> Sign {
        match (self, other) {
            (Sign::Zero, _) | (_, Sign::Zero) => Sign::Zero,
            (a, b) if a == b => Sign::Positive,
            _ => Sign::Negative,
        }
    }

    pub fn flip(self) -> Sign {
        self.times(Sign::Negative)
    }

    /// '+', '-' or '0', the letters of a sign pattern such as "+---".
    pub fn symbol(self) -> char {
        match self {
            Sign::Negative => '-',
            Sign::Zero => '0',
            Sign::Positive => '+',
        }
    }

    pub fn from_ordering(o: std::cmp::Ordering) -> Sign {
        match o {
            std::cmp::Ordering::Less => Sign::Negative,
            std::cmp::Ordering::Equal => Sign::Zero,
            std::cmp::Ordering::Greater => Sign::Positive,
        }
    }
}

impl fmt::Display for Sign {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.symbol())
    }
}

/// A commutative field with exact equality.
///
/// Arithmetic is by value through the std operator traits; `Div` panics on a
/// zero divisor like integer division does, so algorithms test `is_zero` (or
/// use [`Field::inv`]) before dividing. The `*_ref` helpers exist so generic
/// code can avoid spelling out clones.
pub trait Field:
    Clone
    + PartialEq
    + fmt::Debug
    + fmt::Display
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    fn zero() -> Self;
    fn one() -> Self;
    fn is_zero(&self) -> bool;
    /// The embedding of Q, which every field of characteristic zero contains.
    fn from_q(q: &Q) -> Self;
    /// The multiplicative inverse, `None` for zero.
    fn inv(&self) -> Option<Self>;

    fn is_one(&self) -> bool {
        *self == Self::one()
    }
    fn from_i64(n: i64) -> Self {
        Self::from_q(&Q::from(n))
    }
    fn add_ref(&self, rhs: &Self) -> Self {
        self.clone() + rhs.clone()
    }
    fn sub_ref(&self, rhs: &Self) -> Self {
        self.clone() - rhs.clone()
    }
    fn mul_ref(&self, rhs: &Self) -> Self {
        self.clone() * rhs.clone()
    }
    /// `self / rhs`, `None` when `rhs` is zero.
    fn checked_div(&self, rhs: &Self) -> Option<Self> {
        rhs.inv().map(|r| self.clone() * r)
    }
    fn pow(&self, e: u32) -> Self {
        pow_by_squaring(self, e, Self::one(), Self::mul_ref)
    }
}

/// `base^e` by repeated squaring, for any associative `mul` with identity `one`
/// (field elements, polynomials, matrices).
pub fn pow_by_squaring<T: Clone>(base: &T, mut e: u32, one: T, mul: impl Fn(&T, &T) -> T) -> T {
    let mut base = base.clone();
    let mut acc = one;
    while e > 0 {
        if e & 1 == 1 {
            acc = mul(&acc, &base);
        }
        e >>= 1;
        if e > 0 {
            base = mul(&base, &base);
        }
    }
    acc
}

/// A subfield of the reals with an exact sign and order.
pub trait OrderedField: Field + Ord {
    fn sign(&self) -> Sign;
    /// A nearby double for display, plots and generated code; never for decisions.
    fn to_f64(&self) -> f64;

    fn abs(&self) -> Self {
        if self.sign() == Sign::Negative {
            -self.clone()
        } else {
            self.clone()
        }
    }
    fn is_positive(&self) -> bool {
        self.sign() == Sign::Positive
    }
    fn is_negative(&self) -> bool {
        self.sign() == Sign::Negative
    }
}

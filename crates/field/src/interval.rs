//! Closed intervals of doubles with outward rounding: the filter in front of
//! exact sign decisions (CGAL's filtered predicates).
//!
//! Every operation computes the nearest double of each endpoint expression
//! and then steps one ulp outwards (`next_down`/`next_up`). IEEE 754
//! arithmetic rounds correctly, so the true result of the operation on any
//! reals inside the operands lies inside the result. A sign read from an
//! interval that excludes 0 is therefore the exact sign of the exact value it
//! encloses; when the interval contains 0 the caller decides exactly
//! ([`Interval::sign`] returns `None`). Overflow gives infinite endpoints and
//! NaN gives [`Interval::ENTIRE`], so the filter can only fail safe.

use crate::Sign;
use std::ops::{Add, Mul, Neg, Sub};

/// [lo, hi], lo ≤ hi, possibly infinite; never NaN.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    lo: f64,
    hi: f64,
}

impl Interval {
    /// Every real: what a failed conversion encloses.
    pub const ENTIRE: Interval = Interval {
        lo: f64::NEG_INFINITY,
        hi: f64::INFINITY,
    };

    pub const ZERO: Interval = Interval { lo: 0.0, hi: 0.0 };

    /// The interval of exactly this double.
    pub fn point(x: f64) -> Interval {
        Interval::new(x, x)
    }

    /// [lo, hi]; [`Interval::ENTIRE`] when either end is NaN or lo > hi.
    pub fn new(lo: f64, hi: f64) -> Interval {
        if lo <= hi {
            Interval { lo, hi }
        } else {
            Interval::ENTIRE
        }
    }

    /// [x − k ulp, x + k ulp]: a double known to be within k ulps of the value.
    pub fn around(x: f64, ulps: u32) -> Interval {
        let (mut lo, mut hi) = (x, x);
        for _ in 0..ulps {
            lo = lo.next_down();
            hi = hi.next_up();
        }
        Interval::new(lo, hi)
    }

    pub fn lo(self) -> f64 {
        self.lo
    }

    pub fn hi(self) -> f64 {
        self.hi
    }

    /// The midpoint, for display (an endpoint when the other is infinite).
    pub fn mid(self) -> f64 {
        match (self.lo.is_finite(), self.hi.is_finite()) {
            (true, true) => self.lo / 2.0 + self.hi / 2.0,
            (true, false) => self.lo,
            (false, true) => self.hi,
            (false, false) => 0.0,
        }
    }

    /// The exact sign of every value in the interval, or `None` when it
    /// contains 0 and another number (the filter failed; decide exactly).
    pub fn sign(self) -> Option<Sign> {
        if self.lo > 0.0 {
            Some(Sign::Positive)
        } else if self.hi < 0.0 {
            Some(Sign::Negative)
        } else if self.lo == 0.0 && self.hi == 0.0 {
            Some(Sign::Zero)
        } else {
            None
        }
    }

    /// Whether every value of `self` exceeds every value of `other`.
    pub fn certainly_above(self, other: Interval) -> bool {
        self.lo > other.hi
    }

    /// The values of x/y for x in `self`, y in `other`, when `other` is
    /// strictly positive; [`Interval::ENTIRE`] otherwise.
    pub fn div_positive(self, other: Interval) -> Interval {
        if other.lo <= 0.0 {
            return Interval::ENTIRE;
        }
        let q = [
            self.lo / other.lo,
            self.lo / other.hi,
            self.hi / other.lo,
            self.hi / other.hi,
        ];
        outward(q)
    }

    /// The hull of the two intervals.
    pub fn hull(self, other: Interval) -> Interval {
        Interval::new(self.lo.min(other.lo), self.hi.max(other.hi))
    }
}

/// The hull of candidate endpoints, one ulp outwards (NaN: every real).
fn outward(c: [f64; 4]) -> Interval {
    if c.iter().any(|x| x.is_nan()) {
        return Interval::ENTIRE;
    }
    let lo = c.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = c.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    Interval::new(lo.next_down(), hi.next_up())
}

impl Add for Interval {
    type Output = Interval;
    fn add(self, o: Interval) -> Interval {
        let (lo, hi) = (self.lo + o.lo, self.hi + o.hi);
        if lo.is_nan() || hi.is_nan() {
            return Interval::ENTIRE;
        }
        // An exact zero plus an exact double is exact: no widening.
        if self == Interval::ZERO {
            return o;
        }
        if o == Interval::ZERO {
            return self;
        }
        Interval::new(lo.next_down(), hi.next_up())
    }
}

impl Neg for Interval {
    type Output = Interval;
    fn neg(self) -> Interval {
        Interval {
            lo: -self.hi,
            hi: -self.lo,
        }
    }
}

impl Sub for Interval {
    type Output = Interval;
    fn sub(self, o: Interval) -> Interval {
        self + -o
    }
}

impl Mul for Interval {
    type Output = Interval;
    fn mul(self, o: Interval) -> Interval {
        if self == Interval::ZERO || o == Interval::ZERO {
            return Interval::ZERO;
        }
        outward([
            self.lo * o.lo,
            self.lo * o.hi,
            self.hi * o.lo,
            self.hi * o.hi,
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Field, OrderedField, Q, Q23};
    use proptest::prelude::*;

    fn q(s: &str) -> Q {
        s.parse().unwrap()
    }

    #[test]
    fn encloses_and_signs_known_values() {
        let x = Q23::new(q("1"), q("-1/2"), Q::zero(), Q::zero()); // 1 − √2/2 > 0
        let i = x.to_interval();
        assert!(i.lo() <= 1.0 - 2f64.sqrt() / 2.0 && 1.0 - 2f64.sqrt() / 2.0 <= i.hi());
        assert_eq!(i.sign(), Some(Sign::Positive));
        assert_eq!(Q23::zero().to_interval().sign(), Some(Sign::Zero));
        // √2·√2 − 2 is 0 exactly but its interval straddles 0: the filter says "unknown".
        let r2 = Q23::new(Q::zero(), Q::one(), Q::zero(), Q::zero()).to_interval();
        assert_eq!((r2 * r2 - Interval::point(2.0)).sign(), None);
    }

    #[test]
    fn nan_and_overflow_fail_safe() {
        let big = Interval::point(f64::MAX);
        assert_eq!((big * big).sign(), Some(Sign::Positive));
        let inf = Interval::new(f64::NEG_INFINITY, f64::INFINITY);
        assert_eq!((inf * Interval::point(0.5)).sign(), None);
        assert_eq!(Interval::new(f64::NAN, 1.0), Interval::ENTIRE);
        assert_eq!((inf - inf).sign(), None);
    }

    proptest! {
        /// Whatever the filter claims about a sign is the exact sign, through
        /// sums and products of Q(√2,√3) values with cancelling terms.
        #[test]
        fn filtered_signs_are_exact(
            a in crate::testing::small_q23(),
            b in crate::testing::small_q23(),
            c in crate::testing::small_q23(),
        ) {
            let exact = a.mul_ref(&b) - c.clone() + a.clone();
            let filtered = a.to_interval() * b.to_interval() - c.to_interval() + a.to_interval();
            if let Some(s) = filtered.sign() {
                prop_assert_eq!(s, exact.sign());
            }
            let e = exact.to_f64();
            let tol = 1e-9 * (1.0 + e.abs());
            prop_assert!(filtered.lo() - tol <= e && e <= filtered.hi() + tol);
            // Cancelling exactly: x·y − x·y is 0 and the filter never claims otherwise.
            let zero = a.to_interval() * b.to_interval() - b.to_interval() * a.to_interval();
            prop_assert!(zero.sign().is_none_or(|s| s == Sign::Zero));
        }
    }
}

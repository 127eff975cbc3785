//! The coefficient rings of the sparse polynomials (Q for the public
//! polynomials, BigInt for the gcd's integer ones) and the one term update both
//! division loops share.

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Zero};
use rotorproof_field::{Field, Q};
use std::fmt::Debug;

/// The operations a coefficient ring must offer.
pub(crate) trait Coef: Clone + PartialEq + Debug {
    fn zero() -> Self;
    fn one() -> Self;
    fn is_zero(&self) -> bool;
    fn add(&self, o: &Self) -> Self;
    fn sub(&self, o: &Self) -> Self;
    fn mul(&self, o: &Self) -> Self;
    fn neg(&self) -> Self;
    /// `self / o` when it lies in the ring.
    fn div_exact(&self, o: &Self) -> Option<Self>;
}

impl Coef for Q {
    fn zero() -> Q {
        <Q as Field>::zero()
    }
    fn one() -> Q {
        <Q as Field>::one()
    }
    fn is_zero(&self) -> bool {
        Field::is_zero(self)
    }
    fn add(&self, o: &Q) -> Q {
        self + o
    }
    fn sub(&self, o: &Q) -> Q {
        self - o
    }
    fn mul(&self, o: &Q) -> Q {
        self * o
    }
    fn neg(&self) -> Q {
        -self.clone()
    }
    /// Over Q every nonzero coefficient divides; Q's small-integer fast path
    /// keeps this cheap.
    fn div_exact(&self, o: &Q) -> Option<Q> {
        self.checked_div(o)
    }
}

impl Coef for BigInt {
    fn zero() -> BigInt {
        Zero::zero()
    }
    fn one() -> BigInt {
        One::one()
    }
    fn is_zero(&self) -> bool {
        Zero::is_zero(self)
    }
    fn add(&self, o: &BigInt) -> BigInt {
        self + o
    }
    fn sub(&self, o: &BigInt) -> BigInt {
        self - o
    }
    fn mul(&self, o: &BigInt) -> BigInt {
        self * o
    }
    fn neg(&self) -> BigInt {
        -self
    }
    fn div_exact(&self, o: &BigInt) -> Option<BigInt> {
        if Zero::is_zero(o) {
            return None;
        }
        let (q, r) = self.div_rem(o);
        Zero::is_zero(&r).then_some(q)
    }
}

/// `rem[key] -= sub`, dropping the term when it cancels (the remainder of a
/// division stays free of zero coefficients).
pub(crate) fn subtract_term<K: Ord, C: Coef>(
    rem: &mut std::collections::BTreeMap<K, C>,
    key: K,
    sub: &C,
) {
    use std::collections::btree_map::Entry;
    match rem.entry(key) {
        Entry::Occupied(mut e) => {
            let nc = e.get().sub(sub);
            if nc.is_zero() {
                e.remove();
            } else {
                *e.get_mut() = nc;
            }
        }
        Entry::Vacant(e) => {
            e.insert(sub.neg());
        }
    }
}

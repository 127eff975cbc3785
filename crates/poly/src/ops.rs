//! std operator impls for [`Poly`], by value and on references, all forwarding
//! to the `*_ref` methods so there is one implementation of each operation.

use crate::Poly;
use rotorproof_field::Field;
use std::ops::{Add, AddAssign, Mul, MulAssign, Neg, Sub, SubAssign};

macro_rules! forward_binop {
    ($tr:ident, $m:ident, $imp:ident) => {
        impl<F: Field> $tr for Poly<F> {
            type Output = Poly<F>;
            fn $m(self, rhs: Poly<F>) -> Poly<F> {
                self.$imp(&rhs)
            }
        }
        impl<'a, F: Field> $tr<&'a Poly<F>> for &'a Poly<F> {
            type Output = Poly<F>;
            fn $m(self, rhs: &'a Poly<F>) -> Poly<F> {
                self.$imp(rhs)
            }
        }
        impl<'a, F: Field> $tr<&'a Poly<F>> for Poly<F> {
            type Output = Poly<F>;
            fn $m(self, rhs: &'a Poly<F>) -> Poly<F> {
                self.$imp(rhs)
            }
        }
        impl<'a, F: Field> $tr<Poly<F>> for &'a Poly<F> {
            type Output = Poly<F>;
            fn $m(self, rhs: Poly<F>) -> Poly<F> {
                self.$imp(&rhs)
            }
        }
    };
}
forward_binop!(Add, add, add_ref);
forward_binop!(Sub, sub, sub_ref);
forward_binop!(Mul, mul, mul_ref);

macro_rules! forward_assign {
    ($tr:ident, $m:ident, $imp:ident) => {
        impl<F: Field> $tr for Poly<F> {
            fn $m(&mut self, rhs: Poly<F>) {
                *self = self.$imp(&rhs);
            }
        }
        impl<'a, F: Field> $tr<&'a Poly<F>> for Poly<F> {
            fn $m(&mut self, rhs: &'a Poly<F>) {
                *self = self.$imp(rhs);
            }
        }
    };
}
forward_assign!(AddAssign, add_assign, add_ref);
forward_assign!(SubAssign, sub_assign, sub_ref);
forward_assign!(MulAssign, mul_assign, mul_ref);

impl<F: Field> Neg for Poly<F> {
    type Output = Poly<F>;
    fn neg(self) -> Poly<F> {
        self.neg_ref()
    }
}

impl<F: Field> Neg for &Poly<F> {
    type Output = Poly<F>;
    fn neg(self) -> Poly<F> {
        self.neg_ref()
    }
}

/// Scalar multiplication `p * k`.
impl<F: Field> Mul<F> for Poly<F> {
    type Output = Poly<F>;
    fn mul(self, k: F) -> Poly<F> {
        self.scale(&k)
    }
}

/// Scalar multiplication `&p * &k`.
impl<'a, F: Field> Mul<&'a F> for &'a Poly<F> {
    type Output = Poly<F>;
    fn mul(self, k: &'a F) -> Poly<F> {
        self.scale(k)
    }
}

impl<F: Field> std::iter::Sum for Poly<F> {
    fn sum<I: Iterator<Item = Poly<F>>>(iter: I) -> Poly<F> {
        iter.fold(Poly::zero(), |a, b| a.add_ref(&b))
    }
}

impl<F: Field> std::iter::Product for Poly<F> {
    fn product<I: Iterator<Item = Poly<F>>>(iter: I) -> Poly<F> {
        iter.fold(Poly::one(), |a, b| a.mul_ref(&b))
    }
}

impl<F: Field> From<F> for Poly<F> {
    fn from(c: F) -> Poly<F> {
        Poly::constant(c)
    }
}

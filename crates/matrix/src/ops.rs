//! Ring operations: sums, products, scalar multiples, powers, traces.
//!
//! The std operators panic on a shape mismatch (a programming error, as with
//! slices out of range); the `checked_*` methods return the mismatch instead.

use crate::{Matrix, ShapeError};
use rotorproof_field::Field;
use std::ops::{Add, Mul, Neg, Sub};

impl<F: Field> Matrix<F> {
    /// `self + other`, or the mismatch.
    pub fn checked_add(&self, other: &Self) -> Result<Self, ShapeError> {
        self.zip_with("add", other, F::add_ref)
    }

    /// `self - other`, or the mismatch.
    pub fn checked_sub(&self, other: &Self) -> Result<Self, ShapeError> {
        self.zip_with("sub", other, F::sub_ref)
    }

    /// `self · other`, or the mismatch when `self.cols() != other.rows()`.
    pub fn checked_mul(&self, other: &Self) -> Result<Self, ShapeError> {
        if self.cols() != other.rows() {
            return Err(ShapeError::Mismatch {
                op: "mul",
                left: self.shape(),
                right: other.shape(),
            });
        }
        let (n, m) = (self.rows(), other.cols());
        let mut out = Vec::with_capacity(n * m);
        let mut acc = vec![F::zero(); m];
        for i in 0..n {
            for (k, a) in self.row(i).iter().enumerate() {
                // Exact entries are often structurally zero; skipping them is free.
                if a.is_zero() {
                    continue;
                }
                for (s, b) in acc.iter_mut().zip(other.row(k)) {
                    if !b.is_zero() {
                        *s = s.add_ref(&a.mul_ref(b));
                    }
                }
            }
            out.append(&mut acc);
            acc = vec![F::zero(); m];
        }
        Ok(Matrix::from_parts(n, m, out))
    }

    /// Every entry multiplied by `k`.
    pub fn scale(&self, k: &F) -> Self {
        self.map(|x| x.mul_ref(k))
    }

    /// The sum of the diagonal.
    ///
    /// # Panics
    /// If the matrix is not square.
    pub fn trace(&self) -> F {
        self.assert_square("trace");
        self.diagonal().into_iter().fold(F::zero(), |s, x| s + x)
    }

    /// `self^e` by repeated squaring; `self^0` is the identity.
    ///
    /// # Panics
    /// If the matrix is not square.
    pub fn pow(&self, e: u32) -> Self {
        self.assert_square("pow");
        rotorproof_field::pow_by_squaring(self, e, Matrix::identity(self.rows()), |a, b| a * b)
    }

    /// The matrix polynomial `Σ c_k · self^k` (coefficients low to high) by
    /// Horner's rule, e.g. to check Cayley–Hamilton.
    ///
    /// # Panics
    /// If the matrix is not square.
    pub fn eval_poly(&self, coeffs: &[F]) -> Self {
        self.assert_square("eval_poly");
        let n = self.rows();
        let mut acc = Matrix::zeros(n, n);
        for c in coeffs.iter().rev() {
            acc = &acc * self;
            for i in 0..n {
                let d = acc.idx(i, i);
                acc.data_mut()[d] = acc.data_mut()[d].add_ref(c);
            }
        }
        acc
    }

    pub(crate) fn assert_square(&self, what: &str) {
        assert!(
            self.is_square(),
            "{what} needs a square matrix, got {}x{}",
            self.rows(),
            self.cols()
        );
    }

    fn zip_with(
        &self,
        op: &'static str,
        other: &Self,
        f: impl Fn(&F, &F) -> F,
    ) -> Result<Self, ShapeError> {
        if self.shape() != other.shape() {
            return Err(ShapeError::Mismatch {
                op,
                left: self.shape(),
                right: other.shape(),
            });
        }
        let data = self
            .as_slice()
            .iter()
            .zip(other.as_slice())
            .map(|(a, b)| f(a, b))
            .collect();
        Ok(Matrix::from_parts(self.rows(), self.cols(), data))
    }
}

fn expect_shape<F>(r: Result<Matrix<F>, ShapeError>) -> Matrix<F> {
    match r {
        Ok(m) => m,
        Err(e) => panic!("matrix {e}"),
    }
}

/// Implements `$tr` for all four combinations of owned and borrowed operands
/// by delegating to the borrowed checked method.
macro_rules! binop {
    ($tr:ident, $m:ident, $checked:ident) => {
        impl<F: Field> $tr<&Matrix<F>> for &Matrix<F> {
            type Output = Matrix<F>;
            fn $m(self, rhs: &Matrix<F>) -> Matrix<F> {
                expect_shape(self.$checked(rhs))
            }
        }
        impl<F: Field> $tr<Matrix<F>> for Matrix<F> {
            type Output = Matrix<F>;
            fn $m(self, rhs: Matrix<F>) -> Matrix<F> {
                expect_shape(self.$checked(&rhs))
            }
        }
        impl<F: Field> $tr<&Matrix<F>> for Matrix<F> {
            type Output = Matrix<F>;
            fn $m(self, rhs: &Matrix<F>) -> Matrix<F> {
                expect_shape(self.$checked(rhs))
            }
        }
        impl<F: Field> $tr<Matrix<F>> for &Matrix<F> {
            type Output = Matrix<F>;
            fn $m(self, rhs: Matrix<F>) -> Matrix<F> {
                expect_shape(self.$checked(&rhs))
            }
        }
    };
}
binop!(Add, add, checked_add);
binop!(Sub, sub, checked_sub);
binop!(Mul, mul, checked_mul);

impl<F: Field> Neg for Matrix<F> {
    type Output = Matrix<F>;
    fn neg(mut self) -> Matrix<F> {
        for x in self.data_mut() {
            *x = -std::mem::replace(x, F::zero());
        }
        self
    }
}

impl<F: Field> Neg for &Matrix<F> {
    type Output = Matrix<F>;
    fn neg(self) -> Matrix<F> {
        self.map(|x| -x.clone())
    }
}

/// Scalar multiple `A · k`.
impl<F: Field> Mul<F> for Matrix<F> {
    type Output = Matrix<F>;
    fn mul(self, k: F) -> Matrix<F> {
        self.scale(&k)
    }
}

/// Scalar multiple `&A · &k`.
impl<F: Field> Mul<&F> for &Matrix<F> {
    type Output = Matrix<F>;
    fn mul(self, k: &F) -> Matrix<F> {
        self.scale(k)
    }
}

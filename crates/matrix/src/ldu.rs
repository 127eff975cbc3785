//! The LDU decomposition K = L·D·U without pivoting, whose diagonal carries
//! the ratios of consecutive leading principal minors.

use crate::Matrix;
use crate::determinant::bareiss_step;
use rotorproof_field::Field;

/// K = L·D·U with L unit lower triangular, D diagonal, U unit upper triangular.
///
/// `D_k = Δ_k / Δ_{k−1}` (Δ_0 = 1), so the signs of D are the sign changes of
/// the leading principal minors. Fields are private so the shape invariants
/// hold; [`Ldu::reconstruct`] multiplies the factors back for testing.
#[derive(Clone, Debug, PartialEq)]
pub struct Ldu<F> {
    l: Matrix<F>,
    d: Vec<F>,
    u: Matrix<F>,
}

impl<F: Field> Ldu<F> {
    pub fn l(&self) -> &Matrix<F> {
        &self.l
    }

    /// The diagonal of D, D_1 … D_n.
    pub fn d(&self) -> &[F] {
        &self.d
    }

    pub fn u(&self) -> &Matrix<F> {
        &self.u
    }

    /// D as a diagonal matrix.
    pub fn d_matrix(&self) -> Matrix<F> {
        Matrix::diag(self.d.clone())
    }

    /// L·D·U, which equals the decomposed matrix exactly.
    pub fn reconstruct(&self) -> Matrix<F> {
        // Scaling the rows of U by D avoids multiplying by a mostly-zero matrix.
        let mut du = self.u.clone();
        for (k, dk) in self.d.iter().enumerate() {
            for j in k..du.cols() {
                du[(k, j)] = du[(k, j)].mul_ref(dk);
            }
        }
        &self.l * &du
    }

    pub fn into_parts(self) -> (Matrix<F>, Vec<F>, Matrix<F>) {
        (self.l, self.d, self.u)
    }
}

impl<F: Field> Matrix<F> {
    /// The LDU decomposition without pivoting.
    ///
    /// `Some` exactly when the matrix is square and Δ_1, …, Δ_{n−1} are all
    /// nonzero, which is exactly when the decomposition exists *and* is
    /// unique. (If some D_k = 0 with k < n, the entries of L below D_k are
    /// free; a singular K itself is fine as long as only Δ_n vanishes.)
    ///
    /// Computed by one Bareiss pass: after k steps the pivot is Δ_{k+1} and
    /// its row and column, divided by it, are the k-th row of U and column of L.
    pub fn ldu(&self) -> Option<Ldu<F>> {
        if !self.is_square() {
            return None;
        }
        let n = self.rows();
        let (mut l, mut u) = (Matrix::identity(n), Matrix::identity(n));
        let mut d = Vec::with_capacity(n);
        let mut m = self.clone();
        let mut prev = F::one();
        for k in 0..n {
            let pivot = m[(k, k)].clone();
            let Some(inv) = pivot.inv() else {
                // Δ_{k+1} = 0: acceptable only for the last minor, where D_n = 0.
                if k + 1 < n {
                    return None;
                }
                d.push(F::zero());
                break;
            };
            for j in k + 1..n {
                u[(k, j)] = m[(k, j)].mul_ref(&inv);
                l[(j, k)] = m[(j, k)].mul_ref(&inv);
            }
            d.push(pivot.clone() / prev.clone());
            bareiss_step(&mut m, k, k, &prev);
            prev = pivot;
        }
        Some(Ldu { l, d, u })
    }
}

//! The characteristic polynomial by Berkowitz's algorithm.
//!
//! Berkowitz uses only ring operations (no division, no zero tests), so it is
//! exact over any field and cannot fail on a zero pivot; it costs O(n⁴) ring
//! operations, which is immaterial at rotorcraft sizes.

use crate::Matrix;
use rotorproof_field::Field;

impl<F: Field> Matrix<F> {
    /// The coefficients of det(x·I − A), low to high: `[c_0, …, c_{n−1}, 1]`,
    /// with c_0 = (−1)ⁿ det A and c_{n−1} = −trace A.
    ///
    /// # Panics
    /// If the matrix is not square.
    pub fn characteristic_polynomial_coeffs(&self) -> Vec<F> {
        self.assert_square("characteristic_polynomial_coeffs");
        // High-to-low coefficients of the leading r×r block's polynomial.
        let mut p = vec![F::one()];
        for r in 0..self.rows() {
            let t = self.berkowitz_column(r);
            p = toeplitz_times(&t, &p);
        }
        p.reverse();
        p
    }

    /// For the leading (r+1)×(r+1) block split as [[A_r, C], [R, a]], the
    /// first column of Berkowitz's Toeplitz matrix:
    /// (1, −a, −R·C, −R·A_r·C, …, −R·A_r^{r−1}·C).
    fn berkowitz_column(&self, r: usize) -> Vec<F> {
        let mut t = Vec::with_capacity(r + 2);
        t.push(F::one());
        t.push(-self[(r, r)].clone());
        let row: Vec<F> = self.row(r)[..r].to_vec();
        let mut w: Vec<F> = (0..r).map(|i| self[(i, r)].clone()).collect();
        for k in 0..r {
            t.push(-dot(&row, &w));
            if k + 1 < r {
                w = (0..r).map(|i| dot(&self.row(i)[..r], &w)).collect();
            }
        }
        t
    }
}

fn dot<F: Field>(a: &[F], b: &[F]) -> F {
    a.iter()
        .zip(b)
        .fold(F::zero(), |s, (x, y)| s + x.mul_ref(y))
}

/// T·p for the lower-triangular Toeplitz matrix T (len(t) × len(p)) with
/// first column t; len(t) = len(p) + 1.
fn toeplitz_times<F: Field>(t: &[F], p: &[F]) -> Vec<F> {
    (0..t.len())
        .map(|i| (0..=i.min(p.len() - 1)).fold(F::zero(), |s, j| s + t[i - j].mul_ref(&p[j])))
        .collect()
}

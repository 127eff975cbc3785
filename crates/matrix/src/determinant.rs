//! Fraction-free (Bareiss) elimination: determinants, ranks and leading
//! principal minors.
//!
//! After k Bareiss steps every entry of the trailing block is a (k+1)×(k+1)
//! minor of the input (Sylvester's identity), so the division by the previous
//! pivot is exact and intermediate entries never grow beyond minors. Over Q
//! that bounds coefficient growth; over Q(s) it keeps entries polynomial-sized.

use crate::Matrix;
use rotorproof_field::Field;

/// One Bareiss step with pivot at (r, c): for i > r and j > c,
/// `m_ij ← (m_rc·m_ij − m_ic·m_rj) / prev`.
///
/// Each row update scales row i by `m_rc / prev ≠ 0` and subtracts a multiple
/// of row r, so it is an invertible row operation even when columns were
/// skipped. Column c below the pivot is left stale: callers never read it.
pub(crate) fn bareiss_step<F: Field>(m: &mut Matrix<F>, r: usize, c: usize, prev: &F) {
    let (rows, cols) = m.shape();
    let pivot = m[(r, c)].clone();
    let divide = !prev.is_one();
    for i in r + 1..rows {
        let factor = m[(i, c)].clone();
        for j in c + 1..cols {
            let mut v = pivot.mul_ref(&m[(i, j)]);
            if !factor.is_zero() {
                v = v - factor.mul_ref(&m[(r, j)]);
            }
            if divide {
                v = v / prev.clone();
            }
            m[(i, j)] = v;
        }
    }
}

/// Fraction-free row echelon form in place, with row pivoting.
pub(crate) struct Echelon {
    /// The pivot column of each of the first `pivots.len()` rows.
    pub pivots: Vec<usize>,
    /// Whether an odd number of row swaps was made (the determinant's sign).
    pub odd_swaps: bool,
}

pub(crate) fn bareiss_echelon<F: Field>(m: &mut Matrix<F>) -> Echelon {
    let (rows, cols) = m.shape();
    let mut out = Echelon {
        pivots: Vec::new(),
        odd_swaps: false,
    };
    let mut prev = F::one();
    for c in 0..cols {
        let r = out.pivots.len();
        if r == rows {
            break;
        }
        let Some(p) = (r..rows).find(|&i| !m[(i, c)].is_zero()) else {
            continue;
        };
        if p != r {
            m.swap_rows(p, r);
            out.odd_swaps = !out.odd_swaps;
        }
        bareiss_step(m, r, c, &prev);
        prev = m[(r, c)].clone();
        out.pivots.push(c);
    }
    out
}

impl<F: Field> Matrix<F> {
    /// The determinant, by Bareiss elimination with row pivoting.
    /// The 0×0 determinant is 1.
    ///
    /// # Panics
    /// If the matrix is not square.
    pub fn determinant(&self) -> F {
        self.assert_square("determinant");
        let n = self.rows();
        if n == 0 {
            return F::one();
        }
        let mut m = self.clone();
        let e = bareiss_echelon(&mut m);
        if e.pivots.len() < n {
            return F::zero();
        }
        // With no skipped column the last pivot is the full minor, up to the swaps.
        let det = m[(n - 1, n - 1)].clone();
        if e.odd_swaps { -det } else { det }
    }

    /// The rank, by fraction-free elimination.
    pub fn rank(&self) -> usize {
        let mut m = self.clone();
        bareiss_echelon(&mut m).pivots.len()
    }

    /// The leading principal minors Δ_1, …, Δ_n (Δ_k = det of the top-left
    /// k×k block).
    ///
    /// One Bareiss pass without pivoting yields Δ_{k+1} as its k-th pivot.
    /// A zero pivot Δ_k stops that pass (it cannot be divided by); the
    /// remaining minors then come from direct determinants.
    ///
    /// # Panics
    /// If the matrix is not square.
    pub fn leading_principal_minors(&self) -> Vec<F> {
        self.assert_square("leading_principal_minors");
        let n = self.rows();
        let mut m = self.clone();
        let mut out = Vec::with_capacity(n);
        let mut prev = F::one();
        for k in 0..n {
            let pivot = m[(k, k)].clone();
            out.push(pivot.clone());
            if pivot.is_zero() {
                out.extend((k + 2..=n).map(|j| self.leading_block(j).determinant()));
                break;
            }
            bareiss_step(&mut m, k, k, &prev);
            prev = pivot;
        }
        out
    }
}

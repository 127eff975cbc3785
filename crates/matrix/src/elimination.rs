//! Gauss–Jordan elimination: reduced row echelon form, nullspaces, linear
//! systems and inverses. Pivots are the first exactly nonzero entry of a
//! column; exactness makes any nonzero pivot as good as another.

use crate::{Matrix, SolveError};
use rotorproof_field::Field;

/// Reduces `m` in place to reduced row echelon form, choosing pivots only in
/// the first `pivot_cols` columns (the rest, e.g. right-hand sides, are carried
/// along). Returns the pivot column of each leading row.
fn gauss_jordan<F: Field>(m: &mut Matrix<F>, pivot_cols: usize) -> Vec<usize> {
    let (rows, cols) = m.shape();
    let mut pivots = Vec::new();
    for c in 0..pivot_cols.min(cols) {
        let r = pivots.len();
        if r == rows {
            break;
        }
        let Some(p) = (r..rows).find(|&i| !m[(i, c)].is_zero()) else {
            continue;
        };
        m.swap_rows(p, r);
        let Some(inv) = m[(r, c)].inv() else {
            continue; // unreachable: the pivot was tested nonzero
        };
        // Entries left of c in row r are already zero.
        for j in c..cols {
            m[(r, j)] = m[(r, j)].mul_ref(&inv);
        }
        for i in (0..rows).filter(|&i| i != r) {
            let factor = m[(i, c)].clone();
            if factor.is_zero() {
                continue;
            }
            for j in c..cols {
                m[(i, j)] = m[(i, j)].sub_ref(&factor.mul_ref(&m[(r, j)]));
            }
        }
        pivots.push(c);
    }
    pivots
}

impl<F: Field> Matrix<F> {
    /// The reduced row echelon form R and its pivot columns: R = E·A for an
    /// invertible E, each pivot is 1 and alone in its column, zero rows last.
    pub fn rref(&self) -> (Matrix<F>, Vec<usize>) {
        let mut r = self.clone();
        let pivots = gauss_jordan(&mut r, self.cols());
        (r, pivots)
    }

    /// A basis of the right nullspace {x : A·x = 0} as the columns of a
    /// `cols × (cols − rank)` matrix: one column per free variable, which is 1
    /// there and 0 at the other free variables.
    pub fn nullspace(&self) -> Matrix<F> {
        let (r, pivots) = self.rref();
        let n = self.cols();
        let free: Vec<usize> = (0..n).filter(|j| !pivots.contains(j)).collect();
        let mut basis = Matrix::zeros(n, free.len());
        for (k, &f) in free.iter().enumerate() {
            basis[(f, k)] = F::one();
            for (i, &p) in pivots.iter().enumerate() {
                basis[(p, k)] = -r[(i, f)].clone();
            }
        }
        basis
    }

    /// The unique X with A·X = B for square nonsingular A (B may have several
    /// columns).
    pub fn solve(&self, b: &Matrix<F>) -> Result<Matrix<F>, SolveError> {
        let n = self.rows();
        if !self.is_square() {
            return Err(SolveError::NotSquare {
                rows: n,
                cols: self.cols(),
            });
        }
        let mut aug = self.hstack(b).map_err(|_| SolveError::DimensionMismatch {
            rows: n,
            rhs_rows: b.rows(),
        })?;
        if gauss_jordan(&mut aug, n).len() < n {
            return Err(SolveError::Singular);
        }
        Ok(aug.select_columns(&(n..n + b.cols()).collect::<Vec<_>>()))
    }

    /// Some X with A·X = B for any A (free variables set to zero), or `None`
    /// when the system is inconsistent.
    ///
    /// # Panics
    /// If `b.rows() != self.rows()`.
    pub fn solve_any(&self, b: &Matrix<F>) -> Option<Matrix<F>> {
        let (rows, n) = self.shape();
        let mut aug = match self.hstack(b) {
            Ok(aug) => aug,
            Err(e) => panic!("solve_any: {e}"),
        };
        let pivots = gauss_jordan(&mut aug, n);
        // Rows without a pivot read 0 = b'; any nonzero b' is a contradiction.
        let consistent =
            (pivots.len()..rows).all(|i| (n..aug.cols()).all(|j| aug[(i, j)].is_zero()));
        if !consistent {
            return None;
        }
        let mut x = Matrix::zeros(n, b.cols());
        for (i, &p) in pivots.iter().enumerate() {
            for k in 0..b.cols() {
                x[(p, k)] = aug[(i, n + k)].clone();
            }
        }
        Some(x)
    }

    /// The inverse, `None` when singular or not square.
    pub fn inverse(&self) -> Option<Matrix<F>> {
        if !self.is_square() {
            return None;
        }
        self.solve(&Matrix::identity(self.rows())).ok()
    }

    /// The minimum-norm right inverse Λ = Aᵀ(AAᵀ)⁻¹, so A·Λ = I; `None` when
    /// AAᵀ is singular.
    ///
    /// "Transpose" is the algebraic one (no conjugation). Over a formally real
    /// field (Q, Q(√2,√3), real rational-function fields) AAᵀ is singular
    /// exactly when A lacks full row rank, by Cauchy–Binet: det(AAᵀ) is the
    /// sum of the squares of the maximal minors. The columns of Λ lie in the
    /// row space of A, hence are orthogonal to its nullspace.
    pub fn right_inverse_min_norm(&self) -> Option<Matrix<F>> {
        let at = self.transpose();
        let gram = self * &at;
        Some(&at * &gram.inverse()?)
    }
}

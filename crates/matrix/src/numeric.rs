//! Bridges to floating point, for numeric cross-checks and plots only: no
//! decision in rotorproof is taken on a double.

use crate::{FromF64Error, Matrix};
use rotorproof_field::{OrderedField, Q};

impl<F: OrderedField> Matrix<F> {
    /// The nearest doubles, as a nalgebra matrix.
    pub fn to_nalgebra(&self) -> nalgebra::DMatrix<f64> {
        nalgebra::DMatrix::from_fn(self.rows(), self.cols(), |i, j| self[(i, j)].to_f64())
    }
}

impl Matrix<Q> {
    /// Reads row-major doubles exactly: every finite double is a dyadic
    /// rational, so no rounding happens here (0.1 becomes 3602879701896397/2^55).
    pub fn from_f64_exact(
        rows: usize,
        cols: usize,
        row_major: &[f64],
    ) -> Result<Self, FromF64Error> {
        let m = Matrix::from_row_major(rows, cols, row_major.to_vec())?;
        exact(&m)
    }

    /// A nalgebra matrix read exactly (see [`Matrix::from_f64_exact`]).
    pub fn from_nalgebra_exact(m: &nalgebra::DMatrix<f64>) -> Result<Self, FromF64Error> {
        exact(&Matrix::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)]))
    }
}

fn exact(m: &Matrix<f64>) -> Result<Matrix<Q>, FromF64Error> {
    let mut data = Vec::with_capacity(m.rows() * m.cols());
    for i in 0..m.rows() {
        for j in 0..m.cols() {
            let value = m[(i, j)];
            data.push(Q::from_f64_exact(value).ok_or(FromF64Error::NonFinite {
                row: i,
                col: j,
                value,
            })?);
        }
    }
    Ok(Matrix::from_parts(m.rows(), m.cols(), data))
}

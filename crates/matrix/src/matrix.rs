//! The matrix type: storage, construction, access and structural operations.
//! Nothing here divides, so most of it only needs `Clone` entries.

use crate::ShapeError;
use rotorproof_field::Field;
use std::ops::{Index, IndexMut};

/// A dense `rows × cols` matrix stored row-major.
///
/// The shape is fixed at construction; `data.len() == rows * cols` always.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Matrix<F> {
    rows: usize,
    cols: usize,
    data: Vec<F>,
}

impl<F> Matrix<F> {
    /// Builds from row-major data, checking its length.
    pub fn from_row_major(rows: usize, cols: usize, data: Vec<F>) -> Result<Self, ShapeError> {
        if rows.checked_mul(cols) != Some(data.len()) {
            return Err(ShapeError::DataLength {
                rows,
                cols,
                found: data.len(),
            });
        }
        Ok(Matrix { rows, cols, data })
    }

    /// Builds from a list of rows; every row must have the length of the first.
    /// An empty list is the 0×0 matrix.
    pub fn from_rows(rows: Vec<Vec<F>>) -> Result<Self, ShapeError> {
        let cols = rows.first().map_or(0, Vec::len);
        let n = rows.len();
        let mut data = Vec::with_capacity(n * cols);
        for (row, r) in rows.into_iter().enumerate() {
            if r.len() != cols {
                return Err(ShapeError::Ragged {
                    row,
                    expected: cols,
                    found: r.len(),
                });
            }
            data.extend(r);
        }
        Ok(Matrix {
            rows: n,
            cols,
            data,
        })
    }

    /// Entry (i, j) is `f(i, j)`.
    pub fn from_fn(rows: usize, cols: usize, mut f: impl FnMut(usize, usize) -> F) -> Self {
        // With cols == 0 the range is empty, so the divisor is never used at zero.
        let data = (0..rows * cols)
            .map(|k| f(k / cols.max(1), k % cols.max(1)))
            .collect();
        Matrix { rows, cols, data }
    }

    /// The `n × 1` column vector with the given entries.
    pub fn column(entries: Vec<F>) -> Self {
        Matrix {
            rows: entries.len(),
            cols: 1,
            data: entries,
        }
    }

    /// The `1 × n` row vector with the given entries.
    pub fn row_vector(entries: Vec<F>) -> Self {
        Matrix {
            rows: 1,
            cols: entries.len(),
            data: entries,
        }
    }

    pub fn rows(&self) -> usize {
        self.rows
    }

    pub fn cols(&self) -> usize {
        self.cols
    }

    /// (rows, cols).
    pub fn shape(&self) -> (usize, usize) {
        (self.rows, self.cols)
    }

    pub fn is_square(&self) -> bool {
        self.rows == self.cols
    }

    /// Entry (i, j), `None` out of range.
    pub fn get(&self, i: usize, j: usize) -> Option<&F> {
        (i < self.rows && j < self.cols).then(|| &self.data[i * self.cols + j])
    }

    pub fn get_mut(&mut self, i: usize, j: usize) -> Option<&mut F> {
        (i < self.rows && j < self.cols).then(|| &mut self.data[i * self.cols + j])
    }

    /// Row `i` as a slice (storage is row-major, so this is free).
    ///
    /// # Panics
    /// If `i >= rows`.
    pub fn row(&self, i: usize) -> &[F] {
        assert!(
            i < self.rows,
            "row {i} out of range for {}x{} matrix",
            self.rows,
            self.cols
        );
        &self.data[i * self.cols..(i + 1) * self.cols]
    }

    /// Iterates over the rows as slices.
    pub fn row_iter(&self) -> impl Iterator<Item = &[F]> {
        (0..self.rows).map(move |i| self.row(i))
    }

    /// The entries in row-major order.
    pub fn as_slice(&self) -> &[F] {
        &self.data
    }

    pub fn into_vec(self) -> Vec<F> {
        self.data
    }

    /// Applies `f` entrywise, e.g. to change the field or to evaluate parameters.
    pub fn map<G>(&self, f: impl FnMut(&F) -> G) -> Matrix<G> {
        Matrix {
            rows: self.rows,
            cols: self.cols,
            data: self.data.iter().map(f).collect(),
        }
    }

    /// Swaps rows `a` and `b` in place.
    ///
    /// # Panics
    /// If either index is out of range.
    pub fn swap_rows(&mut self, a: usize, b: usize) {
        assert!(
            a < self.rows && b < self.rows,
            "swap_rows({a}, {b}) on {} rows",
            self.rows
        );
        if a != b {
            let (lo, hi) = (a.min(b), a.max(b));
            let (head, tail) = self.data.split_at_mut(hi * self.cols);
            head[lo * self.cols..(lo + 1) * self.cols].swap_with_slice(&mut tail[..self.cols]);
        }
    }

    /// For callers that built `data` with the right length by construction.
    pub(crate) fn from_parts(rows: usize, cols: usize, data: Vec<F>) -> Self {
        debug_assert_eq!(data.len(), rows * cols);
        Matrix { rows, cols, data }
    }

    pub(crate) fn idx(&self, i: usize, j: usize) -> usize {
        i * self.cols + j
    }

    pub(crate) fn data_mut(&mut self) -> &mut [F] {
        &mut self.data
    }

    fn check_index(&self, i: usize, j: usize) {
        assert!(
            i < self.rows && j < self.cols,
            "index ({i}, {j}) out of range for {}x{} matrix",
            self.rows,
            self.cols
        );
    }
}

impl<F: Clone> Matrix<F> {
    /// Column `j` as a vector (a copy: storage is row-major).
    ///
    /// # Panics
    /// If `j >= cols`.
    pub fn col(&self, j: usize) -> Vec<F> {
        assert!(
            j < self.cols,
            "column {j} out of range for {}x{} matrix",
            self.rows,
            self.cols
        );
        (0..self.rows)
            .map(|i| self.data[i * self.cols + j].clone())
            .collect()
    }

    pub fn transpose(&self) -> Self {
        Matrix::from_fn(self.cols, self.rows, |i, j| self[(j, i)].clone())
    }

    /// The submatrix on the selected rows and columns, in the order given
    /// (indices may repeat).
    ///
    /// # Panics
    /// If an index is out of range.
    pub fn submatrix(&self, rows: &[usize], cols: &[usize]) -> Self {
        for &i in rows {
            assert!(
                i < self.rows,
                "submatrix: row {i} out of range ({} rows)",
                self.rows
            );
        }
        for &j in cols {
            assert!(
                j < self.cols,
                "submatrix: column {j} out of range ({} cols)",
                self.cols
            );
        }
        Matrix::from_fn(rows.len(), cols.len(), |a, b| {
            self[(rows[a], cols[b])].clone()
        })
    }

    /// All rows, the selected columns in the order given.
    ///
    /// # Panics
    /// If an index is out of range.
    pub fn select_columns(&self, cols: &[usize]) -> Self {
        let all: Vec<usize> = (0..self.rows).collect();
        self.submatrix(&all, cols)
    }

    /// The selected rows in the order given, all columns.
    ///
    /// # Panics
    /// If an index is out of range.
    pub fn select_rows(&self, rows: &[usize]) -> Self {
        let all: Vec<usize> = (0..self.cols).collect();
        self.submatrix(rows, &all)
    }

    /// The top-left `k × k` block, whose determinant is the minor Δ_k.
    ///
    /// # Panics
    /// If `k` exceeds either dimension.
    pub fn leading_block(&self, k: usize) -> Self {
        assert!(
            k <= self.rows && k <= self.cols,
            "leading_block({k}) of {}x{}",
            self.rows,
            self.cols
        );
        Matrix::from_fn(k, k, |i, j| self[(i, j)].clone())
    }

    /// `[self other]`, side by side; the row counts must agree.
    pub fn hstack(&self, other: &Self) -> Result<Self, ShapeError> {
        if self.rows != other.rows {
            return Err(ShapeError::Mismatch {
                op: "hstack",
                left: self.shape(),
                right: other.shape(),
            });
        }
        let cols = self.cols + other.cols;
        let mut data = Vec::with_capacity(self.rows * cols);
        for i in 0..self.rows {
            data.extend_from_slice(self.row(i));
            data.extend_from_slice(other.row(i));
        }
        Ok(Matrix {
            rows: self.rows,
            cols,
            data,
        })
    }

    /// `[self; other]`, one above the other; the column counts must agree.
    pub fn vstack(&self, other: &Self) -> Result<Self, ShapeError> {
        if self.cols != other.cols {
            return Err(ShapeError::Mismatch {
                op: "vstack",
                left: self.shape(),
                right: other.shape(),
            });
        }
        let mut data = self.data.clone();
        data.extend_from_slice(&other.data);
        Ok(Matrix {
            rows: self.rows + other.rows,
            cols: self.cols,
            data,
        })
    }
}

impl<F: Field> Matrix<F> {
    pub fn zeros(rows: usize, cols: usize) -> Self {
        Matrix {
            rows,
            cols,
            data: vec![F::zero(); rows * cols],
        }
    }

    pub fn identity(n: usize) -> Self {
        Matrix::from_fn(n, n, |i, j| if i == j { F::one() } else { F::zero() })
    }

    /// The square diagonal matrix with the given diagonal.
    pub fn diag(entries: Vec<F>) -> Self {
        let n = entries.len();
        let mut m = Matrix::zeros(n, n);
        for (i, e) in entries.into_iter().enumerate() {
            m.data[i * n + i] = e;
        }
        m
    }

    /// The main diagonal (length min(rows, cols)).
    pub fn diagonal(&self) -> Vec<F> {
        (0..self.rows.min(self.cols))
            .map(|i| self[(i, i)].clone())
            .collect()
    }

    pub fn is_zero(&self) -> bool {
        self.data.iter().all(F::is_zero)
    }

    /// Square with every entry above the diagonal zero.
    pub fn is_lower_triangular(&self) -> bool {
        self.is_square() && self.all_where(|i, j| j > i, F::is_zero)
    }

    /// Square with every entry below the diagonal zero.
    pub fn is_upper_triangular(&self) -> bool {
        self.is_square() && self.all_where(|i, j| j < i, F::is_zero)
    }

    /// Square with every off-diagonal entry zero.
    pub fn is_diagonal(&self) -> bool {
        self.is_lower_triangular() && self.is_upper_triangular()
    }

    /// Lower triangular with ones on the diagonal.
    pub fn is_unit_lower_triangular(&self) -> bool {
        self.is_lower_triangular() && self.diagonal().iter().all(F::is_one)
    }

    /// Upper triangular with ones on the diagonal.
    pub fn is_unit_upper_triangular(&self) -> bool {
        self.is_upper_triangular() && self.diagonal().iter().all(F::is_one)
    }

    pub fn is_symmetric(&self) -> bool {
        self.is_square() && *self == self.transpose()
    }

    /// Whether `test` holds for every entry (i, j) with `select(i, j)`.
    fn all_where(&self, select: impl Fn(usize, usize) -> bool, test: impl Fn(&F) -> bool) -> bool {
        (0..self.rows).all(|i| (0..self.cols).all(|j| !select(i, j) || test(&self[(i, j)])))
    }
}

impl<F> Index<(usize, usize)> for Matrix<F> {
    type Output = F;
    /// # Panics
    /// Out of range.
    fn index(&self, (i, j): (usize, usize)) -> &F {
        self.check_index(i, j);
        &self.data[i * self.cols + j]
    }
}

impl<F> IndexMut<(usize, usize)> for Matrix<F> {
    fn index_mut(&mut self, (i, j): (usize, usize)) -> &mut F {
        self.check_index(i, j);
        &mut self.data[i * self.cols + j]
    }
}

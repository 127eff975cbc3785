//! Error types. Each names the shapes involved so a failed construction can be
//! traced without a debugger.

use std::fmt;

/// A matrix could not be built or combined because of its shape.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ShapeError {
    /// `from_rows`: row `row` has `found` entries where row 0 has `expected`.
    Ragged {
        row: usize,
        expected: usize,
        found: usize,
    },
    /// `from_row_major`: the data length is not rows·cols.
    DataLength {
        rows: usize,
        cols: usize,
        found: usize,
    },
    /// A binary operation got operands of incompatible shapes.
    Mismatch {
        op: &'static str,
        left: (usize, usize),
        right: (usize, usize),
    },
}

impl fmt::Display for ShapeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ShapeError::Ragged {
                row,
                expected,
                found,
            } => {
                write!(
                    f,
                    "ragged rows: row {row} has {found} entries, row 0 has {expected}"
                )
            }
            ShapeError::DataLength { rows, cols, found } => {
                write!(
                    f,
                    "{rows}x{cols} matrix needs {} entries, got {found}",
                    rows * cols
                )
            }
            ShapeError::Mismatch { op, left, right } => write!(
                f,
                "{op}: incompatible shapes {}x{} and {}x{}",
                left.0, left.1, right.0, right.1
            ),
        }
    }
}

impl std::error::Error for ShapeError {}

/// Why `solve` found no unique solution.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SolveError {
    /// `solve` needs a square coefficient matrix (see `solve_any` otherwise).
    NotSquare { rows: usize, cols: usize },
    /// The right-hand side has `rhs_rows` rows, the system has `rows` equations.
    DimensionMismatch { rows: usize, rhs_rows: usize },
    /// The coefficient matrix is exactly singular.
    Singular,
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolveError::NotSquare { rows, cols } => {
                write!(f, "solve needs a square matrix, got {rows}x{cols}")
            }
            SolveError::DimensionMismatch { rows, rhs_rows } => {
                write!(f, "right-hand side has {rhs_rows} rows, system has {rows}")
            }
            SolveError::Singular => write!(f, "matrix is singular"),
        }
    }
}

impl std::error::Error for SolveError {}

/// A double could not be read as an exact rational.
#[derive(Clone, Debug, PartialEq)]
pub enum FromF64Error {
    /// NaN or ±∞ at (row, col): not a real number.
    NonFinite {
        row: usize,
        col: usize,
        value: f64,
    },
    Shape(ShapeError),
}

impl fmt::Display for FromF64Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FromF64Error::NonFinite { row, col, value } => {
                write!(f, "entry ({row}, {col}) is {value}, not a finite number")
            }
            FromF64Error::Shape(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for FromF64Error {}

impl From<ShapeError> for FromF64Error {
    fn from(e: ShapeError) -> Self {
        FromF64Error::Shape(e)
    }
}

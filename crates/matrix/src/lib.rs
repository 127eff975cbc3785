//! Exact dense matrices over any [`Field`](rotorproof_field::Field): the
//! [`Matrix`] type with its ring operations, and the exact linear algebra the
//! design checks rest on — Bareiss determinants and leading principal minors,
//! rank, reduced row echelon form, nullspaces, linear solves, inverses, the
//! LDU decomposition ([`Ldu`]), minimum-norm right inverses and Berkowitz
//! characteristic polynomials — plus bridges to nalgebra doubles for
//! numeric cross-checks (the tests also compare against faer, a dev-dependency).
//!
//! Invariants: every result is exact (entries are field elements, zero tests
//! are exact, no tolerance anywhere); a matrix's shape is fixed at
//! construction and its row-major storage always holds rows·cols entries;
//! every algorithm is written once over `Field`, so the same code serves Q,
//! Q(√2,√3) and rational-function fields such as Q(s). Only sign questions
//! (Sylvester's criterion, minor signs) and the f64 bridges ask for an
//! `OrderedField`. Algorithms return values and typed errors, never print.
//! Shape mismatches in operators are programming errors and panic with the
//! shapes in the message; `checked_*`, `solve` and the constructors return
//! them as errors instead.
//!
//! This crate deliberately knows nothing of polynomials as such (a
//! characteristic polynomial is returned as its coefficient vector) nor of
//! aircraft, actuators or control laws.
//!
//! ```
//! use rotorproof_field::Q;
//! use rotorproof_matrix::Matrix;
//!
//! let k = Matrix::from_rows(vec![
//!     vec![Q::from(4), Q::from(2)],
//!     vec![Q::from(2), Q::from(3)],
//! ])?;
//! assert_eq!(k.determinant(), Q::from(8));
//! assert_eq!(k.leading_principal_minors(), vec![Q::from(4), Q::from(8)]);
//! let ldu = k.ldu().expect("Δ_1 ≠ 0");
//! assert_eq!(ldu.reconstruct(), k);
//! assert_eq!(&k * &k.inverse().expect("nonsingular"), Matrix::identity(2));
//! # Ok::<(), rotorproof_matrix::ShapeError>(())
//! ```

mod charpoly;
mod determinant;
mod display;
mod elimination;
mod error;
mod ldu;
mod matrix;
mod numeric;
mod ops;
mod ordered;

pub use error::{FromF64Error, ShapeError, SolveError};
pub use ldu::Ldu;
pub use matrix::Matrix;

//! Sign questions, which need an ordered field; everything else in the crate
//! is written over a bare `Field`.

use crate::Matrix;
use rotorproof_field::{OrderedField, Sign};

impl<F: OrderedField> Matrix<F> {
    /// The exact signs of Δ_1, …, Δ_n.
    ///
    /// # Panics
    /// If the matrix is not square.
    pub fn leading_principal_minor_signs(&self) -> Vec<Sign> {
        self.leading_principal_minors()
            .iter()
            .map(F::sign)
            .collect()
    }

    /// Sylvester's criterion: symmetric with every leading principal minor
    /// positive. A non-symmetric matrix is reported as not positive definite.
    pub fn is_positive_definite(&self) -> bool {
        self.is_symmetric() && self.leading_principal_minors().iter().all(F::is_positive)
    }
}

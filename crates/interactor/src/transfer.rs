//! The transfer matrix G(s) = C(sI − A)⁻¹B as exact rational functions, two
//! independent ways: from the characteristic polynomial and Markov parameters
//! (fast), and by Gauss–Jordan elimination over F(s) (a cross-check).

use crate::SystemError;
use crate::system::{MarkovSeq, StateSpace, check_shapes};
use rotorproof_field::Field;
use rotorproof_matrix::Matrix;
use rotorproof_poly::{Poly, RatFn};

/// G(s) = C(sI − A)⁻¹B with every entry in lowest terms.
///
/// Faddeev–LeVerrier in Markov form: with χ(s) = det(sI − A) = Σ c_k s^k
/// (c_n = 1), adj(sI − A) = Σ_{k<n} s^k B_k where
/// B_k = Σ_{l=0}^{n−1−k} c_{k+1+l} A^l (from (sI − A)·adj = χ·I), so
/// C·adj(sI − A)·B = Σ_k s^k Σ_l c_{k+1+l} C·A^l·B. Only the n Markov
/// parameters and χ are needed; no division happens until each entry is
/// reduced against χ.
pub fn transfer_matrix<F: Field>(
    a: &Matrix<F>,
    b: &Matrix<F>,
    c: &Matrix<F>,
) -> Result<Matrix<RatFn<F>>, SystemError> {
    check_shapes(a, b, c)?;
    Ok(transfer_unchecked(a, b, c))
}

/// G(s) by solving (sI − A)X = B over F(s) with the matrix crate's
/// elimination, then C·X. Slower; exists to check [`transfer_matrix`]
/// independently of the Markov-parameter code.
pub fn transfer_matrix_by_elimination<F: Field>(
    a: &Matrix<F>,
    b: &Matrix<F>,
    c: &Matrix<F>,
) -> Result<Matrix<RatFn<F>>, SystemError> {
    check_shapes(a, b, c)?;
    let n = a.rows();
    let lift = |m: &Matrix<F>| m.map(|x| RatFn::constant(x.clone()));
    let si_a = Matrix::from_fn(n, n, |i, j| {
        let e = RatFn::constant(a[(i, j)].clone());
        if i == j { RatFn::x() - e } else { -e }
    });
    // det(sI − A) = χ(s) is monic of degree n, never the zero function.
    let x = si_a.solve(&lift(b)).expect(
        "sI - A is nonsingular over F(s): its determinant is the monic characteristic polynomial",
    );
    Ok(&lift(c) * &x)
}

impl<F: Field> StateSpace<F> {
    /// G(s) = C(sI − A)⁻¹B; see [`transfer_matrix`].
    pub fn transfer_matrix(&self) -> Matrix<RatFn<F>> {
        transfer_unchecked(self.a(), self.b(), self.c())
    }
}

fn transfer_unchecked<F: Field>(a: &Matrix<F>, b: &Matrix<F>, c: &Matrix<F>) -> Matrix<RatFn<F>> {
    let n = a.rows();
    let (p, m) = (c.rows(), b.cols());
    let chi = a.characteristic_polynomial_coeffs();
    let mut seq = MarkovSeq::new(a, b, c);
    let markov: Vec<Matrix<F>> = (0..n).map(|l| seq.get(l).clone()).collect();
    // numer[k] is the matrix coefficient of s^k in C·adj(sI − A)·B.
    let numer: Vec<Matrix<F>> = (0..n)
        .map(|k| {
            (0..n - k).fold(Matrix::zeros(p, m), |acc, l| {
                &acc + &markov[l].scale(&chi[k + 1 + l])
            })
        })
        .collect();
    let den = Poly::from_coeffs(chi);
    Matrix::from_fn(p, m, |i, j| {
        let num = Poly::from_coeffs(numer.iter().map(|nk| nk[(i, j)].clone()).collect());
        // χ is monic, so this never fails.
        RatFn::new(num, den.clone()).unwrap_or_default()
    })
}

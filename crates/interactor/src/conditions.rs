//! The MRAC plant assumptions of dissertation §2.3 that need only linear
//! algebra on (A, B, C):
//!
//! * (A1) zeros in the open left half plane, via the zero polynomial
//!   z(s) = det [[sI − A, −B], [C, 0]];
//! * (A2) (A, B) stabilizable and (A, C) detectable, via the characteristic
//!   polynomial of the uncontrollable (unobservable) block;
//! * (A3) G full rank with a known interactor, and (A4) every Δ_k(K_p) ≠ 0
//!   with known signs, via [`crate::left_interactor_with_shift`].

use crate::system::{StateSpace, check_shapes};
use crate::{
    Interactor, InteractorError, SystemError, ZeroError, left_interactor_with_shift, sign_pattern,
};
use rotorproof_field::{Field, OrderedField, Q};
use rotorproof_matrix::Matrix;
use rotorproof_poly::{Poly, routh_hurwitz};

/// z(s) = det [[sI − A, −B], [C, 0]] for a square system, exactly.
///
/// By the Schur complement z(s) = det(sI − A)·det G(s), so z ≢ 0 iff G has
/// full rank, and its roots are the invariant zeros: the transmission zeros
/// of G together with any input/output decoupling zeros. Requiring all of
/// them in the open left half plane is therefore (A1) or stronger; the two
/// agree for a minimal realisation. A nonzero constant z means no finite
/// zeros. Only n rows contain s, so deg z ≤ n: z is interpolated exactly
/// from its values at s = 0, 1, …, n (Newton divided differences).
pub fn zero_polynomial<F: Field>(
    a: &Matrix<F>,
    b: &Matrix<F>,
    c: &Matrix<F>,
) -> Result<Poly<F>, ZeroError> {
    check_shapes(a, b, c)?;
    if c.rows() != b.cols() {
        return Err(ZeroError::NotSquare {
            outputs: c.rows(),
            inputs: b.cols(),
        });
    }
    let n = a.rows();
    let xs: Vec<F> = (0..=n).map(|k| F::from_i64(k as i64)).collect();
    let ys: Vec<F> = xs
        .iter()
        .map(|x| system_matrix_at(a, b, c, x).determinant())
        .collect();
    Ok(newton_interpolate(&xs, &ys))
}

/// [[x·I − A, −B], [C, 0]].
fn system_matrix_at<F: Field>(a: &Matrix<F>, b: &Matrix<F>, c: &Matrix<F>, x: &F) -> Matrix<F> {
    let (n, m) = (a.rows(), b.cols());
    Matrix::from_fn(n + m, n + m, |i, j| match (i < n, j < n) {
        (true, true) if i == j => x.sub_ref(&a[(i, j)]),
        (true, true) => -a[(i, j)].clone(),
        (true, false) => -b[(i, j - n)].clone(),
        (false, true) => c[(i - n, j)].clone(),
        (false, false) => F::zero(),
    })
}

/// The polynomial of degree < len through (x_k, y_k), x_k distinct.
fn newton_interpolate<F: Field>(xs: &[F], ys: &[F]) -> Poly<F> {
    let mut coef = ys.to_vec();
    for level in 1..xs.len() {
        for k in (level..xs.len()).rev() {
            let dx = xs[k].sub_ref(&xs[k - level]);
            // Distinct nodes: dx ≠ 0 in characteristic zero.
            coef[k] = coef[k]
                .sub_ref(&coef[k - 1])
                .checked_div(&dx)
                .unwrap_or_else(F::zero);
        }
    }
    // Horner on the Newton basis: p = c_0 + (s − x_0)(c_1 + (s − x_1)(…)).
    coef.iter()
        .zip(xs)
        .rev()
        .fold(Poly::zero(), |acc, (ck, xk)| {
            acc.mul_ref(&Poly::from_coeffs(vec![-xk.clone(), F::one()]))
                .add_ref(&Poly::constant(ck.clone()))
        })
}

/// The controllable/uncontrollable split of (A, B).
#[derive(Clone, Debug, PartialEq)]
pub struct ControllabilitySplit<F: Field> {
    /// Dimension r of the controllable subspace, rank [B, AB, …, A^{n−1}B].
    pub rank: usize,
    /// T = [V W]: V spans the controllable subspace, W completes a basis.
    pub basis: Matrix<F>,
    /// T⁻¹·A·T = [[A11, A12], [0, A22]].
    pub transformed: Matrix<F>,
    /// det(sI − A22), monic; 1 when (A, B) is controllable.
    pub uncontrollable_polynomial: Poly<F>,
}

/// Splits off the uncontrollable modes by an exact change of basis.
///
/// The controllable subspace is spanned by the pivot columns of the Krylov
/// matrix [B, AB, …, A^{n−1}B]; adding the pivot columns of the identity
/// that follow in rref([V | I]) completes it to a basis T. The subspace is
/// A-invariant, so T⁻¹AT is block upper triangular and the eigenvalues of
/// A22 are exactly the uncontrollable modes.
pub fn controllability_split<F: Field>(
    a: &Matrix<F>,
    b: &Matrix<F>,
) -> Result<ControllabilitySplit<F>, SystemError> {
    let c = Matrix::zeros(0, a.cols());
    check_shapes(a, b, &c)?;
    let n = a.rows();
    let v = krylov_basis(a, b);
    let r = v.cols();
    let t = complete_basis(&v, n);
    let at = a * &t;
    // T is a basis, hence invertible.
    let transformed = t.solve(&at).unwrap_or_else(|_| Matrix::zeros(n, n));
    let rest: Vec<usize> = (r..n).collect();
    let a22 = transformed.submatrix(&rest, &rest);
    let uncontrollable_polynomial = Poly::from_coeffs(a22.characteristic_polynomial_coeffs());
    Ok(ControllabilitySplit {
        rank: r,
        basis: t,
        transformed,
        uncontrollable_polynomial,
    })
}

/// Independent columns of [B, AB, …, A^{n−1}B] spanning the controllable subspace.
fn krylov_basis<F: Field>(a: &Matrix<F>, b: &Matrix<F>) -> Matrix<F> {
    let n = a.rows();
    let mut k = b.clone();
    let mut block = b.clone();
    for _ in 1..n {
        block = a * &block;
        k = k.hstack(&block).unwrap_or_else(|_| k.clone());
    }
    let (_, pivots) = k.rref();
    k.select_columns(&pivots)
}

/// [V W] with W chosen among the unit vectors.
fn complete_basis<F: Field>(v: &Matrix<F>, n: usize) -> Matrix<F> {
    let aug = v
        .hstack(&Matrix::identity(n))
        .unwrap_or_else(|_| Matrix::identity(n));
    let (_, pivots) = aug.rref();
    aug.select_columns(&pivots)
}

/// det(sI − A22) of the uncontrollable block of (A, B) (1 if controllable).
pub fn uncontrollable_polynomial<F: Field>(
    a: &Matrix<F>,
    b: &Matrix<F>,
) -> Result<Poly<F>, SystemError> {
    Ok(controllability_split(a, b)?.uncontrollable_polynomial)
}

/// The polynomial of the unobservable modes of (A, C), by duality with (Aᵀ, Cᵀ).
pub fn unobservable_polynomial<F: Field>(
    a: &Matrix<F>,
    c: &Matrix<F>,
) -> Result<Poly<F>, SystemError> {
    if c.cols() != a.rows() {
        return Err(SystemError::OutputMatrixCols {
            states: a.rows(),
            found: c.cols(),
        });
    }
    uncontrollable_polynomial(&a.transpose(), &c.transpose())
}

/// (A2, first half): every uncontrollable mode has negative real part.
pub fn is_stabilizable<F: OrderedField>(a: &Matrix<F>, b: &Matrix<F>) -> Result<bool, SystemError> {
    Ok(routh_hurwitz(&uncontrollable_polynomial(a, b)?).is_hurwitz())
}

/// (A2, second half): every unobservable mode has negative real part.
pub fn is_detectable<F: OrderedField>(a: &Matrix<F>, c: &Matrix<F>) -> Result<bool, SystemError> {
    Ok(routh_hurwitz(&unobservable_polynomial(a, c)?).is_hurwitz())
}

/// (A1) for an ordered field: z ≢ 0 and every root of z in the open left
/// half plane (a nonzero constant, no finite zeros, passes).
pub fn is_minimum_phase<F: OrderedField>(z: &Poly<F>) -> bool {
    routh_hurwitz(z).is_hurwitz()
}

/// (A1)–(A4) for one operating point, exactly.
#[derive(Clone, Debug, PartialEq)]
pub struct DesignReport<F: Field> {
    pub zero_polynomial: Poly<F>,
    /// (A1).
    pub minimum_phase: bool,
    pub uncontrollable_polynomial: Poly<F>,
    pub unobservable_polynomial: Poly<F>,
    /// (A2).
    pub stabilizable: bool,
    pub detectable: bool,
    /// (A3): the interactor, or why G has none (not full rank).
    pub interactor: Result<Interactor<F>, InteractorError>,
    /// Δ_1..Δ_M of K_p (empty without an interactor).
    pub minors: Vec<F>,
    /// (A4): every Δ_k ≠ 0.
    pub minors_nonzero: bool,
    /// Signs of Δ_k, e.g. "+---".
    pub sign_pattern: String,
}

impl<F: Field> DesignReport<F> {
    /// All of (A1)–(A4) hold.
    pub fn all_hold(&self) -> bool {
        self.minimum_phase
            && self.stabilizable
            && self.detectable
            && self.interactor.is_ok()
            && self.minors_nonzero
    }
}

/// Checks (A1)–(A4) for a square system; d_i = (s + shift)^{k_i}.
pub fn design_conditions<F: OrderedField>(
    sys: &StateSpace<F>,
    shift: &Q,
) -> Result<DesignReport<F>, ZeroError> {
    let (a, b, c) = (sys.a(), sys.b(), sys.c());
    let zero_polynomial = zero_polynomial(a, b, c)?;
    let uncontrollable_polynomial = uncontrollable_polynomial(a, b)?;
    let unobservable_polynomial = unobservable_polynomial(a, c)?;
    let interactor = left_interactor_with_shift(a, b, c, shift);
    let minors = interactor
        .as_ref()
        .map(Interactor::minors)
        .unwrap_or_default();
    Ok(DesignReport {
        minimum_phase: is_minimum_phase(&zero_polynomial),
        stabilizable: routh_hurwitz(&uncontrollable_polynomial).is_hurwitz(),
        detectable: routh_hurwitz(&unobservable_polynomial).is_hurwitz(),
        minors_nonzero: interactor.is_ok() && minors.iter().all(|d| !d.is_zero()),
        sign_pattern: sign_pattern(&minors),
        zero_polynomial,
        uncontrollable_polynomial,
        unobservable_polynomial,
        interactor,
        minors,
    })
}

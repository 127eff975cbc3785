//! Diagonal input compensation G(s)·W_c(s) (dissertation §7.2, (7.11)–(7.27)):
//! W_c is realised as a state-space system and connected in series in front
//! of the plant, so the compensated plant is again an (A, B, C) triple and
//! the Markov-parameter interactor applies unchanged.

use crate::system::StateSpace;
use crate::{CompensatorError, Interactor, InteractorError, left_interactor_with_shift};
use rotorproof_field::{Field, Q};
use rotorproof_matrix::Matrix;
use rotorproof_poly::{Poly, RatFn};

/// A realisation ẋ_c = A_c x_c + B_c v, u = C_c x_c + D_c v of W_c(s).
#[derive(Clone, Debug, PartialEq)]
pub struct Realization<F> {
    pub a: Matrix<F>,
    pub b: Matrix<F>,
    pub c: Matrix<F>,
    pub d: Matrix<F>,
}

/// The block-diagonal realisation of diag(w_1..w_M), each w_j proper and
/// nonzero, in controllable canonical form.
///
/// For w = n(s)/d(s) in lowest terms with d monic of degree q:
/// w = D + ñ(s)/d(s) with D = [s^q]n and deg ñ < q; A_c is the companion
/// matrix of d (ones above the diagonal, last row −d_0..−d_{q−1}),
/// B_c = e_q, C_c = (ñ_0..ñ_{q−1}). Being in lowest terms makes each block
/// minimal, so the compensator adds no hidden modes beyond the poles of w.
pub fn realize_diagonal<F: Field>(w: &[RatFn<F>]) -> Result<Realization<F>, CompensatorError> {
    let blocks: Vec<Block<F>> = w
        .iter()
        .enumerate()
        .map(|(j, wj)| realize_one(j, wj))
        .collect::<Result<_, _>>()?;
    let q: usize = blocks.iter().map(|b| b.den.len()).sum();
    let m = w.len();
    let mut a = Matrix::zeros(q, q);
    let mut b = Matrix::zeros(q, m);
    let mut c = Matrix::zeros(m, q);
    let mut d = Matrix::zeros(m, m);
    let mut off = 0;
    for (j, blk) in blocks.iter().enumerate() {
        let qj = blk.den.len();
        for r in 0..qj {
            if r + 1 < qj {
                a[(off + r, off + r + 1)] = F::one();
            }
            a[(off + qj - 1, off + r)] = -blk.den[r].clone();
            c[(j, off + r)] = blk.num[r].clone();
        }
        if qj > 0 {
            b[(off + qj - 1, j)] = F::one();
        }
        d[(j, j)] = blk.feedthrough.clone();
        off += qj;
    }
    Ok(Realization { a, b, c, d })
}

/// One SISO block: den = d_0..d_{q−1} (monic d implied), num = ñ_0..ñ_{q−1}.
struct Block<F> {
    den: Vec<F>,
    num: Vec<F>,
    feedthrough: F,
}

fn realize_one<F: Field>(j: usize, w: &RatFn<F>) -> Result<Block<F>, CompensatorError> {
    if w.is_zero() {
        return Err(CompensatorError::Zero { index: j });
    }
    if !w.is_proper() {
        return Err(CompensatorError::Improper { index: j });
    }
    let (num, den) = (w.numer(), w.denom());
    let q = den.degree().unwrap_or(0);
    let feedthrough = num.coeff(q);
    // ñ = n − D·d has degree < q; d is monic (RatFn's canonical form).
    let rest = num.sub_ref(&den.scale(&feedthrough));
    Ok(Block {
        den: (0..q).map(|k| den.coeff(k)).collect(),
        num: (0..q).map(|k| rest.coeff(k)).collect(),
        feedthrough,
    })
}

/// The series connection u = W_c(s)·v into the plant: state (x, x_c),
///
/// ```text
///   A = [[A_p, B_p·C_c], [0, A_c]],  B = [[B_p·D_c], [B_c]],  C = [C_p, 0]
/// ```
///
/// whose transfer matrix is G_p(s)·W_c(s) (strictly proper, as G_p is).
pub fn series_with_compensator<F: Field>(
    plant: &StateSpace<F>,
    w: &[RatFn<F>],
) -> Result<StateSpace<F>, CompensatorError> {
    if w.len() != plant.inputs() {
        return Err(CompensatorError::WrongLength {
            inputs: plant.inputs(),
            found: w.len(),
        });
    }
    let r = realize_diagonal(w)?;
    let (n, q) = (plant.states(), r.a.rows());
    let bc = plant.b() * &r.c;
    let bd = plant.b() * &r.d;
    let a = Matrix::from_fn(n + q, n + q, |i, j| match (i < n, j < n) {
        (true, true) => plant.a()[(i, j)].clone(),
        (true, false) => bc[(i, j - n)].clone(),
        (false, true) => F::zero(),
        (false, false) => r.a[(i - n, j - n)].clone(),
    });
    let b = Matrix::from_fn(n + q, w.len(), |i, j| {
        if i < n {
            bd[(i, j)].clone()
        } else {
            r.b[(i - n, j)].clone()
        }
    });
    let c = Matrix::from_fn(plant.outputs(), n + q, |i, j| {
        if j < n {
            plant.c()[(i, j)].clone()
        } else {
            F::zero()
        }
    });
    // Shapes agree by construction; map the impossible error rather than panic.
    StateSpace::new(a, b, c).map_err(|error| CompensatorError::System { index: 0, error })
}

/// The interactors of a set of operating conditions after one common
/// compensator W_c.
#[derive(Clone, Debug, PartialEq)]
pub struct CompensationReport<F: Field> {
    /// The compensated plants (A, B, C), one per condition.
    pub compensated: Vec<StateSpace<F>>,
    /// Their modified left interactors (K_pc inside), or why none exists.
    pub interactors: Vec<Result<Interactor<F>, InteractorError>>,
    /// Every interactor exists, is diagonal, and all ξ_m are identical:
    /// one reference model W_m = ξ_m⁻¹ serves the whole set.
    pub uniform_diagonal: bool,
}

impl<F: Field> CompensationReport<F> {
    /// K_pc of condition `i`, if its interactor exists.
    pub fn kpc(&self, i: usize) -> Option<&Matrix<F>> {
        self.interactors.get(i)?.as_ref().ok().map(|x| &x.kp)
    }
}

/// Compensates every condition with the same W_c = diag(w) and compares
/// the resulting interactors (d_i = (s + shift)^{k_i}).
pub fn compensate<F: Field>(
    conditions: &[StateSpace<F>],
    w: &[RatFn<F>],
    shift: &Q,
) -> Result<CompensationReport<F>, CompensatorError> {
    if conditions.is_empty() {
        return Err(CompensatorError::NoConditions);
    }
    let compensated: Vec<StateSpace<F>> = conditions
        .iter()
        .enumerate()
        .map(|(index, p)| {
            series_with_compensator(p, w).map_err(|e| match e {
                CompensatorError::System { error, .. } => CompensatorError::System { index, error },
                other => other,
            })
        })
        .collect::<Result<_, _>>()?;
    let interactors: Vec<Result<Interactor<F>, InteractorError>> = compensated
        .iter()
        .map(|p| left_interactor_with_shift(p.a(), p.b(), p.c(), shift))
        .collect();
    let uniform_diagonal = uniform_diagonal(&interactors);
    Ok(CompensationReport {
        compensated,
        interactors,
        uniform_diagonal,
    })
}

fn uniform_diagonal<F: Field>(interactors: &[Result<Interactor<F>, InteractorError>]) -> bool {
    let Some(Ok(first)) = interactors.first() else {
        return false;
    };
    interactors
        .iter()
        .all(|x| x.as_ref().is_ok_and(|x| x.diagonal && x.same_xi(first)))
}

/// w(s) = 1/(s + b)^k, the building block of (7.11).
pub fn lag<F: Field>(b: &F, k: u32) -> RatFn<F> {
    let den = Poly::from_coeffs(vec![b.clone(), F::one()]).pow(k);
    RatFn::new(Poly::one(), den).unwrap_or_default()
}

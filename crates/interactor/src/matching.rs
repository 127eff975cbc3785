//! The nominal controller of (6.12)–(6.18): plant–model matching for the
//! reference model W_m(s) = ξ_m(s)⁻¹, and the offset rejection k_f*.
//!
//! With ξ_m(s) = Σ_k Ξ_k s^k, the interactor's structure makes
//! ξ_m(s)·y = Φ·x + K_p·u with Φ = Σ_k Ξ_k·C·A^k (every lower Markov term
//! cancels), so u = K_x*ᵀx + K_r*r with K_r* = K_p⁻¹ and K_x*ᵀ = −K_p⁻¹·Φ gives
//! ξ_m(s)·y = r exactly: the closed loop is ξ_m(s)⁻¹. [`closed_loop_matches`]
//! checks that by rational-function arithmetic instead of trusting the argument.

use crate::interactor::Interactor;
use crate::system::StateSpace;
use crate::transfer::transfer_matrix;
use rotorproof_field::Field;
use rotorproof_matrix::Matrix;
use rotorproof_poly::RatFn;

/// K_x*ᵀ (M × n), K_r* (M × M) and, when the closed loop has no pole at 0,
/// the offset rejection k_f* (M × 1) of (6.18).
#[derive(Clone, Debug, PartialEq)]
pub struct Matching<F> {
    pub kx_t: Matrix<F>,
    pub kr: Matrix<F>,
    pub kf: Option<Matrix<F>>,
}

/// Φ = Σ_k Ξ_k·C·A^k, the state part of ξ_m(s)·y.
fn state_part<F: Field>(sys: &StateSpace<F>, x: &Interactor<F>) -> Matrix<F> {
    let m = x.xi.rows();
    let degree = (0..m)
        .flat_map(|i| (0..m).map(move |j| (i, j)))
        .filter_map(|(i, j)| x.xi[(i, j)].degree())
        .max()
        .unwrap_or(0);
    let mut c_ak = sys.c().clone();
    let mut phi = Matrix::zeros(m, sys.states());
    for k in 0..=degree {
        let xi_k = Matrix::from_fn(m, m, |i, j| x.xi[(i, j)].coeff(k));
        phi = &phi + &(&xi_k * &c_ak);
        c_ak = &c_ak * sys.a();
    }
    phi
}

/// The nominal matching parameters; `None` when K_p is singular (no interactor
/// then exists, so callers have already failed (A3)). `offset` is f(x_o, u_o).
pub fn nominal_matching<F: Field>(
    sys: &StateSpace<F>,
    x: &Interactor<F>,
    offset: &Matrix<F>,
) -> Option<Matching<F>> {
    let kr = x.kp.inverse()?;
    let kx_t = -(&kr * &state_part(sys, x));
    let a_cl = sys.a() + &(sys.b() * &kx_t);
    let kf = a_cl.inverse().and_then(|inv| {
        let d_mat = -(&(sys.c() * &inv) * sys.b());
        let d_vec = -(&(sys.c() * &inv) * offset);
        d_mat.inverse().map(|dinv| -(&dinv * &d_vec))
    });
    Some(Matching { kx_t, kr, kf })
}

/// C(sI − A − B·K_x*ᵀ)⁻¹·B·K_r* equals ξ_m(s)⁻¹, checked as ξ_m(s)·G_cl(s) = I
/// over F(s).
pub fn closed_loop_matches<F: Field>(
    sys: &StateSpace<F>,
    x: &Interactor<F>,
    m: &Matching<F>,
) -> bool {
    let a_cl = sys.a() + &(sys.b() * &m.kx_t);
    let Ok(g_cl) = transfer_matrix(&a_cl, &(sys.b() * &m.kr), sys.c()) else {
        return false;
    };
    let xi = x.xi.map(|p| RatFn::from_poly(p.clone()));
    let product = &xi * &g_cl;
    let n = product.rows();
    (0..n).all(|i| {
        (0..n).all(|j| {
            let want = if i == j { RatFn::one() } else { RatFn::zero() };
            (product[(i, j)].clone() - want).is_zero()
        })
    })
}

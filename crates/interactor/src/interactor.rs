//! The modified left interactor ξ_m(s) and the high-frequency gain
//! K_p = lim_{s→∞} ξ_m(s)G(s), built row by row from Markov parameters
//! (Tao, *Adaptive Control Design and Analysis*, 2003; dissertation (2.16)–(2.17)).
//!
//! A polynomial row p(s) = Σ_j p_j s^j times G(s) = Σ_{k≥1} C·A^{k−1}·B·s^{−k}
//! has coefficient Σ_j p_j·C·A^{j+m−1}·B at s^{−m}. Equivalently
//! p(s)G(s) = (polynomial part) + C·p(A)·(sI − A)⁻¹·B, so once the row
//! product is strictly proper it is identically zero exactly when its first
//! n coefficients vanish (Cayley–Hamilton). Every decision below is one of
//! these exact coefficient tests.

use crate::system::{MarkovSeq, RelativeDegrees, check_shapes};
use crate::{InteractorError, LimitError, SystemError};
use rotorproof_field::{Field, OrderedField, Q};
use rotorproof_matrix::Matrix;
use rotorproof_poly::{Poly, RatFn};

/// A modified left interactor and its high-frequency gain.
///
/// Invariants (established by [`left_interactor_with_shift`]): `xi` is
/// M×M lower triangular with diagonal entries `(s + shift)^{row_degrees[i]}`,
/// `kp = lim_{s→∞} xi(s)·G(s)` is finite and nonsingular, and `diagonal`
/// says whether every off-diagonal entry of `xi` is zero.
#[derive(Clone, Debug, PartialEq)]
pub struct Interactor<F: Field> {
    pub xi: Matrix<Poly<F>>,
    pub kp: Matrix<F>,
    pub diagonal: bool,
    /// k_i = deg d_i(s); their sum is the relative degree of det G(s).
    pub row_degrees: Vec<usize>,
    /// The `a` of d_i(s) = (s + a)^{k_i}, embedded in F.
    pub shift: F,
}

/// ξ_m with d_i(s) = (s + 1)^{k_i}.
pub fn left_interactor<F: Field>(
    a: &Matrix<F>,
    b: &Matrix<F>,
    c: &Matrix<F>,
) -> Result<Interactor<F>, InteractorError> {
    left_interactor_with_shift(a, b, c, &Q::from(1))
}

/// ξ_m with d_i(s) = (s + shift)^{k_i}; `shift` must be a positive rational
/// so that every d_i is stable.
///
/// Tao's construction: row i starts as (s + a)^k·e_iᵀ with k the relative
/// degree of row i of G, whose limit row is (C·A^{k−1}·B)_i. If that row is
/// a combination Σ α_j·(row j of K_p) of the rows already accepted, subtracting
/// Σ α_j ξ_j(s) cancels it; the difference times G is then strictly proper
/// of some relative degree r, and multiplying by (s + a)^r gives a new
/// finite limit, which is tested again. Lower triangularity and the
/// (s + a)-power diagonal are preserved because the rows above have zeros
/// right of their diagonal. If the remainder vanishes identically, or the
/// degrees exceed what a full-rank G allows, G is not full rank.
pub fn left_interactor_with_shift<F: Field>(
    a: &Matrix<F>,
    b: &Matrix<F>,
    c: &Matrix<F>,
    shift: &Q,
) -> Result<Interactor<F>, InteractorError> {
    check_shapes(a, b, c)?;
    if c.rows() != b.cols() {
        return Err(InteractorError::NotSquare {
            outputs: c.rows(),
            inputs: b.cols(),
        });
    }
    if !shift.is_positive() {
        return Err(InteractorError::ShiftNotPositive);
    }
    Builder::new(MarkovSeq::new(a, b, c), F::from_q(shift)).run()
}

/// Row-by-row state of Tao's construction.
struct Builder<'a, F> {
    seq: MarkovSeq<'a, F>,
    /// s + a.
    lin: Poly<F>,
    shift: F,
    rows: Vec<Vec<Poly<F>>>,
    kp_rows: Vec<Vec<F>>,
    degrees: Vec<usize>,
}

impl<'a, F: Field> Builder<'a, F> {
    fn new(seq: MarkovSeq<'a, F>, shift: F) -> Self {
        let lin = Poly::from_coeffs(vec![shift.clone(), F::one()]);
        Builder {
            seq,
            lin,
            shift,
            rows: Vec::new(),
            kp_rows: Vec::new(),
            degrees: Vec::new(),
        }
    }

    fn run(mut self) -> Result<Interactor<F>, InteractorError> {
        let n = self.seq.states();
        let markov: Vec<Matrix<F>> = (0..n.max(1)).map(|k| self.seq.get(k).clone()).collect();
        let rel = RelativeDegrees::from_markov(&markov);
        for (i, k) in rel.rows.iter().enumerate() {
            let k = k.ok_or(InteractorError::NotFullRank { row: i })?;
            self.add_row(i, k)?;
        }
        Ok(self.finish())
    }

    /// Finds row i of ξ_m and of K_p, starting from (s + a)^k·e_iᵀ.
    fn add_row(&mut self, i: usize, k: usize) -> Result<(), InteractorError> {
        let m = self.kp_rows_len();
        let n = self.seq.states();
        // If rows 0..=i of G are independent, the construction on them ends
        // with limit rows K' of full row rank; on columns J with K'_J
        // nonsingular, ξ' is an interactor of the square G_J, so
        // Σ_{j≤i} k_j = reldeg det G_J = n − deg z_J(s) ≤ n. Exceeding that
        // proves row i depends on the rows above, and stops the loop when the
        // dependence has no finite expansion in 1/(s + a).
        let budget = n
            .checked_sub(self.degrees.iter().sum::<usize>())
            .ok_or(InteractorError::NotFullRank { row: i })?;
        let mut row: Vec<Poly<F>> = (0..m)
            .map(|j| {
                if j == i {
                    self.lin.pow(k as u32)
                } else {
                    Poly::zero()
                }
            })
            .collect();
        let mut deg = k;
        loop {
            if deg > budget {
                return Err(InteractorError::NotFullRank { row: i });
            }
            let eta = self.coefficient(&row, 0);
            let Some(alpha) = express(&eta, &self.kp_rows) else {
                self.rows.push(row);
                self.kp_rows.push(eta);
                self.degrees.push(deg);
                return Ok(());
            };
            row = self.cancel(row, &alpha);
            let r = (1..=n)
                .find(|&r| {
                    self.coefficient(&row, r as i64)
                        .iter()
                        .any(|x| !x.is_zero())
                })
                .ok_or(InteractorError::NotFullRank { row: i })?;
            let raise = self.lin.pow(r as u32);
            row = row.iter().map(|p| p.mul_ref(&raise)).collect();
            deg += r;
        }
    }

    /// M, the number of rows (inputs = outputs here).
    fn kp_rows_len(&self) -> usize {
        self.seq.shape().0
    }

    /// row − Σ_j α_j·ξ_j.
    fn cancel(&self, row: Vec<Poly<F>>, alpha: &[F]) -> Vec<Poly<F>> {
        row.into_iter()
            .enumerate()
            .map(|(col, p)| {
                alpha
                    .iter()
                    .zip(&self.rows)
                    .fold(p, |acc, (aj, xj)| acc.sub_ref(&xj[col].scale(aj)))
            })
            .collect()
    }

    /// The coefficient of s^{−m} in row(s)·G(s): Σ_j p_j·C·A^{j+m−1}·B.
    fn coefficient(&mut self, row: &[Poly<F>], m: i64) -> Vec<F> {
        let cols = self.seq.shape().1;
        let top = row.iter().filter_map(Poly::degree).max().unwrap_or(0);
        let mut out = vec![F::zero(); cols];
        for j in 0..=top {
            let Ok(l) = usize::try_from(j as i64 + m - 1) else {
                continue;
            };
            let pj: Vec<F> = row.iter().map(|p| p.coeff(j)).collect();
            if pj.iter().all(F::is_zero) {
                continue;
            }
            let mk = self.seq.get(l);
            for (r, pr) in pj.iter().enumerate().filter(|(_, x)| !x.is_zero()) {
                for (o, x) in out.iter_mut().zip(mk.row(r)) {
                    *o = o.add_ref(&pr.mul_ref(x));
                }
            }
        }
        out
    }

    fn finish(self) -> Interactor<F> {
        let m = self.rows.len();
        let diagonal = self
            .rows
            .iter()
            .enumerate()
            .all(|(i, r)| r.iter().enumerate().all(|(j, p)| i == j || p.is_zero()));
        let xi = Matrix::from_fn(m, m, |i, j| self.rows[i][j].clone());
        let kp = Matrix::from_fn(m, m, |i, j| self.kp_rows[i][j].clone());
        Interactor {
            xi,
            kp,
            diagonal,
            row_degrees: self.degrees,
            shift: self.shift,
        }
    }
}

/// The unique α with eta = Σ α_j basis[j] (the basis rows are independent),
/// or `None` when eta is outside their span.
fn express<F: Field>(eta: &[F], basis: &[Vec<F>]) -> Option<Vec<F>> {
    if basis.is_empty() {
        return eta.iter().all(F::is_zero).then(Vec::new);
    }
    // Columns of `t` are the basis rows: t·α = etaᵀ.
    let t = Matrix::from_fn(eta.len(), basis.len(), |r, j| basis[j][r].clone());
    let alpha = t.solve_any(&Matrix::column(eta.to_vec()))?;
    Some(alpha.col(0))
}

/// lim_{s→∞} ξ(s)·G(s), computed by rational-function arithmetic on G(s)
/// (independently of the Markov-parameter construction); an error if ξG has
/// an improper entry.
pub fn limit_at_infinity<F: Field>(
    xi: &Matrix<Poly<F>>,
    g: &Matrix<RatFn<F>>,
) -> Result<Matrix<F>, LimitError> {
    if xi.cols() != g.rows() {
        return Err(LimitError::Shape {
            xi: xi.shape(),
            g: g.shape(),
        });
    }
    let prod = &xi.map(|p| RatFn::from_poly(p.clone())) * g;
    let mut out = Matrix::zeros(prod.rows(), prod.cols());
    for i in 0..prod.rows() {
        for j in 0..prod.cols() {
            out[(i, j)] = prod[(i, j)]
                .limit_at_infinity(0)
                .ok_or(LimitError::Diverges { row: i, col: j })?;
        }
    }
    Ok(out)
}

/// Audits `x` against G(s) computed by elimination over F(s)
/// ([`crate::transfer_matrix_by_elimination`]), independently of the
/// Markov parameters the interactor was built from.
pub fn verify_interactor<F: Field>(
    a: &Matrix<F>,
    b: &Matrix<F>,
    c: &Matrix<F>,
    x: &Interactor<F>,
) -> Result<InteractorCheck<F>, SystemError> {
    Ok(x.check(&crate::transfer_matrix_by_elimination(a, b, c)?))
}

/// An independent audit of an [`Interactor`] against a transfer matrix.
#[derive(Clone, Debug, PartialEq)]
pub struct InteractorCheck<F> {
    pub lower_triangular: bool,
    /// Every diagonal entry is (s + shift)^{k_i} with the recorded k_i.
    pub diagonal_powers: bool,
    /// lim ξ(s)G(s) by rational-function arithmetic.
    pub limit: Result<Matrix<F>, LimitError>,
    /// That limit equals the recorded K_p.
    pub agrees: bool,
    /// det K_p ≠ 0.
    pub nonsingular: bool,
}

impl<F> InteractorCheck<F> {
    pub fn is_valid(&self) -> bool {
        self.lower_triangular
            && self.diagonal_powers
            && self.limit.is_ok()
            && self.agrees
            && self.nonsingular
    }
}

impl<F: Field> Interactor<F> {
    /// Audits this interactor against `g` = G(s), e.g. from
    /// [`crate::transfer_matrix_by_elimination`].
    pub fn check(&self, g: &Matrix<RatFn<F>>) -> InteractorCheck<F> {
        let m = self.xi.rows();
        let lower_triangular =
            self.xi.is_square() && (0..m).all(|i| (i + 1..m).all(|j| self.xi[(i, j)].is_zero()));
        let lin = Poly::from_coeffs(vec![self.shift.clone(), F::one()]);
        let diagonal_powers = self.row_degrees.len() == m
            && (0..m).all(|i| {
                self.xi[(i, i)]
                    .sub_ref(&lin.pow(self.row_degrees[i] as u32))
                    .is_zero()
            });
        let limit = limit_at_infinity(&self.xi, g);
        // Compared by difference, so a coefficient field whose canonical
        // form is imperfect cannot cause a false mismatch.
        let agrees = limit
            .as_ref()
            .is_ok_and(|l| l.shape() == self.kp.shape() && (l - &self.kp).is_zero());
        let nonsingular = self.kp.is_square() && !self.kp.determinant().is_zero();
        InteractorCheck {
            lower_triangular,
            diagonal_powers,
            limit,
            agrees,
            nonsingular,
        }
    }

    /// Same ξ_m (entrywise difference zero) as `other`.
    pub fn same_xi(&self, other: &Interactor<F>) -> bool {
        self.xi.shape() == other.xi.shape()
            && self
                .xi
                .as_slice()
                .iter()
                .zip(other.xi.as_slice())
                .all(|(p, q)| p.sub_ref(q).is_zero())
    }

    /// (A3): G(s) has full rank, witnessed by det K_p ≠ 0.
    pub fn full_rank(&self) -> bool {
        !self.kp.determinant().is_zero()
    }

    /// The leading principal minors Δ_1..Δ_M of K_p.
    pub fn minors(&self) -> Vec<F> {
        self.kp.leading_principal_minors()
    }
}

impl<F: OrderedField> Interactor<F> {
    /// The sign pattern of Δ_1..Δ_M, e.g. "+---".
    pub fn sign_pattern(&self) -> String {
        crate::sign_pattern(&self.minors())
    }
}

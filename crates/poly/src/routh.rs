//! Exact stability tests: the Routh array (over any field, so it also works
//! with symbolic coefficients), the Routh–Hurwitz verdict (over an ordered
//! field), and an exact left/axis/right root count that never needs the
//! ε-perturbation tricks of the textbook array.

use crate::Poly;
use crate::real_roots::{Interval, count_real_roots_with_multiplicity, signed_remainder_sequence};
use crate::real_roots::{variations_at_neg_inf, variations_at_pos_inf};
use rotorproof_field::{Field, OrderedField, Sign};

/// The Routh array of `p = aₙsⁿ + … + a₀`: row 0 is `aₙ, aₙ₋₂, …`, row 1 is
/// `aₙ₋₁, aₙ₋₃, …`, and each later row is
/// `r[k][i] = (r[k−1][0]·r[k−2][i+1] − r[k−2][0]·r[k−1][i+1]) / r[k−1][0]`.
/// Construction stops after the first row whose leading entry is zero (the
/// next row would divide by it); `is_complete` tells whether all `n + 1`
/// rows were formed.
#[derive(Clone, Debug, PartialEq)]
pub struct RouthArray<F> {
    pub rows: Vec<Vec<F>>,
    degree: Option<usize>,
}

impl<F: Field> RouthArray<F> {
    /// The leading entry of each row formed, top to bottom.
    pub fn first_column(&self) -> Vec<F> {
        self.rows.iter().map(|r| r[0].clone()).collect()
    }

    /// All `n + 1` rows were formed (false for the zero polynomial).
    pub fn is_complete(&self) -> bool {
        self.degree.is_some_and(|n| self.rows.len() == n + 1)
    }
}

/// Every other coefficient from the top, starting `skip` below the leading one.
fn routh_row<F: Field>(p: &Poly<F>, n: usize, skip: usize) -> Vec<F> {
    let row: Vec<F> = (skip..=n).step_by(2).map(|i| p.coeff(n - i)).collect();
    if row.is_empty() { vec![F::zero()] } else { row }
}

/// The Routh array of `p`, generic over the field (it needs no signs).
pub fn routh_array<F: Field>(p: &Poly<F>) -> RouthArray<F> {
    let Some(n) = p.degree() else {
        return RouthArray {
            rows: Vec::new(),
            degree: None,
        };
    };
    let mut rows = vec![routh_row(p, n, 0)];
    if n >= 1 {
        rows.push(routh_row(p, n, 1));
    }
    while rows.len() < n + 1 {
        let (prev, cur) = (&rows[rows.len() - 2], &rows[rows.len() - 1]);
        let Some(pivot_inv) = cur[0].inv() else { break };
        let get = |r: &Vec<F>, i: usize| r.get(i).cloned().unwrap_or_else(F::zero);
        let len = prev.len().saturating_sub(1).max(1);
        let next: Vec<F> = (0..len)
            .map(|i| {
                (cur[0]
                    .mul_ref(&get(prev, i + 1))
                    .sub_ref(&prev[0].mul_ref(&get(cur, i + 1))))
                .mul_ref(&pivot_inv)
            })
            .collect();
        rows.push(next);
    }
    RouthArray {
        rows,
        degree: Some(n),
    }
}

/// Why a polynomial is not Hurwitz.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum NotHurwitz {
    /// The zero polynomial vanishes everywhere.
    ZeroPolynomial,
    /// The coefficient of `s^index` is zero or of the opposite sign to the
    /// leading one. A Hurwitz polynomial is `lc · Π(s + a)·Π(s² + bs + c)`
    /// with `a, b, c > 0`, so all its coefficients share the leading sign.
    CoefficientSign { index: usize },
    /// The first-column entry of Routh row `row` is zero.
    ZeroInFirstColumn { row: usize },
    /// The complete first column changes sign `changes` times: exactly that
    /// many roots (with multiplicity) in the open right half plane.
    SignChanges { changes: usize },
}

/// The Routh–Hurwitz verdict with its certificate, the first column.
#[derive(Clone, Debug, PartialEq)]
pub struct HurwitzVerdict<F> {
    /// The first column of the Routh array, as far as it could be formed.
    pub first_column: Vec<F>,
    /// `None` exactly when every root lies in the open left half plane.
    pub obstruction: Option<NotHurwitz>,
}

impl<F> HurwitzVerdict<F> {
    pub fn is_hurwitz(&self) -> bool {
        self.obstruction.is_none()
    }
}

/// Is every root of `p` in the open left half plane? Exact.
///
/// `p` is Hurwitz iff its complete Routh first column has `n + 1` nonzero
/// entries of one sign. Why a zero anywhere settles it: the entries are
/// `aₙ, Δ₁, Δ₂/Δ₁, …, Δₙ/Δₙ₋₁` with `Δₖ` the leading principal minors of the
/// Hurwitz matrix, and (for `aₙ > 0`) Hurwitz means all `Δₖ > 0`. So a zero
/// entry — whether it comes from roots on the imaginary axis, roots
/// symmetric about the origin, or right-half-plane roots — already rules
/// Hurwitz out, and no ε-substitution is needed. A nonzero constant has no
/// roots and is Hurwitz; the zero polynomial is not.
pub fn routh_hurwitz<F: OrderedField>(p: &Poly<F>) -> HurwitzVerdict<F> {
    let array = routh_array(p);
    let first_column = array.first_column();
    let Some(lc) = p.leading_coeff() else {
        return HurwitzVerdict {
            first_column,
            obstruction: Some(NotHurwitz::ZeroPolynomial),
        };
    };
    let lead = lc.sign();
    let obstruction = if let Some(index) = p.coeffs().iter().position(|c| c.sign() != lead) {
        Some(NotHurwitz::CoefficientSign { index })
    } else if let Some(row) = first_column.iter().position(F::is_zero) {
        // The array only stops early at a zero pivot, so this also covers
        // every incomplete array.
        Some(NotHurwitz::ZeroInFirstColumn { row })
    } else {
        let changes = sign_changes(&first_column);
        (changes > 0).then_some(NotHurwitz::SignChanges { changes })
    };
    HurwitzVerdict {
        first_column,
        obstruction,
    }
}

fn sign_changes<F: OrderedField>(column: &[F]) -> usize {
    column
        .windows(2)
        .filter(|w| w[0].sign() != w[1].sign())
        .count()
}

/// How the roots of a polynomial split around the imaginary axis, counted
/// with multiplicity.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct HalfPlaneRoots {
    /// Roots with negative real part.
    pub left: usize,
    /// Roots on the imaginary axis (including 0).
    pub imaginary_axis: usize,
    /// Roots with positive real part.
    pub right: usize,
}

/// The exact left / imaginary-axis / right split of the roots of `p`
/// (`None` for the zero polynomial). Works when the Routh array breaks down.
///
/// 1. `h = gcd(p(s), p(−s))` collects the roots `z` with `−z` also a root:
///    all imaginary-axis roots (with full multiplicity, as `−iω = conj(iω)`)
///    and off-axis pairs `{z, −z}`, one on each side. `h` is even or odd, so
///    `h(iω)` is a real polynomial `H(ω)` times 1 or `i`; its real roots with
///    multiplicity are the axis roots, and the rest of `h` splits evenly.
/// 2. `g = p/h` has no root on the axis, and by the Routh–Hurwitz theorem in
///    Cauchy-index form (Gantmacher, ch. XV §3), with
///    `g = a₀sᵐ + b₀sᵐ⁻¹ + a₁sᵐ⁻² + b₁sᵐ⁻³ + …`,
///    `Ind₋∞^∞ (b₀ωᵐ⁻¹ − b₁ωᵐ⁻³ + …)/(a₀ωᵐ − a₁ωᵐ⁻² + …) = m − 2k`
///    where `k` is the number of right-half-plane roots of `g`. The index is
///    the sign-variation difference of the signed remainder sequence at ±∞
///    (Sturm–Sylvester), so everything is exact.
pub fn half_plane_roots<F: OrderedField>(p: &Poly<F>) -> Option<HalfPlaneRoots> {
    let n = p.degree()?;
    let h = p.gcd(&p.reflect());
    let g = p.div_exact(&h).expect("the gcd divides p");
    let imaginary_axis = count_real_roots_with_multiplicity(&on_axis(&h), &Interval::all())
        .expect("h is a nonzero divisor of p");
    let hd = h
        .degree()
        .expect("the monic gcd of nonzero polynomials is nonzero");
    let pairs = (hd - imaginary_axis) / 2;
    let m = g
        .degree()
        .expect("a quotient of nonzero polynomials is nonzero");
    let k = rhp_count_without_axis_roots(&g, m);
    let right = k + pairs;
    Some(HalfPlaneRoots {
        left: n - imaginary_axis - right,
        imaginary_axis,
        right,
    })
}

/// The number of roots of `p` with positive real part (with multiplicity);
/// `None` for the zero polynomial.
pub fn count_rhp_roots<F: OrderedField>(p: &Poly<F>) -> Option<usize> {
    half_plane_roots(p).map(|h| h.right)
}

/// `H(ω)` with `h(iω) = H(ω)` (h even) or `i·H(ω)` (h odd):
/// `iʲ = (−1)^⌊j/2⌋` up to that common factor `i^(j mod 2)`.
fn on_axis<F: Field>(h: &Poly<F>) -> Poly<F> {
    Poly::from_coeffs(
        h.coeffs()
            .iter()
            .enumerate()
            .map(|(j, c)| {
                if (j / 2) % 2 == 1 {
                    -c.clone()
                } else {
                    c.clone()
                }
            })
            .collect(),
    )
}

/// Right-half-plane roots of `g` (degree `m`, no imaginary-axis roots) from
/// the Cauchy index described at [`half_plane_roots`].
fn rhp_count_without_axis_roots<F: OrderedField>(g: &Poly<F>, m: usize) -> usize {
    // c(j) (−1)^k ω^j for j = m − 2k (denominator) and j = m − 1 − 2k (numerator).
    let alternate = |top: usize| -> Poly<F> {
        let mut v = vec![F::zero(); top + 1];
        for (k, j) in (0..=top).rev().step_by(2).enumerate() {
            let c = g.coeff(j);
            v[j] = if k % 2 == 1 { -c } else { c };
        }
        Poly::from_coeffs(v)
    };
    if m == 0 {
        return 0;
    }
    let den = alternate(m);
    let num = alternate(m - 1);
    let seq = signed_remainder_sequence(&den, &num);
    let index = variations_at_neg_inf(&seq) as i64 - variations_at_pos_inf(&seq) as i64;
    let twice_k = m as i64 - index;
    debug_assert!(
        twice_k >= 0 && twice_k % 2 == 0,
        "Cauchy index has the parity of the degree"
    );
    (twice_k / 2) as usize
}

/// The sign pattern of a first column (e.g. for printing "+++-" certificates).
pub fn column_signs<F: OrderedField>(column: &[F]) -> Vec<Sign> {
    column.iter().map(F::sign).collect()
}

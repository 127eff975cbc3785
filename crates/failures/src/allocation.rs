//! Control allocation Λ_σ per compensable pattern, and the fixed distributor
//! C_d of Ch. 9 checked against every compensable pattern.
//!
//! The check is exact and fast (issue #14): M_σ = C_a(I − σ)C_d is summed from
//! per-rotor outer products over the smaller of the failed and working sets;
//! for the minimum-norm C_d its determinant is det(G_σ)/det(G) of Gram
//! matrices with C_a's short entries, in i128 over Z[√2, √3]; minor signs come
//! from interval enclosures with an exact fallback; patterns run in parallel.
//! A test-only reference computes the table straight from the definition.

use crate::analysis::{FailureAnalysis, Pattern};
use num_bigint::{BigInt, BigUint};
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, ToPrimitive, Zero};
use rayon::prelude::*;
use rotorproof_airframe::Airframe;
use rotorproof_field::{Field, Interval, OrderedField, Q, Q23, Sign};
use rotorproof_matrix::Matrix;
use std::sync::OnceLock;

/// C_a(I − σ): the effectiveness matrix with the failed rotors' columns zeroed.
pub fn masked_effectiveness(ca: &Matrix<Q23>, p: Pattern) -> Matrix<Q23> {
    Matrix::from_fn(ca.rows(), ca.cols(), |i, j| {
        if p.0 >> j & 1 == 1 {
            Q23::zero()
        } else {
            ca[(i, j)].clone()
        }
    })
}

/// The minimum-norm Λ_σ with C_a(I − σ)·Λ_σ = I: Λ = Bᵀ(BBᵀ)⁻¹ for B = C_a(I − σ),
/// whose rows for failed rotors are zero because B's columns are. `None` when
/// rank B < 4.
pub fn allocation(ca: &Matrix<Q23>, p: Pattern) -> Option<Matrix<Q23>> {
    masked_effectiveness(ca, p).right_inverse_min_norm()
}

/// The distributor: the model's own C_d, or the minimum-norm right inverse of C_a.
pub fn distributor(a: &Airframe) -> Option<Matrix<Q23>> {
    match &a.distributor {
        Some(d) => Some(d.clone()),
        None => MinNorm::new(&a.effectiveness()).map(|g| g.cd),
    }
}

/// The high-frequency gain at the special hover condition (ψ = 0), input
/// (F_z, T_x, T_y, T_z), output (z_E, y_E, x_E, ψ). Each output is a chain of
/// integrators behind one input: z̈ = F_z/m; ÿ ≈ −g·φ with J_x·φ̈ ≈ T_x; ẍ ≈ g·θ
/// with J_y·θ̈ ≈ T_y; J_z·ψ̈ ≈ T_z (drag terms only lower the order), so
/// K_p = diag(1/m, −g/J_x, g/J_y, 1/J_z). A stand-in until the linearization
/// crate computes K_p from the Markov parameters.
pub fn hover_high_frequency_gain(a: &Airframe) -> Matrix<Q23> {
    let q = |x: rotorproof_field::Q| Q23::from(x);
    let [jx, jy, jz] = a.inertia.clone();
    Matrix::diag(vec![
        q(a.mass.clone()).inv().expect("mass is positive"),
        -(q(a.g.clone()) / q(jx)),
        q(a.g.clone()) / q(jy),
        q(jz).inv().expect("J_z is positive"),
    ])
}

/// One row of the distributor table (the dissertation's Prop. 4).
#[derive(Clone, Debug, PartialEq)]
pub struct DistributorRow {
    pub pattern: Pattern,
    /// det(C_a(I − σ)·C_d).
    pub det: Q23,
    /// Signs of the leading principal minors of K_p·C_a(I − σ)·C_d.
    pub minor_signs: Vec<Sign>,
}

/// The distributor checked against every compensable pattern.
#[derive(Clone, Debug)]
pub struct DistributorCheck {
    pub distributor: Matrix<Q23>,
    /// C_a·C_d = I (what a distributor must satisfy without failures).
    pub right_inverse: bool,
    pub rows: Vec<DistributorRow>,
    /// Whether every compensable pattern has the same minor sign pattern.
    pub uniform_signs: bool,
    /// How many leading-minor signs, over all rows, the interval filter could
    /// not decide, so that they were computed exactly: minors 1 to 3 from
    /// enclosures of M_σ's entries (exactly: the minor of the exact entries),
    /// minor 4 from an enclosure of the exact `det` (exactly: the sign of `det`).
    /// A sign read from an interval that excludes 0 is the exact sign, so the
    /// rows never depend on this count, only the time does. An exactly zero
    /// minor always counts (its enclosure contains 0 and other numbers).
    pub exact_fallbacks: usize,
}

/// "+---" from signs.
pub fn sign_pattern(signs: &[Sign]) -> String {
    signs.iter().map(|s| s.symbol()).collect()
}

/// A 4 × 4 matrix of exact entries.
type M4 = [[Q23; 4]; 4];
/// A 4 × 4 matrix of interval enclosures, row by row.
type I16 = [Interval; 16];

/// The wrench rows: C_a and C_d have 4 rows and 4 columns respectively.
const W: usize = 4;

/// Index of (r, c) in the upper triangle of a symmetric 4 × 4 matrix stored
/// row by row (10 entries).
fn sym(r: usize, c: usize) -> usize {
    let (r, c) = if r <= c { (r, c) } else { (c, r) };
    [0, 4, 7, 9][r] + c - r
}

/// The Laplace expansion of a 4 × 4 determinant by the 2 × 2 minors of rows
/// 0, 1 and of rows 2, 3: det M = Σ_{j<k} ± det M[01; jk]·det M[23; l n],
/// {l, n} the complement of {j, k}; (j, k, sign +, l, n).
const LAPLACE: [(usize, usize, bool, usize, usize); 6] = [
    (0, 1, true, 2, 3),
    (0, 2, false, 1, 3),
    (0, 3, true, 1, 2),
    (1, 2, true, 0, 3),
    (1, 3, false, 0, 2),
    (2, 3, true, 0, 1),
];

/// det of a 4 × 4 matrix given by its entry function, division-free by
/// [`LAPLACE`] (30 products, no inverse, where Bareiss divides growing numbers).
fn det4(m: impl Fn(usize, usize) -> Q23) -> Q23 {
    let minor = |r: usize, j: usize, k: usize| {
        m(r, j).mul_ref(&m(r + 1, k)) - m(r, k).mul_ref(&m(r + 1, j))
    };
    LAPLACE
        .iter()
        .fold(Q23::zero(), |acc, &(j, k, plus, l, n)| {
            let t = minor(0, j, k).mul_ref(&minor(2, l, n));
            if plus { acc + t } else { acc - t }
        })
}

/// The leading principal minor of order `k` ≤ 3 of the matrix `m(r, c)`, by
/// cofactor expansion along the first row (exact or interval entries).
fn leading_minor<T>(k: usize, m: impl Fn(usize, usize) -> T) -> T
where
    T: Clone + std::ops::Add<Output = T> + std::ops::Sub<Output = T> + std::ops::Mul<Output = T>,
{
    let d2 =
        |r0: usize, r1: usize, c0: usize, c1: usize| m(r0, c0) * m(r1, c1) - m(r0, c1) * m(r1, c0);
    match k {
        1 => m(0, 0),
        2 => d2(0, 1, 0, 1),
        3 => m(0, 0) * d2(1, 2, 1, 2) - m(0, 1) * d2(1, 2, 0, 2) + m(0, 2) * d2(1, 2, 0, 1),
        _ => unreachable!("leading minor of order {k} by cofactors"),
    }
}

/// `a + b√2 + c√3 + d√6` with integer coordinates in i128; every operation is
/// checked (`None` on overflow, and the caller computes in Q23 instead).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Z23([i128; 4]);

impl Z23 {
    const ZERO: Z23 = Z23([0; 4]);

    fn add(self, o: Z23) -> Option<Z23> {
        let mut c = [0; 4];
        for (i, x) in c.iter_mut().enumerate() {
            *x = self.0[i].checked_add(o.0[i])?;
        }
        Some(Z23(c))
    }

    fn sub(self, o: Z23) -> Option<Z23> {
        let mut c = [0; 4];
        for (i, x) in c.iter_mut().enumerate() {
            *x = self.0[i].checked_sub(o.0[i])?;
        }
        Some(Z23(c))
    }

    /// The bits of the largest coordinate's magnitude.
    fn bits(self) -> u32 {
        self.0
            .iter()
            .map(|x| 128 - x.unsigned_abs().leading_zeros())
            .max()
            .unwrap_or(0)
    }

    /// √2·√2 = 2, √3·√3 = 3, √6·√6 = 6, √2·√3 = √6, √2·√6 = 2√3, √3·√6 = 3√2.
    fn mul(self, o: Z23) -> Option<Z23> {
        let ([a0, a1, a2, a3], [b0, b1, b2, b3]) = (self.0, o.0);
        // |x·y| < 2^(bits x + bits y) ≤ 2^122, so a coordinate (four such
        // products, weights at most 6 in total 12) stays below 12·2^122 < 2^127:
        // no check needed.
        let unchecked = self.bits() + o.bits() <= 122;
        let dot = |terms: [(i128, i128, i128); 4]| {
            if unchecked {
                return Some(terms.iter().fold(0i128, |acc, &(k, x, y)| {
                    acc.wrapping_add(x.wrapping_mul(y).wrapping_mul(k))
                }));
            }
            terms.iter().try_fold(0i128, |acc, &(k, x, y)| {
                acc.checked_add(x.checked_mul(y)?.checked_mul(k)?)
            })
        };
        Some(Z23([
            dot([(1, a0, b0), (2, a1, b1), (3, a2, b2), (6, a3, b3)])?,
            dot([(1, a0, b1), (1, a1, b0), (3, a2, b3), (3, a3, b2)])?,
            dot([(1, a0, b2), (1, a2, b0), (2, a1, b3), (2, a3, b1)])?,
            dot([(1, a0, b3), (1, a3, b0), (1, a1, b2), (1, a2, b1)])?,
        ]))
    }

    /// det by [`LAPLACE`], `None` on overflow.
    fn det4(m: impl Fn(usize, usize) -> Z23) -> Option<Z23> {
        let minor =
            |r: usize, j: usize, k: usize| m(r, j).mul(m(r + 1, k))?.sub(m(r, k).mul(m(r + 1, j))?);
        LAPLACE
            .iter()
            .try_fold(Z23::ZERO, |acc, &(j, k, plus, l, n)| {
                let t = minor(0, j, k)?.mul(minor(2, l, n)?)?;
                if plus { acc.add(t) } else { acc.sub(t) }
            })
    }
}

/// gcd(u, v) by Lehmer's algorithm (Knuth, TAOCP 4.5.2, Algorithm L): runs of
/// Euclid's quotients are found from the leading 64 bits and applied as one
/// 2 × 2 matrix, where num-bigint's binary gcd shifts the whole numbers once
/// per bit. Every matrix is a product of steps (u, v) → (v, u − q·v), so it is
/// unimodular and preserves the gcd whatever q; Lehmer's test only makes the
/// q the true quotients, so that the numbers shrink.
fn gcd(u: &BigUint, v: &BigUint) -> BigUint {
    let (mut u, mut v) = if u >= v {
        (u.clone(), v.clone())
    } else {
        (v.clone(), u.clone())
    };
    loop {
        if v.is_zero() {
            return u;
        }
        if u.bits() <= 64 {
            let (mut a, mut b) = (u.to_u64().unwrap_or(0), v.to_u64().unwrap_or(0));
            while b != 0 {
                (a, b) = (b, a % b);
            }
            return BigUint::from(a);
        }
        let shift = u.bits() - 64;
        // The 64 bits of w from bit `shift` up (w < 2^(shift + 64)).
        let top = |w: &BigUint| {
            let (word, bit) = ((shift / 64) as usize, shift % 64);
            let mut d = w.iter_u64_digits().skip(word);
            let (lo, hi) = (d.next().unwrap_or(0), d.next().unwrap_or(0));
            let t = if bit == 0 {
                lo
            } else {
                lo >> bit | hi << (64 - bit)
            };
            i128::from(t)
        };
        let (mut x, mut y) = (top(&u), top(&v));
        let (mut a, mut b, mut c, mut d) = (1i128, 0i128, 0i128, 1i128);
        // Knuth bounds every quantity by 2^65; checked all the same (a stop
        // only ends the run of quotients early).
        let step = |a: i128, q: i128, c: i128| q.checked_mul(c).and_then(|qc| a.checked_sub(qc));
        while y + c > 0 && y + d > 0 && x + a >= 0 && x + b >= 0 {
            let q = (x + a) / (y + c);
            if q != (x + b) / (y + d) {
                break;
            }
            let (Some(nc), Some(nd), Some(ny)) = (step(a, q, c), step(b, q, d), step(x, q, y))
            else {
                break;
            };
            (a, c) = (c, nc);
            (b, d) = (d, nd);
            (x, y) = (y, ny);
        }
        if b == 0 {
            let r = &u % &v;
            (u, v) = (v, r);
        } else {
            let (ui, vi) = (BigInt::from(u), BigInt::from(v));
            let nu = BigInt::from(a) * &ui + BigInt::from(b) * &vi;
            let nv = BigInt::from(c) * &ui + BigInt::from(d) * &vi;
            (u, v) = (nu.into_parts().1, nv.into_parts().1);
            if u < v {
                std::mem::swap(&mut u, &mut v);
            }
        }
    }
}

/// n/den reduced (den > 0), through [`gcd`].
fn reduced(n: BigInt, den: &BigInt) -> Q {
    let g = BigInt::from(gcd(n.magnitude(), den.magnitude()));
    Q::from_big(BigRational::new_raw(n / &g, den / &g))
}

/// `x = (v_0 + v_1√2 + v_2√3 + v_3√6)/den` with integers: a product of two
/// costs 16 integer products and 4 reductions (Q23's product reduces 28 rationals).
struct OverCommonDenominator {
    v: [BigInt; 4],
    den: BigInt,
}

impl OverCommonDenominator {
    fn new(x: &Q23) -> OverCommonDenominator {
        let den = x
            .coords()
            .iter()
            .fold(BigInt::one(), |l, q| l.lcm(&q.denom()));
        let v = std::array::from_fn(|i| {
            let q = &x.coords()[i];
            q.numer() * (&den / q.denom())
        });
        OverCommonDenominator { v, den }
    }

    fn integer(z: Z23) -> OverCommonDenominator {
        OverCommonDenominator {
            v: z.0.map(BigInt::from),
            den: BigInt::one(),
        }
    }

    /// The product, by the same table as [`Z23::mul`].
    fn times(&self, o: &OverCommonDenominator) -> Q23 {
        let [a0, a1, a2, a3] = &self.v;
        let [b0, b1, b2, b3] = &o.v;
        let c = [
            a0 * b0 + 2 * (a1 * b1) + 3 * (a2 * b2) + 6 * (a3 * b3),
            a0 * b1 + a1 * b0 + 3 * (a2 * b3 + a3 * b2),
            a0 * b2 + a2 * b0 + 2 * (a1 * b3 + a3 * b1),
            a0 * b3 + a3 * b0 + a1 * b2 + a2 * b1,
        ];
        let den = &self.den * &o.den;
        let [c0, c1, c2, c3] = c.map(|n| reduced(n, &den));
        Q23::new(c0, c1, c2, c3)
    }
}

/// The Gram matrix G = C_a C_aᵀ = Σ_j a_j a_jᵀ of C_a's columns a_j, and the
/// minimum-norm distributor C_d = C_aᵀ G⁻¹ = C_aᵀ adj(G)/det G.
struct MinNorm {
    /// a_j a_jᵀ (upper triangles).
    terms: Vec<[Q23; 10]>,
    gram: [Q23; 10],
    inv_det: Q23,
    cd: Matrix<Q23>,
    /// The same Gram terms scaled to integers, when they fit in i128.
    scaled: Option<ScaledGram>,
}

/// With S = diag(s_r) making every coordinate of S·C_a an integer,
/// Ĝ_σ = S G_σ S has integer coordinates and det G_σ = det Ĝ_σ/det(S)².
struct ScaledGram {
    terms: Vec<[Z23; 10]>,
    gram: [Z23; 10],
    /// 1/(det(S)²·det G).
    factor: OverCommonDenominator,
}

/// The i128 value of an integer-valued Q, `None` when it does not fit.
fn to_i128(q: &Q) -> Option<i128> {
    q.is_integer().then(|| q.numer().to_i128()).flatten()
}

impl ScaledGram {
    fn new(ca: &Matrix<Q23>, inv_det: &Q23) -> Option<ScaledGram> {
        let n = ca.cols();
        // s_r: the lcm of the denominators of row r's coordinates.
        let scale: Vec<BigInt> = (0..W)
            .map(|r| {
                (0..n)
                    .flat_map(|j| ca[(r, j)].coords().iter().map(Q::denom))
                    .fold(BigInt::one(), |l, d| l.lcm(&d))
            })
            .collect();
        let a: Vec<[Z23; W]> = (0..n)
            .map(|j| {
                let mut col = [Z23::ZERO; W];
                for (r, z) in col.iter_mut().enumerate() {
                    let s = Q::from(scale[r].clone());
                    for (i, c) in ca[(r, j)].coords().iter().enumerate() {
                        z.0[i] = to_i128(&(c * &s))?;
                    }
                }
                Some(col)
            })
            .collect::<Option<_>>()?;
        let terms: Vec<[Z23; 10]> = a
            .iter()
            .map(|col| {
                let mut t = [Z23::ZERO; 10];
                for r in 0..W {
                    for c in r..W {
                        t[sym(r, c)] = col[r].mul(col[c])?;
                    }
                }
                Some(t)
            })
            .collect::<Option<_>>()?;
        let all: Vec<usize> = (0..n).collect();
        let gram = Self::sum(&terms, None, &all)?;
        let det_s = scale.iter().fold(BigInt::one(), |p, s| p * s);
        let factor = OverCommonDenominator::new(
            &inv_det.scale(
                &Q::from(det_s.clone() * det_s)
                    .inv()
                    .expect("scales are positive"),
            ),
        );
        Some(ScaledGram {
            terms,
            gram,
            factor,
        })
    }

    /// Σ_{j in set} terms_j, or base − Σ_{j in set} terms_j.
    fn sum(terms: &[[Z23; 10]], base: Option<&[Z23; 10]>, set: &[usize]) -> Option<[Z23; 10]> {
        let mut acc = base.copied().unwrap_or([Z23::ZERO; 10]);
        for &j in set {
            for (e, t) in acc.iter_mut().zip(&terms[j]) {
                *e = if base.is_some() {
                    e.sub(*t)?
                } else {
                    e.add(*t)?
                };
            }
        }
        Some(acc)
    }

    /// det(G_σ)/det(G), `None` on overflow.
    fn det_ratio(&self, side: &[usize], from_failed: bool) -> Option<Q23> {
        let g = Self::sum(&self.terms, from_failed.then_some(&self.gram), side)?;
        Some(OverCommonDenominator::integer(Z23::det4(|r, c| g[sym(r, c)])?).times(&self.factor))
    }
}

/// The cofactor (−1)^(r+c)·det(G without row r and column c) of a symmetric 4 × 4 G.
fn cofactor(g: &[Q23; 10], r: usize, c: usize) -> Q23 {
    let rows: Vec<usize> = (0..W).filter(|&i| i != r).collect();
    let cols: Vec<usize> = (0..W).filter(|&i| i != c).collect();
    let e = |i: usize, j: usize| &g[sym(rows[i], cols[j])];
    let d2 = |i0: usize, i1: usize, j0: usize, j1: usize| {
        e(i0, j0).mul_ref(e(i1, j1)) - e(i0, j1).mul_ref(e(i1, j0))
    };
    let d = e(0, 0).mul_ref(&d2(1, 2, 1, 2)) - e(0, 1).mul_ref(&d2(1, 2, 0, 2))
        + e(0, 2).mul_ref(&d2(1, 2, 0, 1));
    if (r + c).is_multiple_of(2) { d } else { -d }
}

impl MinNorm {
    /// `None` when G is singular (rank C_a < 4).
    fn new(ca: &Matrix<Q23>) -> Option<MinNorm> {
        let n = ca.cols();
        let terms: Vec<[Q23; 10]> = (0..n)
            .map(|j| {
                let mut t: [Q23; 10] = std::array::from_fn(|_| Q23::zero());
                for r in 0..W {
                    for c in r..W {
                        t[sym(r, c)] = ca[(r, j)].mul_ref(&ca[(c, j)]);
                    }
                }
                t
            })
            .collect();
        let mut gram: [Q23; 10] = std::array::from_fn(|_| Q23::zero());
        for t in &terms {
            for (g, x) in gram.iter_mut().zip(t) {
                *g = g.add_ref(x);
            }
        }
        // adj(G) is symmetric with G; det G = Σ_c G_0c·adj(G)_c0.
        let adj: [Q23; 10] = std::array::from_fn(|e| {
            let (r, c) = (0..W)
                .flat_map(|r| (r..W).map(move |c| (r, c)))
                .nth(e)
                .expect("10 entries");
            cofactor(&gram, c, r)
        });
        let det = (0..W).fold(Q23::zero(), |s, c| {
            s + gram[sym(0, c)].mul_ref(&adj[sym(c, 0)])
        });
        let inv_det = det.inv()?;
        // C_d = C_aᵀ G⁻¹: (C_d)_jc = (Σ_r (C_a)_rj·adj(G)_rc)/det G.
        let inv = OverCommonDenominator::new(&inv_det);
        let cd = Matrix::from_fn(n, W, |j, c| {
            let x = (0..W).fold(Q23::zero(), |s, r| s + ca[(r, j)].mul_ref(&adj[sym(r, c)]));
            OverCommonDenominator::new(&x).times(&inv)
        });
        let scaled = ScaledGram::new(ca, &inv_det);
        Some(MinNorm {
            terms,
            gram,
            inv_det,
            cd,
            scaled,
        })
    }

    /// det(C_a(I − σ)C_d) = det(G_σ G⁻¹) = det(G_σ)/det G, with G_σ = Σ_{working j}
    /// a_j a_jᵀ summed over `side` (the failed rotors from G, or the working ones).
    fn det(&self, side: &[usize], from_failed: bool) -> Q23 {
        if let Some(d) = self
            .scaled
            .as_ref()
            .and_then(|s| s.det_ratio(side, from_failed))
        {
            return d;
        }
        let mut g = if from_failed {
            self.gram.clone()
        } else {
            std::array::from_fn(|_| Q23::zero())
        };
        for &j in side {
            for (e, t) in g.iter_mut().zip(&self.terms[j]) {
                *e = if from_failed {
                    e.sub_ref(t)
                } else {
                    e.add_ref(t)
                };
            }
        }
        det4(|r, c| g[sym(r, c)].clone()).mul_ref(&self.inv_det)
    }
}

/// What every pattern's row is computed from, prepared once per airframe.
struct Prepared<'a> {
    n: usize,
    ca: &'a Matrix<Q23>,
    cd: &'a Matrix<Q23>,
    /// a_j d_jᵀ (a_j column j of C_a, d_j row j of C_d), exact: computed on
    /// first need (a fallback, or a model's C_d).
    outer: OnceLock<Vec<M4>>,
    /// The same, enclosed.
    outer_i: Vec<I16>,
    /// P = C_a C_d = Σ_j a_j d_jᵀ, exact and enclosed.
    p: M4,
    p_i: I16,
    /// Sign of Π_{r<i} k_r for the leading minor of order i (K_p = diag(k)).
    kp_prefix: [Sign; W + 1],
    /// The minimum-norm distributor's Gram data, `None` for a model's C_d.
    min_norm: Option<&'a MinNorm>,
}

impl<'a> Prepared<'a> {
    fn new(
        ca: &'a Matrix<Q23>,
        cd: &'a Matrix<Q23>,
        kp: &Matrix<Q23>,
        min_norm: Option<&'a MinNorm>,
    ) -> Prepared<'a> {
        let n = ca.cols();
        let a_i: Vec<[Interval; W]> = (0..n)
            .map(|j| std::array::from_fn(|r| ca[(r, j)].to_interval()))
            .collect();
        let d_i: Vec<[Interval; W]> = (0..n)
            .map(|j| std::array::from_fn(|c| cd[(j, c)].to_interval()))
            .collect();
        // A product of enclosures encloses the product of the enclosed values.
        let outer_i: Vec<I16> = (0..n)
            .map(|j| std::array::from_fn(|e| a_i[j][e / W] * d_i[j][e % W]))
            .collect();
        let outer = OnceLock::new();
        let p: M4 = if min_norm.is_some() {
            // C_a C_d = G G⁻¹ = I.
            std::array::from_fn(|r| std::array::from_fn(|c| Q23::from(i64::from(r == c))))
        } else {
            let o = Self::exact_outer(ca, cd);
            let p = std::array::from_fn(|r| {
                std::array::from_fn(|c| o.iter().fold(Q23::zero(), |s, t| s + t[r][c].clone()))
            });
            let _ = outer.set(o);
            p
        };
        let p_i: I16 = std::array::from_fn(|e| p[e / W][e % W].to_interval());
        let k = kp.diagonal();
        debug_assert!(kp.is_diagonal(), "K_p at hover is diagonal");
        let mut kp_prefix = [Sign::Positive; W + 1];
        for i in 0..W {
            kp_prefix[i + 1] = kp_prefix[i].times(k[i].sign());
        }
        Prepared {
            n,
            ca,
            cd,
            outer,
            outer_i,
            p,
            p_i,
            kp_prefix,
            min_norm,
        }
    }

    fn exact_outer(ca: &Matrix<Q23>, cd: &Matrix<Q23>) -> Vec<M4> {
        (0..ca.cols())
            .map(|j| {
                std::array::from_fn(|r| std::array::from_fn(|c| ca[(r, j)].mul_ref(&cd[(j, c)])))
            })
            .collect()
    }

    /// The exact top-left k × k block of M_σ (zeros elsewhere).
    fn exact_block(&self, k: usize, side: &[usize], from_failed: bool) -> M4 {
        let outer = self
            .outer
            .get_or_init(|| Self::exact_outer(self.ca, self.cd));
        std::array::from_fn(|r| {
            std::array::from_fn(|c| {
                if r >= k || c >= k {
                    return Q23::zero();
                }
                let mut acc = if from_failed {
                    self.p[r][c].clone()
                } else {
                    Q23::zero()
                };
                for &j in side {
                    acc = if from_failed {
                        acc - outer[j][r][c].clone()
                    } else {
                        acc + outer[j][r][c].clone()
                    };
                }
                acc
            })
        })
    }

    /// The row of one pattern, and how many minor signs needed exact arithmetic.
    fn row(&self, pattern: Pattern) -> (DistributorRow, usize) {
        // M_σ = C_a(I − σ)C_d = Σ_{working j} a_j d_jᵀ = P − Σ_{failed j} a_j d_jᵀ:
        // sum over the smaller side.
        let failed = pattern.len();
        let from_failed = failed <= self.n - failed;
        let mut buf = [0usize; 32];
        let mut len = 0;
        for j in (0..self.n).filter(|j| (pattern.0 >> j & 1 == 1) == from_failed) {
            buf[len] = j;
            len += 1;
        }
        let side = &buf[..len];
        let mut m_i = if from_failed {
            self.p_i
        } else {
            [Interval::ZERO; 16]
        };
        for &j in side {
            for (e, t) in m_i.iter_mut().zip(&self.outer_i[j]) {
                *e = if from_failed { *e - *t } else { *e + *t };
            }
        }
        let det = match self.min_norm {
            Some(g) => g.det(side, from_failed),
            None => {
                let m = self.exact_block(W, side, from_failed);
                det4(|r, c| m[r][c].clone())
            }
        };
        let mut fallbacks = 0;
        let mut minor_signs = Vec::with_capacity(W);
        // minor_i(K_p·M) = (Π_{r<i} k_r)·minor_i(M), K_p being diagonal.
        for k in 1..W {
            let s = leading_minor(k, |r, c| m_i[W * r + c])
                .sign()
                .unwrap_or_else(|| {
                    fallbacks += 1;
                    let m = self.exact_block(k, side, from_failed);
                    leading_minor(k, |r, c| m[r][c].clone()).sign()
                });
            minor_signs.push(self.kp_prefix[k].times(s));
        }
        // minor_4(K_p·M) = det K_p·det M; det's sign through the filter too
        // (the exact sign of a Q23 with long coordinates squares them).
        let det_sign = det.to_interval().sign().unwrap_or_else(|| {
            fallbacks += 1;
            det.sign()
        });
        minor_signs.push(self.kp_prefix[W].times(det_sign));
        let row = DistributorRow {
            pattern,
            det,
            minor_signs,
        };
        (row, fallbacks)
    }
}

/// C_d checked against every compensable pattern: per pattern det(C_a(I − σ)C_d)
/// exactly and the signs of K_p·C_a(I − σ)·C_d's leading minors. The signs of
/// minors 1–3 are read from interval enclosures when certain and computed
/// exactly otherwise ([`DistributorCheck::exact_fallbacks`]); patterns run in
/// parallel (rayon), rows in the analysis's pattern order.
pub fn check_distributor(a: &Airframe, analysis: &FailureAnalysis) -> Option<DistributorCheck> {
    let ca = a.effectiveness();
    let min_norm = match &a.distributor {
        Some(_) => None,
        None => Some(MinNorm::new(&ca)?),
    };
    let cd = match (&a.distributor, &min_norm) {
        (Some(d), _) => d.clone(),
        (None, Some(g)) => g.cd.clone(),
        (None, None) => unreachable!("the minimum-norm distributor was built"),
    };
    let kp = hover_high_frequency_gain(a);
    let prep = Prepared::new(&ca, &cd, &kp, min_norm.as_ref());
    let patterns: Vec<Pattern> = analysis.compensable().map(|v| v.pattern).collect();
    let computed: Vec<(DistributorRow, usize)> =
        patterns.par_iter().map(|&p| prep.row(p)).collect();
    let exact_fallbacks = computed.iter().map(|(_, f)| f).sum();
    let rows: Vec<DistributorRow> = computed.into_iter().map(|(r, _)| r).collect();
    let uniform_signs = rows
        .windows(2)
        .all(|w| w[0].minor_signs == w[1].minor_signs);
    let right_inverse =
        (0..W).all(|r| (0..W).all(|c| prep.p[r][c] == Q23::from(i64::from(r == c))));
    Some(DistributorCheck {
        distributor: cd,
        right_inverse,
        rows,
        uniform_signs,
        exact_fallbacks,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::{analyze, default_max_failures};
    use proptest::prelude::*;
    use rotorproof_airframe::{Rotor, Spin, builtin, parse_model};
    use rotorproof_field::Q;
    use rotorproof_field::trig::{cos_15, sin_15};

    /// The straightforward table: M_σ = C_a(I − σ)·C_d multiplied out, its
    /// determinant and K_p·M_σ's leading minors by Bareiss (the definition).
    fn reference(a: &Airframe, analysis: &FailureAnalysis) -> Option<DistributorCheck> {
        let ca = a.effectiveness();
        let cd = a
            .distributor
            .clone()
            .or_else(|| allocation(&ca, Pattern(0)))?;
        let kp = hover_high_frequency_gain(a);
        let rows: Vec<DistributorRow> = analysis
            .compensable()
            .map(|v| {
                let m = &masked_effectiveness(&ca, v.pattern) * &cd;
                let minors = (&kp * &m).leading_principal_minors();
                DistributorRow {
                    pattern: v.pattern,
                    det: m.determinant(),
                    minor_signs: minors.iter().map(Q23::sign).collect(),
                }
            })
            .collect();
        let uniform_signs = rows
            .windows(2)
            .all(|w| w[0].minor_signs == w[1].minor_signs);
        let right_inverse = (&ca * &cd) == Matrix::identity(4);
        Some(DistributorCheck {
            distributor: cd,
            right_inverse,
            rows,
            uniform_signs,
            exact_fallbacks: 0,
        })
    }

    /// Every one of the 2^n patterns of `a`, each marked compensable
    /// (rank-deficient ones too: their determinants and some minors are
    /// exactly 0). Built from the analysis without failures, so that only the
    /// pattern and the verdict are set here.
    fn every_pattern(a: &Airframe) -> FailureAnalysis {
        let n = a.rotor_count();
        let mut analysis = analyze(a, 0).unwrap();
        let template = analysis.verdicts[0].clone();
        analysis.verdicts = (0..1u32 << n)
            .map(|m| {
                let mut v = template.clone();
                v.pattern = Pattern(m);
                v.compensable = true;
                v
            })
            .collect();
        analysis.max_failures = n;
        analysis
    }

    /// Fast and reference agree on everything but the fallback count.
    fn assert_same(
        a: &Airframe,
        analysis: &FailureAnalysis,
        what: &str,
    ) -> Option<DistributorCheck> {
        let fast = check_distributor(a, analysis);
        let slow = reference(a, analysis);
        assert_eq!(fast.is_some(), slow.is_some(), "{what}: existence");
        let (Some(f), Some(s)) = (fast, slow) else {
            return None;
        };
        assert_eq!(f.distributor, s.distributor, "{what}: C_d");
        assert_eq!(f.right_inverse, s.right_inverse, "{what}: right inverse");
        assert_eq!(f.uniform_signs, s.uniform_signs, "{what}: uniform signs");
        assert_eq!(f.rows.len(), s.rows.len(), "{what}: row count");
        for (x, y) in f.rows.iter().zip(&s.rows) {
            assert_eq!(x, y, "{what}: row of {}", x.pattern);
        }
        assert!(
            f.exact_fallbacks <= 3 * f.rows.len(),
            "{what}: at most 3 per row"
        );
        Some(f)
    }

    /// `a` with the model distributor `scale`·(minimum-norm C_d).
    fn with_scaled_distributor(a: &Airframe, scale: Q) -> Airframe {
        let mut b = a.clone();
        b.distributor = distributor(a).map(|d| d.map(|x| x.scale(&scale)));
        b
    }

    #[test]
    fn shipped_and_built_in_frames_give_the_reference_rows() {
        let coax = parse_model(include_str!("../../../models/coaxial-x8.json")).unwrap();
        let frames = [
            ("hexa NNPPNP", builtin("hexa", "NNPPNP").unwrap()),
            ("octo NNPPNNPP", builtin("octo", "NNPPNNPP").unwrap()),
            ("coaxial-x8.json", coax),
        ];
        for (name, a) in frames {
            let analysis = analyze(&a, default_max_failures(&a)).unwrap();
            let f = assert_same(&a, &analysis, name).expect("a distributor");
            assert!(f.right_inverse, "{name}");
            assert_eq!(f.rows.len(), analysis.compensable().count(), "{name}");
            let scaled = with_scaled_distributor(&a, Q::new(3, 2));
            let f = assert_same(&scaled, &analysis, name).expect("a distributor");
            assert!(!f.right_inverse, "{name}: 3/2·C_d is no right inverse");
        }
    }

    #[test]
    fn exactly_zero_minors_are_decided_exactly() {
        // The quadrotor with every pattern: one failure leaves rank 3, so det
        // is 0, and whole columns of M_σ vanish with two failures.
        let a = builtin("quad", "X").unwrap();
        let f = assert_same(&a, &every_pattern(&a), "quad X").unwrap();
        let zero_minor = |r: &DistributorRow| r.minor_signs[..3].contains(&Sign::Zero);
        assert!(
            f.rows.iter().any(zero_minor),
            "some minor 1..3 is exactly 0"
        );
        assert!(
            f.exact_fallbacks > 0,
            "an exact 0 is never certain in intervals"
        );
        assert!(
            f.rows
                .iter()
                .filter(|r| r.pattern.len() == 1)
                .all(|r| r.det.is_zero())
        );
    }

    /// An untilted rotor at radius `r` and angle `k`·15°.
    fn rotor((num, den, k, n_spin, cm): (i64, i64, i64, bool, i64)) -> Rotor {
        let r = Q23::from(Q::new(num, den));
        let spin = if n_spin { Spin::N } else { Spin::P };
        Rotor::untilted(r.clone() * cos_15(k), r * sin_15(k), spin, Q::new(cm, 400))
    }

    /// A random untilted frame: (radius numerator, denominator, angle/15°, N spin,
    /// 400·c_m) per rotor, on the mass and inertia of the built-in quadrotor.
    fn frame(rotors: Vec<(i64, i64, i64, bool, i64)>) -> Airframe {
        let mut a = builtin("quad", "X").unwrap();
        a.rotors = rotors.into_iter().map(rotor).collect();
        a.arm_length = None;
        a
    }

    fn rotors(
        n: std::ops::RangeInclusive<usize>,
    ) -> impl Strategy<Value = Vec<(i64, i64, i64, bool, i64)>> {
        proptest::collection::vec((1i64..=4, 1i64..=3, 0i64..24, any::<bool>(), 1i64..=4), n)
    }

    // The reference multiplies out C_d's long coordinates and runs Bareiss on
    // them: the minimum-norm cases are few and small, the rational-C_d ones more.
    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]
        /// Lehmer's gcd is num-integer's, on numbers of 0 to 8 words with
        /// common factors.
        #[test]
        fn lehmer_gcd_is_the_gcd(
            x in proptest::collection::vec(any::<u64>(), 0..8),
            y in proptest::collection::vec(any::<u64>(), 0..8),
            f in proptest::collection::vec(any::<u64>(), 0..3),
            small in 0u64..1000,
        ) {
            let big = |w: &[u64]| w.iter().fold(BigUint::zero(), |acc, &d| (acc << 64u32) + d);
            let f = big(&f) + small;
            let (x, y) = (big(&x) * &f, big(&y) * &f + small);
            prop_assert_eq!(gcd(&x, &y), x.gcd(&y));
            prop_assert_eq!(gcd(&y, &x), x.gcd(&y));
            prop_assert_eq!(gcd(&x, &x), x.clone());
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(4))]
        /// The minimum-norm distributor, and the same scaled by p/q given as a
        /// model's C_d (p/q = 1: the same matrix through the general route), on
        /// the patterns of up to n − 3 failures.
        #[test]
        fn fast_table_equals_the_reference_min_norm(
            rotors in rotors(4..=5),
            scale in prop_oneof![Just(None), Just(Some((1i64, 1i64))), Just(Some((-2, 3)))],
        ) {
            let mut a = frame(rotors);
            let n = a.rotors.len();
            if let Some((p, q)) = scale {
                a.distributor = distributor(&a).map(|d| d.map(|x| x.scale(&Q::new(p, q))));
            }
            // Up to n − 3 failed rotors: some with rank 3 (det exactly 0).
            let mut analysis = every_pattern(&a);
            analysis.verdicts.retain(|v| v.pattern.len() + 3 <= n);
            assert_same(&a, &analysis, "random frame, minimum norm");
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(24))]
        /// A model C_d of small rationals (many exactly zero minors), on every
        /// pattern of failures.
        #[test]
        fn fast_table_equals_the_reference_rational_cd(
            rotors in rotors(4..=6),
            entries in proptest::collection::vec((-2i64..=2, 1i64..=2), 6 * 4),
        ) {
            let mut a = frame(rotors);
            let n = a.rotors.len();
            a.distributor = Some(Matrix::from_fn(n, 4, |i, j| {
                let (p, q) = entries[4 * i + j];
                Q23::from(Q::new(p, q))
            }));
            assert_same(&a, &every_pattern(&a), "random frame, rational C_d");
        }
    }
}

//! Sanity at the scale other crates use: determinants of symbolic 3×3
//! matrices by cofactor expansion, checked against evaluation at rational
//! points. Different expansion orders must give the identical canonical value,
//! and the reduced denominator must divide the product of the entries'
//! denominators (a non-canonical form would blow up or differ).

use crate::common;

use common::*;
use proptest::prelude::*;
use rotorproof_field::testing::small_nonzero_q;
use rotorproof_field::{Field, Q};
use rotorproof_multipoly::{MPoly, RatFunc, Var};
use std::collections::BTreeMap;

type M3<T> = [[T; 3]; 3];

fn det_q(a: &M3<Q>) -> Q {
    let minor = |i: usize, j: usize| {
        &a[(i + 1) % 3][(j + 1) % 3] * &a[(i + 2) % 3][(j + 2) % 3]
            - &a[(i + 1) % 3][(j + 2) % 3] * &a[(i + 2) % 3][(j + 1) % 3]
    };
    (0..3)
        .map(|j| &a[0][j] * &minor(0, j))
        .fold(Q::zero(), |s, t| s + t)
}

/// Cofactor expansion along row `r`.
fn det_row(a: &M3<RatFunc>, r: usize) -> RatFunc {
    (0..3).map(|j| cofactor_term(a, r, j)).sum()
}

/// Cofactor expansion along column `c`, summed bottom-up.
fn det_col(a: &M3<RatFunc>, c: usize) -> RatFunc {
    (0..3).rev().map(|i| cofactor_term(a, i, c)).sum()
}

fn cofactor_term(a: &M3<RatFunc>, i: usize, j: usize) -> RatFunc {
    let rows: Vec<usize> = (0..3).filter(|&k| k != i).collect();
    let cols: Vec<usize> = (0..3).filter(|&k| k != j).collect();
    let minor =
        &a[rows[0]][cols[0]] * &a[rows[1]][cols[1]] - &a[rows[0]][cols[1]] * &a[rows[1]][cols[0]];
    let sign = if (i + j).is_multiple_of(2) {
        RatFunc::one()
    } else {
        -RatFunc::one()
    };
    sign * &a[i][j] * minor
}

fn check(a: &M3<RatFunc>, points: &[BTreeMap<Var, Q>]) {
    let d = det_row(a, 0);
    for (r, c) in [(1, 0), (2, 2)] {
        assert_eq!(det_row(a, r), d, "row {r} expansion differs");
        assert_eq!(det_col(a, c), d, "column {c} expansion differs");
    }
    let dens: MPoly = a.iter().flatten().map(|e| e.denom().clone()).product();
    assert!(
        dens.div_exact(d.denom()).is_some(),
        "denominator {} does not divide {}",
        d.denom(),
        dens
    );
    for p in points {
        let vals: Option<Vec<Q>> = a.iter().flatten().map(|e| e.eval(p)).collect();
        let Some(vals) = vals else { continue };
        let m: M3<Q> = std::array::from_fn(|i| std::array::from_fn(|j| vals[3 * i + j].clone()));
        assert_eq!(d.eval(p), Some(det_q(&m)), "at {p:?}");
    }
}

fn params() -> (RatFunc, RatFunc, RatFunc, RatFunc, RatFunc) {
    let rv = |n: &str| RatFunc::var(Var::new(n));
    (rv("m"), rv("J_x"), rv("t"), rv("c_t"), rv("s"))
}

fn airframe_points() -> Vec<BTreeMap<Var, Q>> {
    let names = ["m", "J_x", "t", "c_t", "s"];
    [[3i64, 2, 1, 5, 7], [-1, 4, -3, 2, 1], [5, -7, 2, 3, -2]]
        .iter()
        .map(|vals| {
            names
                .iter()
                .zip(vals)
                .map(|(n, v)| (Var::new(n), Q::new(*v, 1 + v.abs())))
                .collect()
        })
        .collect()
}

#[test]
fn structured_airframe_like_matrix() {
    let (m, jx, t, ct, s) = params();
    let one = RatFunc::one();
    // sI - A for an A with parameter-dependent rational entries.
    let a: M3<RatFunc> = [
        [
            &s - &ct / &m,
            -(&one + &t * &t) / &jx,
            &ct * &t / (&m * &jx),
        ],
        [&m / (&jx - &m), s.clone(), -&one / &t],
        [
            &t / &m,
            &ct * RatFunc::from_i64(2) / (&one - &t * &t),
            &s + &ct / &jx,
        ],
    ];
    check(&a, &airframe_points());
    let d = det_row(&a, 0);
    // The characteristic polynomial is monic of degree 3 in s.
    assert_eq!(d.numer().degree_in(&Var::new("s")), 3);
    assert_eq!(d.denom().degree_in(&Var::new("s")), 0);
}

#[test]
fn singular_matrix_has_zero_determinant() {
    let (m, jx, t, ..) = params();
    let r0 = [&m / &jx, &t + &m, RatFunc::one() / (&t - &jx)];
    let k = &t / (&m + RatFunc::one());
    let r1 = [&r0[0] * &k, &r0[1] * &k, &r0[2] * &k];
    let r2 = [&jx * &jx, &m - &t, &m * &t / &jx];
    let a: M3<RatFunc> = [r0, r1, r2];
    assert!(det_row(&a, 0).is_zero());
    assert!(det_col(&a, 1).is_zero());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    #[test]
    fn random_symbolic_matrices(entries in prop::collection::vec(small_ratfunc(), 9),
                                pts in prop::collection::vec(point(), 3),
                                k in small_nonzero_q()) {
        let a: M3<RatFunc> = std::array::from_fn(|i| std::array::from_fn(|j| entries[3 * i + j].clone()));
        check(&a, &pts);
        // Scaling a row scales the determinant.
        let mut b = a.clone();
        for e in b[1].iter_mut() {
            *e = &*e * RatFunc::constant(k.clone());
        }
        prop_assert_eq!(det_row(&b, 0), det_row(&a, 0) * RatFunc::constant(k));
    }
}

/// Fraction-ful Gaussian elimination, the worst case for intermediate
/// growth: every step reduces to lowest terms through multivariate gcds.
fn det_gauss(mut a: Vec<Vec<RatFunc>>) -> RatFunc {
    let n = a.len();
    let mut det = RatFunc::one();
    for c in 0..n {
        let Some(p) = (c..n).find(|&r| !a[r][c].is_zero()) else {
            return RatFunc::zero();
        };
        if p != c {
            a.swap(p, c);
            det = -det;
        }
        let pivot = a[c][c].clone();
        det = &det * &pivot;
        let pivot_row = a[c].clone();
        for row in a.iter_mut().skip(c + 1) {
            let f = &row[c] / &pivot;
            for (x, y) in row.iter_mut().zip(&pivot_row).skip(c) {
                *x = &*x - &f * y;
            }
        }
    }
    det
}

/// Laplace expansion along the first row.
fn det_laplace(a: &[Vec<RatFunc>]) -> RatFunc {
    if a.len() == 1 {
        return a[0][0].clone();
    }
    (0..a.len())
        .map(|j| {
            let minor: Vec<Vec<RatFunc>> = a[1..]
                .iter()
                .map(|row| {
                    row.iter()
                        .enumerate()
                        .filter(|(k, _)| *k != j)
                        .map(|(_, e)| e.clone())
                        .collect()
                })
                .collect();
            let t = &a[0][j] * det_laplace(&minor);
            if j % 2 == 0 { t } else { -t }
        })
        .sum()
}

#[test]
fn dense_airframe_matrix_by_elimination_and_expansion() {
    let rv = |n: &str| RatFunc::var(Var::new(n));
    let (m, jx, jy, jz, ct, t) = (rv("m"), rv("J_x"), rv("J_y"), rv("J_z"), rv("c_t"), rv("t"));
    let one = RatFunc::one();
    let pool = [
        &ct / &m,
        &t / &jx,
        (&jy - &jz) / &jx,
        &ct * &t / &jy,
        &one / (&one + &t * &t),
        &m / &jz,
        (&jz - &jx) / &jy,
        &ct / (&m * &jx) + &t,
        &jx / &m - &one,
    ];
    let n = 4;
    let a: Vec<Vec<RatFunc>> = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| &pool[(3 * i + 5 * j) % pool.len()] + RatFunc::from_i64((i == j) as i64))
                .collect()
        })
        .collect();
    let by_gauss = det_gauss(a.clone());
    let by_laplace = det_laplace(&a);
    assert_eq!(by_gauss, by_laplace);
    let names = ["m", "J_x", "J_y", "J_z", "c_t", "t"];
    for vals in [[2i64, 3, 5, 7, 11, 13], [-3, 2, 9, 4, 1, -1]] {
        let p: BTreeMap<Var, Q> = names
            .iter()
            .zip(vals)
            .map(|(n, v)| (Var::new(n), Q::new(v, 3)))
            .collect();
        let num: Vec<Vec<RatFunc>> = a
            .iter()
            .map(|row| {
                row.iter()
                    .map(|e| RatFunc::constant(e.eval(&p).unwrap()))
                    .collect()
            })
            .collect();
        assert_eq!(
            Some(det_gauss(num).as_constant().unwrap()),
            by_gauss.eval(&p)
        );
    }
    let dens: MPoly = a.iter().flatten().map(|e| e.denom().clone()).product();
    assert!(dens.div_exact(by_gauss.denom()).is_some());
}

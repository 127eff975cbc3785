//! Strategies and independent oracles shared by the integration tests.
//!
//! The oracles (Leibniz determinant, rank by minors) deliberately share no
//! code with the crate's elimination, so agreement is evidence, not tautology.

#![allow(dead_code)]

use proptest::prelude::*;
use rotorproof_field::testing::{small_q, small_q23};
use rotorproof_field::{Field, Q, Q23};
use rotorproof_matrix::Matrix;

pub fn q(n: i64) -> Q {
    Q::from(n)
}

pub fn mat_q(rows: usize, cols: usize) -> impl Strategy<Value = Matrix<Q>> {
    proptest::collection::vec(small_q(), rows * cols)
        .prop_map(move |v| Matrix::from_row_major(rows, cols, v).expect("length matches"))
}

pub fn mat_q23(rows: usize, cols: usize) -> impl Strategy<Value = Matrix<Q23>> {
    proptest::collection::vec(small_q23(), rows * cols)
        .prop_map(move |v| Matrix::from_row_major(rows, cols, v).expect("length matches"))
}

/// Square rational matrices of size 1..=max.
pub fn square_q(max: usize) -> impl Strategy<Value = Matrix<Q>> {
    (1..=max).prop_flat_map(|n| mat_q(n, n))
}

pub fn square_q23(max: usize) -> impl Strategy<Value = Matrix<Q23>> {
    (1..=max).prop_flat_map(|n| mat_q23(n, n))
}

/// Pairs of same-size square rational matrices.
pub fn square_pair_q(max: usize) -> impl Strategy<Value = (Matrix<Q>, Matrix<Q>)> {
    (1..=max).prop_flat_map(|n| (mat_q(n, n), mat_q(n, n)))
}

pub fn square_pair_q23(max: usize) -> impl Strategy<Value = (Matrix<Q23>, Matrix<Q23>)> {
    (1..=max).prop_flat_map(|n| (mat_q23(n, n), mat_q23(n, n)))
}

/// Rectangular rational matrices up to max × max.
pub fn rect_q(max: usize) -> impl Strategy<Value = Matrix<Q>> {
    (1..=max, 1..=max).prop_flat_map(|(r, c)| mat_q(r, c))
}

/// Products B·C through an inner dimension k ≤ 3, so rank ≤ k (often < min(r, c)).
pub fn low_rank_q(max: usize) -> impl Strategy<Value = Matrix<Q>> {
    (1..=max, 1..=max, 0..=3usize)
        .prop_flat_map(|(r, c, k)| (mat_q(r, k), mat_q(k, c)))
        .prop_map(|(b, c)| &b * &c)
}

/// Square matrices (n ≥ 2) where one row is a multiple of another: singular.
pub fn singular_q(max: usize) -> impl Strategy<Value = Matrix<Q>> {
    (2..=max)
        .prop_flat_map(|n| (mat_q(n, n), 0..n, 1..n, small_q()))
        .prop_map(|(mut a, i, off, lambda)| {
            let n = a.rows();
            let j = (i + off) % n;
            for c in 0..n {
                a[(j, c)] = a[(i, c)].clone() * lambda.clone();
            }
            a
        })
}

/// The Leibniz expansion Σ_σ sgn(σ) Π a_{i,σ(i)}: an oracle independent of elimination.
pub fn leibniz_det<F: Field>(a: &Matrix<F>) -> F {
    let n = a.rows();
    let mut perm: Vec<usize> = (0..n).collect();
    let mut total = F::zero();
    permute(&mut perm, 0, &mut |p| {
        let inversions = (0..n)
            .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
            .filter(|&(i, j)| p[i] > p[j])
            .count();
        let term = (0..n).fold(F::one(), |acc, i| acc * a[(i, p[i])].clone());
        total = if inversions % 2 == 0 {
            total.clone() + term
        } else {
            total.clone() - term
        };
    });
    total
}

fn permute(p: &mut Vec<usize>, k: usize, f: &mut impl FnMut(&[usize])) {
    if k == p.len() {
        f(p);
        return;
    }
    for i in k..p.len() {
        p.swap(k, i);
        permute(p, k + 1, f);
        p.swap(k, i);
    }
}

fn subsets(n: usize, k: usize) -> Vec<Vec<usize>> {
    if k == 0 {
        return vec![vec![]];
    }
    if n < k {
        return vec![];
    }
    let mut out = subsets(n - 1, k);
    for mut s in subsets(n - 1, k - 1) {
        s.push(n - 1);
        out.push(s);
    }
    out
}

/// The rank as the largest size of a nonzero minor (Leibniz determinants).
pub fn rank_by_minors<F: Field>(a: &Matrix<F>) -> usize {
    for k in (1..=a.rows().min(a.cols())).rev() {
        for rs in subsets(a.rows(), k) {
            for cs in subsets(a.cols(), k) {
                if !leibniz_det(&a.submatrix(&rs, &cs)).is_zero() {
                    return k;
                }
            }
        }
    }
    0
}

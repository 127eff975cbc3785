//! An independent decision of "the hover wrench is interior to the cone of the
//! working rotors", by Minkowski–Weyl instead of facet normals: w ∈ int cone(A)
//! iff rank A = 4 and some u > 0 has A·u = w. The feasible set F = {u ≥ 0 : Au = w}
//! is convex, so such u exists iff every coordinate j is positive somewhere on F,
//! i.e. at a vertex (a basic feasible solution) or along an extreme ray (a
//! sign-consistent circuit of A). Shares nothing with the prover but the matrix crate.

use rotorproof_field::{Field, OrderedField, Q23};
use rotorproof_matrix::Matrix;

fn subsets(n: usize, k: usize) -> Vec<Vec<usize>> {
    if k == 0 {
        return vec![vec![]];
    }
    if n < k {
        return vec![];
    }
    let mut with: Vec<Vec<usize>> = subsets(n - 1, k - 1)
        .into_iter()
        .map(|mut s| {
            s.push(n - 1);
            s
        })
        .collect();
    with.extend(subsets(n - 1, k));
    with
}

pub fn interior_of_cone(a: &Matrix<Q23>, w: &[Q23; 4]) -> bool {
    let k = a.cols();
    if a.rank() < 4 {
        return false;
    }
    let mut positive_somewhere = vec![false; k];
    let wcol = Matrix::column(w.to_vec());
    let mut feasible = false;
    for basis in subsets(k, 4) {
        let Some(inv) = a.select_columns(&basis).inverse() else {
            continue;
        };
        let u = &inv * &wcol;
        if (0..4).all(|i| !u[(i, 0)].is_negative()) {
            feasible = true;
            for i in 0..4 {
                if u[(i, 0)].is_positive() {
                    positive_somewhere[basis[i]] = true;
                }
            }
        }
    }
    for size in 2..=5.min(k) {
        for s in subsets(k, size) {
            let sub = a.select_columns(&s);
            let null = sub.nullspace();
            if null.cols() != 1 {
                continue;
            }
            let d: Vec<Q23> = (0..size).map(|i| null[(i, 0)].clone()).collect();
            let flip = d
                .iter()
                .find(|x| !x.is_zero())
                .is_some_and(|x| x.is_negative());
            let d: Vec<Q23> = d.into_iter().map(|x| if flip { -x } else { x }).collect();
            if d.iter().all(|x| x.is_positive()) {
                for &j in &s {
                    positive_somewhere[j] = true;
                }
            }
        }
    }
    feasible && positive_somewhere.iter().all(|&p| p)
}

//! f64 literals, f64 matrices of exact ones, and the model-text hash.

use nalgebra::DMatrix;
use rotorproof_field::{OrderedField, Q, Q23};
use rotorproof_matrix::Matrix;

/// The nearest double to `q` as a Rust literal that reads back to the same
/// double (`{:?}` is the shortest round-trip form).
pub fn rust_f64(q: &Q) -> String {
    float(q.to_f64())
}

/// A double as a round-trip Rust literal; `-0.0` is written `0.0` (same value
/// in every product the controller forms, and stable text).
pub fn float(x: f64) -> String {
    let x = if x == 0.0 { 0.0 } else { x };
    format!("{x:?}")
}

/// FNV-1a, 64 bit: a dependency-free fingerprint of the model text, so a
/// generated constant names the exact text it came from.
pub fn fnv1a64(text: &str) -> u64 {
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The double nearest to q (ties: either), decided exactly: `Q23::to_f64` is only a
/// nearby double (5√3/51 comes out one ulp off), so step to a neighbour while it is
/// strictly closer.
pub fn nearest_f64(q: &Q23) -> f64 {
    let exact = |y: f64| {
        Matrix::from_f64_exact(1, 1, &[y])
            .ok()
            .map(|m| Q23::from(m[(0, 0)].clone()))
    };
    let dist = |y: f64| exact(y).map(|e| (e - q.clone()).abs());
    let mut x = q.to_f64();
    for step in [f64::next_up, f64::next_down] {
        loop {
            let (here, there) = (dist(x), dist(step(x)));
            match (here, there) {
                (Some(h), Some(t)) if t < h => x = step(x),
                _ => break,
            }
        }
    }
    x
}

/// The f64 matrix of an exact one, entry by entry.
pub(crate) fn dense(m: &Matrix<Q>) -> DMatrix<f64> {
    DMatrix::from_fn(m.rows(), m.cols(), |i, j| m[(i, j)].to_f64())
}

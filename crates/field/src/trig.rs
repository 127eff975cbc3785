//! Exact sine and cosine of every multiple of 15°, in Q(√2, √3).

use crate::{Field, Q, Q23};

/// cos(k·15°) for k = 0..=6, the first quadrant.
fn cos_first_quadrant(k: i64) -> Q23 {
    let q = |n: i64, d: i64| Q::new(n, d);
    let z = Q::zero;
    match k {
        0 => Q23::one(),
        1 => Q23::new(z(), q(1, 4), z(), q(1, 4)), // (√6 + √2)/4
        2 => Q23::new(z(), z(), q(1, 2), z()),     // √3/2
        3 => Q23::new(z(), q(1, 2), z(), z()),     // √2/2
        4 => Q23::from(q(1, 2)),
        5 => Q23::new(z(), q(-1, 4), z(), q(1, 4)), // (√6 − √2)/4
        6 => Q23::zero(),
        _ => unreachable!("first quadrant index {k}"),
    }
}

/// cos(k·15°) exactly, for any integer k.
pub fn cos_15(k: i64) -> Q23 {
    let k = k.rem_euclid(24);
    match k {
        0..=6 => cos_first_quadrant(k),
        7..=12 => -cos_first_quadrant(12 - k),
        13..=18 => -cos_first_quadrant(k - 12),
        _ => cos_first_quadrant(24 - k),
    }
}

/// sin(k·15°) exactly, for any integer k: sin x = cos(90° − x).
pub fn sin_15(k: i64) -> Q23 {
    cos_15(6 - k)
}

/// `Some(k)` when `degrees` is exactly k·15°.
pub fn multiple_of_15(degrees: &Q) -> Option<i64> {
    let k = degrees.clone() / Q::from(15);
    if !k.is_integer() {
        return None;
    }
    i64::try_from(k.floor()).ok()
}

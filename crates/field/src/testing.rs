//! Proptest strategies for exact scalars, shared by the workspace's tests.

use crate::{Q, Q23};
use proptest::prelude::*;

/// Rationals with small numerators and denominators (cheap, still exercising reduction).
pub fn small_q() -> impl Strategy<Value = Q> {
    (-60i64..=60, 1i64..=12).prop_map(|(n, d)| Q::new(n, d))
}

/// Nonzero small rationals.
pub fn small_nonzero_q() -> impl Strategy<Value = Q> {
    (1i64..=60, 1i64..=12, any::<bool>())
        .prop_map(|(n, d, neg)| Q::new(if neg { -n } else { n }, d))
}

/// Elements of Q(√2, √3) with small rational coordinates, sometimes sparse.
pub fn small_q23() -> impl Strategy<Value = Q23> {
    let coord = prop_oneof![2 => Just(Q::from(0)), 3 => small_q()];
    [coord.clone(), coord.clone(), coord.clone(), coord]
        .prop_map(|[a, b, c, d]| Q23::new(a, b, c, d))
}

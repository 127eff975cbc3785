//! The small-integer fast path of `Q` against plain `BigRational`, on the
//! kind of work rotorproof does: sums of products of small rationals (the 3 × 3
//! determinants and dot products of the facet normals in Q(√2,√3)).

use criterion::{Criterion, criterion_group, criterion_main};
use num_rational::BigRational;
use rotorproof_field::{Field, Q, Q23};
use std::hint::black_box;

fn data() -> Vec<(i64, i64)> {
    (1..=64)
        .map(|i| ((i * 37) % 23 - 11, (i * 13) % 17 + 1))
        .collect()
}

fn dot_big(v: &[(i64, i64)]) -> BigRational {
    let q: Vec<BigRational> = v
        .iter()
        .map(|&(n, d)| BigRational::new(n.into(), d.into()))
        .collect();
    q.windows(2)
        .fold(BigRational::from_integer(0.into()), |acc, w| {
            acc + &w[0] * &w[1]
        })
}

fn dot_q(v: &[(i64, i64)]) -> Q {
    let q: Vec<Q> = v.iter().map(|&(n, d)| Q::new(n, d)).collect();
    q.windows(2).fold(Q::zero(), |acc, w| acc + &w[0] * &w[1])
}

fn bench(c: &mut Criterion) {
    let v = data();
    let mut g = c.benchmark_group("rational");
    g.bench_function("BigRational: 63 products summed", |b| {
        b.iter(|| dot_big(black_box(&v)))
    });
    g.bench_function("Q (fast path): 63 products summed", |b| {
        b.iter(|| dot_q(black_box(&v)))
    });
    let x = Q23::parse("1/5*(sqrt6 + sqrt2)/4 - 1/400*sqrt3").unwrap();
    let y = Q23::parse("-1/5*(sqrt6 - sqrt2)/4 + 1/400").unwrap();
    g.bench_function("Q23 multiply", |b| {
        b.iter(|| black_box(&x).mul_ref(black_box(&y)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

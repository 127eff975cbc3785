//! Determinant and inverse of a 12 × 12 matrix over Q(s) and over Q(m, J, t)(s):
//! sI − A for the 12-state linearized multirotor at general hover with yaw
//! ψ = 2·atan(t) (A_t of (4.3) with sin ψ = 2t/(1+t²), cos ψ = (1−t²)/(1+t²)),
//! the matrix whose inverse yields the transfer matrix G(s) = C(sI − A)⁻¹B.

use criterion::{Criterion, criterion_group, criterion_main};
use rotorproof_field::{Field, Q};
use rotorproof_matrix::Matrix;
use rotorproof_multipoly::RatFunc;
use rotorproof_poly::{Poly, RatFn};
use std::hint::black_box;

/// sI − A from the parameters m, J (J_x = J_y = J, J_z = 2J) and t, over any coefficient field.
fn s_minus_a<F: Field>(m: F, j: F, t: F) -> Matrix<RatFn<F>> {
    let c = |x: F| RatFn::constant(x);
    let q = |n: i64, d: i64| F::from_q(&Q::new(n, d));
    let (g, c_t, c_r) = (q(49, 5), q(1, 4), q(1, 1000));
    let one_t2 = F::one() + t.clone() * t.clone();
    let (sin, cos) = (
        q(2, 1) * t.clone() / one_t2.clone(),
        (F::one() - t.clone() * t) / one_t2,
    );
    let mut a = Matrix::<F>::zeros(12, 12);
    for i in 0..3 {
        a[(i, i + 3)] = F::one();
        a[(i + 3, i + 3)] = -(c_t.clone() / m.clone());
        a[(i + 6, i + 9)] = F::one();
    }
    let jz = q(2, 1) * j.clone();
    for (i, jj) in [j.clone(), j, jz].into_iter().enumerate() {
        a[(9 + i, 9 + i)] = -(c_r.clone() / jj);
    }
    a[(3, 6)] = g.clone() * sin.clone();
    a[(3, 7)] = g.clone() * cos.clone();
    a[(4, 6)] = -(g.clone() * cos);
    a[(4, 7)] = g * sin;
    let s = RatFn::from_poly(Poly::x());
    Matrix::from_fn(12, 12, |i, k| {
        let d = if i == k { s.clone() } else { RatFn::zero() };
        d - c(a[(i, k)].clone())
    })
}

fn bench(c: &mut Criterion) {
    let numeric = s_minus_a(Q::from(2), Q::new(1, 200), Q::new(1, 3));
    let symbolic = s_minus_a(RatFunc::var("m"), RatFunc::var("J"), RatFunc::var("t"));
    let mut g = c.benchmark_group("12x12 sI-A");
    g.sample_size(10);
    g.bench_function("det over Q(s)", |b| {
        b.iter(|| black_box(&numeric).determinant())
    });
    g.bench_function("inverse over Q(s)", |b| {
        b.iter(|| black_box(&numeric).inverse())
    });
    g.bench_function("det over Q(m,J,t)(s)", |b| {
        b.iter(|| black_box(&symbolic).determinant())
    });
    g.bench_function("inverse over Q(m,J,t)(s)", |b| {
        b.iter(|| black_box(&symbolic).inverse())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

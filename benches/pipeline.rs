//! The symbolic pipeline of the interactor issue, timed side by side with
//! benches/sympy_pipeline.py: the quadrotor (3.1)–(3.9) at the general fixed
//! attitude with φ, θ, ψ symbolic (half-angle tangents) and m, J_x, J_y, J_z
//! symbolic (c_t, c_r, g from Table 6.1): trim and Jacobians, G(s), the
//! modified left interactor from the Markov parameters, K_p and its minors.

use criterion::{Criterion, criterion_group, criterion_main};
use rotorproof_dynamics::{Angle, Condition, Drag, Model, Param, Params, linearize};
use rotorproof_field::Q;
use rotorproof_interactor::{leading_minors, left_interactor, transfer_matrix};
use std::hint::black_box;

fn model() -> Model {
    let params = Params::symbolic()
        .with(Param::Ct, Q::new(1, 4))
        .with(Param::Cr, Q::new(1, 1000))
        .with(Param::Gravity, Q::new(49, 5));
    Model::under_actuated(Drag::Absolute)
        .with_params(&params)
        .expect("valid parameters")
}

fn condition() -> Condition {
    let t = |name: &str| Angle::symbol(name).expect("a fresh symbol");
    Condition::fixed_attitude(t("t_phi"), t("t_theta"), t("t_psi"))
}

fn interactor_pipeline(model: &Model, cond: &Condition) -> usize {
    let lin = linearize(model, cond).expect("a trim exists");
    let x = left_interactor(&lin.a, &lin.b, &lin.c).expect("G is full rank");
    leading_minors(&x.kp).map_or(0, |m| m.len())
}

fn with_transfer_matrix(model: &Model, cond: &Condition) -> usize {
    let lin = linearize(model, cond).expect("a trim exists");
    let g = transfer_matrix(&lin.a, &lin.b, &lin.c).expect("square shapes");
    let x = left_interactor(&lin.a, &lin.b, &lin.c).expect("G is full rank");
    g.rows() + leading_minors(&x.kp).map_or(0, |m| m.len())
}

fn bench(c: &mut Criterion) {
    let (m, cond) = (model(), condition());
    let mut g = c.benchmark_group("fixed attitude, symbolic");
    g.sample_size(10);
    g.bench_function("trim + Jacobians + interactor + K_p + minors", |b| {
        b.iter(|| interactor_pipeline(black_box(&m), black_box(&cond)))
    });
    g.bench_function("the same + G(s)", |b| {
        b.iter(|| with_transfer_matrix(black_box(&m), black_box(&cond)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

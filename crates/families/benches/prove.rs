//! Proof times of the issue-5 families on the shipped quadrotor (release).

use criterion::{Criterion, criterion_group, criterion_main};
use rotorproof_airframe::parse_model;
use rotorproof_families::{cruise_x, done_when_params, fixed_attitude_box, hover, open_quarter};
use rotorproof_proof::{Limits, Q, prove_pattern};

fn quad() -> rotorproof_airframe::Airframe {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/quad-x.json"
    ))
    .expect("model");
    parse_model(&text).expect("valid model")
}

fn bench(c: &mut Criterion) {
    let a = quad();
    let limits = Limits::default();
    c.bench_function(
        "prove hover + cruise_x over (-90°, 90°) (derivation + Sturm)",
        |b| {
            b.iter(|| {
                for f in [hover(&a, open_quarter()), cruise_x(&a, open_quarter())] {
                    let f = f.expect("family");
                    assert!(
                        prove_pattern(&f.minors, &f.vars, &limits)
                            .expect("proof")
                            .pattern()
                            .is_some()
                    );
                }
            })
        },
    );
    let deg = (Q::from(-60), false, Q::from(60), false);
    c.bench_function(
        "prove fixed attitude box, 7 variables (derivation + Bernstein)",
        |b| {
            b.iter(|| {
                let f = fixed_attitude_box(&a, deg.clone(), &done_when_params()).expect("family");
                assert_eq!(
                    prove_pattern(&f.minors, &f.vars, &limits)
                        .expect("proof")
                        .pattern()
                        .as_deref(),
                    Some("+---")
                );
            })
        },
    );
}

criterion_group! { name = benches; config = Criterion::default().sample_size(10); targets = bench }
criterion_main!(benches);

//! `verify octo NNPPNNPP`: every pattern up to 4 failed rotors, exact, with the
//! lattice and the distributor table (what the CLI computes, without printing).

use criterion::{Criterion, criterion_group, criterion_main};
use rotorproof_airframe::builtin;
use rotorproof_failures::{Lattice, analyze, check_distributor, default_max_failures};
use std::hint::black_box;

fn verify(frame: &str, arrangement: &str) -> usize {
    let a = builtin(frame, arrangement).expect("built-in airframe");
    let analysis = analyze(&a, default_max_failures(&a)).expect("valid max failures");
    let lattice = Lattice::new(&analysis);
    let dist = check_distributor(&a, &analysis).map_or(0, |d| d.rows.len());
    analysis.compensable().count() + lattice.minimal_uncompensable.len() + dist
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("verify");
    g.sample_size(20);
    g.bench_function("octo NNPPNNPP, up to 4 failures", |b| {
        b.iter(|| verify(black_box("octo"), "NNPPNNPP"))
    });
    let octo = builtin("octo", "NNPPNNPP").expect("built-in airframe");
    g.bench_function("analyze alone: octo NNPPNNPP, up to 4 failures", |b| {
        b.iter(|| analyze(black_box(&octo), 4).expect("valid").verdicts.len())
    });
    let model = |path: &str| {
        let text = std::fs::read_to_string(format!("{}/../../{path}", env!("CARGO_MANIFEST_DIR")))
            .expect("benchmark model");
        rotorproof_airframe::parse_model(&text).expect("valid model")
    };
    let irregular_10 = model("models/bench/irregular-10.json");
    g.bench_function("analyze alone: irregular-10, up to 3 failures", |b| {
        b.iter(|| {
            analyze(black_box(&irregular_10), 3)
                .expect("valid")
                .verdicts
                .len()
        })
    });
    let irregular_16 = model("models/bench/irregular-16.json");
    g.bench_function("analyze alone: irregular-16, up to 12 failures", |b| {
        b.iter(|| {
            analyze(black_box(&irregular_16), 12)
                .expect("valid")
                .verdicts
                .len()
        })
    });
    g.bench_function("hexa NNPPNP, up to 2 failures", |b| {
        b.iter(|| verify(black_box("hexa"), "NNPPNP"))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

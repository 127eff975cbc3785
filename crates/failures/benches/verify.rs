//! `verify octo NNPPNNPP`: every pattern up to 4 failed rotors, exact, with the
//! lattice and the distributor table (what the CLI computes, without printing);
//! and `check_distributor` alone on the irregular benchmark frames.

use criterion::{Criterion, criterion_group, criterion_main};
use rotorproof_airframe::{Airframe, builtin, parse_model};
use rotorproof_failures::{
    FailureAnalysis, Lattice, Pattern, analyze, check_distributor, default_max_failures,
};
use std::hint::black_box;

fn verify(frame: &str, arrangement: &str) -> usize {
    let a = builtin(frame, arrangement).expect("built-in airframe");
    let analysis = analyze(&a, default_max_failures(&a)).expect("valid max failures");
    let lattice = Lattice::new(&analysis);
    let dist = check_distributor(&a, &analysis).map_or(0, |d| d.rows.len());
    analysis.compensable().count() + lattice.minimal_uncompensable.len() + dist
}

/// A benchmark model and its failure analysis to `max_failures` (computed once,
/// outside the timed loop).
fn irregular(text: &str, max_failures: usize) -> (Airframe, FailureAnalysis) {
    let a = parse_model(text).expect("benchmark model");
    let analysis = analyze(&a, max_failures).expect("valid max failures");
    (a, analysis)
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

    let mut g = c.benchmark_group("check_distributor");
    g.sample_size(10);
    let (a, analysis) = irregular(include_str!("../../../models/bench/irregular-10.json"), 3);
    g.bench_function("irregular-10, up to 3 failures", |b| {
        b.iter(|| check_distributor(black_box(&a), &analysis).map(|d| d.rows.len()))
    });
    // The 16-rotor frame at the default depth (12 failures): all 64,839
    // patterns, taken as compensable without the (long) analysis; set
    // ROTORPROOF_BENCH_16=1 to include it.
    if std::env::var_os("ROTORPROOF_BENCH_16").is_some() {
        let a16 = parse_model(include_str!("../../../models/bench/irregular-16.json"))
            .expect("benchmark model");
        let depth = default_max_failures(&a16);
        let mut analysis16 = analyze(&a16, 0).expect("no failures");
        let template = analysis16.verdicts[0].clone();
        analysis16.verdicts = (0..1u32 << 16)
            .map(Pattern)
            .filter(|p| p.len() <= depth)
            .map(|pattern| {
                let mut v = template.clone();
                v.pattern = pattern;
                v
            })
            .collect();
        analysis16.max_failures = depth;
        assert!(analysis16.verdicts.iter().all(|v| v.compensable));
        g.bench_function("irregular-16, default depth", |b| {
            b.iter(|| check_distributor(black_box(&a16), &analysis16).map(|d| d.rows.len()))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

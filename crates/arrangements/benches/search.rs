//! `search hexa --max-failures 2` and `search octo --max-failures 4` (every
//! class decided exactly, front marked, ranked), each against the baseline of
//! deciding one arrangement of the same frame to the same depth in the same run
//! (hexa PNPNNP, the dissertation's NNPPNP; octo NNPPNNPP).

use criterion::{Criterion, criterion_group, criterion_main};
use rotorproof_airframe::builtin;
use rotorproof_arrangements::{Group, Objective, evaluate, search, spins_key, with_spins};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("search");
    g.sample_size(10);
    for (family, n, k, single) in [("hexa", 6, 2, "PNPNNP"), ("octo", 8, 4, "NNPPNNPP")] {
        let template = builtin(family, &"N".repeat(n)).expect("built-in frame");
        let group = Group::regular(n);
        g.bench_function(format!("search {family} K={k}"), |b| {
            b.iter(|| {
                search(black_box(&template), &group, k, Objective::Front)
                    .unwrap()
                    .classes
                    .len()
            })
        });
        let one = with_spins(&template, spins_key(single).unwrap());
        g.bench_function(format!("single {family} {single} K={k}"), |b| {
            b.iter(|| evaluate(black_box(&one), k).unwrap().counts.len())
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

//! Real frames: import a flight stack's airframe and decide every failure
//! pattern up to 2 failed rotors (what `import …` then `verify --max-failures 2`
//! compute, without printing), each against a baseline measured in the same
//! run: the built-in regular frame with the same number of rotors, decided to
//! the same depth (so the ratio is what the imported, coaxial geometry costs).

use criterion::{Criterion, criterion_group, criterion_main};
use rotorproof_airframe::{builtin, parse_model};
use rotorproof_engine::import::{
    ArdupilotImportRequest, ArdupilotSource, ImportPx4Request, Px4Input, import_ardupilot,
    import_px4,
};
use rotorproof_failures::{Lattice, analyze};
use std::hint::black_box;

const DEPTH: usize = 2;

fn decide(a: &rotorproof_airframe::Airframe) -> usize {
    let analysis = analyze(a, DEPTH).expect("depth within the rotors");
    analysis.compensable().count() + Lattice::new(&analysis).minimal_uncompensable.len()
}

fn px4(file: &str) -> usize {
    let path = format!(
        "{}/../../models/real/px4/{file}",
        env!("CARGO_MANIFEST_DIR")
    );
    let report = import_px4(&ImportPx4Request::new(Px4Input::File(path.into()))).expect("imports");
    decide(&parse_model(&report.model).expect("an imported model parses"))
}

fn ardupilot(frame: &str) -> usize {
    let mut req = ArdupilotImportRequest::new(ArdupilotSource::Table(frame.into()));
    req.arm_length = Some(rotorproof_field::Q::new(1, 2));
    let report = import_ardupilot(&req).expect("imports");
    decide(&parse_model(&report.model).expect("an imported model parses"))
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("import");
    g.sample_size(20);
    g.bench_function("px4 12001_octo_cox: import + 2 failures", |b| {
        b.iter(|| px4(black_box("12001_octo_cox")))
    });
    g.bench_function("baseline: built-in octo NNPPNNPP, 2 failures", |b| {
        b.iter(|| decide(&builtin(black_box("octo"), "NNPPNNPP").unwrap()))
    });
    g.bench_function("ardupilot DODECAHEXA/X: import + 2 failures", |b| {
        b.iter(|| ardupilot(black_box("DODECAHEXA/X")))
    });
    g.bench_function("baseline: built-in dodeca (12 arms), 2 failures", |b| {
        b.iter(|| decide(&builtin(black_box("dodeca"), "NPNPNPNPNPNP").unwrap()))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

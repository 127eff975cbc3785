//! The integration tests of rotorproof-controllers: each linked crate against the
//! engine's reference law rebuilt from the same crate's metadata.

use rotorproof_codegen::Recorded;
use rotorproof_controllers::LINKED;
use rotorproof_engine::ControllerSource;
use rotorproof_sim::{Command, Registry, STATES};
use std::path::Path;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

fn command(c: Command) -> Vec<f64> {
    match c {
        Command::Wrench(v) | Command::Rotors(v) => v,
    }
}

/// Every linked crate and its rebuilt reference law, through ordinary and
/// non-finite samples: the same commands (the held one on a fault), y_m,
/// estimates and fault counts — the guard and the adapter are the crate's.
#[test]
fn the_reference_adapter_matches_the_linked_one_sample_by_sample() {
    let nan = [f64::NAN; STATES];
    let mut x = [0.0; STATES];
    x[2] = 0.3;
    x[7] = 0.02;
    let r = [0.5, 0.1, -0.2, 0.05];
    let samples = [(x, r), (nan, r), (x, [f64::INFINITY; 4]), (x, r)];
    for name in LINKED.linked() {
        let recorded = Recorded::parse(LINKED.manifest(name).unwrap()).unwrap();
        let model = root().join(&recorded.model);
        for adaptive in [true, false] {
            let linked = ControllerSource::resolve(&LINKED, name, &model, false).unwrap();
            let rebuilt = ControllerSource::resolve(&LINKED, name, &model, true).unwrap();
            assert!(linked.flown().starts_with("linked crate"));
            assert!(rebuilt.flown().starts_with("reference law rebuilt from"));
            let (mut a, mut b) = (
                linked.build(adaptive).unwrap(),
                rebuilt.build(adaptive).unwrap(),
            );
            assert_eq!(a.sample_time(), b.sample_time());
            assert_eq!(a.estimate_names(), b.estimate_names(), "{name}");
            for (k, (x, r)) in samples.iter().enumerate() {
                let (u, v) = (command(a.step(x, r)), command(b.step(x, r)));
                let close = |p: &[f64], q: &[f64]| {
                    p.len() == q.len()
                        && p.iter()
                            .zip(q)
                            .all(|(s, t)| (s - t).abs() <= 1e-9 * (1.0 + s.abs()))
                };
                assert!(close(&u, &v), "{name} sample {k}: {u:?} vs {v:?}");
                assert!(
                    close(&a.model_output(), &b.model_output()),
                    "{name} {k}: y_m"
                );
                assert!(
                    close(&a.estimates(), &b.estimates()),
                    "{name} {k}: estimates"
                );
                assert_eq!(a.faults(), b.faults(), "{name} sample {k}");
            }
            assert_eq!(a.faults(), 2, "{name}: the two non-finite samples");
        }
    }
}

//! Ch. 5's lists of compensable failure patterns against the mathematics.
//!
//! For every analysed pattern the prover's verdict must equal an independent
//! decision (vertex/ray enumeration, tests/common/cone.rs). The text's lists
//! are then compared with the proved sets: each disagreement is printed, and the
//! test asserts the mathematics, never the text.

use crate::common;

use rotorproof_airframe::builtin;
use rotorproof_engine::{self as engine, NoProgress, Source, VerifyReport, VerifyRequest};
use rotorproof_failures::{Pattern, analyze, masked_effectiveness};
use rotorproof_matrix::Matrix;
use serde_json::Value;
use std::collections::BTreeSet;

fn claims() -> Vec<Value> {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/models/dissertation/claims.json"
    ))
    .unwrap();
    let v: Value = serde_json::from_str(&text).unwrap();
    v["compensable_lists"].as_array().unwrap().clone()
}

fn sets(v: &Value) -> BTreeSet<Vec<usize>> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|s| {
            s.as_array()
                .unwrap()
                .iter()
                .map(|r| r.as_u64().unwrap() as usize)
                .collect()
        })
        .collect()
}

/// The working columns of C_a for a pattern (the independent check takes only those).
fn working_columns(
    ca: &Matrix<rotorproof_field::Q23>,
    p: Pattern,
) -> Matrix<rotorproof_field::Q23> {
    let cols: Vec<usize> = (0..ca.cols()).filter(|j| p.0 >> j & 1 == 0).collect();
    masked_effectiveness(ca, p).select_columns(&cols)
}

#[test]
fn chapter_5_lists_against_the_mathematics() {
    let mut disagreements = 0;
    for claim in claims() {
        let (frame, arr) = (
            claim["frame"].as_str().unwrap(),
            claim["arrangement"].as_str().unwrap(),
        );
        let a = builtin(frame, arr).unwrap();
        let k = claim["max_failures"].as_u64().unwrap() as usize;
        let analysis = analyze(&a, k).unwrap();
        let ca = a.effectiveness();
        let hover = a.hover_wrench();
        for v in &analysis.verdicts {
            let independent =
                common::cone::interior_of_cone(&working_columns(&ca, v.pattern), &hover);
            assert_eq!(
                v.compensable, independent,
                "{frame} {arr} {}: prover and independent check disagree",
                v.pattern
            );
        }
        let proved: BTreeSet<Vec<usize>> =
            analysis.compensable().map(|v| v.pattern.failed()).collect();
        let mut stated = sets(&claim["compensable"]);
        let all_up_to = claim["all_compensable_up_to"].as_u64().unwrap_or(0) as usize;
        stated.extend(
            analysis
                .verdicts
                .iter()
                .filter(|v| v.pattern.len() <= all_up_to)
                .map(|v| v.pattern.failed()),
        );
        let section = claim["section"].as_str().unwrap();
        for s in stated.difference(&proved) {
            disagreements += 1;
            println!(
                "{section} {frame} {arr}: the text lists {} as compensable; it is not",
                Pattern::from_failed(s)
            );
        }
        for s in proved.difference(&stated) {
            disagreements += 1;
            println!(
                "{section} {frame} {arr}: {} is compensable but the text omits it",
                Pattern::from_failed(s)
            );
        }
    }
    println!("{disagreements} disagreement(s) between Ch. 5 and the mathematics");
}

/// `verify` of a built-in frame, as the engine's typed report.
fn verify(frame: &str, arrangement: &str) -> VerifyReport {
    let source = Source::Builtin {
        frame: frame.into(),
        arrangement: arrangement.into(),
    };
    engine::verify(&VerifyRequest::new(source), &NoProgress).expect("a built-in frame verifies")
}

/// The compensable patterns of a report's document, in the order analysed.
fn compensable(r: &VerifyReport) -> Vec<Vec<usize>> {
    let doc = &r.document.failures.patterns;
    doc.iter()
        .filter(|p| p.compensable)
        .map(|p| p.failed.clone())
        .collect()
}

/// The Done-when figures of `verify`, which the independent check above also backs
/// (asked of the engine: mathematics, not the CLI contract).
#[test]
fn hexa_nnppnp_and_octo_nnppnnpp_sets() {
    let hexa = verify("hexa", "NNPPNP");
    let expect: Vec<Vec<usize>> = vec![
        vec![],
        vec![1],
        vec![4],
        vec![5],
        vec![6],
        vec![1, 4],
        vec![1, 5],
        vec![4, 6],
    ];
    assert_eq!(compensable(&hexa), expect);
    assert_eq!(
        compensable(&verify("hexa", "NPNPNP")),
        vec![Vec::<usize>::new()]
    );
    let octo = verify("octo", "NNPPNPP");
    let counts: Vec<usize> = (0..=4)
        .map(|k| octo.document.failures.counts[&k.to_string()])
        .collect();
    assert_eq!(counts, [1, 8, 24, 32, 16]);
    assert_eq!(
        octo.document.airframe.resolved_from.as_deref(),
        Some("NNPPNPP")
    );
}

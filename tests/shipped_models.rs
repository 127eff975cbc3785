//! Every shipped model file verifies with exit 0 (default depth n − 4): it hovers, every envelope
//! condition is feasible, and every expectation it states holds — the coaxial
//! X8 (1/8/16 compensable patterns for 0/1/2 failures) and Y6 (1/6/6) state
//! their counts, so a wrong verdict on coincident rotors fails here.

use crate::common;

#[test]
fn every_shipped_model_verifies() {
    let all: Vec<String> = [
        common::model_files("models"),
        common::model_files("models/real"),
    ]
    .concat();
    assert!(all.len() >= 10, "{all:?}");
    for m in &all {
        let o = common::rotorproof(&["verify", m]);
        assert_eq!(o.status.code(), Some(0), "{m}: {}", common::stderr(&o));
    }
}

#[test]
fn coaxial_models_state_the_issue_counts() {
    for (m, counts) in [
        ("models/coaxial-x8.json", [1, 8, 16]),
        ("models/coaxial-y6.json", [1, 6, 6]),
    ] {
        let r = common::verify_json(&[m, "--max-failures", "2"]);
        let got: Vec<u64> = (0..3)
            .map(|k| r["failures"]["counts"][k.to_string()].as_u64().unwrap())
            .collect();
        assert_eq!(got, counts, "{m}");
    }
}

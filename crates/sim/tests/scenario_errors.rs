//! Every bad scenario of tests/data/scenarios_bad.json is rejected with an error
//! that names its JSON path; the shipped scenarios all parse.

use rotorproof_sim::Scenario;
use serde_json::Value;
use std::path::Path;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

#[test]
fn bad_scenarios_name_their_path() {
    let text = std::fs::read_to_string(root().join("tests/data/scenarios_bad.json")).unwrap();
    let table: Value = serde_json::from_str(&text).unwrap();
    let cases = table["cases"].as_array().unwrap();
    assert!(cases.len() >= 20);
    for c in cases {
        let why = c["why"].as_str().unwrap();
        let err = Scenario::parse(&c["scenario"].to_string()).expect_err(why);
        assert_eq!(err.path, c["path"].as_str().unwrap(), "{why}: {err}");
        assert!(!err.problem.is_empty() && !err.to_string().contains('\n'), "{why}: {err}");
    }
}

#[test]
fn not_json_is_an_error_not_a_panic() {
    let e = Scenario::parse("{ \"name\": ").unwrap_err();
    assert!(e.problem.starts_with("not valid JSON"), "{e}");
    let e = Scenario::parse("[1, 2]").unwrap_err();
    assert_eq!(e.problem, "expected an object");
}

#[test]
fn shipped_scenarios_parse() {
    let dir = root().join("models/scenarios");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let s = Scenario::parse(&std::fs::read_to_string(&path).unwrap()).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(!s.note.is_empty(), "{}: every shipped scenario explains itself", path.display());
        n += 1;
    }
    assert!(n >= 9, "{n} scenarios");
}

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
        let text = c["text"]
            .as_str()
            .map_or_else(|| c["scenario"].to_string(), str::to_string);
        let start = std::time::Instant::now();
        let err = Scenario::parse(&text).expect_err(why);
        assert!(
            start.elapsed().as_secs_f64() < 5.0,
            "{why}: took {:?}",
            start.elapsed()
        );
        assert_eq!(err.path, c["path"].as_str().unwrap(), "{why}: {err}");
        let line = err.to_string();
        assert!(
            !err.problem.is_empty() && !line.contains('\n') && line.chars().count() <= 200,
            "{why}: {err}"
        );
    }
}

/// Large inputs are built here, not committed: a 10 MB number (over the file
/// bound), a 1 MB one (over the number bound), a 1 MB key. One short line each.
#[test]
fn huge_values_are_one_short_line() {
    let scenario = |horizon: &str| {
        format!(
            r#"{{"name": "t", "controller": "c", "horizon": {horizon}, "reference": [{{"from": 0}}]}}"#
        )
    };
    let cases = [
        (
            scenario(&"9".repeat(10_000_000)),
            "",
            "the limit is 4194304 bytes",
        ),
        (
            scenario(&"9".repeat(1_000_000)),
            "horizon",
            "longer than 60 characters",
        ),
        (
            scenario(&format!("\"0.{}1\"", "0".repeat(20_000))),
            "horizon",
            "longer than 60 characters",
        ),
        (
            format!(r#"{{"{}": 1}}"#, "k".repeat(1_000_000)),
            "kkkkkkkkkk",
            "unknown field",
        ),
    ];
    for (text, path, problem) in cases {
        let start = std::time::Instant::now();
        let e = Scenario::parse(&text).unwrap_err();
        assert!(start.elapsed().as_secs_f64() < 5.0, "{e}");
        assert!(
            e.path.starts_with(path) && e.problem.contains(problem),
            "{e}"
        );
        assert!(e.to_string().chars().count() <= 200, "{e}");
    }
}

#[test]
fn not_json_is_an_error_not_a_panic() {
    let e = Scenario::parse("{ \"name\": ").unwrap_err();
    assert!(e.problem.starts_with("not valid JSON"), "{e}");
    let e = Scenario::parse("[1, 2]").unwrap_err();
    assert_eq!(e.problem, "expected an object, found an array");
}

#[test]
fn shipped_scenarios_parse() {
    let dir = root().join("models/scenarios");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let s = Scenario::parse(&std::fs::read_to_string(&path).unwrap())
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            !s.note.is_empty(),
            "{}: every shipped scenario explains itself",
            path.display()
        );
        n += 1;
    }
    assert!(n >= 9, "{n} scenarios");
}

/// `to_json` writes a file `parse` reads back equal: every shipped scenario, and one
/// with every optional field (sensor noise, all three overrides, a lock value, sines).
#[test]
fn scenarios_round_trip_through_their_file() {
    let dir = root().join("models/scenarios");
    let mut texts: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| std::fs::read_to_string(e.unwrap().path()).unwrap())
        .collect();
    texts.push(
        r#"{"name": "all", "controller": "c", "horizon": 7.25, "model": "m.json",
        "plant_overrides": {"mass_scale": "1.0342", "inertia_scale": "9/10", "cm_scale": 1.1},
        "sensor_noise": {"noise_seed": 18446744073709551615, "distribution": "uniform",
                         "position": 0.001, "rate": 0.123456789},
        "initial_state": [0, 0, 0.1, 0, 0, 0, 0.01, 0, 0, 0, 0, 0],
        "reference": [{"from": 0},
                      {"from": 1.5, "z_E": {"ramp": {"value": 2, "slope": -0.5}},
                       "psi": {"sine": {"offset": 0.1, "amplitude": 0.2, "omega": 0.7, "phase": -1.05}}}],
        "failures": [{"rotor": 2, "time": 3.125, "type": "lock_in_place", "value": 4.2},
                     {"rotor": 1, "time": 2, "type": "lock_in_place"},
                     {"rotor": 3, "time": 4, "type": "loss_of_control", "u0": 1.5,
                      "terms": [{"amplitude": 0.3, "omega": 1.7, "phase": 0.25}]},
                     {"rotor": 4, "time": 5, "type": "loss_of_effectiveness", "k": 0.6180339887498949}],
        "acceptance": {"window": 2, "final_error": [0.1, 0.2, 0.3, 0.04], "bound": 50}}"#
            .into(),
    );
    for text in texts {
        let s = Scenario::parse(&text).unwrap();
        let again = Scenario::parse(&s.to_json()).unwrap_or_else(|e| panic!("{}: {e}", s.name));
        assert_eq!(again, s, "{}", s.name);
    }
}

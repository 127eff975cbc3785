//! `rotorproof simulate` end to end: the quad-x MRAC crate in the loop on the
//! nonlinear plant, the baseline measured on the same scenario, the refusal of
//! non-compensable failures, and bad input as exit 2 with a one-line error.

use crate::common;

use serde_json::Value;
use std::path::{Path, PathBuf};

fn out_dir(test: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorproof-sim-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn simulate(model: &str, scenario: &str, out: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["simulate", model, scenario, "--out", out.to_str().unwrap()];
    args.extend_from_slice(extra);
    common::rotorproof(&args)
}

fn summary(out: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap()
}

fn final_error(s: &Value, run: &str, output: &str) -> f64 {
    s[run]["final_error"][output]
        .as_f64()
        .unwrap_or(f64::INFINITY)
}

#[test]
fn case_one_short_tracks_within_its_bound_and_writes_every_file() {
    let out = out_dir("case1");
    let o = simulate(
        "models/quad-x.json",
        "models/scenarios/quad-x-case1.json",
        &out,
        &["--horizon", "20"],
    );
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let s = summary(&out);
    assert_eq!(s["accepted"], Value::Bool(true));
    let bounds = &s["acceptance"]["final_error"];
    for y in ["z_E", "y_E", "x_E", "psi"] {
        let (e, b) = (final_error(&s, "adaptive", y), bounds[y].as_f64().unwrap());
        assert!(e <= b, "{y}: final error {e} above {b}");
    }
    assert_eq!(s["adaptive"]["bounded"], Value::Bool(true));
    // 0–8 s take-off to 2 m: the hover thrust per rotor is m·g/4 = 4.9 N, and climbing needs more.
    assert!(s["adaptive"]["peak_thrust"].as_f64().unwrap() > 4.9);
    for f in ["plot.svg", "plot.png", "adaptive.csv", "baseline.csv"] {
        let len = std::fs::metadata(out.join(f)).map(|m| m.len()).unwrap_or(0);
        assert!(len > 1000, "{f}: {len} bytes");
    }
    let csv = std::fs::read_to_string(out.join("adaptive.csv")).unwrap();
    assert!(
        csv.starts_with(
            "t,x_E,y_E,z_E,xdot_E,ydot_E,zdot_E,phi,theta,psi,p,q,r,y_z_E,y_y_E,y_x_E,y_psi,y_m_z_E"
        ),
        "{}",
        &csv[..80]
    );
    // Every 10 ms over 20 s, plus the header: 2002 lines.
    assert_eq!(csv.lines().count(), 2002);
    let table = common::stdout(&o);
    assert!(
        table.contains("acceptance (adaptive): passed") && table.contains("baseline final"),
        "{table}"
    );
    let wide: Vec<&str> = table.lines().filter(|l| l.chars().count() > 100).collect();
    assert!(wide.is_empty(), "wider than 100 columns: {wide:?}");
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn adaptation_removes_the_mass_mismatch_offset_the_baseline_keeps() {
    let out = out_dir("mass");
    let o = simulate(
        "models/quad-x.json",
        "models/scenarios/quad-x-mass-mismatch.json",
        &out,
        &[],
    );
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let s = summary(&out);
    let (a, b) = (
        final_error(&s, "adaptive", "z_E"),
        final_error(&s, "baseline", "z_E"),
    );
    // Measured: adaptive 0.021 m, baseline 1.96 m (its fixed k_f* cannot carry 20 % more weight).
    assert!(
        b > 1.5 && a < 0.05 && a < b / 20.0,
        "adaptive {a}, baseline {b}"
    );
    assert_eq!(s["baseline"]["bounded"], Value::Bool(true));
    let _ = std::fs::remove_dir_all(&out);
}

/// Ch. 9 Case I (rotor 1 at 80 % from 20 s): the adaptive controller takes out
/// the drift the frozen baseline keeps. Measured (120 s): y_E final below 1e-4 m
/// adaptive, 0.0698 m baseline.
#[test]
fn after_a_rotor_failure_adaptation_beats_the_baseline() {
    let out = out_dir("case1-hexa");
    let o = simulate(
        "models/flight/hexa-nnppnp-tw25.json",
        "models/scenarios/hexa-ch9-case1.json",
        &out,
        &[],
    );
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let s = summary(&out);
    let (a, b) = (
        final_error(&s, "adaptive", "y_E"),
        final_error(&s, "baseline", "y_E"),
    );
    assert!(b > 0.03 && a < 0.1 * b, "adaptive {a}, baseline {b}");
    let _ = std::fs::remove_dir_all(&out);
}

/// Every shipped scenario with a (compensable) failure: the adaptive controller
/// keeps every signal bounded and meets the scenario's own acceptance.
#[test]
fn every_failure_scenario_stays_bounded_and_meets_its_bound() {
    let out = out_dir("failures");
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/scenarios");
    let mut flown = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let v: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        if v["failures"].as_array().is_none_or(|f| f.is_empty()) {
            continue;
        }
        let o = simulate(
            v["model"].as_str().unwrap(),
            path.to_str().unwrap(),
            &out,
            &[],
        );
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}: {}{}",
            path.display(),
            common::stdout(&o),
            common::stderr(&o)
        );
        let s = summary(&out);
        assert_eq!(
            s["adaptive"]["bounded"],
            Value::Bool(true),
            "{}",
            path.display()
        );
        assert_eq!(s["accepted"], Value::Bool(true), "{}", path.display());
        flown += 1;
    }
    assert!(flown >= 7, "only {flown} failure scenarios");
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn a_noncompensable_failure_is_refused_unless_allowed() {
    let out = out_dir("refuse");
    let o = simulate(
        "models/quad-x.json",
        "tests/data/scenarios_quad_rotor_loss.json",
        &out,
        &[],
    );
    assert_eq!(o.status.code(), Some(2));
    let err = common::stderr(&o);
    assert!(
        err.contains("failures: the failed rotors {1} (from t = 2 s) are not compensable")
            && err.contains("--allow-noncompensable"),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(!out.join("summary.json").exists());
    let o = simulate(
        "models/quad-x.json",
        "tests/data/scenarios_quad_rotor_loss.json",
        &out,
        &["--allow-noncompensable"],
    );
    assert_ne!(o.status.code(), Some(2), "{}", common::stderr(&o));
    assert!(out.join("summary.json").exists());
    // The hexa pattern of §8.4 is refused before any controller is looked up.
    let o = simulate(
        "models/hexa-nnppnp.json",
        "tests/data/scenarios_hexa_1_3.json",
        &out,
        &[],
    );
    let err = common::stderr(&o);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        err.contains("{1,3} (from t = 30 s) are not compensable") && err.contains("{1,4}"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn every_shipped_scenario_runs_or_names_its_missing_controller() {
    let out = out_dir("shipped");
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/scenarios");
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        let v: Value = serde_json::from_str(&text).unwrap();
        let (model, controller) = (
            v["model"].as_str().unwrap(),
            v["controller"].as_str().unwrap(),
        );
        let o = simulate(model, path.to_str().unwrap(), &out, &["--horizon", "1"]);
        let err = common::stderr(&o);
        if o.status.code() == Some(2) {
            let expected = format!("controller: controller crate {controller} is not linked");
            assert!(
                err.contains(&expected) && err.lines().count() == 1,
                "{}: {err}",
                path.display()
            );
        } else {
            assert!(
                out.join("summary.json").exists(),
                "{}: {err}",
                path.display()
            );
        }
    }
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn bad_input_is_one_line_and_exit_two() {
    let out = out_dir("bad");
    let cases: [(&[&str], &str); 6] = [
        (
            &["simulate", "models/quad-x.json"],
            "give a model file and a scenario file",
        ),
        (
            &[
                "simulate",
                "models/quad-x.json",
                "models/scenarios/quad-x-case1.json",
            ],
            "--out DIR is required",
        ),
        (
            &[
                "simulate",
                "models/quad-x.json",
                "models/scenarios/quad-x-case1.json",
                "--out",
                "x",
                "--horizon",
                "-3",
            ],
            "--horizon: must be positive",
        ),
        (
            &[
                "simulate",
                "models/quad-x.json",
                "tests/data/scenarios_bad.json",
                "--out",
                "x",
            ],
            "unknown field",
        ),
        (
            &[
                "simulate",
                "models/hexa-nnppnp.json",
                "models/scenarios/quad-x-case1.json",
                "--out",
                "x",
            ],
            "model: the scenario is written for models/quad-x.json",
        ),
        (
            &[
                "simulate",
                "models/quad-x.json",
                "models/nope.json",
                "--out",
                "x",
            ],
            "models/nope.json",
        ),
    ];
    for (args, expected) in cases {
        let o = common::rotorproof(args);
        let err = common::stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains(expected) && err.lines().count() == 1,
            "{args:?}: {err}"
        );
    }
    // A failure on a rotor the airframe does not have names its JSON path.
    let scenario = out_dir("bad-rotor").with_extension("json");
    let text = std::fs::read_to_string("tests/data/scenarios_quad_rotor_loss.json")
        .unwrap()
        .replace("\"rotor\": 1", "\"rotor\": 7");
    std::fs::write(&scenario, text).unwrap();
    let o = simulate("models/quad-x.json", scenario.to_str().unwrap(), &out, &[]);
    let err = common::stderr(&o);
    assert!(
        o.status.code() == Some(2) && err.contains("failures[0].rotor: rotor 7 does not exist"),
        "{err}"
    );
    let _ = std::fs::remove_file(&scenario);
}

/// Horizon and plant step are bounded, in the file and on the command line
/// (`--horizon` is validated like the file's): exit 2 at once, one line.
#[test]
fn unbounded_runs_are_refused_at_once() {
    let out = out_dir("unbounded");
    let base = std::fs::read_to_string("models/scenarios/quad-x-case1.json").unwrap();
    let edited = |from: &str, to: &str, name: &str| {
        let path = out_dir(name).with_extension("json");
        assert!(base.contains(from));
        std::fs::write(&path, base.replacen(from, to, 1)).unwrap();
        path
    };
    let long = edited("\"horizon\": 40", "\"horizon\": 1e300", "h1e300");
    let fine = edited(
        "\"plant_step\": 0.0005",
        "\"plant_step\": 1e-300",
        "p1e-300",
    );
    let case1 = "models/scenarios/quad-x-case1.json";
    let cases: [(&str, &[&str], &str); 6] = [
        (
            long.to_str().unwrap(),
            &[],
            "horizon: '1e+300' is not an exact number: exponent beyond ±30",
        ),
        (
            fine.to_str().unwrap(),
            &[],
            "plant_step: '1e-300' is not an exact number: exponent beyond ±30",
        ),
        (
            case1,
            &["--horizon", "1e300"],
            "--horizon: '1e300' is not an exact number",
        ),
        (
            case1,
            &["--horizon", "1001"],
            "--horizon: must lie in (0, 1000] seconds",
        ),
        (
            case1,
            &["--horizon", "0.0001"],
            "--horizon: 0.0001 s is shorter than one plant step (0.0005 s)",
        ),
        (
            case1,
            &["--horizon", "NaN"],
            "--horizon: 'NaN' is not an exact number",
        ),
    ];
    for (scenario, extra, wanted) in cases {
        let start = std::time::Instant::now();
        let o = simulate("models/quad-x.json", scenario, &out, extra);
        let err = common::stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {err}");
        assert!(
            err.lines().count() == 1 && err.contains(wanted),
            "{extra:?}: {err}"
        );
        assert!(
            start.elapsed().as_secs_f64() < 5.0,
            "{extra:?} took {:?}",
            start.elapsed()
        );
    }
    for p in [long, fine] {
        let _ = std::fs::remove_file(p);
    }
}

/// A run shorter than its acceptance window judges nothing, so it is not
/// accepted: 0.0007 s rounds to one plant step of 0.0005 s (exit 1, one line why).
#[test]
fn a_run_shorter_than_its_window_is_not_accepted() {
    let out = out_dir("short");
    let o = simulate(
        "models/quad-x.json",
        "models/scenarios/quad-x-case1.json",
        &out,
        &["--horizon", "0.0007"],
    );
    let err = common::stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains(
            "simulated 0.0005 s, less than the acceptance window of 0.0007 s: not accepted"
        ),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&out);
}

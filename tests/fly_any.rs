//! Issue #15 item 1: any generated crate flies without editing rotorproof.
//! `simulate --controller DIR` on a crate generated a moment ago for a model
//! that exists only in a temporary directory flies the engine's reference law
//! rebuilt from the crate's metadata; a linked crate flown compiled and as its
//! reference law gives the same run; bad `--controller` values are one line, exit 2.

use crate::common;

use serde_json::Value;
use std::path::{Path, PathBuf};

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorproof-fly-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(args: &[&str]) -> std::process::Output {
    common::rotorproof(args)
}

fn summary(out: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap()
}

/// The shipped hexarotor with 20 % more mass under another name: a model rotorproof
/// has no crate for.
fn heavier_hexa(dir: &Path) -> PathBuf {
    let text = std::fs::read_to_string("models/hexa-nnppnp.json").unwrap();
    assert!(text.contains("\"mass\": \"2\"") && text.contains("\"name\": \"hexa NNPPNP\""));
    let text = text
        .replace("\"mass\": \"2\"", "\"mass\": \"2.4\"")
        .replace("\"name\": \"hexa NNPPNP\"", "\"name\": \"my hexa\"");
    let path = dir.join("my-hexa.json");
    std::fs::write(&path, text).unwrap();
    path
}

/// 5 s: take-off, rotor 1 at 80 % from 2 s ({1} is compensable on NNPPNP); no
/// `model` field, so it fits any airframe.
const SHORT_FAILURE: &str = r#"{
  "name": "short rotor-1 loss of effectiveness",
  "controller": "hexa-nnppnp-distributed",
  "horizon": 5,
  "reference": [{ "from": 0, "z_E": { "ramp": { "value": 0, "slope": 0.5 } } }],
  "failures": [{ "rotor": 1, "time": 2, "type": "loss_of_effectiveness", "k": 0.8 }],
  "acceptance": { "window": 2, "final_error": [0.5, 0.5, 0.5, 0.2], "bound": 1000 }
}"#;

#[test]
fn a_crate_generated_for_a_new_model_flies_as_its_reference_law() {
    let dir = temp("new");
    let model = heavier_hexa(&dir);
    let krate = dir.join("my-hexa");
    let (m, k) = (model.to_str().unwrap(), krate.to_str().unwrap());
    let o = run(&[
        "generate",
        m,
        "--scheme",
        "distributed",
        "--pole",
        "8",
        "--out",
        k,
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let scenario = dir.join("short.json");
    std::fs::write(&scenario, SHORT_FAILURE).unwrap();
    let out = dir.join("sim");
    let o = run(&[
        "simulate",
        m,
        scenario.to_str().unwrap(),
        "--controller",
        k,
        "--out",
        out.to_str().unwrap(),
    ]);
    let err = common::stderr(&o);
    assert!(matches!(o.status.code(), Some(0 | 1)), "{err}");
    let s = summary(&out);
    let cargo = krate.join("Cargo.toml").display().to_string();
    assert_eq!(
        s["flown"].as_str().unwrap(),
        format!(
            "reference law rebuilt from {cargo} [package.metadata.rotorproof] (equal to the crate's step within 1e-9 by property test)"
        )
    );
    assert_eq!(s["controller"], "my-hexa");
    assert_eq!(s["accepted"], Value::Bool(o.status.code() == Some(0)));
    for r in ["adaptive", "baseline"] {
        assert_eq!(s[r]["bounded"], Value::Bool(true), "{r}");
        assert_eq!(s[r]["simulated"].as_f64(), Some(5.0), "{r}");
    }
    assert!(common::stdout(&o).contains("flown: reference law rebuilt from"));
    // At t = 0 the vehicle rests at the trim, so the six thrusts are TRIM_ROTOR of
    // the new design: they hold up 2.4 kg (the shipped crate's would hold 2 kg).
    let csv = std::fs::read_to_string(out.join("adaptive.csv")).unwrap();
    let mut lines = csv.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let first: Vec<f64> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    let thrust: f64 = (1..=6)
        .map(|j| first[head.iter().position(|h| *h == format!("u_{j}")).unwrap()])
        .sum();
    assert!((thrust - 2.4 * 9.8).abs() < 1e-4, "total thrust {thrust}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Every numeric leaf of two summaries, by JSON path.
fn numbers(v: &Value, path: String, out: &mut Vec<(String, f64)>) {
    match v {
        Value::Object(m) => m
            .iter()
            .for_each(|(k, x)| numbers(x, format!("{path}.{k}"), out)),
        Value::Number(n) => out.push((path, n.as_f64().unwrap())),
        _ => {}
    }
}

/// The reference law equals the crate's step within 1e-9 relative (property test,
/// crates/codegen/tests/reference_law.rs): it forms the same sums in another order,
/// so the runs differ by rounding only, and the closed loop amplifies that little
/// in a few seconds. Measured worst over 40 s of four shipped scenarios: 1.7e-10
/// relative, far inside 1e-6 (+ 1e-9 absolute, for errors that are themselves
/// rounding noise, ~1e-13).
#[test]
fn a_linked_crate_flies_the_same_compiled_and_as_its_reference_law() {
    let cases = [
        (
            "models/quad-x.json",
            "models/scenarios/quad-x-mass-mismatch.json",
            "quad-x-mrac",
            "8",
        ),
        (
            "models/flight/hexa-nnppnp-tw25.json",
            "models/scenarios/hexa-ch8-loc.json",
            "hexa-nnppnp-failure",
            "12",
        ),
    ];
    let dir = temp("same");
    for (model, scenario, krate, horizon) in cases {
        let fly = |name: &str, extra: &[&str]| {
            let out = dir.join(name);
            let mut args = vec!["simulate", model, scenario, "--horizon", horizon];
            args.extend_from_slice(&["--out", out.to_str().unwrap()]);
            args.extend_from_slice(extra);
            let o = run(&args);
            assert!(
                matches!(o.status.code(), Some(0 | 1)),
                "{}",
                common::stderr(&o)
            );
            summary(&out)
        };
        let dir_spec = format!("generated/{krate}");
        let compiled = fly("compiled", &[]);
        let by_dir = fly("dir", &["--controller", &dir_spec]);
        let rebuilt = fly("rebuilt", &["--controller", krate, "--reference-law"]);
        let linked = format!("linked crate {krate} (compiled into this binary)");
        assert_eq!(compiled["flown"], linked.as_str());
        assert_eq!(
            by_dir, compiled,
            "{krate}: the directory of a linked crate flies it"
        );
        assert!(
            rebuilt["flown"].as_str().unwrap().starts_with(&format!(
                "reference law rebuilt from generated/{krate}/Cargo.toml"
            )),
            "{}",
            rebuilt["flown"]
        );
        let (mut a, mut b) = (Vec::new(), Vec::new());
        numbers(&compiled, String::new(), &mut a);
        numbers(&rebuilt, String::new(), &mut b);
        assert_eq!(
            a.iter().map(|x| &x.0).collect::<Vec<_>>(),
            b.iter().map(|x| &x.0).collect::<Vec<_>>()
        );
        assert!(a.len() > 30, "{} numbers", a.len());
        for ((path, x), (_, y)) in a.iter().zip(&b) {
            assert!(
                (x - y).abs() <= 1e-6 * x.abs().max(y.abs()) + 1e-9,
                "{krate} {path}: {x} compiled, {y} reference law"
            );
        }
        // Not vacuous: adaptation changes the run far beyond that tolerance, so a
        // reference law with the wrong gains (or none) would be caught above.
        let rms = |run: &str| -> Vec<f64> {
            let e = &compiled[run]["rms_error"];
            ["z_E", "y_E", "x_E", "psi"]
                .map(|o| e[o].as_f64().unwrap())
                .to_vec()
        };
        let moved = rms("adaptive")
            .iter()
            .zip(rms("baseline"))
            .map(|(a, b)| (a - b).abs() / b.abs().max(1e-12))
            .fold(0.0, f64::max);
        assert!(
            moved > 1e-3,
            "{krate}: adaptive and baseline differ by {moved}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_bad_controller_is_one_line_naming_it() {
    let dir = temp("bad");
    let plain = dir.join("plain");
    std::fs::create_dir_all(&plain).unwrap();
    std::fs::write(plain.join("Cargo.toml"), "[package]\nname = \"plain\"\n").unwrap();
    let plain = plain.to_str().unwrap();
    // A generated crate's manifest with a key given twice.
    let dup = dir.join("dup");
    std::fs::create_dir_all(&dup).unwrap();
    let manifest = std::fs::read_to_string("generated/quad-x-mrac/Cargo.toml").unwrap();
    std::fs::write(dup.join("Cargo.toml"), manifest + "scheme = \"mrac\"\n").unwrap();
    let dup = dup.to_str().unwrap();
    let quad = ("models/quad-x.json", "models/scenarios/quad-x-case1.json");
    let hexa = (
        "models/flight/hexa-nnppnp-tw25.json",
        "models/scenarios/hexa-ch9-case1.json",
    );
    let cases = [
        (
            quad,
            "target/no-such-dir/",
            "no directory 'target/no-such-dir/'",
        ),
        (quad, "tests", "'tests' is not a generated controller crate"),
        (quad, plain, "is not a generated controller crate"),
        (quad, dup, "Cargo.toml': duplicate key"),
        (quad, "README.md", "'README.md' is not a directory"),
        (
            quad,
            "no-such-crate",
            "controller crate no-such-crate is not linked into this build",
        ),
        (
            hexa,
            "quad-x-mrac",
            "the crate was generated from a different model: 'generated/quad-x-mrac/Cargo.toml' records 'models/quad-x.json'",
        ),
        (
            hexa,
            "generated/quad-x-mrac",
            "MODEL 'models/flight/hexa-nnppnp-tw25.json' has fnv1a64",
        ),
    ];
    let out = dir.join("sim");
    for ((model, scenario), spec, wanted) in cases {
        let o = run(&[
            "simulate",
            model,
            scenario,
            "--controller",
            spec,
            "--out",
            out.to_str().unwrap(),
        ]);
        let err = common::stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{spec}: {err}");
        assert!(
            err.lines().count() == 1 && err.contains("--controller: ") && err.contains(wanted),
            "{spec}: {err}"
        );
        assert!(!out.join("summary.json").exists(), "{spec}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

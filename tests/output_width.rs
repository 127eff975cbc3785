//! What a person reads fits 100 columns: every line rotorproof prints on stdout and
//! stderr, for every subcommand on shipped models, counted in characters (not bytes).
//! Also the readable-number points of the output: a positive ACAI never reads 0.0000,
//! long exact values are decimals unless `--exact`, the quad geometries are named.

use crate::common;

use std::path::PathBuf;

const WIDTH: usize = 100;

/// The lines of stdout and stderr wider than [`WIDTH`] characters, with their widths.
fn too_wide(args: &[&str]) -> Vec<String> {
    let out = common::rotorproof(args);
    assert!(
        out.status.code().is_some_and(|c| c <= 1),
        "{args:?} exited {:?}: {}",
        out.status.code(),
        common::stderr(&out)
    );
    let (stdout, stderr) = (common::stdout(&out), common::stderr(&out));
    assert!(!stdout.is_empty(), "{args:?} printed nothing");
    stdout
        .lines()
        .chain(stderr.lines())
        .filter(|l| l.chars().count() > WIDTH)
        .map(|l| format!("{args:?}: {} columns: {l}", l.chars().count()))
        .collect()
}

fn assert_fits(cases: &[Vec<String>]) {
    let wide: Vec<String> = cases
        .iter()
        .flat_map(|c| too_wide(&c.iter().map(String::as_str).collect::<Vec<_>>()))
        .collect();
    assert!(
        wide.is_empty(),
        "{} line(s) wider than {WIDTH}:\n{}",
        wide.len(),
        wide.join("\n")
    );
}

fn shipped_models() -> Vec<String> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/models");
    let mut models: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| {
            let name = e.ok()?.file_name().into_string().ok()?;
            name.ends_with(".json").then(|| format!("models/{name}"))
        })
        .collect();
    models.sort();
    assert!(models.len() >= 6, "{models:?}");
    models
}

fn args(words: &[&str]) -> Vec<String> {
    words.iter().map(|w| w.to_string()).collect()
}

#[test]
fn verify_fits_100_columns_on_every_shipped_model() {
    let mut cases = Vec::new();
    for m in shipped_models() {
        cases.push(args(&["verify", &m, "--allocations"]));
        cases.push(args(&["verify", &m, "--exact"]));
    }
    assert_fits(&cases);
}

#[test]
fn verify_fits_100_columns_on_the_built_in_frames() {
    let dot = std::env::temp_dir().join(format!("rotorproof-width-{}.dot", std::process::id()));
    let dot = dot.to_str().unwrap();
    assert_fits(&[
        args(&["verify", "quad", "X", "--allocations"]),
        args(&["verify", "quad", "+"]),
        args(&[
            "verify", "hexa", "NNPPNP", "--f-max", "4.90001", "--dot", dot,
        ]),
        args(&["verify", "octo", "NNPPNNPP", "--allocations"]),
        args(&["verify", "dodeca", "NPNPNPNPNPNP"]),
    ]);
    let _ = std::fs::remove_file(dot);
}

#[test]
fn audit_fits_100_columns() {
    assert_fits(&[args(&["audit"])]);
}

#[test]
fn check_fits_100_columns_on_the_shipped_models() {
    // No certificates beside them: every model's certificate check fails with its finding.
    assert_fits(&[args(&["check", "models"])]);
}

#[test]
fn prove_fits_100_columns_on_the_default_families() {
    assert_fits(&[args(&["prove", "models/quad-x.json"])]);
}

#[test]
fn prove_fits_100_columns_with_failures_and_the_box() {
    assert_fits(&[args(&[
        "prove",
        "models/quad-x.json",
        "--failures",
        "--attitude-box",
    ])]);
}

#[test]
fn check_cert_fits_100_columns_on_the_shipped_certificates() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/certs");
    let mut cases = Vec::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let name = e.unwrap().file_name().into_string().unwrap();
        cases.push(args(&[
            "check-cert",
            &format!("tests/data/certs/{name}"),
            "--model",
            &format!("models/{name}"),
        ]));
    }
    assert!(!cases.is_empty());
    assert_fits(&cases);
}

fn temp(tag: &str) -> PathBuf {
    std::env::temp_dir()
        .join(format!("rotorproof-width-{tag}-{}", std::process::id()))
        .join("width_crate")
}

/// The flight-stack imports' notes on stderr (the model goes to a file: its JSON is data):
/// a PX4 airframe file and ArduPilot frame classes (the OCTA/X note is the longest).
#[test]
fn import_notes_fit_100_columns() {
    let dir = temp("import");
    std::fs::create_dir_all(&dir).expect("temp dir");
    let out = dir.join("model.json");
    let out = out.to_str().expect("utf-8 path");
    let mut cases = vec![vec!["import", "px4", "models/real/px4/12001_octo_cox"]];
    for frame in [
        "QUAD/X",
        "HEXA/X",
        "OCTA/X",
        "OCTAQUAD/X",
        "Y6/Y6B",
        "DODECAHEXA/X",
    ] {
        cases.push(vec!["import", "ardupilot", frame, "--arm-length", "0.3"]);
    }
    let mut wide = Vec::new();
    for mut case in cases {
        case.extend(["--out", out, "--force"]);
        let o = common::rotorproof(&case);
        assert_eq!(o.status.code(), Some(0), "{case:?}: {}", common::stderr(&o));
        let err = common::stderr(&o);
        assert!(err.contains("note: "), "{case:?} printed no notes");
        wide.extend(
            err.lines()
                .filter(|l| l.chars().count() > WIDTH)
                .map(|l| format!("{case:?}: {l}")),
        );
    }
    assert!(wide.is_empty(), "{}", wide.join("\n"));
}

#[test]
fn generate_fits_100_columns() {
    let out = temp("generate");
    assert_fits(&[args(&[
        "generate",
        "models/quad-x.json",
        "--scheme",
        "mrac",
        "--out",
        out.to_str().unwrap(),
    ])]);
    let _ = std::fs::remove_dir_all(out.parent().unwrap());
}

#[test]
fn simulate_fits_100_columns() {
    let out = temp("simulate");
    assert_fits(&[args(&[
        "simulate",
        "models/quad-x.json",
        "models/scenarios/quad-x-case1.json",
        "--out",
        out.to_str().unwrap(),
        "--horizon",
        "1",
    ])]);
    let _ = std::fs::remove_dir_all(out.parent().unwrap());
}

/// At f_max = 4.90001 N the hexa's single-failure patterns are barely compensable: their
/// ACAI is positive (about 1e-7) and must not read 0.0000.
#[test]
fn a_positive_acai_never_reads_zero() {
    let out = common::rotorproof(&["verify", "hexa", "NNPPNP", "--f-max", "4.90001"]);
    let text = common::stdout(&out);
    let json = common::verify_json(&["hexa", "NNPPNP", "--f-max", "4.90001"]);
    let mut positives = 0;
    for p in json["failures"]["patterns"].as_array().unwrap() {
        let (acai, failed) = (p["acai"].as_f64().unwrap(), &p["failed"]);
        if p["compensable"] != true || acai <= 0.0 {
            continue;
        }
        positives += 1;
        let name = format!(
            "{{{}}}",
            failed
                .as_array()
                .unwrap()
                .iter()
                .map(|r| r.to_string())
                .collect::<Vec<_>>()
                .join(",")
        );
        let row = text
            .lines()
            .find(|l| l.split_whitespace().next() == Some(name.as_str()))
            .unwrap_or_else(|| panic!("no row for {name}:\n{text}"));
        let shown: f64 = row.split_whitespace().nth(2).unwrap().parse().unwrap();
        assert!(shown > 0.0, "{row}");
        assert!((shown - acai).abs() <= acai * 1e-3, "{row} vs {acai}");
    }
    assert!(positives >= 2, "{text}");
    assert!(text.contains("9.996e-8"), "{text}");
}

/// K_p at the fixed attitude has entries like 9726233482802480/9844088150457: decimals by
/// default, exact with `--exact`; JSON keeps the exact strings either way.
#[test]
fn long_exact_values_are_decimals_unless_exact() {
    let plain = common::stdout(&common::rotorproof(&["verify", "models/quad-x.json"]));
    let exact = common::stdout(&common::rotorproof(&[
        "verify",
        "models/quad-x.json",
        "--exact",
    ]));
    let long = "9726233482802480/9844088150457";
    assert!(!plain.contains(long), "{plain}");
    assert!(plain.contains("988.028"), "{plain}");
    assert!(exact.contains(long), "{exact}");
    assert!(exact.contains("F_z = 16748053/838332"), "{exact}");
    assert!(plain.contains("F_z = 19.9778"), "{plain}");
    let json = common::verify_json(&["models/quad-x.json"]);
    let kp = json["conditions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["kind"] == "fixed_attitude")
        .unwrap()["kp"]["exact"]
        .to_string();
    assert!(kp.contains(long), "{kp}");
}

#[test]
fn quad_x_and_quad_plus_name_their_geometry() {
    let x = common::stdout(&common::rotorproof(&["verify", "quad", "X"]));
    let plus = common::stdout(&common::rotorproof(&["verify", "quad", "+"]));
    assert!(
        x.contains("written 'X'") && x.contains("arms at 45°, 135°, 225°, 315°"),
        "{x}"
    );
    assert!(
        plus.contains("written '+'") && plus.contains("arms at 0°, 90°, 180°, 270°"),
        "{plus}"
    );
}

/// `--dot FILE` says what it wrote, on stderr (stdout stays the report, or pure JSON);
/// `--quiet` silences it.
#[test]
fn dot_says_what_it_wrote_unless_quiet() {
    let dot = std::env::temp_dir().join(format!("rotorproof-said-{}.dot", std::process::id()));
    let p = dot.to_str().unwrap();
    let out = common::rotorproof(&["verify", "hexa", "NNPPNP", "--json", "--dot", p]);
    let err = common::stderr(&out);
    assert_eq!(
        err.trim_end(),
        format!("wrote {p} (Graphviz DOT, the failure lattice: 22 nodes)")
    );
    let _: serde_json::Value = serde_json::from_slice(&out.stdout).expect("stdout is JSON");
    let quiet = common::rotorproof(&["--quiet", "verify", "hexa", "NNPPNP", "--dot", p]);
    assert_eq!(quiet.status.code(), Some(0));
    assert_eq!(common::stderr(&quiet), "");
    assert!(common::stdout(&quiet).contains("compensable patterns"));
    assert!(dot.exists());
    let _ = std::fs::remove_file(&dot);
}

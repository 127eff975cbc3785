//! `prove` and `check-cert`: exit codes, the Done-when outputs, and every
//! committed certificate under tests/data/certs/ re-checked (and re-proved
//! from its model, so a model edit that changes a minor fails here).

use std::path::PathBuf;
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rotorproof"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn certs() -> Vec<PathBuf> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/certs");
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("tests/data/certs exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    v.sort();
    v
}

#[test]
fn hover_and_cruise_are_proved_and_the_certificate_checks() {
    let out = std::env::temp_dir().join(format!("rotorproof-cert-{}.json", std::process::id()));
    let o = run(&["prove", "models/quad-x.json", "--out", out.to_str().expect("utf-8 path")]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    let s = stdout(&o);
    assert!(s.contains("hover: psi ∈ (-90°, 90°); t_psi ∈ (-1, 1)\n  pattern +--- PROVED"), "{s}");
    let c = run(&["check-cert", out.to_str().expect("utf-8 path")]);
    assert_eq!(c.status.code(), Some(0), "{}", stdout(&c));
    let _ = std::fs::remove_file(&out);
}

#[test]
fn cruise_over_170_degrees_fails_with_sign_changes_at_90() {
    let o = run(&["prove", "models/quad-x.json", "--theta-deg", "-170,170"]);
    assert_eq!(o.status.code(), Some(1));
    let s = stdout(&o);
    assert!(s.contains("witness: sign - at t_theta"), "{s}");
    assert_eq!(s.matches("sign change at t = -1 (-90.0000°)").count(), 2, "{s}");
    assert_eq!(s.matches("sign change at t = 1 (90.0000°)").count(), 2, "{s}");
    assert_eq!(s.matches("sign change at").count(), 4, "{s}");
}

#[test]
fn committed_certificates_recheck_and_match_a_fresh_proof() {
    let certs = certs();
    assert!(!certs.is_empty());
    for cert in certs {
        let c = run(&["check-cert", cert.to_str().expect("utf-8 path")]);
        assert_eq!(c.status.code(), Some(0), "{}: {}", cert.display(), stdout(&c));
        let stem = cert.file_stem().and_then(|s| s.to_str()).expect("name");
        let fresh = std::env::temp_dir().join(format!("rotorproof-{stem}-{}.json", std::process::id()));
        let model = format!("models/{stem}.json");
        let o = run(&["prove", &model, "--attitude-box", "--out", fresh.to_str().expect("utf-8 path")]);
        assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
        let read = |p: &PathBuf| -> serde_json::Value {
            serde_json::from_str(&std::fs::read_to_string(p).expect("readable")).expect("JSON")
        };
        assert_eq!(read(&cert), read(&fresh), "{} is stale: regenerate it with `rotorproof prove {model} --attitude-box --out …`", cert.display());
        let _ = std::fs::remove_file(&fresh);
    }
}

#[test]
fn bad_input_exits_2_with_one_line() {
    for args in [
        vec!["prove"],
        vec!["prove", "no-such-model.json"],
        vec!["prove", "models/quad-x.json", "--theta-deg", "10"],
        vec!["prove", "models/quad-x.json", "--theta-deg", "-190,10"],
        vec!["check-cert", "no-such-cert.json"],
        vec!["check-cert"],
    ] {
        let o = run(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert_eq!(String::from_utf8_lossy(&o.stderr).lines().count(), 1, "{args:?}");
    }
}

#[test]
fn tampered_certificate_file_exits_1() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/certs/quad-x.json")).expect("cert");
    let tampered = text.replacen("\"pattern\": \"+---\"", "\"pattern\": \"++--\"", 1);
    assert_ne!(text, tampered);
    let path = std::env::temp_dir().join(format!("rotorproof-tampered-{}.json", std::process::id()));
    std::fs::write(&path, tampered).expect("writable");
    let o = run(&["check-cert", path.to_str().expect("utf-8 path")]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stdout(&o).contains("INVALID"));
    let _ = std::fs::remove_file(&path);
}

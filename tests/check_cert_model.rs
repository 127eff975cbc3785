//! `check-cert --model`: the committed certificates bind to their models,
//! and a consistently forged minor (the checker alone accepts it, since the
//! minors are taken as given) is caught by the rebuild from the model.

use rotorproof_engine::{CertVerdict, CheckCertRequest, NoProgress, Outcome, check_cert};
use serde_json::{Value, json};
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rotorproof"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn cert(stem: &str) -> Value {
    let path = format!(
        "{}/tests/data/certs/{stem}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    serde_json::from_str(&std::fs::read_to_string(path).expect("cert")).expect("JSON")
}

fn write_temp(name: &str, v: &Value) -> std::path::PathBuf {
    let path = std::env::temp_dir().join(format!("rotorproof-{name}-{}.json", std::process::id()));
    std::fs::write(&path, v.to_string()).expect("writable");
    path
}

#[test]
fn committed_certificates_bind_to_their_models() {
    for stem in ["quad-x", "hexa-nnppnp"] {
        let path = format!("tests/data/certs/{stem}.json");
        let plain = stdout(&run(&["check-cert", &path]));
        assert!(plain.contains("not verified: minors"), "{plain}");
        let o = run(&[
            "check-cert",
            &path,
            "--model",
            &format!("models/{stem}.json"),
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
        let n = cert(stem)["families"].as_array().map_or(0, Vec::len);
        assert!(
            stdout(&o).contains(&format!(
                "minors of {n} of {n} families rebuilt from the model and equal"
            )),
            "{}",
            stdout(&o)
        );
    }
}

#[test]
fn a_consistently_forged_minor_is_caught_only_with_the_model() {
    // Δ3 of hover is a constant: change it and its proof together.
    let mut c = cert("quad-x");
    let f = &mut c["families"][0];
    assert_eq!(f["proofs"][2]["method"], "constant");
    let forged = "-7";
    f["minors"][2] = json!(forged);
    f["proofs"][2]["value"] = json!(forged);
    let path = write_temp("forged-minor", &c);
    let p = path.to_str().expect("utf-8");
    assert_eq!(
        run(&["check-cert", p]).status.code(),
        Some(0),
        "the checker alone takes minors as given"
    );
    let o = run(&["check-cert", p, "--model", "models/quad-x.json"]);
    assert_eq!(o.status.code(), Some(1));
    // INVALID is a diagnostic: on stderr, one line.
    assert!(
        stderr(&o).contains("families[0] (hover): Δ3 differs from the model's")
            && stderr(&o).lines().count() == 1
            && stdout(&o).is_empty(),
        "{}",
        stderr(&o)
    );
    let _ = std::fs::remove_file(&path);
}

/// The engine's verdict for `check-cert CERT --model MODEL`.
fn bind(cert: &std::path::Path, model: &str) -> CertVerdict {
    let req = CheckCertRequest {
        certificate: cert.to_path_buf(),
        model: Some(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(model)),
    };
    let r = check_cert(&req, &NoProgress).expect("readable");
    assert_eq!(
        r.outcome == Outcome::Ok,
        matches!(r.verdict, CertVerdict::Valid { .. })
    );
    r.verdict
}

#[test]
fn a_certificate_of_another_model_or_geometry_is_rejected() {
    // The binding is mathematics, not CLI contract: asked of the engine directly.
    let quad =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/certs/quad-x.json");
    match bind(&quad, "models/hexa-nnppnp.json") {
        CertVerdict::InvalidForModel { model, reason } => {
            assert_eq!(model, "hexa NNPPNP");
            assert!(reason.contains("is not the model's name"), "{reason}");
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        bind(&quad, "models/quad-x.json"),
        CertVerdict::Valid { bound: Some(_), .. }
    ));
    let mut c = cert("hexa-nnppnp");
    c["failure_geometry"]["weight"] = json!("1");
    let path = write_temp("forged-geometry", &c);
    let alone = check_cert(
        &CheckCertRequest {
            certificate: path.clone(),
            model: None,
        },
        &NoProgress,
    )
    .expect("readable");
    assert!(
        matches!(alone.verdict, CertVerdict::Valid { bound: None, .. }),
        "still compensable for the lighter frame"
    );
    match bind(&path, "models/hexa-nnppnp.json") {
        CertVerdict::InvalidForModel { reason, .. } => {
            assert!(reason.contains("failure_geometry.weight"), "{reason}")
        }
        other => panic!("{other:?}"),
    }
    let _ = std::fs::remove_file(&path);
}

#[test]
fn bad_model_argument_is_one_line_exit_2() {
    for args in [
        vec!["check-cert", "tests/data/certs/quad-x.json", "--model"],
        vec![
            "check-cert",
            "tests/data/certs/quad-x.json",
            "--model",
            "no-such-model.json",
        ],
        vec!["check-cert", "--model", "models/quad-x.json"],
    ] {
        let o = run(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert_eq!(
            String::from_utf8_lossy(&o.stderr).lines().count(),
            1,
            "{args:?}"
        );
    }
}

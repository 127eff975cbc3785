//! `check` on a temporary repository of shipped models and their committed certificates
//! (tests/data/certs/X.json is the certificate of models/X.json): it passes with a JUnit
//! file read back by quick-junit; a minor that changes sign fails with the model, the
//! family, the minor and the line of `kp_minor_signs` (JUnit and GitHub annotations);
//! `--update` writes missing and stale certificates and never one of a model that does
//! not prove; hostile input is one line with its documented exit code.

use crate::common;

use quick_junit::{Report, TestCaseStatus};
use std::path::{Path, PathBuf};
use std::process::Output;

/// quad-x and hexa-nnppnp: their proofs take milliseconds (the octo ones are ~1 MB).
const MODELS: [&str; 2] = ["hexa-nnppnp", "quad-x"];

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A fresh directory holding `X.json` and `X.cert.json` for each model.
fn repository(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rotorproof-check-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for m in MODELS {
        std::fs::copy(
            root().join(format!("models/{m}.json")),
            dir.join(format!("{m}.json")),
        )
        .unwrap();
        std::fs::copy(
            root().join(format!("tests/data/certs/{m}.json")),
            dir.join(format!("{m}.cert.json")),
        )
        .unwrap();
    }
    dir
}

fn run(args: &[&str]) -> Output {
    common::rotorproof(args)
}

fn s(p: &Path) -> &str {
    p.to_str().expect("a UTF-8 path")
}

fn junit(path: &Path) -> Report {
    Report::deserialize_from_str(&std::fs::read_to_string(path).expect("the JUnit file"))
        .expect("JUnit XML")
}

/// The failure message of a model's check in a JUnit report.
fn failure<'a>(r: &'a Report, model: &str, check: &str) -> Option<&'a str> {
    let suite = r
        .test_suites
        .iter()
        .find(|t| t.name.as_str().ends_with(model))?;
    let case = suite.test_cases.iter().find(|c| c.name.as_str() == check)?;
    match &case.status {
        TestCaseStatus::NonSuccess { message, .. } => message.as_ref().map(|m| m.as_str()),
        _ => None,
    }
}

/// `check ARGS --json`: the exit code and every check's message (the text wraps at 100
/// columns; the document does not).
fn messages(args: &[&str]) -> (Option<i32>, Vec<String>) {
    let mut all = vec!["check"];
    all.extend_from_slice(args);
    all.push("--json");
    let o = run(&all);
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout)
        .unwrap_or_else(|_| panic!("{args:?}: {}", common::stderr(&o)));
    let found = doc["models"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|m| m["checks"].as_array().unwrap())
        .filter_map(|c| c["message"].as_str().map(str::to_string))
        .collect();
    (o.status.code(), found)
}

fn has(found: &[String], part: &str) -> bool {
    found.iter().any(|m| m.contains(part))
}

/// 1-based line of the first line containing `needle`, found by the test itself.
fn line_of(text: &str, needle: &str) -> usize {
    1 + text
        .lines()
        .position(|l| l.contains(needle))
        .expect("the key")
}

#[test]
fn committed_certificates_pass_with_a_junit_file() {
    let dir = repository("pass");
    let xml = dir.join("junit.xml");
    let o = run(&["check", s(&dir), "--junit", s(&xml)]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}{}",
        common::stdout(&o),
        common::stderr(&o)
    );
    let r = junit(&xml);
    assert_eq!((r.tests, r.failures, r.errors), (6, 0, 0));
    assert_eq!(r.test_suites.len(), 2);
    for (suite, m) in r.test_suites.iter().zip(MODELS) {
        assert!(
            suite.name.as_str().ends_with(&format!("{m}.json")),
            "{}",
            suite.name.as_str()
        );
        let names: Vec<&str> = suite.test_cases.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(names, ["verify", "prove", "certificate"]);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_manifest_names_models_certificates_and_options() {
    let dir = repository("manifest");
    std::fs::create_dir_all(dir.join("airframes")).unwrap();
    std::fs::create_dir_all(dir.join("certs")).unwrap();
    for m in MODELS {
        std::fs::rename(
            dir.join(format!("{m}.json")),
            dir.join(format!("airframes/{m}.json")),
        )
        .unwrap();
        std::fs::rename(
            dir.join(format!("{m}.cert.json")),
            dir.join(format!("certs/{m}.json")),
        )
        .unwrap();
    }
    // The options the committed certificates were made with (tests/prove_cli.rs).
    let manifest = "[[model]]\npath = \"airframes/hexa-nnppnp.json\"\n\
                    certificate = \"certs/hexa-nnppnp.json\"\nfailures = true\n\n\
                    [[model]]\npath = \"airframes/quad-x.json\"\ncertificate = \"certs/quad-x.json\"\n\
                    attitude_box = true\ncruise_y = true\nclimb = \"-30,10\"\ncompensated = true\n";
    std::fs::write(dir.join("rotorproof.toml"), manifest).unwrap();
    let o = run(&["check", s(&dir)]);
    assert_eq!(o.status.code(), Some(0), "{}", common::stdout(&o));
    // Options other than a certificate's make another certificate: it is stale.
    let fewer = manifest.replace("failures = true\n", "");
    std::fs::write(dir.join("rotorproof.toml"), fewer).unwrap();
    let (code, found) = messages(&[s(&dir)]);
    assert_eq!(code, Some(1), "{found:?}");
    assert!(
        has(
            &found,
            "hexa-nnppnp.json is stale: family hover [no failure] is not in"
        ),
        "{found:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_minor_that_changes_sign_names_model_family_minor_and_line() {
    let dir = repository("sign");
    // ψ beyond ±90°: Δ2 of hover, 980(t² − 1)/(t² + 1), turns positive.
    let hexa = dir.join("hexa-nnppnp.json");
    let text = std::fs::read_to_string(&hexa).unwrap();
    let edited = text.replacen(
        "{\n",
        "{\n  \"proof\": {\"hover_psi_deg\": [-120, 120]},\n",
        1,
    );
    std::fs::write(&hexa, &edited).unwrap();
    // The stated pattern flipped at minor 4: the proof finds - there.
    let quad = dir.join("quad-x.json");
    let text = std::fs::read_to_string(&quad).unwrap();
    std::fs::write(
        &quad,
        text.replace(
            "\"kp_minor_signs\": \"+---\"",
            "\"kp_minor_signs\": \"+--+\"",
        ),
    )
    .unwrap();
    let xml = dir.join("junit.xml");
    let o = run(&["check", s(&dir), "--junit", s(&xml), "--github"]);
    let out = common::stdout(&o);
    assert_eq!(o.status.code(), Some(1), "{out}");
    let r = junit(&xml);
    let hexa_prove = failure(&r, "hexa-nnppnp.json", "prove").expect("prove fails");
    assert!(
        hexa_prove.starts_with("hexa-nnppnp: family hover: minor 2 is + at t_psi = "),
        "{hexa_prove}"
    );
    assert!(hexa_prove.ends_with("where - is expected"), "{hexa_prove}");
    assert_eq!(
        failure(&r, "quad-x.json", "prove"),
        Some("quad-x: family hover: minor 4 is - where + is expected")
    );
    let line = line_of(&edited, "\"kp_minor_signs\"");
    let wanted = format!("::error file={},line={line},title=", s(&hexa));
    let annotation = out
        .lines()
        .find(|l| l.starts_with(&wanted) && l.contains("prove::"))
        .unwrap_or_else(|| panic!("{wanted}… in\n{out}"));
    assert!(annotation.contains("minor 2 is + at"), "{annotation}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn update_writes_missing_and_stale_certificates_only_for_models_that_prove() {
    let dir = repository("update");
    std::fs::remove_file(dir.join("quad-x.cert.json")).unwrap();
    // Another mass: the minors change (the signs do not), so the certificate is stale.
    let hexa = dir.join("hexa-nnppnp.json");
    let text = std::fs::read_to_string(&hexa).unwrap();
    assert!(text.contains("\"mass\": \"2\""));
    std::fs::write(&hexa, text.replace("\"mass\": \"2\"", "\"mass\": \"5/2\"")).unwrap();
    let (code, found) = messages(&[s(&dir)]);
    assert_eq!(code, Some(1), "{found:?}");
    assert!(has(&found, "quad-x.cert.json is missing"), "{found:?}");
    assert!(
        has(
            &found,
            "hexa-nnppnp.cert.json is stale: family hover: minor"
        ),
        "{found:?}"
    );
    let (code, found) = messages(&[s(&dir), "--update"]);
    assert_eq!(code, Some(0), "{found:?}");
    let wrote: Vec<&String> = found.iter().filter(|l| l.starts_with("wrote ")).collect();
    assert_eq!(wrote.len(), 2, "{found:?}");
    assert!(has(&found, "quad-x.cert.json: it was missing"), "{found:?}");
    assert!(
        has(
            &found,
            "hexa-nnppnp.cert.json: it was stale: family hover: minor"
        ),
        "{found:?}"
    );
    let o = run(&["check", s(&dir)]);
    assert_eq!(o.status.code(), Some(0), "{}", common::stdout(&o));
    // The rewritten hexa certificate keeps its failure families; it checks on its own.
    let c = run(&[
        "check-cert",
        s(&dir.join("hexa-nnppnp.cert.json")),
        "--model",
        s(&hexa),
    ]);
    assert_eq!(c.status.code(), Some(0));
    assert!(common::stdout(&c).contains("hover [failed 1] +---"));
    // A model that does not prove gets no certificate.
    let quad = dir.join("quad-x.json");
    let text = std::fs::read_to_string(&quad).unwrap();
    std::fs::write(
        &quad,
        text.replacen(
            "{\n",
            "{\n  \"proof\": {\"hover_psi_deg\": [-120, 120]},\n",
            1,
        ),
    )
    .unwrap();
    std::fs::remove_file(dir.join("quad-x.cert.json")).unwrap();
    let (code, found) = messages(&[s(&dir), "--update"]);
    assert_eq!(code, Some(1), "{found:?}");
    assert!(!dir.join("quad-x.cert.json").exists());
    assert!(
        has(&found, "not written: the model does not prove every family"),
        "{found:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Exit 2 and one line on stderr containing `says`.
fn bad_input(args: &[&str], says: &str) {
    let o = run(args);
    let err = common::stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    assert!(err.contains(says), "{args:?}: {err}");
}

#[test]
fn hostile_input_is_one_line_with_its_exit_code() {
    let dir = repository("hostile");
    // A missing certificate is a failed check (exit 1) saying how to write it.
    std::fs::remove_file(dir.join("quad-x.cert.json")).unwrap();
    let (code, found) = messages(&[s(&dir.join("quad-x.json"))]);
    assert_eq!(code, Some(1));
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(
        found[0].ends_with("quad-x.cert.json is missing"),
        "{found:?}"
    );
    // The text, the JUnit message and the annotation say how to write it.
    let xml = dir.join("junit.xml");
    let o = run(&[
        "check",
        s(&dir.join("quad-x.json")),
        "--junit",
        s(&xml),
        "--github",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let hint = "quad-x.cert.json is missing; `rotorproof check --update` writes it";
    assert_eq!(
        failure(&junit(&xml), "quad-x.json", "certificate").map(|m| m.ends_with(hint)),
        Some(true)
    );
    assert!(
        common::stdout(&o)
            .lines()
            .any(|l| l.starts_with("::error") && l.ends_with(hint))
    );
    // A stale one too (another mass changes the minors).
    std::fs::copy(
        root().join("tests/data/certs/quad-x.json"),
        dir.join("quad-x.cert.json"),
    )
    .unwrap();
    let quad = dir.join("quad-x.json");
    let text = std::fs::read_to_string(&quad).unwrap();
    std::fs::write(&quad, text.replace("\"mass\": \"2\"", "\"mass\": \"3\"")).unwrap();
    let (code, found) = messages(&[s(&quad)]);
    assert_eq!(code, Some(1));
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(
        found[0].contains("quad-x.cert.json is stale: family hover: minor 1 differs"),
        "{found:?}"
    );
    std::fs::remove_file(dir.join("quad-x.cert.json")).unwrap();
    // A certificate that is not one is bad input.
    let garbage = dir.join("quad-x.cert.json");
    std::fs::write(&garbage, "{\"families\": [oops").unwrap();
    bad_input(&["check", s(&dir)], s(&garbage));
    std::fs::remove_file(&garbage).unwrap();
    let manifest = dir.join("rotorproof.toml");
    for (text, line, says) in [
        (
            "[[model]]\npath = \"quad-x.json\"\n[[model\n",
            3,
            "rotorproof.toml: line 3: ",
        ),
        (
            "[[model]]\npath = \"quad-x.json\"\nfailure = true\n",
            3,
            "unknown field `failure`",
        ),
        (
            "[[model]]\npath = \"quad-x.json\"\npath = \"hexa-nnppnp.json\"\n",
            3,
            "duplicate key",
        ),
        (
            "[[model]]\npath = \"quad-x.json\"\nmax_failures = \"two\"\n",
            3,
            "invalid type",
        ),
    ] {
        std::fs::write(&manifest, text).unwrap();
        bad_input(&["check", s(&dir)], says);
        bad_input(
            &["check", s(&dir)],
            &format!("rotorproof.toml: line {line}: "),
        );
    }
    std::fs::remove_file(&manifest).unwrap();
    bad_input(
        &["check", s(&dir.join("no-such-model.json"))],
        "no-such-model.json: cannot read",
    );
    bad_input(&["check", "/dev/zero"], "exceeds 4194304 bytes");
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink("/dev/zero", &manifest).unwrap();
        let started = std::time::Instant::now();
        bad_input(
            &["check", s(&dir)],
            "rotorproof.toml: exceeds 1048576 bytes",
        );
        assert!(started.elapsed().as_secs_f64() < 3.0);
    }
    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    bad_input(&["check", s(&empty)], "no model files");
    let _ = std::fs::remove_dir_all(&dir);
}

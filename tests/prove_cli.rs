//! `prove` and `check-cert`: exit codes, the Done-when outputs, and every shipped
//! model re-proved and its committed certificate under tests/data/certs/ re-checked by
//! `rotorproof check` through the repository's rotorproof.toml (so a model edit that
//! changes a minor fails here).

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

#[test]
fn hover_and_cruise_are_proved_and_the_certificate_checks() {
    let out = std::env::temp_dir().join(format!("rotorproof-cert-{}.json", std::process::id()));
    let o = run(&[
        "prove",
        "models/quad-x.json",
        "--out",
        out.to_str().expect("utf-8 path"),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    let s = stdout(&o);
    assert!(
        s.contains("hover: psi ∈ (-90°, 90°); t_psi ∈ (-1, 1)\n  pattern +--- PROVED"),
        "{s}"
    );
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
    assert_eq!(
        s.matches("sign change at t = -1 (-90.0000°)").count(),
        2,
        "{s}"
    );
    assert_eq!(
        s.matches("sign change at t = 1 (90.0000°)").count(),
        2,
        "{s}"
    );
    assert_eq!(s.matches("sign change at").count(), 4, "{s}");
}

/// The repository's own `rotorproof.toml` lists every shipped model with its committed
/// certificate under tests/data/certs/: `rotorproof check` from the root re-proves each,
/// re-checks its certificate bound to the model and compares it with a fresh proof (so a
/// model edit that changes a minor fails here), and its JUnit file reads back.
#[test]
fn every_shipped_model_passes_check_with_its_committed_certificate() {
    let xml = std::env::temp_dir().join(format!("rotorproof-junit-{}.xml", std::process::id()));
    let o = run(&["check", "--junit", xml.to_str().expect("utf-8 path")]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    let text = std::fs::read_to_string(&xml).expect("the JUnit file");
    let _ = std::fs::remove_file(&xml);
    let report = quick_junit::Report::deserialize_from_str(&text).expect("JUnit XML");
    let suites: Vec<&str> = report.test_suites.iter().map(|t| t.name.as_str()).collect();
    let mut shipped: Vec<String> =
        std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/models"))
            .expect("models/")
            .filter_map(|e| e.ok()?.file_name().into_string().ok())
            .filter(|n| n.ends_with(".json"))
            .map(|n| format!("models/{n}"))
            .collect();
    shipped.sort();
    let mut listed: Vec<String> = suites.iter().map(|s| s.to_string()).collect();
    listed.sort();
    assert_eq!(listed, shipped, "rotorproof.toml lists every shipped model");
    assert_eq!(
        (report.tests, report.failures, report.errors),
        (3 * shipped.len(), 0, 0)
    );
}

/// A frame that cannot hover fails as verify fails it (its first line), even though its
/// K_p signs hold, and gets no certificate.
#[test]
fn a_frame_that_cannot_hover_exits_1_without_a_certificate() {
    let out = std::env::temp_dir().join(format!("rotorproof-nohover-{}.json", std::process::id()));
    let o = run(&[
        "prove",
        "hexa",
        "PPPPPP",
        "--out",
        out.to_str().expect("utf-8 path"),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stdout(&o));
    let s = stdout(&o);
    let verify = run(&["verify", "hexa", "PPPPPP"]);
    let first = |t: &str| t.lines().next().unwrap_or_default().to_string();
    assert!(s.starts_with("cannot hover: "), "{s}");
    // prove wraps at 100 columns; verify's line goes on with "; no failure analysis applies".
    assert!(
        first(&stdout(&verify)).starts_with(&first(&s)),
        "verify's first line"
    );
    assert!(
        s.contains("pattern +--- PROVED"),
        "the signs still hold: {s}"
    );
    assert!(
        s.contains("no certificate written: the aircraft cannot hover"),
        "{s}"
    );
    assert!(!out.exists(), "a certificate was written");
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
        vec!["prove", "models/hexa-nnppnp.json", "--max-failures", "7"],
        vec!["prove", "models/hexa-nnppnp.json", "--max-failures", "two"],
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

#[test]
fn tampered_certificate_file_exits_1() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/certs/quad-x.json"
    ))
    .expect("cert");
    let tampered = text.replacen("\"pattern\": \"+---\"", "\"pattern\": \"++--\"", 1);
    assert_ne!(text, tampered);
    let path =
        std::env::temp_dir().join(format!("rotorproof-tampered-{}.json", std::process::id()));
    std::fs::write(&path, tampered).expect("writable");
    let o = run(&["check-cert", path.to_str().expect("utf-8 path")]);
    assert_eq!(o.status.code(), Some(1));
    // The verdict is a diagnostic: one line on stderr, nothing on stdout.
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("INVALID") && err.lines().count() == 1, "{err}");
    assert!(stdout(&o).is_empty());
    let _ = std::fs::remove_file(&path);
}

#[test]
fn failure_patterns_are_proved_and_printed_per_pattern() {
    let o = run(&["prove", "models/hexa-nnppnp.json", "--failures"]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    let s = stdout(&o);
    // 1 + 4 + 3 compensable patterns, at hover and over cruise θ ∈ [−30°, 30°].
    assert_eq!(s.matches("pattern +--- PROVED").count(), 2 + 2 * 8, "{s}");
    assert!(s.contains("hover [failed 1,4]: psi = 0°\n  r2 ∈ [1414213/1000000, 707107/500000], r3 ∈ [34641/20000, 1732051/1000000]\n  pattern +--- PROVED"), "{s}");
    assert!(
        s.contains(
            "cruise_x [failed 4,6]: theta ∈ [-30°, 30°]\n  t_theta ∈ [-5359/20000, 5359/20000]"
        ),
        "{s}"
    );
    let one = run(&["prove", "models/hexa-nnppnp.json", "--max-failures", "1"]);
    assert_eq!(
        stdout(&one).matches("PROVED").count(),
        2 + 2 * 5,
        "{}",
        stdout(&one)
    );
}

/// models/hexa-nnppnp.json with a `proof` object, written to a temporary file.
fn hexa_with_proof(tag: &str, proof: serde_json::Value) -> PathBuf {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/models/hexa-nnppnp.json"
    ))
    .expect("model");
    let mut model: serde_json::Value = serde_json::from_str(&text).expect("JSON");
    model["proof"] = proof;
    let path = std::env::temp_dir().join(format!("rotorproof-{tag}-{}.json", std::process::id()));
    std::fs::write(&path, serde_json::to_string(&model).expect("JSON")).expect("writable");
    path
}

#[test]
fn model_proof_ranges_are_used_and_flags_override_them() {
    let proof = serde_json::json!({
        "hover_psi_deg": { "open": ["-45", "45"] }, "cruise_theta_deg": ["-20", "20"],
        "failure_theta_deg": ["-10", "10"], "attitude_deg": ["-30", "30"], "box": { "m": ["1.8", "2.2"] } });
    let path = hexa_with_proof("proof-ranges", proof);
    let o = run(&[
        "prove",
        path.to_str().expect("utf-8 path"),
        "--max-failures",
        "1",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    let s = stdout(&o);
    assert!(
        s.contains("hover: psi ∈ (-45°, 45°); t_psi ∈ [-207107/500000, 207107/500000]"),
        "{s}"
    );
    assert!(s.contains("cruise_x: theta ∈ [-20°, 20°]"), "{s}");
    // The attitude box is proved because the model asks for it (no flag).
    assert!(
        s.contains("fixed_attitude: phi, theta, psi ∈ [-30°, 30°]")
            && s.contains("m ∈ [9/5, 11/5]\n"),
        "{s}"
    );
    assert!(
        s.contains("cruise_x [failed 1]: theta ∈ [-10°, 10°]"),
        "{s}"
    );
    let o = run(&[
        "prove",
        path.to_str().expect("utf-8 path"),
        "--theta-deg",
        "-5,5",
        "--max-failures",
        "0",
    ]);
    let s = stdout(&o);
    assert!(
        s.contains("cruise_x: theta ∈ [-5°, 5°]")
            && s.contains("cruise_x [no failure]: theta ∈ [-5°, 5°]"),
        "{s}"
    );
    let _ = std::fs::remove_file(&path);
}

#[test]
fn verify_exits_1_when_the_stated_pattern_is_not_proved_over_the_proof_range() {
    let path = hexa_with_proof(
        "proof-fails",
        serde_json::json!({ "cruise_theta_deg": ["-170", "170"] }),
    );
    let p = path.to_str().expect("utf-8 path");
    let o = run(&["verify", p]);
    assert_eq!(o.status.code(), Some(1), "{}", stdout(&o));
    let s = String::from_utf8_lossy(&o.stderr);
    assert!(s.contains("EXPECTATION FAILED: expected K_p minor signs +--- proved over cruise_x (theta ∈ [-170°, 170°]), found Δ1 not proved: witness sign - at t_theta"), "{s}");
    let j = run(&["verify", p, "--json"]);
    assert_eq!(j.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_str(&stdout(&j)).expect("JSON");
    assert_eq!(
        v["expectations"]["broken"].as_array().map(Vec::len),
        Some(1),
        "{v}"
    );
    let _ = std::fs::remove_file(&path);
}

/// models/quad-x.json with a `proof` object, written to a temporary file.
fn quad_with_proof(tag: &str, proof: serde_json::Value) -> PathBuf {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/models/quad-x.json"))
        .expect("model");
    let mut model: serde_json::Value = serde_json::from_str(&text).expect("JSON");
    model["proof"] = proof;
    let path = std::env::temp_dir().join(format!("rotorproof-{tag}-{}.json", std::process::id()));
    std::fs::write(&path, serde_json::to_string(&model).expect("JSON")).expect("writable");
    path
}

/// `prove … --out` and `check-cert` on the result: the checker's summary line.
fn prove_and_check(tag: &str, args: &[&str]) -> (String, String) {
    let cert =
        std::env::temp_dir().join(format!("rotorproof-{tag}-cert-{}.json", std::process::id()));
    let mut all = args.to_vec();
    all.extend(["--out", cert.to_str().expect("utf-8 path")]);
    let o = run(&all);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    let c = run(&["check-cert", cert.to_str().expect("utf-8 path")]);
    assert_eq!(c.status.code(), Some(0), "{}", stdout(&c));
    let _ = std::fs::remove_file(&cert);
    (stdout(&o), stdout(&c))
}

#[test]
fn fixed_attitude_on_the_open_cube_is_proved_and_checked() {
    let path = quad_with_proof(
        "open-cube",
        serde_json::json!({ "attitude_deg": { "open": ["-90", "90"] } }),
    );
    let (s, check) = prove_and_check("open-cube", &["prove", path.to_str().expect("utf-8 path")]);
    assert!(s.contains("fixed_attitude: phi, theta, psi ∈ (-90°, 90°)\n  t_phi ∈ (-1, 1), t_theta ∈ (-1, 1), t_psi ∈ (-1, 1), m ∈ [3/2, 3]"), "{s}");
    assert_eq!(s.matches("pattern +--- PROVED").count(), 3, "{s}");
    assert!(check.contains("fixed_attitude +---"), "{check}");
    let _ = std::fs::remove_file(&path);
}

#[test]
fn climb_cruise_y_compensated_and_failures_over_psi_are_proved_and_checked() {
    let args = [
        "prove",
        "models/hexa-nnppnp.json",
        "--climb",
        "-50,10",
        "--cruise-y",
        "--compensated",
        "--failures-psi",
        "(-60,60)",
        "--max-failures",
        "1",
    ];
    let (s, check) = prove_and_check("new-families", &args);
    // 2 + cruise y + 2 compensated + climb + (1 + 4 patterns) × (hover, cruise x).
    assert_eq!(
        s.matches("pattern +--- PROVED").count(),
        2 + 1 + 2 + 1 + 2 * 5,
        "{s}"
    );
    for name in [
        "cruise_y +---",
        "hover_compensated +---",
        "cruise_x_compensated +---",
        "vertical_climb +---",
        "hover [failed 6] +---",
    ] {
        assert!(check.contains(name), "{name}: {check}");
    }
    // The rates below zero trim thrust, ż ≤ −g/k (z̈ = F/m − g − k·ż), are excluded, the rest proved.
    let a = rotorproof_airframe::parse_model(
        &std::fs::read_to_string("models/hexa-nnppnp.json").expect("model"),
    )
    .expect("model");
    let z0 = -a.g.clone() / rotorproof_design::drag_coefficient(&a);
    assert!(
        s.contains(&format!(
            "  zdot ∈ [-50, {z0}] excluded: trim thrust ≤ 0 (no physical trim)\n"
        )),
        "{s}"
    );
    assert!(
        s.contains(&format!(
            "vertical_climb: psi = 0°; zdot ∈ ({z0}, 10]\n  pattern +--- PROVED"
        )),
        "{s}"
    );
    assert!(s.contains("hover [failed 5]: psi ∈ (-60°, 60°)"), "{s}");
    // With f_max = 10 N on six rotors: m·(g + k·ż) ≤ 60 N, so ż ≤ (60/m − g)/k is the top.
    let path = hexa_with_proof(
        "climb-fmax",
        serde_json::json!({ "cruise_theta_deg": ["-10", "10"] }),
    );
    let mut model: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).expect("model")).expect("JSON");
    model["f_max"] = serde_json::json!("10");
    std::fs::write(&path, model.to_string()).expect("writable");
    let top = (rotorproof_field::Q::from(60) / a.mass.clone() - a.g.clone())
        / rotorproof_design::drag_coefficient(&a);
    let o = run(&[
        "prove",
        path.to_str().expect("utf-8 path"),
        "--climb",
        "0,100",
    ]);
    let s = stdout(&o);
    assert_eq!(o.status.code(), Some(0), "{s}");
    assert!(
        s.contains(&format!(
            "  zdot ∈ ({top}, 100] excluded: trim thrust > n·f_max (no physical trim)\n"
        )),
        "{s}"
    );
    assert!(
        s.contains(&format!(
            "vertical_climb: psi = 0°; zdot ∈ [0, {top}]\n  pattern +--- PROVED"
        )),
        "{s}"
    );
    let _ = std::fs::remove_file(&path);
}

#[test]
fn false_ranges_of_the_new_families_come_back_with_witnesses() {
    let o = run(&["prove", "models/quad-x.json", "--phi-deg", "-120,120"]);
    assert_eq!(o.status.code(), Some(1));
    let s = stdout(&o);
    assert!(
        s.contains("cruise_y: phi ∈ [-120°, 120°]") && s.contains("witness: sign - at t_phi"),
        "{s}"
    );
    // Δ1 = cos φ/m, Δ2 and Δ4 (poles) change sign at ±90° and nowhere else.
    assert_eq!(s.matches("sign change at").count(), 6, "{s}");
    assert_eq!(
        s.matches("sign change at t = 1 (90.0000°)").count(),
        3,
        "{s}"
    );
    // Octo NPNPNPNP, rotor 2 failed: Δ2 changes sign near ψ = 80.5° at the true √2.
    let o = run(&[
        "prove",
        "models/octo-npnpnpnp.json",
        "--failures-psi",
        "(-90,90)",
        "--max-failures",
        "1",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let s = stdout(&o);
    let block = s.split("hover [failed 2]").nth(1).expect("pattern {2}");
    assert!(
        block.contains("at r2 = √2, r3 = √3 exactly (a counterexample of the true minor):"),
        "{s}"
    );
    assert!(
        block.contains("sign change at t ∈ (") && block.contains("(80.5377° … 80.5377°)"),
        "{s}"
    );
    // A climb range with no physical trim: reported, nothing proved, exit 1, no certificate.
    let cert =
        std::env::temp_dir().join(format!("rotorproof-no-climb-{}.json", std::process::id()));
    let o = run(&[
        "prove",
        "models/quad-x.json",
        "--climb",
        "-100,-50",
        "--out",
        cert.to_str().expect("utf-8 path"),
    ]);
    assert_eq!(o.status.code(), Some(1));
    let s = stdout(&o);
    assert!(
        s.contains("no feasible climb rate in [-100, -50] m/s: NOT proved")
            && s.contains("no certificate written"),
        "{s}"
    );
    assert!(!cert.exists());
}

#[test]
fn bad_new_prove_options_exit_2_with_one_line() {
    for args in [
        vec!["prove", "models/quad-x.json", "--climb", "5"],
        vec!["prove", "models/quad-x.json", "--climb", "5,1"],
        vec!["prove", "models/quad-x.json", "--climb"],
        vec!["prove", "models/quad-x.json", "--failures-psi", "(10,10)"],
        vec!["prove", "models/quad-x.json", "--phi-deg", "-190,0"],
        vec!["prove", "models/quad-x.json", "--phi-deg", "(0,x)"],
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

/// Lines of `text` wider than 100 columns.
fn wide(text: &str) -> Vec<&str> {
    text.lines().filter(|l| l.chars().count() > 100).collect()
}

#[test]
fn prove_and_check_cert_text_fits_100_columns() {
    // Failure families (wide boxes), an exact counterexample at √2, √3 (long
    // rationals and minors), and a check-cert bound to its model.
    for args in [
        &[
            "prove",
            "models/hexa-nnppnp.json",
            "--failures",
            "--attitude-box",
        ][..],
        &[
            "prove",
            "models/octo-npnpnpnp.json",
            "--failures-psi",
            "(-90,90)",
            "--max-failures",
            "1",
        ],
        &[
            "check-cert",
            "tests/data/certs/hexa-nnppnp.json",
            "--model",
            "models/hexa-nnppnp.json",
        ],
    ] {
        let o = run(args);
        let s = stdout(&o);
        assert!(s.lines().count() >= 4, "{args:?}: {s}");
        assert!(wide(&s).is_empty(), "{args:?}: {:?}", wide(&s));
    }
}

//! `rotorproof audit` in the test suite: it runs, and reports the seed
//! findings of Ch. 3, 5, 4 and 7 with their equation numbers.

use crate::common;

#[test]
fn audit_runs_and_reports_each_claim() {
    let out = common::rotorproof(&["audit"]);
    assert_eq!(out.status.code(), Some(0), "{}", common::stderr(&out));
    let text = common::stdout(&out);
    assert!(text.starts_with("seed audit: "));
    for line in [
        "agrees  (4.10) — ξ_m at general hover (4.1), ψ_e symbolic",
        "agrees  (4.12) — signs of the minors of K_p at general hover for ψ_e in (-90°, 90°)",
        "DIFFERS (4.39) — K_p at uniform motion along x_E",
        "        entry (2, 4): text g*(T_theta-S_theta)/(C_theta*J_z), derived 0",
        "agrees  (4.38) — ξ_m at uniform motion along x_E (4.25), θ_o symbolic",
        "DIFFERS (3.34) — det C_a of the quadrotor, stated as -8·c_m·d²",
    ] {
        assert!(text.lines().any(|l| l == line), "missing line: {line}");
    }
    // Every line fits 100 columns, and each §6.1.1 sign-range claim is listed with a verdict.
    assert!(text.lines().all(|l| l.chars().count() <= 100));
    let s611: Vec<&str> = text
        .lines()
        .filter(|l| l.contains("§6.1.1 after"))
        .collect();
    assert_eq!(s611.len(), 5, "{s611:?}");
    assert!(
        s611.iter()
            .all(|l| l.starts_with("agrees  ") || l.starts_with("DIFFERS ")),
        "{s611:?}"
    );
    let summary = text.lines().next().unwrap_or("");
    assert!(
        summary.contains(" differ from the derivation, ")
            && summary.ends_with(" not checkable yet"),
        "{summary}"
    );
}

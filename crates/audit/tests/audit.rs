//! The audit detects what it must: a claim built from the derivation agrees, a
//! perturbed one differs at exactly the perturbed entry, and the errors the
//! brief names in the seed are found.

use rotorproof_airframe::builtin;
use rotorproof_audit::{audit, audit_claims};
use serde_json::json;

fn derived_strings(frame: &str, arr: &str) -> Vec<Vec<String>> {
    let m = builtin(frame, arr).unwrap().normalized_effectiveness().unwrap();
    (0..m.rows()).map(|i| (0..m.cols()).map(|j| m[(i, j)].to_string().replace('√', "sqrt")).collect()).collect()
}

#[test]
fn derived_claim_agrees_and_perturbed_claim_differs_there() {
    let good = derived_strings("hexa", "NPNPNP");
    let mut bad = good.clone();
    bad[3][2] = format!("-({})", bad[3][2]);
    let claims = json!({ "effectiveness": [
        { "equation": "(A)", "what": "good", "frame": "hexa", "arrangement": "NPNPNP", "matrix": good },
        { "equation": "(B)", "what": "bad", "frame": "hexa", "arrangement": "NPNPNP", "matrix": bad },
    ]});
    let f = audit_claims(&claims.to_string()).unwrap();
    assert!(f[0].agrees, "{:?}", f[0]);
    assert!(!f[1].agrees);
    let rows: Vec<&String> = f[1].details.iter().filter(|d| d.starts_with("row ")).collect();
    assert_eq!(rows.len(), 1, "{:?}", f[1].details);
    assert!(rows[0].starts_with("row T_z, rotor 3:"), "{}", rows[0]);
    // (A) and (B) are the same airframe printed twice: the contradiction is reported.
    assert!(f.iter().any(|x| x.details.iter().any(|d| d == "(B) contradicts (A) in row(s) T_z")));
}

#[test]
fn the_seed_errors_named_in_the_brief_are_found() {
    let f = audit().unwrap();
    let find = |eq: &str, what: &str| f.iter().find(|x| x.equation == eq && x.what.contains(what)).unwrap();
    assert!(find("(3.34)", "C_a of the quadrotor").agrees);
    let hexa = find("(3.39)", "C_a of the hexarotor");
    assert!(!hexa.agrees);
    assert!(hexa.details.iter().any(|d| d.starts_with("row T_x, rotor 2: text √3/2, derived 1/2")));
    assert!(find("(9.3)", "printed twice").details.iter().any(|d| d == "(9.3) contradicts (3.39) in row(s) T_z"));
}

/// Interactor claims: a claim typed as the derivation gives agrees, one
/// perturbed entry is reported at that entry, and a typo is an error.
#[test]
fn interactor_claims_are_compared_entry_by_entry() {
    let kp_hover = |k22: &str| {
        json!([["1/m", "0", "0", "0"], ["0", k22, "g*S_psi/J_y", "0"], ["0", "g*S_psi/J_x", "g*C_psi/J_y", "0"], ["0", "0", "0", "1/J_z"]])
    };
    let claims = json!({ "interactors": [
        { "equation": "(A)", "what": "good", "model": "under", "condition": "hover", "claim": "kp", "matrix": kp_hover("-g*C_psi/J_x") },
        { "equation": "(B)", "what": "bad", "model": "under", "condition": "hover", "claim": "kp", "matrix": kp_hover("-g/J_x") },
        { "equation": "(C)", "what": "signs", "model": "under", "condition": "cruise_x", "claim": "signs", "signs": "+---", "angles_in_range": true },
        { "equation": "(D)", "what": "signs, no range", "model": "under", "condition": "hover", "claim": "signs", "signs": "+---", "angles_in_range": false },
    ]});
    let f = audit_claims(&claims.to_string()).unwrap();
    assert!(f[0].agrees, "{:?}", f[0]);
    assert!(!f[1].agrees);
    assert_eq!(f[1].details, ["entry (2, 2): text -g/J_x, derived (-g/J_x)·C_psi"]);
    assert!(f[2].agrees, "{:?}", f[2]);
    // cos ψ changes sign without the range: Δ_2 is not decided, so no agreement.
    assert!(!f[3].agrees && f[3].details.len() == 1 && f[3].details[0].starts_with("Δ_2 = "), "{:?}", f[3]);
    let typo = json!({ "interactors": [
        { "equation": "(E)", "what": "typo", "model": "under", "condition": "hover", "claim": "kp", "matrix": kp_hover("-g*C_theta/J_x") },
    ]});
    assert!(audit_claims(&typo.to_string()).unwrap_err().contains("unknown symbol 'C_theta'"));
}

#[test]
fn the_chapter_4_and_7_findings() {
    let f = audit().unwrap();
    let find = |eq: &str| f.iter().find(|x| x.equation == eq).unwrap_or_else(|| panic!("{eq} audited"));
    for eq in ["(4.10)", "(4.11)", "(4.12)", "(4.22)", "(4.38)", "(4.52)", "(4.66)", "(4.84)", "(4.105)", "(4.106)", "(7.16)", "(7.18)"] {
        assert!(find(eq).agrees, "{eq}: {:?}", find(eq).details);
    }
    let pit = find("(4.39)");
    assert!(!pit.agrees);
    assert_eq!(
        pit.details,
        [
            "entry (2, 2): text -g/J_x, derived (-g/J_x)/C_theta",
            "entry (2, 4): text g*(T_theta-S_theta)/(C_theta*J_z), derived 0",
            "entry (3, 3): text (g*T_theta^2+C_theta)/(J_y*C_theta), derived (g/J_y)/C_theta²",
        ]
    );
    assert!(!find("(4.23)").agrees && !find("(4.53)").agrees && !find("(4.128)").agrees && !find("(7.15)").agrees);
}

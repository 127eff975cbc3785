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

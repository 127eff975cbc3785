//! Genuine certificates pass; tampered ones are rejected with a reason.

use rotorproof_airframe::parse_model;
use rotorproof_certcheck::check;
use rotorproof_families::certificate::{FamilyEntry, failure_geometry, to_json};
use rotorproof_families::{hover, open_quarter};
use rotorproof_proof::{Limits, prove_pattern};
use serde_json::{Value, json};

fn hover_cert() -> Value {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/quad-x.json"
    ))
    .expect("model");
    let a = parse_model(&text).expect("valid");
    let f = hover(&a, open_quarter()).expect("family");
    let p = prove_pattern(&f.minors, &f.vars, &Limits::default()).expect("proof");
    let e = FamilyEntry::of(&f, &p);
    to_json(&a.name, &[e]).expect("proved")
}

fn labels(s: &rotorproof_certcheck::Summary) -> Vec<(String, String)> {
    s.families
        .iter()
        .map(|f| (f.label(), f.pattern.clone()))
        .collect()
}

/// The first Sturm proof of the certificate.
fn sturm_proof(c: &mut Value) -> &mut Value {
    let proofs = c["families"][0]["proofs"].as_array_mut().expect("proofs");
    proofs
        .iter_mut()
        .find(|p| p["method"] == "sturm")
        .expect("a Sturm proof")
}

#[test]
fn genuine_hover_certificate_checks() {
    let s = check(&hover_cert()).expect("valid");
    assert_eq!(labels(&s), vec![("hover".to_string(), "+---".to_string())]);
}

#[test]
fn flipped_sign_is_rejected() {
    let mut c = hover_cert();
    let p = sturm_proof(&mut c);
    let flipped = if p["sign"] == "+" { "-" } else { "+" };
    p["sign"] = json!(flipped);
    assert!(check(&c).is_err());
}

#[test]
fn flipped_pattern_is_rejected() {
    let mut c = hover_cert();
    c["families"][0]["pattern"] = json!("++--");
    assert!(check(&c).unwrap_err().to_string().contains("pattern") || check(&c).is_err());
}

#[test]
fn changed_coefficient_is_rejected() {
    let mut c = hover_cert();
    let p = sturm_proof(&mut c);
    p["numerator"]["coeffs"][0] = json!("12345/7");
    let e = check(&c).unwrap_err().to_string();
    assert!(e.contains("minor"), "{e}");
}

#[test]
fn changed_interval_with_a_root_is_rejected() {
    // Widening t_psi to [−2, 2] takes in ψ = ±90°, where cos ψ vanishes.
    let mut c = hover_cert();
    c["families"][0]["variables"][0]["lo"] = json!({ "closed": "-2" });
    c["families"][0]["variables"][0]["hi"] = json!({ "closed": "2" });
    let e = check(&c).unwrap_err().to_string();
    assert!(e.contains("real roots"), "{e}");
}

#[test]
fn dropped_proof_is_rejected() {
    let mut c = hover_cert();
    c["families"][0]["proofs"]
        .as_array_mut()
        .expect("proofs")
        .pop();
    assert!(check(&c).is_err());
}

#[test]
fn garbage_is_rejected_without_panic() {
    for v in [
        json!(null),
        json!({"format": "x"}),
        json!({"format": "rotorproof-certificate/1", "families": [{}]}),
    ] {
        assert!(check(&v).is_err());
    }
}

fn committed() -> Value {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/data/certs/quad-x.json"
    );
    serde_json::from_str(&std::fs::read_to_string(path).expect("committed certificate"))
        .expect("JSON")
}

/// A certificate whose tree subdivides: x² + y² − x·y + 1/10 in
/// x = t_phi, y = t_theta on [−1, 1]² (mixed coefficients, positive
/// everywhere), stated as a fixed-attitude family over [−90°, 90°] (the
/// checker takes the minor as given).
fn split_cert() -> Value {
    use rotorproof_multipoly::RatFunc;
    use rotorproof_proof::{Interval, Q, VarBound};
    let (x, y) = (RatFunc::var("t_phi"), RatFunc::var("t_theta"));
    let f =
        x.clone() * x.clone() + y.clone() * y.clone() - x * y + RatFunc::constant(Q::new(1, 10));
    let bx: Vec<VarBound> = ["t_phi", "t_theta", "t_psi"]
        .iter()
        .map(|n| VarBound {
            name: n.to_string(),
            interval: Interval::closed(Q::from(-1), Q::from(1)),
        })
        .collect();
    let p = prove_pattern(&[f], &bx, &Limits::default()).expect("proof");
    let deg = (Q::from(-90), false, Q::from(90), false);
    let condition = "fixed_attitude(phi, theta, psi symbolic, t_* = tan(*/2); )";
    let e = rotorproof_proof::certificate::FamilyEntry {
        name: "fixed_attitude",
        condition,
        angle: "phi, theta, psi",
        degrees: &deg,
        proof: &p,
        radicals: &[],
    };
    let cert = rotorproof_proof::certificate::certificate("test", &[e]).expect("proved");
    serde_json::to_value(cert).expect("JSON")
}

fn tree(c: &mut Value) -> &mut Value {
    &mut c["families"][0]["proofs"][0]["numerator"]["tree"]
}

/// The first split node of a tree.
fn first_split(n: &mut Value) -> Option<&mut Value> {
    n.get("split").is_some().then_some(n)
}

#[test]
fn subdivided_certificate_checks() {
    let mut c = split_cert();
    assert!(
        first_split(tree(&mut c)).is_some(),
        "the example must subdivide"
    );
    check(&c).expect("valid");
}

#[test]
fn committed_box_certificate_checks() {
    // Every minor is decided on the whole box: the trees are single leaves.
    let s = check(&committed()).expect("valid");
    assert!(
        labels(&s)
            .iter()
            .any(|(n, p)| n == "fixed_attitude" && p == "+---")
    );
}

#[test]
fn dropped_leaf_is_rejected() {
    let mut c = split_cert();
    let split = first_split(tree(&mut c)).expect("the tree subdivides");
    split.as_object_mut().expect("object").remove("hi");
    let e = check(&c).unwrap_err().to_string();
    assert!(e.contains("lacks 'hi'"), "{e}");
}

#[test]
fn flipped_leaf_sign_is_rejected() {
    let mut c = split_cert();
    let split = first_split(tree(&mut c)).expect("the tree subdivides");
    let mut leaf = &mut split["lo"];
    while leaf.get("split").is_some() {
        leaf = &mut leaf["lo"];
    }
    let flipped = if leaf["leaf"] == "+" { "-" } else { "+" };
    leaf["leaf"] = json!(flipped);
    assert!(check(&c).is_err());
}

#[test]
fn merged_leaves_are_rejected() {
    // Replacing a subdivided tree by one leaf claims a sign the Bernstein
    // coefficients of the whole box do not show.
    let mut c = split_cert();
    let side = &mut c["families"][0]["proofs"][0]["numerator"];
    let s = side["sign"].clone();
    side["tree"] = json!({ "leaf": s });
    let e = check(&c).unwrap_err().to_string();
    assert!(e.contains("Bernstein coefficients"), "{e}");
}

#[test]
fn changed_bernstein_coefficient_is_rejected() {
    let mut c = split_cert();
    c["families"][0]["proofs"][0]["numerator"]["terms"][0]["c"] = json!("-1000000");
    assert!(check(&c).is_err());
}

/// A certificate of the hexarotor's failure families (√2, √3 as r2, r3).
fn failure_cert() -> Value {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/hexa-nnppnp.json"
    ))
    .expect("model");
    let a = parse_model(&text).expect("valid");
    let deg = (
        rotorproof_proof::Q::from(-30),
        false,
        rotorproof_proof::Q::from(30),
        false,
    );
    let fams = rotorproof_families::failure::failure_families(&a, 1, deg).expect("families");
    let proofs: Vec<_> = fams
        .iter()
        .map(|f| prove_pattern(&f.minors, &f.vars, &Limits::default()).expect("proof"))
        .collect();
    let entries: Vec<FamilyEntry> = fams
        .iter()
        .zip(&proofs)
        .map(|(f, p)| FamilyEntry::of(f, p))
        .collect();
    let mut c = to_json(&a.name, &entries).expect("proved");
    c["failure_geometry"] = failure_geometry(&a);
    c
}

#[test]
fn genuine_failure_certificate_checks() {
    let s = labels(&check(&failure_cert()).expect("valid"));
    assert!(
        s.iter()
            .any(|(n, p)| n == "cruise_x [failed 1]" && p == "+---"),
        "{s:?}"
    );
    assert!(s.iter().any(|(n, _)| n == "hover [no failure]"), "{s:?}");
}

#[test]
fn radical_bounds_missing_the_root_are_rejected() {
    let mut c = failure_cert();
    let vars = c["families"][0]["variables"]
        .as_array_mut()
        .expect("variables");
    let r3 = vars.iter_mut().find(|v| v["name"] == "r3").expect("r3");
    // [1.7321, 1.7322] lies above √3 ≈ 1.7320508.
    r3["lo"] = json!({ "closed": "17321/10000" });
    r3["hi"] = json!({ "closed": "17322/10000" });
    let e = check(&c).unwrap_err().to_string();
    assert!(e.contains("r3") && e.contains("square root"), "{e}");
}

#[test]
fn open_radical_bounds_are_rejected() {
    let mut c = failure_cert();
    let vars = c["families"][0]["variables"]
        .as_array_mut()
        .expect("variables");
    let r2 = vars.iter_mut().find(|v| v["name"] == "r2").expect("r2");
    r2["lo"] = json!({ "open": "1414213/1000000" });
    assert!(check(&c).unwrap_err().to_string().contains("closed"));
}

#[test]
fn bad_failed_rotors_are_rejected() {
    let mut c = failure_cert();
    c["families"][0]["failed"] = json!([0]);
    assert!(check(&c).unwrap_err().to_string().contains("failed"));
}

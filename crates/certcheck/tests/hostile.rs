//! The hostile tester's reproducers (issue #11): each certificate proves
//! or states something false, and the checker rejects it with a reason
//! (never a crash, never a long run).

use rotorproof_certcheck::check;
use serde_json::{Value, json};
use std::time::Instant;

fn committed(stem: &str) -> Value {
    let path = format!(
        "{}/../../tests/data/certs/{stem}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    serde_json::from_str(&std::fs::read_to_string(path).expect("committed certificate"))
        .expect("JSON")
}

fn rejected(c: &Value, needle: &str) {
    let e = check(c).expect_err("must be rejected").to_string();
    assert!(e.contains(needle), "expected '{needle}' in: {e}");
}

/// hover over (−90°, 90°) with one Bernstein proof of `minor` over `vars`.
fn bernstein_hover(minor: &str, vars: Value, numer_terms: Value, sign: &str) -> Value {
    let one_term = json!([{ "c": "1", "e": vec![0; vars.as_array().map_or(0, Vec::len)] }]);
    json!({ "format": "rotorproof-certificate/1", "model": "quad X", "families": [{
        "name": "hover", "condition": "hover(psi symbolic, t_psi = tan(psi/2))", "angle": "psi",
        "degrees": { "lo": "-90", "lo_open": true, "hi": "90", "hi_open": true },
        "variables": [{ "name": "t_psi", "lo": { "open": "-1" }, "hi": { "open": "1" } }],
        "minors": [minor], "pattern": sign,
        "proofs": [{ "minor": 1, "sign": sign, "method": "bernstein", "vars": vars,
            "numerator": { "terms": numer_terms, "sign": sign, "tree": { "leaf": sign } },
            "denominator": { "terms": one_term, "sign": "+", "tree": { "leaf": "+" } } }] }] })
}

#[test]
fn a_variable_listed_three_times_is_rejected() {
    // t_psi − 5/2 < 0 on (−1, 1): claimed positive through a thrice-named variable.
    let terms = json!([{ "c": "1", "e": [1, 0, 0] }, { "c": "-5/2", "e": [0, 0, 0] }]);
    rejected(
        &bernstein_hover(
            "t_psi - 5/2",
            json!(["t_psi", "t_psi", "t_psi"]),
            terms,
            "+",
        ),
        "twice",
    );
    let one = json!([{ "c": "1", "e": [1] }, { "c": "-5/2", "e": [0] }]);
    rejected(
        &bernstein_hover("t_psi - 5/2", json!(["t_psi"]), one.clone(), "+"),
        "Bernstein coefficients",
    );
    // The true sign is accepted, so the rejection above is about the claim.
    check(&bernstein_hover("t_psi - 5/2", json!(["t_psi"]), one, "-")).expect("the true sign");
}

#[test]
fn huge_exponents_are_rejected_quickly() {
    for e in [4_000_000_000_u64, 3000, 49] {
        let start = Instant::now();
        let terms = json!([{ "c": "1", "e": [e] }, { "c": "1", "e": [0] }]);
        rejected(
            &bernstein_hover("t_psi^2 + 1", json!(["t_psi"]), terms, "+"),
            "degree too large",
        );
        assert!(start.elapsed().as_secs_f64() < 1.0, "exponent {e}");
    }
}

#[test]
fn narrowed_t_bounds_under_the_full_degree_range_are_rejected() {
    let mut c = committed("quad-x");
    let v = &mut c["families"][0]["variables"][0];
    v["lo"] = json!({ "open": "-1/10" });
    v["hi"] = json!({ "open": "1/10" });
    rejected(&c, "degrees vs 't_psi'");
}

fn hexa_failure_family<'a>(c: &'a mut Value, failed: &Value) -> &'a mut Value {
    let fams = c["families"].as_array_mut().expect("families");
    fams.iter_mut()
        .find(|f| f["name"] == "hover" && f["failed"] == *failed)
        .expect("family")
}

#[test]
fn a_non_compensable_pattern_is_rejected() {
    // {2} is not compensable on hexa NNPPNP; the condition text follows the edit.
    let mut c = committed("hexa-nnppnp");
    let f = hexa_failure_family(&mut c, &json!([1]));
    f["failed"] = json!([2]);
    f["condition"] = json!("hover(psi = 0) with K_p·C_a(I−σ)·C_d, failed [2], r2 = √2, r3 = √3");
    rejected(&c, "not compensable");
}

#[test]
fn radical_edits_are_rejected() {
    let base = committed("hexa-nnppnp");
    let r3 = |c: &mut Value| -> Value {
        let f = hexa_failure_family(c, &json!([1]));
        f["variables"]
            .as_array()
            .expect("vars")
            .iter()
            .position(|v| v["name"] == "r3")
            .map(Value::from)
            .expect("r3")
    };
    // Dropped radicals, and an r3 box [1.7, 1.71] that excludes √3.
    let mut c = base.clone();
    let i = r3(&mut c).as_u64().expect("index") as usize;
    let f = hexa_failure_family(&mut c, &json!([1]));
    f.as_object_mut().expect("object").remove("radicals");
    f["variables"][i]["lo"] = json!({ "closed": "17/10" });
    f["variables"][i]["hi"] = json!({ "closed": "171/100" });
    rejected(&c, "no 'radicals' entry");
    hexa_failure_family(&mut c, &json!([1]))["radicals"] = base["families"][3]["radicals"].clone();
    rejected(&c, "bounds [17/10, 171/100] of 'r3' do not enclose");
    // A wrong square.
    let mut c = base.clone();
    hexa_failure_family(&mut c, &json!([1]))["radicals"][1]["square"] = json!("29/10");
    rejected(&c, "square");
    // A box below zero.
    let mut c = base;
    let f = hexa_failure_family(&mut c, &json!([1]));
    f["variables"][0]["lo"] = json!({ "closed": "-2" });
    f["variables"][0]["hi"] = json!({ "closed": "-1" });
    rejected(&c, "r2");
}

#[test]
fn claim_text_edits_are_rejected() {
    let base = committed("quad-x");
    let edits: [(&str, Value, &str); 4] = [
        ("name", json!("cruise_x"), "angle"),
        (
            "condition",
            json!("hover(psi symbolic, t_psi = tan(psi/3))"),
            "condition",
        ),
        ("angle", json!("theta"), "angle"),
        ("failed", json!([]), "failure_geometry"),
    ];
    for (key, value, needle) in edits {
        let mut c = base.clone();
        c["families"][0][key] = value;
        rejected(&c, needle);
    }
    let mut c = base.clone();
    c["families"][0]["proofs"][1]["minor"] = json!(3);
    rejected(&c, "position");
    let mut c = base.clone();
    c["families"][0]["extra"] = json!(1);
    rejected(&c, "unknown key 'extra'");
    let mut c = base;
    let dup = c["families"][0].clone();
    c["families"].as_array_mut().expect("families").push(dup);
    rejected(&c, "listed twice");
}

/// A full split tree of `depth` over t_psi ∈ [lo, hi] with leaves `sign`.
fn full_tree(depth: u32, lo: f64, hi: f64, sign: &str) -> Value {
    if depth == 0 {
        return json!({ "leaf": sign });
    }
    let mid = (lo + hi) / 2.0;
    // Dyadic midpoints of [−1, 1] are exact as p/2^k.
    let k = 1u64 << 20;
    let at = format!("{}/{k}", (mid * k as f64) as i64);
    json!({ "split": 0, "at": at, "lo": full_tree(depth - 1, lo, mid, sign), "hi": full_tree(depth - 1, mid, hi, sign) })
}

#[test]
fn the_work_limit_stops_a_huge_tree_in_bounded_time() {
    // 1 + Σ t^i/10⁶ (i ≤ 48) is positive on [−1, 1]: every leaf verifies, but
    // 256 leaves of 49 × 49 units exceed the certificate's work limit.
    let mut terms = vec![json!({ "c": "1", "e": [0] })];
    terms.extend((1..=48).map(|i| json!({ "c": "1/1000000", "e": [i] })));
    let minor = (1..=48)
        .rev()
        .map(|i| format!("1/1000000*t_psi^{i}"))
        .chain(["1".to_string()])
        .collect::<Vec<_>>()
        .join(" + ");
    let minor = minor.replace("t_psi^1 ", "t_psi ");
    let mut c = bernstein_hover(&minor, json!(["t_psi"]), json!(terms), "+");
    let start = Instant::now();
    check(&c).expect("one leaf is fine");
    c["families"][0]["proofs"][0]["numerator"]["tree"] = full_tree(8, -1.0, 1.0, "+");
    rejected(&c, "work limit");
    assert!(
        start.elapsed().as_secs_f64() < 30.0,
        "{:?}",
        start.elapsed()
    );
}

//! The generic certificate document: built only from complete proofs, its
//! direct serialization in sorted-key order, and no airframe field.

use rotorproof_multipoly::RatFunc;
use rotorproof_proof::certificate::{FamilyEntry, certificate, certificate_schema, to_text};
use rotorproof_proof::{Interval, Limits, Q, VarBound, prove_pattern};

fn bx(names: &[&str], lo: i64, hi: i64) -> Vec<VarBound> {
    names
        .iter()
        .map(|n| VarBound {
            name: n.to_string(),
            interval: Interval::closed(Q::from(lo), Q::from(hi)),
        })
        .collect()
}

fn entry<'a>(
    proof: &'a rotorproof_proof::PatternProof,
    deg: &'a (Q, bool, Q, bool),
    radicals: &'a [(String, Q)],
) -> FamilyEntry<'a> {
    FamilyEntry {
        name: "demo",
        condition: "demo(x, y)",
        angle: "x",
        degrees: deg,
        proof,
        radicals,
    }
}

#[test]
fn a_proved_pattern_becomes_a_sorted_document() {
    let (x, y) = (RatFunc::var("x"), RatFunc::var("y"));
    let minors = vec![
        RatFunc::constant(Q::from(2)),
        x.clone() * x.clone() + RatFunc::constant(Q::new(1, 10)),
        -(x.clone() * x + y.clone() * y + RatFunc::constant(Q::from(1))),
    ];
    let p = prove_pattern(&minors, &bx(&["x", "y"], -1, 1), &Limits::default()).expect("proof");
    assert_eq!(p.pattern().as_deref(), Some("++-"));
    let deg = (Q::from(-1), false, Q::from(1), true);
    let radicals = vec![("r".to_string(), Q::from(2))];
    let cert = certificate("m", &[entry(&p, &deg, &radicals)]).expect("proved");
    let text = to_text(&cert).expect("text");
    let value = serde_json::to_value(&cert).expect("value");
    assert_eq!(
        serde_json::to_string_pretty(&value).expect("text") + "\n",
        text
    );
    assert_eq!(value["format"], "rotorproof-certificate/1");
    assert!(value.get("failure_geometry").is_none());
    let fam = &value["families"][0];
    assert!(fam.get("failed").is_none());
    assert_eq!(fam["pattern"], "++-");
    assert_eq!(
        fam["degrees"],
        serde_json::json!({"hi": "1", "hi_open": true, "lo": "-1", "lo_open": false})
    );
    assert_eq!(
        fam["radicals"],
        serde_json::json!([{"square": "2", "var": "r"}])
    );
    assert_eq!(
        fam["variables"][1],
        serde_json::json!({"hi": {"closed": "1"}, "lo": {"closed": "-1"}, "name": "y"})
    );
    let methods: Vec<&str> = fam["proofs"]
        .as_array()
        .expect("proofs")
        .iter()
        .map(|p| p["method"].as_str().expect("method"))
        .collect();
    assert_eq!(methods, ["constant", "sturm", "bernstein"]);
    assert_eq!(fam["proofs"][0]["value"], "2");
    assert_eq!(fam["proofs"][2]["minor"], serde_json::json!(3));
    assert_eq!(fam["proofs"][2]["sign"], "-");
    // Without radicals the field is left out.
    let bare = serde_json::to_value(certificate("m", &[entry(&p, &deg, &[])]).expect("proved"))
        .expect("value");
    assert!(bare["families"][0].get("radicals").is_none());
}

#[test]
fn an_unproved_minor_gives_no_certificate() {
    let x = RatFunc::var("x");
    let p = prove_pattern(&[x], &bx(&["x"], -1, 1), &Limits::default()).expect("outcome");
    assert!(p.pattern().is_none());
    let deg = (Q::from(-1), false, Q::from(1), false);
    assert!(certificate("m", &[entry(&p, &deg, &[])]).is_none());
}

#[test]
fn the_generic_schema_knows_no_airframe_field() {
    let text = serde_json::to_string(&certificate_schema()).expect("schema");
    for field in [
        "\"families\"",
        "\"proofs\"",
        "\"square_free\"",
        "\"split\"",
        "\"unit\"",
    ] {
        assert!(text.contains(field), "{field} missing");
    }
    for field in ["failure_geometry", "failed", "columns", "f_max"] {
        assert!(!text.contains(field), "{field} in the generic schema");
    }
}

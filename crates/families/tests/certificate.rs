//! The typed certificate: byte-identical to a shipped certificate when
//! re-proved, serialized directly in sorted-key order, accepted by the
//! independent checker, and its JSON Schema (docs/schema/certificate.json)
//! fresh.

use rotorproof_airframe::{Airframe, parse_model};
use rotorproof_families::certificate::{
    Certificate, FamilyEntry, certificate, certificate_schema, to_json, to_text,
};
use rotorproof_families::failure::failure_families;
use rotorproof_families::{Family, cruise_x, hover, open_quarter};
use rotorproof_proof::{Limits, PatternProof, Q, prove_pattern};

fn root(rel: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(rel)
}

fn model(name: &str) -> Airframe {
    let path = root(&format!("models/{name}.json"));
    parse_model(&std::fs::read_to_string(path).expect("model")).expect("valid model")
}

/// The families `rotorproof prove models/hexa-nnppnp.json --failures` proves
/// (the model states no `proof` ranges: the built-in ones).
fn hexa_failure_families(a: &Airframe) -> Vec<Family> {
    let mut fams = vec![
        hover(a, open_quarter()).expect("hover"),
        cruise_x(a, open_quarter()).expect("cruise_x"),
    ];
    let theta = (Q::from(-30), false, Q::from(30), false);
    fams.extend(failure_families(a, 2, theta).expect("failure families"));
    fams
}

fn proofs(fams: &[Family]) -> Vec<PatternProof> {
    fams.iter()
        .map(|f| prove_pattern(&f.minors, &f.vars, &Limits::default()).expect("proof"))
        .collect()
}

fn hexa_certificate() -> (Certificate, Airframe) {
    let a = model("hexa-nnppnp");
    let fams = hexa_failure_families(&a);
    let ps = proofs(&fams);
    let entries: Vec<FamilyEntry> = fams
        .iter()
        .zip(&ps)
        .map(|(f, p)| FamilyEntry::of(f, p))
        .collect();
    (
        certificate(&a.name, &a, &entries).expect("every family proved"),
        a,
    )
}

#[test]
fn the_typed_certificate_is_the_shipped_text_byte_for_byte() {
    let (cert, _) = hexa_certificate();
    let text = to_text(&cert).expect("serializes");
    let shipped = std::fs::read_to_string(root("tests/data/certs/hexa-nnppnp.json"))
        .expect("shipped certificate");
    if text != shipped {
        let at = text
            .bytes()
            .zip(shipped.bytes())
            .position(|(a, b)| a != b)
            .unwrap_or(text.len().min(shipped.len()));
        panic!(
            "the hexa-nnppnp certificate text changed at byte {at}: {:?} vs shipped {:?}",
            &text[at.saturating_sub(80)..(at + 80).min(text.len())],
            &shipped[at.saturating_sub(80)..(at + 80).min(shipped.len())]
        );
    }
    // Direct serialization is the sorted-key text (fields declared in order).
    let value = serde_json::to_value(&cert).expect("value");
    assert_eq!(
        serde_json::to_string_pretty(&value).expect("text") + "\n",
        text
    );
    assert!(value.get("failure_geometry").is_some());
    let summary = rotorproof_certcheck::check(&value).unwrap_or_else(|e| panic!("checker: {e}"));
    assert_eq!(summary.families.len(), cert.families.len());
}

#[test]
fn failure_geometry_is_present_exactly_with_failure_families() {
    let a = model("quad-x");
    let fams = vec![
        hover(&a, open_quarter()).expect("hover"),
        cruise_x(&a, open_quarter()).expect("cruise_x"),
    ];
    let ps = proofs(&fams);
    let entries: Vec<FamilyEntry> = fams
        .iter()
        .zip(&ps)
        .map(|(f, p)| FamilyEntry::of(f, p))
        .collect();
    let cert = certificate(&a.name, &a, &entries).expect("proved");
    assert!(cert.header.failure_geometry.is_none());
    let value = serde_json::to_value(&cert).expect("value");
    assert!(value.get("failure_geometry").is_none());
    assert!(value["families"][0].get("failed").is_none());
    assert!(value["families"][0].get("radicals").is_none());
    // The binary's Value path gives the same document.
    assert_eq!(to_json(&a.name, &entries), Some(value.clone()));
    rotorproof_certcheck::check(&value).unwrap_or_else(|e| panic!("checker: {e}"));
}

/// docs/schema/certificate.json is what the types generate (run with
/// ROTORPROOF_BLESS=1 to regenerate it).
#[test]
fn certificate_schema_is_fresh() {
    let path = root("docs/schema/certificate.json");
    let fresh = serde_json::to_string_pretty(&certificate_schema()).expect("schema") + "\n";
    if std::env::var_os("ROTORPROOF_BLESS").is_some() {
        std::fs::write(&path, &fresh).expect("writable docs/schema");
    }
    let stored = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        stored == fresh,
        "{} is stale: run `ROTORPROOF_BLESS=1 cargo test --release -p rotorproof-families --test families certificate`",
        path.display()
    );
}

#[test]
fn the_schema_names_every_field_of_the_shipped_certificates() {
    let s = serde_json::to_value(certificate_schema()).expect("schema");
    let props = |v: &serde_json::Value| -> Vec<String> {
        let mut k: Vec<String> = v["properties"]
            .as_object()
            .map(|m| m.keys().cloned().collect())
            .unwrap_or_default();
        k.sort();
        k
    };
    assert_eq!(
        props(&s),
        ["failure_geometry", "families", "format", "model"]
    );
    let required: Vec<&str> = s["required"]
        .as_array()
        .expect("required")
        .iter()
        .filter_map(|v| v.as_str())
        .collect();
    assert!(!required.contains(&"failure_geometry"));
    let family = &s["$defs"]["Family"];
    assert_eq!(
        props(family),
        [
            "angle",
            "condition",
            "degrees",
            "failed",
            "minors",
            "name",
            "pattern",
            "proofs",
            "radicals",
            "variables"
        ]
    );
    // Every key of a shipped certificate's objects is known to the schema.
    let text = serde_json::to_string(&s).expect("text");
    let shipped: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(root("tests/data/certs/quad-x.json")).expect("shipped"),
    )
    .expect("JSON");
    let mut keys = std::collections::BTreeSet::new();
    fn walk(v: &serde_json::Value, keys: &mut std::collections::BTreeSet<String>) {
        match v {
            serde_json::Value::Object(m) => m.iter().for_each(|(k, v)| {
                keys.insert(k.clone());
                walk(v, keys)
            }),
            serde_json::Value::Array(a) => a.iter().for_each(|v| walk(v, keys)),
            _ => {}
        }
    }
    walk(&shipped, &mut keys);
    for k in keys {
        assert!(
            text.contains(&format!("\"{k}\":")),
            "the schema lacks '{k}'"
        );
    }
}

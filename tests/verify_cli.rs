//! `verify`: the JSON schema documented in README, exit codes and expectations.

mod common;

use serde_json::Value;

fn models() -> Vec<String> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/models");
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .map(|p| format!("models/{}", p.file_name().unwrap().to_string_lossy()))
        .collect();
    v.sort();
    v
}

fn is_pattern(p: &Value, n: u64) -> bool {
    p["failed"].as_array().is_some_and(|f| f.iter().all(|r| r.as_u64().is_some_and(|r| (1..=n).contains(&r))))
        && p["compensable"].is_boolean()
        && p["compensable_unlimited"].is_boolean()
        && p["acai"].is_f64()
        && p["rank"].as_u64().is_some_and(|r| r <= 4)
        && (p["min_thrust_to_weight"].is_null()
            || (p["min_thrust_to_weight"]["exact"].is_string() && p["min_thrust_to_weight"]["value"].is_f64()))
}

#[test]
fn json_report_follows_the_schema_for_every_shipped_model() {
    let all = models();
    assert!(all.len() >= 6, "models/ ships the six airframes of the issue");
    for m in all {
        let r = common::verify_json(&[&m]);
        let a = &r["airframe"];
        let n = a["rotors"].as_u64().unwrap();
        assert!(a["name"].is_string() && a["arrangement"].as_str().unwrap().len() as u64 == n, "{m}");
        assert!(a["resolved_from"].is_null() || a["resolved_from"].is_string(), "{m}");
        let f = &r["failures"];
        let k = f["max_failures"].as_u64().unwrap();
        assert_eq!(k, n - 4, "{m}: default max failures");
        let patterns = f["patterns"].as_array().unwrap();
        assert!(patterns.iter().all(|p| is_pattern(p, n)), "{m}");
        let total: u64 = (0..=k).map(|i| f["counts"][i.to_string()].as_u64().unwrap()).sum();
        assert_eq!(total as usize, patterns.iter().filter(|p| p["compensable"] == true).count(), "{m}: counts");
        assert!(f["minimal_uncompensable"].as_array().unwrap().iter().all(|s| s.is_array()), "{m}");
        // a pattern is compensable exactly when its ACAI is positive
        for p in patterns {
            assert_eq!(p["compensable"].as_bool().unwrap(), p["acai"].as_f64().unwrap() > 0.0, "{m} {}", p["failed"]);
        }
    }
}

#[test]
fn exit_codes_follow_stated_expectations() {
    let ok = common::rotorproof(&["verify", "models/octo-nnppnnpp.json"]);
    assert_eq!(ok.status.code(), Some(0), "{}", common::stderr(&ok));
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/models/octo-nnppnnpp.json")).unwrap();
    let mut model: Value = serde_json::from_str(&text).unwrap();
    model["expect"] = serde_json::json!({ "compensable_counts": { "2": 28 } });
    let path = std::env::temp_dir().join(format!("rotorproof-expect-{}.json", std::process::id()));
    std::fs::write(&path, model.to_string()).unwrap();
    let out = common::rotorproof(&["verify", path.to_str().unwrap()]);
    let _ = std::fs::remove_file(&path);
    assert_eq!(out.status.code(), Some(1));
    assert!(common::stdout(&out).contains("EXPECTATION FAILED: expected 28 compensable patterns with 2 failed rotors, found 24"));
}

#[test]
fn aliases_are_announced_and_literal_names_are_not() {
    let out = common::rotorproof(&["verify", "octo", "NNPPNPP"]);
    assert!(common::stdout(&out).contains("note: 'NNPPNPP' resolved to NNPPNNPP"));
    let out = common::rotorproof(&["verify", "octo", "NNPPNNPP"]);
    assert!(!common::stdout(&out).contains("resolved"));
    for (arr, to) in [("NPNNPNNP", "NPNPNPNP")] {
        let r = common::verify_json(&["octo", arr]);
        assert_eq!(r["airframe"]["arrangement"], to);
        assert_eq!(r["airframe"]["resolved_from"], arr);
    }
    let r = common::verify_json(&["hexa", "NPNNP"]);
    assert_eq!(r["airframe"]["arrangement"], "NPNPNP");
}

#[test]
fn dot_export_writes_the_lattice() {
    let path = std::env::temp_dir().join(format!("rotorproof-lattice-{}.dot", std::process::id()));
    let out = common::rotorproof(&["verify", "hexa", "NNPPNP", "--dot", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    let dot = std::fs::read_to_string(&path).unwrap();
    let _ = std::fs::remove_file(&path);
    assert!(dot.starts_with("digraph failures"));
    // 1 + 6 + 15 patterns up to two failures, each a node
    assert_eq!(dot.matches("[label=\"{").count(), 22);
    assert!(dot.contains("label=\"{1,4}\", fillcolor=palegreen"));
    assert!(dot.contains("label=\"{2}\", fillcolor=lightpink"));
}

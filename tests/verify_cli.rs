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

fn is_exact_string_matrix(m: &Value, rows: usize) -> bool {
    m.as_array().is_some_and(|r| r.len() == rows && r.iter().all(|row| row.as_array().is_some_and(|c| c.len() == rows && c.iter().all(Value::is_string))))
}

fn is_float_matrix(m: &Value, rows: usize) -> bool {
    m.as_array().is_some_and(|r| r.len() == rows && r.iter().all(|row| row.as_array().is_some_and(|c| c.len() == rows && c.iter().all(Value::is_f64))))
}

fn is_angle(a: &Value) -> bool {
    a["radians"].is_f64()
        && a["half_tan"].as_str().is_some_and(|t| t.parse::<f64>().is_ok() || t.contains('/'))
        && a["exact"].is_boolean()
}

/// One entry of the `conditions` array (README schema).
fn is_condition(c: &Value) -> bool {
    let names = ["A1_minimum_phase", "A2_stabilizable", "A2_detectable", "A3_full_rank", "A4_minors_nonzero"];
    let signs = c["kp_minor_signs"].as_str().unwrap_or("");
    c["name"].is_string()
        && ["hover", "vertical_climb", "cruise_x", "cruise_y", "fixed_attitude"].contains(&c["kind"].as_str().unwrap_or(""))
        && ["phi", "theta", "psi"].iter().all(|k| is_angle(&c["operating_point"]["angles"][k]))
        && c["operating_point"]["velocity"]["exact"].as_array().is_some_and(|v| v.len() == 3)
        && c["interactor_diagonal"].is_boolean()
        && is_exact_string_matrix(&c["interactor"], 4)
        && is_exact_string_matrix(&c["kp"]["exact"], 4)
        && is_float_matrix(&c["kp"]["value"], 4)
        && signs.len() == 4
        && signs.chars().all(|x| "+-0".contains(x))
        && c["assumptions"].as_object().is_some_and(|a| a.len() == names.len() && names.iter().all(|n| a[*n].is_boolean()))
}

/// The envelope the issue asks every shipped model to carry.
fn covers_the_issue_envelope(conds: &[Value]) -> bool {
    let kind = |k: &str| conds.iter().filter(|c| c["kind"] == k).collect::<Vec<_>>();
    let psi = |c: &&Value| c["operating_point"]["angles"]["psi"]["radians"].as_f64().unwrap_or(0.0).to_degrees();
    let speed = |c: &&Value| c["operating_point"]["velocity"]["value"][0].as_f64().unwrap_or(0.0);
    let hovers = kind("hover");
    let cruise = kind("cruise_x");
    hovers.iter().any(|c| psi(c) == 0.0)
        && hovers.iter().any(|c| (psi(c) - 30.0).abs() < 0.1)
        && !kind("vertical_climb").is_empty()
        && cruise.iter().any(|c| (speed(c) - 4.0).abs() < 0.1)
        && cruise.iter().any(|c| (speed(c) - 12.0).abs() < 0.1)
        && !kind("cruise_y").is_empty()
        && !kind("fixed_attitude").is_empty()
}

#[test]
fn json_conditions_follow_the_schema_for_every_shipped_model() {
    for m in models() {
        let r = common::verify_json(&[&m]);
        let conds = r["conditions"].as_array().unwrap_or_else(|| panic!("{m}: conditions array"));
        assert!(conds.iter().all(is_condition), "{m}: {}", serde_json::to_string_pretty(&r["conditions"]).unwrap());
        assert!(covers_the_issue_envelope(conds), "{m}: envelope");
        for c in conds {
            let name = c["name"].as_str().unwrap();
            // Every shipped airframe meets the design conditions with the dissertation's signs.
            assert_eq!(c["kp_minor_signs"], "+---", "{m} {name}");
            assert!(c["assumptions"].as_object().unwrap().values().all(|v| v == true), "{m} {name}");
            // Hover and climb have the diagonal interactor (4.10); tilted conditions do not.
            let level = c["kind"] == "hover" || c["kind"] == "vertical_climb";
            assert_eq!(c["interactor_diagonal"], level, "{m} {name}");
            // Through C_a and the distributor the plant is the same: C_a·C_d = I.
            let d = &c["distributor"];
            assert!(d["right_inverse"] == true && d["same_interactor"] == true && d["kp_minor_signs"] == "+---", "{m} {name}");
            // The nominal controller (6.13) makes the closed loop exactly ξ_m⁻¹; D_s carries
            // the signs of Δ_k/Δ_{k-1}, and k_f* is zero at a trim (no offset to reject).
            let n = &c["nominal"];
            assert_eq!(n["closed_loop_is_reference_model"], true, "{m} {name}");
            assert_eq!(n["ds_signs"], "+-++", "{m} {name}");
            assert!(n["kf"].as_array().unwrap().iter().all(|k| k == "0"), "{m} {name}");
        }
        let comp = &r["compensation"];
        assert_eq!(comp["uniform_diagonal"], true, "{m}");
        assert_eq!(comp["conditions"].as_array().map(Vec::len), Some(conds.len()), "{m}");
        assert!(comp["conditions"].as_array().unwrap().iter().all(|c| c["kpc_minor_signs"] == "+---"), "{m}");
    }
}

#[test]
fn verify_prints_each_condition_with_its_verdicts() {
    let out = common::rotorproof(&["verify", "models/quad-x.json"]);
    let text = common::stdout(&out);
    assert_eq!(out.status.code(), Some(0));
    assert!(text.contains("MRAC design conditions at the envelope's operating conditions"));
    assert!(text.contains("ξ_m = diag((s+1)^2, (s+1)^4, (s+1)^4, (s+1)^2) (diagonal)"));
    assert!(text.contains("ξ_m (not diagonal) ="));
    assert!(text.contains("minor signs +---; (A1) minimum phase yes; (A2) stabilizable yes, detectable yes; (A3) full rank yes; (A4) minors nonzero yes"));
    assert!(text.contains("note: psi = 30° taken as 2·atan("));
    assert!(text.contains("one diagonal ξ_m at every condition: yes (diag((s+1)^4, (s+1)^4, (s+1)^4, (s+1)^2))"));
    // The failure analysis above it is unchanged.
    assert!(text.contains("compensable patterns by number of failed rotors:"));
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
fn envelope_expectations_set_the_exit_code() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/models/quad-x.json")).unwrap();
    let mut model: Value = serde_json::from_str(&text).unwrap();
    model["envelope"]["conditions"] = serde_json::json!([{ "kind": "hover" }, { "kind": "hover", "psi_deg": 90 }]);
    model["envelope"]["expect"] = serde_json::json!({ "kp_minor_signs": "+---", "assumptions_hold": true });
    let path = std::env::temp_dir().join(format!("rotorproof-envelope-expect-{}.json", std::process::id()));
    std::fs::write(&path, model.to_string()).unwrap();
    let out = common::rotorproof(&["verify", path.to_str().unwrap()]);
    let _ = std::fs::remove_file(&path);
    assert_eq!(out.status.code(), Some(1));
    let text = common::stdout(&out);
    assert!(text.contains("EXPECTATION FAILED: expected K_p minor signs +--- at 'hover psi=90°', found +0--"), "{text}");
    assert!(text.contains("EXPECTATION FAILED: expected (A1)-(A4) to hold at 'hover psi=90°', found A4_minors_nonzero fail"));
    assert!(!text.contains("at 'hover',"));
}

#[test]
fn aliases_are_announced_and_literal_names_are_not() {
    let out = common::rotorproof(&["verify", "octo", "NNPPNPP"]);
    assert!(common::stdout(&out).contains("note: 'NNPPNPP' resolved to NNPPNNPP"));
    let out = common::rotorproof(&["verify", "octo", "NNPPNNPP"]);
    assert!(!common::stdout(&out).contains("resolved"));
    let r = common::verify_json(&["octo", "NPNNPNNP"]);
    assert_eq!(r["airframe"]["arrangement"], "NPNPNPNP");
    assert_eq!(r["airframe"]["resolved_from"], "NPNNPNNP");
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

/// The drag law is a model option: per mass, the same cruise speed needs a
/// different tilt (tan θ = c_t·v/(m·g) instead of c_t·v/g), and the trim speed
/// analysed still matches the request to the stated approximation.
#[test]
fn drag_law_is_a_model_option() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/models/quad-x.json")).unwrap();
    let cruise = |law: &str| {
        let mut model: Value = serde_json::from_str(&text).unwrap();
        model["drag"]["law"] = law.into();
        let path = std::env::temp_dir().join(format!("rotorproof-drag-{law}-{}.json", std::process::id()));
        std::fs::write(&path, model.to_string()).unwrap();
        let r = common::verify_json(&[path.to_str().unwrap()]);
        let _ = std::fs::remove_file(&path);
        let c = r["conditions"].as_array().unwrap().iter().find(|c| c["name"] == "cruise_x speed=4").cloned().unwrap();
        let theta = c["operating_point"]["angles"]["theta"]["radians"].as_f64().unwrap();
        let speed = c["operating_point"]["velocity"]["value"][0].as_f64().unwrap();
        (theta, speed)
    };
    let (abs_theta, abs_speed) = cruise("absolute");
    let (pm_theta, pm_speed) = cruise("per_mass");
    assert!((abs_speed - 4.0).abs() < 0.05 && (pm_speed - 4.0).abs() < 0.05, "{abs_speed} {pm_speed}");
    // m = 2: per mass the drag is half as strong, so the tilt is about half.
    assert!((pm_theta.tan() * 2.0 - abs_theta.tan()).abs() < 0.01, "{abs_theta} {pm_theta}");
}

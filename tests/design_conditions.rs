//! Every case of tests/data/conditions.json: one operating condition in a
//! shipped model's envelope, and what `verify --json` derives there.

use crate::common;

use serde_json::Value;

fn model_with(case: &Value, dir: &std::path::Path, i: usize) -> String {
    let base = case["model"].as_str().unwrap_or("models/quad-x.json");
    let text = std::fs::read_to_string(format!("{}/{base}", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let mut model: Value = serde_json::from_str(&text).unwrap();
    for (k, v) in case["set"].as_object().into_iter().flatten() {
        model[k] = v.clone();
    }
    let mut envelope = serde_json::json!({ "conditions": [case["condition"].clone()] });
    for (k, v) in case["envelope"].as_object().into_iter().flatten() {
        envelope[k] = v.clone();
    }
    model["envelope"] = envelope;
    let file = dir.join(format!("condition{i}.json"));
    std::fs::write(&file, model.to_string()).unwrap();
    file.display().to_string()
}

/// The differences between the derived condition `c` and `want`.
fn check(c: &Value, want: &Value) -> Vec<String> {
    let mut bad = Vec::new();
    let mut expect = |ok: bool, what: String| {
        if !ok {
            bad.push(what);
        }
    };
    for key in ["kp_minor_signs", "interactor_diagonal", "feasible"] {
        if !want[key].is_null() {
            expect(
                c[key] == want[key],
                format!("{key}: {} (wanted {})", c[key], want[key]),
            );
        }
    }
    if !want["row_degrees"].is_null() {
        expect(
            c["interactor_row_degrees"] == want["row_degrees"],
            format!("row degrees {}", c["interactor_row_degrees"]),
        );
    }
    for (field, list) in [("interactor", &c["interactor"]), ("kp", &c["kp"]["exact"])] {
        for e in want[field].as_array().into_iter().flatten() {
            let (i, j) = (
                e[0].as_u64().unwrap() as usize,
                e[1].as_u64().unwrap() as usize,
            );
            expect(
                list[i][j] == e[2],
                format!("{field}[{i}][{j}] = {} (wanted {})", list[i][j], e[2]),
            );
        }
    }
    let angles = &c["operating_point"]["angles"];
    for (axis, t) in want["half_tan"].as_object().into_iter().flatten() {
        expect(
            angles[axis]["half_tan"] == *t,
            format!("{axis} half_tan {}", angles[axis]["half_tan"]),
        );
    }
    for (axis, e) in want["exact"].as_object().into_iter().flatten() {
        expect(
            angles[axis]["exact"] == *e,
            format!("{axis} exact {}", angles[axis]["exact"]),
        );
    }
    if !want["velocity"].is_null() {
        let v = &c["operating_point"]["velocity"]["exact"];
        expect(*v == want["velocity"], format!("velocity {v}"));
    }
    let failing: Vec<&str> = want["failing"]
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(Value::as_str)
        .collect();
    for (name, verdict) in c["assumptions"].as_object().into_iter().flatten() {
        expect(
            verdict.as_bool() == Some(!failing.contains(&name.as_str())),
            format!("assumption {name} = {verdict}"),
        );
    }
    // A condition is feasible unless stated; infeasible ones never "hold" and say why.
    let feasible = want["feasible"].as_bool().unwrap_or(true);
    expect(
        c["feasible"] == feasible,
        format!("feasible = {}", c["feasible"]),
    );
    expect(
        c["infeasible_reason"].is_null() == feasible,
        format!("infeasible_reason {}", c["infeasible_reason"]),
    );
    if !feasible {
        expect(
            c["all_assumptions_hold"] == false,
            "all_assumptions_hold at an infeasible trim".into(),
        );
    }
    for (k, v) in want["distributor"].as_object().into_iter().flatten() {
        expect(
            c["distributor"][k] == *v,
            format!("distributor.{k} = {}", c["distributor"][k]),
        );
    }
    bad
}

#[test]
fn every_condition_of_the_table_derives_what_it_states() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/conditions.json"
    ))
    .unwrap();
    let table: Value = serde_json::from_str(&text).unwrap();
    let dir = std::env::temp_dir().join(format!("rotorproof-conditions-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut failures = Vec::new();
    for (i, case) in table["cases"].as_array().unwrap().iter().enumerate() {
        let file = model_with(case, &dir, i);
        let r = common::verify_json(&[&file]);
        let c = &r["conditions"][0];
        let bad = check(c, &case["expect"]);
        if !bad.is_empty() {
            failures.push(format!(
                "{}: {}",
                case["name"].as_str().unwrap(),
                bad.join("; ")
            ));
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        failures.is_empty(),
        "{} case(s) failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

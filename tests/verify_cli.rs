//! `verify`: the JSON schema documented in docs/verify-output.md, exit codes and expectations.

use crate::common;

use rotorproof_field::{Field, OrderedField, Q, Q23};
use serde_json::Value;

fn models() -> Vec<String> {
    common::model_files("models")
}

fn is_pattern(p: &Value, n: u64) -> bool {
    p["failed"].as_array().is_some_and(|f| {
        f.iter()
            .all(|r| r.as_u64().is_some_and(|r| (1..=n).contains(&r)))
    }) && p["compensable"].is_boolean()
        && p["compensable_unlimited"].is_boolean()
        && p["acai"].is_f64()
        && p["rank"].as_u64().is_some_and(|r| r <= 4)
        && (p["min_thrust_to_weight"].is_null()
            || (p["min_thrust_to_weight"]["exact"].is_string()
                && p["min_thrust_to_weight"]["value"].is_f64()))
}

fn is_exact_string_matrix(m: &Value, rows: usize) -> bool {
    m.as_array().is_some_and(|r| {
        r.len() == rows
            && r.iter().all(|row| {
                row.as_array()
                    .is_some_and(|c| c.len() == rows && c.iter().all(Value::is_string))
            })
    })
}

fn is_float_matrix(m: &Value, rows: usize) -> bool {
    m.as_array().is_some_and(|r| {
        r.len() == rows
            && r.iter().all(|row| {
                row.as_array()
                    .is_some_and(|c| c.len() == rows && c.iter().all(Value::is_f64))
            })
    })
}

fn is_angle(a: &Value) -> bool {
    a["radians"].is_f64()
        && a["half_tan"]
            .as_str()
            .is_some_and(|t| t.parse::<f64>().is_ok() || t.contains('/'))
        && a["exact"].is_boolean()
}

/// One entry of the `conditions` array (docs/verify-output.md's schema).
fn is_condition(c: &Value) -> bool {
    let names = [
        "A1_minimum_phase",
        "A2_stabilizable",
        "A2_detectable",
        "A3_full_rank",
        "A4_minors_nonzero",
    ];
    let signs = c["kp_minor_signs"].as_str().unwrap_or("");
    c["name"].is_string()
        && [
            "hover",
            "vertical_climb",
            "cruise_x",
            "cruise_y",
            "fixed_attitude",
        ]
        .contains(&c["kind"].as_str().unwrap_or(""))
        && ["phi", "theta", "psi"]
            .iter()
            .all(|k| is_angle(&c["operating_point"]["angles"][k]))
        && c["operating_point"]["velocity"]["exact"]
            .as_array()
            .is_some_and(|v| v.len() == 3)
        && c["interactor_diagonal"].is_boolean()
        && is_exact_string_matrix(&c["interactor"], 4)
        && is_exact_string_matrix(&c["kp"]["exact"], 4)
        && is_float_matrix(&c["kp"]["value"], 4)
        && signs.len() == 4
        && signs.chars().all(|x| "+-0".contains(x))
        && c["assumptions"]
            .as_object()
            .is_some_and(|a| a.len() == names.len() && names.iter().all(|n| a[*n].is_boolean()))
}

/// The envelope the issue asks every shipped model to carry.
fn covers_the_issue_envelope(conds: &[Value]) -> bool {
    let kind = |k: &str| conds.iter().filter(|c| c["kind"] == k).collect::<Vec<_>>();
    let psi = |c: &&Value| {
        c["operating_point"]["angles"]["psi"]["radians"]
            .as_f64()
            .unwrap_or(0.0)
            .to_degrees()
    };
    let speed = |c: &&Value| {
        c["operating_point"]["velocity"]["value"][0]
            .as_f64()
            .unwrap_or(0.0)
    };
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
        let conds = r["conditions"]
            .as_array()
            .unwrap_or_else(|| panic!("{m}: conditions array"));
        assert!(
            conds.iter().all(is_condition),
            "{m}: {}",
            serde_json::to_string_pretty(&r["conditions"]).unwrap()
        );
        assert!(covers_the_issue_envelope(conds), "{m}: envelope");
        for c in conds {
            let name = c["name"].as_str().unwrap();
            // Every shipped airframe meets the design conditions with the dissertation's signs.
            assert_eq!(c["kp_minor_signs"], "+---", "{m} {name}");
            assert!(
                c["assumptions"]
                    .as_object()
                    .unwrap()
                    .values()
                    .all(|v| v == true),
                "{m} {name}"
            );
            // Hover and climb have the diagonal interactor (4.10); tilted conditions do not.
            let level = c["kind"] == "hover" || c["kind"] == "vertical_climb";
            assert_eq!(c["interactor_diagonal"], level, "{m} {name}");
            // Through C_a and the distributor the plant is the same: C_a·C_d = I.
            let d = &c["distributor"];
            assert!(
                d["right_inverse"] == true
                    && d["same_interactor"] == true
                    && d["kp_minor_signs"] == "+---",
                "{m} {name}"
            );
            // The nominal controller (6.13) makes the closed loop exactly ξ_m⁻¹; D_s carries
            // the signs of Δ_k/Δ_{k-1}, and k_f* is zero at a trim (no offset to reject).
            let n = &c["nominal"];
            assert_eq!(n["closed_loop_is_reference_model"], true, "{m} {name}");
            assert_eq!(n["ds_signs"], "+-++", "{m} {name}");
            assert!(
                n["kf"].as_array().unwrap().iter().all(|k| k == "0"),
                "{m} {name}"
            );
            assert_eq!(n["kf_convention"], "moving", "{m} {name}");
            // Every shipped envelope is flyable: the rotors hold each trim.
            assert!(
                c["feasible"] == true
                    && c["infeasible_reason"].is_null()
                    && c["all_assumptions_hold"] == true,
                "{m} {name}"
            );
            let rotors = r["airframe"]["rotors"].as_u64().unwrap() as usize;
            assert_eq!(
                c["trim"]["rotor_thrusts"].as_array().map(Vec::len),
                Some(rotors),
                "{m} {name}"
            );
        }
        let comp = &r["compensation"];
        assert_eq!(comp["uniform_diagonal"], true, "{m}");
        assert_eq!(
            comp["conditions"].as_array().map(Vec::len),
            Some(conds.len()),
            "{m}"
        );
        assert!(
            comp["conditions"]
                .as_array()
                .unwrap()
                .iter()
                .all(|c| c["kpc_minor_signs"] == "+---"),
            "{m}"
        );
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
    assert!(text.contains(
        "minor signs +---; (A1) minimum phase yes; (A2) stabilizable yes, detectable yes;\n    (A3) full rank yes; (A4) minors nonzero yes"
    ));
    assert!(text.contains("note: psi = 30° taken as 2·atan("));
    assert!(text.contains(
        "one diagonal ξ_m at every condition: yes (diag((s+1)^4, (s+1)^4, (s+1)^4, (s+1)^2))"
    ));
    // The failure analysis above it is unchanged.
    assert!(text.contains("compensable patterns by number of failed rotors:"));
}

#[test]
fn json_report_follows_the_schema_for_every_shipped_model() {
    let all = models();
    assert!(
        all.len() >= 6,
        "models/ ships the six airframes of the issue"
    );
    for m in all {
        let r = common::verify_json(&[&m]);
        let a = &r["airframe"];
        let n = a["rotors"].as_u64().unwrap();
        assert!(
            a["name"].is_string() && a["arrangement"].as_str().unwrap().len() as u64 == n,
            "{m}"
        );
        assert!(
            a["resolved_from"].is_null() || a["resolved_from"].is_string(),
            "{m}"
        );
        let f = &r["failures"];
        let k = f["max_failures"].as_u64().unwrap();
        assert_eq!(k, n - 4, "{m}: default max failures");
        let patterns = f["patterns"].as_array().unwrap();
        assert!(patterns.iter().all(|p| is_pattern(p, n)), "{m}");
        let total: u64 = (0..=k)
            .map(|i| f["counts"][i.to_string()].as_u64().unwrap())
            .sum();
        assert_eq!(
            total as usize,
            patterns.iter().filter(|p| p["compensable"] == true).count(),
            "{m}: counts"
        );
        assert!(
            f["minimal_uncompensable"]
                .as_array()
                .unwrap()
                .iter()
                .all(|s| s.is_array()),
            "{m}"
        );
        assert!(r["hovers"] == true && r["hover_failure"].is_null(), "{m}");
        assert!(
            f["tolerates_any"].is_u64()
                && f["closed_under_subsets"].is_boolean()
                && f["longest_safe_sequence"].is_array(),
            "{m}"
        );
        // a pattern is compensable exactly when its ACAI is positive
        for p in patterns {
            assert_eq!(
                p["compensable"].as_bool().unwrap(),
                p["acai"].as_f64().unwrap() > 0.0,
                "{m} {}",
                p["failed"]
            );
        }
    }
}

#[test]
fn exit_codes_follow_stated_expectations() {
    let ok = common::rotorproof(&["verify", "models/octo-nnppnnpp.json"]);
    assert_eq!(ok.status.code(), Some(0), "{}", common::stderr(&ok));
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/models/octo-nnppnnpp.json"
    ))
    .unwrap();
    let mut model: Value = serde_json::from_str(&text).unwrap();
    model["expect"] = serde_json::json!({ "compensable_counts": { "2": 28 } });
    let path = std::env::temp_dir().join(format!("rotorproof-expect-{}.json", std::process::id()));
    std::fs::write(&path, model.to_string()).unwrap();
    let out = common::rotorproof(&["verify", path.to_str().unwrap()]);
    let _ = std::fs::remove_file(&path);
    assert_eq!(out.status.code(), Some(1));
    // A broken expectation is a diagnostic: on stderr, not among the tables.
    assert!(common::stderr(&out).contains(
        "EXPECTATION FAILED: expected 28 compensable patterns with 2 failed rotors, found 24"
    ));
    assert!(!common::stdout(&out).contains("EXPECTATION FAILED"));
}

#[test]
fn envelope_expectations_set_the_exit_code() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/models/quad-x.json"))
        .unwrap();
    let mut model: Value = serde_json::from_str(&text).unwrap();
    model["envelope"]["conditions"] =
        serde_json::json!([{ "kind": "hover" }, { "kind": "hover", "psi_deg": 90 }]);
    model["envelope"]["expect"] =
        serde_json::json!({ "kp_minor_signs": "+---", "assumptions_hold": true });
    let path = std::env::temp_dir().join(format!(
        "rotorproof-envelope-expect-{}.json",
        std::process::id()
    ));
    std::fs::write(&path, model.to_string()).unwrap();
    let out = common::rotorproof(&["verify", path.to_str().unwrap()]);
    let _ = std::fs::remove_file(&path);
    assert_eq!(out.status.code(), Some(1));
    let text = common::stderr(&out);
    assert!(
        text.contains(
            "EXPECTATION FAILED: expected K_p minor signs +--- at 'hover psi=90°', found +0--"
        ),
        "{text}"
    );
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
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/models/quad-x.json"))
        .unwrap();
    let cruise = |law: &str| {
        let mut model: Value = serde_json::from_str(&text).unwrap();
        model["drag"]["law"] = law.into();
        let path =
            std::env::temp_dir().join(format!("rotorproof-drag-{law}-{}.json", std::process::id()));
        std::fs::write(&path, model.to_string()).unwrap();
        let r = common::verify_json(&[path.to_str().unwrap()]);
        let _ = std::fs::remove_file(&path);
        let c = r["conditions"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["name"] == "cruise_x speed=4")
            .cloned()
            .unwrap();
        let theta = c["operating_point"]["angles"]["theta"]["radians"]
            .as_f64()
            .unwrap();
        let speed = c["operating_point"]["velocity"]["value"][0]
            .as_f64()
            .unwrap();
        (theta, speed)
    };
    let (abs_theta, abs_speed) = cruise("absolute");
    let (pm_theta, pm_speed) = cruise("per_mass");
    assert!(
        (abs_speed - 4.0).abs() < 0.05 && (pm_speed - 4.0).abs() < 0.05,
        "{abs_speed} {pm_speed}"
    );
    // m = 2: per mass the drag is half as strong, so the tilt is about half.
    assert!(
        (pm_theta.tan() * 2.0 - abs_theta.tan()).abs() < 0.01,
        "{abs_theta} {pm_theta}"
    );
}

/// A case of tests/data/verdicts.json: its command line and its airframe as `verify` reads it.
struct VerdictCase {
    args: Vec<String>,
    airframe: rotorproof_airframe::Airframe,
}

fn verdict_case(case: &Value, dir: &std::path::Path, i: usize) -> VerdictCase {
    let flags: Vec<String> = case["flags"]
        .as_array()
        .into_iter()
        .flatten()
        .map(|f| f.as_str().unwrap().to_string())
        .collect();
    let (mut args, mut airframe) = match case["model"].as_str() {
        None => {
            let a: Vec<&str> = case["args"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_str().unwrap())
                .collect();
            (
                a.iter().map(|x| x.to_string()).collect::<Vec<_>>(),
                rotorproof_airframe::builtin(a[0], a[1]).unwrap(),
            )
        }
        Some(base) => {
            let text =
                std::fs::read_to_string(format!("{}/{base}", env!("CARGO_MANIFEST_DIR"))).unwrap();
            let mut model: Value = serde_json::from_str(&text).unwrap();
            for (k, v) in case["set"].as_object().into_iter().flatten() {
                model[k] = v.clone();
            }
            if !case["conditions"].is_null() {
                model["envelope"] = serde_json::json!({ "conditions": case["conditions"] });
            }
            let file = dir.join(format!("verdict{i}.json"));
            std::fs::write(&file, model.to_string()).unwrap();
            (
                vec![file.display().to_string()],
                rotorproof_airframe::parse_model(&model.to_string()).unwrap(),
            )
        }
    };
    if let Some(k) = flags.iter().position(|f| f == "--f-max") {
        let f = Q::parse(&flags[k + 1]).unwrap();
        airframe.set_thrust_range(Some(&f), None).unwrap();
    }
    args.extend(flags);
    VerdictCase { args, airframe }
}

/// The independent decision: is the wrench w strictly inside what the rotors
/// produce? With rank C_a < 4 the set has no interior. For an untilted frame
/// whose uniform thrusts give a level wrench (C_a·1 = (n, 0, 0, 0)), a level
/// w = (F_z, 0, 0, 0) is the image of the uniform thrust F_z/n, inside the
/// open box (0, f_max)ⁿ iff 0 < F_z < n·f_max, and F_z = Σ f_j allows no more.
fn reachable(a: &rotorproof_airframe::Airframe, w: &[Q; 4]) -> bool {
    let ca = a.effectiveness();
    if ca.rank() < 4 {
        return false;
    }
    let n = ca.cols();
    let sums: Vec<Q23> = (0..4)
        .map(|i| (0..n).fold(Q23::zero(), |s, j| s + ca[(i, j)].clone()))
        .collect();
    let level = sums == [Q23::from(n as i64), Q23::zero(), Q23::zero(), Q23::zero()]
        && (0..n).all(|j| ca[(0, j)] == Q23::one());
    assert!(
        level && w[1..].iter().all(Q::is_zero),
        "{}: outside what the test oracle decides",
        a.name
    );
    w[0].is_positive()
        && a.rotors[0]
            .f_max
            .as_ref()
            .is_none_or(|t| w[0] < Q::from(n as i64) * t.clone())
}

fn trim_wrench(c: &Value) -> [Q; 4] {
    let u: Vec<Q> = c["trim"]["u"]["exact"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| Q::parse(x.as_str().unwrap()).unwrap())
        .collect();
    assert_eq!(
        c["trim"]["inputs"],
        serde_json::json!(["F_z", "T_x", "T_y", "T_z"])
    );
    [u[0].clone(), u[1].clone(), u[2].clone(), u[3].clone()]
}

/// Every mismatch between one case's report and the derived verdicts.
fn verdict_mismatches(case: &Value, vc: &VerdictCase) -> Vec<String> {
    let args: Vec<&str> = vc.args.iter().map(String::as_str).collect();
    let text_out = common::rotorproof(&[&["verify"], &args[..]].concat());
    let text = common::stdout(&text_out);
    let r = common::verify_json(&args);
    let a = &vc.airframe;
    let mut bad = Vec::new();
    let mut expect = |ok: bool, what: String| {
        if !ok {
            bad.push(what)
        }
    };
    let weight = a.mass.clone() * a.g.clone();
    let hovers = reachable(a, &[weight, Q::zero(), Q::zero(), Q::zero()]);
    let reasons = &case["reasons"];
    expect(
        r["hovers"] == hovers,
        format!("hovers = {} (derived {hovers})", r["hovers"]),
    );
    let failures = &r["failures"];
    if hovers {
        expect(
            r["hover_failure"].is_null(),
            format!("hover_failure {}", r["hover_failure"]),
        );
        expect(
            failures["tolerates_any"].is_u64() && failures["longest_safe_sequence"].is_array(),
            "lattice facts missing".into(),
        );
        expect(
            failures["closed_under_subsets"].is_boolean(),
            "closed_under_subsets missing".into(),
        );
    } else {
        let line = r["hover_failure"].as_str().unwrap_or("");
        expect(
            line.starts_with("cannot hover: ") && line.ends_with("no failure analysis applies"),
            format!("hover_failure '{line}'"),
        );
        expect(
            text.lines().next() == Some(line),
            format!("first line {:?}", text.lines().next()),
        );
        let want = reasons["hover_failure"].as_str().unwrap_or("");
        expect(
            line.contains(want),
            format!("hover_failure '{line}' lacks '{want}'"),
        );
        for k in [
            "tolerates_any",
            "longest_safe_sequence",
            "closed_under_subsets",
        ] {
            expect(
                failures[k].is_null(),
                format!(
                    "failures.{k} = {} for a frame that cannot hover",
                    failures[k]
                ),
            );
        }
        expect(
            !text.contains("closed under subsets"),
            "a vacuous lattice claim in the text".into(),
        );
        // Fewer rotors produce a subset of the wrenches: nothing is compensable.
        expect(
            failures["counts"]
                .as_object()
                .unwrap()
                .values()
                .all(|c| c == 0),
            format!("counts {}", failures["counts"]),
        );
    }
    let mut all_feasible = true;
    for c in r["conditions"].as_array().unwrap() {
        let name = c["name"].as_str().unwrap();
        let w = trim_wrench(c);
        if c["kind"] == "vertical_climb" {
            // A steady climb: thrust balances weight and drag, F_z = m(g + c_t·ż).
            let zdot = Q::parse(
                c["operating_point"]["velocity"]["exact"][2]
                    .as_str()
                    .unwrap(),
            )
            .unwrap();
            expect(
                w[0] == a.mass.clone() * (a.g.clone() + a.c_t.clone() * zdot),
                format!("{name}: climb trim {}", w[0]),
            );
        }
        let feasible = reachable(a, &w);
        all_feasible &= feasible;
        expect(
            c["feasible"] == feasible,
            format!("{name}: feasible = {} (derived {feasible})", c["feasible"]),
        );
        let reason = c["infeasible_reason"].as_str();
        expect(
            reason.is_none() == feasible,
            format!("{name}: infeasible_reason {:?}", reason),
        );
        if let Some(reason) = reason {
            expect(
                c["all_assumptions_hold"] == false,
                format!("{name}: assumptions hold at an infeasible point"),
            );
            expect(
                text.contains(&format!("INFEASIBLE: condition '{name}': {reason}")),
                format!("{name}: text lacks the INFEASIBLE line"),
            );
            let want = reasons[name].as_str().unwrap_or("");
            expect(
                reason.contains(want),
                format!("{name}: reason '{reason}' lacks '{want}'"),
            );
        }
    }
    // Every reason the case names belongs to a condition found infeasible.
    let infeasible: Vec<&str> = r["conditions"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["feasible"] == false)
        .filter_map(|c| c["name"].as_str())
        .collect();
    for key in reasons
        .as_object()
        .into_iter()
        .flatten()
        .map(|(k, _)| k.as_str())
        .filter(|k| *k != "hover_failure")
    {
        expect(
            infeasible.contains(&key),
            format!("reason given for '{key}', which is not an infeasible condition"),
        );
    }
    let code = if hovers && all_feasible { 0 } else { 1 };
    expect(
        text_out.status.code() == Some(code),
        format!("exit {:?} (derived {code})", text_out.status.code()),
    );
    bad
}

#[test]
fn verdicts_are_honest_about_what_cannot_fly() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/verdicts.json"
    ))
    .unwrap();
    let table: Value = serde_json::from_str(&text).unwrap();
    let dir = std::env::temp_dir().join(format!("rotorproof-verdicts-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut failures = Vec::new();
    for (i, case) in table["cases"].as_array().unwrap().iter().enumerate() {
        let bad = verdict_mismatches(case, &verdict_case(case, &dir, i));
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

/// quad-x with top-level fields replaced, written to a temporary file.
fn quad_x_with(tag: &str, set: Value) -> std::path::PathBuf {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/models/quad-x.json"))
        .unwrap();
    let mut model: Value = serde_json::from_str(&text).unwrap();
    for (k, v) in set.as_object().unwrap() {
        model[k] = v.clone();
    }
    let path = std::env::temp_dir().join(format!("rotorproof-{tag}-{}.json", std::process::id()));
    std::fs::write(&path, model.to_string()).unwrap();
    path
}

/// The model states K_p signs +--- (which `verify` also proves over the hover
/// and cruise families) and (A1)-(A4): neither may pass for conditions the
/// aircraft cannot be in.
#[test]
fn stated_signs_and_proofs_are_not_fooled_by_what_cannot_fly() {
    // Cannot hover: the proof families are no operating conditions, so the stated pattern is not met.
    let path = quad_x_with("weak", serde_json::json!({ "f_max": "4.5" }));
    let out = common::rotorproof(&["verify", path.to_str().unwrap()]);
    let text = common::stdout(&out);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text.starts_with("cannot hover: thrust-to-weight n·f_max/(m·g) = 45/49"),
        "{text}"
    );
    let err = common::stderr(&out);
    assert!(err.contains("EXPECTATION FAILED: expected K_p minor signs +--- not proved over the hover and cruise families: the aircraft cannot hover"), "{err}");
    assert!(err.contains("EXPECTATION FAILED: expected (A1)-(A4) to hold at 'hover', found the trim infeasible (trim thrust F_z = 19.6 N exceeds the 18 N"), "{err}");
    // Hovers, but f_max = 5 cannot hold the 12 m/s cruise: its K_p signs are +--- and the
    // family proof succeeds, yet the condition is infeasible and the run fails.
    let path2 = quad_x_with("cruise-limit", serde_json::json!({ "f_max": "5" }));
    let r = common::verify_json(&[path2.to_str().unwrap()]);
    let out = common::rotorproof(&["verify", path2.to_str().unwrap()]);
    let _ = (std::fs::remove_file(&path), std::fs::remove_file(&path2));
    assert_eq!(out.status.code(), Some(1));
    let cruise = r["conditions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == "cruise_x speed=12")
        .unwrap();
    assert!(
        cruise["kp_minor_signs"] == "+---" && cruise["feasible"] == false,
        "{cruise}"
    );
    let broken: Vec<&str> = r["expectations"]["broken"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_str)
        .collect();
    assert!(
        !broken.iter().any(|b| b.contains("rotorproof prove")),
        "the proof itself holds: {broken:?}"
    );
    let want = "expected (A1)-(A4) to hold at 'cruise_x speed=12', found the trim infeasible (trim thrust F_z = ";
    assert!(
        broken.iter().any(|b| b.starts_with(want)
            && b.ends_with("exceeds the 20 N the rotors can give at f_max)")),
        "{broken:?}"
    );
    assert!(common::stdout(&out).contains("(A1)-(A4) hold at every condition: NO"));
}

/// `--kf-convention text` reports k_f* for the text's f_o = f(x_o, u_o): the
/// same as the moving nominal where the trim is at rest, not where it moves.
#[test]
fn kf_convention_is_an_option() {
    let moving = common::verify_json(&["models/quad-x.json"]);
    let text = common::verify_json(&["models/quad-x.json", "--kf-convention", "text"]);
    let (m, t) = (
        moving["conditions"].as_array().unwrap(),
        text["conditions"].as_array().unwrap(),
    );
    for (a, b) in m.iter().zip(t) {
        assert_eq!(b["nominal"]["kf_convention"], "text");
        let at_rest = a["operating_point"]["velocity"]["exact"]
            .as_array()
            .unwrap()
            .iter()
            .all(|v| v == "0");
        assert_eq!(
            a["nominal"]["kf"] == b["nominal"]["kf"],
            at_rest,
            "{}: {} vs {}",
            a["name"],
            a["nominal"]["kf"],
            b["nominal"]["kf"]
        );
    }
    let out = common::rotorproof(&["verify", "models/quad-x.json", "--kf-convention", "fixed"]);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(common::stderr(&out).lines().count(), 1);
    assert!(common::stderr(&out).contains("--kf-convention: 'fixed' is not 'moving' or 'text'"));
}

/// Where G(s) loses rank (the descent whose trim thrust is exactly 0: tilting
/// gives no lateral force), the error names the output, not a 0-based row.
#[test]
fn rank_error_names_the_output() {
    let path = quad_x_with(
        "rank",
        serde_json::json!({ "envelope": { "conditions": [{ "kind": "vertical_climb", "zdot": "-39.2" }] } }),
    );
    let r = common::verify_json(&[path.to_str().unwrap()]);
    let _ = std::fs::remove_file(&path);
    let c = &r["conditions"][0];
    let e = c["interactor_error"].as_str().unwrap();
    assert!(
        e.starts_with("G(s) is not full rank: output y_E depends on z_E"),
        "{e}"
    );
    assert!(!e.contains("row"), "{e}");
    assert_eq!(c["feasible"], false);
}

#[cfg(unix)]
#[test]
fn a_non_utf8_argument_is_a_usage_error_not_a_panic() {
    use std::os::unix::ffi::OsStrExt;
    let bad = std::ffi::OsStr::from_bytes(b"\xff");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_rotorproof"))
        .arg("verify")
        .arg(bad)
        .output()
        .expect("runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("not valid UTF-8") && !err.contains("panicked"),
        "{err}"
    );
}

/// `--jobs` changes the threads, never the output: the parallel loops collect
/// in their sequential order and the filter's counters count decisions.
#[test]
fn output_does_not_depend_on_jobs() {
    let run = |args: &[&str]| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_rotorproof"))
            .args(args)
            .output()
            .expect("runs");
        (out.status.code(), out.stdout)
    };
    let model = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/models/bench/irregular-10.json"
    );
    for args in [
        vec!["verify", model, "--max-failures", "3", "--json"],
        vec!["verify", "octo", "NNPPNNPP"],
        vec!["search", "hexa", "--max-failures", "2", "--json"],
    ] {
        let one = run(&[&["--jobs", "1"], &args[..]].concat());
        let two = run(&[&["-j", "3"], &args[..]].concat());
        assert_eq!(one.0, Some(0), "{args:?}");
        assert!(
            one == two,
            "{args:?}: output differs between --jobs 1 and 3"
        );
    }
    let (code, _) = run(&["--jobs", "0", "verify", "quad", "X"]);
    assert_eq!(code, Some(2));
}

/// The JSON says how the decisions were made, and they add up.
#[test]
fn stats_count_the_filter_and_monotonicity() {
    let r = common::verify_json(&["octo", "NNPPNNPP", "--max-failures", "4"]);
    let s = &r["stats"];
    let patterns = r["failures"]["patterns"].as_array().unwrap();
    let by_subset = patterns
        .iter()
        .filter(|p| !p["by_subset"].is_null())
        .count();
    assert_eq!(s["by_subset"].as_u64().unwrap() as usize, by_subset);
    assert!(by_subset > 0 && s["filtered"].as_u64().unwrap() > 0);
    for p in patterns.iter().filter(|p| !p["by_subset"].is_null()) {
        assert_eq!(p["compensable"], false);
        assert_eq!(p["compensable_unlimited"], false);
        let sub = &p["by_subset"];
        let sub_p = patterns.iter().find(|q| q["failed"] == *sub).unwrap();
        assert_eq!(sub_p["compensable_unlimited"], false, "{sub}");
    }
}

//! The failure-policy table of docs/flight-stacks.md, regenerated from `verify --policy` (the
//! block between the `policy-table` markers; ROTORPROOF_BLESS=1 rewrites it,
//! refused under CI), and every configuration a policy leaves checked
//! against a hand-built model of it: the failed rotor (and, stopping, its
//! opposite) deleted from the model file, or the opposite given
//! f_min = −FRAC·f_max, then decided by plain `verify`: the same verdicts
//! and authority (ACAI), and the same thresholds. Thresholds scale
//! with the rotor count n of n·f_max/(m·g), so a model with fewer rotors
//! states them ×(its n)/(the frame's n).

use crate::common;

use serde_json::{Value, json};

/// Every threshold is independent of f_max (the ranges scale together); a
/// limit is set so that the reversing policy has a −FRAC·f_max.
const F_MAX: &str = "10";
const FRACTION: &str = "0.4";
const POLICIES: [(&str, &str); 3] = [
    ("none", ""),
    ("CA_FAILURE_MODE 1: stop the opposite", "px4-stop-opposite"),
    (
        "CA_FAILURE_MODE 2: reverse the opposite (0.4)",
        "px4-reverse-opposite:0.4",
    ),
];

fn frames() -> Vec<(String, String)> {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/policy_frames.txt"
    ))
    .expect("the frame list");
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let (label, model) = l.split_once('|').expect("label | model");
            (label.trim().to_string(), model.trim().to_string())
        })
        .collect()
}

fn verify(model: &str, policy: &str) -> Value {
    let mut args = vec![model, "--max-failures", "1", "--f-max", F_MAX];
    if !policy.is_empty() {
        args.extend(["--policy", policy]);
    }
    common::verify_json(&args)
}

/// (compensable at some size, its threshold as exact text and value) of a verdict.
fn threshold(v: &Value) -> Option<(String, f64)> {
    let t = &v["min_thrust_to_weight"];
    (v["compensable_unlimited"] != false && !t.is_null()).then(|| {
        (
            t["exact"].as_str().unwrap().to_string(),
            t["value"].as_f64().unwrap(),
        )
    })
}

/// The single failures' verdicts (full, yaw free) of a row, `None` where the
/// policy does not apply.
fn singles(doc: &Value, policy: &str) -> Vec<Option<[Value; 2]>> {
    if policy.is_empty() {
        let of = |section: &Value| -> Vec<Value> {
            section["patterns"]
                .as_array()
                .unwrap()
                .iter()
                .filter(|p| p["failed"].as_array().unwrap().len() == 1)
                .cloned()
                .collect()
        };
        let full = of(&doc["failures"]);
        let free = of(&doc["yaw_free"]);
        return full
            .into_iter()
            .zip(free)
            .map(|(f, y)| Some([f, y]))
            .collect();
    }
    doc["policy"]["cases"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            (!c["full"].is_null()).then(|| {
                let with_unlimited = |v: &Value| {
                    let mut v = v.clone();
                    v["compensable_unlimited"] = json!(!v["min_thrust_to_weight"].is_null());
                    v
                };
                [with_unlimited(&c["full"]), with_unlimited(&c["yaw_free"])]
            })
        })
        .collect()
}

/// "6 of 6 above 3/2 (≈ 1.5000)", "4 of 6 above 2; 2 never", "0 of 6".
fn cell(cases: &[Option<[Value; 2]>], which: usize) -> String {
    let n = cases.len();
    let mut worst: Option<(String, f64)> = None;
    let (mut recovered, mut never, mut no_opposite) = (0, 0, 0);
    for c in cases {
        match c.as_ref().map(|c| threshold(&c[which])) {
            None => no_opposite += 1,
            Some(None) => never += 1,
            Some(Some(t)) => {
                recovered += 1;
                if worst.as_ref().is_none_or(|w| t.1 > w.1) {
                    worst = Some(t);
                }
            }
        }
    }
    let mut s = format!("{recovered} of {n}");
    if let Some((exact, value)) = worst {
        s += &format!(" above T/W {exact} (≈ {value:.4})");
    }
    if never > 0 {
        s += &format!("; {never} never");
    }
    if no_opposite > 0 {
        s += &format!("; {no_opposite} without an opposite");
    }
    s
}

fn table() -> String {
    let mut s = String::from(
        "| frame (model) | policy | single failures recovered in full | with yaw given up |\n|---|---|---|---|\n",
    );
    for (label, model) in frames() {
        for (i, (name, policy)) in POLICIES.iter().enumerate() {
            let cases = singles(&verify(&model, policy), policy);
            let frame = if i == 0 {
                format!("{label} (`{model}`)")
            } else {
                String::new()
            };
            s += &format!(
                "| {frame} | {name} | {} | {} |\n",
                cell(&cases, 0),
                cell(&cases, 1)
            );
        }
    }
    s
}

const BEGIN: &str = "<!-- policy-table: generated by tests/policies.rs -->\n";
const END: &str = "<!-- /policy-table -->";

#[test]
fn policy_table_is_computed() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/flight-stacks.md");
    let page = std::fs::read_to_string(path).unwrap();
    let start = page
        .find(BEGIN)
        .expect("docs/flight-stacks.md has the policy-table block")
        + BEGIN.len();
    let end = start + page[start..].find(END).expect("the block ends");
    let want = table();
    if std::env::var_os("ROTORPROOF_BLESS").is_some() {
        assert!(
            std::env::var_os("CI").is_none(),
            "ROTORPROOF_BLESS is refused under CI"
        );
        std::fs::write(path, format!("{}{want}{}", &page[..start], &page[end..])).unwrap();
        return;
    }
    assert_eq!(
        page[start..end],
        want,
        "docs/flight-stacks.md's policy table is stale: run ROTORPROOF_BLESS=1 cargo test --release --test main policies"
    );
}

/// The model file of the configuration: rotors `removed` (from 1) deleted,
/// rotor `reversed` (from 1) given f_min = −FRAC·F_MAX; no expectations.
fn hand_built(model: &str, removed: &[usize], reversed: Option<usize>) -> Value {
    let text = std::fs::read_to_string(format!("{}/{model}", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let mut m: Value = serde_json::from_str(&text).unwrap();
    let obj = m.as_object_mut().unwrap();
    for key in [
        "expect",
        "envelope",
        "testing_order",
        "distributor",
        "arrangement_name",
    ] {
        obj.remove(key);
    }
    let keep = |j: usize| !removed.contains(&(j + 1));
    let spins: String = obj["spins"]
        .as_str()
        .unwrap()
        .chars()
        .enumerate()
        .filter(|(j, _)| keep(*j))
        .map(|(_, c)| c)
        .collect();
    let rotors: Vec<Value> = obj["frame"]["explicit"]
        .as_array()
        .expect("an explicit frame")
        .iter()
        .enumerate()
        .filter(|(j, _)| keep(*j))
        .map(|(_, r)| r.clone())
        .collect();
    if let Some(c_m) = obj["c_m"].as_array() {
        let c_m: Vec<Value> = c_m
            .iter()
            .enumerate()
            .filter(|(j, _)| keep(*j))
            .map(|(_, c)| c.clone())
            .collect();
        obj.insert("c_m".into(), json!(c_m));
    }
    obj.insert("spins".into(), json!(spins));
    obj.insert("frame".into(), json!({ "explicit": rotors }));
    obj.insert("f_max".into(), json!(F_MAX));
    if let Some(r) = reversed {
        let lows: Vec<Value> = (0..spins.len() + removed.len())
            .filter(|&j| keep(j))
            .map(|j| json!(if j + 1 == r { "-4" } else { "0" }))
            .collect();
        obj.insert("f_min".into(), json!(lows));
    }
    m
}

/// The empty pattern of a plain verify of `model`: (full, yaw free).
fn intact(model: &Value) -> [Value; 2] {
    let dir = std::env::temp_dir().join(format!("rotorproof-policies-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(format!("{:x}.json", fxhash(&model.to_string())));
    std::fs::write(&file, model.to_string()).unwrap();
    let doc = common::verify_json(&[file.to_str().unwrap(), "--max-failures", "0"]);
    [
        doc["failures"]["patterns"][0].clone(),
        doc["yaw_free"]["patterns"][0].clone(),
    ]
}

fn fxhash(s: &str) -> u64 {
    s.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3)
    })
}

#[test]
fn every_configuration_matches_a_hand_built_model() {
    assert_eq!(FRACTION, "0.4", "hand_built writes -4 = -0.4·10");
    let mut checked = 0;
    for (_, model) in frames() {
        for (_, policy) in POLICIES.iter().filter(|(_, p)| !p.is_empty()) {
            let doc = verify(&model, policy);
            let n = doc["airframe"]["rotors"].as_u64().unwrap() as f64;
            for case in doc["policy"]["cases"].as_array().unwrap() {
                let Some(opposite) = case["opposite"].as_u64() else {
                    assert!(
                        case["full"].is_null() && case["reason"].is_string(),
                        "{case}"
                    );
                    continue;
                };
                let failed = case["failed"].as_u64().unwrap() as usize;
                let opposite = opposite as usize;
                let (removed, reversed) = if policy.starts_with("px4-stop") {
                    (vec![failed, opposite], None)
                } else {
                    (vec![failed], Some(opposite))
                };
                let built = intact(&hand_built(&model, &removed, reversed));
                let left = n - removed.len() as f64;
                for (want, got) in [(&case["full"], &built[0]), (&case["yaw_free"], &built[1])] {
                    assert_eq!(
                        want["compensable"], got["compensable"],
                        "{model} {policy} {failed}: {got}"
                    );
                    // The same wrenches and ranges: the same authority.
                    let acai = |v: &Value| v["acai"].as_f64().unwrap();
                    let (a, b) = (acai(want), acai(got));
                    assert!(
                        (a - b).abs() <= 1e-9 * (1.0 + a.abs()),
                        "{model} {policy} {failed}: ACAI {a} vs {b}"
                    );
                    let t = |v: &Value| v["min_thrust_to_weight"]["value"].as_f64();
                    match (t(want), t(got)) {
                        (Some(a), Some(b)) => assert!(
                            (a - b * n / left).abs() <= 1e-9 * a,
                            "{model} {policy} {failed}: {a} vs {b}·{n}/{left}"
                        ),
                        (None, None) => {}
                        other => panic!("{model} {policy} {failed}: thresholds {other:?}"),
                    }
                }
                checked += 1;
            }
        }
    }
    assert!(checked >= 40, "{checked} configurations checked");
}

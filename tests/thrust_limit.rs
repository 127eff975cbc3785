//! Lowering the thrust limit removes compensable double failures, at exactly
//! the thresholds `verify` reports: at the threshold the hover wrench is on the
//! boundary (ACAI exactly 0, not compensable), just above it inside, just below outside.

use crate::common;

use rotorproof_field::Q;
use serde_json::Value;

fn pattern<'a>(report: &'a Value, failed: &Value) -> &'a Value {
    report["failures"]["patterns"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| &p["failed"] == failed)
        .unwrap()
}

#[test]
fn thresholds_are_exact_and_limits_remove_double_failures() {
    let free = common::verify_json(&["hexa", "NNPPNP"]);
    let weight_per_rotor = Q::parse("2").unwrap() * Q::parse("9.8").unwrap() / Q::from(6);
    let doubles: Vec<&Value> = free["failures"]["patterns"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| p["failed"].as_array().unwrap().len() == 2 && p["compensable"] == true)
        .collect();
    assert!(!doubles.is_empty());
    let mut smallest: Option<Q> = None;
    for p in &doubles {
        let ttw = Q::parse(p["min_thrust_to_weight"]["exact"].as_str().unwrap())
            .expect("rational threshold here");
        let limit = ttw.clone() * weight_per_rotor.clone();
        println!(
            "{}: compensable iff n·f_max/(m·g) > {ttw}, i.e. f_max > {limit} N",
            p["failed"]
        );
        for (scale, compensable, sign) in [
            (Q::from(1), false, 0.0),
            (Q::new(1001, 1000), true, 1.0),
            (Q::new(999, 1000), false, -1.0),
        ] {
            let f = (limit.clone() * scale).to_string();
            let r = common::verify_json(&["hexa", "NNPPNP", "--f-max", &f]);
            let v = pattern(&r, &p["failed"]);
            assert_eq!(
                v["compensable"], compensable,
                "{} at f_max = {f}",
                p["failed"]
            );
            let acai = v["acai"].as_f64().unwrap();
            if sign == 0.0 {
                assert_eq!(acai, 0.0, "exactly on the boundary at f_max = {f}");
            } else {
                assert_eq!(acai.signum(), sign, "ACAI sign at f_max = {f}");
            }
        }
        smallest = Some(smallest.map_or(limit.clone(), |s: Q| s.min(limit)));
    }
    let below = (smallest.unwrap() * Q::new(99, 100)).to_string();
    let r = common::verify_json(&["hexa", "NNPPNP", "--f-max", &below]);
    let doubles_left = common::compensable_sets(&r)
        .iter()
        .filter(|s| s.len() == 2)
        .count();
    println!(
        "f_max = {below} N: {doubles_left} compensable double failures (of {} without a limit)",
        doubles.len()
    );
    assert_eq!(doubles_left, 0);
    assert!(
        common::compensable_sets(&r).contains(&vec![]),
        "no failure is still compensable"
    );
}

/// The hover threshold is where `verify` stops claiming anything: at it the
/// aircraft cannot hover (exit 1, the "cannot hover" line, no lattice facts);
/// just above it hovers and the failure analysis applies.
#[test]
fn below_the_hover_threshold_no_failure_analysis_is_claimed() {
    let free = common::verify_json(&["hexa", "NNPPNP"]);
    let ttw = Q::parse(
        pattern(&free, &serde_json::json!([]))["min_thrust_to_weight"]["exact"]
            .as_str()
            .unwrap(),
    )
    .unwrap();
    let limit = ttw * Q::parse("2").unwrap() * Q::parse("9.8").unwrap() / Q::from(6);
    for (scale, hovers) in [
        (Q::from(1), false),
        (Q::new(999, 1000), false),
        (Q::new(1001, 1000), true),
    ] {
        let f = (limit.clone() * scale).to_string();
        let out = common::rotorproof(&["verify", "hexa", "NNPPNP", "--f-max", &f]);
        let first = common::stdout(&out)
            .lines()
            .next()
            .unwrap_or("")
            .to_string();
        let r = common::verify_json(&["hexa", "NNPPNP", "--f-max", &f]);
        assert_eq!(r["hovers"], hovers, "f_max = {f}");
        assert_eq!(
            first.starts_with("cannot hover: thrust-to-weight"),
            !hovers,
            "f_max = {f}: {first}"
        );
        assert_eq!(
            r["failures"]["tolerates_any"].is_null(),
            !hovers,
            "f_max = {f}"
        );
        if !hovers {
            assert_eq!(out.status.code(), Some(1), "f_max = {f}");
        }
    }
}

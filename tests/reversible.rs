//! `verify --reversible`: the threshold it prints is exact. For the
//! alternating hexarotor with reverse fraction 2/5 (PX4's CA_REV_THR_FRAC
//! idea), every single failure is non-compensable with motors a thousandth
//! below or exactly at the printed thrust-to-weight and compensable a
//! thousandth above it. (crates/failures/tests/ranges.rs checks the same
//! thresholds against an independent line oracle.)

use crate::common;

use rotorproof_field::Q;

/// `verify hexa NPNPNP --max-failures 1 --reversible 2/5 --f-max F --json`.
fn run(f_max: &Q) -> serde_json::Value {
    let f = f_max.to_string();
    common::verify_json(&[
        "hexa",
        "NPNPNP",
        "--max-failures",
        "1",
        "--reversible",
        "2/5",
        "--f-max",
        &f,
    ])
}

fn compensable(report: &serde_json::Value, failed: &serde_json::Value) -> bool {
    let patterns = report["failures"]["patterns"].as_array().unwrap();
    let p = patterns.iter().find(|p| &p["failed"] == failed).unwrap();
    p["compensable"].as_bool().unwrap()
}

#[test]
fn the_printed_reversible_threshold_separates_the_verdicts() {
    let base = run(&Q::from(10));
    let ranges = base["airframe"]["thrust_ranges"].as_array().unwrap();
    assert!(
        ranges
            .iter()
            .all(|r| r["f_min"] == "-4" && r["f_max"] == "10"),
        "{ranges:?}"
    );
    // n·f_max/(m·g) = T/W, so f_max = T/W · m·g/n = T/W · 19.6/6 for this frame.
    let per_ttw = Q::parse("19.6").unwrap() / Q::from(6);
    let singles: Vec<&serde_json::Value> = base["failures"]["patterns"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| p["failed"].as_array().unwrap().len() == 1)
        .collect();
    assert_eq!(singles.len(), 6);
    let step = Q::new(1, 1000);
    for p in singles {
        let t = Q::parse(p["min_thrust_to_weight"]["exact"].as_str().unwrap()).unwrap();
        for (factor, want) in [
            (Q::from(1) - step.clone(), false),
            (Q::from(1), false),
            (Q::from(1) + step.clone(), true),
        ] {
            let f = t.clone() * factor.clone() * per_ttw.clone();
            assert_eq!(
                compensable(&run(&f), &p["failed"]),
                want,
                "{} at {factor}·{t}",
                p["failed"]
            );
        }
    }
    let any1 = &base["survival"]["any"][1]["min_thrust_to_weight"]["exact"];
    assert_eq!(any1, "3/2", "survive any single failure above T/W 3/2");
    assert_eq!(base["survival"]["survives"], 1);
}

#[test]
fn reversible_needs_a_thrust_limit_and_a_fraction_in_range() {
    let cases = [
        ("--reversible 1/2", "--reversible: rotor 1 has no f_max"),
        ("--f-max 10 --reversible 3/2", "must lie in [0, 1]"),
        ("--f-max 10 --reversible -1", "must lie in [0, 1]"),
    ];
    for (flags, want) in cases {
        let mut args = vec!["verify", "hexa", "NPNPNP"];
        args.extend(flags.split(' '));
        let o = common::rotorproof(&args);
        let err = common::stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.lines().count() == 1 && err.contains(want),
            "{args:?}: {err}"
        );
    }
}

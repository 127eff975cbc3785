//! `rotorproof campaign` end to end on a tiny campaign (10 runs of 2 s on the
//! hexarotor of Fig. 3.2, run 9 a control): campaign.json parses and its
//! statistics are those of its runs, the output is byte-identical for --jobs 1
//! and 2, every worst run's replay command flies it to exactly the recorded
//! metrics, and bad input is one line with exit 2.

mod common;

use serde_json::Value;
use std::path::{Path, PathBuf};

const MODEL: &str = "models/flight/hexa-nnppnp-tw25.json";
const CONTROLLER: &str = "hexa-nnppnp-distributed";

fn tmp(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("rotorproof-campaign-{name}-{}", std::process::id()))
}

/// Every file under `dir`, relative path → bytes, sorted.
fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                let rel = p.strip_prefix(dir).unwrap().display().to_string();
                out.push((rel, std::fs::read(&p).unwrap()));
            }
        }
    }
    out.sort();
    out
}

fn run_campaign(out: &Path, jobs: &str) -> (Option<i32>, String) {
    let o = common::rotorproof(&[
        "campaign",
        MODEL,
        "--controller",
        CONTROLLER,
        "--runs",
        "10",
        "--seed",
        "5",
        "--horizon",
        "2",
        "--out",
        out.to_str().unwrap(),
        "--jobs",
        jobs,
    ]);
    assert_eq!(common::stderr(&o), "", "nothing on stderr when piped");
    (o.status.code(), common::stdout(&o))
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or(f64::INFINITY)
}

/// The group statistics recomputed from the runs.
fn check_group(doc: &Value, name: &str, compensable: bool) {
    let runs: Vec<&Value> = doc["runs"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["verdict"]["compensable"] == compensable)
        .collect();
    let g = &doc["statistics"][name];
    let n = runs.len();
    assert_eq!(g["runs"], n, "{name}");
    let count = |p: &dyn Fn(&Value) -> bool| runs.iter().filter(|r| p(r)).count();
    let bounded = count(&|r| r["adaptive"]["bounded"] == true);
    let stack = count(&|r| r["flight_stack"]["bounded"] == true);
    assert_eq!(
        g["flight_stack_bounded"], stack,
        "{name}.flight_stack_bounded"
    );
    for r in &runs {
        // Before any failure is detected the flight stack flies the baseline unchanged.
        if r["failed"].as_array().unwrap().is_empty() {
            assert_eq!(r["flight_stack"], r["baseline"], "run {}", r["index"]);
        }
    }
    let accepted = count(&|r| r["accepted"] == true);
    let better =
        count(&|r| f(&r["adaptive_error"]["final_error"]) < f(&r["baseline_error"]["final_error"]));
    for (key, k) in [
        ("bounded", bounded),
        ("accepted", accepted),
        ("adaptive_better", better),
    ] {
        assert_eq!(g[key], k, "{name}.{key}");
        let frac = &g[format!("{key}_fraction")];
        if n == 0 {
            assert!(frac.is_null());
        } else {
            assert_eq!(frac.as_f64(), Some(k as f64 / n as f64), "{name}.{key}");
        }
    }
    for r in &runs {
        // Accepted means bounded and every final |e_i| within its bound.
        let bounds = &doc["settings"]["acceptance"]["final_error"];
        let within = ["z_E", "y_E", "x_E", "psi"]
            .iter()
            .all(|o| f(&r["adaptive"]["final_error"][o]) <= f(&bounds[o]));
        assert_eq!(
            r["accepted"] == true,
            r["adaptive"]["bounded"] == true && within
        );
        // The scalar error is the largest output error.
        let max = ["z_E", "y_E", "x_E", "psi"]
            .iter()
            .map(|o| f(&r["adaptive"]["final_error"][o]))
            .fold(0.0, f64::max);
        assert_eq!(f(&r["adaptive_error"]["final_error"]), max);
    }
    let mut ratios: Vec<f64> = runs
        .iter()
        .filter_map(|r| r["final_ratio"].as_f64())
        .collect();
    ratios.sort_by(f64::total_cmp);
    let d = &g["final_ratio"];
    assert_eq!(d["count"], ratios.len());
    assert_eq!(d["excluded"], n - ratios.len());
    assert_eq!(d["min"].as_f64(), ratios.first().copied());
    assert_eq!(d["max"].as_f64(), ratios.last().copied());
    let hist: u64 = d["histogram"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b["count"].as_u64().unwrap())
        .sum();
    assert_eq!(hist as usize, ratios.len());
    if !ratios.is_empty() {
        let q = ["min", "p10", "median", "p90", "max"].map(|k| d[k].as_f64().unwrap());
        assert!(q.is_sorted(), "{q:?}");
    }
}

#[test]
fn a_tiny_campaign_is_consistent_deterministic_and_replayable() {
    let out = tmp("tiny");
    let (code1, text1) = run_campaign(&out, "1");
    let first = files(&out);
    let (code2, text2) = run_campaign(&out, "2");
    assert_eq!((code1, &text1), (code2, &text2));
    assert!(first == files(&out), "--jobs 1 and 2 write the same files");
    let doc: Value =
        serde_json::from_slice(&std::fs::read(out.join("campaign.json")).unwrap()).unwrap();
    let runs = doc["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 10);
    for (i, r) in runs.iter().enumerate() {
        assert_eq!(r["index"], i);
        assert_eq!(r["control"] == true, i == 9, "run 9 is the control");
        assert!(text1.contains("seed") && r["seed"].is_u64());
    }
    check_group(&doc, "compensable", true);
    check_group(&doc, "not_compensable", false);
    for r in runs {
        // The exact verdict's margin agrees with it: compensable iff s* < 1.
        let v = &r["verdict"];
        // (s* is exact; its double may round to 1 from below, never cross it.)
        let s = v["min_scale"].as_f64();
        if v["compensable"] == true {
            assert!(s.is_some_and(|s| s <= 1.0), "{v}");
        } else {
            assert!(s.is_none_or(|s| s >= 1.0), "{v}");
        }
    }
    let margins = doc["statistics"]["by_margin"].as_array().unwrap();
    let binned: u64 = margins.iter().map(|b| b["runs"].as_u64().unwrap()).sum();
    assert_eq!(binned, 10, "every run in one margin bin");
    let all_bounded = runs
        .iter()
        .filter(|r| r["verdict"]["compensable"] == true)
        .all(|r| r["adaptive"]["bounded"] == true);
    assert_eq!(doc["all_compensable_bounded"], all_bounded);
    assert_eq!(code1, Some(if all_bounded { 0 } else { 1 }));
    for name in [
        "histogram.svg",
        "histogram.png",
        "worst/plot.svg",
        "worst/plot.png",
    ] {
        assert!(out.join(name).is_file(), "{name}");
    }
    // Every worst run (both groups) flies again to the metrics the campaign recorded.
    let worst = doc["worst"].as_array().unwrap();
    assert!(!worst.is_empty());
    for w in worst {
        let command = w["command"].as_str().unwrap();
        // simulate's gate judges the failed set as stopped rotors, as the sampler did.
        let control = runs[w["index"].as_u64().unwrap() as usize]["control"] == true;
        assert_eq!(
            command.contains("--allow-noncompensable"),
            control,
            "{command}"
        );
        let args: Vec<&str> = command.split(' ').skip(1).collect();
        assert_eq!(args[..2], ["simulate", MODEL]);
        let o = common::rotorproof(&args);
        assert!(
            o.status.code().is_some_and(|c| c <= 1),
            "{command}: {}",
            common::stderr(&o)
        );
        let dir = args[args.iter().position(|a| *a == "--out").unwrap() + 1];
        let summary: Value =
            serde_json::from_slice(&std::fs::read(Path::new(dir).join("summary.json")).unwrap())
                .unwrap();
        let run = &runs[w["index"].as_u64().unwrap() as usize];
        assert_eq!(summary["adaptive"], run["adaptive"], "{command}");
        assert_eq!(summary["baseline"], run["baseline"], "{command}");
        assert_eq!(summary["accepted"], run["accepted"], "{command}");
    }
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn bad_campaign_input_is_one_line_with_exit_2() {
    let out = tmp("bad");
    let out = out.to_str().unwrap();
    let base = ["campaign", MODEL, "--controller", CONTROLLER, "--out", out];
    for (extra, wanted) in [
        (&["--runs", "0", "--seed", "1"][..], "--runs"),
        (&["--runs", "100001", "--seed", "1"], "--runs"),
        (&["--runs", "2", "--seed", "-1"], "--seed"),
        (&["--runs", "2", "--seed", "18446744073709551616"], "--seed"),
        (
            &["--runs", "2", "--seed", "1", "--horizon", "0"],
            "--horizon",
        ),
        (
            &["--runs", "2", "--seed", "1", "--horizon", "1001"],
            "--horizon",
        ),
        (&["--seed", "1"], "--runs"),
    ] {
        let mut args = base.to_vec();
        args.extend_from_slice(extra);
        let o = common::rotorproof(&args);
        let err = common::stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{extra:?}: {err}");
        assert!(err.contains(wanted), "{extra:?}: {err}");
    }
    for (args, wanted) in [
        (
            &[
                "campaign",
                MODEL,
                "--controller",
                "nope",
                "--runs",
                "2",
                "--seed",
                "1",
                "--out",
                out,
            ][..],
            "--controller: controller crate nope is not linked",
        ),
        (
            &[
                "campaign",
                "models/none.json",
                "--controller",
                CONTROLLER,
                "--runs",
                "2",
                "--seed",
                "1",
                "--out",
                out,
            ],
            "models/none.json",
        ),
    ] {
        let o = common::rotorproof(args);
        let err = common::stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.lines().count() == 1 && err.contains(wanted),
            "{args:?}: {err}"
        );
    }
    assert!(!Path::new(out).exists(), "nothing written for bad input");
}

/// The scenario text of a 3 s hover in which rotor `rotor` fails at 1 s as `failure`.
fn hover_with(rotor: u64, failure: &str) -> String {
    format!(
        r#"{{"name": "rotor {rotor} fails", "model": "{MODEL}", "controller": "{CONTROLLER}",
  "horizon": 3, "plant_step": 0.0005, "record_every": 0.01,
  "reference": [{{"from": 0, "z_E": 0, "y_E": 0, "x_E": 0, "psi": 0}}],
  "failures": [{{"rotor": {rotor}, "time": 1, {failure}}}],
  "acceptance": {{"window": 1, "bound": 100}}}}"#
    )
}

fn flown_verdict(name: &str, scenario: &str) -> Value {
    let dir = tmp(name);
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("scenario.json");
    std::fs::write(&file, scenario).unwrap();
    let out = dir.join("out");
    let o = common::rotorproof(&[
        "simulate",
        MODEL,
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        o.status.code().is_some_and(|c| c <= 1),
        "{}",
        common::stderr(&o)
    );
    let summary: Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    summary["verdict"].clone()
}

/// A rotor whose loss is compensable as a stop but not when it locks at
/// f_max (found by verify's exact lock-in-place intervals): the run's label,
/// the function campaign labels every run with, follows the plant flown.
#[test]
fn a_rotor_locked_at_full_thrust_is_labelled_as_flown() {
    let doc = common::verify_json(&[MODEL, "--lock-in-place"]);
    let rotors = doc["lock_in_place"]["rotors"].as_array().unwrap();
    let stuck_high = rotors
        .iter()
        .find(|r| {
            let hi = &r["interval"][1];
            let f_max = r["f_max"]["value"].as_f64().unwrap();
            r["stopped"] == true && hi["thrust"]["value"].as_f64().is_some_and(|h| h < f_max)
        })
        .expect("some rotor may stop but not lock at f_max");
    let rotor = stuck_high["rotor"].as_u64().unwrap();
    let f_max = stuck_high["f_max"]["value"].as_f64().unwrap();
    let stopped = flown_verdict(
        "stopped",
        &hover_with(rotor, r#""type": "loss_of_control", "u0": 0"#),
    );
    assert_eq!(stopped["compensable"], true, "{stopped}");
    let locked = flown_verdict(
        "locked",
        &hover_with(
            rotor,
            &format!(r#""type": "lock_in_place", "value": {f_max}"#),
        ),
    );
    assert_eq!(locked["compensable"], false, "{locked}");
    assert_eq!(locked["worst_failed"], serde_json::json!([rotor]));
    assert!(
        locked["min_scale"].as_f64().is_none_or(|s| s >= 1.0),
        "{locked}"
    );
}

//! `rotorproof campaign` end to end on a tiny campaign (10 runs of 2 s on the
//! hexarotor of Fig. 3.2, run 9 a control): campaign.json parses and its
//! statistics are those of its runs, the output is byte-identical for --jobs 1
//! and 2, every worst run's replay command flies it to exactly the recorded
//! metrics, and bad input is one line with exit 2.

use crate::common;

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

// ---------------------------------------------------------------------------------------
// Shards: one campaign flown as 3 shards and merged is the one-machine campaign, byte for
// byte. The outputs name --out and the model, so every run uses the model's absolute path
// and the relative --out "out", each from its own working directory.

const SHARDED_RUNS: &str = "12";

fn model_abs() -> String {
    format!("{}/{MODEL}", env!("CARGO_MANIFEST_DIR"))
}

/// rotorproof `args` run in `dir` (created).
fn rotorproof_in(dir: &Path, args: &[&str]) -> std::process::Output {
    std::fs::create_dir_all(dir).unwrap();
    std::process::Command::new(env!("CARGO_BIN_EXE_rotorproof"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the rotorproof binary runs")
}

/// The small campaign's arguments, seed `seed`.
fn sharded_campaign(seed: &str) -> Vec<String> {
    [
        "campaign",
        &model_abs(),
        "--controller",
        CONTROLLER,
        "--runs",
        SHARDED_RUNS,
        "--seed",
        seed,
        "--horizon",
        "1",
    ]
    .map(str::to_string)
    .to_vec()
}

/// A directory that tests share (none knows it is the last to use it): under target/.
fn kept(name: &str) -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("campaign-{name}-{}", std::process::id()))
}

struct Reference {
    /// The working directory the one-machine campaign ran in (its output: `out/`).
    dir: PathBuf,
    code: Option<i32>,
    stdout: String,
}

/// The campaign flown on one machine, once for every test here.
fn reference() -> &'static Reference {
    static R: std::sync::OnceLock<Reference> = std::sync::OnceLock::new();
    R.get_or_init(|| {
        let dir = kept("reference");
        let _ = std::fs::remove_dir_all(&dir);
        let mut args = sharded_campaign("5");
        args.extend(["--out", "out"].map(String::from));
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = rotorproof_in(&dir, &args);
        assert!(
            o.status.code().is_some_and(|c| c <= 1),
            "{}",
            common::stderr(&o)
        );
        Reference {
            dir,
            code: o.status.code(),
            stdout: common::stdout(&o),
        }
    })
}

/// Flies shard `i` of `k` of the campaign seeded `seed` into `shards`.
fn fly_shard(seed: &str, i: usize, k: usize, shards: &Path) -> String {
    let mut args = sharded_campaign(seed);
    let spec = format!("{i}/{k}");
    args.extend(["--shard", &spec, "--out", shards.to_str().unwrap()].map(String::from));
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let o = common::rotorproof(&args);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    assert_eq!(common::stderr(&o), "");
    common::stdout(&o)
}

/// `campaign-merge SHARD… --out out` in `dir`.
fn merge_in(dir: &Path, shards: &[&Path]) -> std::process::Output {
    let mut args = vec!["campaign-merge"];
    args.extend(shards.iter().map(|p| p.to_str().unwrap()));
    args.extend(["--out", "out"]);
    rotorproof_in(dir, &args)
}

/// The three shards of the reference campaign, flown once.
fn shards() -> &'static PathBuf {
    static S: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    S.get_or_init(|| {
        let dir = kept("shards");
        let _ = std::fs::remove_dir_all(&dir);
        for i in 1..=3 {
            let line = fly_shard("5", i, 3, &dir);
            assert!(line.contains(&format!("shard {i} of 3")), "{line}");
        }
        dir
    })
}

#[test]
fn three_shards_merge_to_the_one_machine_campaign_byte_for_byte() {
    let r = reference();
    let shards = shards();
    let dir = tmp("merged");
    let _ = std::fs::remove_dir_all(&dir);
    let o = merge_in(&dir, &[shards]);
    assert_eq!(common::stderr(&o), "");
    assert_eq!(o.status.code(), r.code);
    assert_eq!(common::stdout(&o), r.stdout, "the same table");
    let (merged, single) = (files(&dir.join("out")), files(&r.dir.join("out")));
    let names = |v: &[(String, Vec<u8>)]| v.iter().map(|f| f.0.clone()).collect::<Vec<_>>();
    assert_eq!(names(&merged), names(&single));
    assert!(names(&single).iter().any(|n| n.starts_with("replay/")));
    for ((name, a), (_, b)) in merged.iter().zip(&single) {
        assert!(a == b, "{name} differs between the merge and one machine");
    }
    // Each shard holds its contiguous block: 12 runs over 3 shards are 0–3, 4–7, 8–11.
    for (i, first) in [(1, 0), (2, 4), (3, 8)] {
        let text = std::fs::read_to_string(shards.join(format!("shard-{i}-of-3.json"))).unwrap();
        let doc: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(doc["shard"]["first"], first);
        let idx: Vec<u64> = doc["runs"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r["index"].as_u64().unwrap())
            .collect();
        assert_eq!(idx, (first..first + 4).collect::<Vec<u64>>());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `text` with the first `"key":` replaced by `with` (the shard files are compact JSON).
fn edited(text: &str, key: &str, with: &str) -> String {
    let at = text.find(&format!("\"{key}\":")).expect("the key is there");
    format!("{}{with}{}", &text[..at], &text[at..])
}

#[test]
fn bad_merges_are_one_line_with_exit_2() {
    let shards = shards();
    let shard = |i: usize| shards.join(format!("shard-{i}-of-3.json"));
    let work = tmp("bad-merges");
    let _ = std::fs::remove_dir_all(&work);
    let variant = |name: &str, text: String| {
        let d = work.join(name);
        std::fs::create_dir_all(&d).unwrap();
        std::fs::write(d.join("shard-2-of-3.json"), text).unwrap();
        d.join("shard-2-of-3.json")
    };
    let second = std::fs::read_to_string(shard(2)).unwrap();
    let other = work.join("other");
    fly_shard("6", 2, 3, &other);
    let copy = variant("copy", second.clone());
    let unknown = variant("unknown", edited(&second, "runs", r#""extra":1,"#));
    let twice = variant("twice", edited(&second, "runs", r#""runs":[],"#));
    let mut doc: Value = serde_json::from_str(&second).unwrap();
    doc["runs"].as_array_mut().unwrap().pop();
    let short = variant("short", serde_json::to_string(&doc).unwrap());
    let empty = work.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let cases: Vec<(Vec<PathBuf>, &str)> = vec![
        (vec![shard(1), shard(3)], "shards missing: 2 of 3"),
        (
            vec![shard(1), shard(2), copy.clone(), shard(3)],
            "shard 2 of 3 given twice",
        ),
        (
            vec![shard(1), other.join("shard-2-of-3.json"), shard(3)],
            "settings.seed differs: 5 in",
        ),
        (vec![shard(1), unknown, shard(3)], "unknown field `extra`"),
        (vec![shard(1), twice, shard(3)], "duplicate key"),
        (
            vec![shard(1), short, shard(3)],
            "runs: expected runs 4..8 once each in order",
        ),
        (vec![empty.clone()], "no shard files"),
        (vec![work.join("none.json")], "none.json: cannot read"),
    ];
    for (inputs, wanted) in cases {
        let dir = work.join("out-dir");
        let paths: Vec<&Path> = inputs.iter().map(PathBuf::as_path).collect();
        let o = merge_in(&dir, &paths);
        let err = common::stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{inputs:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{inputs:?}: {err}");
        assert!(
            err.contains(wanted),
            "{inputs:?}: wanted {wanted:?}, got {err}"
        );
        assert!(!dir.join("out").exists(), "nothing written for {inputs:?}");
    }
    // A shard outside 1..=K, or more shards than runs, is refused before anything flies.
    for (spec, wanted) in [
        ("0/3", "--shard"),
        ("4/3", "--shard"),
        ("3", "--shard"),
        ("1/13", "shard.count: 13 shards for 12 runs"),
    ] {
        let mut args = sharded_campaign("5");
        let out = work.join("never");
        args.extend(["--shard", spec, "--out", out.to_str().unwrap()].map(String::from));
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = common::rotorproof(&args);
        let err = common::stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{spec}: {err}");
        assert!(
            err.lines().count() == 1 && err.contains(wanted),
            "{spec}: {err}"
        );
        assert!(!out.exists(), "{spec}");
    }
    let _ = std::fs::remove_dir_all(&work);
}

/// tools/dask_campaign.py flies the shards as Dask tasks on a LocalCluster of two worker
/// processes on 127.0.0.1 and merges them: the one-machine campaign, byte for byte. Under
/// CI (which installs dask) a missing dask fails the test.
#[test]
fn dask_flies_the_shards_on_two_local_workers() {
    let probe = std::process::Command::new("python3")
        .args(["-c", "import dask, distributed"])
        .output();
    if !probe.as_ref().is_ok_and(|o| o.status.success()) {
        let why = match &probe {
            Ok(o) => common::stderr(o).lines().last().unwrap_or("").to_string(),
            Err(e) => e.to_string(),
        };
        assert!(
            std::env::var_os("CI").is_none(),
            "CI must have python3 with dask[distributed] (.ci/run installs it): {why}"
        );
        eprintln!("skipped: python3 with dask[distributed] is not installed: {why}");
        return;
    }
    let r = reference();
    let dir = tmp("dask");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let script = format!("{}/tools/dask_campaign.py", env!("CARGO_MANIFEST_DIR"));
    let mut args: Vec<String> = [
        script.as_str(),
        "--binary",
        env!("CARGO_BIN_EXE_rotorproof"),
        "--shards",
        "3",
        "--workers",
        "2",
        "--jobs-per-shard",
        "1",
        "--out",
        "out",
        "--shard-dir",
        "shards",
        "--",
    ]
    .map(str::to_string)
    .to_vec();
    args.extend(sharded_campaign("5").into_iter().skip(1));
    let o = std::process::Command::new("python3")
        .args(&args)
        .current_dir(&dir)
        .output()
        .expect("python3 runs");
    let (stdout, stderr) = (common::stdout(&o), common::stderr(&o));
    assert_eq!(o.status.code(), r.code, "{stdout}\n{stderr}");
    for i in 1..=3 {
        assert!(
            stdout.contains(&format!("shard {i}/3 on tcp://127.0.0.1:")),
            "{stdout}"
        );
    }
    assert!(
        stdout.ends_with(&r.stdout),
        "the merge prints the campaign's table: {stdout}"
    );
    let single = files(&r.dir.join("out"));
    let merged = files(&dir.join("out"));
    assert!(
        merged == single,
        "the Dask campaign's files are the one-machine campaign's"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

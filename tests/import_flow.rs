//! From a real flight-stack file to a flown controller: `import px4` of PX4's 12001_octo_cox
//! with the line of models/flight/README.md (byte for byte the shipped flight model), then
//! `verify`, `generate --scheme distributed`, `simulate` and `campaign` on it, in a temporary
//! directory; and the envelope an import writes when none is asked for (hover, said to be the
//! default), without which no imported frame gets a controller.

mod common;

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Output;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorproof-flow-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A command line's words; double quotes group words (the README's `--name "…"`).
fn words(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    for c in line.chars() {
        match c {
            '"' => quoted = !quoted,
            ' ' if !quoted => {
                if !cur.is_empty() {
                    out.push(std::mem::take(&mut cur));
                }
            }
            c => cur.push(c),
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// The one `rotorproof import px4 …` line of models/flight/README.md, without `rotorproof`.
fn import_line() -> Vec<String> {
    let readme = std::fs::read_to_string(root().join("models/flight/README.md")).unwrap();
    let lines: Vec<Vec<String>> = readme
        .lines()
        .filter(|l| l.starts_with("rotorproof import px4 "))
        .map(|l| words(l).into_iter().skip(1).collect())
        .collect();
    assert_eq!(lines.len(), 1, "{lines:?}");
    lines.into_iter().next().unwrap()
}

fn run(args: &[&str]) -> Output {
    common::rotorproof(args)
}

fn ok(what: &str, o: &Output) {
    assert_eq!(
        o.status.code(),
        Some(0),
        "{what}: {}{}",
        common::stdout(o),
        common::stderr(o)
    );
}

fn json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// n·f_max/(m·g) from a model file's own fields (one f_max for every rotor).
fn thrust_to_weight(model: &Value) -> f64 {
    let num = |v: &Value| -> f64 { v.as_str().unwrap().parse().unwrap() };
    let n = model["frame"]["explicit"].as_array().unwrap().len() as f64;
    n * num(&model["f_max"]) / (num(&model["mass"]) * num(&model["g"]))
}

#[test]
fn a_px4_frame_flies_from_import_to_campaign() {
    let dir = temp("x8");
    // 1. import: the shipped flight model, regenerated.
    let mut args = import_line();
    let at = args.iter().position(|a| a == "--out").unwrap();
    let shipped = root().join(&args[at + 1]);
    let model = dir.join(shipped.file_name().unwrap());
    args[at + 1] = model.display().to_string();
    let argv: Vec<&str> = args.iter().map(String::as_str).collect();
    let o = run(&argv);
    ok("import", &o);
    assert!(
        common::stderr(&o)
            .contains("note: envelope standard (as requested): operating conditions hover, "),
        "{}",
        common::stderr(&o)
    );
    let text = std::fs::read_to_string(&model).unwrap();
    assert_eq!(
        text,
        std::fs::read_to_string(&shipped).unwrap(),
        "{} is stale: run the line in models/flight/README.md",
        shipped.display()
    );
    let m = model.to_str().unwrap();

    // 2. verify: the MRAC design conditions hold at every condition of the envelope, and the
    // motors carry the vehicle through any single failure.
    let o = run(&["verify", m, "--json"]);
    ok("verify", &o);
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["hovers"], true);
    let conditions = v["conditions"].as_array().unwrap();
    let written = serde_json::from_str::<Value>(&text).unwrap();
    assert_eq!(
        conditions.len(),
        written["envelope"]["conditions"].as_array().unwrap().len()
    );
    assert!(conditions.len() > 1, "{conditions:?}");
    for c in conditions {
        assert_eq!(c["feasible"], true, "{}", c["name"]);
        assert_eq!(c["all_assumptions_hold"], true, "{}", c["name"]);
    }
    let survival = &v["survival"];
    let tw = survival["model_thrust_to_weight"]["value"]
        .as_f64()
        .unwrap();
    assert!((tw - thrust_to_weight(&written)).abs() < 1e-12, "{tw}");
    assert!(survival["survives"].as_u64().unwrap() >= 1, "{survival}");

    // 3. generate: a distributed (Ch. 9) crate at hover.
    let krate = dir.join("px4-octo-cox-distributed");
    let k = krate.to_str().unwrap();
    let o = run(&[
        "generate",
        m,
        "--scheme",
        "distributed",
        "--pole",
        "8",
        "--out",
        k,
    ]);
    ok("generate", &o);
    let lib = std::fs::read_to_string(krate.join("src/lib.rs")).unwrap();
    assert!(
        lib.starts_with("// @generated by rotorproof from ")
            && lib.lines().next().unwrap().ends_with("do not edit"),
        "{}",
        lib.lines().next().unwrap()
    );
    let manifest = std::fs::read_to_string(krate.join("Cargo.toml")).unwrap();
    assert!(manifest.contains("scheme = \"distributed\""), "{manifest}");

    // 4. simulate the shipped scenario, shortened: rotor 1 stops at 3 s of 8.
    let mut s = json(&root().join("models/flight/scenarios/px4-octo-cox-rotor1-stop.json"));
    s["horizon"] = 8.into();
    s["failures"][0]["time"] = 3.into();
    assert_eq!(s["failures"][0]["rotor"], 1);
    let scenario = dir.join("rotor1-stop.json");
    std::fs::write(&scenario, s.to_string()).unwrap();
    let sim = dir.join("sim");
    let o = run(&[
        "simulate",
        m,
        scenario.to_str().unwrap(),
        "--controller",
        k,
        "--out",
        sim.to_str().unwrap(),
    ]);
    ok("simulate", &o);
    let summary = json(&sim.join("summary.json"));
    assert_eq!(summary["accepted"], true);
    for r in ["adaptive", "baseline"] {
        assert_eq!(summary[r]["bounded"], true, "{r}");
        assert_eq!(summary[r]["simulated"].as_f64(), Some(8.0), "{r}");
        assert_eq!(summary[r]["controller_faults"], 0, "{r}");
    }

    // 5. campaign: a few short runs, every compensable one bounded.
    let out = dir.join("campaign");
    let o = run(&[
        "campaign",
        m,
        "--controller",
        k,
        "--runs",
        "6",
        "--seed",
        "7",
        "--horizon",
        "5",
        "--out",
        out.to_str().unwrap(),
    ]);
    ok("campaign", &o);
    let c = json(&out.join("campaign.json"));
    assert_eq!(c["settings"]["runs"], 6);
    assert_eq!(c["runs"].as_array().unwrap().len(), 6);
    assert_eq!(c["all_compensable_bounded"], true);
    // The sampler draws failures from this frame's own compensable patterns.
    let patterns = c["settings"]["compensable_patterns"].as_array().unwrap();
    assert!(patterns.contains(&serde_json::json!([1])), "{patterns:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_import_without_envelope_writes_hover_and_says_it_is_the_default() {
    let dir = temp("default");
    let model = dir.join("x8.json");
    let m = model.to_str().unwrap();
    let px4 = "models/real/px4/12001_octo_cox";
    let o = run(&["import", "px4", px4, "--out", m]);
    ok("import px4", &o);
    let err = common::stderr(&o);
    assert!(
        err.contains("note: envelope hover (default): operating conditions hover\n"),
        "{err}"
    );
    let written = json(&model);
    assert_eq!(
        written["envelope"],
        serde_json::json!({"conditions": [{"kind": "hover"}]})
    );
    assert!(
        written["description"]
            .as_str()
            .unwrap()
            .contains("envelope hover (default)")
    );
    ok(
        "generate",
        &run(&[
            "generate",
            m,
            "--scheme",
            "distributed",
            "--out",
            dir.join("ctrl").to_str().unwrap(),
        ]),
    );

    // Without an envelope there is no condition to design at: one line, exit 2.
    let none = dir.join("none.json");
    let o = run(&[
        "import",
        "px4",
        px4,
        "--envelope",
        "none",
        "--out",
        none.to_str().unwrap(),
    ]);
    ok("import --envelope none", &o);
    assert!(common::stderr(&o).contains("note: envelope none (as requested)"));
    assert!(json(&none).get("envelope").is_none());
    let o = run(&[
        "generate",
        none.to_str().unwrap(),
        "--scheme",
        "distributed",
        "--out",
        dir.join("nothing").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", common::stderr(&o));
    assert!(common::stderr(&o).contains("no operating condition 'hover'"));

    // ArduPilot's importer shares the option and its default.
    let o = run(&["import", "ardupilot", "OCTAQUAD/X", "--arm-length", "0.4"]);
    ok("import ardupilot", &o);
    assert!(
        common::stderr(&o).contains("note: envelope hover (default): operating conditions hover\n")
    );
    let o = run(&[
        "import",
        "ardupilot",
        "OCTAQUAD/X",
        "--arm-length",
        "0.4",
        "--envelope",
        "standard",
    ]);
    ok("import ardupilot --envelope standard", &o);
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let kinds: Vec<&str> = v["envelope"]["conditions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["kind"].as_str().unwrap())
        .collect();
    assert!(kinds.len() > 1 && kinds[0] == "hover", "{kinds:?}");
    assert!(kinds.contains(&"cruise_x") && kinds.contains(&"vertical_climb"));
    let _ = std::fs::remove_dir_all(&dir);
}

//! `import ardupilot` / `export ardupilot`: the shipped frames regenerate byte for byte from
//! the commands of models/real/ardupilot/README.md, the Done-when counts through the engine's verify,
//! invariance of the verdicts under a rotation about z_B, the export → import round trip on
//! every model, and the command line's file handling.

use crate::common;

use rotorproof_airframe::{Airframe, parse_model};
use rotorproof_engine::import::{ArdupilotImportRequest, ArdupilotSource, import_ardupilot};
use rotorproof_engine::{NoProgress, Source, VerifyRequest, verify};
use rotorproof_field::{NumberLimits, Q};
use std::path::{Path, PathBuf};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rotorproof-ardupilot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// The `rotorproof import ardupilot …` lines of models/real/ardupilot/README.md.
fn shipped_commands() -> Vec<Vec<String>> {
    let readme = std::fs::read_to_string(root().join("models/real/ardupilot/README.md")).unwrap();
    readme
        .lines()
        .filter(|l| l.starts_with("rotorproof import ardupilot"))
        .map(|l| common::words(l).into_iter().skip(1).collect())
        .collect()
}

#[test]
fn shipped_ardupilot_frames_regenerate_byte_for_byte() {
    let commands = shipped_commands();
    assert_eq!(commands.len(), 35, "{commands:?}");
    for args in commands {
        let at = args.iter().position(|a| a == "--out").unwrap();
        let shipped = root().join(&args[at + 1]);
        let mut argv: Vec<&str> = args.iter().map(String::as_str).collect();
        argv.drain(at..at + 2);
        argv.push("--quiet");
        let out = common::rotorproof(&argv);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{argv:?}: {}",
            common::stderr(&out)
        );
        let want = std::fs::read_to_string(&shipped).unwrap();
        assert_eq!(common::stdout(&out), want, "{} is stale", shipped.display());
        assert_eq!(common::stderr(&out), "", "--quiet");
    }
}

fn import(spec: &str, arm: &str) -> String {
    let mut req = ArdupilotImportRequest::new(ArdupilotSource::Table(spec.into()));
    req.arm_length = Some(Q::parse_within(arm, &NumberLimits::INPUT).unwrap());
    import_ardupilot(&req).unwrap().model
}

/// verify --max-failures 2 of a model text: counts and the exact thresholds per pattern.
/// A pattern's failed rotors, exact threshold and ACAI.
type PatternVerdict = (Vec<usize>, Option<String>, f64);

fn verdicts(model: &str, name: &str) -> (Vec<usize>, Vec<PatternVerdict>) {
    let path = tmp(name);
    std::fs::write(&path, model).unwrap();
    let mut req = VerifyRequest::new(Source::File(path));
    req.max_failures = Some(2);
    let r = verify(&req, &NoProgress).unwrap();
    let f = &r.document.failures;
    let counts = (0..=2).map(|k| f.counts[&k.to_string()]).collect();
    let patterns = f
        .patterns
        .iter()
        .map(|p| {
            (
                p.failed.clone(),
                p.min_thrust_to_weight
                    .as_ref()
                    .map(|t| t.get().exact.clone()),
                p.acai,
            )
        })
        .collect();
    (counts, patterns)
}

#[test]
fn done_when_counts_through_verify() {
    for (spec, want) in [
        ("OCTA/X", [1, 8, 28]),
        ("OCTAQUAD/X", [1, 8, 16]),
        ("HEXA/X", [1, 0, 0]),
        ("Y6/Y6B", [1, 6, 6]),
    ] {
        let (counts, _) = verdicts(
            &import(spec, "0.25"),
            &format!("{}.json", spec.replace('/', "-")),
        );
        assert_eq!(counts, want, "{spec}");
    }
}

/// The same model with every polar `deg` turned by `by` degrees.
fn rotated(model: &str, by: i64) -> String {
    let mut v: serde_json::Value = serde_json::from_str(model).unwrap();
    for p in v["frame"]["explicit"].as_array_mut().unwrap() {
        let d = p["deg"].as_i64().unwrap();
        p["deg"] = serde_json::Value::from(d + by);
    }
    serde_json::to_string_pretty(&v).unwrap()
}

/// What the OCTA/X rotation relies on, on frames exact both ways: a rotation about z_B
/// changes no count, no exact threshold and no ACAI.
#[test]
fn a_rotation_about_z_changes_no_verdict() {
    for (spec, by) in [
        ("HEXA/X", 30),
        ("HEXA/X", -45),
        ("OCTAQUAD/X", 15),
        ("OCTA/X", 90),
    ] {
        let base = import(spec, "0.3");
        let with_f_max = base.replace("\"mass\"", "\"f_max\": \"7\",\n  \"mass\"");
        for model in [base, with_f_max] {
            let (c0, p0) = verdicts(&model, "rot0.json");
            let (c1, p1) = verdicts(&rotated(&model, by), "rot1.json");
            assert_eq!(c0, c1, "{spec} by {by}°");
            assert_eq!(p0.len(), p1.len());
            for (a, b) in p0.iter().zip(&p1) {
                assert_eq!((&a.0, &a.1), (&b.0, &b.1), "{spec} by {by}°");
                assert!(
                    (a.2 - b.2).abs() < 1e-9,
                    "{spec} by {by}°: ACAI {} vs {}",
                    a.2,
                    b.2
                );
            }
        }
    }
}

fn airframe(path: &Path) -> Airframe {
    parse_model(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn models() -> Vec<PathBuf> {
    let mut out = Vec::new();
    for dir in ["models", "models/real", "models/flight"] {
        for e in std::fs::read_dir(root().join(dir)).unwrap().flatten() {
            let p = e.path();
            if p.extension().is_some_and(|x| x == "json") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// export ardupilot, then import ardupilot --script: the same positions (x, y, z), spins,
/// c_m ratios and testing order, exactly, for every shipped model (models/, models/real/,
/// models/flight/) whose rotors are untilted; a tilted one is refused by name.
#[test]
fn export_then_import_gives_the_same_frame_exactly() {
    let mut checked = 0;
    for model in models() {
        let a = airframe(&model);
        let lua = tmp("frame.lua");
        if a.is_tilted() {
            // ArduPilot's matrix has no thrust direction: refused, by name.
            let out = common::rotorproof(&["export", "ardupilot", model.to_str().unwrap()]);
            assert_eq!(out.status.code(), Some(2), "{}", model.display());
            assert!(
                common::stderr(&out).contains("is tilted"),
                "{}",
                model.display()
            );
            continue;
        }
        let out = common::rotorproof(&[
            "export",
            "ardupilot",
            model.to_str().unwrap(),
            "--out",
            lua.to_str().unwrap(),
            "--force",
            "-q",
        ]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}: {}",
            model.display(),
            common::stderr(&out)
        );
        let back = tmp("back.json");
        let out = common::rotorproof(&[
            "import",
            "ardupilot",
            "--script",
            lua.to_str().unwrap(),
            "--out",
            back.to_str().unwrap(),
            "--force",
            "-q",
        ]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}: {}",
            model.display(),
            common::stderr(&out)
        );
        let b = airframe(&back);
        let shown = model.display();
        assert_eq!(a.rotors.len(), b.rotors.len(), "{shown}");
        let largest = a.rotors.iter().map(|r| r.c_m.clone()).max().unwrap();
        for (ra, rb) in a.rotors.iter().zip(&b.rotors) {
            assert_eq!((&ra.x, &ra.y, &ra.z), (&rb.x, &rb.y, &rb.z), "{shown}");
            assert_eq!(ra.spin, rb.spin, "{shown}");
            // c_m comes back as the ratio to the largest, times the default c_m.
            assert_eq!(
                ra.c_m.clone() / largest.clone(),
                rb.c_m.clone() / Q::parse("0.0025").unwrap(),
                "{shown}"
            );
        }
        let want = a
            .testing_order
            .clone()
            .unwrap_or_else(|| (1..=a.rotors.len()).collect());
        assert_eq!(b.testing_order, Some(want), "{shown}");
        checked += 1;
    }
    assert!(checked >= 12, "only {checked} models");
}

#[test]
fn out_refuses_to_overwrite_without_force_and_notes_go_to_stderr() {
    let path = tmp("out.json");
    let _ = std::fs::remove_file(&path);
    let p = path.to_str().unwrap();
    let args = [
        "import",
        "ardupilot",
        "hexa/x",
        "--arm-length",
        "0.3",
        "--out",
        p,
    ];
    let first = common::rotorproof(&args);
    assert_eq!(first.status.code(), Some(0), "{}", common::stderr(&first));
    assert_eq!(common::stdout(&first), "");
    let err = common::stderr(&first);
    assert!(
        err.contains("note: default: mass 1.5 kg") && err.contains(&format!("wrote {p}")),
        "{err}"
    );
    let again = common::rotorproof(&args);
    assert_eq!(again.status.code(), Some(2));
    assert!(common::stderr(&again).contains("exists (give --force to overwrite)"));
    let mut forced = args.to_vec();
    forced.push("--force");
    assert_eq!(common::rotorproof(&forced).status.code(), Some(0));
    // Without --out the model is stdout, the same text.
    let out = common::rotorproof(&args[..5]);
    assert_eq!(
        common::stdout(&out),
        std::fs::read_to_string(&path).unwrap()
    );
    // The flags reach the model.
    let out = common::rotorproof(&[
        "import",
        "ardupilot",
        "2/1",
        "--arm-length",
        "0.3",
        "--mass",
        "3.5",
        "--inertia",
        "0.03,0.03,0.05",
        "--f-max",
        "12",
        "--c-m",
        "0.02",
        "--name",
        "my hexa",
        "-q",
    ]);
    let a = parse_model(&common::stdout(&out)).unwrap();
    assert_eq!(a.name, "my hexa");
    assert_eq!(a.mass, Q::parse("3.5").unwrap());
    assert_eq!(a.inertia[2], Q::parse("0.05").unwrap());
    assert!(
        a.rotors
            .iter()
            .all(|r| r.f_max == Some(Q::from(12)) && r.c_m == Q::parse("0.02").unwrap())
    );
    // Only what no flag sets is a default.
    assert!(
        a.description
            .ends_with("Defaults (not in ArduPilot's data): drag c_t 0.25, c_r 0.001, g 9.81."),
        "{}",
        a.description
    );
}

#[test]
fn v_frames_get_per_rotor_drag_ratios() {
    let a = parse_model(&import("QUAD/V", "0.25")).unwrap();
    let c: Vec<String> = a.rotors.iter().map(|r| r.c_m.to_decimal_string()).collect();
    assert_eq!(c, ["0.00199525", "0.0025", "0.00199525", "0.0025"]);
}

/// The (roll, pitch) literals of a script's add_motor_raw lines, motor order.
fn factors(script: &str) -> Vec<(f64, f64)> {
    script
        .lines()
        .filter_map(|l| l.strip_prefix("MotorsMatrix:add_motor_raw("))
        .map(|l| {
            let a: Vec<f64> = l
                .split(')')
                .next()
                .unwrap()
                .split(',')
                .map(|t| t.trim().parse().unwrap())
                .collect();
            (a[1], a[2])
        })
        .collect()
}

/// The signs and axes of the export are ArduPilot's: importing a table frame and exporting
/// it gives add_motor's own factors cos(a + 90°), cos(a) for every motor's angle a (OCTA/X
/// through its 22.5° rotation and back).
#[test]
fn exported_factors_are_ardupilots_add_motor_factors() {
    use rotorproof_ardupilot::frame::lookup;
    use rotorproof_ardupilot::table::MotorDef;
    for spec in [
        "HEXA/X",
        "HEXA/PLUS",
        "QUAD/X",
        "OCTA/X",
        "OCTA/CW_X",
        "DODECAHEXA/X",
    ] {
        let model = tmp("table.json");
        std::fs::write(&model, import(spec, "0.4")).unwrap();
        let out = common::rotorproof(&["export", "ardupilot", model.to_str().unwrap(), "-q"]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{spec}: {}",
            common::stderr(&out)
        );
        let got = factors(&common::stdout(&out));
        let found = lookup(spec).unwrap();
        for (i, (m, (roll, pitch))) in found.frame.motors.iter().zip(got).enumerate() {
            let MotorDef::Angle { deg, .. } = m else {
                panic!()
            };
            let a: f64 = deg.parse::<f64>().unwrap().to_radians();
            let (want_roll, want_pitch) = ((a + std::f64::consts::FRAC_PI_2).cos(), a.cos());
            assert!(
                (roll - want_roll).abs() < 1e-12 && (pitch - want_pitch).abs() < 1e-12,
                "{spec} motor {}: ({roll}, {pitch}) vs add_motor's ({want_roll}, {want_pitch})",
                i + 1
            );
        }
    }
}

/// ArduPilot's own 16-motor example (coaxial octa, `add_motor` helper) reads exactly.
#[test]
fn ardupilots_hexadeca_octa_example_imports() {
    let out = common::rotorproof(&[
        "import",
        "ardupilot",
        "--script",
        "tests/data/ardupilot/MotorMatrix_hexadeca_octa.lua",
        "--arm-length",
        "0.5",
        "-q",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", common::stderr(&out));
    let a = parse_model(&common::stdout(&out)).unwrap();
    assert_eq!(a.rotors.len(), 16);
    assert_eq!(a.arrangement(), "NPPNNPPNNPPNNPPN");
    assert_eq!(a.testing_order, Some((1..=16).collect()));
    // Motor 3 at 45° clockwise: x = 0.5·√2/2, y = −0.5·√2/2, exactly.
    assert_eq!(a.rotors[2].x.to_string(), "√2/4");
    assert_eq!(a.rotors[2].y.to_string(), "-√2/4");
    let path = tmp("h16.json");
    std::fs::write(&path, common::stdout(&out)).unwrap();
    let mut req = VerifyRequest::new(Source::File(path));
    req.max_failures = Some(1);
    let r = verify(&req, &NoProgress).unwrap();
    assert_eq!(r.document.failures.counts["1"], 16);
}

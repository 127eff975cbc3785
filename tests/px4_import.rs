//! `import px4` and `export px4` end to end: the exact round trip on every shipped model, the
//! shipped PX4 models regenerate byte-identically from models/real/px4/README.md, the
//! failure counts of PX4's own frames, and the command line (stdout, --out, --force, exit 2).

use crate::common;

use rotorproof_airframe::{Airframe, parse_model};
use rotorproof_engine::import::{ImportPx4Request, Px4Input, export_px4, import_px4};
use rotorproof_engine::{NoProgress, Source, VerifyRequest, verify};
use std::path::{Path, PathBuf};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn json_files(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    v.sort();
    v
}

fn load(path: &Path) -> Airframe {
    parse_model(&std::fs::read_to_string(path).unwrap())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn reimport(script: &str) -> Airframe {
    let req = ImportPx4Request::new(Px4Input::Text {
        name: "exported".into(),
        bytes: script.as_bytes().to_vec(),
    });
    let report = import_px4(&req).unwrap_or_else(|e| panic!("{e}\n{script}"));
    parse_model(&report.model).unwrap()
}

/// The analysed geometry: positions, spins and c_m, compared exactly.
fn geometry(a: &Airframe) -> Vec<(String, String, String, char, String)> {
    a.rotors
        .iter()
        .map(|r| {
            let (x, y, z) = (r.x.to_string(), r.y.to_string(), r.z.to_string());
            (x, y, z, r.spin.letter(), r.c_m.to_string())
        })
        .collect()
}

#[test]
fn import_of_export_gives_every_shipped_model_back_exactly() {
    let mut models = json_files(&root().join("models"));
    models.extend(json_files(&root().join("models/real")));
    assert!(models.len() >= 9, "{models:?}");
    for m in models {
        let a = load(&m);
        let script = export_px4(&a).unwrap();
        let b = reimport(&script);
        let same = a.rotors.len() == b.rotors.len()
            && a.rotors.iter().zip(&b.rotors).all(|(p, q)| {
                (&p.x, &p.y, &p.z, p.spin, &p.c_m) == (&q.x, &q.y, &q.z, q.spin, &q.c_m)
            });
        assert!(
            same,
            "{}: {:?} became {:?}\n{script}",
            m.display(),
            geometry(&a),
            geometry(&b)
        );
        assert_eq!(b.name, a.name, "{}", m.display());
        if a.thrust_limited() {
            let f_max = |x: &Airframe| x.rotors.iter().map(|r| r.f_max.clone()).collect::<Vec<_>>();
            assert_eq!(f_max(&b), f_max(&a), "{}: CT carries f_max", m.display());
        }
    }
}

#[test]
fn a_regular_frame_exports_irrational_positions_with_their_exact_values() {
    let script = export_px4(&load(&root().join("models/quad-x.json"))).unwrap();
    // Arm 0.2 m at 45°: x = √2/10 = 0.14142135623…; PX4's PY = −y.
    assert!(
        script.contains(
            "# rotorproof-exact CA_ROTOR0_PX = √2/10\nparam set-default CA_ROTOR0_PX 0.141421356\n"
        ),
        "{script}"
    );
    assert!(
        script.contains("# rotorproof-exact CA_ROTOR0_PY = -√2/10\n"),
        "{script}"
    );
    assert!(
        script.contains("param set-default CA_ROTOR0_KM 0.0025\n"),
        "P: KM > 0"
    );
    assert!(
        script.contains("param set-default CA_ROTOR1_KM -0.0025\n"),
        "N: KM < 0"
    );
}

/// The README's regeneration lines, as argument lists.
fn regeneration_lines() -> Vec<Vec<String>> {
    let readme = std::fs::read_to_string(root().join("models/real/px4/README.md")).unwrap();
    readme
        .lines()
        .filter(|l| l.starts_with("rotorproof import px4 "))
        .map(|l| common::words(l).into_iter().skip(1).collect())
        .collect()
}

#[test]
fn the_shipped_px4_models_are_what_the_documented_commands_make() {
    let lines = regeneration_lines();
    assert!(lines.len() >= 11, "{lines:?}");
    let dir = std::env::temp_dir().join(format!("rotorproof-px4-fresh-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (i, mut args) in lines.into_iter().enumerate() {
        let at = args.iter().position(|a| a == "--out").expect("--out");
        let shipped = root().join(&args[at + 1]);
        let fresh = dir.join(format!("{i}.json"));
        args[at + 1] = fresh.display().to_string();
        let argv: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = common::rotorproof(&argv);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{argv:?}: {}",
            common::stderr(&out)
        );
        assert_eq!(
            std::fs::read_to_string(&fresh).unwrap(),
            std::fs::read_to_string(&shipped).unwrap(),
            "{} is stale: run the line in models/real/px4/README.md",
            shipped.display()
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `verify --max-failures 2` of an imported PX4 frame: compensable patterns by failed rotors.
fn counts(model: &str) -> Vec<usize> {
    let mut req = VerifyRequest::new(Source::File(root().join(model)));
    req.max_failures = Some(2);
    let report = verify(&req, &NoProgress).unwrap();
    (0..=2)
        .map(|k| report.document.failures.counts[&k.to_string()])
        .collect()
}

#[test]
fn px4_frames_survive_the_failures_the_issue_states() {
    for (model, want) in [
        ("models/real/px4-hexa-x.json", [1, 0, 0]),
        ("models/real/px4-hexa-cox.json", [1, 6, 6]),
        ("models/real/px4-octo-cox.json", [1, 8, 16]),
        ("models/real/px4-quad-x.json", [1, 0, 0]),
        ("models/real/px4-typhoon-h480.json", [1, 0, 0]),
    ] {
        assert_eq!(counts(model), want, "{model}");
    }
}

#[test]
fn the_command_line_prints_writes_and_refuses_to_overwrite() {
    let file = "models/real/px4/4001_quad_x";
    let out = common::rotorproof(&["import", "px4", file]);
    assert_eq!(out.status.code(), Some(0), "{}", common::stderr(&out));
    let model = common::stdout(&out);
    assert!(parse_model(&model).is_ok(), "{model}");
    let err = common::stderr(&out);
    assert!(err.contains("note: mass 1.5 kg (default"), "{err}");
    assert!(err.contains("note: 1 line(s) ignored"), "{err}");
    let quiet = common::rotorproof(&["import", "px4", file, "-q"]);
    assert_eq!(common::stderr(&quiet), "");

    let dir = std::env::temp_dir().join(format!("rotorproof-px4-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let target = dir.join("quad.json");
    let t = target.to_str().unwrap();
    let first = common::rotorproof(&["import", "px4", file, "--out", t, "--mass", "2.5"]);
    assert_eq!(first.status.code(), Some(0), "{}", common::stderr(&first));
    assert!(common::stderr(&first).contains(&format!("wrote {t}")));
    let written = std::fs::read_to_string(&target).unwrap();
    assert_eq!(load(&target).mass.to_string(), "5/2");
    let again = common::rotorproof(&["import", "px4", file, "--out", t]);
    assert_eq!(again.status.code(), Some(2));
    assert!(common::stderr(&again).contains("the file exists (give --force to overwrite it)"));
    assert_eq!(
        std::fs::read_to_string(&target).unwrap(),
        written,
        "untouched"
    );
    let forced = common::rotorproof(&["import", "px4", file, "--out", t, "--force"]);
    assert_eq!(forced.status.code(), Some(0));
    assert_eq!(load(&target).mass.to_string(), "3/2");

    let export = common::rotorproof(&["export", "px4", t]);
    assert_eq!(export.status.code(), Some(0), "{}", common::stderr(&export));
    let script = common::stdout(&export);
    assert!(
        script.contains("param set-default CA_ROTOR_COUNT 4\n"),
        "{script}"
    );
    assert!(
        script.contains("param set-default CA_ROTOR0_CT 6.5\n"),
        "{script}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_flags_and_files_exit_2_with_one_line() {
    let file = "models/real/px4/6001_hexa_x";
    let cases: [(&[&str], &str); 9] = [
        (
            &["import", "px4", file, "--mass", "-1"],
            "--mass: must be positive",
        ),
        (
            &["import", "px4", file, "--mass", "1e400"],
            "--mass: '1e400' is not an exact number",
        ),
        (
            &["import", "px4", file, "--inertia", "1,2"],
            "--inertia: '1,2' is not JX,JY,JZ",
        ),
        (
            &["import", "px4", file, "--inertia", "1,0,2"],
            "--inertia: J_y must be positive",
        ),
        (
            &["import", "px4", file, "--f-max", "0"],
            "--f-max: must be positive",
        ),
        (
            &["import", "px4", file, "--name", ""],
            "--name: '' must be 1 to 100 characters",
        ),
        (
            &["import", "px4", "no/such/file"],
            "no/such/file: cannot read",
        ),
        (
            &["import", "px4", "models/quad-x.json"],
            "quad-x.json: no PX4 parameters",
        ),
        (
            &["export", "px4", "models/real/px4/6001_hexa_x"],
            "6001_hexa_x: ",
        ),
    ];
    for (args, want) in cases {
        let out = common::rotorproof(args);
        let err = common::stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
    }
    let out = common::rotorproof(&["import"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        common::stderr(&out).contains("px4"),
        "{}",
        common::stderr(&out)
    );
}

#[test]
fn reversible_ranges_are_said_in_a_comment_not_dropped_silently() {
    let mut a = load(&root().join("models/hexa-nnppnp.json"));
    for r in &mut a.rotors[..2] {
        r.f_min = rotorproof_field::Q::from(-2);
    }
    let script = export_px4(&a).unwrap();
    assert!(
        script.ends_with(
            "# rotorproof: reversible rotors 1 (f_min -2), 2 (f_min -2) are not written: PX4's \
             CA_R_REV gives a motor the full range f_min = -f_max only\n"
        ),
        "{script}"
    );
    assert_eq!(geometry(&reimport(&script)), geometry(&a));
}

/// Each rotor's thrust range and geometry, exactly.
fn ranges(a: &Airframe) -> Vec<(String, String, String, char, String, String)> {
    a.rotors
        .iter()
        .map(|r| {
            let f_max = r
                .f_max
                .as_ref()
                .map_or_else(String::new, ToString::to_string);
            let (x, y, c_m) = (r.x.to_string(), r.y.to_string(), r.c_m.to_string());
            (x, y, c_m, r.spin.letter(), f_max, r.f_min.to_string())
        })
        .collect()
}

#[test]
fn ca_r_rev_becomes_f_min_and_round_trips_through_export() {
    let script = std::fs::read_to_string(root().join("models/real/px4/4001_quad_x")).unwrap()
        + "param set-default CA_R_REV 6\nparam set-default CA_ROTOR2_CT 8\n";
    let report = import_px4(&ImportPx4Request::new(Px4Input::Text {
        name: "rev".into(),
        bytes: script.into_bytes(),
    }))
    .unwrap();
    let a = parse_model(&report.model).unwrap();
    let f_min: Vec<String> = a.rotors.iter().map(|r| r.f_min.to_string()).collect();
    // PX4 rotors 1 and 2 (bits 1, 2) are rotors 2 and 3 here: f_min = -CT.
    assert_eq!(f_min, ["0", "-13/2", "-8", "0"]);
    assert!(
        report
            .notes
            .iter()
            .any(|n| n.contains("CA_REV_THR_FRAC 0.4 (default)")),
        "{:?}",
        report.notes
    );
    let exported = export_px4(&a).unwrap();
    assert!(
        exported.contains("param set-default CA_R_REV 6\n"),
        "{exported}"
    );
    assert!(!exported.contains("are not written"), "{exported}");
    assert_eq!(ranges(&reimport(&exported)), ranges(&a));
}

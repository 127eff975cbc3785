//! `generate`: writes the crate that generated/ holds, byte for byte; bad input
//! is one line on stderr and exit 2.

use std::path::Path;
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rotorproof"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs")
}

/// Every file of generated/quad-x-mrac (generated with `--c-api`).
const COMMITTED_FILES: [&str; 9] = [
    "Cargo.toml",
    "README.md",
    "src/constants.rs",
    "src/lib.rs",
    "tests/closed_loop.rs",
    "c-api/.gitignore",
    "c-api/Cargo.toml",
    "c-api/src/lib.rs",
    "c-api/include/quad_x_mrac.h",
];

#[test]
fn generate_writes_the_committed_crate() {
    let out = std::env::temp_dir()
        .join(format!("rotorproof-generate-{}", std::process::id()))
        .join("quad-x-mrac");
    let o = run(&[
        "generate",
        "models/quad-x.json",
        "--scheme",
        "mrac",
        "--c-api",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let printed = String::from_utf8_lossy(&o.stdout);
    assert!(
        printed.lines().count() >= 5 && printed.starts_with("wrote "),
        "{printed}"
    );
    let wide: Vec<&str> = printed
        .lines()
        .filter(|l| l.chars().count() > 100)
        .collect();
    assert!(wide.is_empty(), "wider than 100 columns: {wide:?}");
    let committed = Path::new(env!("CARGO_MANIFEST_DIR")).join("generated/quad-x-mrac");
    for rel in COMMITTED_FILES {
        let a = std::fs::read(out.join(rel)).expect("written");
        let b = std::fs::read(committed.join(rel)).expect("committed");
        assert!(a == b, "{rel} differs from generated/quad-x-mrac");
    }
    let _ = std::fs::remove_dir_all(out.parent().expect("temp parent"));
}

#[test]
fn bad_generate_input_is_one_line_and_exit_2() {
    let cases: &[&[&str]] = &[
        &["generate"],
        &["generate", "models/quad-x.json", "--out", "/tmp/x"],
        &["generate", "models/quad-x.json", "--scheme", "mrac"],
        &[
            "generate",
            "models/quad-x.json",
            "--scheme",
            "bogus",
            "--out",
            "/tmp/x",
        ],
        &[
            "generate",
            "models/hexa-nnppnp.json",
            "--scheme",
            "failure",
            "--out",
            "/tmp/x",
            "--patterns",
            "{2}",
        ],
        &[
            "generate",
            "models/hexa-nnppnp.json",
            "--scheme",
            "failure",
            "--out",
            "/tmp/x",
            "--patterns",
            "{1,6}",
        ],
        &[
            "generate",
            "models/hexa-nnppnp.json",
            "--scheme",
            "failure",
            "--out",
            "/tmp/x",
            "--patterns",
            "{1",
        ],
        &[
            "generate",
            "models/hexa-nnppnp.json",
            "--scheme",
            "failure",
            "--out",
            "/tmp/x",
            "--patterns",
            "{0}",
        ],
        &[
            "generate",
            "models/hexa-nnppnp.json",
            "--scheme",
            "failure",
            "--out",
            "/tmp/x",
            "--compensator",
        ],
        &[
            "generate",
            "models/hexa-nnppnp.json",
            "--scheme",
            "failure",
            "--out",
            "/tmp/x",
            "--gamma",
            "5",
        ],
        &[
            "generate",
            "models/quad-x.json",
            "--scheme",
            "mrac",
            "--out",
            "/tmp/x",
            "--condition",
            "cruise_x speed=12",
        ],
        &[
            "generate",
            "models/quad-x.json",
            "--scheme",
            "mrac",
            "--out",
            "/tmp/x",
            "--pole",
            "0",
        ],
        &[
            "generate",
            "models/quad-x.json",
            "--scheme",
            "mrac",
            "--out",
            "/tmp/x",
            "--pole",
            "fast",
        ],
        &[
            "generate",
            "models/quad-x.json",
            "--scheme",
            "mrac",
            "--out",
            "/tmp/x",
            "--basis",
            "-1",
        ],
        &[
            "generate",
            "models/quad-x.json",
            "--scheme",
            "mrac",
            "--out",
            "/tmp/x",
            "--gamma",
            "-1",
        ],
        &[
            "generate",
            "models/hexa-nnppnp.json",
            "--scheme",
            "distributed",
            "--out",
            "/tmp/x",
            "--patterns",
            "{1}",
        ],
        &[
            "generate",
            "models/no-such.json",
            "--scheme",
            "mrac",
            "--out",
            "/tmp/x",
        ],
        &[
            "generate",
            "models/quad-x.json",
            "--scheme",
            "mrac",
            "--out",
            "/tmp/x",
            "--condition",
            "nowhere",
        ],
        &[
            "generate",
            "models/quad-x.json",
            "--scheme",
            "mrac",
            "--out",
            "/tmp/x",
            "--sample-time",
            "-1",
        ],
        &[
            "generate",
            "models/quad-x.json",
            "--scheme",
            "mrac",
            "--out",
            "/tmp/9bad",
        ],
        &[
            "generate",
            "models/quad-x.json",
            "--scheme",
            "mrac",
            "--out",
            "/tmp/x",
            "--frobnicate",
        ],
    ];
    for args in cases {
        let o = run(args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("error: "), "{args:?}: {err}");
    }
}

/// Property (e): a pattern the analysis calls non-compensable is refused by name.
#[test]
fn non_compensable_pattern_is_refused_by_name() {
    let o = run(&[
        "generate",
        "models/hexa-nnppnp.json",
        "--scheme",
        "failure",
        "--out",
        "/tmp/x",
        "--patterns",
        "{1},{2}",
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("{2}") && err.contains("not compensable"),
        "{err}"
    );
}

/// Options outside their documented ranges (or not finite once read) are
/// refused at once, naming the option; nothing is written.
#[test]
fn out_of_range_options_are_refused_by_name() {
    let out = std::env::temp_dir()
        .join(format!("rotorproof-range-{}", std::process::id()))
        .join("c");
    let o = out.to_str().unwrap();
    let cases: &[(&[&str], &str)] = &[
        (
            &["--pole", "1e200"],
            "--pole: '1e200' is not an exact number: exponent beyond ±30",
        ),
        (&["--pole", "1e80"], "--pole: '1e80' is not an exact number"),
        (&["--pole", "1e30"], "--pole: must lie in [1/1000, 1000]"),
        (
            &["--pole", "1/1001"],
            "--pole: must lie in [1/1000, 1000] (got '1/1001')",
        ),
        (&["--pole", "1/2/3"], "more than one '/'"),
        (
            &["--sample-time", "1e300"],
            "--sample-time: '1e300' is not an exact number",
        ),
        (
            &["--sample-time", "1.5"],
            "--sample-time: must lie in [1e-6, 1] s",
        ),
        (
            &["--sample-time", "1e-7"],
            "--sample-time: must lie in [1e-6, 1] s",
        ),
        (&["--gamma", "1e7"], "--gamma: must lie in [0, 1e6]"),
        (
            &["--basis", "1e5"],
            "--basis: must lie in [1e-3, 1e4] rad/s",
        ),
        (
            &["--basis", "1,2,3,4,5,6,7,8,9"],
            "--basis: at most 8 frequencies",
        ),
    ];
    for (extra, wanted) in cases {
        let mut args = vec![
            "generate",
            "models/quad-x.json",
            "--scheme",
            "mrac",
            "--out",
            o,
        ];
        args.extend_from_slice(extra);
        let start = std::time::Instant::now();
        let r = run(&args);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{extra:?}: {err}");
        assert!(
            err.lines().count() == 1 && err.len() <= 200 && err.contains(wanted),
            "{extra:?}: {err}"
        );
        assert!(
            start.elapsed().as_secs_f64() < 5.0,
            "{extra:?} took {:?}",
            start.elapsed()
        );
        assert!(!out.exists(), "{extra:?} wrote {}", out.display());
    }
}

/// `--out` is refused when it holds anything but a previous output; a previous
/// output is replaced: its generated files go (no stale one stays), others stay.
#[test]
fn out_dir_must_be_new_empty_or_a_previous_output() {
    let root = std::env::temp_dir().join(format!("rotorproof-outdir-{}", std::process::id()));
    let foreign = root.join("mine");
    std::fs::create_dir_all(&foreign).unwrap();
    std::fs::write(foreign.join("notes.txt"), "mine").unwrap();
    let r = run(&[
        "generate",
        "models/quad-x.json",
        "--scheme",
        "mrac",
        "--out",
        foreign.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(
        r.status.code() == Some(2)
            && err.contains("is not empty and is not a previous output of generate"),
        "{err}"
    );
    assert_eq!(
        std::fs::read_dir(&foreign).unwrap().count(),
        1,
        "the foreign directory is untouched"
    );

    let out = root.join("quad-x-mrac");
    let generate = |scheme: &str, model: &str| {
        run(&[
            "generate",
            model,
            "--scheme",
            scheme,
            "--c-api",
            "--out",
            out.to_str().unwrap(),
        ])
    };
    assert!(
        generate("failure", "models/hexa-nnppnp.json")
            .status
            .success()
    );
    let stale = out.join("src/stale.rs");
    std::fs::write(
        &stale,
        "// @generated by rotorproof from models/x.json — do not edit\n",
    )
    .unwrap();
    std::fs::write(out.join("Cargo.lock"), "# kept: not generated\n").unwrap();
    let r = generate("mrac", "models/quad-x.json");
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert!(!stale.exists(), "a stale generated file survived");
    assert!(
        out.join("Cargo.lock").exists(),
        "a file without the banner was removed"
    );
    let committed = Path::new(env!("CARGO_MANIFEST_DIR")).join("generated/quad-x-mrac");
    for rel in COMMITTED_FILES {
        assert!(
            std::fs::read(out.join(rel)).unwrap() == std::fs::read(committed.join(rel)).unwrap(),
            "{rel}"
        );
    }
    let _ = std::fs::remove_dir_all(&root);
}

/// The corners of every option range give crates that compile (one offline
/// `cargo build` of a two-crate workspace in a temporary directory).
#[test]
fn crates_from_extreme_options_compile() {
    let root = std::env::temp_dir().join(format!("rotorproof-extreme-{}", std::process::id()));
    std::fs::create_dir_all(&root).unwrap();
    std::fs::write(
        root.join("Cargo.toml"),
        "[workspace]\nmembers = [\"hi-mrac\", \"lo-failure\"]\nresolver = \"3\"\n",
    )
    .unwrap();
    let crates: [(&str, &[&str]); 2] = [
        (
            "hi-mrac",
            &[
                "models/quad-x.json",
                "--scheme",
                "mrac",
                "--compensator",
                "--pole",
                "1000",
                "--sample-time",
                "1e-6",
                "--gamma",
                "1e6",
                "--basis",
                "1e-3,1e4,1,2,3,4,5,6",
            ],
        ),
        (
            "lo-failure",
            &[
                "models/hexa-nnppnp.json",
                "--scheme",
                "failure",
                "--pole",
                "1/1000",
                "--sample-time",
                "1",
                "--basis",
                "1e4,1e-3",
            ],
        ),
    ];
    for (name, opts) in crates {
        let out = root.join(name);
        let mut args = vec!["generate"];
        args.extend_from_slice(opts);
        args.extend(["--out", out.to_str().unwrap()]);
        let r = run(&args);
        assert!(
            r.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&r.stderr)
        );
        let constants = std::fs::read_to_string(out.join("src/constants.rs")).unwrap();
        assert!(
            !constants.contains("inf") && !constants.contains("NaN"),
            "{name}: a non-finite constant"
        );
    }
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let build = Command::new(cargo)
        .args(["build", "--offline", "--quiet"])
        .current_dir(&root)
        .env("CARGO_TARGET_DIR", root.join("target"))
        .output()
        .expect("cargo runs");
    assert!(
        build.status.success(),
        "{}",
        String::from_utf8_lossy(&build.stderr)
    );
    let _ = std::fs::remove_dir_all(&root);
}

//! `generate`: writes the crate that generated/ holds, byte for byte; bad input
//! is one line on stderr and exit 2.

use std::path::Path;
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rotorproof")).args(args).current_dir(env!("CARGO_MANIFEST_DIR")).output().expect("runs")
}

#[test]
fn generate_writes_the_committed_crate() {
    let out = std::env::temp_dir().join(format!("rotorproof-generate-{}", std::process::id())).join("quad-x-mrac");
    let o = run(&["generate", "models/quad-x.json", "--scheme", "mrac", "--out", out.to_str().expect("utf-8")]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let committed = Path::new(env!("CARGO_MANIFEST_DIR")).join("generated/quad-x-mrac");
    for rel in ["Cargo.toml", "README.md", "src/constants.rs", "src/lib.rs", "tests/closed_loop.rs"] {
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
        &["generate", "models/quad-x.json", "--scheme", "bogus", "--out", "/tmp/x"],
        &["generate", "models/hexa-nnppnp.json", "--scheme", "failure", "--out", "/tmp/x", "--patterns", "{2}"],
        &["generate", "models/hexa-nnppnp.json", "--scheme", "failure", "--out", "/tmp/x", "--patterns", "{1,6}"],
        &["generate", "models/hexa-nnppnp.json", "--scheme", "failure", "--out", "/tmp/x", "--patterns", "{1"],
        &["generate", "models/hexa-nnppnp.json", "--scheme", "failure", "--out", "/tmp/x", "--patterns", "{0}"],
        &["generate", "models/hexa-nnppnp.json", "--scheme", "failure", "--out", "/tmp/x", "--compensator"],
        &["generate", "models/hexa-nnppnp.json", "--scheme", "failure", "--out", "/tmp/x", "--gamma", "5"],
        &["generate", "models/quad-x.json", "--scheme", "mrac", "--out", "/tmp/x", "--condition", "cruise_x speed=12"],
        &["generate", "models/quad-x.json", "--scheme", "mrac", "--out", "/tmp/x", "--pole", "0"],
        &["generate", "models/quad-x.json", "--scheme", "mrac", "--out", "/tmp/x", "--pole", "fast"],
        &["generate", "models/quad-x.json", "--scheme", "mrac", "--out", "/tmp/x", "--basis", "-1"],
        &["generate", "models/quad-x.json", "--scheme", "mrac", "--out", "/tmp/x", "--gamma", "-1"],
        &["generate", "models/hexa-nnppnp.json", "--scheme", "distributed", "--out", "/tmp/x", "--patterns", "{1}"],
        &["generate", "models/no-such.json", "--scheme", "mrac", "--out", "/tmp/x"],
        &["generate", "models/quad-x.json", "--scheme", "mrac", "--out", "/tmp/x", "--condition", "nowhere"],
        &["generate", "models/quad-x.json", "--scheme", "mrac", "--out", "/tmp/x", "--sample-time", "-1"],
        &["generate", "models/quad-x.json", "--scheme", "mrac", "--out", "/tmp/9bad"],
        &["generate", "models/quad-x.json", "--scheme", "mrac", "--out", "/tmp/x", "--frobnicate"],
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
    let o = run(&["generate", "models/hexa-nnppnp.json", "--scheme", "failure", "--out", "/tmp/x", "--patterns", "{1},{2}"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("{2}") && err.contains("not compensable"), "{err}");
}

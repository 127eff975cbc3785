//! Shared helpers for the integration tests.
#![allow(dead_code)]

pub mod cone;

use std::process::{Command, Output};

/// Runs the rotorproof binary with `args`.
pub fn rotorproof(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rotorproof"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the rotorproof binary runs")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The `*.json` files of a directory of the checkout, as relative paths, sorted.
pub fn model_files(dir: &str) -> Vec<String> {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/");
    let mut v: Vec<String> = std::fs::read_dir(format!("{root}{dir}"))
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .map(|p| format!("{dir}/{}", p.file_name().unwrap().to_string_lossy()))
        .collect();
    v.sort();
    v
}

/// `verify … --json`, parsed.
pub fn verify_json(args: &[&str]) -> serde_json::Value {
    let mut all = vec!["verify"];
    all.extend_from_slice(args);
    all.push("--json");
    let o = rotorproof(&all);
    assert!(
        o.status.code().is_some_and(|c| c <= 1),
        "verify {args:?} failed: {}",
        stderr(&o)
    );
    serde_json::from_slice(&o.stdout).expect("verify --json prints JSON")
}

/// The compensable patterns of a `verify --json` report, as sorted rotor lists.
pub fn compensable_sets(report: &serde_json::Value) -> Vec<Vec<usize>> {
    report["failures"]["patterns"]
        .as_array()
        .expect("patterns array")
        .iter()
        .filter(|p| p["compensable"] == true)
        .map(|p| {
            p["failed"]
                .as_array()
                .unwrap()
                .iter()
                .map(|r| r.as_u64().unwrap() as usize)
                .collect()
        })
        .collect()
}

/// A command line's words; double quotes group words (the README's `--name "…"`).
pub fn words(line: &str) -> Vec<String> {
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

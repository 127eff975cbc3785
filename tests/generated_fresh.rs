//! Every crate under generated/ is exactly what `rotorproof generate` produces
//! today from its model: a template, model or generator edit that is not
//! regenerated fails here, naming the file.

use rotorproof_codegen::Recorded;
use rotorproof_engine::crate_files;
use std::path::{Path, PathBuf};

fn generated_crates(root: &Path) -> Vec<PathBuf> {
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(root.join("generated"))
        .expect("generated/ exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("Cargo.toml").is_file())
        .collect();
    dirs.sort();
    dirs
}

/// Files on disk (relative, '/'-separated) that `generate` would not write, build
/// products aside.
fn stray_files(dir: &Path, expected: &[String]) -> Vec<String> {
    let mut stack = vec![dir.to_path_buf()];
    let mut stray = Vec::new();
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).expect("readable").flatten() {
            let p = entry.path();
            // Build products of the crate or its c-api/ package, not sources.
            if entry.file_name() == "target" || entry.file_name() == "Cargo.lock" {
                continue;
            }
            if p.is_dir() {
                stack.push(p);
                continue;
            }
            let rel = p
                .strip_prefix(dir)
                .expect("inside")
                .to_string_lossy()
                .replace('\\', "/");
            if !expected.contains(&rel) {
                stray.push(rel);
            }
        }
    }
    stray
}

fn check_crate(root: &Path, dir: &Path) -> Vec<String> {
    let name = dir
        .file_name()
        .and_then(|n| n.to_str())
        .expect("utf-8 name")
        .to_string();
    let cargo = std::fs::read_to_string(dir.join("Cargo.toml")).expect("Cargo.toml");
    let recorded = Recorded::parse(&cargo).unwrap_or_else(|e| panic!("{name}/Cargo.toml: {e}"));
    let text = std::fs::read_to_string(root.join(&recorded.model))
        .unwrap_or_else(|e| panic!("{name}: {}: {e}", recorded.model));
    let o = recorded.options(&text, &name);
    let files = crate_files(&o).unwrap_or_else(|e| panic!("{name}: generate failed: {e}"));
    let mut stale: Vec<String> = files
        .iter()
        .filter(|(rel, contents)| {
            std::fs::read(dir.join(rel)).ok().as_deref() != Some(contents.as_bytes())
        })
        .map(|(rel, _)| format!("generated/{name}/{rel} differs"))
        .collect();
    let expected: Vec<String> = files.into_iter().map(|(rel, _)| rel).collect();
    stale.extend(
        stray_files(dir, &expected)
            .into_iter()
            .map(|rel| format!("generated/{name}/{rel} is not generated")),
    );
    stale
}

#[test]
fn every_generated_crate_is_fresh() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let crates = generated_crates(root);
    assert!(!crates.is_empty(), "generated/ holds no crate");
    let stale: Vec<String> = crates.iter().flat_map(|d| check_crate(root, d)).collect();
    assert!(
        stale.is_empty(),
        "stale generated files (run `cargo run --release -- generate MODEL --scheme SCHEME --out generated/NAME`):\n{}",
        stale.join("\n")
    );
}

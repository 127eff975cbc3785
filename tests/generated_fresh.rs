//! Every crate under generated/ is exactly what `rotorproof generate` produces
//! today from its model: a template, model or generator edit that is not
//! regenerated fails here, naming the file.

use rotorproof_codegen::{Options, Scheme, generate};
use std::path::{Path, PathBuf};

/// `key = "value"` or `key = value` from the crate's `[package.metadata.rotorproof]`.
fn metadata(cargo_toml: &str, key: &str) -> Option<String> {
    let section = cargo_toml.split("[package.metadata.rotorproof]").nth(1)?;
    let line = section.lines().find(|l| l.split('=').next().map(str::trim) == Some(key))?;
    Some(line.split_once('=')?.1.trim().trim_matches('"').to_string())
}

fn generated_crates(root: &Path) -> Vec<PathBuf> {
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(root.join("generated"))
        .expect("generated/ exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("Cargo.toml").is_file())
        .collect();
    dirs.sort();
    dirs
}

/// Files on disk (relative, '/'-separated) that `generate` would not write.
fn stray_files(dir: &Path, expected: &[String]) -> Vec<String> {
    let mut stack = vec![dir.to_path_buf()];
    let mut stray = Vec::new();
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).expect("readable").flatten() {
            let p = entry.path();
            if p.is_dir() {
                stack.push(p);
                continue;
            }
            let rel = p.strip_prefix(dir).expect("inside").to_string_lossy().replace('\\', "/");
            if !expected.contains(&rel) {
                stray.push(rel);
            }
        }
    }
    stray
}

fn check_crate(root: &Path, dir: &Path) -> Vec<String> {
    let name = dir.file_name().and_then(|n| n.to_str()).expect("utf-8 name").to_string();
    let cargo = std::fs::read_to_string(dir.join("Cargo.toml")).expect("Cargo.toml");
    let field = |k: &str| metadata(&cargo, k).unwrap_or_else(|| panic!("{name}/Cargo.toml: no metadata '{k}'"));
    let model = field("model");
    let text = std::fs::read_to_string(root.join(&model)).unwrap_or_else(|e| panic!("{name}: {model}: {e}"));
    let scheme = Scheme::parse(&field("scheme")).expect("known scheme");
    let mut o = Options::new(&model, &text, scheme, &name);
    let condition = field("condition");
    o.condition = &condition;
    o.sample_time = field("sample_time").parse().expect("sample_time is a number");
    let files = generate(&o).unwrap_or_else(|e| panic!("{name}: generate failed: {e}"));
    let mut stale: Vec<String> = files
        .iter()
        .filter(|(rel, contents)| std::fs::read(dir.join(rel)).ok().as_deref() != Some(contents.as_bytes()))
        .map(|(rel, _)| format!("generated/{name}/{rel} differs"))
        .collect();
    let expected: Vec<String> = files.into_iter().map(|(rel, _)| rel).collect();
    stale.extend(stray_files(dir, &expected).into_iter().map(|rel| format!("generated/{name}/{rel} is not generated")));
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

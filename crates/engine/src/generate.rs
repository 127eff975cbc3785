//! `generate`: a controller crate from a model file, written under the
//! request's `out` directory (the engine writes the files; the report lists them).

use crate::input::{Format, read_text};
use crate::{EngineError, Outcome, Progress};
use rotorproof_codegen::robust::Law;
use rotorproof_codegen::{Options, Scheme};
use rotorproof_field::{Q, quote};
use serde::Serialize;
use std::io::{BufRead, BufReader, Read};
use std::path::{Path, PathBuf};

/// What `generate` is asked.
#[derive(Debug, Clone, PartialEq)]
pub struct GenerateRequest {
    pub model: PathBuf,
    pub scheme: Scheme,
    /// The crate directory; its last component is the package name.
    pub out: PathBuf,
    /// An envelope condition by name; default "hover".
    pub condition: Option<String>,
    /// Seconds; default 0.001.
    pub sample_time: Option<f64>,
    /// The failure scheme's patterns (rotors from 1); default every compensable one.
    pub patterns: Option<Vec<Vec<usize>>>,
    /// Angular frequencies of the failure-signal basis.
    pub basis: Option<Vec<f64>>,
    /// ξ_m = diag((s + A)^k), exact, positive.
    pub pole: Option<Q>,
    /// Design for G·W_c with the thrust lag of (7.11).
    pub compensator: bool,
    /// The default adaptation gains.
    pub gamma: Option<f64>,
    /// mrac, distributed: the preset of the robust modifications, and overrides of it.
    pub law: Law,
    pub dead_zone: Option<f64>,
    pub sigma: Option<f64>,
    pub radius: Option<f64>,
    /// Also the C API package (`c-api/`: a static library and its header).
    pub c_api: bool,
}

/// The files written.
#[derive(Debug, Serialize, schemars::JsonSchema)]
pub struct GenerateReport {
    #[serde(skip)]
    pub outcome: Outcome,
    /// Every file written, as paths under `out`.
    pub written: Vec<String>,
}

/// Renders the crate and writes its files.
pub fn generate(
    req: &GenerateRequest,
    progress: &dyn Progress,
) -> Result<GenerateReport, EngineError> {
    let args = req;
    let text = read_text(&args.model, Format::Model)?;
    let name = crate_name(&args.out)?;
    let model_path = banner_path(&args.model);
    let mut o = Options::new(&model_path, &text, args.scheme, &name);
    if let Some(c) = &args.condition {
        o.condition = c;
    }
    if let Some(t) = args.sample_time {
        o.sample_time = t;
    }
    o.patterns = args.patterns.as_deref();
    if let Some(b) = &args.basis {
        o.basis_frequencies = b;
    }
    if let Some(a) = &args.pole {
        o.shift = a.clone();
    }
    o.compensator = args.compensator;
    o.c_api = args.c_api;
    if let Some(g) = args.gamma {
        o.gamma = g;
    }
    o.robust = args.law.preset();
    if let Some(v) = args.dead_zone {
        o.robust.dead_zone = v;
    }
    if let Some(v) = args.sigma {
        o.robust.sigma = v;
    }
    if let Some(v) = args.radius {
        o.robust.radius = v;
    }
    progress.begin("deriving the controller", 1);
    let files = crate::crate_files(&o)?;
    progress.finish();
    prepare_out(&args.out)?;
    let written = files
        .iter()
        .map(|(rel, contents)| write(&args.out, rel, contents))
        .collect::<Result<_, _>>()?;
    Ok(GenerateReport {
        outcome: Outcome::Ok,
        written,
    })
}

/// The last component of `out`, which must be a valid package name.
fn crate_name(out: &Path) -> Result<String, EngineError> {
    let name = out.file_name().and_then(|n| n.to_str()).unwrap_or_default();
    let valid = !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
        && name.starts_with(|c: char| c.is_ascii_alphabetic());
    if valid {
        Ok(name.to_string())
    } else {
        Err(EngineError::Input(format!(
            "out: {} does not end in a valid crate name",
            quote(&out.display().to_string())
        )))
    }
}

/// `out` must be new, empty, or a previous output of `generate`: its Cargo.toml
/// opens with the @generated banner and holds `[package.metadata.rotorproof]`.
/// A previous output's generated files are removed first, so none goes stale;
/// files without the banner (a Cargo.lock, a target/ of its own) are left alone.
fn prepare_out(out: &Path) -> Result<(), EngineError> {
    let shown = || quote(&out.display().to_string());
    if out.exists() && !out.is_dir() {
        return Err(EngineError::Input(format!(
            "out: {} is a file, not a directory",
            shown()
        )));
    }
    let Ok(mut entries) = std::fs::read_dir(out) else {
        return Ok(());
    };
    if entries.next().is_none() {
        return Ok(());
    }
    let manifest = out.join("Cargo.toml");
    // A regular file only: opening a FIFO would block.
    let cargo = manifest
        .is_file()
        .then(|| read_text(&manifest, Format::Manifest).ok())
        .flatten()
        .unwrap_or_default();
    if !(opens_with_banner(&manifest) && cargo.contains("[package.metadata.rotorproof]")) {
        return Err(EngineError::Input(format!(
            "out: {} is not empty and is not a previous output of generate (no [package.metadata.rotorproof] in its Cargo.toml); give a new or empty directory",
            shown()
        )));
    }
    remove_generated(out)
}

/// Whether the file's first line is the @generated banner of rotorproof.
fn opens_with_banner(path: &Path) -> bool {
    let Ok(file) = std::fs::File::open(path) else {
        return false;
    };
    let mut first = String::new();
    // At most one short line is read, whatever the file's size.
    let _ = BufReader::new(file.take(512)).read_line(&mut first);
    first.contains("@generated by rotorproof from")
}

/// Removes the files under `dir` that open with the banner (not descending into
/// target/), then the directories this leaves empty.
fn remove_generated(dir: &Path) -> Result<(), EngineError> {
    let fail = |p: &Path, e: std::io::Error| EngineError::io(p, e);
    for entry in std::fs::read_dir(dir).map_err(|e| fail(dir, e))? {
        let path = entry.map_err(|e| fail(dir, e))?.path();
        if path.is_dir() && !path.is_symlink() {
            if path.file_name().is_some_and(|n| n != "target") {
                remove_generated(&path)?;
                let _ = std::fs::remove_dir(&path); // only succeeds when empty
            }
        } else if opens_with_banner(&path) {
            std::fs::remove_file(&path).map_err(|e| fail(&path, e))?;
        }
    }
    Ok(())
}

/// The model as the banner names it: forward slashes, no leading "./".
fn banner_path(model: &Path) -> String {
    let s = model.to_string_lossy().replace('\\', "/");
    s.strip_prefix("./").unwrap_or(&s).to_string()
}

fn write(out: &Path, rel: &str, contents: &str) -> Result<String, EngineError> {
    let path = out.join(rel);
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| EngineError::io(dir, e))?;
    }
    std::fs::write(&path, contents).map_err(|e| EngineError::io(&path, e))?;
    Ok(path.display().to_string())
}

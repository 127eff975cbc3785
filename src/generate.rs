//! `generate`: a controller crate from a model file, written under `--out`.

use crate::cli::GenerateArgs;
use rotorproof_codegen::{Options, generate};
use std::path::Path;

/// Renders the crate and writes its files; the error is one line for stderr.
pub fn run(args: &GenerateArgs) -> Result<Vec<String>, String> {
    let text = std::fs::read_to_string(&args.model).map_err(|e| format!("{}: {e}", args.model.display()))?;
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
    if let Some(g) = args.gamma {
        o.gamma = g;
    }
    let files = generate(&o).map_err(|e| e.to_string())?;
    files.iter().map(|(rel, contents)| write(&args.out, rel, contents)).collect()
}

/// The last component of `--out`, which must be a valid package name.
fn crate_name(out: &Path) -> Result<String, String> {
    let name = out.file_name().and_then(|n| n.to_str()).unwrap_or_default();
    let valid = !name.is_empty()
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
        && name.starts_with(|c: char| c.is_ascii_alphabetic());
    if valid { Ok(name.to_string()) } else { Err(format!("--out: '{}' does not end in a valid crate name", out.display())) }
}

/// The model as the banner names it: forward slashes, no leading "./".
fn banner_path(model: &Path) -> String {
    let s = model.to_string_lossy().replace('\\', "/");
    s.strip_prefix("./").unwrap_or(&s).to_string()
}

fn write(out: &Path, rel: &str, contents: &str) -> Result<String, String> {
    let path = out.join(rel);
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    std::fs::write(&path, contents).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path.display().to_string())
}

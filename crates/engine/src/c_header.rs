//! The C header of a generated crate's C API, by cbindgen, and the crate's complete
//! file list (codegen's files and the header): what `generate` writes and what the
//! freshness test compares. Here and not in codegen because cbindgen parses sources
//! only from files: the package source is written to a temporary file for the call.

use crate::EngineError;
use rotorproof_codegen::{C_API_SOURCE, Options, c_api_header, generated_banner};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Every file of the crate `o` asks for, in a fixed order: codegen's, then the header.
pub fn crate_files(o: &Options<'_>) -> Result<Vec<(String, String)>, EngineError> {
    let mut files = rotorproof_codegen::generate(o).map_err(EngineError::input)?;
    if o.c_api {
        let source = files
            .iter()
            .find(|(p, _)| p == C_API_SOURCE)
            .map(|(_, t)| t.clone())
            .ok_or_else(|| EngineError::Input(format!("c-api: no {C_API_SOURCE}")))?;
        let banner = generated_banner(o.model_path, "//");
        files.push((
            c_api_header(o.crate_name),
            header(&source, o.crate_name, &banner)?,
        ));
    }
    Ok(files)
}

/// cbindgen on `source`, through a temporary file removed afterwards.
fn header(source: &str, crate_name: &str, banner: &str) -> Result<String, EngineError> {
    static CALLS: AtomicUsize = AtomicUsize::new(0);
    let call = CALLS.fetch_add(1, Ordering::Relaxed);
    let path = std::env::temp_dir().join(format!(
        "rotorproof-cbindgen-{}-{call}.rs",
        std::process::id()
    ));
    let fail = |e: &dyn std::fmt::Display| EngineError::Input(format!("c-api header: {e}"));
    std::fs::write(&path, source).map_err(|e| EngineError::io(&path, e))?;
    let bindings = cbindgen::Builder::new()
        .with_config(config(&crate_name.replace('-', "_"), banner))
        .with_src(&path)
        .generate();
    let _ = std::fs::remove_file(&path);
    let mut bytes = Vec::new();
    bindings.map_err(|e| fail(&e))?.write(&mut bytes);
    String::from_utf8(bytes).map_err(|e| fail(&e))
}

/// C, usable from C++ (`extern "C"` guards), with the Rust doc comments, opening with
/// the `@generated` banner.
fn config(lib: &str, banner: &str) -> cbindgen::Config {
    cbindgen::Config {
        header: Some(format!(
            "/* {} */\n/* The C API of {lib}: see c-api/src/lib.rs for the contract. */",
            banner.trim_start_matches("// ")
        )),
        include_guard: Some(format!("{}_H", lib.to_uppercase())),
        language: cbindgen::Language::C,
        cpp_compat: true,
        documentation: true,
        usize_is_size_t: true,
        no_includes: true,
        sys_includes: vec!["stdbool.h".into(), "stdint.h".into()],
        ..cbindgen::Config::default()
    }
}

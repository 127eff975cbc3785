//! [`generate`]: checks the options and hands them to their scheme.

use crate::options::check_options;
use crate::{CodegenError, Options, Scheme};
use rotorproof_airframe::parse_model;

/// The generated crate's files, in a fixed order: the scheme's, then the C API's.
pub fn generate(o: &Options<'_>) -> Result<Vec<(String, String)>, CodegenError> {
    let mut files = scheme_files(o)?;
    if o.c_api {
        let c = crate::c_api::files(o, &files)?;
        files.extend(c);
    }
    Ok(files)
}

/// The files of the crate itself.
fn scheme_files(o: &Options<'_>) -> Result<Vec<(String, String)>, CodegenError> {
    let airframe =
        parse_model(o.model_text).map_err(|e| CodegenError(format!("{}: {e}", o.model_path)))?;
    check_options(o)?;
    if o.patterns.is_some() && o.scheme != Scheme::Failure {
        return Err(CodegenError(format!(
            "patterns: only the failure scheme takes patterns (the {} scheme serves every compensable one)",
            o.scheme.name()
        )));
    }
    match o.scheme {
        Scheme::Mrac => crate::mrac::generate(o, &airframe),
        Scheme::Failure => crate::failure::generate(o, &airframe),
        Scheme::Distributed => crate::distributed::generate(o, &airframe),
    }
}

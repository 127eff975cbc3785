//! `import px4` and `export px4`: the engine does the work; this prints the model or the
//! script, the notes (stderr) and writes `--out`.

use crate::cli::ImportPx4Args;
use crate::exit::{Exit, bad};
use crate::print::{notes_text, print_err, print_out};
use rotorproof_engine::import::{export_px4_file, import_px4};
use std::path::Path;

pub fn import(args: &ImportPx4Args, quiet: bool) -> Exit {
    if let Some(out) = &args.out
        && out.exists()
        && !args.force
    {
        eprintln!(
            "error: --out {}: the file exists (give --force to overwrite it)",
            out.display()
        );
        return Exit::BadInput;
    }
    let report = match import_px4(&args.request) {
        Ok(r) => r,
        Err(e) => return bad(&e),
    };
    if !quiet {
        print_err(&notes_text(&report.notes));
    }
    match &args.out {
        None => print_out(&report.model),
        Some(out) => {
            if let Err(e) = std::fs::write(out, &report.model) {
                eprintln!("error: --out {}: cannot write: {e}", out.display());
                return Exit::BadInput;
            }
            if !quiet {
                eprintln!("wrote {}", out.display());
            }
        }
    }
    Exit::Ok
}

pub fn export(model: &Path) -> Exit {
    match export_px4_file(model) {
        Ok(script) => {
            print_out(&script);
            Exit::Ok
        }
        Err(e) => bad(&e),
    }
}

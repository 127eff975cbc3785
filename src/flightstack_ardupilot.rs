//! `import ardupilot` and `export ardupilot`: the request to the engine and the printing
//! (model or script on stdout or in `--out`, notes on stderr).

use crate::cli_ardupilot::{ExportArgs, ImportArgs};
use crate::exit::{Exit, bad};
use crate::print::{notes_text, print_out};
use rotorproof_engine::import::{
    ArdupilotExportRequest, OptionNames, export_ardupilot, import_ardupilot,
};
use std::path::PathBuf;

/// Writes `text` to `out` (new file unless `force`) or stdout.
fn emit(text: &str, out: Option<&PathBuf>, force: bool, quiet: bool) -> Exit {
    let Some(path) = out else {
        print_out(text);
        return Exit::Ok;
    };
    use std::io::Write;
    let file = if force {
        std::fs::File::create(path)
    } else {
        std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(path)
    };
    let result = file.and_then(|mut f| f.write_all(text.as_bytes()));
    match result {
        Ok(()) => {
            if !quiet {
                eprintln!("wrote {}", path.display());
            }
            Exit::Ok
        }
        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
            eprintln!(
                "error: --out {}: exists (give --force to overwrite)",
                path.display()
            );
            Exit::BadInput
        }
        Err(e) => {
            eprintln!("error: --out {}: cannot write: {e}", path.display());
            Exit::BadInput
        }
    }
}

pub fn run_import(args: &ImportArgs, quiet: bool) -> Exit {
    match import_ardupilot(&args.request) {
        Err(e) => bad(&e),
        Ok(r) => {
            let exit = emit(&r.model, args.out.as_ref(), args.force, quiet);
            if !quiet && exit == Exit::Ok {
                eprint!("{}", notes_text(&r.notes));
            }
            exit
        }
    }
}

pub fn run_export(args: &ExportArgs, quiet: bool) -> Exit {
    let req = ArdupilotExportRequest {
        model: args.model.clone(),
        rotate_deg: args.rotate_deg.clone(),
        names: OptionNames::new(crate::cli::flag_of),
    };
    match export_ardupilot(&req) {
        Err(e) => bad(&e),
        Ok(r) => {
            let exit = emit(&r.script, args.out.as_ref(), args.force, quiet);
            if !quiet && exit == Exit::Ok {
                eprint!("{}", notes_text(&r.notes));
            }
            exit
        }
    }
}

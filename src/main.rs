//! rotorproof: exact design verification for adaptive multirotor control.
//! The command line is the only place that parses arguments and prints: it
//! turns the arguments into an engine request (src/request.rs), calls
//! rotorproof-engine, renders the report (text, or JSON by serde) and maps its
//! [`Outcome`] to the exit code. It writes the DOT file and the plot; the
//! engine writes the other outputs.

mod cli;
mod progress;
mod prove;
mod report;
mod request;
mod simulate;

use rotorproof_engine::{self as engine, EngineError, Outcome};
use std::process::ExitCode;

/// Exit codes: 0 verified, 1 a stated expectation or proof failed, 2 bad input.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Exit {
    Ok = 0,
    Failed = 1,
    BadInput = 2,
}

fn main() -> ExitCode {
    // A non-UTF-8 argument is a usage error, not a panic (std::env::args panics).
    let args: Result<Vec<String>, _> = std::env::args_os()
        .skip(1)
        .map(|a| a.into_string())
        .collect();
    let args = match args {
        Ok(a) => a,
        Err(bad) => {
            let shown = rotorproof_field::quote(&bad.to_string_lossy());
            eprintln!(
                "error: argument {shown} is not valid UTF-8 (run 'rotorproof help' for usage)"
            );
            return ExitCode::from(Exit::BadInput as u8);
        }
    };
    let code = match cli::parse(&args) {
        Err(e) => {
            eprintln!("error: {e} (run 'rotorproof help' for usage)");
            Exit::BadInput
        }
        Ok(cmd) => run(cmd),
    };
    ExitCode::from(code as u8)
}

/// Writes to stdout; a closed pipe (`| head`) is not an error worth a panic.
fn print_out(text: &str) {
    use std::io::Write;
    let _ = std::io::stdout().lock().write_all(text.as_bytes());
}

/// Writes to stderr, one diagnostic per line.
fn print_err(text: &str) {
    use std::io::Write;
    let _ = std::io::stderr().lock().write_all(text.as_bytes());
}

impl From<Outcome> for Exit {
    fn from(o: Outcome) -> Exit {
        match o {
            Outcome::Ok => Exit::Ok,
            Outcome::Failed => Exit::Failed,
            Outcome::BadInput => Exit::BadInput,
        }
    }
}

/// An engine error: one line on stderr, exit 2.
fn bad(e: &EngineError) -> Exit {
    eprintln!("error: {e}");
    Exit::BadInput
}

fn run(cmd: cli::Command) -> Exit {
    // The cli helper's `--quiet` feeds this.
    let bar = progress::Bar::new(false);
    match cmd {
        cli::Command::Help => {
            print_out(&format!("{}\n", cli::USAGE));
            Exit::Ok
        }
        cli::Command::Prove(args) => match engine::prove(&request::prove(&args), &bar) {
            Ok(r) => {
                print_out(&prove::prove_text(&r));
                r.outcome.into()
            }
            Err(e) => bad(&e),
        },
        cli::Command::CheckCert(path, model) => {
            match engine::check_cert(&request::check_cert(&path, model.as_deref()), &bar) {
                Ok(r) => {
                    let (out, err) = prove::check_cert_text(&r);
                    print_out(&out);
                    print_err(&err);
                    r.outcome.into()
                }
                Err(e) => bad(&e),
            }
        }
        cli::Command::Simulate(args) => match engine::simulate(&request::simulate(&args), &bar) {
            Ok(r) => {
                drop(bar);
                for w in &r.warnings {
                    eprintln!("warning: {w}");
                }
                if let Err(e) = simulate::plot(&args.out, &r) {
                    eprintln!("error: {e}");
                    return Exit::BadInput;
                }
                print_out(&simulate::table(&r, &args.out));
                r.outcome.into()
            }
            Err(e) => bad(&e),
        },
        cli::Command::Generate(args) => match engine::generate(&request::generate(&args), &bar) {
            Ok(r) => {
                let lines: String = r.written.iter().map(|p| format!("wrote {p}\n")).collect();
                print_out(&report::fit(&lines));
                r.outcome.into()
            }
            Err(e) => bad(&e),
        },
        cli::Command::Audit => match engine::audit(&bar) {
            Ok(r) => {
                print_out(&report::audit_text(&r.findings));
                r.outcome.into()
            }
            Err(e) => bad(&e),
        },
        cli::Command::Verify(args) => match engine::verify(&request::verify(&args), &bar) {
            Err(e) => bad(&e),
            Ok(v) => {
                drop(bar);
                if let Some(path) = &args.dot
                    && let Err(e) = std::fs::write(path, v.lattice.to_dot())
                {
                    eprintln!("error: --dot {}: cannot write: {e}", path.display());
                    return Exit::BadInput;
                }
                let text = if args.json {
                    match serde_json::to_string_pretty(&v) {
                        Ok(json) => json + "\n",
                        Err(e) => return bad(&EngineError::input(e)),
                    }
                } else {
                    report::to_tables(&v, args.allocations)
                };
                print_out(&text);
                for b in &v.broken_expectations {
                    eprintln!("EXPECTATION FAILED: {b}");
                }
                v.outcome.into()
            }
        },
    }
}

//! rotorproof: exact design verification for adaptive multirotor control.
//! The command line is the only place that parses arguments and prints.

mod cli;
mod generate;
mod prove;
mod rebind;
mod report;
mod simulate;
mod verify;

use std::process::ExitCode;

/// Exit codes: 0 verified, 1 a stated expectation or proof failed, 2 bad input.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Exit {
    Ok = 0,
    Failed = 1,
    BadInput = 2,
}

fn main() -> ExitCode {
    // From args_os: a non-UTF-8 argument is a usage error, not a panic.
    let code = match cli::parse(std::env::args_os()) {
        Err(e) => {
            e.print();
            Exit::BadInput as u8
        }
        Ok(cli::Parsed::Printed(code)) => code,
        Ok(cli::Parsed::Run(globals, cmd)) => {
            cli::set_globals(globals);
            run(cmd) as u8
        }
    };
    ExitCode::from(code)
}

/// Writes to stdout; a closed pipe (`| head`) is not an error worth a panic.
fn print_out(text: &str) {
    use std::io::Write;
    let _ = std::io::stdout().lock().write_all(text.as_bytes());
}

fn run(cmd: cli::Command) -> Exit {
    match cmd {
        cli::Command::Prove(args) => prove::run(&args),
        cli::Command::CheckCert(path, model) => prove::check_cert(&path, model.as_deref()),
        cli::Command::Simulate(args) => simulate::run(&args),
        cli::Command::Generate(args) => match generate::run(&args) {
            Ok(written) => {
                print_out(
                    &written
                        .iter()
                        .map(|p| format!("wrote {p}\n"))
                        .collect::<String>(),
                );
                Exit::Ok
            }
            Err(e) => {
                eprintln!("error: {e}");
                Exit::BadInput
            }
        },
        cli::Command::Audit => match rotorproof_audit::audit() {
            Ok(findings) => {
                print_out(&report::audit_text(&findings));
                Exit::Ok
            }
            Err(e) => {
                eprintln!("error: {e}");
                Exit::BadInput
            }
        },
        cli::Command::Verify(args) => match verify::run(&args) {
            Err(e) => {
                eprintln!("error: {e}");
                Exit::BadInput
            }
            Ok((mut v, mut exit)) => {
                // A stated sign pattern must also be proved over the families of `prove`
                // (which are operating conditions only of an aircraft that hovers).
                let proved = if v.lattice.hovers {
                    prove::proof_expectations(&v.airframe)
                } else {
                    Ok(verify::unflyable_proof(&v.airframe))
                };
                match proved {
                    Ok(broken) if broken.is_empty() => {}
                    Ok(broken) => {
                        v.broken_expectations.extend(broken);
                        exit = Exit::Failed;
                    }
                    Err(e) => {
                        eprintln!("error: {e}");
                        return Exit::BadInput;
                    }
                }
                let text = if args.json {
                    let json = serde_json::to_string_pretty(&report::to_json(&v, args.allocations));
                    json.expect("JSON values serialize") + "\n"
                } else {
                    report::to_tables(&v, args.allocations, args.exact)
                };
                print_out(&text);
                // Diagnostics on stderr, after the results.
                eprint!("{}", report::expectation_lines(&v));
                exit
            }
        },
    }
}

//! rotorproof: exact design verification for adaptive multirotor control.
//! The command line is the only place that parses arguments and prints: it
//! turns the arguments into an engine request (src/request.rs), calls
//! rotorproof-engine, renders the report (text, or JSON by serde) and maps its
//! [`Outcome`] to the exit code. It writes the DOT file and the plot; the
//! engine writes the other outputs.

mod audit;
mod campaign;
mod check;
mod cli;
mod cli_ardupilot;
#[cfg(test)]
mod cli_doc;
mod cli_import;
mod exit;
mod flightstack_ardupilot;
mod flightstack_px4;
mod lock_in_place;
mod policy;
mod print;
mod progress;
mod prove;
mod report;
mod request;
mod search;
mod simulate;
mod survey;
mod survival;
mod text;
mod yaw_free;

use exit::{Exit, bad, in_flags};
use print::{print_err, print_out};
use rotorproof_controllers::LINKED;
use rotorproof_engine::{self as engine, EngineError, Outcome};
use std::process::ExitCode;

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
            match engine::in_pool(globals.jobs, || run(cmd)) {
                Ok(exit) => exit as u8,
                Err(e) => {
                    eprintln!("error: --jobs: {}", e.problem);
                    Exit::BadInput as u8
                }
            }
        }
    };
    ExitCode::from(code)
}

/// Writes the report as pretty JSON and a newline to stdout without building the
/// text first; a closed pipe is not an error (as in [`print_out`]).
fn write_json(value: &rotorproof_engine::VerifyReport) -> Result<(), serde_json::Error> {
    use std::io::Write;
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    let written = serde_json::to_writer_pretty(&mut out, value)
        .and_then(|()| out.write_all(b"\n").map_err(serde_json::Error::io))
        .and_then(|()| out.flush().map_err(serde_json::Error::io));
    match written {
        Err(e) if !e.is_io() => Err(e),
        _ => Ok(()),
    }
}

fn run(cmd: cli::Command) -> Exit {
    let quiet = cli::globals().quiet;
    let bar = progress::Bar::new(quiet);
    match cmd {
        cli::Command::Prove(args) => run_prove(&args, &bar),
        cli::Command::CheckCert(path, model) => run_check_cert(&path, model.as_deref(), &bar),
        cli::Command::Check(args) => run_check(&args, bar),
        cli::Command::Simulate(args) => run_simulate(&args, bar),
        cli::Command::Campaign(args) => {
            campaign_done(&args.out, engine::campaign(&args, &LINKED, &bar), bar)
        }
        cli::Command::CampaignMerge(args) => {
            campaign_done(&args.out, engine::campaign_merge(&args, &LINKED, &bar), bar)
        }
        cli::Command::CampaignShard(args) => run_campaign_shard(&args, bar),
        cli::Command::Generate(args) => run_generate(&args, &bar),
        cli::Command::ImportArdupilot(args) => flightstack_ardupilot::run_import(&args, quiet),
        cli::Command::ExportArdupilot(args) => flightstack_ardupilot::run_export(&args, quiet),
        cli::Command::Survey(args) => run_survey(&args, bar),
        cli::Command::Search(args) => run_search(&args, bar),
        cli::Command::ImportPx4(args) => flightstack_px4::import(&args, quiet),
        cli::Command::ExportPx4(model) => flightstack_px4::export(&model),
        cli::Command::Audit => run_audit(&bar),
        cli::Command::Report(args) => run_report(&args, bar, quiet),
        cli::Command::Verify(args) => run_verify(&args, bar, quiet),
    }
}

fn run_prove(args: &cli::ProveArgs, bar: &progress::Bar) -> Exit {
    match engine::prove(args, bar) {
        Ok(r) => {
            print_out(&prove::prove_text(&r));
            r.outcome.into()
        }
        Err(e) => bad(&e),
    }
}

fn run_check_cert(
    path: &std::path::Path,
    model: Option<&std::path::Path>,
    bar: &progress::Bar,
) -> Exit {
    match engine::check_cert(&request::check_cert(path, model), bar) {
        Ok(r) => {
            let (out, err) = prove::check_cert_text(&r);
            print_out(&out);
            print_err(&err);
            r.outcome.into()
        }
        Err(e) => bad(&e),
    }
}

fn run_check(args: &cli::CheckArgs, bar: progress::Bar) -> Exit {
    match engine::check(&args.request, &bar) {
        Ok(doc) => {
            drop(bar);
            check_done(args, &doc)
        }
        Err(e) => bad(&e),
    }
}

fn run_simulate(args: &cli::SimulateArgs, bar: progress::Bar) -> Exit {
    match engine::simulate(args, &LINKED, &bar) {
        Ok(r) => {
            drop(bar);
            for w in &r.warnings {
                eprintln!("warning: {}", in_flags(w));
            }
            if let Err(e) = simulate::plot(&args.out, &r) {
                eprintln!("error: {e}");
                return Exit::BadInput;
            }
            print_out(&simulate::table(&r, &args.out));
            r.outcome.into()
        }
        Err(e) => bad(&e),
    }
}

fn run_campaign_shard(args: &cli::CampaignShardArgs, bar: progress::Bar) -> Exit {
    match engine::campaign_shard(args, &LINKED, &bar) {
        Ok(r) => {
            drop(bar);
            print_out(&campaign::shard_line(&r));
            r.outcome.into()
        }
        Err(e) => bad(&e),
    }
}

fn run_generate(args: &cli::GenerateArgs, bar: &progress::Bar) -> Exit {
    match engine::generate(args, bar) {
        Ok(r) => {
            let lines: String = r.written.iter().map(|p| format!("wrote {p}\n")).collect();
            print_out(&text::fit(&lines));
            r.outcome.into()
        }
        Err(e) => bad(&e),
    }
}

fn run_survey(args: &cli::SurveyArgs, bar: progress::Bar) -> Exit {
    match engine::survey(&args.request, &bar) {
        Ok(r) => {
            drop(bar);
            print_report(
                args.json.then(|| serde_json::to_string_pretty(&r)),
                || survey::markdown(&r),
                r.outcome,
            )
        }
        Err(e) => bad(&e),
    }
}

fn run_search(args: &cli::SearchArgs, bar: progress::Bar) -> Exit {
    match engine::search(&args.request, &bar) {
        Ok(r) => {
            drop(bar);
            print_report(
                args.json.then(|| serde_json::to_string_pretty(&r)),
                || search::markdown(&r),
                r.outcome,
            )
        }
        Err(e) => bad(&e),
    }
}

fn run_audit(bar: &progress::Bar) -> Exit {
    match engine::audit(bar) {
        Ok(r) => {
            print_out(&audit::audit_text(&r));
            r.outcome.into()
        }
        Err(e) => bad(&e),
    }
}

/// `report`: its notes, the files it wrote, then its broken expectations.
fn run_report(args: &cli::ReportArgs, bar: progress::Bar, quiet: bool) -> Exit {
    match engine::report(args, &bar) {
        Ok(r) => {
            drop(bar);
            print_err(&report_notes(&r, quiet));
            let lines: String = r
                .written
                .iter()
                .map(|p| format!("wrote {}\n", p.display()))
                .collect();
            print_out(&lines);
            print_err(
                &r.broken_expectations
                    .iter()
                    .map(|b| format!("EXPECTATION FAILED: {b}\n"))
                    .collect::<String>(),
            );
            r.outcome.into()
        }
        Err(e) => bad(&e),
    }
}

/// `verify`: the DOT file, then the tables or JSON, then the expectation lines.
fn run_verify(args: &cli::VerifyArgs, bar: progress::Bar, quiet: bool) -> Exit {
    let v = match engine::verify(&request::verify(args), &bar) {
        Err(e) => return bad(&e),
        Ok(v) => v,
    };
    drop(bar);
    if let Some(path) = &args.dot
        && let Err(e) = std::fs::write(path, engine::lattice_dot(&v.document))
    {
        eprintln!("error: --dot {}: cannot write: {e}", path.display());
        return Exit::BadInput;
    }
    if let Some(path) = &args.dot
        && !quiet
    {
        eprintln!(
            "wrote {} (Graphviz DOT, the failure lattice: {} nodes)",
            path.display(),
            v.document.failures.patterns.len()
        );
    }
    if args.json {
        v.resolve_exact();
        // Streamed: a 16-rotor document is tens of megabytes of text.
        if let Err(e) = write_json(&v) {
            return bad(&EngineError::input(e));
        }
    } else {
        print_out(&report::to_tables(&v.document, args.exact));
    }
    // Diagnostics on stderr, after the results.
    print_err(&report::expectation_lines(&v.document));
    v.outcome.into()
}

/// `check`'s outputs: the JUnit file, then the text or JSON, then the annotations.
fn check_done(args: &cli::CheckArgs, doc: &engine::CheckDocument) -> Exit {
    if let Some(path) = &args.junit {
        let written = check::junit(doc)
            .to_string()
            .map_err(|e| e.to_string())
            .and_then(|xml| std::fs::write(path, xml).map_err(|e| e.to_string()));
        if let Err(e) = written {
            eprintln!("error: --junit {}: cannot write: {e}", path.display());
            return Exit::BadInput;
        }
    }
    let github = if args.github {
        check::github(doc)
    } else {
        String::new()
    };
    let exit = print_report(
        args.json.then(|| serde_json::to_string_pretty(doc)),
        || check::text(doc),
        doc.outcome,
    );
    print_out(&github);
    exit
}

/// The notes of a report's verify (unless quiet) and its "cannot hover" line, for stderr.
fn report_notes(r: &engine::ReportReport, quiet: bool) -> String {
    let notes = r.notes.iter().filter(|_| !quiet);
    notes
        .chain(r.hover_failure.iter())
        .map(|n| format!("{n}\n"))
        .collect()
}

/// A whole campaign flown or merged: its figures and its table.
fn campaign_done(
    out: &std::path::Path,
    report: Result<engine::CampaignReport, EngineError>,
    bar: progress::Bar,
) -> Exit {
    drop(bar);
    match report {
        Ok(r) => {
            if let Err(e) = campaign::figures(out, &r) {
                eprintln!("error: {e}");
                return Exit::BadInput;
            }
            print_out(&campaign::table(&r, out));
            r.outcome.into()
        }
        Err(e) => bad(&e),
    }
}

/// Prints a report: its JSON (`--json`, serialized by the caller) or its text; `outcome`
/// is the exit.
fn print_report(
    json: Option<serde_json::Result<String>>,
    text: impl FnOnce() -> String,
    outcome: Outcome,
) -> Exit {
    let text = match json {
        Some(Ok(json)) => json + "\n",
        Some(Err(e)) => return bad(&EngineError::input(e)),
        None => text(),
    };
    print_out(&text);
    outcome.into()
}

//! docs/cli.md: every subcommand's synopsis, description and options, rendered from
//! the clap definitions that also parse the arguments, so the reference cannot drift
//! from the parser (`--help` and `--version`, which every subcommand has, are left out).
//! A test in this file keeps the checked-in page fresh.

use clap::{Arg, Command};
use std::fmt::Write;

/// "`-j, --jobs N`", "`MODEL.json|FRAME`".
fn spelling(a: &Arg) -> String {
    let value = a
        .get_value_names()
        .map(|v| v.iter().map(|s| s.as_str()).collect::<Vec<_>>().join(" "));
    let takes = takes_values(a);
    let mut names: Vec<String> = Vec::new();
    if let Some(c) = a.get_short() {
        names.push(format!("-{c}"));
    }
    if let Some(l) = a.get_long() {
        names.push(format!("--{l}"));
    }
    let name = names.join(", ");
    match (name.is_empty(), value) {
        (true, Some(v)) => v,
        (true, None) => a.get_id().to_string().to_uppercase(),
        (false, Some(v)) if takes => format!("{name} {v}"),
        (false, _) => name,
    }
}

fn takes_values(a: &Arg) -> bool {
    a.get_num_args().is_some_and(|n| n.takes_values())
}

/// One option's line: its spelling, help, possible values and default.
fn option(a: &Arg) -> String {
    let help = a
        .get_long_help()
        .or_else(|| a.get_help())
        .map(|h| h.to_string().replace('\n', " "))
        .unwrap_or_default();
    let mut line = format!("- `{}`: {help}", spelling(a));
    let values: Vec<String> = a
        .get_possible_values()
        .iter()
        .filter(|v| !v.is_hide_set())
        .map(|v| format!("`{}`", v.get_name()))
        .collect();
    if !values.is_empty() && !a.is_hide_possible_values_set() {
        let _ = write!(line, " (one of {})", values.join(", "));
    }
    let defaults: Vec<String> = a
        .get_default_values()
        .iter()
        .map(|d| d.to_string_lossy().into_owned())
        .collect();
    if !defaults.is_empty() && !a.is_hide_default_value_set() && takes_values(a) {
        let _ = write!(line, " [default: {}]", defaults.join(", "));
    }
    line
}

fn section(s: &mut String, path: &str, c: &mut Command) {
    let _ = writeln!(s, "\n## `{path}`\n");
    if let Some(about) = c.get_long_about().or_else(|| c.get_about()) {
        let _ = writeln!(s, "{}\n", about.to_string().trim());
    }
    let usage = c.render_usage().to_string();
    let usage = usage.trim_start_matches("Usage: ");
    let _ = writeln!(s, "```text\n{usage}\n```\n");
    let args: Vec<&Arg> = c
        .get_arguments()
        .filter(|a| !a.is_hide_set() && !a.is_global_set())
        .filter(|a| !matches!(a.get_id().as_str(), "help" | "version"))
        .collect();
    for a in args {
        let _ = writeln!(s, "{}", option(a));
    }
    if let Some(after) = c.get_after_long_help().or_else(|| c.get_after_help()) {
        let _ = writeln!(s, "\n{}", after.to_string().trim());
    }
}

/// The whole page.
pub fn markdown(mut root: Command) -> String {
    root.build();
    let mut s = String::from(
        "<!-- @generated from the clap definitions in src/cli.rs by src/cli_doc.rs; do not edit: \
         ROTORPROOF_BLESS=1 cargo test --release --bin rotorproof cli_md -->\n\n\
         # The command line\n\nEvery subcommand of `rotorproof`, as `rotorproof COMMAND --help` \
         prints it.\n",
    );
    let globals: Vec<String> = root
        .get_arguments()
        .filter(|a| !a.is_hide_set() && a.is_global_set())
        .map(option)
        .collect();
    if !globals.is_empty() {
        let _ = writeln!(
            s,
            "\nOptions every subcommand takes:\n\n{}",
            globals.join("\n")
        );
    }
    let mut subs: Vec<Command> = root
        .get_subcommands()
        .filter(|c| !c.is_hide_set() && c.get_name() != "help")
        .cloned()
        .collect();
    for c in &mut subs {
        let path = format!("rotorproof {}", c.get_name());
        section(&mut s, &path, c);
    }
    s
}

#[cfg(test)]
mod tests {
    #[test]
    fn cli_md_is_fresh() {
        let fresh = super::markdown(crate::cli::definition());
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/cli.md");
        if std::env::var_os("ROTORPROOF_BLESS").is_some_and(|v| v == "1") {
            assert!(
                std::env::var_os("CI").is_none(),
                "ROTORPROOF_BLESS is refused under CI"
            );
            std::fs::write(path, &fresh).unwrap();
        }
        let shipped = std::fs::read_to_string(path).unwrap_or_default();
        assert!(
            shipped == fresh,
            "docs/cli.md is stale: run ROTORPROOF_BLESS=1 cargo test --release --bin rotorproof cli_md"
        );
    }

    /// Every subcommand and every one of its visible flags is on the page.
    #[test]
    fn cli_md_lists_every_flag() {
        let page = super::markdown(crate::cli::definition());
        let mut root = crate::cli::definition();
        root.build();
        for c in root.get_subcommands().filter(|c| c.get_name() != "help") {
            assert!(page.contains(&format!("## `rotorproof {}`", c.get_name())));
            let documented = |a: &&clap::Arg| {
                !a.is_hide_set() && !matches!(a.get_id().as_str(), "help" | "version")
            };
            for a in c.get_arguments().filter(documented) {
                if let Some(l) = a.get_long() {
                    assert!(page.contains(&format!("--{l}")), "{}: --{l}", c.get_name());
                }
            }
        }
    }
}

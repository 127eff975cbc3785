//! The command-line contract: `--help` on every subcommand (exit 0, every option with its
//! default), `--version`, usage errors as one line with exit 2, completions, no colour
//! when piped or with NO_COLOR, and the subcommand table of docs/commands.md tied to `--help`
//! in both directions (a subcommand or a long option missing on either side fails).

use crate::common;

use std::collections::{BTreeMap, BTreeSet};

/// The options every subcommand inherits (reported in the table's global row, not per command).
const GLOBAL: [&str; 4] = ["--help", "--jobs", "--quiet", "--version"];

fn help(args: &[&str]) -> String {
    let out = common::rotorproof(args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{args:?}: {}",
        common::stderr(&out)
    );
    assert_eq!(common::stderr(&out), "", "{args:?}");
    common::stdout(&out)
}

/// The lines of a help text's section (`Commands:`, `Options:`), up to the next heading.
fn section<'a>(text: &'a str, heading: &str) -> Vec<&'a str> {
    text.lines()
        .skip_while(|l| *l != heading)
        .skip(1)
        .take_while(|l| l.is_empty() || l.starts_with(' '))
        .collect()
}

fn subcommands(top: &str) -> BTreeSet<String> {
    section(top, "Commands:")
        .iter()
        .filter(|l| l.starts_with("  ") && !l.starts_with("   "))
        .filter_map(|l| l.split_whitespace().next())
        .map(str::to_string)
        .collect()
}

/// The long options a help text lists ("  -q, --quiet", "      --f-max <F>").
fn long_options(text: &str) -> BTreeSet<String> {
    section(text, "Options:")
        .iter()
        .filter_map(|l| {
            let t = l.trim_start();
            let t = match t.split_once(", ") {
                Some((short, rest)) if short.len() == 2 && short.starts_with('-') => rest,
                _ => t,
            };
            let name: String = t
                .strip_prefix("--")?
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '-')
                .collect();
            Some(format!("--{name}"))
        })
        .collect()
}

/// Every `--option` a piece of text names.
fn mentioned(text: &str) -> BTreeSet<String> {
    let mut found = BTreeSet::new();
    let b = text.as_bytes();
    for (i, _) in text.match_indices("--") {
        let before_ok = i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'-');
        let name: String = text[i + 2..]
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '-')
            .collect();
        if before_ok && name.starts_with(|c: char| c.is_ascii_lowercase()) {
            found.insert(format!("--{name}"));
        }
    }
    found
}

/// The subcommand table of docs/commands.md: (the command cell, the whole row) per row.
fn table_rows() -> Vec<(String, String)> {
    let doc =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/commands.md")).unwrap();
    let table: Vec<&str> = doc
        .lines()
        .skip_while(|l| *l != "# Commands")
        .skip_while(|l| !l.starts_with('|'))
        .take_while(|l| l.starts_with('|'))
        .skip(2)
        .collect();
    assert!(
        table.len() >= 9,
        "docs/commands.md's subcommand table: {table:?}"
    );
    table
        .iter()
        .map(|row| {
            let unescaped = row.replace("\\|", "¦");
            let cell = unescaped
                .trim_start_matches('|')
                .split(" | ")
                .next()
                .unwrap()
                .trim()
                .to_string();
            (cell, row.to_string())
        })
        .collect()
}

/// The subcommand a row's first `rotorproof …` names ("import px4" for a nested one, as
/// `keys` lists them); `None` for the global row.
fn row_subcommand(cell: &str, keys: &BTreeSet<String>) -> Option<String> {
    let words: Vec<&str> = cell
        .trim_matches('`')
        .split_whitespace()
        .skip(1)
        .filter(|w| !w.starts_with('[') && !w.starts_with('-'))
        .collect();
    let first = words.first()?;
    let nested = words.get(1).map(|second| format!("{first} {second}"));
    nested
        .filter(|n| keys.contains(n))
        .or_else(|| keys.contains(*first).then(|| first.to_string()))
}

/// The subcommands with their own options: a top-level one, or "import px4" for a command
/// whose help lists subcommands of its own.
fn command_keys(commands: &BTreeSet<String>) -> BTreeSet<String> {
    let mut keys = BTreeSet::new();
    for c in commands {
        if c == "help" {
            keys.insert(c.clone());
            continue;
        }
        let nested: BTreeSet<String> = subcommands(&help(&[c, "--help"]))
            .into_iter()
            .filter(|n| n != "help")
            .collect();
        if nested.is_empty() {
            keys.insert(c.clone());
        }
        keys.extend(nested.into_iter().map(|n| format!("{c} {n}")));
    }
    keys
}

#[test]
fn command_table_and_help_agree() {
    let top = help(&["--help"]);
    let commands = subcommands(&top);
    assert!(commands.contains("verify") && commands.contains("completions"));
    let rows = table_rows();
    let keys = command_keys(&commands);
    let mut table_commands = BTreeSet::new();
    let mut in_synopsis: BTreeMap<Option<String>, BTreeSet<String>> = BTreeMap::new();
    let mut in_row: BTreeMap<Option<String>, BTreeSet<String>> = BTreeMap::new();
    for (cell, row) in &rows {
        assert!(cell.starts_with("`rotorproof"), "{row}");
        let sub = row_subcommand(cell, &keys);
        if let Some(s) = &sub {
            table_commands.insert(s.split(' ').next().unwrap_or_default().to_string());
        }
        in_synopsis
            .entry(sub.clone())
            .or_default()
            .extend(mentioned(cell));
        in_row.entry(sub).or_default().extend(mentioned(row));
    }
    assert_eq!(
        table_commands, commands,
        "docs/commands.md's table vs 'rotorproof --help'"
    );
    let global = long_options(&top);
    assert_eq!(
        global,
        GLOBAL.iter().map(|s| s.to_string()).collect(),
        "'rotorproof --help'"
    );
    assert_eq!(
        in_synopsis.get(&None),
        Some(&global),
        "docs/commands.md's global row vs the global options"
    );
    for sub in keys.iter().filter(|k| *k != "help") {
        let mut args: Vec<&str> = sub.split(' ').collect();
        args.push("--help");
        let listed: BTreeSet<String> = long_options(&help(&args))
            .into_iter()
            .filter(|o| !GLOBAL.contains(&o.as_str()))
            .collect();
        let synopsis = in_synopsis
            .get(&Some(sub.clone()))
            .cloned()
            .unwrap_or_default();
        assert_eq!(
            synopsis, listed,
            "docs/commands.md's synopsis of '{sub}' vs 'rotorproof {sub} --help'"
        );
        let named = in_row.get(&Some(sub.clone())).cloned().unwrap_or_default();
        let unknown: Vec<&String> = named.difference(&listed).collect();
        assert!(
            unknown.is_empty(),
            "docs/commands.md's '{sub}' row names options '{sub} --help' does not have: {unknown:?}"
        );
    }
}

#[test]
fn every_subcommand_has_help_with_its_defaults() {
    let top = help(&["--help"]);
    for sub in subcommands(&top).into_iter().filter(|s| s != "help") {
        let long = help(&[&sub, "--help"]);
        let short = help(&[&sub, "-h"]);
        assert!(
            long.contains(&format!("Usage: rotorproof {sub}")),
            "{sub}: {long}"
        );
        assert!(short.lines().count() <= long.lines().count(), "{sub}");
        for line in long.lines().chain(short.lines()) {
            assert!(line.chars().count() <= 100, "{sub} --help: {line}");
        }
        assert_eq!(help(&["help", &sub]), long, "help {sub}");
    }
    // Defaults come from the parser's definitions, not from prose elsewhere.
    let generate = help(&["generate", "--help"]);
    for default in [
        "[default: hover]",
        "[default: 0.001]",
        "[default: 1]",
        "[possible values: mrac, failure, distributed]",
    ] {
        assert!(
            generate.contains(default) || help(&["generate", "-h"]).contains(default),
            "generate --help lacks {default}:\n{generate}"
        );
    }
    let verify = help(&["verify", "-h"]);
    assert!(verify.contains("[default: moving]"), "{verify}");
    assert!(verify.contains("[default: n - 4]"), "{verify}");
}

#[test]
fn version_and_help_exit_0_and_no_arguments_exit_2() {
    let v = help(&["--version"]);
    assert_eq!(
        v.trim(),
        format!("rotorproof {}", env!("CARGO_PKG_VERSION"))
    );
    assert!(help(&["verify", "--version"]).ends_with(&format!(" {}\n", env!("CARGO_PKG_VERSION"))));
    assert_eq!(help(&["help"]), help(&["--help"]));
    let none = common::rotorproof(&[]);
    assert_eq!(none.status.code(), Some(2));
    assert_eq!(common::stdout(&none), "");
    // The usage in one line and where the commands are described, not the whole help.
    let usage = common::stderr(&none);
    assert_eq!(usage.lines().count(), 1, "{usage}");
    assert!(usage.trim_end().chars().count() <= 100, "{usage}");
    assert!(usage.starts_with("Usage: rotorproof "), "{usage}");
    assert!(usage.contains("'rotorproof --help'"), "{usage}");
}

/// `--jobs` and `--runs` say in words what they take, whatever is wrong with the value.
#[test]
fn count_options_name_the_flag_and_the_range() {
    let threads = "--jobs: expected a whole number of threads in 1..=256, got";
    let runs = "--runs: expected a whole number of runs in 1..=100000, got";
    let campaign = [
        "campaign",
        "m.json",
        "--controller",
        "c",
        "--seed",
        "1",
        "--runs",
    ];
    for (args, wanted) in [
        (
            vec!["-j", "0", "verify", "quad", "X"],
            format!("{threads} 0"),
        ),
        (
            vec!["-j", "257", "verify", "quad", "X"],
            format!("{threads} 257"),
        ),
        (
            vec!["verify", "quad", "X", "--jobs", "1000"],
            format!("{threads} 1000"),
        ),
        (
            vec!["--jobs", "", "verify", "quad", "X"],
            format!("{threads} nothing"),
        ),
        (
            vec!["-j", "-2", "verify", "quad", "X"],
            format!("{threads} '-2'"),
        ),
        (
            vec!["-j", "two", "verify", "quad", "X"],
            format!("{threads} 'two'"),
        ),
        (
            vec!["-j", "99999999999999999999", "verify", "quad", "X"],
            format!("{threads} 99999999999999999999"),
        ),
        ([&campaign[..], &["0"]].concat(), format!("{runs} 0")),
        ([&campaign[..], &[""]].concat(), format!("{runs} nothing")),
        ([&campaign[..], &["-5"]].concat(), format!("{runs} '-5'")),
        (
            [&campaign[..], &["99999999999999999999"]].concat(),
            format!("{runs} 99999999999999999999"),
        ),
    ] {
        let out = common::rotorproof(&args);
        let err = common::stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(&wanted), "{args:?}: {err}");
        assert!(!err.contains("integer"), "{args:?}: {err}");
    }
}

#[test]
fn usage_errors_are_one_line_with_exit_2() {
    for (args, wanted) in [
        (&["fly"][..], "error: unknown command 'fly'"),
        (
            &["verify", "quad", "X", "--fast"],
            "error: verify: unknown option '--fast'",
        ),
        (
            &["verify", "quad", "X", "--max-fail", "1"],
            "(did you mean '--max-failures'?)",
        ),
        (
            &["verify", "--json"],
            "verify: give a frame and an arrangement",
        ),
        (&["verify", "quad", "X", "--json=yes"], "error: verify: "),
        (
            &["generate", "models/quad-x.json", "--out", "x"],
            "generate: --scheme SCHEME is required",
        ),
        (&["completions", "tcsh"], "'tcsh' is not 'bash'"),
        (&["help", "fly"], "error: "),
        (&["--quiet"], "error: give a command"),
    ] {
        let out = common::rotorproof(args);
        let err = common::stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(wanted), "{args:?}: {err}");
        assert!(err.trim_end().ends_with("--help')"), "{args:?}: {err}");
        assert_eq!(common::stdout(&out), "", "{args:?}");
    }
}

#[test]
fn flag_equals_value_is_the_same_as_flag_value() {
    let a = common::verify_json(&["hexa", "NNPPNP", "--max-failures=1", "--f-max=5"]);
    let b = common::verify_json(&["hexa", "NNPPNP", "--max-failures", "1", "--f-max", "5"]);
    assert_eq!(a, b);
    assert_eq!(a["failures"]["max_failures"], 1);
    assert_eq!(a["airframe"]["f_max"], "5");
}

#[test]
fn completions_for_bash_zsh_and_fish() {
    for (shell, marker) in [
        ("bash", "complete -F"),
        ("zsh", "#compdef rotorproof"),
        ("fish", "complete -c rotorproof"),
    ] {
        let script = help(&["completions", shell]);
        assert!(script.contains(marker), "{shell}: {script:.300}");
        for word in ["verify", "check-cert", "kf-convention", "failures-psi"] {
            assert!(script.contains(word), "{shell} lacks {word}");
        }
    }
}

/// Piped (as here) or with NO_COLOR, nothing prints an escape sequence.
#[test]
fn no_colour_when_piped_or_with_no_color() {
    for no_color in [false, true] {
        for args in [
            &["--help"][..],
            &["verify", "--help"],
            &["fly"],
            &["verify", "-x"],
        ] {
            let mut cmd = std::process::Command::new(env!("CARGO_BIN_EXE_rotorproof"));
            cmd.args(args);
            if no_color {
                cmd.env("NO_COLOR", "1");
            } else {
                cmd.env_remove("NO_COLOR");
            }
            let out = cmd.output().unwrap();
            assert!(
                !out.stdout.contains(&0x1b) && !out.stderr.contains(&0x1b),
                "{args:?} (NO_COLOR {no_color})"
            );
        }
    }
}

//! The absences ARCHITECTURE.md states, checked on the source tree: no crate below
//! the engine prints, touches the file system or the environment, and the
//! independent checker depends on no prover or analysis crate.

use std::path::{Path, PathBuf};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Every `.rs` file below `dir`.
pub fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir)
        .expect("readable directory")
        .flatten()
    {
        let p = entry.path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// The library crates under crates/ that sit below the engine.
fn library_crates() -> Vec<PathBuf> {
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(root().join("crates"))
        .expect("crates/")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.join("Cargo.toml").is_file())
        .filter(|p| p.file_name().is_some_and(|n| n != "engine"))
        .collect();
    dirs.sort();
    dirs
}

/// Lines of code (not comments or doc comments) of a file.
fn code_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_start()))
        .filter(|(_, l)| !l.starts_with("//"))
}

#[test]
fn no_crate_below_the_engine_prints_or_touches_files_or_the_environment() {
    const FORBIDDEN: [&str; 7] = [
        "println!",
        "eprintln!",
        "print!(",
        "eprint!(",
        "std::fs",
        "std::env",
        "std::process",
    ];
    let crates = library_crates();
    assert!(crates.len() >= 10, "found only {crates:?}");
    let mut found = Vec::new();
    for dir in crates {
        let mut files = Vec::new();
        rust_files(&dir.join("src"), &mut files);
        for f in files {
            let text = std::fs::read_to_string(&f).expect("utf-8 source");
            for (n, line) in code_lines(&text) {
                if let Some(what) = FORBIDDEN.iter().find(|w| line.contains(*w)) {
                    let rel = f.strip_prefix(root()).unwrap_or(&f).display().to_string();
                    found.push(format!("{rel}:{n}: {what}"));
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "I/O below the engine:\n{}",
        found.join("\n")
    );
}

#[test]
fn certcheck_depends_on_no_prover_or_analysis_crate() {
    let manifest = std::fs::read_to_string(root().join("crates/certcheck/Cargo.toml"))
        .expect("crates/certcheck/Cargo.toml");
    let deps = manifest
        .split("[dependencies]")
        .nth(1)
        .expect("a [dependencies] table")
        .split("\n[")
        .next()
        .unwrap_or_default();
    let allowed = [
        "rotorproof-field",
        "rotorproof-poly",
        "rotorproof-multipoly",
        // The strict input reader and the one path-error type: no prover code.
        "rotorproof-json",
    ];
    let ours: Vec<&str> = deps
        .lines()
        .filter_map(|l| l.split(['.', ' ', '=']).next())
        .filter(|name| name.starts_with("rotorproof-"))
        .collect();
    assert!(
        ours.contains(&"rotorproof-field"),
        "the dependency list was not read: {ours:?}"
    );
    let extra: Vec<&&str> = ours.iter().filter(|n| !allowed.contains(n)).collect();
    assert!(
        extra.is_empty(),
        "certcheck must stay independent of the prover, but depends on {extra:?}"
    );
}

/// A crate with one test binary (`autotests = false`) runs only the files its
/// `tests/main.rs` names: a test file added beside it without a `mod` line would
/// silently never compile or run.
#[test]
fn every_test_file_of_a_one_binary_crate_is_a_module_of_its_main() {
    let mut missing = Vec::new();
    let mut checked = 0;
    let root_package = root().to_path_buf();
    for dir in library_crates().into_iter().chain([root_package]) {
        let manifest = std::fs::read_to_string(dir.join("Cargo.toml")).expect("Cargo.toml");
        if !manifest.contains("autotests = false") {
            continue;
        }
        checked += 1;
        let main = std::fs::read_to_string(dir.join("tests/main.rs")).expect("tests/main.rs");
        for entry in std::fs::read_dir(dir.join("tests"))
            .expect("tests/")
            .flatten()
        {
            let p = entry.path();
            let Some(stem) = p.file_stem().and_then(|s| s.to_str()) else {
                continue;
            };
            let is_module = if p.is_dir() {
                p.join("mod.rs").is_file()
            } else {
                p.extension().is_some_and(|e| e == "rs") && stem != "main"
            };
            if is_module && !main.lines().any(|l| l.trim() == format!("mod {stem};")) {
                missing.push(format!(
                    "{}: no `mod {stem};`",
                    dir.join("tests/main.rs").display()
                ));
            }
        }
    }
    assert!(checked >= 6, "only {checked} one-binary packages found");
    assert!(missing.is_empty(), "{}", missing.join("\n"));
}

/// Only src/ spells command-line flags: below it, messages name request fields and the
/// binary turns them into the flags its clap definition spells; text written into files
/// (an imported model's description, a campaign's replay command) takes its words from the
/// request, which the binary fills from its clap definitions.
#[test]
fn no_flag_is_spelled_below_the_binary() {
    let mut dirs = library_crates();
    dirs.push(root().join("crates/engine"));
    let mut found: Vec<(String, usize)> = Vec::new();
    for dir in dirs {
        let mut files = Vec::new();
        rust_files(&dir.join("src"), &mut files);
        for f in files {
            let text = std::fs::read_to_string(&f).expect("utf-8 source");
            let flags = code_lines(&text)
                .map(|(_, l)| {
                    l.match_indices("--")
                        .filter(|(i, _)| l[i + 2..].starts_with(|c: char| c.is_ascii_lowercase()))
                        .count()
                })
                .sum::<usize>();
            if flags > 0 {
                let rel = f.strip_prefix(root()).unwrap_or(&f).display().to_string();
                found.push((rel, flags));
            }
        }
    }
    found.sort();
    assert!(
        found.is_empty(),
        "flags spelled below src/ (file, count): {found:?}"
    );
}

/// A package's Cargo.toml, parsed.
fn manifest(dir: &Path) -> toml::Table {
    let text = std::fs::read_to_string(dir.join("Cargo.toml")).expect("Cargo.toml");
    toml::from_str(&text).expect("a valid Cargo.toml")
}

/// The crates in the order of ARCHITECTURE.md's crate table (its first column).
fn architecture_table() -> Vec<String> {
    let doc = std::fs::read_to_string(root().join("ARCHITECTURE.md")).expect("ARCHITECTURE.md");
    let table = doc
        .split_once("## Crates")
        .map_or("", |(_, s)| s.split("\n## ").next().unwrap_or(""));
    table
        .lines()
        .filter_map(|l| l.strip_prefix("| `"))
        .filter_map(|l| l.split_once('`').map(|(name, _)| name.to_string()))
        .filter(|name| !name.contains('/'))
        .collect()
}

/// A crate's normal (not dev) dependencies among the workspace's crates.
fn workspace_dependencies(dir: &Path) -> Vec<String> {
    let manifest = manifest(dir);
    manifest
        .get("dependencies")
        .and_then(toml::Value::as_table)
        .map(|deps| {
            deps.keys()
                .filter_map(|k| k.strip_prefix("rotorproof-"))
                .map(str::to_string)
                .collect()
        })
        .unwrap_or_default()
}

/// ARCHITECTURE.md's crate table is the layering: every crate has a row, and each
/// depends only on crates of earlier rows ("no crate depends on a crate above it").
#[test]
fn every_crate_depends_only_on_crates_listed_before_it_in_architecture_md() {
    let table = architecture_table();
    let mut crates: Vec<String> = library_crates()
        .into_iter()
        .chain([root().join("crates/engine")])
        .map(|d| d.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    crates.sort();
    let mut listed = table.clone();
    listed.sort();
    assert_eq!(
        listed, crates,
        "ARCHITECTURE.md's crate table against crates/"
    );
    let mut wrong = Vec::new();
    for (i, name) in table.iter().enumerate() {
        for dep in workspace_dependencies(&root().join("crates").join(name)) {
            if !table[..i].contains(&dep) {
                wrong.push(format!("{name} depends on {dep}, listed after it"));
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// Each source file of the workspace's crates and the binary, with its text.
fn workspace_sources() -> Vec<(PathBuf, String)> {
    let mut files = Vec::new();
    for dir in library_crates()
        .into_iter()
        .chain([root().join("crates/engine"), root().to_path_buf()])
    {
        rust_files(&dir.join("src"), &mut files);
    }
    files
        .into_iter()
        .map(|f| {
            let text = std::fs::read_to_string(&f).expect("utf-8 source");
            (f, text)
        })
        .collect()
}

/// The `file:line` of each code line (before the test module) that `bad` accepts.
fn lines_where(bad: impl Fn(&str) -> bool, before_tests: bool) -> Vec<String> {
    let mut found = Vec::new();
    for (f, text) in workspace_sources() {
        let code = if before_tests {
            text.split("#[cfg(test)]").next().unwrap_or("")
        } else {
            &text
        };
        for (n, line) in code_lines(code) {
            if bad(line) {
                found.push(format!("{}:{n}", f.display()));
            }
        }
    }
    found
}

/// No JSON object is assembled by hand: documents are serde-derived types.
#[test]
fn no_json_is_assembled_by_hand_outside_tests() {
    let found = lines_where(|line| line.contains("json!("), true);
    assert!(
        found.is_empty(),
        "json! outside tests: {}",
        found.join(", ")
    );
}

/// No `unsafe` in the workspace's own sources: the lint denies it and nothing allows it
/// (the counting allocator of a bench is outside `src/`).
#[test]
fn no_unsafe_code_in_any_source_of_the_workspace() {
    let found = lines_where(
        |line| {
            let code = without_strings(line);
            code.contains("unsafe ") || code.contains("allow(unsafe_code)")
        },
        false,
    );
    assert!(found.is_empty(), "unsafe in: {}", found.join(", "));
}

/// A line of code with its string literals' contents and its comment removed.
fn without_strings(line: &str) -> String {
    let mut out = String::new();
    let (mut in_str, mut escaped) = (false, false);
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (in_str, c) {
            (true, '\\') if !escaped => escaped = true,
            (true, '"') if !escaped => in_str = false,
            (true, _) => escaped = false,
            (false, '"') => in_str = true,
            (false, '/') if chars.peek() == Some(&'/') => break,
            (false, _) => out.push(c),
        }
    }
    out
}

#[test]
fn code_without_strings_keeps_code_and_drops_literals() {
    assert_eq!(
        without_strings(r#"let a = "unsafe \" {"; b // unsafe"#),
        "let a = ; b "
    );
}

/// A crate whose library is built without its unit-test harness (`test = false`)
/// has no unit tests that would then never run.
#[test]
fn no_unit_test_hides_in_a_library_built_without_its_test_harness() {
    let mut hidden = Vec::new();
    let mut without = 0;
    for dir in library_crates() {
        let manifest = manifest(&dir);
        let harness = manifest
            .get("lib")
            .and_then(|l| l.get("test"))
            .and_then(toml::Value::as_bool)
            .unwrap_or(true);
        if harness {
            continue;
        }
        without += 1;
        let mut files = Vec::new();
        rust_files(&dir.join("src"), &mut files);
        for f in files {
            let text = std::fs::read_to_string(&f).expect("utf-8 source");
            if text.contains("#[test]")
                || text.contains("proptest!")
                || text.contains("#[cfg(test)]")
            {
                hidden.push(f.display().to_string());
            }
        }
    }
    assert!(
        without >= 1,
        "no library without its harness: the check checks nothing"
    );
    assert!(
        hidden.is_empty(),
        "unit tests in a `test = false` library: {hidden:?}"
    );
}

/// The binary only parses, renders and prints: its sources name no workspace crate but
/// the engine and the linked controllers, and its normal dependencies are those and the
/// presentation crates.
#[test]
fn the_binary_uses_only_the_engine_and_presentation_crates() {
    const ALLOWED: [&str; 10] = [
        "rotorproof-engine",
        "rotorproof-controllers",
        "plotters",
        "serde_json",
        "clap",
        "clap_complete",
        "anstream",
        "anstyle",
        "indicatif",
        "quick-junit",
    ];
    let manifest = manifest(root());
    let deps: Vec<&String> = manifest["dependencies"]
        .as_table()
        .expect("[dependencies]")
        .keys()
        .collect();
    let extra: Vec<_> = deps
        .iter()
        .filter(|d| !ALLOWED.contains(&d.as_str()))
        .collect();
    assert!(extra.is_empty(), "the binary depends on {extra:?}");
    let mut files = Vec::new();
    rust_files(&root().join("src"), &mut files);
    let mut named = Vec::new();
    for f in files {
        let text = std::fs::read_to_string(&f).expect("utf-8 source");
        for (n, line) in code_lines(&text) {
            let mut rest = line;
            while let Some(i) = rest.find("rotorproof_") {
                let name: String = rest[i..]
                    .chars()
                    .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                    .collect();
                if name != "rotorproof_engine" && name != "rotorproof_controllers" {
                    named.push(format!("{}:{n}: {name}", f.display()));
                }
                rest = &rest[i + name.len()..];
            }
        }
    }
    assert!(named.is_empty(), "src/ names {}", named.join(", "));
}

/// Regenerating a controller crate recompiles only `controllers` and the binary (and
/// tests): no other library depends on a generated crate, and the engine not even in its
/// tests.
#[test]
fn only_the_controllers_crate_and_the_tests_depend_on_generated_crates() {
    let mut generated = Vec::new();
    for entry in std::fs::read_dir(root().join("generated"))
        .expect("generated/")
        .flatten()
    {
        let manifest = entry.path().join("Cargo.toml");
        if let Ok(text) = std::fs::read_to_string(&manifest) {
            let m: toml::Table = toml::from_str(&text).expect("a valid Cargo.toml");
            generated.push(m["package"]["name"].as_str().expect("a name").to_string());
        }
    }
    assert!(generated.len() >= 5, "found only {generated:?}");
    let mut wrong = Vec::new();
    for dir in library_crates()
        .into_iter()
        .chain([root().join("crates/engine")])
    {
        if dir.ends_with("controllers") {
            continue;
        }
        let m = manifest(&dir);
        let tables: &[&str] = if dir.ends_with("engine") {
            &["dependencies", "dev-dependencies", "build-dependencies"]
        } else {
            &["dependencies", "build-dependencies"]
        };
        for &table in tables {
            let Some(deps) = m.get(table).and_then(toml::Value::as_table) else {
                continue;
            };
            for g in generated.iter().filter(|g| deps.contains_key(*g)) {
                wrong.push(format!("{}: {table} {g}", dir.display()));
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

//! The shape of the source tree: no file-level circles inside a crate but those
//! ARCHITECTURE.md justifies, and no long functions outside tables and tests.
//!
//! A file *uses* another when its code names an item the other defines, through
//! `crate::…`, `super::…`, `self::…` or a child module's name; a `pub use`
//! re-export and a `mod` declaration are not uses, and a path through a
//! re-export resolves to the file that defines the item. A circle is a strongly
//! connected component of more than one file. Test modules (`#[cfg(test)]` and
//! everything after it) are left out. The resolver reads text, not the compiler's
//! name resolution: an item named by a bare identifier after a `use` group counts
//! through that group.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use crate::tidy::rust_files;
use petgraph::algo::tarjan_scc;
use petgraph::graph::{DiGraph, NodeIndex};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

type ModPath = Vec<String>;

/// Every crate's `src/` (the root package's too), with its name.
fn crate_sources() -> Vec<(String, PathBuf)> {
    let mut out: Vec<(String, PathBuf)> = std::fs::read_dir(root().join("crates"))
        .expect("crates/")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.join("Cargo.toml").is_file())
        .map(|p| (p.file_name().unwrap().to_string_lossy().into_owned(), p))
        .collect();
    out.push(("rotorproof".into(), root().to_path_buf()));
    out.sort();
    out.into_iter().map(|(n, p)| (n, p.join("src"))).collect()
}

/// The module path of a file under `src/` (`lib.rs`, `main.rs` → the root).
fn module_of(src: &Path, file: &Path) -> ModPath {
    let rel = file
        .strip_prefix(src)
        .expect("under src/")
        .with_extension("");
    let mut parts: ModPath = rel
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    if matches!(
        parts.last().map(String::as_str),
        Some("mod" | "lib" | "main")
    ) {
        parts.pop();
    }
    parts
}

fn display(m: &ModPath) -> String {
    if m.is_empty() {
        "lib".into()
    } else {
        m.join("/")
    }
}

/// The lines of a file before its test module (`#[cfg(test)]` then `mod NAME {`).
fn before_tests(text: &str) -> Vec<&str> {
    let lines: Vec<&str> = text.lines().collect();
    let end = (0..lines.len())
        .find(|&i| {
            lines[i].trim() == "#[cfg(test)]"
                && lines.get(i + 1).is_some_and(|next| {
                    let t = next.trim();
                    t.starts_with("mod ") && t.ends_with('{')
                })
        })
        .unwrap_or(lines.len());
    lines[..end].to_vec()
}

/// The code of a file: comments, the test module and `pub use` re-exports removed.
fn code(text: &str) -> String {
    let mut out = String::new();
    for line in before_tests(text) {
        let line = line.split("//").next().unwrap_or("");
        out.push_str(line);
        out.push('\n');
    }
    strip_reexports(&out)
}

fn strip_reexports(code: &str) -> String {
    let mut out = String::new();
    let mut rest = code;
    while let Some(i) = find_reexport(rest) {
        out.push_str(&rest[..i]);
        rest = rest[i..].split_once(';').map_or("", |(_, r)| r);
    }
    out.push_str(rest);
    out
}

/// The start of the next `pub use` or `pub(…) use`.
fn find_reexport(s: &str) -> Option<usize> {
    let mut from = 0;
    while let Some(i) = s[from..].find("pub") {
        let at = from + i;
        let after = s[at + 3..].trim_start();
        let after = if after.starts_with('(') {
            after.split_once(')').map_or("", |(_, r)| r).trim_start()
        } else {
            after
        };
        let word_start = at == 0 || !is_ident(s[..at].chars().next_back().unwrap_or(' '));
        if word_start && after.starts_with("use ") {
            return Some(at);
        }
        from = at + 3;
    }
    None
}

fn is_ident(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// The re-exports of a file: name → the module path it names (relative to the crate).
fn reexports(module: &ModPath, text: &str) -> BTreeMap<String, ModPath> {
    let mut map = BTreeMap::new();
    let mut rest = text;
    while let Some(i) = find_reexport(rest) {
        let stmt = &rest[i..];
        let (stmt, tail) = stmt.split_once(';').unwrap_or((stmt, ""));
        rest = tail;
        let body = stmt.split_once("use ").map_or("", |(_, b)| b).trim();
        let (base, body) = match body.strip_prefix("crate::") {
            Some(b) => (ModPath::new(), b),
            None => (module.clone(), body.strip_prefix("self::").unwrap_or(body)),
        };
        for (prefix, name) in use_tree(body) {
            if !prefix.is_empty() {
                let mut target = base.clone();
                target.extend(prefix);
                map.insert(name, target);
            }
        }
    }
    map
}

/// The leaves of a use tree `a::b::{c, d::e as f}` as (prefix path, bound name).
fn use_tree(body: &str) -> Vec<(Vec<String>, String)> {
    let body: String = body.split_whitespace().collect::<Vec<_>>().join(" ");
    let mut out = Vec::new();
    leaves(&body, &mut Vec::new(), &mut out);
    out
}

fn leaves(s: &str, prefix: &mut Vec<String>, out: &mut Vec<(Vec<String>, String)>) {
    let s = s.trim();
    if let Some(open) = s.find('{') {
        let head: Vec<String> = s[..open]
            .trim_end_matches("::")
            .split("::")
            .filter(|p| !p.is_empty())
            .map(str::to_string)
            .collect();
        let inner = &s[open + 1..s.rfind('}').unwrap_or(s.len())];
        let n = prefix.len();
        prefix.extend(head);
        for part in split_top(inner) {
            leaves(part, prefix, out);
        }
        prefix.truncate(n);
        return;
    }
    let (path, alias) = s.split_once(" as ").unwrap_or((s, ""));
    let segs: Vec<&str> = path.trim().split("::").collect();
    let Some((last, init)) = segs.split_last() else {
        return;
    };
    let name = if alias.is_empty() {
        *last
    } else {
        alias.trim()
    };
    if name.is_empty() || name == "self" || name == "*" {
        return;
    }
    let mut p = prefix.clone();
    p.extend(init.iter().map(|x| x.to_string()));
    out.push((p, name.to_string()));
}

/// Splits at the commas that are not inside braces.
fn split_top(s: &str) -> Vec<&str> {
    let (mut depth, mut start, mut out) = (0, 0, Vec::new());
    for (i, c) in s.char_indices() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                out.push(&s[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    out.push(&s[start..]);
    out.into_iter().filter(|p| !p.trim().is_empty()).collect()
}

/// One crate's modules, re-exports and the resolver of paths to defining files.
struct Crate {
    modules: BTreeSet<ModPath>,
    reexports: BTreeMap<ModPath, BTreeMap<String, ModPath>>,
}

impl Crate {
    /// The file that defines what `path` names: its longest module prefix,
    /// followed through a re-export there.
    fn resolve(&self, path: &[String], depth: usize) -> Option<ModPath> {
        let k = (0..=path.len())
            .rev()
            .find(|&k| self.modules.contains(&path[..k]))?;
        let module = path[..k].to_vec();
        let via = path
            .get(k)
            .and_then(|name| self.reexports.get(&module)?.get(name));
        match via {
            Some(target) if depth < 8 => {
                let mut next = target.clone();
                if self.modules.contains(target) {
                    next.extend(path[k + 1..].iter().cloned());
                }
                self.resolve(&next, depth + 1).or(Some(module))
            }
            _ => Some(module),
        }
    }
}

/// Paths in `code` that start at `crate`, `super` or `self` (a brace group
/// expands to each of its leaves), and children's names used as `child::`.
fn named_paths(module: &ModPath, is_dir_module: bool, code: &str) -> Vec<ModPath> {
    let parent: ModPath = if is_dir_module || module.is_empty() {
        module.clone()
    } else {
        module[..module.len() - 1].to_vec()
    };
    let own = module.clone();
    let mut out = Vec::new();
    let bytes = code.as_bytes();
    for head in ["crate::", "super::", "self::"] {
        let mut from = 0;
        while let Some(i) = code[from..].find(head) {
            let at = from + i;
            from = at + head.len();
            if at > 0 && is_ident(bytes[at - 1] as char) {
                continue;
            }
            let mut base = match head {
                "crate::" => ModPath::new(),
                "super::" => parent.clone(),
                _ => own.clone(),
            };
            let mut tail = &code[at + head.len()..];
            while let Some(t) = tail.strip_prefix("super::") {
                base.pop();
                tail = t;
            }
            let end = tail
                .find(|c: char| {
                    !(is_ident(c)
                        || c == ':'
                        || c == '{'
                        || c == '}'
                        || c == ','
                        || c == ' '
                        || c == '\n')
                })
                .unwrap_or(tail.len());
            let text = group_text(&tail[..end]);
            for (prefix, name) in use_tree(&text) {
                let mut p = base.clone();
                p.extend(prefix);
                p.push(name);
                out.push(p);
            }
        }
    }
    out.extend(child_uses(module, code));
    out
}

/// The path text up to its end: a balanced brace group, or identifiers and `::`.
fn group_text(s: &str) -> String {
    let mut depth = 0;
    for (i, c) in s.char_indices() {
        match c {
            '{' => depth += 1,
            '}' if depth == 0 => return s[..i].to_string(),
            '}' => {
                depth -= 1;
                if depth == 0 {
                    return s[..=i].to_string();
                }
            }
            ' ' | '\n' | ',' if depth == 0 => return s[..i].to_string(),
            _ => {}
        }
    }
    s.to_string()
}

/// `child::…` for each `mod child;` the file declares.
fn child_uses(module: &ModPath, code: &str) -> Vec<ModPath> {
    let mut out = Vec::new();
    for line in code.lines() {
        let t = line.trim();
        let t = t.strip_prefix("pub ").unwrap_or(t);
        let t = if t.starts_with("pub(") {
            t.split_once(')').map_or(t, |(_, r)| r.trim_start())
        } else {
            t
        };
        let Some(name) = t.strip_prefix("mod ").and_then(|r| r.strip_suffix(';')) else {
            continue;
        };
        let uses = code.match_indices(&format!("{name}::")).any(|(i, _)| {
            i == 0 || !is_ident(code.as_bytes()[i - 1] as char) && code.as_bytes()[i - 1] != b':'
        });
        if uses {
            let mut p = module.clone();
            p.push(name.to_string());
            out.push(p);
        }
    }
    out
}

/// Each crate's circles, as sorted display names of their files.
fn circles() -> Vec<(String, Vec<String>)> {
    let mut found = Vec::new();
    for (name, src) in crate_sources() {
        let mut files = Vec::new();
        rust_files(&src, &mut files);
        files.retain(|f| !f.starts_with(src.join("bin")));
        let texts: Vec<(ModPath, bool, String)> = files
            .iter()
            .map(|f| {
                let text = std::fs::read_to_string(f).expect("utf-8 source");
                let is_dir = matches!(
                    f.file_stem().and_then(|s| s.to_str()),
                    Some("mod" | "lib" | "main")
                );
                (module_of(&src, f), is_dir, text)
            })
            .collect();
        let krate = Crate {
            modules: texts.iter().map(|(m, _, _)| m.clone()).collect(),
            reexports: texts
                .iter()
                .map(|(m, _, t)| (m.clone(), reexports(m, &strip_comments(t))))
                .collect(),
        };
        let index: BTreeMap<&ModPath, usize> = krate
            .modules
            .iter()
            .enumerate()
            .map(|(i, m)| (m, i))
            .collect();
        let mut graph = DiGraph::<(), ()>::new();
        let nodes: Vec<NodeIndex> = krate.modules.iter().map(|_| graph.add_node(())).collect();
        for (m, is_dir, text) in &texts {
            for path in named_paths(m, *is_dir, &code(text)) {
                if let Some(target) = krate.resolve(&path, 0)
                    && &target != m
                {
                    graph.update_edge(nodes[index[m]], nodes[index[&target]], ());
                }
            }
        }
        let modules: Vec<&ModPath> = krate.modules.iter().collect();
        for scc in tarjan_scc(&graph) {
            if scc.len() > 1 {
                let mut names: Vec<String> =
                    scc.iter().map(|i| display(modules[i.index()])).collect();
                names.sort();
                found.push((name.clone(), names));
            }
        }
    }
    found.sort();
    found
}

fn strip_comments(text: &str) -> String {
    text.lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

/// ARCHITECTURE.md's "File-level circles" bullets: `- crate: a, b — why`.
fn justified() -> Vec<(String, Vec<String>)> {
    let doc = std::fs::read_to_string(root().join("ARCHITECTURE.md")).expect("ARCHITECTURE.md");
    let section = doc
        .split_once("## File-level circles")
        .map_or("", |(_, s)| s.split("\n## ").next().unwrap_or(""));
    let mut out: Vec<(String, Vec<String>)> = section
        .lines()
        .filter_map(|l| l.strip_prefix("- "))
        .filter_map(|l| {
            let (krate, rest) = l.split_once(": ")?;
            let files = rest.split(" — ").next()?;
            let mut names: Vec<String> = files.split(", ").map(|s| s.trim().to_string()).collect();
            names.sort();
            Some((krate.trim_matches('`').to_string(), names))
        })
        .collect();
    out.sort();
    out
}

#[test]
fn the_only_file_level_circles_are_the_justified_ones() {
    let found = circles();
    let justified = justified();
    let unjustified: Vec<_> = found.iter().filter(|c| !justified.contains(c)).collect();
    let stale: Vec<_> = justified.iter().filter(|c| !found.contains(c)).collect();
    assert!(
        unjustified.is_empty() && stale.is_empty(),
        "file-level circles not justified in ARCHITECTURE.md: {unjustified:?}; \
         justified there but not found: {stale:?}"
    );
}

#[test]
fn the_circle_finder_finds_a_circle_and_follows_reexports() {
    let krate = Crate {
        modules: [vec![], vec!["a".into()], vec!["b".into()]]
            .into_iter()
            .collect(),
        reexports: [(vec![], reexports(&vec![], "pub use b::Thing;"))]
            .into_iter()
            .collect(),
    };
    let a = named_paths(&vec!["a".into()], false, "use crate::{Thing, b::f};");
    let targets: Vec<_> = a.iter().filter_map(|p| krate.resolve(p, 0)).collect();
    assert_eq!(targets, vec![vec!["b".to_string()], vec!["b".to_string()]]);
    let lib = named_paths(&vec![], true, "mod a;\nmod b;\nfn g() { a::h() }");
    assert_eq!(lib, vec![vec!["a".to_string()]]);
    assert!(strip_reexports("pub use a::b; fn f() {}").trim() == "fn f() {}");
}

/// Functions longer than this many lines (signature to closing brace) are split.
const MAX_FUNCTION_LINES: usize = 100;

/// Long functions that are tables (one arm or entry per line), by file and name.
const TABLES: [(&str, &str); 0] = [];

/// Each function of over [`MAX_FUNCTION_LINES`] lines outside test code.
fn long_functions() -> Vec<String> {
    let mut found = Vec::new();
    for (_, src) in crate_sources() {
        let mut files = Vec::new();
        rust_files(&src, &mut files);
        for f in files {
            let text = std::fs::read_to_string(&f).expect("utf-8 source");
            let rel = f.strip_prefix(root()).unwrap_or(&f).display().to_string();
            for (name, lines) in functions(&text) {
                if lines > MAX_FUNCTION_LINES && !TABLES.contains(&(rel.as_str(), name.as_str())) {
                    found.push(format!("{rel}: {name} ({lines} lines)"));
                }
            }
        }
    }
    found
}

/// (name, lines) of each `fn` with a body, before the test module, counting
/// braces outside strings, chars and comments.
fn functions(text: &str) -> Vec<(String, usize)> {
    let lines = before_tests(text);
    let mut out = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        match fn_name(lines[i]) {
            Some(name) => match body_end(&lines, i) {
                Some(end) => {
                    out.push((name, end - i + 1));
                    i = end + 1;
                }
                None => i += 1,
            },
            None => i += 1,
        }
    }
    out
}

fn fn_name(line: &str) -> Option<String> {
    let mut t = line.trim_start();
    for prefix in [
        "pub(crate) ",
        "pub(super) ",
        "pub ",
        "const ",
        "async ",
        "unsafe ",
        "extern \"C\" ",
    ] {
        t = t.strip_prefix(prefix).unwrap_or(t);
    }
    let rest = t.strip_prefix("fn ")?;
    let name: String = rest.chars().take_while(|&c| is_ident(c)).collect();
    (!name.is_empty()).then_some(name)
}

/// The line of the brace closing the body that starts at or after `start`; `None`
/// for a declaration without a body.
fn body_end(lines: &[&str], start: usize) -> Option<usize> {
    let mut depth = 0i32;
    let mut opened = false;
    let mut in_str = false;
    for (j, line) in lines.iter().enumerate().skip(start) {
        for c in braces(line, &mut in_str) {
            depth += if c == '{' { 1 } else { -1 };
            opened = true;
            if depth == 0 {
                return Some(j);
            }
        }
        if !opened && line.trim_end().ends_with(';') {
            return None;
        }
    }
    None
}

/// The braces of a line that are code: not in a string (which may have begun on an
/// earlier line: `in_str` carries over), a char literal or a comment.
fn braces(line: &str, in_str: &mut bool) -> Vec<char> {
    let mut out = Vec::new();
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        let in_str_now = *in_str;
        match c {
            '\\' if in_str_now => {
                chars.next();
            }
            '"' => *in_str = !in_str_now,
            '/' if !in_str_now && chars.peek() == Some(&'/') => break,
            '\'' if !in_str_now => {
                // A char literal ('{', '\n') is skipped; a lifetime ('a) is not one.
                let rest: String = chars.clone().take(3).collect();
                if rest.starts_with('\\') {
                    chars.nth(2);
                } else if rest.chars().nth(1) == Some('\'') {
                    chars.nth(1);
                }
            }
            '{' | '}' if !in_str_now => out.push(c),
            _ => {}
        }
    }
    out
}

#[test]
fn no_function_is_longer_than_the_limit_outside_tables_and_tests() {
    let long = long_functions();
    assert!(
        long.is_empty(),
        "functions over {MAX_FUNCTION_LINES} lines:\n{}",
        long.join("\n")
    );
}

#[test]
fn the_function_measure_skips_braces_in_literals() {
    let text = "fn a() {\n    let c = '{';\n    let s = \"}}\";\n    x // }\n}\nfn b();\n";
    assert_eq!(functions(text), vec![("a".to_string(), 5)]);
    let spanning = "fn c() {\n    let s = \"a {\n    b\";\n}\n";
    assert_eq!(functions(spanning), vec![("c".to_string(), 4)]);
}

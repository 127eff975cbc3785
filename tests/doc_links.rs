//! The documentation's relative Markdown links lead somewhere: every `[text](target)` outside
//! code fences in README.md, ARCHITECTURE.md and docs/*.md names an existing file, and an
//! `#anchor` into a Markdown page names one of its headings (GitHub's slugs). README.md stays
//! a front door of at most 300 lines.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

const README_MAX_LINES: usize = 300;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The pages checked: README.md, ARCHITECTURE.md and every docs/*.md.
fn pages() -> Vec<PathBuf> {
    let mut pages = vec![root().join("README.md"), root().join("ARCHITECTURE.md")];
    let mut docs: Vec<PathBuf> = std::fs::read_dir(root().join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    docs.sort();
    pages.extend(docs);
    pages
}

/// The lines of a page outside fenced code blocks.
fn prose(text: &str) -> Vec<&str> {
    let mut fenced = false;
    text.lines()
        .filter(|l| {
            if l.trim_start().starts_with("```") {
                fenced = !fenced;
                return false;
            }
            !fenced
        })
        .collect()
}

/// Every link target (`](target)`) of a page's prose.
fn targets(text: &str) -> Vec<String> {
    let mut found = Vec::new();
    for line in prose(text) {
        for (i, _) in line.match_indices("](") {
            let rest = &line[i + 2..];
            let end = rest.find([')', ' ']).unwrap_or(rest.len());
            found.push(rest[..end].to_string());
        }
    }
    found
}

/// GitHub's anchor of a heading: lower case, punctuation but `-` and `_` dropped, spaces
/// to `-`.
fn slug(heading: &str) -> String {
    heading
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || matches!(c, ' ' | '-' | '_'))
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// The anchors of a page's headings, a repeated one numbered as GitHub does (`-1`, `-2`).
fn anchors(text: &str) -> BTreeSet<String> {
    let mut seen = BTreeSet::new();
    for line in prose(text) {
        let hashes = line.chars().take_while(|c| *c == '#').count();
        if hashes == 0 || !line[hashes..].starts_with(' ') {
            continue;
        }
        let base = slug(line[hashes..].trim());
        let mut anchor = base.clone();
        let mut n = 0;
        while seen.contains(&anchor) {
            n += 1;
            anchor = format!("{base}-{n}");
        }
        seen.insert(anchor);
    }
    seen
}

/// What is wrong with the relative links of `text`, the page at `page`.
fn broken(page: &Path, text: &str) -> Vec<String> {
    let dir = page.parent().unwrap();
    let mut problems = Vec::new();
    for target in targets(text) {
        if target.contains("://") || target.starts_with("mailto:") {
            continue;
        }
        let (file, anchor) = match target.split_once('#') {
            Some((f, a)) => (f, Some(a)),
            None => (target.as_str(), None),
        };
        let path = if file.is_empty() {
            page.to_path_buf()
        } else {
            dir.join(file)
        };
        if !path.exists() {
            problems.push(format!("{}: {target}: no such file", page.display()));
            continue;
        }
        let Some(anchor) = anchor else { continue };
        if path.extension().is_some_and(|e| e == "md") {
            let heads = anchors(&std::fs::read_to_string(&path).unwrap());
            if !heads.contains(anchor) {
                problems.push(format!("{}: {target}: no such heading", page.display()));
            }
        }
    }
    problems
}

#[test]
fn every_relative_link_names_an_existing_file_and_heading() {
    let pages = pages();
    assert!(pages.len() > 10, "{pages:?}");
    let mut problems = Vec::new();
    let mut links = 0;
    for page in &pages {
        let text = std::fs::read_to_string(page).unwrap();
        links += targets(&text).len();
        problems.extend(broken(page, &text));
    }
    assert!(links > 50, "only {links} links found");
    assert!(
        problems.is_empty(),
        "broken links:\n{}",
        problems.join("\n")
    );
}

#[test]
fn a_missing_file_or_heading_is_reported() {
    let page = root().join("README.md");
    let text = "[a](docs/no-such-page.md) [b](ARCHITECTURE.md#no-such-heading) \
                [c](ARCHITECTURE.md#tests) [d](https://example.org/x)\n\
                ```\n[e](inside-a-fence.md)\n```\n";
    let problems = broken(&page, text);
    assert_eq!(problems.len(), 2, "{problems:?}");
    assert!(problems[0].ends_with("docs/no-such-page.md: no such file"));
    assert!(problems[1].ends_with("ARCHITECTURE.md#no-such-heading: no such heading"));
}

#[test]
fn slugs_follow_github() {
    assert_eq!(slug("`verify --json` schema"), "verify---json-schema");
    assert_eq!(
        slug("Robust adaptation (`--law`, `--dead-zone`, `--sigma`, `--radius`)"),
        "robust-adaptation---law---dead-zone---sigma---radius"
    );
    assert_eq!(
        slug("Yaw given up, and the flight stacks' failure policies"),
        "yaw-given-up-and-the-flight-stacks-failure-policies"
    );
    let twice = anchors("# A\n## A\n");
    assert!(twice.contains("a") && twice.contains("a-1"), "{twice:?}");
}

#[test]
fn readme_is_a_short_front_door() {
    let text = std::fs::read_to_string(root().join("README.md")).unwrap();
    let lines = text.lines().count();
    assert!(
        lines <= README_MAX_LINES,
        "README.md has {lines} lines (at most {README_MAX_LINES}): move detail into docs/"
    );
}

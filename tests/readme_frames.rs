//! The generated tables of the docs (real frames in docs/flight-stacks.md, spin searches in
//! docs/search.md) are the output of the command written above each:
//! `<!-- table: rotorproof ARGS -->` … `<!-- /table -->`. The test runs every such command
//! and fails when a block differs (ROTORPROOF_BLESS=1 rewrites the blocks).

use crate::common;

const BEGIN: &str = "<!-- table: rotorproof ";
const END: &str = "<!-- /table -->";

/// The page with every table block replaced by its command's output.
fn regenerated(page: &str) -> (String, usize) {
    let mut out = String::new();
    let mut rest = page;
    let mut blocks = 0;
    while let Some(start) = rest.find(BEGIN) {
        let line_end = start + rest[start..].find("-->").expect("marker closes") + 3;
        let args: Vec<&str> = rest[start + BEGIN.len()..line_end - 3]
            .split_whitespace()
            .collect();
        let o = common::rotorproof(&args);
        assert!(
            o.status.success(),
            "rotorproof {args:?}: {}",
            common::stderr(&o)
        );
        let end = line_end + rest[line_end..].find(END).expect("block ends");
        out.push_str(&rest[..line_end]);
        out.push('\n');
        out.push_str(&common::stdout(&o));
        rest = &rest[end..];
        blocks += 1;
    }
    out.push_str(rest);
    (out, blocks)
}

/// The pages that hold generated tables, with how many blocks each holds.
const PAGES: [(&str, usize); 2] = [("docs/flight-stacks.md", 1), ("docs/search.md", 2)];

#[test]
fn doc_frame_tables_are_the_commands_output() {
    for (page, want) in PAGES {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(page);
        let text = std::fs::read_to_string(&path).unwrap();
        let (fresh, blocks) = regenerated(&text);
        assert_eq!(blocks, want, "{page}: generated table blocks");
        if std::env::var_os("ROTORPROOF_BLESS").is_some() {
            std::fs::write(&path, &fresh).unwrap();
            continue;
        }
        assert!(
            fresh == text,
            "{page}'s frame table is stale: run ROTORPROOF_BLESS=1 cargo test --release --test main readme_frames"
        );
    }
}

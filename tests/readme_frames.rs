//! README's table of real frames is the output of the command written above it:
//! `<!-- table: rotorproof ARGS -->` … `<!-- /table -->`. The test runs every
//! such command and fails when the README block differs (ROTORPROOF_BLESS=1
//! rewrites the blocks).

use crate::common;

const BEGIN: &str = "<!-- table: rotorproof ";
const END: &str = "<!-- /table -->";

/// The README with every table block replaced by its command's output.
fn regenerated(readme: &str) -> (String, usize) {
    let mut out = String::new();
    let mut rest = readme;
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

#[test]
fn readme_frame_tables_are_the_commands_output() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/README.md");
    let readme = std::fs::read_to_string(path).unwrap();
    let (fresh, blocks) = regenerated(&readme);
    assert!(blocks >= 1, "README has no generated table");
    if std::env::var_os("ROTORPROOF_BLESS").is_some() {
        std::fs::write(path, &fresh).unwrap();
        return;
    }
    assert!(
        fresh == readme,
        "README's frame table is stale: run ROTORPROOF_BLESS=1 cargo test --release --test main readme_frames"
    );
}

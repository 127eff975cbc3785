//! The strict reader agrees with serde_json on valid files and refuses what
//! serde_json lets through (duplicate keys) or could choke on (size, depth);
//! the walker names the path of every problem and leaves no key unread.

use rotorproof_field::{Q, Q23};
use rotorproof_json::{Limits, Node, PathError, parse};
use serde_json::Value;

fn err(text: &str) -> String {
    parse(text, &Limits::INPUT).expect_err(text).to_string()
}

#[test]
fn agrees_with_serde_json_on_every_shipped_file() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let mut seen = 0;
    for dir in [
        "models",
        "models/scenarios",
        "models/dissertation",
        "tests/data/certs",
    ] {
        for entry in std::fs::read_dir(format!("{root}/{dir}")).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "json") {
                let text = std::fs::read_to_string(&path).unwrap();
                let ours = parse(&text, &Limits::CERTIFICATE)
                    .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
                let theirs: Value = serde_json::from_str(&text).unwrap();
                assert_eq!(ours, theirs, "{}", path.display());
                seen += 1;
            }
        }
    }
    assert!(seen >= 15, "only {seen} files");
}

#[test]
fn number_text_is_kept_exactly() {
    let v = parse(
        r#"{"a": 0.10, "b": -1.5e-3, "c": 123456789012345678901234567890}"#,
        &Limits::INPUT,
    )
    .unwrap();
    assert_eq!(v["a"].to_string(), "0.10");
    assert_eq!(v["b"].to_string(), "-1.5e-3");
    assert_eq!(v["c"].to_string(), "123456789012345678901234567890");
}

#[test]
fn strings_decode_escapes() {
    let v = parse(r#"["a\"b\\\/\n\u00e9\ud83d\ude00", "ü"]"#, &Limits::INPUT).unwrap();
    assert_eq!(v[0], "a\"b\\/\né😀");
    assert_eq!(v[1], "ü");
    assert!(err(r#"["\ud83d"]"#).contains("lone surrogate"));
    assert!(err("[\"a\nb\"]").contains("control character"));
}

#[test]
fn duplicate_keys_name_the_path_and_the_key() {
    let dup = "duplicate key 'mass' (each key may appear once per object)";
    assert_eq!(
        err(r#"{"mass": "-5", "mass": "2"}"#),
        format!("mass: {dup}")
    );
    assert_eq!(
        err(r#"{"a": [{}, {"b": {"mass": 1, "mass": 2}}]}"#),
        format!("a[1].b.mass: {dup}")
    );
    // Keys equal after decoding escapes are the same key.
    assert_eq!(
        err(r#"{"mass": 1, "\u006dass": 2}"#),
        format!("mass: {dup}")
    );
}

#[test]
fn size_and_depth_are_bounded() {
    let deep = "[".repeat(10_000) + &"]".repeat(10_000);
    assert!(
        err(&deep).contains("nested deeper than 32 levels"),
        "{}",
        err(&deep)
    );
    let ok = "[".repeat(32) + &"]".repeat(32);
    assert!(parse(&ok, &Limits::INPUT).is_ok());
    let big = format!("[\"{}\"]", "x".repeat(Limits::INPUT.max_bytes));
    assert!(err(&big).starts_with("the input is 4194308 bytes; the limit is 4194304 bytes"));
}

#[test]
fn syntax_errors_are_one_short_line_with_a_path() {
    for (text, want) in [
        (
            r#"{"frame": {"regular": [1, 2,]}}"#,
            "frame.regular[2]: not valid JSON: expected a value at line 1 column 29",
        ),
        (
            "{\"name\": ",
            "name: not valid JSON: unexpected end of input at line 1 column 10",
        ),
        (
            "[1] 2",
            "not valid JSON: unexpected text after the JSON value at line 1 column 5",
        ),
        (
            "[01]",
            "[0]: not valid JSON: malformed number at line 1 column 4",
        ),
        (
            "[1.]",
            "[0]: not valid JSON: malformed number at line 1 column 4",
        ),
        (
            "{1: 2}",
            "not valid JSON: expected a key (a string) at line 1 column 2",
        ),
        (
            r#"{"a" 1}"#,
            "a: not valid JSON: expected ':' at line 1 column 6",
        ),
        (
            "[NaN]",
            "[0]: not valid JSON: expected a value at line 1 column 2",
        ),
    ] {
        assert_eq!(err(text), want, "{text}");
    }
    let long_key = format!("{{\"{}\": [x]}}", "k".repeat(1_000_000));
    let e = err(&long_key);
    assert!(e.len() < 200 && !e.contains('\n'), "{e}");
}

/// A small format read with the walker: every error is `path: problem`.
fn walk(text: &str) -> Result<(Q, Vec<Q23>, Option<bool>), PathError> {
    let v = parse(text, &Limits::INPUT)?;
    let o = Node::root(&v).object()?;
    let mass = o.req("mass", |n| n.positive())?;
    let c_d = o.req("c_d", |n| n.items()?.iter().map(Node::q23).collect())?;
    let flag = o.opt("inner", |n| {
        let inner = n.object()?;
        inner.known(&["flag", "count"])?;
        inner.opt("count", |n| n.count())?;
        inner.opt("flag", |n| n.boolean())
    })?;
    o.finish()?;
    Ok((mass, c_d, flag.flatten()))
}

#[test]
fn the_walker_names_the_path_of_every_problem() {
    let (mass, c_d, flag) =
        walk(r#"{"mass": 0.5, "c_d": ["5√3/6", 2, "-1/8 + √6"], "inner": null}"#).unwrap();
    assert_eq!(mass, Q::new(1, 2));
    assert_eq!(c_d[0], Q23::sqrt3() * Q23::from(Q::new(5, 6)));
    assert_eq!(c_d[2].to_string(), "-1/8 + √6");
    assert_eq!(flag, None);
    let e = |text: &str| walk(text).expect_err(text).to_string();
    assert_eq!(e(r#"{"c_d": []}"#), "mass: missing");
    assert_eq!(
        e(r#"{"mass": true, "c_d": []}"#),
        "mass: expected a number, found a boolean"
    );
    assert_eq!(
        e(r#"{"mass": "-1", "c_d": []}"#),
        "mass: must be positive (got -1)"
    );
    assert_eq!(
        e(r#"{"mass": 1, "c_d": {}}"#),
        "c_d: expected an array, found an object"
    );
    assert!(
        e(r#"{"mass": 1, "c_d": [1, "2√5"]}"#).starts_with("c_d[1]: '2√5' is not an exact number")
    );
    assert_eq!(
        e(r#"{"mass": 1, "c_d": [], "mas": 1}"#),
        "mas: unknown field (did you mean 'mass'?)"
    );
    assert_eq!(
        e(r#"{"mass": 1, "c_d": [], "weight": 1}"#),
        "weight: unknown field (known here: c_d, inner, mass)"
    );
    // `known` rejects a misspelt key before a missing one is noticed.
    assert_eq!(
        e(r#"{"mass": 1, "c_d": [], "inner": {"flg": true}}"#),
        "inner.flg: unknown field (did you mean 'flag'?)"
    );
    assert_eq!(
        e(r#"{"mass": 1, "c_d": [], "inner": {"count": 2.5}}"#),
        "inner.count: expected a whole number, got 5/2"
    );
    let long = format!(r#"{{"mass": 1, "c_d": [], "{}": 1}}"#, "k".repeat(1000));
    assert!(
        e(&long).contains("… (1000 bytes): unknown field"),
        "{}",
        e(&long)
    );
    assert_eq!(PathError::new("", "whole").to_string(), "whole");
}

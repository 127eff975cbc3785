//! Fuzz targets for the three input parsers (model, scenario, certificate), run
//! as bounded proptests: mutations of the seed corpus (the shipped files and the
//! reproducers of tests/data/fuzz/) must never panic, must return quickly, and
//! on error must say so in one short line. Case counts keep the whole file
//! well under 30 s in release.

use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};
use std::path::Path;
use std::sync::LazyLock;
use std::time::{Duration, Instant};

/// Longest acceptable error (path + problem; the quoted value is at most 80 characters).
const MAX_ERROR: usize = 300;
/// A parse taking longer than this on inputs of a few kB is a hang in the making.
const MAX_PARSE: Duration = Duration::from_secs(1);

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Every `.json` of `dirs` (relative to the repository root), sorted by name.
fn seeds(dirs: &[&str]) -> Vec<String> {
    let mut paths: Vec<_> = dirs
        .iter()
        .flat_map(|d| {
            std::fs::read_dir(root().join(d))
                .unwrap()
                .map(|e| e.unwrap().path())
        })
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    paths.sort();
    paths
        .iter()
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect()
}

/// One edit of the text; positions and choices come from proptest.
#[derive(Clone, Debug)]
enum Mutation {
    /// Replace the byte at (fraction of the length) with this byte.
    Flip(f64, u8),
    /// Keep only the first fraction.
    Truncate(f64),
    /// Remove up to this many bytes from there.
    Delete(f64, usize),
    /// Give the n-th key a second time, before its first occurrence.
    DuplicateKey(usize),
    /// Replace the n-th number (or numeric string) with a hostile one.
    HugeNumber(usize, usize),
    /// Insert a fragment of JSON syntax.
    Insert(f64, &'static str),
    /// Wrap the document in this many arrays.
    Nest(usize),
}

const FRAGMENTS: [&str; 12] = [
    "{",
    "}",
    "[",
    "]",
    "\"",
    ",",
    ":",
    "null",
    "-",
    "1e",
    "\\u",
    "\"k\": 1, ",
];

fn hostile_number(kind: usize) -> String {
    match kind % 7 {
        0 => "9".repeat(20_001),
        1 => "1e4096".into(),
        2 => "-1e-4096".into(),
        3 => format!("\"0.{}1\"", "0".repeat(20_000)),
        4 => format!("\"1/{}\"", "7".repeat(5_000)),
        5 => "\"1/2/3\"".into(),
        _ => format!("2.{}", "3".repeat(4_000)),
    }
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let at = 0.0..1.0f64;
    prop_oneof![
        (at.clone(), any::<u8>()).prop_map(|(p, b)| Mutation::Flip(p, b)),
        at.clone().prop_map(Mutation::Truncate),
        (at.clone(), 1..64usize).prop_map(|(p, n)| Mutation::Delete(p, n)),
        (0..64usize).prop_map(Mutation::DuplicateKey),
        (0..64usize, 0..7usize).prop_map(|(n, k)| Mutation::HugeNumber(n, k)),
        (at, 0..FRAGMENTS.len()).prop_map(|(p, i)| Mutation::Insert(p, FRAGMENTS[i])),
        (1..200usize).prop_map(Mutation::Nest),
    ]
}

/// Byte offset at fraction `p` of `s`.
fn offset(s: &[u8], p: f64) -> usize {
    ((s.len() as f64 * p) as usize).min(s.len())
}

/// Starts of `"key":` (a string followed by a colon).
fn key_starts(s: &str) -> Vec<usize> {
    let b = s.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while let Some(j) = s[i..].find('"').map(|j| i + j) {
        let Some(end) = s[j + 1..].find('"').map(|e| j + 1 + e) else {
            break;
        };
        if s[end + 1..].trim_start().starts_with(':') {
            out.push(j);
        }
        i = end + 1;
        if i >= b.len() {
            break;
        }
    }
    out
}

/// Spans of number tokens and of strings that start with a digit or '-'.
fn number_spans(s: &str) -> Vec<(usize, usize)> {
    let b = s.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let starts =
            (b[i] == b'-' || b[i].is_ascii_digit()) && (i == 0 || b" :[,".contains(&b[i - 1]));
        if starts {
            let end = (i..b.len())
                .find(|&j| !b"0123456789.eE+-".contains(&b[j]))
                .unwrap_or(b.len());
            out.push((i, end));
            i = end;
        } else {
            i += 1;
        }
    }
    out
}

fn apply(text: &str, m: &Mutation) -> String {
    let mut b = text.as_bytes().to_vec();
    match *m {
        Mutation::Flip(p, byte) => {
            let i = offset(&b, p);
            if i < b.len() {
                b[i] = byte;
            }
        }
        Mutation::Truncate(p) => b.truncate(offset(&b, p)),
        Mutation::Delete(p, n) => {
            let i = offset(&b, p);
            b.drain(i..(i + n).min(b.len()));
        }
        Mutation::DuplicateKey(n) => {
            let keys = key_starts(text);
            if let Some(&k) = keys.get(n % keys.len().max(1)) {
                let end = k + 1 + text[k + 1..].find('"').unwrap();
                let copy = format!("{}: 0, ", &text[k..=end]);
                b.splice(k..k, copy.into_bytes());
            }
        }
        Mutation::HugeNumber(n, kind) => {
            let spans = number_spans(text);
            if let Some(&(s, e)) = spans.get(n % spans.len().max(1)) {
                b.splice(s..e, hostile_number(kind).into_bytes());
            }
        }
        Mutation::Insert(p, frag) => {
            let i = offset(&b, p);
            b.splice(i..i, frag.bytes());
        }
        Mutation::Nest(depth) => {
            let mut wrapped = "[".repeat(depth).into_bytes();
            wrapped.extend(b);
            wrapped.extend("]".repeat(depth).into_bytes());
            b = wrapped;
        }
    }
    // The CLI reads files as UTF-8; a flipped byte that breaks it is refused before parsing.
    String::from_utf8_lossy(&b).into_owned()
}

/// Applies `mutations` in turn (each to the previous result).
fn mutate(seed: &str, mutations: &[Mutation]) -> String {
    mutations.iter().fold(seed.to_string(), |t, m| apply(&t, m))
}

/// Runs `parse`, requiring a prompt return and a one-line error.
fn check<T>(
    text: &str,
    parse: impl FnOnce(&str) -> Result<T, String>,
) -> Result<(), TestCaseError> {
    check_within(text, MAX_PARSE, parse)
}

fn check_within<T>(
    text: &str,
    limit: Duration,
    parse: impl FnOnce(&str) -> Result<T, String>,
) -> Result<(), TestCaseError> {
    let start = Instant::now();
    let result = parse(text);
    let took = start.elapsed();
    prop_assert!(took < limit, "took {took:?} on {} bytes", text.len());
    if let Err(e) = result {
        prop_assert!(!e.is_empty() && !e.contains('\n'), "not one line: {e:?}");
        prop_assert!(
            e.chars().count() <= MAX_ERROR,
            "{} characters: {e:.400}",
            e.chars().count()
        );
    }
    Ok(())
}

static MODELS: LazyLock<Vec<String>> =
    LazyLock::new(|| seeds(&["models", "tests/data/fuzz/model"]));
static SCENARIOS: LazyLock<Vec<String>> =
    LazyLock::new(|| seeds(&["models/scenarios", "tests/data/fuzz/scenario"]));
/// The smallest certificate (quad) and the reproducers: hexa and octo take seconds to re-verify.
static CERTIFICATES: LazyLock<Vec<String>> = LazyLock::new(|| {
    seeds(&["tests/data/certs", "tests/data/fuzz/certificate"])
        .into_iter()
        .filter(|t| t.len() < 50_000)
        .collect()
});

fn config(cases: u32) -> Config {
    Config {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        ..Config::default()
    }
}

fn model(text: &str) -> Result<(), String> {
    rotorproof_airframe::parse_model(text)
        .map(drop)
        .map_err(|e| e.to_string())
}

fn scenario(text: &str) -> Result<(), String> {
    rotorproof_sim::Scenario::parse(text)
        .map(drop)
        .map_err(|e| e.to_string())
}

/// Reading and re-verifying a certificate, as `check-cert` does. A reading
/// error is checked like any other; the checker's verdict (an INVALID reason,
/// not an input error) must be one line, but its length is not asserted: it
/// quotes stated values in full (crates/certcheck, another part of issue 11).
fn certificate(text: &str) -> Result<(), String> {
    let v = rotorproof_json::parse(text, &rotorproof_json::Limits::CERTIFICATE)
        .map_err(|e| e.to_string())?;
    if let Err(reason) = rotorproof_certcheck::check(&v) {
        assert!(
            !reason.problem.is_empty() && !reason.to_string().contains('\n'),
            "certcheck: not one line: {reason:.400}"
        );
    }
    Ok(())
}

#[test]
fn every_seed_is_handled() {
    let all = [
        (
            seeds(&["models", "tests/data/fuzz/model"]),
            model as fn(&str) -> Result<(), String>,
        ),
        (
            seeds(&["models/scenarios", "tests/data/fuzz/scenario"]),
            scenario,
        ),
        (
            seeds(&["tests/data/certs", "tests/data/fuzz/certificate"]),
            certificate,
        ),
    ];
    for (texts, parse) in all {
        assert!(texts.len() >= 4);
        for t in &texts {
            // Seeds include the 1 MB octocopter certificates, re-verified in full.
            check_within(t, Duration::from_secs(20), parse).unwrap();
        }
    }
    // The reproducers are errors; the shipped files are not.
    for t in seeds(&["tests/data/fuzz/model"]) {
        assert!(model(&t).is_err());
    }
    for t in seeds(&["tests/data/fuzz/scenario"]) {
        assert!(scenario(&t).is_err());
    }
    for t in seeds(&["tests/data/fuzz/certificate"]) {
        let v = rotorproof_json::parse(&t, &rotorproof_json::Limits::CERTIFICATE);
        assert!(v.map_or(true, |v| rotorproof_certcheck::check(&v).is_err()));
    }
}

proptest! {
    #![proptest_config(config(4000))]
    #[test]
    fn mutated_models_never_panic(seed in any::<prop::sample::Index>(), ms in prop::collection::vec(mutation(), 1..4)) {
        check(&mutate(seed.get::<String>(&MODELS), &ms), model)?;
    }
}

proptest! {
    #![proptest_config(config(4000))]
    #[test]
    fn mutated_scenarios_never_panic(seed in any::<prop::sample::Index>(), ms in prop::collection::vec(mutation(), 1..4)) {
        check(&mutate(seed.get::<String>(&SCENARIOS), &ms), scenario)?;
    }
}

proptest! {
    // Few cases: a mutation that keeps the certificate valid costs a full re-verification (~0.4 s).
    #![proptest_config(config(60))]
    #[test]
    fn mutated_certificates_never_panic(seed in any::<prop::sample::Index>(), ms in prop::collection::vec(mutation(), 1..4)) {
        check_within(&mutate(seed.get::<String>(&CERTIFICATES), &ms), Duration::from_secs(5), certificate)?;
    }
}

/// The mutations do what they say (so the fuzzing is not vacuous): on the quad
/// model a duplicated key and each hostile number give their own error.
#[test]
fn mutations_reach_the_checks_they_target() {
    let quad = std::fs::read_to_string(root().join("models/quad-x.json")).unwrap();
    let e = model(&apply(&quad, &Mutation::DuplicateKey(3))).unwrap_err();
    assert!(e.contains("duplicate key"), "{e}");
    let rotors = number_spans(&quad)
        .iter()
        .position(|&(s, _)| quad[..s].ends_with("\"rotors\": "))
        .unwrap();
    for kind in 0..7 {
        let e = model(&apply(&quad, &Mutation::HugeNumber(rotors, kind))).unwrap_err();
        assert!(e.starts_with("frame.regular.rotors: "), "{kind}: {e}");
    }
    let e = model(&apply(&quad, &Mutation::Nest(100))).unwrap_err();
    assert!(e.contains("nested deeper than 32 levels"), "{e}");
}

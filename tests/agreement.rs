//! Text and JSON agree: every number `verify` prints in its tables is in its
//! `--json` document, for every shipped model and the built-in frames of the
//! README, plain, with `--allocations` and with `--lock-in-place`; and so for
//! `survey` of the shipped models and `search` of the built-in frames.
//!
//! The matching rule. A number token of a text is a maximal run
//! `-?D(.D)?(e-?D)?(/D)?` (D: ASCII digits) not preceded by a letter, digit,
//! `_` or `.` (so the `1` of "(A1)" or "x1" is a name, not a number); the `-`
//! belongs to it unless a digit, letter, `)` or `_` precedes it. The document's
//! numbers are its JSON numbers (their exact text) and the number tokens of its
//! strings (the same tokenizer). A text token is found in the document when:
//! - its text is one of the document's number texts ("4/3", "(s+1)^4", "19.6"
//!   all reach the text verbatim from strings of the document), or
//! - it is a rational `p/q` equal to a document number (a fraction or a
//!   terminating decimal), or whose `p` and `q` are both document numbers (a
//!   count of a total: "16/28" compensable of 28 patterns), or
//! - it is a decimal with k digits after the point ("1.3333", "0.0490000") and
//!   a document number rounds to it at k digits, or it is in scientific form
//!   ("1.20000e-7") and a document number prints so with as many digits, or
//! - it is an integer and a document number lies within 1e-9 (relative) of it
//!   (an arm angle of 45° is the double 45.00000000000001).
//!
//! Not numbers of the document, so cut out before tokenizing: the fixed words
//! of the layout in [`LABELS`] (equation numbers, "6 significant digits", "the
//! pattern at ψ = 0"), and the ordinal "[n]" that opens each condition's block,
//! which is checked instead to count 1, 2, … up to the document's number of
//! conditions. Nothing else is exempt: a count, a bound, a threshold or a
//! matrix entry shown in the text and absent from the JSON fails the test.

use crate::common::{model_files, rotorproof, stderr, stdout};
use std::collections::HashSet;

/// The layout's own words that contain digits, cut from the text before it is tokenized.
const LABELS: &[&str] = &[
    "(model (3.1)-(3.9),",
    "d_i(s) = (s+1)^k",
    "to 6 significant digits",
    "at hover, ψ = 0)",
    "from rotor 1",
    "rotor 1 first",
    "(see line 1)",
    "sets of 2+ rotors",
];

/// The number tokens of `text` (the rule of the module's comment).
fn tokens(text: &str) -> Vec<String> {
    let c: Vec<char> = text.chars().collect();
    let digits = |i: &mut usize| {
        let start = *i;
        while *i < c.len() && c[*i].is_ascii_digit() {
            *i += 1;
        }
        *i > start
    };
    let mut out = Vec::new();
    let mut i = 0;
    while i < c.len() {
        let prev = (i > 0).then(|| c[i - 1]);
        let name_before = prev.is_some_and(|p| p.is_alphanumeric() || p == '_' || p == '.');
        let minus = c[i] == '-'
            && c.get(i + 1).is_some_and(char::is_ascii_digit)
            && !prev.is_some_and(|p| p.is_alphanumeric() || p == ')' || p == '_');
        if name_before && c[i].is_ascii_digit() {
            // A name's digits, all of them: "x12" yields no "2".
            digits(&mut i);
            continue;
        }
        if !(c[i].is_ascii_digit() || minus) {
            i += 1;
            continue;
        }
        let start = i;
        i += usize::from(minus);
        digits(&mut i);
        let take = |i: &mut usize, lead: &[char]| {
            let save = *i;
            if *i < c.len() && lead.contains(&c[*i]) {
                *i += 1;
                if *i < c.len() && c[*i] == '-' && lead == ['e'] {
                    *i += 1;
                }
                if digits(i) {
                    return;
                }
            }
            *i = save;
        };
        take(&mut i, &['.']);
        take(&mut i, &['e']);
        take(&mut i, &['/']);
        out.push(c[start..i].iter().collect());
    }
    out
}

/// An exact rational of a token ("-4/3", "19.6", "12"), when it fits in i128.
fn rational(t: &str) -> Option<(i128, i128)> {
    if t.contains('e') {
        return None;
    }
    let (num, den) = t.split_once('/').unwrap_or((t, "1"));
    let (int, frac) = num.split_once('.').unwrap_or((num, ""));
    let scale = 10i128.checked_pow(u32::try_from(frac.len()).ok()?)?;
    let n: i128 = format!("{int}{frac}").parse().ok()?;
    let d: i128 = den.parse::<i128>().ok()?.checked_mul(scale)?;
    (d != 0).then_some((n, d))
}

/// What the document holds, indexed for the rules of the module's comment.
struct Numbers {
    texts: HashSet<String>,
    rationals: Vec<(i128, i128)>,
    values: Vec<f64>,
}

impl Numbers {
    fn of(doc: &serde_json::Value) -> Numbers {
        let mut texts = HashSet::new();
        collect(doc, &mut texts);
        let rationals = texts.iter().filter_map(|t| rational(t)).collect();
        let values = texts
            .iter()
            .filter_map(|t| match rational(t) {
                Some((n, d)) => Some(n as f64 / d as f64),
                None => t.parse::<f64>().ok(),
            })
            .collect();
        Numbers {
            texts,
            rationals,
            values,
        }
    }

    fn holds(&self, t: &str) -> bool {
        if self.texts.contains(t) {
            return true;
        }
        if t.contains('/') {
            let Some((n, d)) = rational(t) else {
                return false;
            };
            let (count, total) = t.split_once('/').unwrap_or_default();
            if self.texts.contains(count) && self.texts.contains(total) {
                return true;
            }
            return self.rationals.iter().any(|&(m, e)| {
                n.checked_mul(e)
                    .is_some_and(|l| Some(l) == m.checked_mul(d))
            });
        }
        if let Some((mantissa, _)) = t.split_once('e') {
            let places = mantissa.split_once('.').map_or(0, |(_, f)| f.len());
            return self.values.iter().any(|v| format!("{v:.places$e}") == t);
        }
        if let Some((_, frac)) = t.split_once('.') {
            let places = frac.len();
            return self.values.iter().any(|v| format!("{v:.places$}") == t);
        }
        let Ok(n) = t.parse::<f64>() else {
            return false;
        };
        self.values
            .iter()
            .any(|v| (v - n).abs() <= 1e-9 * n.abs().max(1.0))
    }
}

/// Every number text of a JSON value: its numbers as written, its strings' tokens.
fn collect(v: &serde_json::Value, out: &mut HashSet<String>) {
    match v {
        serde_json::Value::Number(n) => {
            out.insert(n.to_string());
        }
        serde_json::Value::String(s) => out.extend(tokens(s)),
        serde_json::Value::Array(a) => a.iter().for_each(|x| collect(x, out)),
        serde_json::Value::Object(m) => m.values().for_each(|x| collect(x, out)),
        _ => {}
    }
}

/// The text without its labels and condition ordinals (checked against `conditions`).
fn numbers_text(text: &str, conditions: usize) -> Result<String, String> {
    let mut next = 1;
    let mut out = String::new();
    for line in text.lines() {
        let mut line = line.to_string();
        if let Some(rest) = line.strip_prefix('[')
            && let Some((n, tail)) = rest.split_once("] ")
            && n.parse::<usize>().is_ok()
        {
            if n != next.to_string() || next > conditions {
                return Err(format!(
                    "condition ordinal [{n}]: expected [{next}] of {conditions} conditions"
                ));
            }
            next += 1;
            line = tail.to_string();
        }
        for label in LABELS {
            line = line.replace(label, " ");
        }
        out += &line;
        out.push('\n');
    }
    Ok(out)
}

/// The numbers of `text` that `doc` does not hold.
fn missing(text: &str, doc: &serde_json::Value) -> Vec<String> {
    let conditions = doc["conditions"].as_array().map_or(0, Vec::len);
    let text = match numbers_text(text, conditions) {
        Ok(t) => t,
        Err(e) => return vec![e],
    };
    let numbers = Numbers::of(doc);
    let mut out: Vec<String> = tokens(&text)
        .into_iter()
        .filter(|t| !numbers.holds(t))
        .collect();
    out.dedup();
    out
}

/// The verify arguments checked: every shipped model and the README's built-in
/// frames, plain, with `--allocations` and with `--lock-in-place`; the built-in
/// frames also under both PX4 failure policies, and a hexarotor that cannot hover
/// (its conditions infeasible).
fn runs() -> Vec<Vec<String>> {
    let files = model_files("models")
        .into_iter()
        .chain(model_files("models/flight"))
        .map(|m| vec![m]);
    let frames = [("quad", "X"), ("hexa", "NNPPNP"), ("octo", "NNPPNNPP")]
        .map(|(f, s)| vec![f.to_string(), s.to_string()]);
    let mut v = Vec::new();
    for source in files.chain(frames.clone()) {
        for extra in [&[][..], &["--allocations"], &["--lock-in-place"]] {
            let extra: Vec<String> = extra.iter().map(|x| x.to_string()).collect();
            v.push([&source[..], &extra[..]].concat());
        }
    }
    for source in frames {
        for policy in ["px4-stop-opposite", "px4-reverse-opposite"] {
            v.push([&source[..], &["--policy".into(), policy.into()]].concat());
        }
    }
    v.push(vec!["hexa".into(), "PPPPPP".into()]);
    v
}

#[test]
fn every_number_of_the_verify_text_is_in_its_json() {
    let runs: Vec<Vec<String>> = runs()
        .into_iter()
        .map(|run| [vec!["verify".to_string()], run].concat())
        .collect();
    assert_agree(&runs, 1);
}

/// Each run's text against its `--json` (exit codes up to `worst` and equal).
fn assert_agree(runs: &[Vec<String>], worst: i32) {
    let mut failures = Vec::new();
    for run in runs {
        let mut args: Vec<&str> = run.iter().map(String::as_str).collect();
        let text = rotorproof(&args);
        args.push("--json");
        let json = rotorproof(&args);
        assert!(
            text.status.code().is_some_and(|c| c <= worst) && json.status == text.status,
            "{args:?}: {}",
            stderr(&text)
        );
        let doc: serde_json::Value =
            serde_json::from_slice(&json.stdout).expect("--json prints JSON");
        let lost = missing(&stdout(&text), &doc);
        if !lost.is_empty() {
            failures.push(format!("{args:?}: {lost:?}"));
        }
    }
    assert!(
        failures.is_empty(),
        "numbers not in the JSON:\n{}",
        failures.join("\n")
    );
}

/// The rule finds what it should and only that, on a doctored pair: a text
/// showing a count and a threshold its document does not hold.
#[test]
fn a_number_the_json_lacks_is_found() {
    let doc = serde_json::json!({
        "conditions": [{"name": "hover"}],
        "survival": {"value": 1.3333333333333333, "exact": "4/3", "t": 45.00000000000001},
        "minors": "-177/1736*(s+1)^4",
        "small": 1.2e-7,
        "trim": "19.6"
    });
    let good = "[1] hover\n  any 1 failed: > 1.3333  (4/3)\n  arms at 45°\n  \
                -177/1736*(s+1)^4, 98/5 N, 1.20000e-7, rotor 1 first\n";
    assert_eq!(missing(good, &doc), Vec::<String>::new());
    let doctored = good.replace("1.3333", "1.3334").replace("98/5", "97/5");
    assert_eq!(missing(&doctored, &doc), ["1.3334", "97/5"]);
    assert_eq!(missing(&format!("{good}  7 of 9\n"), &doc), ["7", "9"]);
    assert_eq!(
        missing(&format!("{good}[2] cruise\n"), &doc),
        ["condition ordinal [2]: expected [2] of 1 conditions"]
    );
    assert_eq!(
        tokens("(A1) x_12 -3 a-4 (s+1)^2 2.5e-3 1/3."),
        ["-3", "4", "1", "2", "2.5e-3", "1/3"]
    );
}

/// The other commands with a `--json` document: their text's numbers are in it too.
#[test]
fn every_number_of_the_survey_and_search_texts_is_in_their_json() {
    let runs: [&[&str]; 5] = [
        &["survey", "models"],
        &["survey", "models", "--max-failures", "3"],
        &["search", "hexa"],
        &["search", "octo", "--all", "--max-failures", "1"],
        &["search", "quad", "--objective", "yaw-free:1"],
    ];
    let runs: Vec<Vec<String>> = runs
        .iter()
        .map(|r| r.iter().map(|x| x.to_string()).collect())
        .collect();
    assert_agree(&runs, 0);
}

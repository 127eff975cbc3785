//! Mutation testing of `check-cert` (issue #11): every field of sample
//! families of the shipped certificates is mutated systematically (numbers
//! changed, signs and openness flipped, keys dropped or added, entries
//! dropped, duplicated or swapped, strings edited), and each mutant goes to
//! the checker. A mutant the checker accepts must match an entry of
//! tests/data/cert_mutations.json, which says why that mutation does not
//! change the claim (or weakens it to a claim still proved) and whether
//! `check-cert --model` rejects it; every table entry must be hit.

use rotorproof_certcheck::check;
use serde_json::{Value, json};
use std::collections::BTreeSet;
use std::path::Path;
use std::process::Command;

#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Step {
    Key(String),
    Index(usize),
}

fn path_text(p: &[Step]) -> String {
    p.iter()
        .map(|s| match s {
            Step::Key(k) => k.clone(),
            Step::Index(i) => i.to_string(),
        })
        .collect::<Vec<_>>()
        .join("/")
}

fn at<'a>(v: &'a mut Value, p: &[Step]) -> &'a mut Value {
    p.iter().fold(v, |v, s| match s {
        Step::Key(k) => &mut v[k.as_str()],
        Step::Index(i) => &mut v[*i],
    })
}

fn rational(s: &str) -> Option<(i128, i128)> {
    let (n, d) = s.split_once('/').unwrap_or((s, "1"));
    Some((n.parse().ok()?, d.parse().ok()?))
}

/// One mutation of the value at a path: its name and the new value (`None`
/// removes the value from its parent).
fn leaf_mutations(v: &Value) -> Vec<(&'static str, Option<Value>)> {
    let mut out = Vec::new();
    match v {
        Value::String(s) if s == "+" || s == "-" => {
            out.push(("flip_sign", Some(json!(if s == "+" { "-" } else { "+" }))))
        }
        Value::String(s) => match rational(s) {
            Some((n, d)) => {
                let q = |n: i128, d: i128| {
                    if d == 1 {
                        n.to_string()
                    } else {
                        format!("{n}/{d}")
                    }
                };
                out.push(("add_one", Some(json!(q(n + d, d)))));
                if n != 0 {
                    out.push(("negate", Some(json!(q(-n, d)))));
                    out.push(("halve", Some(json!(q(n, 2 * d)))));
                    out.push(("zero", Some(json!("0"))));
                }
            }
            None => out.push(("edit_string", Some(json!(format!("{s}x"))))),
        },
        Value::Bool(b) => out.push(("flip_bool", Some(json!(!b)))),
        Value::Number(n) => {
            let k = n.as_u64().unwrap_or(0);
            out.push(("increment", Some(json!(k + 1))));
            if k > 0 {
                out.push(("decrement", Some(json!(k - 1))));
            }
        }
        _ => {}
    }
    out
}

/// Indices of an array worth mutating: all of a short one, else the first
/// two and the last; inside the failure geometry (columns of four numbers
/// of four coordinates) the first and the last (keeps the run short; each
/// position kind is covered).
fn sample_indices(n: usize, geometry: bool) -> Vec<usize> {
    match (n, geometry) {
        (0, _) => vec![],
        (_, true) => {
            if n == 1 {
                vec![0]
            } else {
                vec![0, n - 1]
            }
        }
        (..=4, false) => (0..n).collect(),
        _ => vec![0, 1, n - 1],
    }
}

struct Mutant {
    path: String,
    kind: &'static str,
    cert: Value,
}

/// Every mutant of `base`; the failure geometry's numbers only when `geometry`.
fn mutants(base: &Value, geometry: bool) -> Vec<Mutant> {
    let mut out = Vec::new();
    let mut stack = vec![Vec::<Step>::new()];
    while let Some(p) = stack.pop() {
        let in_geometry = p.first() == Some(&Step::Key("failure_geometry".into()));
        if in_geometry && !geometry && p.len() > 1 {
            continue;
        }
        // The 7-variable box proofs take ~0.2 s a check: their claim fields are
        // mutated here, their Bernstein data in the failure families' proofs.
        let boxed = base["families"]
            .as_array()
            .is_some_and(|f| f.iter().any(|f| f["name"] == "fixed_attitude"));
        if boxed && p.len() > 5 && p[2] == Step::Key("proofs".into()) {
            continue;
        }
        let mut probe = base.clone();
        let v = at(&mut probe, &p).clone();
        let mut repl: Vec<(&'static str, Value)> = Vec::new();
        let mut push = |kind: &'static str, new: Value| repl.push((kind, new));
        match &v {
            Value::Object(m) => {
                for (k, _) in m {
                    let mut c = base.clone();
                    at(&mut c, &p).as_object_mut().map(|o| o.remove(k));
                    let mut q = p.clone();
                    q.push(Step::Key(k.clone()));
                    out.push(Mutant {
                        path: path_text(&q),
                        kind: "drop_key",
                        cert: c,
                    });
                    stack.push(q);
                }
                let mut extended = m.clone();
                extended.insert("unknown".into(), json!(0));
                push("add_key", Value::Object(extended));
                // A bound's openness.
                for (from, to) in [("open", "closed"), ("closed", "open")] {
                    if m.len() == 1 && m.contains_key(from) {
                        push("flip_openness", json!({ to: m[from].clone() }));
                    }
                }
            }
            Value::Array(a) if !a.is_empty() => {
                for i in sample_indices(a.len(), in_geometry) {
                    let mut q = p.clone();
                    q.push(Step::Index(i));
                    stack.push(q);
                    let mut dropped = a.clone();
                    dropped.remove(i);
                    push("drop_entry", Value::Array(dropped));
                }
                let mut dup = a.clone();
                dup.insert(0, a[0].clone());
                push("duplicate_entry", Value::Array(dup));
                if a.len() >= 2 && a[0] != a[1] {
                    let mut sw = a.clone();
                    sw.swap(0, 1);
                    push("swap_entries", Value::Array(sw));
                }
            }
            leaf => {
                for (kind, new) in leaf_mutations(leaf) {
                    if let Some(n) = new.filter(|n| n != leaf) {
                        push(kind, n);
                    }
                }
            }
        }
        for (kind, new) in repl {
            let mut c = base.clone();
            *at(&mut c, &p) = new;
            out.push(Mutant {
                path: path_text(&p),
                kind,
                cert: c,
            });
        }
    }
    out
}

fn read(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).expect("readable")).expect("JSON")
}

/// The method list of a family's proofs, to pick one family of each shape.
fn shape(f: &Value) -> String {
    let methods: Vec<String> = f["proofs"]
        .as_array()
        .into_iter()
        .flatten()
        .map(|p| p["method"].to_string())
        .collect();
    format!(
        "{} {} {}",
        f["name"],
        f.get("failed").is_some(),
        methods.join(",")
    )
}

/// One-family certificates: the first family of every shape of `cert`.
fn samples(cert: &Value) -> Vec<Value> {
    let mut seen = BTreeSet::new();
    let mut out = Vec::new();
    for f in cert["families"].as_array().expect("families") {
        if seen.insert(shape(f)) {
            let mut c = cert.clone();
            c["families"] = json!([f]);
            if f.get("failed").is_none() {
                c.as_object_mut().map(|o| o.remove("failure_geometry"));
            }
            out.push(c);
        }
    }
    out
}

struct Benign {
    path: String,
    mutations: Vec<String>,
    with_model: String,
    hits: usize,
    hits_here: std::collections::BTreeMap<String, usize>,
}

fn table() -> Vec<Benign> {
    let t = read(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/cert_mutations.json"
    )));
    let entries = t["benign"].as_array().expect("benign");
    entries
        .iter()
        .map(|e| {
            assert!(
                e["reason"].as_str().is_some_and(|r| r.len() > 20),
                "every entry gives its reason: {e}"
            );
            Benign {
                path: e["path"].as_str().expect("path").to_string(),
                mutations: e["mutations"]
                    .as_array()
                    .expect("mutations")
                    .iter()
                    .map(|m| m.as_str().expect("str").to_string())
                    .collect(),
                with_model: e["with_model"].as_str().expect("with_model").to_string(),
                hits: 0,
                hits_here: Default::default(),
            }
        })
        .collect()
}

/// "families/*/degrees/lo" matches "families/0/degrees/lo"; "**" any tail.
fn matches(pattern: &str, path: &str) -> bool {
    let (p, q): (Vec<&str>, Vec<&str>) = (pattern.split('/').collect(), path.split('/').collect());
    if let Some(prefix) = pattern.strip_suffix("/**") {
        return matches(
            prefix,
            &q[..prefix.split('/').count().min(q.len())].join("/"),
        );
    }
    p.len() == q.len() && p.iter().zip(&q).all(|(a, b)| *a == "*" || a == b)
}

fn model_verdict(stem: &str, cert: &Value) -> bool {
    let file = std::env::temp_dir().join(format!(
        "rotorproof-mutant-{}-{stem}.json",
        std::process::id()
    ));
    std::fs::write(&file, cert.to_string()).expect("writable");
    let model = format!("models/{stem}.json");
    let o = Command::new(env!("CARGO_BIN_EXE_rotorproof"))
        .args([
            "check-cert",
            file.to_str().expect("utf-8"),
            "--model",
            &model,
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs");
    let _ = std::fs::remove_file(&file);
    o.status.code() == Some(0)
}

#[test]
fn every_claim_changing_mutation_is_rejected() {
    let dir = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/certs"));
    let mut benign = table();
    let mut unexpected = Vec::new();
    let (mut total, mut accepted) = (0, 0);
    let mut certs: Vec<_> = std::fs::read_dir(dir)
        .expect("certs")
        .map(|e| e.expect("entry").path())
        .collect();
    certs.sort();
    for path in certs {
        let stem = path
            .file_stem()
            .and_then(|s| s.to_str())
            .expect("name")
            .to_string();
        let full = read(&path);
        let mut bases = samples(&full);
        // A few families together, for family-level edits (order, drop, duplicate).
        if full.get("failure_geometry").is_none() {
            let mut few = full.clone();
            few["families"] = json!(full["families"].as_array().expect("families")[..2]);
            bases.push(few);
        }
        let mut geometry_done = false;
        for base in bases {
            check(&base).unwrap_or_else(|e| panic!("{stem}: base certificate invalid: {e}"));
            let geometry = base.get("failure_geometry").is_some()
                && !std::mem::replace(&mut geometry_done, base.get("failure_geometry").is_some());
            for m in mutants(&base, geometry) {
                total += 1;
                if check(&m.cert).is_err() {
                    continue;
                }
                accepted += 1;
                match benign
                    .iter_mut()
                    .find(|b| matches(&b.path, &m.path) && b.mutations.iter().any(|k| k == m.kind))
                {
                    Some(b) => {
                        // The binary binds a few hits of each entry per certificate to the model.
                        if b.hits_here.get(&stem).copied().unwrap_or(0) < 2 {
                            let with_model = if model_verdict(&stem, &m.cert) {
                                "accepted"
                            } else {
                                "rejected"
                            };
                            assert_eq!(
                                with_model, b.with_model,
                                "{stem}: {} {}: with --model",
                                m.path, m.kind
                            );
                            *b.hits_here.entry(stem.clone()).or_default() += 1;
                        }
                        b.hits += 1;
                    }
                    None => unexpected.push(format!("{stem}: {} {}", m.path, m.kind)),
                }
                if std::env::var_os("CERT_MUTATIONS_LIST").is_some() {
                    eprintln!("accepted {stem}: {} {}", m.path, m.kind);
                }
            }
        }
    }
    assert!(
        unexpected.is_empty(),
        "{} accepted mutants not in the table:\n{}",
        unexpected.len(),
        unexpected.join("\n")
    );
    let unused: Vec<&str> = benign
        .iter()
        .filter(|b| b.hits == 0)
        .map(|b| b.path.as_str())
        .collect();
    assert!(unused.is_empty(), "table entries never hit: {unused:?}");
    assert!(total > 1000, "{total} mutants");
    for b in &benign {
        eprintln!("  benign {} {:?}: {} accepted", b.path, b.mutations, b.hits);
    }
    eprintln!("{total} mutants, {accepted} accepted (all listed benign)");
}

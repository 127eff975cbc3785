//! The text of `rotorproof prove` and `rotorproof check-cert` (the engine
//! proves, writes and re-checks; this renders its reports, 100 columns wide).

use crate::text::fit;
use rotorproof_engine::{
    CertVerdict, CheckCertReport, ClimbNote, CoordDoc, CounterexampleDoc, FamilyResult,
    IntervalDoc, OutcomeDoc, ProveReport, RootDoc, ValueDoc, Written,
};

/// "x (53.1301°)" for a half-angle tangent, "x" otherwise.
fn value_text(v: &ValueDoc) -> String {
    match v.degrees {
        Some(d) => format!("{} ({d:.4}°)", v.exact),
        None => v.exact.clone(),
    }
}

fn deg(v: &ValueDoc) -> String {
    format!("{:.4}°", v.degrees.unwrap_or_default())
}

/// A sign-change location in `var`; half-angle tangents also in degrees.
fn root_text(var: &str, r: &RootDoc) -> String {
    match r {
        RootDoc::Exact { at } if at.degrees.is_some() => format!("t = {}", value_text(at)),
        RootDoc::Open { lo, hi } if lo.degrees.is_some() => {
            format!(
                "t ∈ ({}, {}) ({} … {})",
                lo.exact,
                hi.exact,
                deg(lo),
                deg(hi)
            )
        }
        RootDoc::Exact { at } => format!("{var} = {}", at.exact),
        RootDoc::Open { lo, hi } => format!(
            "{var} ∈ ({}, {}) ({:.6} … {:.6})",
            lo.exact, hi.exact, lo.value, hi.value
        ),
    }
}

/// The lines describing a minor that was not proved.
fn failure_text(k: usize, minor: &str, o: &OutcomeDoc) -> String {
    let mut s = format!("  Δ{k} = {minor}: NOT proved\n");
    match o {
        OutcomeDoc::Undecided { subdivisions } => {
            s += &format!("    undecided after {subdivisions} subdivisions\n")
        }
        OutcomeDoc::Counterexample(c) => s += &counterexample_text(c, "    "),
        OutcomeDoc::Proved { .. } => {}
    }
    s
}

fn counterexample_text(c: &CounterexampleDoc, indent: &str) -> String {
    let at = |p: &[CoordDoc]| {
        p.iter()
            .map(|c| format!("{} = {}", c.var, value_text(&c.value)))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut s = format!(
        "{indent}sign {} at {}\n",
        c.reference_sign,
        at(&c.reference)
    );
    match &c.witness {
        Some(w) => s += &format!("{indent}witness: sign {} at {}\n", w.sign, at(&w.point)),
        None => {
            s += &format!(
                "{indent}no rational point with another sign: it vanishes or is undefined at the points below\n"
            )
        }
    }
    // Several coordinates: say along which one the changes were located.
    let along = if c.reference.len() > 1 {
        format!(" (along {}, the others as above)", c.var)
    } else {
        String::new()
    };
    for r in &c.sign_changes {
        s += &format!("{indent}sign change at {}{along}\n", root_text(&c.var, r));
    }
    for r in &c.zeros {
        s += &format!(
            "{indent}zero or pole (no sign change) at {}\n",
            root_text(&c.var, r)
        );
    }
    s
}

/// A failure minor not proved on the radical box, decided at √2, √3 exactly.
fn exact_text(exact: Option<&OutcomeDoc>) -> String {
    match exact {
        Some(OutcomeDoc::Counterexample(c)) => {
            "    at r2 = √2, r3 = √3 exactly (a counterexample of the true minor):\n".to_string()
                + &counterexample_text(c, "      ")
        }
        Some(OutcomeDoc::Proved { sign }) => {
            format!(
                "    at r2 = √2, r3 = √3 exactly the sign is {sign} throughout (not certified: the enclosure is too wide)\n"
            )
        }
        _ => String::new(),
    }
}

/// "(0, +inf)", an infinite end spelt `neg_inf` or `pos_inf`.
fn interval_text(iv: &IntervalDoc, neg_inf: &str, pos_inf: &str) -> String {
    let lo = iv.lo.as_ref().map_or(format!("({neg_inf}"), |b| {
        format!("{}{}", if b.open { "(" } else { "[" }, b.exact)
    });
    let hi = iv.hi.as_ref().map_or(format!("{pos_inf})"), |b| {
        format!("{}{}", b.exact, if b.open { ")" } else { "]" })
    });
    format!("{lo}, {hi}")
}

/// The box's interval text, with ∞ for a reader.
fn box_interval_text(iv: &IntervalDoc) -> String {
    interval_text(iv, "-∞", "∞")
}

fn failed_text(r: &[usize]) -> String {
    if r.is_empty() {
        "[no failure]".into()
    } else {
        format!(
            "[failed {}]",
            r.iter().map(usize::to_string).collect::<Vec<_>>().join(",")
        )
    }
}

fn family_text(f: &FamilyResult, expected: &str) -> String {
    let d = &f.degrees;
    let (l, r) = (
        if d.lo_open { "(" } else { "[" },
        if d.hi_open { ")" } else { "]" },
    );
    let (lo, hi) = (&d.lo, &d.hi);
    let box_text: Vec<String> = f
        .vars
        .iter()
        .map(|v| format!("{} ∈ {}", v.name, box_interval_text(&v.interval)))
        .collect();
    let head = match &f.failed {
        Some(r) => format!("{} {}", f.name, failed_text(r)),
        None => f.name.clone(),
    };
    let range = if d.point {
        format!("{} = {lo}°", f.angle)
    } else {
        format!("{} ∈ {l}{lo}°, {hi}°{r}", f.angle)
    };
    let one_line = format!("{head}: {range}; {}", box_text.join(", "));
    // Too wide for one line: the box on the next lines, a variable never split.
    let mut s = if one_line.chars().count() <= 100 {
        one_line + "\n"
    } else {
        format!("{head}: {range}\n") + &items(&box_text, "  ")
    };
    match &f.pattern {
        Some(pat) if pat == expected => s += &format!("  pattern {pat} PROVED\n"),
        Some(pat) => s += &format!("  pattern {pat} proved, but {expected} was expected\n"),
        None => {
            for (k, m) in f.minors.iter().enumerate() {
                if !matches!(m.outcome, OutcomeDoc::Proved { .. }) {
                    s += &failure_text(k + 1, &m.minor, &m.outcome);
                    if !f.radicals.is_empty() {
                        s += &exact_text(m.exact.as_ref());
                    }
                }
            }
            if !f.radicals.is_empty() {
                // The box holds rational stand-ins for the roots, not the roots themselves.
                s += "  note: r2, r3 range over rational enclosures of √2, √3: a witness with r2 or r3 is a point of the box, not necessarily a counterexample at the true roots\n";
            }
        }
    }
    s
}

/// The climb family's trim thrust and the rates it excludes.
fn climb_text(c: &ClimbNote) -> String {
    let (alpha, beta) = (&c.thrust_slope, &c.thrust_offset);
    let limit = c
        .thrust_limit
        .as_ref()
        .map_or(String::new(), |u| format!(", n·f_max = {u} N"));
    let mut text = format!("vertical_climb: trim thrust F_z = {alpha}·zdot + {beta} N{limit}\n");
    for e in &c.excluded {
        text += &format!(
            "  zdot ∈ {} excluded: {} (no physical trim)\n",
            interval_text(&e.interval, "-inf", "+inf"),
            e.why
        );
    }
    if !c.feasible {
        let [lo, hi] = &c.requested;
        text += &format!("  no feasible climb rate in [{lo}, {hi}] m/s: NOT proved\n");
    }
    text
}

/// The text of `prove`: one block per family, the certificate, the time.
pub fn prove_text(r: &ProveReport) -> String {
    let mut notes = r.climb.as_ref().map(climb_text).unwrap_or_default();
    let mut text = r
        .hover_failure
        .as_ref()
        .map(|why| format!("{why}\n"))
        .unwrap_or_default();
    text += &format!("prove {}: expected pattern {}\n", r.model, r.expected);
    for f in &r.families {
        if f.name == "vertical_climb" {
            text += &std::mem::take(&mut notes);
        }
        text += &family_text(f, &r.expected);
    }
    text += &notes;
    match &r.certificate {
        None => {}
        Some(Written::Certificate { path, bytes }) => {
            text += &format!("certificate: {path} ({bytes} bytes)\n")
        }
        Some(Written::NotProved) => text += "no certificate written: not every family was proved\n",
        Some(Written::CannotHover) => text += "no certificate written: the aircraft cannot hover\n",
    }
    text += &format!(
        "time: {:.1} ms, {} families, {} minors\n",
        r.elapsed_ms,
        r.families.len(),
        r.families.iter().map(|f| f.minors.len()).sum::<usize>()
    );
    fit(&text)
}

/// `items` joined by ", ", broken between items into lines of at most 100
/// columns after `indent`.
fn items(items: &[String], indent: &str) -> String {
    let mut s = String::new();
    let mut line = String::new();
    for (i, it) in items.iter().enumerate() {
        let piece = if i + 1 < items.len() {
            format!("{it},")
        } else {
            it.clone()
        };
        let width = indent.chars().count() + line.chars().count() + 1 + piece.chars().count();
        if !line.is_empty() && width > 100 {
            s += &format!("{indent}{line}\n");
            line.clear();
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line += &piece;
    }
    if !line.is_empty() {
        s += &format!("{indent}{line}\n");
    }
    s
}

/// The text of `check-cert`: (stdout, stderr); an INVALID verdict is a
/// diagnostic, on stderr.
pub fn check_cert_text(r: &CheckCertReport) -> (String, String) {
    let shown = &r.certificate;
    match &r.verdict {
        CertVerdict::Invalid { reason } => (String::new(), format!("{shown}: INVALID: {reason}\n")),
        CertVerdict::InvalidForModel { model, reason } => (
            String::new(),
            format!("{shown}: INVALID for model {model}: {reason}\n"),
        ),
        CertVerdict::Valid {
            families,
            verified,
            not_verified,
            bound,
            not_claimed,
        } => {
            let mut text = format!("{shown}: valid ({} families)\n", families.len());
            text += &items(families, "    ");
            text += &format!("  verified: {verified}\n");
            if let Some(given) = not_verified {
                text += &format!(
                    "  not verified: {given} with `check-cert CERT.json --model MODEL.json`\n"
                );
            }
            for l in bound.iter().flatten() {
                text += &format!("  {l}\n");
            }
            text += &format!("  not claimed: {not_claimed}\n");
            (fit(&text), String::new())
        }
    }
}

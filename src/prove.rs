//! The text of `rotorproof prove` and `rotorproof check-cert` (the engine
//! proves, writes and re-checks; this renders its reports, 100 columns wide).

use crate::report::fit;
use rotorproof_engine::{
    CertVerdict, CheckCertReport, ClimbNote, FamilyResult, ProveReport, Written, point_text,
};
use rotorproof_families::interval_text as range_text;
use rotorproof_field::Q;
use rotorproof_proof::{
    Counterexample, MinorOutcome, RootInterval, SignOutcome, degrees_of_half_tan,
};

fn deg(x: &Q) -> String {
    format!("{:.4}°", degrees_of_half_tan(x))
}

/// A sign-change location in `var`; half-angle tangents also in degrees.
fn root_text(var: &str, r: &RootInterval) -> String {
    let angle = var.is_empty() || var.starts_with("t_");
    match r {
        RootInterval::Exact(x) if angle => format!("t = {x} ({})", deg(x)),
        RootInterval::Open { lo, hi } if angle => {
            format!("t ∈ ({lo}, {hi}) ({} … {})", deg(lo), deg(hi))
        }
        RootInterval::Exact(x) => format!("{var} = {x}"),
        RootInterval::Open { lo, hi } => format!(
            "{var} ∈ ({lo}, {hi}) ({:.6} … {:.6})",
            rotorproof_field::OrderedField::to_f64(lo),
            rotorproof_field::OrderedField::to_f64(hi)
        ),
    }
}

/// The lines describing a minor that was not proved.
fn failure_text(k: usize, minor: &str, o: &MinorOutcome) -> String {
    let mut s = format!("  Δ{k} = {minor}: NOT proved\n");
    match o {
        MinorOutcome::Undecided { subdivisions } => {
            s += &format!("    undecided after {subdivisions} subdivisions\n")
        }
        MinorOutcome::Counterexample(c) => s += &counterexample_text(c, "    "),
        MinorOutcome::Proved { .. } => {}
    }
    s
}

fn counterexample_text(c: &Counterexample, indent: &str) -> String {
    let at = |p: &[(String, Q)]| {
        p.iter()
            .map(|(v, x)| point_text(v, x))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut s = format!(
        "{indent}sign {} at {}\n",
        c.reference_sign.symbol(),
        at(&c.reference)
    );
    match &c.witness {
        Some((p, sign)) => s += &format!("{indent}witness: sign {} at {}\n", sign.symbol(), at(p)),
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
    for r in c.zeros.iter().filter(|r| !c.sign_changes.contains(r)) {
        s += &format!(
            "{indent}zero or pole (no sign change) at {}\n",
            root_text(&c.var, r)
        );
    }
    s
}

/// A failure minor not proved on the radical box, decided at √2, √3 exactly.
fn exact_text(r: &FamilyResult, k: usize) -> String {
    match r.exact.get(k).and_then(Option::as_ref) {
        Some(SignOutcome::Counterexample(c)) => {
            "    at r2 = √2, r3 = √3 exactly (a counterexample of the true minor):\n".to_string()
                + &counterexample_text(c, "      ")
        }
        Some(SignOutcome::Proved { sign, .. }) => {
            format!(
                "    at r2 = √2, r3 = √3 exactly the sign is {} throughout (not certified: the enclosure is too wide)\n",
                sign.symbol()
            )
        }
        _ => String::new(),
    }
}

/// The families' interval text ("(0, +inf)"), with ∞ for a reader.
fn interval_text(iv: &rotorproof_proof::Interval) -> String {
    range_text(iv).replace("-inf", "-∞").replace("+inf", "∞")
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

fn family_text(res: &FamilyResult, expected: &str) -> String {
    let (f, p) = (&res.family, &res.proof);
    let (lo, lo_open, hi, hi_open) = &f.degrees;
    let (l, r) = (
        if *lo_open { "(" } else { "[" },
        if *hi_open { ")" } else { "]" },
    );
    let box_text: Vec<String> = f
        .vars
        .iter()
        .map(|v| format!("{} ∈ {}", v.name, interval_text(&v.interval)))
        .collect();
    let head = match &f.failed {
        Some(r) => format!("{} {}", f.name, failed_text(r)),
        None => f.name.clone(),
    };
    let range = if lo == hi && !lo_open && !hi_open {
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
    match p.pattern() {
        Some(pat) if pat == expected => s += &format!("  pattern {pat} PROVED\n"),
        Some(pat) => s += &format!("  pattern {pat} proved, but {expected} was expected\n"),
        None => {
            for (k, (m, o)) in p.minors.iter().zip(&p.outcomes).enumerate() {
                if !matches!(o, MinorOutcome::Proved { .. }) {
                    s += &failure_text(k + 1, &m.to_string(), o);
                    if !f.radicals.is_empty() {
                        s += &exact_text(res, k);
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
    let r = &c.range;
    let (alpha, beta) = &r.thrust;
    let limit = r
        .thrust_limit
        .as_ref()
        .map_or(String::new(), |u| format!(", n·f_max = {u} N"));
    let mut text = format!("vertical_climb: trim thrust F_z = {alpha}·zdot + {beta} N{limit}\n");
    for (iv, why) in &r.excluded {
        text += &format!(
            "  zdot ∈ {} excluded: {why} (no physical trim)\n",
            range_text(iv)
        );
    }
    if !c.feasible {
        let (lo, hi) = &c.requested;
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
        if f.family.name == "vertical_climb" {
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
        r.minors()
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
        CertVerdict::Valid { families, bound } => {
            let mut text = format!("{shown}: valid ({} families)\n", families.len());
            text += &items(families, "    ");
            text += &format!("  verified: {}\n", rotorproof_certcheck::VERIFIED);
            match bound {
                None => {
                    text += &format!(
                        "  not verified: {} with `check-cert CERT.json --model MODEL.json`\n",
                        rotorproof_certcheck::NOT_VERIFIED
                    )
                }
                Some(lines) => {
                    for l in lines {
                        text += &format!("  {l}\n");
                    }
                }
            }
            text += &format!("  not claimed: {}\n", rotorproof_certcheck::NOT_CLAIMED);
            (fit(&text), String::new())
        }
    }
}

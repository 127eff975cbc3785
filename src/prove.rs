//! `rotorproof prove` and `rotorproof check-cert`: run the prover over the
//! condition families, print the outcome, write and re-check certificates.

use crate::cli::ProveArgs;
use crate::{Exit, print_out};
use rotorproof_airframe::{Airframe, DegreeRange};
use rotorproof_failures::default_max_failures;
use rotorproof_families::certificate::{FamilyEntry, to_json};
use rotorproof_families::climb::{climb_range, vertical_climb};
use rotorproof_families::compensated::compensated;
use rotorproof_families::failure::{exact_outcome, failure_families_with_psi};
use rotorproof_families::{
    Family, cruise_x, done_when_params, fixed_attitude_box, hover, open_quarter,
};
use rotorproof_families::{cruise_y, interval_text as range_text};
use rotorproof_field::Q;
use rotorproof_proof::{
    Counterexample, Interval, Limits, MinorOutcome, PatternProof, RootInterval, SignOutcome,
    degrees_of_half_tan, prove_pattern,
};
use std::io::IsTerminal;
use std::path::Path;
use std::time::Instant;

fn progress(msg: &str) {
    if std::io::stderr().is_terminal() && !crate::cli::globals().quiet {
        eprintln!("… {msg}");
    }
}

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

/// A coordinate of a point; half-angle tangents also in degrees.
fn point_text(v: &str, x: &Q) -> String {
    if v.starts_with("t_") {
        format!("{v} = {x} ({})", deg(x))
    } else {
        format!("{v} = {x}")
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
fn exact_text(f: &Family, k: usize) -> String {
    match exact_outcome(f, k, &Limits::default()) {
        Some(SignOutcome::Counterexample(c)) => {
            "    at r2 = √2, r3 = √3 exactly (a counterexample of the true minor):\n".to_string()
                + &counterexample_text(&c, "      ")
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

fn interval_text(iv: &rotorproof_proof::Interval) -> String {
    use rotorproof_proof::Bound::*;
    let lo = match &iv.lo {
        Open(x) => format!("({x}"),
        Closed(x) => format!("[{x}"),
        _ => "(-∞".into(),
    };
    let hi = match &iv.hi {
        Open(x) => format!("{x})"),
        Closed(x) => format!("{x}]"),
        _ => "∞)".into(),
    };
    format!("{lo}, {hi}")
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

fn family_text(f: &Family, p: &PatternProof, expected: &str) -> String {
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
    let mut s = format!("{head}: {range}; {}\n", box_text.join(", "));
    match p.pattern() {
        Some(pat) if pat == expected => s += &format!("  pattern {pat} PROVED\n"),
        Some(pat) => s += &format!("  pattern {pat} proved, but {expected} was expected\n"),
        None => {
            for (k, (m, o)) in p.minors.iter().zip(&p.outcomes).enumerate() {
                if !matches!(o, MinorOutcome::Proved { .. }) {
                    s += &failure_text(k + 1, &m.to_string(), o);
                    if !f.radicals.is_empty() {
                        s += &exact_text(f, k);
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

pub fn run(args: &ProveArgs) -> Exit {
    match prove_all(args) {
        Ok(exit) => exit,
        Err(e) => {
            eprintln!("error: {e}");
            Exit::BadInput
        }
    }
}

type Degrees = (Q, bool, Q, bool);

fn degrees(r: &DegreeRange) -> Degrees {
    (r.lo.clone(), r.lo_open, r.hi.clone(), r.hi_open)
}

fn closed(lo: i64, hi: i64) -> Degrees {
    (Q::from(lo), false, Q::from(hi), false)
}

/// The climb family over the feasible part of `[lo, hi]`, with a line per
/// excluded part (`None` when no rate is feasible: nothing to prove).
fn climb_family(a: &Airframe, (lo, hi): &(Q, Q)) -> Result<(Option<Family>, String), String> {
    let r = climb_range(a, &Interval::closed(lo.clone(), hi.clone())).map_err(|e| e.to_string())?;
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
    let Some(feasible) = r.feasible else {
        text += &format!("  no feasible climb rate in [{lo}, {hi}] m/s: NOT proved\n");
        return Ok((None, text));
    };
    Ok((
        Some(vertical_climb(a, feasible).map_err(|e| e.to_string())?),
        text,
    ))
}

/// The families to prove, and notes to print first (the climb's excluded
/// rates; `false` when a requested family has nothing to prove). Ranges: a
/// CLI flag, else the model's `proof` object, else the built-in range.
fn families(args: &ProveArgs, a: &Airframe) -> Result<Vec<Family>, String> {
    Ok(families_and_notes(args, a)?.0)
}

fn families_and_notes(
    args: &ProveArgs,
    a: &Airframe,
) -> Result<(Vec<Family>, String, bool), String> {
    let pe = a.envelope.proof.clone().unwrap_or_default();
    let cli_theta = args
        .theta_deg
        .clone()
        .map(|(lo, hi)| (lo, false, hi, false));
    let psi = pe.hover_psi_deg.as_ref().map_or_else(open_quarter, degrees);
    let theta = cli_theta
        .clone()
        .or_else(|| pe.cruise_theta_deg.as_ref().map(degrees))
        .unwrap_or_else(open_quarter);
    let mut fams = vec![hover(a, psi.clone()), cruise_x(a, theta.clone())];
    if args.attitude_box || pe.wants_attitude() {
        let att = pe
            .attitude_deg
            .as_ref()
            .map_or_else(|| closed(-60, 60), degrees);
        let params: Vec<(&str, Q, Q)> = if pe.param_box.is_empty() {
            done_when_params()
        } else {
            pe.param_box
                .iter()
                .map(|(n, lo, hi)| (n.as_str(), lo.clone(), hi.clone()))
                .collect()
        };
        fams.push(fixed_attitude_box(a, att, &params));
    }
    if args.cruise_y {
        fams.push(cruise_y(
            a,
            args.phi_deg.clone().unwrap_or_else(open_quarter),
        ));
    }
    if args.compensated {
        fams.push(compensated(a, "hover", psi));
        fams.push(compensated(a, "cruise_x", theta));
    }
    let mut fams: Vec<Family> = fams
        .into_iter()
        .collect::<Result<_, _>>()
        .map_err(|e| e.to_string())?;
    let (mut notes, mut complete) = (String::new(), true);
    if let Some(range) = &args.climb {
        let (f, text) = climb_family(a, range)?;
        notes += &text;
        complete &= f.is_some();
        fams.extend(f);
    }
    if args.failures {
        progress("deriving K_p·C_a(I−σ)·C_d for every compensable pattern");
        let k = args.max_failures.unwrap_or_else(|| default_max_failures(a));
        let theta = cli_theta
            .or_else(|| pe.failure_theta_deg.as_ref().map(degrees))
            .unwrap_or_else(|| closed(-30, 30));
        fams.extend(
            failure_families_with_psi(a, k, args.failures_psi.clone(), theta)
                .map_err(|e| e.to_string())?,
        );
    }
    Ok((fams, notes, complete))
}

fn prove_all(args: &ProveArgs) -> Result<Exit, String> {
    let start = Instant::now();
    let (a, _) = crate::verify::load(&args.source)?;
    let expected = a
        .envelope
        .expect
        .kp_minor_signs
        .clone()
        .unwrap_or_else(|| "+---".into());
    progress("deriving the symbolic K_p of each family");
    let (fams, mut notes, complete) = families_and_notes(args, &a)?;
    let mut proofs = Vec::new();
    let mut text = format!("prove {}: expected pattern {expected}\n", a.name);
    let mut ok = complete;
    for f in &fams {
        progress(&format!("proving {}", f.name));
        if f.name == "vertical_climb" {
            text += &std::mem::take(&mut notes);
        }
        let p = prove_pattern(&f.minors, &f.vars, &Limits::default()).map_err(|e| e.to_string())?;
        text += &family_text(f, &p, &expected);
        ok &= p.pattern().as_deref() == Some(expected.as_str());
        proofs.push(p);
    }
    text += &notes;
    let entries: Vec<FamilyEntry> = fams
        .iter()
        .zip(&proofs)
        .map(|(f, p)| FamilyEntry::of(f, p))
        .collect();
    if let Some(out) = &args.out {
        match to_json(&a.name, &entries).filter(|_| ok) {
            Some(mut cert) => {
                if fams.iter().any(|f| f.failed.is_some()) {
                    cert["failure_geometry"] =
                        rotorproof_families::certificate::failure_geometry(&a);
                }
                let body = serde_json::to_string_pretty(&cert).map_err(|e| e.to_string())? + "\n";
                std::fs::write(out, &body)
                    .map_err(|e| format!("{}: cannot write: {e}", out.display()))?;
                text += &format!("certificate: {} ({} bytes)\n", out.display(), body.len());
            }
            None => text += "no certificate written: not every family was proved\n",
        }
    }
    text += &format!(
        "time: {:.1} ms, {} families, {} minors\n",
        start.elapsed().as_secs_f64() * 1e3,
        fams.len(),
        fams.iter().map(|f| f.minors.len()).sum::<usize>()
    );
    print_out(&text);
    Ok(if ok { Exit::Ok } else { Exit::Failed })
}

/// For `verify`: when the model states the K_p sign pattern, prove it over
/// the families `prove` uses without options (hover, cruise x, and the
/// fixed-attitude box when the model's `proof` object asks for it); one line
/// per family that does not prove it, with the witness when there is one.
pub fn proof_expectations(a: &Airframe) -> Result<Vec<String>, String> {
    let Some(expected) = a.envelope.expect.kp_minor_signs.clone() else {
        return Ok(vec![]);
    };
    let args = ProveArgs {
        source: crate::cli::Source::File(std::path::PathBuf::new()),
        out: None,
        theta_deg: None,
        attitude_box: false,
        failures: false,
        max_failures: None,
        failures_psi: None,
        cruise_y: false,
        phi_deg: None,
        climb: None,
        compensated: false,
    };
    let mut broken = Vec::new();
    for f in families(&args, a)? {
        let p = prove_pattern(&f.minors, &f.vars, &Limits::default()).map_err(|e| e.to_string())?;
        let found = match (p.pattern(), p.failing()) {
            (Some(pat), _) if pat == expected => continue,
            (Some(pat), _) => format!("pattern {pat}"),
            (None, Some((k, o))) => format!("Δ{k} not proved{}", witness_text(o)),
            (None, None) => "no pattern".into(),
        };
        let (lo, lo_open, hi, hi_open) = &f.degrees;
        let (l, r) = (
            if *lo_open { "(" } else { "[" },
            if *hi_open { ")" } else { "]" },
        );
        broken.push(format!("expected K_p minor signs {expected} proved over {} ({} ∈ {l}{lo}°, {hi}°{r}), found {found} (rotorproof prove)", f.name, f.angle));
    }
    Ok(broken)
}

/// ": witness sign - at t = …" for a counterexample, "" otherwise.
fn witness_text(o: &MinorOutcome) -> String {
    match o {
        MinorOutcome::Counterexample(c) => match &c.witness {
            Some((p, sign)) => {
                let at: Vec<String> = p.iter().map(|(v, x)| point_text(v, x)).collect();
                format!(": witness sign {} at {}", sign.symbol(), at.join(", "))
            }
            None => ": it vanishes or is undefined inside the range".into(),
        },
        MinorOutcome::Undecided { subdivisions } => {
            format!(": undecided after {subdivisions} subdivisions")
        }
        MinorOutcome::Proved { .. } => String::new(),
    }
}

/// One line of stderr and exit 2 for an unreadable certificate or model.
fn read_json(path: &Path) -> Result<serde_json::Value, String> {
    let shown = path.display();
    let text = std::fs::read_to_string(path).map_err(|e| format!("{shown}: cannot read: {e}"))?;
    rotorproof_json::parse(&text, &rotorproof_json::Limits::CERTIFICATE)
        .map_err(|e| format!("{shown}: {e}"))
}

/// `check-cert CERT.json [--model MODEL.json]`: re-verify, say what was and
/// was not verified, and with a model rebuild the minors and compare.
pub fn check_cert(path: &Path, model: Option<&Path>) -> Exit {
    let shown = path.display();
    let value = match read_json(path) {
        Ok(v) => v,
        Err(e) => {
            eprintln!("error: {e}");
            return Exit::BadInput;
        }
    };
    let airframe = match model
        .map(|m| crate::verify::load(&crate::cli::Source::File(m.to_path_buf())))
        .transpose()
    {
        Ok(a) => a.map(|(a, _)| a),
        Err(e) => {
            eprintln!("error: {e}");
            return Exit::BadInput;
        }
    };
    let s = match rotorproof_certcheck::check(&value) {
        Ok(s) => s,
        Err(reason) => {
            print_out(&format!("{shown}: INVALID: {reason}\n"));
            return Exit::Failed;
        }
    };
    let fams: Vec<String> = s
        .families
        .iter()
        .map(|f| format!("{} {}", f.label(), f.pattern))
        .collect();
    let mut text = format!(
        "{shown}: valid ({})\n  verified: {}\n",
        fams.join(", "),
        rotorproof_certcheck::VERIFIED
    );
    match &airframe {
        None => text += &format!("  not verified: {}\n", rotorproof_certcheck::NOT_VERIFIED),
        Some(a) => match crate::rebind::bind(a, &s) {
            Ok(lines) => text += &(lines.join("\n") + "\n"),
            Err(reason) => {
                print_out(&format!(
                    "{shown}: INVALID for model {}: {reason}\n",
                    a.name
                ));
                return Exit::Failed;
            }
        },
    }
    text += &format!("  not claimed: {}\n", rotorproof_certcheck::NOT_CLAIMED);
    print_out(&text);
    Exit::Ok
}

//! `rotorproof prove` and `rotorproof check-cert`: run the prover over the
//! condition families, print the outcome, write and re-check certificates.

use crate::cli::ProveArgs;
use crate::{print_out, Exit};
use rotorproof_field::Q;
use rotorproof_proof::certificate::{to_json, FamilyEntry};
use rotorproof_proof::families::{cruise_x, done_when_params, fixed_attitude_box, hover, open_quarter, Family};
use rotorproof_proof::{degrees_of_half_tan, prove_pattern, Limits, MinorOutcome, PatternProof, RootInterval};
use std::io::IsTerminal;
use std::path::Path;
use std::time::Instant;

fn progress(msg: &str) {
    if std::io::stderr().is_terminal() {
        eprintln!("… {msg}");
    }
}

fn deg(x: &Q) -> String {
    format!("{:.4}°", degrees_of_half_tan(x))
}

fn root_text(r: &RootInterval) -> String {
    match r {
        RootInterval::Exact(x) => format!("t = {x} ({})", deg(x)),
        RootInterval::Open { lo, hi } => format!("t ∈ ({lo}, {hi}) ({} … {})", deg(lo), deg(hi)),
    }
}

/// The lines describing a minor that was not proved.
fn failure_text(k: usize, minor: &str, o: &MinorOutcome) -> String {
    let mut s = format!("  Δ{k} = {minor}: NOT proved\n");
    match o {
        MinorOutcome::Undecided { subdivisions } => s += &format!("    undecided after {subdivisions} subdivisions\n"),
        MinorOutcome::Counterexample(c) => {
            let at = |p: &[(String, Q)]| p.iter().map(|(v, x)| format!("{v} = {x} ({})", deg(x))).collect::<Vec<_>>().join(", ");
            s += &format!("    sign {} at {}\n", c.reference_sign.symbol(), at(&c.reference));
            match &c.witness {
                Some((p, sign)) => s += &format!("    witness: sign {} at {}\n", sign.symbol(), at(p)),
                None => s += "    no rational point with another sign: it vanishes or is undefined at the points below\n",
            }
            for r in &c.sign_changes {
                s += &format!("    sign change at {}\n", root_text(r));
            }
            for r in c.zeros.iter().filter(|r| !c.sign_changes.contains(r)) {
                s += &format!("    zero or pole (no sign change) at {}\n", root_text(r));
            }
        }
        MinorOutcome::Proved { .. } => {}
    }
    s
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

fn family_text(f: &Family, p: &PatternProof, expected: &str) -> String {
    let (lo, lo_open, hi, hi_open) = &f.degrees;
    let (l, r) = (if *lo_open { "(" } else { "[" }, if *hi_open { ")" } else { "]" });
    let box_text: Vec<String> = f.vars.iter().map(|v| format!("{} ∈ {}", v.name, interval_text(&v.interval))).collect();
    let mut s = format!("{}: {} ∈ {l}{lo}°, {hi}°{r}; {}\n", f.name, f.angle, box_text.join(", "));
    match p.pattern() {
        Some(pat) if pat == expected => s += &format!("  pattern {pat} PROVED\n"),
        Some(pat) => s += &format!("  pattern {pat} proved, but {expected} was expected\n"),
        None => {
            for (k, (m, o)) in p.minors.iter().zip(&p.outcomes).enumerate() {
                if !matches!(o, MinorOutcome::Proved { .. }) {
                    s += &failure_text(k + 1, &m.to_string(), o);
                }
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

fn prove_all(args: &ProveArgs) -> Result<Exit, String> {
    let start = Instant::now();
    let (a, _) = crate::verify::load(&args.source)?;
    let expected = a.envelope.expect.kp_minor_signs.clone().unwrap_or_else(|| "+---".into());
    let theta = args.theta_deg.clone().map_or_else(open_quarter, |(lo, hi)| (lo, false, hi, false));
    progress("deriving the symbolic K_p of each family");
    let mut fams = vec![hover(&a, open_quarter()), cruise_x(&a, theta)];
    if args.attitude_box {
        fams.push(fixed_attitude_box(&a, (Q::from(-60), false, Q::from(60), false), &done_when_params()));
    }
    let fams: Vec<Family> = fams.into_iter().collect::<Result<_, _>>().map_err(|e| e.to_string())?;
    let mut proofs = Vec::new();
    let mut text = format!("prove {}: expected pattern {expected}\n", a.name);
    let mut ok = true;
    for f in &fams {
        progress(&format!("proving {}", f.name));
        let p = prove_pattern(&f.minors, &f.vars, &Limits::default()).map_err(|e| e.to_string())?;
        text += &family_text(f, &p, &expected);
        ok &= p.pattern().as_deref() == Some(expected.as_str());
        proofs.push(p);
    }
    let entries: Vec<FamilyEntry> = fams
        .iter()
        .zip(&proofs)
        .map(|(f, p)| FamilyEntry { name: &f.name, condition: &f.condition, angle: &f.angle, degrees: &f.degrees, proof: p })
        .collect();
    if let Some(out) = &args.out {
        match to_json(&a.name, &entries).filter(|_| ok) {
            Some(cert) => {
                let body = serde_json::to_string_pretty(&cert).map_err(|e| e.to_string())? + "\n";
                std::fs::write(out, &body).map_err(|e| format!("{}: cannot write: {e}", out.display()))?;
                text += &format!("certificate: {} ({} bytes)\n", out.display(), body.len());
            }
            None => text += "no certificate written: not every family was proved\n",
        }
    }
    text += &format!("time: {:.1} ms, {} families, {} minors\n", start.elapsed().as_secs_f64() * 1e3, fams.len(),
        fams.iter().map(|f| f.minors.len()).sum::<usize>());
    print_out(&text);
    Ok(if ok { Exit::Ok } else { Exit::Failed })
}

pub fn check_cert(path: &Path) -> Exit {
    let shown = path.display();
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("error: {shown}: cannot read: {e}");
            return Exit::BadInput;
        }
    };
    let value: serde_json::Value = match serde_json::from_str(&text) {
        Ok(v) => v,
        Err(e) => {
            eprintln!("error: {shown}: not JSON: {e}");
            return Exit::BadInput;
        }
    };
    match rotorproof_certcheck::check(&value) {
        Ok(s) => {
            let fams: Vec<String> = s.families.iter().map(|(n, p)| format!("{n} {p}")).collect();
            print_out(&format!("{shown}: valid ({})\n", fams.join(", ")));
            Exit::Ok
        }
        Err(reason) => {
            print_out(&format!("{shown}: INVALID: {reason}\n"));
            Exit::Failed
        }
    }
}

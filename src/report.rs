//! Renders a [`Verification`] as tables for a terminal or as one JSON object.

use crate::verify::Verification;
use rotorproof_field::{OrderedField, Q23};
use rotorproof_failures::{allocation, sign_pattern, Pattern, PatternVerdict};
use rotorproof_matrix::Matrix;
use serde_json::{json, Value};
use std::fmt::Write;

/// `{1,4} {2,5}`.
pub fn sets(sets: &[Vec<usize>]) -> String {
    let s: Vec<String> = sets.iter().map(|r| Pattern::from_failed(r).to_string()).collect();
    if s.is_empty() { "none".into() } else { s.join(" ") }
}

fn exact(x: &Q23) -> Value {
    json!({ "exact": x.to_string(), "value": x.to_f64() })
}

fn matrix_json(m: &Matrix<Q23>) -> Value {
    Value::Array((0..m.rows()).map(|i| Value::Array((0..m.cols()).map(|j| json!(m[(i, j)].to_string())).collect())).collect())
}

fn pattern_json(v: &PatternVerdict, ca: &Matrix<Q23>, allocations: bool) -> Value {
    let mut o = json!({
        "failed": v.pattern.failed(),
        "compensable": v.compensable,
        "compensable_unlimited": v.compensable_unlimited,
        "acai": v.acai,
        "rank": v.rank,
        "min_thrust_to_weight": v.min_thrust_to_weight.as_ref().map(exact),
    });
    if allocations && v.compensable {
        o["allocation"] = allocation(ca, v.pattern).map_or(Value::Null, |m| matrix_json(&m));
    }
    o
}

pub fn to_json(v: &Verification, allocations: bool) -> Value {
    let a = &v.airframe;
    let ca = a.effectiveness();
    let counts: serde_json::Map<String, Value> = v.analysis.counts().into_iter().map(|(k, c)| (k.to_string(), json!(c))).collect();
    let minimal: Vec<Vec<usize>> = v.lattice.minimal_uncompensable.iter().map(|p| p.failed()).collect();
    json!({
        "airframe": {
            "name": a.name,
            "source": v.source,
            "rotors": a.rotor_count(),
            "arrangement": a.arrangement(),
            "resolved_from": a.resolved_from.as_ref().map(|r| r.written.clone()),
            "resolution_note": a.resolved_from.as_ref().map(|r| r.note.clone()),
            "f_max": a.f_max.as_ref().map(|f| f.to_decimal_string()),
            "mass": a.mass.to_decimal_string(),
            "g": a.g.to_decimal_string(),
        },
        "effectiveness": { "rows": rotorproof_airframe::WRENCH_ROWS_4, "matrix": matrix_json(&ca) },
        "failures": {
            "max_failures": v.analysis.max_failures,
            "counts": counts,
            "patterns": v.analysis.verdicts.iter().map(|p| pattern_json(p, &ca, allocations)).collect::<Vec<_>>(),
            "minimal_uncompensable": minimal,
            "closed_under_subsets": v.lattice.closed_under_subsets,
            "tolerates_any": v.lattice.tolerates_any,
            "longest_safe_sequence": v.lattice.longest_safe_sequence.failed(),
        },
        "distributor": v.distributor.as_ref().map(|d| json!({
            "source": if a.distributor.is_some() { "model" } else { "minimum-norm right inverse of C_a" },
            "matrix": matrix_json(&d.distributor),
            "right_inverse": d.right_inverse,
            "uniform_signs": d.uniform_signs,
            "rows": d.rows.iter().map(|r| json!({
                "failed": r.pattern.failed(),
                "det": exact(&r.det),
                "minor_signs": sign_pattern(&r.minor_signs),
            })).collect::<Vec<_>>(),
        })),
        "expectations": { "broken": v.broken_expectations },
        "notes": v.notes,
    })
}

fn ttw(v: &PatternVerdict) -> String {
    v.min_thrust_to_weight.as_ref().map_or("-".into(), |t| format!("{:.4}  ({t})", t.to_f64()))
}

pub fn to_tables(v: &Verification, allocations: bool) -> String {
    let a = &v.airframe;
    let mut s = String::new();
    for n in &v.notes {
        let _ = writeln!(s, "{n}");
    }
    let limit = a.f_max.as_ref().map_or("none (thrusts in [0, ∞))".into(), |f| format!("{} N per rotor", f.to_decimal_string()));
    let _ = writeln!(s, "airframe  {} ({}), {} rotors, spins {} from rotor 1", a.name, v.source, a.rotor_count(), a.arrangement());
    let _ = writeln!(s, "          m = {} kg, g = {} m/s², thrust limit {limit}\n", a.mass.to_decimal_string(), a.g.to_decimal_string());
    let _ = writeln!(s, "compensable patterns by number of failed rotors:");
    let total: std::collections::BTreeMap<usize, usize> = v.analysis.verdicts.iter().fold(Default::default(), |mut m, p| {
        *m.entry(p.pattern.len()).or_default() += 1;
        m
    });
    for (k, c) in v.analysis.counts() {
        let _ = writeln!(s, "  {k} failed: {c:>3} of {:>3}", total.get(&k).copied().unwrap_or(0));
    }
    let _ = writeln!(s, "\n{:<14} {:>4} {:>10}  min thrust-to-weight n·f_max/(m·g)", "pattern", "rank", "ACAI");
    for p in v.analysis.compensable() {
        let _ = writeln!(s, "{:<14} {:>4} {:>10.4}  {}", p.pattern.to_string(), p.rank, p.acai, ttw(p));
    }
    let minimal: Vec<Vec<usize>> = v.lattice.minimal_uncompensable.iter().map(|p| p.failed()).collect();
    let _ = writeln!(s, "\nminimal non-compensable sets: {}", sets(&minimal));
    let _ = writeln!(
        s,
        "compensability closed under subsets: {}; any {} failure(s) tolerated; longest safe failure sequence: {}",
        if v.lattice.closed_under_subsets { "yes" } else { "no" },
        v.lattice.tolerates_any,
        v.lattice.longest_safe_sequence
    );
    if let Some(d) = &v.distributor {
        distributor_table(&mut s, d, a.distributor.is_some());
    }
    if allocations {
        allocation_tables(&mut s, v);
    }
    for b in &v.broken_expectations {
        let _ = writeln!(s, "EXPECTATION FAILED: {b}");
    }
    s
}

fn distributor_table(s: &mut String, d: &rotorproof_failures::DistributorCheck, from_model: bool) {
    let src = if from_model { "the model's C_d" } else { "C_d = minimum-norm right inverse of C_a" };
    let _ = writeln!(s, "\ndistributor: {src}; C_a·C_d = I: {}", if d.right_inverse { "yes" } else { "NO" });
    let _ = writeln!(s, "(det = det(C_a(I-σ)C_d); signs = leading principal minors of K_p·C_a(I-σ)·C_d at hover, ψ = 0)");
    let _ = writeln!(s, "{:<14} {:>10}  {:<6} exact det", "pattern", "det", "signs");
    for r in &d.rows {
        let _ = writeln!(s, "{:<14} {:>10.5}  {:<6} {}", r.pattern.to_string(), r.det.to_f64(), sign_pattern(&r.minor_signs), r.det);
    }
    let _ = writeln!(s, "leading principal minor signs equal for every compensable pattern: {}", if d.uniform_signs { "yes" } else { "no" });
}

fn allocation_tables(s: &mut String, v: &Verification) {
    let ca = v.airframe.effectiveness();
    for p in v.analysis.compensable() {
        if let Some(l) = allocation(&ca, p.pattern) {
            let _ = writeln!(s, "\nΛ for {} (columns F_z, T_x, T_y, T_z):\n{l}", p.pattern);
        }
    }
}

/// The seed audit, one block per claim.
pub fn audit_text(findings: &[rotorproof_audit::Finding]) -> String {
    let mut s = String::new();
    let differ = findings.iter().filter(|f| !f.agrees).count();
    let _ = writeln!(s, "seed audit: {} claims checked, {differ} differ from the derivation\n", findings.len());
    for f in findings {
        let _ = writeln!(s, "{} {} — {}", if f.agrees { "agrees " } else { "DIFFERS" }, f.equation, f.what);
        for d in &f.details {
            let _ = writeln!(s, "        {d}");
        }
    }
    s
}

//! Renders a [`VerifyDocument`] (`verify --json`'s document) as tables for a
//! terminal, from the document alone, and the seed audit as text.

use crate::text::{WIDTH, acai_text, shown, wrap_into, wrap_items};
use rotorproof_engine::{
    AirframeDoc, CompensationDoc, ConditionDoc, DistributorDoc, ExactList, FailuresDoc, PatternDoc,
    VerifyDocument, quote,
};
use std::fmt::Write;

pub use rotorproof_engine::sets;

use crate::survival::SHORT_EXACT;

/// The threshold as a decimal, and exactly when short (`--exact`: always).
/// Long parts make a long value, so only short parts are divided out here.
fn ttw(p: &PatternDoc, exact: bool) -> String {
    p.min_thrust_to_weight.as_ref().map_or("-".into(), |t| {
        let value = if exact { Some(t.get()) } else { t.if_short() };
        match value.map(|x| &x.exact) {
            Some(text) if exact || text.chars().count() <= SHORT_EXACT => {
                format!("{:.4}  ({text})", t.approx())
            }
            _ => format!("{:.4}", t.approx()),
        }
    })
}

/// Every rational of a list as [`shown`], from its decimal text.
fn shown_list(x: &ExactList, exact: bool) -> Vec<String> {
    x.decimal
        .iter()
        .zip(&x.value)
        .map(|(d, v)| shown(d, *v, exact))
        .collect()
}

/// Where the rotors are: their arm angles from x_B, counter-clockwise, rotor 1 first.
fn arms_text(a: &AirframeDoc) -> String {
    let degrees: Vec<String> = a
        .arm_degrees
        .iter()
        .map(|&d| {
            if (d - d.round()).abs() < 1e-9 {
                format!("{}°", d.round() as i64 % 360)
            } else {
                format!("{d:.2}°")
            }
        })
        .collect();
    format!("arms at {} from x_B, rotor 1 first", degrees.join(", "))
}

/// The thrust limit line: one range for identical motors, else each rotor's.
fn limit_text(a: &AirframeDoc) -> String {
    let Some(ranges) = &a.thrust_ranges else {
        return a.f_max.as_ref().map_or_else(
            || "none (thrusts in [0, ∞))".into(),
            |f| format!("{f} N per rotor"),
        );
    };
    let each: Vec<String> = ranges
        .iter()
        .map(|r| match (r.f_max.as_str(), r.f_min.as_str()) {
            ("", _) => "[0, ∞)".to_string(),
            (f, "0") => f.to_string(),
            (f, lo) => format!("[{lo}, {f}]"),
        })
        .collect();
    if each.iter().all(|r| *r == each[0]) {
        return format!("{} N per rotor", each[0]);
    }
    format!("per rotor {} N", each.join(", "))
}

/// What "thrust-to-weight" means: n·f_max/(m·g) for identical motors.
fn ttw_definition(a: &AirframeDoc) -> &'static str {
    if a.thrust_ranges.is_some() {
        "n·max f_max/(m·g)"
    } else {
        "n·f_max/(m·g)"
    }
}

/// The designer's summary: the thrust-to-weight that survives any k failures.
fn survival_section(s: &mut String, d: &VerifyDocument, exact: bool) {
    let heading = format!(
        "thrust-to-weight {} to survive any k failures (motor ranges scaled together):",
        ttw_definition(&d.airframe)
    );
    crate::survival::section(s, &heading, &d.survival, "", exact);
}

/// The stated expectations the mathematics contradicts, one `EXPECTATION FAILED: …` line
/// each, unwrapped (for stderr: diagnostics, one per line, as errors are).
pub fn expectation_lines(d: &VerifyDocument) -> String {
    d.expectations
        .broken
        .iter()
        .map(|b| format!("EXPECTATION FAILED: {b}\n"))
        .collect()
}

/// The report as tables within 100 columns; `exact`: long exact values (K_p, trims,
/// thresholds) exactly instead of as decimals.
pub fn to_tables(d: &VerifyDocument, exact: bool) -> String {
    let mut s = String::new();
    // Verdict lines ("cannot hover", "INFEASIBLE: condition …") stay one line each, as
    // diagnostics do, so that they can be matched whole; shipped models print none.
    if let Some(line) = &d.hover_failure {
        let _ = writeln!(s, "{line}");
    }
    for n in &d.notes {
        wrap_into(&mut s, n, "", "  ");
    }
    airframe_lines(&mut s, &d.airframe);
    failures_section(&mut s, d, exact);
    survival_section(&mut s, d, exact);
    crate::yaw_free::section(&mut s, &d.yaw_free, ttw_definition(&d.airframe), exact);
    if let Some(p) = &d.policy {
        crate::policy::section(&mut s, p, exact);
    }
    if let Some(c) = &d.distributor {
        distributor_table(&mut s, c, exact);
    }
    allocation_tables(&mut s, &d.failures);
    if let Some(l) = &d.lock_in_place {
        crate::lock_in_place::section(&mut s, l, exact);
    }
    if !d.conditions.is_empty() {
        conditions_section(&mut s, d, exact);
    }
    for c in d.conditions.iter().filter(|c| !c.feasible) {
        let why = c.infeasible_reason.clone().unwrap_or_default();
        let _ = writeln!(s, "INFEASIBLE: condition '{}': {why}", c.name);
    }
    if let Some(line) = &d.hover_failure {
        let _ = writeln!(s, "{}", line.replacen("cannot hover", "CANNOT HOVER", 1));
    }
    // The broken expectations are diagnostics: the binary prints them on stderr.
    s
}

/// The airframe, its rotors' arms, mass, gravity and thrust limit.
fn airframe_lines(s: &mut String, a: &AirframeDoc) {
    let written = a
        .resolved_from
        .as_ref()
        .map_or(String::new(), |w| format!(", written {}", quote(w)));
    wrap_into(
        s,
        &format!(
            "airframe  {} ({}{written}), {} rotors, spins {} from rotor 1",
            a.name, a.source, a.rotors, a.arrangement
        ),
        "",
        "          ",
    );
    wrap_into(s, &arms_text(a), "          ", "            ");
    let _ = writeln!(
        s,
        "          m = {} kg, g = {} m/s², thrust limit {}\n",
        a.mass,
        a.g,
        limit_text(a)
    );
}

/// The patterns: the tallies, the compensable ones and what the lattice tells.
fn failures_section(s: &mut String, d: &VerifyDocument, exact: bool) {
    let (f, a) = (&d.failures, &d.airframe);
    let _ = writeln!(s, "compensable patterns by number of failed rotors:");
    for t in &f.tallies {
        let _ = writeln!(
            s,
            "  {} failed: {:>3} of {:>3}",
            t.failed, t.compensable, t.analysed
        );
    }
    let by_subset = d.stats.by_subset;
    if by_subset > 0 {
        let _ = writeln!(
            s,
            "  ({by_subset} not compensable at any motor size because a subset of their failed rotors is not)"
        );
    }
    let _ = writeln!(
        s,
        "\n{:<14} {:>4} {:>10}  min thrust-to-weight {}",
        "pattern",
        "rank",
        "ACAI",
        ttw_definition(a)
    );
    for p in f.patterns.iter().filter(|p| p.compensable) {
        let _ = writeln!(
            s,
            "{:<14} {:>4} {:>10}  {}",
            sets(std::slice::from_ref(&p.failed)),
            p.rank,
            acai_text(p.acai),
            ttw(p, exact)
        );
    }
    let _ = writeln!(s);
    wrap_into(
        s,
        &format!(
            "minimal non-compensable sets: {}",
            sets(&f.minimal_uncompensable)
        ),
        "",
        "  ",
    );
    match (
        f.closed_under_subsets,
        f.tolerates_any,
        &f.longest_safe_sequence,
    ) {
        (Some(closed), Some(any), Some(seq)) => {
            let _ = writeln!(
                s,
                "compensability closed under subsets: {}; any {any} failure(s) tolerated",
                if closed { "yes" } else { "no" },
            );
            let _ = writeln!(s, "longest safe failure sequence: {}", pattern_text(seq));
        }
        _ => {
            let _ = writeln!(
                s,
                "no failure is tolerated: without failures the aircraft cannot hover (see line 1)"
            );
        }
    }
}

/// `{1,4}`; `{}` for no failed rotor.
fn pattern_text(failed: &[usize]) -> String {
    let r: Vec<String> = failed.iter().map(usize::to_string).collect();
    format!("{{{}}}", r.join(","))
}

fn distributor_table(s: &mut String, d: &DistributorDoc, exact: bool) {
    let src = if d.source == "model" {
        "the model's C_d"
    } else {
        "C_d = minimum-norm right inverse of C_a"
    };
    let _ = writeln!(
        s,
        "\ndistributor: {src}; C_a·C_d = I: {}",
        if d.right_inverse { "yes" } else { "NO" }
    );
    let _ = writeln!(
        s,
        "(det = det(C_a(I-σ)C_d); signs: leading principal minors of K_p·C_a(I-σ)·C_d at hover, ψ = 0)"
    );
    let _ = writeln!(
        s,
        "{:<14} {:>10}  {:<6} exact det",
        "pattern", "det", "signs"
    );
    for r in &d.rows {
        let shown = if exact || r.det.exact.chars().count() <= SHORT_EXACT {
            r.det.exact.clone()
        } else {
            "(--exact)".into()
        };
        let _ = writeln!(
            s,
            "{:<14} {:>10.5}  {:<6} {shown}",
            pattern_text(&r.failed),
            r.det.value,
            r.minor_signs,
        );
    }
    match d.uniform_signs {
        None => {
            let _ = writeln!(s, "no compensable pattern to check the distributor against");
        }
        Some(uniform) => {
            let _ = writeln!(
                s,
                "leading principal minor signs equal for every compensable pattern: {}",
                if uniform { "yes" } else { "no" }
            );
        }
    }
}

/// Λ_σ of every compensable pattern the document carries one for (`--allocations`).
fn allocation_tables(s: &mut String, f: &FailuresDoc) {
    for p in &f.patterns {
        if let Some(Some(l)) = &p.allocation {
            let _ = writeln!(
                s,
                "\nΛ for {} (columns F_z, T_x, T_y, T_z):\n{}",
                pattern_text(&p.failed),
                matrix_text(l)
            );
        }
    }
}

/// A matrix of exact texts, columns right-aligned: `[ a b ]` a row, no newline after the last.
fn matrix_text(rows: &[Vec<String>]) -> String {
    let cols = rows.first().map_or(0, Vec::len);
    let width: Vec<usize> = (0..cols)
        .map(|j| rows.iter().map(|r| r[j].chars().count()).max().unwrap_or(0))
        .collect();
    let lines: Vec<String> = rows
        .iter()
        .map(|r| {
            let cells: String = r
                .iter()
                .zip(&width)
                .map(|(x, w)| format!(" {x:>w$}"))
                .collect();
            format!("[{cells} ]")
        })
        .collect();
    lines.join("\n")
}

/// A sign pattern, or "none" where there is no interactor.
fn none_if_empty(p: &str) -> &str {
    if p.is_empty() { "none" } else { p }
}

fn yes(b: bool) -> &'static str {
    if b { "yes" } else { "NO" }
}

/// Rows of strings as an aligned block, one line per row.
fn grid(s: &mut String, indent: &str, rows: &[Vec<String>]) {
    let cols = rows.iter().map(Vec::len).max().unwrap_or(0);
    let width: Vec<usize> = (0..cols)
        .map(|j| {
            rows.iter()
                .filter_map(|r| r.get(j))
                .map(|x| x.chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    for r in rows {
        let cells: Vec<String> = r
            .iter()
            .zip(&width)
            .map(|(x, w)| format!("{x:>w$}"))
            .collect();
        let _ = writeln!(s, "{indent}[ {} ]", cells.join("  "));
    }
}

/// "diag((s+1)^2, (s+1)^4, …)" for a diagonal interactor.
fn diagonal_text(rows: &[Vec<String>]) -> String {
    let d: Vec<&str> = rows
        .iter()
        .enumerate()
        .filter_map(|(i, r)| r.get(i).map(String::as_str))
        .collect();
    format!("diag({})", d.join(", "))
}

fn conditions_section(s: &mut String, d: &VerifyDocument, exact: bool) {
    let conds = &d.conditions;
    let _ = writeln!(
        s,
        "
MRAC design conditions at the envelope's operating conditions"
    );
    let _ = writeln!(
        s,
        "(model (3.1)-(3.9), drag -c_t·v; inputs F_z, T_x, T_y, T_z; outputs z_E, y_E, x_E, ψ;"
    );
    let _ = writeln!(
        s,
        " d_i(s) = (s+1)^k{})",
        if exact {
            ""
        } else {
            "; long exact values to 6 significant digits, exactly with --exact"
        }
    );
    for (i, c) in conds.iter().enumerate() {
        condition_block(s, i + 1, c, exact);
    }
    let patterns: std::collections::BTreeSet<&str> = conds
        .iter()
        .map(|c| none_if_empty(&c.kp_minor_signs))
        .collect();
    let all: Vec<&str> = patterns.into_iter().collect();
    let _ = writeln!(
        s,
        "
K_p minor signs at every condition: {}",
        all.join(", ")
    );
    let infeasible = d.infeasible_conditions;
    let _ = writeln!(
        s,
        "(A1)-(A4) hold at every condition: {}{}",
        yes(conds.iter().all(|c| c.all_assumptions_hold)),
        if infeasible > 0 {
            format!(" ({infeasible} condition(s) infeasible: the rotors cannot hold the trim)")
        } else {
            String::new()
        }
    );
    if let Some(k) = &d.compensation {
        compensation_lines(s, k);
    }
}

/// The envelope with W_c: one diagonal ξ_m or not, and the K_pc minor signs.
fn compensation_lines(s: &mut String, k: &CompensationDoc) {
    let signs: std::collections::BTreeSet<&str> = k
        .conditions
        .iter()
        .map(|c| none_if_empty(&c.kpc_minor_signs))
        .collect();
    let xi = k
        .conditions
        .first()
        .map_or(String::new(), |c| diagonal_text(&c.interactor));
    let _ = writeln!(s, "with W_c(s) = diag({}):", k.compensator.join(", "));
    wrap_into(
        s,
        &format!(
            "one diagonal ξ_m at every condition: {}{}",
            yes(k.uniform_diagonal),
            if k.uniform_diagonal {
                format!(" ({xi})")
            } else {
                String::new()
            }
        ),
        "  ",
        "    ",
    );
    let _ = writeln!(
        s,
        "  K_pc minor signs: {}",
        signs.into_iter().collect::<Vec<_>>().join(", ")
    );
}

/// A note when the distributor puts a rotor outside [f_min, f_max] at the trim.
fn thrust_note(c: &ConditionDoc) -> Option<String> {
    let out: Vec<String> = c
        .trim
        .outside_range
        .iter()
        .map(|r| format!("rotor {} at {} N", r.rotor, r.thrust))
        .collect();
    (!out.is_empty()).then(|| {
        format!(
            "the distributor's trim thrusts C_d·u_o put {} outside [f_min, f_max]",
            out.join(", ")
        )
    })
}

fn condition_block(s: &mut String, n: usize, c: &ConditionDoc, exact: bool) {
    let _ = writeln!(
        s,
        "
[{n}] {} ({})",
        c.name, c.kind
    );
    let angles = &c.operating_point.angles;
    let ang = |a: &rotorproof_engine::AngleDoc| format!("{:.4}° (t = {})", a.degrees, a.half_tan);
    let _ = writeln!(
        s,
        "    φ = {}, θ = {}, ψ = {}",
        ang(&angles.phi),
        ang(&angles.theta),
        ang(&angles.psi)
    );
    let v = shown_list(&c.operating_point.velocity, exact);
    let u: Vec<String> = c
        .trim
        .inputs
        .iter()
        .zip(shown_list(&c.trim.u, exact))
        .map(|(n, x)| format!("{n} = {x}"))
        .collect();
    let mut items = vec![format!("trim: velocity ({}) m/s;", v.join(", "))];
    items.extend(u.iter().enumerate().map(|(i, x)| {
        let sep = if i + 1 < u.len() { "," } else { "" };
        format!("{x}{sep}")
    }));
    wrap_items(s, &items, "    ", "      ");
    if let Some(why) = &c.infeasible_reason {
        wrap_into(
            s,
            &format!(
                "INFEASIBLE: {why}; the verdicts below describe the linearization only, \
                 (A1)-(A4) do not hold here"
            ),
            "    ",
            "      ",
        );
    }
    for note in c.notes.iter().cloned().chain(thrust_note(c)) {
        wrap_into(s, &note, "    note: ", "          ");
    }
    match &c.interactor_error {
        Some(e) => {
            let _ = writeln!(s, "    no interactor: {e}");
        }
        None if c.interactor_diagonal => {
            let _ = writeln!(s, "    ξ_m = {} (diagonal)", diagonal_text(&c.interactor));
        }
        None => {
            let _ = writeln!(s, "    ξ_m (not diagonal) =");
            grid(s, "      ", &c.interactor);
        }
    }
    if !c.kp.exact.is_empty() {
        kp_block(s, c, exact);
    }
    verdict_lines(s, c, exact);
}

/// The condition's minor signs, (A1)-(A4), the plant through C_a·C_d and the
/// nominal controller.
fn verdict_lines(s: &mut String, c: &ConditionDoc, exact: bool) {
    let a = &c.assumptions;
    let _ = writeln!(
        s,
        "    minor signs {}; (A1) minimum phase {}; (A2) stabilizable {}, detectable {};",
        if c.kp_minor_signs.is_empty() {
            "-"
        } else {
            &c.kp_minor_signs
        },
        yes(a.a1_minimum_phase),
        yes(a.a2_stabilizable),
        yes(a.a2_detectable),
    );
    let _ = writeln!(
        s,
        "    (A3) full rank {}; (A4) minors nonzero {}",
        yes(a.a3_full_rank),
        yes(a.a4_minors_nonzero)
    );
    if let Some(d) = &c.distributor {
        let same = if d.same_interactor {
            "the same ξ_m and K_p".to_string()
        } else {
            format!("a different plant, K_p minor signs {}", d.kp_minor_signs)
        };
        wrap_into(
            s,
            &format!(
                "through C_a·C_d (C_a·C_d = I: {}): {same}",
                yes(d.right_inverse)
            ),
            "    ",
            "      ",
        );
    }
    if let Some(n) = &c.nominal {
        nominal_lines(s, n, exact);
    }
}

/// K_r*, D_s and k_f* of the nominal controller, k_f* in the document's convention.
fn nominal_lines(s: &mut String, n: &rotorproof_engine::NominalDoc, exact: bool) {
    let kf = match (&n.kf_values, &n.kf) {
        (Some(k), _) => format!("({})", shown_list(k, exact).join(", ")),
        (None, Some(k)) => format!("({})", k.join(", ")),
        (None, None) => "none (pole at 0)".to_string(),
    };
    let kf = if n.kf_convention == "text" {
        format!("{kf} for the text's f_o = f(x_o, u_o)")
    } else {
        kf
    };
    let _ = writeln!(
        s,
        "    nominal controller: K_r* = K_p⁻¹, K_x* from ξ_m; closed loop = ξ_m⁻¹: {}; D_s signs {}",
        yes(n.closed_loop_is_reference_model),
        n.ds_signs
    );
    wrap_into(s, &format!("k_f* = {kf}"), "      ", "        ");
}

/// K_p as an aligned matrix: exact when every entry is short (or with `--exact`, when the
/// matrix fits), else to 6 significant digits; with `--exact` and too wide, one entry a line.
fn kp_block(s: &mut String, c: &ConditionDoc, exact: bool) {
    let value = |i: usize, j: usize| c.kp.value.get(i).and_then(|r| r.get(j)).copied();
    let rows: Vec<Vec<String>> =
        c.kp.exact
            .iter()
            .enumerate()
            .map(|(i, r)| {
                r.iter()
                    .enumerate()
                    .map(|(j, x)| match value(i, j) {
                        Some(v) => shown(x, v, exact),
                        None => x.clone(),
                    })
                    .collect()
            })
            .collect();
    let mut block = String::new();
    grid(&mut block, "      ", &rows);
    let fits = block.lines().all(|l| l.chars().count() <= WIDTH);
    if fits {
        let _ = writeln!(s, "    K_p =");
        s.push_str(&block);
    } else {
        let _ = writeln!(s, "    K_p (rows i, columns j; entries not listed are 0):");
        for (i, r) in c.kp.exact.iter().enumerate() {
            for (j, x) in r.iter().enumerate().filter(|(_, x)| x.as_str() != "0") {
                wrap_into(
                    s,
                    &format!("K_p[{},{}] = {x}", i + 1, j + 1),
                    "      ",
                    "        ",
                );
            }
        }
    }
}

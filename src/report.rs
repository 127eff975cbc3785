//! Renders a [`Verification`] (the engine's verify report) as tables for a
//! terminal, and the seed audit as text. (`verify --json` is the report's
//! serde serialization, in the engine.)

use rotorproof_design::{Compensation, ConditionReport, ResolvedAngle};
use rotorproof_engine::{KfConvention, VerifyReport as Verification};
use rotorproof_failures::{PatternVerdict, allocation, sign_pattern};
use rotorproof_field::{OrderedField, Q, Q23, quote};
use std::fmt::Write;

pub use rotorproof_engine::sets;

/// Tables wrap prose at this many columns (docs/commands.md: output fits 100 columns).
const WIDTH: usize = 100;

use crate::survival::SHORT_EXACT;

/// The threshold as a decimal, and exactly when short (`--exact`: always).
/// Long parts make a long value, so only short parts are divided out here.
fn ttw(v: &PatternVerdict, exact: bool) -> String {
    v.min_thrust_to_weight.as_ref().map_or("-".into(), |t| {
        let value = if exact {
            Some(t.value())
        } else {
            t.value_if_short()
        };
        match value.map(|x| x.to_string()) {
            Some(text) if exact || text.chars().count() <= SHORT_EXACT => {
                format!("{:.4}  ({text})", t.to_f64())
            }
            _ => format!("{:.4}", t.to_f64()),
        }
    })
}

/// The ACAI with enough digits that a positive value never reads as zero.
pub(crate) fn acai_text(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if x.abs() >= 1e-3 {
        format!("{x:.4}")
    } else {
        format!("{x:.3e}")
    }
}

/// A double to 6 significant digits ("0.490544", "-1697.24", "1772.00", "1.20000e-7").
fn decimal(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return if x == 0.0 { "0".into() } else { x.to_string() };
    }
    let magnitude = x.abs().log10().floor() as i32;
    if !(-4..9).contains(&magnitude) {
        return format!("{x:.5e}");
    }
    // Trailing zeros stay: "1772.00" is a rounded value, "1772" would read as exact.
    let places = (5 - magnitude).max(0) as usize;
    format!("{x:.places$}")
}

/// An exact value's text as it is when it is an integer or a short decimal, else (without
/// `--exact`) its value to 6 significant digits.
pub(crate) fn shown(exact_text: &str, value: f64, exact: bool) -> String {
    let plain = exact_text.len() <= 10
        && exact_text
            .chars()
            .all(|c| c.is_ascii_digit() || c == '-' || c == '.');
    if exact || plain {
        exact_text.to_string()
    } else {
        decimal(value)
    }
}

/// A rational: its decimal text when it terminates and is short; else as [`shown`].
fn shown_q(x: &Q, exact: bool) -> String {
    shown(&x.to_decimal_string(), x.to_f64(), exact)
}

/// An exact rational given as text (k_f*): as [`shown_q`], the text itself if unreadable.
fn shown_text(text: &str, exact: bool) -> String {
    Q::parse(text).map_or_else(|_| text.to_string(), |q| shown_q(&q, exact))
}

/// Where the rotors are: their arm angles from x_B, counter-clockwise, rotor 1 first.
fn arms_text(a: &rotorproof_airframe::Airframe) -> String {
    let degrees: Vec<String> = a
        .rotors
        .iter()
        .map(|r| {
            let d =
                r.y.to_f64()
                    .atan2(r.x.to_f64())
                    .to_degrees()
                    .rem_euclid(360.0);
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
fn limit_text(a: &rotorproof_airframe::Airframe) -> String {
    let range = |r: &rotorproof_airframe::Rotor| match &r.f_max {
        None => "[0, ∞)".to_string(),
        Some(f) if r.f_min == Q::from(0) => f.to_decimal_string(),
        Some(f) => format!(
            "[{}, {}]",
            r.f_min.to_decimal_string(),
            f.to_decimal_string()
        ),
    };
    if !a.thrust_limited() {
        return "none (thrusts in [0, ∞))".into();
    }
    let first = range(&a.rotors[0]);
    if a.rotors.iter().all(|r| range(r) == first) {
        return format!("{first} N per rotor");
    }
    let each: Vec<String> = a.rotors.iter().map(range).collect();
    format!("per rotor {} N", each.join(", "))
}

/// What "thrust-to-weight" means: n·f_max/(m·g) for identical motors.
fn ttw_definition(a: &rotorproof_airframe::Airframe) -> &'static str {
    if a.has_per_rotor_limits() {
        "n·max f_max/(m·g)"
    } else {
        "n·f_max/(m·g)"
    }
}

/// The designer's summary: the thrust-to-weight that survives any k failures.
fn survival_section(s: &mut String, v: &Verification, exact: bool) {
    let heading = format!(
        "thrust-to-weight {} to survive any k failures (motor ranges scaled together):",
        ttw_definition(&v.airframe)
    );
    crate::survival::section(s, &heading, &v.document.survival, "", exact);
}

/// "cannot hover: …" for an aircraft that cannot hover with every rotor working.
fn hover_line(v: &Verification) -> Option<String> {
    v.hover_line()
}

/// The stated expectations the mathematics contradicts, one `EXPECTATION FAILED: …` line
/// each, unwrapped (for stderr: diagnostics, one per line, as errors are).
pub fn expectation_lines(v: &Verification) -> String {
    v.broken_expectations
        .iter()
        .map(|b| format!("EXPECTATION FAILED: {b}\n"))
        .collect()
}

/// The report as tables within 100 columns; `exact`: long exact values (K_p, trims,
/// thresholds) exactly instead of as decimals.
pub fn to_tables(v: &Verification, allocations: bool, exact: bool) -> String {
    let a = &v.airframe;
    let mut s = String::new();
    // Verdict lines ("cannot hover", "INFEASIBLE: condition …") stay one line each, as
    // diagnostics do, so that they can be matched whole; shipped models print none.
    if let Some(line) = hover_line(v) {
        let _ = writeln!(s, "{line}");
    }
    for n in &v.notes {
        wrap_into(&mut s, n, "", "  ");
    }
    let limit = limit_text(a);
    let written = a.resolved_from.as_ref().map_or(String::new(), |r| {
        format!(", written {}", quote(&r.written))
    });
    wrap_into(
        &mut s,
        &format!(
            "airframe  {} ({}{written}), {} rotors, spins {} from rotor 1",
            a.name,
            v.source,
            a.rotor_count(),
            a.arrangement()
        ),
        "",
        "          ",
    );
    wrap_into(&mut s, &arms_text(a), "          ", "            ");
    let _ = writeln!(
        s,
        "          m = {} kg, g = {} m/s², thrust limit {limit}\n",
        a.mass.to_decimal_string(),
        a.g.to_decimal_string()
    );
    let _ = writeln!(s, "compensable patterns by number of failed rotors:");
    for (k, [c, total]) in v.analysis.tallies().into_iter().enumerate() {
        let _ = writeln!(s, "  {k} failed: {c:>3} of {total:>3}");
    }
    let st = &v.analysis.stats;
    if st.by_subset > 0 {
        let _ = writeln!(
            s,
            "  ({} not compensable at any motor size because a subset of their failed rotors is not)",
            st.by_subset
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
    for p in v.analysis.compensable() {
        let _ = writeln!(
            s,
            "{:<14} {:>4} {:>10}  {}",
            p.pattern.to_string(),
            p.rank,
            acai_text(p.acai),
            ttw(p, exact)
        );
    }
    let minimal: Vec<Vec<usize>> = v
        .lattice
        .minimal_uncompensable
        .iter()
        .map(|p| p.failed())
        .collect();
    let _ = writeln!(s);
    wrap_into(
        &mut s,
        &format!("minimal non-compensable sets: {}", sets(&minimal)),
        "",
        "  ",
    );
    match (
        v.lattice.closed_under_subsets,
        v.lattice.tolerates_any,
        v.lattice.longest_safe_sequence,
    ) {
        (Some(closed), Some(any), Some(seq)) => {
            let _ = writeln!(
                s,
                "compensability closed under subsets: {}; any {any} failure(s) tolerated",
                if closed { "yes" } else { "no" },
            );
            let _ = writeln!(s, "longest safe failure sequence: {seq}");
        }
        _ => {
            let _ = writeln!(
                s,
                "no failure is tolerated: without failures the aircraft cannot hover (see line 1)"
            );
        }
    }
    survival_section(&mut s, v, exact);
    crate::yaw_free::section(&mut s, &v.document.yaw_free, ttw_definition(a), exact);
    if let Some(d) = &v.document.policy {
        crate::policy::section(&mut s, d, exact);
    }
    if let Some(d) = &v.distributor {
        distributor_table(&mut s, d, a.distributor.is_some(), exact);
    }
    if allocations {
        allocation_tables(&mut s, v);
    }
    if let Some(d) = &v.document.lock_in_place {
        crate::lock_in_place::section(&mut s, d, exact);
    }
    if !v.conditions.is_empty() {
        let view = CondView {
            ranges: a
                .rotors
                .iter()
                .map(|r| (Q23::from(r.f_min.clone()), r.f_max.clone().map(Q23::from)))
                .collect(),
            kf: v.kf_convention,
            exact,
        };
        conditions_section(&mut s, &v.conditions, v.compensation.as_ref(), &view);
    }
    for c in v.conditions.iter().filter(|c| !c.feasible()) {
        let why = c
            .infeasible
            .as_ref()
            .map(ToString::to_string)
            .unwrap_or_default();
        let _ = writeln!(s, "INFEASIBLE: condition '{}': {why}", c.name);
    }
    if let Some(line) = hover_line(v) {
        let _ = writeln!(s, "{}", line.replacen("cannot hover", "CANNOT HOVER", 1));
    }
    // The broken expectations are diagnostics: the binary prints them on stderr.
    s
}

fn distributor_table(
    s: &mut String,
    d: &rotorproof_failures::DistributorCheck,
    from_model: bool,
    exact: bool,
) {
    let src = if from_model {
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
        let text = r.det.to_string();
        let shown = if exact || text.chars().count() <= SHORT_EXACT {
            text
        } else {
            "(--exact)".into()
        };
        let _ = writeln!(
            s,
            "{:<14} {:>10.5}  {:<6} {shown}",
            r.pattern.to_string(),
            r.det.to_f64(),
            sign_pattern(&r.minor_signs),
        );
    }
    if d.rows.is_empty() {
        let _ = writeln!(s, "no compensable pattern to check the distributor against");
    } else {
        let _ = writeln!(
            s,
            "leading principal minor signs equal for every compensable pattern: {}",
            if d.uniform_signs { "yes" } else { "no" }
        );
    }
}

fn allocation_tables(s: &mut String, v: &Verification) {
    let ca = v.airframe.effectiveness();
    for p in v.analysis.compensable() {
        if let Some(l) = allocation(&ca, p.pattern) {
            let _ = writeln!(
                s,
                "\nΛ for {} (columns F_z, T_x, T_y, T_z):\n{l}",
                p.pattern
            );
        }
    }
}

/// The k_f* of the chosen convention.
fn kf_of(n: &rotorproof_design::NominalReport, convention: KfConvention) -> &Option<Vec<String>> {
    match convention {
        KfConvention::Moving => &n.kf_exact,
        KfConvention::Text => &n.kf_text_exact,
    }
}

/// A sign pattern, or "none" where there is no interactor.
fn none_if_empty(p: &str) -> &str {
    if p.is_empty() { "none" } else { p }
}

/// An exact value as a short decimal when it is one ("-0.1"), else exact.
fn short(x: &Q23) -> String {
    x.to_q()
        .map_or_else(|| x.to_string(), |q| q.to_decimal_string())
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

fn conditions_section(
    s: &mut String,
    conds: &[ConditionReport],
    comp: Option<&Compensation>,
    view: &CondView,
) {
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
        if view.exact {
            ""
        } else {
            "; long exact values to 6 significant digits, exactly with --exact"
        }
    );
    for (i, c) in conds.iter().enumerate() {
        condition_block(s, i + 1, c, view);
    }
    let patterns: std::collections::BTreeSet<&str> = conds
        .iter()
        .map(|c| none_if_empty(&c.minor_signs))
        .collect();
    let all: Vec<&str> = patterns.into_iter().collect();
    let _ = writeln!(
        s,
        "
K_p minor signs at every condition: {}",
        all.join(", ")
    );
    let infeasible = conds.iter().filter(|c| !c.feasible()).count();
    let _ = writeln!(
        s,
        "(A1)-(A4) hold at every condition: {}{}",
        yes(conds.iter().all(|c| c.assumptions.all_hold())),
        if infeasible > 0 {
            format!(" ({infeasible} condition(s) infeasible: the rotors cannot hold the trim)")
        } else {
            String::new()
        }
    );
    if let Some(k) = comp {
        let signs: std::collections::BTreeSet<&str> = k
            .conditions
            .iter()
            .map(|c| none_if_empty(&c.kpc_minor_signs))
            .collect();
        let xi = k
            .conditions
            .first()
            .map_or(String::new(), |c| diagonal_text(&c.interactor_strings));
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
}

/// What the condition blocks need beyond the report: the rotors' limit and the k_f* convention.
struct CondView {
    /// Each rotor's [f_min, f_max] (f_max `None`: unlimited).
    ranges: Vec<(Q23, Option<Q23>)>,
    kf: KfConvention,
    /// `--exact`: long exact values as they are, not as decimals.
    exact: bool,
}

/// A note when the distributor puts a rotor outside [f_min, f_max] at the trim.
fn thrust_note(c: &ConditionReport, ranges: &[(Q23, Option<Q23>)]) -> Option<String> {
    let f = c.rotor_thrusts.as_ref()?;
    let out: Vec<String> = f
        .iter()
        .zip(ranges)
        .enumerate()
        .filter(|(_, (x, (lo, hi)))| *x < lo || hi.as_ref().is_some_and(|t| *x > t))
        .map(|(j, (x, _))| (j, x))
        .map(|(j, x)| format!("rotor {} at {} N", j + 1, short(x)))
        .collect();
    (!out.is_empty()).then(|| {
        format!(
            "the distributor's trim thrusts C_d·u_o put {} outside [f_min, f_max]",
            out.join(", ")
        )
    })
}

fn condition_block(s: &mut String, n: usize, c: &ConditionReport, view: &CondView) {
    let _ = writeln!(
        s,
        "
[{n}] {} ({})",
        c.name, c.kind
    );
    let [phi, theta, psi] = &c.attitude;
    let ang = |a: &ResolvedAngle| format!("{:.4}° (t = {})", a.degrees(), a.half_tan);
    let _ = writeln!(
        s,
        "    φ = {}, θ = {}, ψ = {}",
        ang(phi),
        ang(theta),
        ang(psi)
    );
    let v: Vec<String> = c.velocity.iter().map(|x| shown_q(x, view.exact)).collect();
    let u: Vec<String> = c
        .input_names
        .iter()
        .zip(&c.trim_inputs)
        .map(|(n, x)| format!("{n} = {}", shown_q(x, view.exact)))
        .collect();
    let mut items = vec![format!("trim: velocity ({}) m/s;", v.join(", "))];
    items.extend(u.iter().enumerate().map(|(i, x)| {
        let sep = if i + 1 < u.len() { "," } else { "" };
        format!("{x}{sep}")
    }));
    wrap_items(s, &items, "    ", "      ");
    if let Some(why) = &c.infeasible {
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
    for note in c.notes.iter().cloned().chain(thrust_note(c, &view.ranges)) {
        wrap_into(s, &note, "    note: ", "          ");
    }
    match &c.interactor_error {
        Some(e) => {
            let _ = writeln!(s, "    no interactor: {e}");
        }
        None if c.diagonal() => {
            let _ = writeln!(
                s,
                "    ξ_m = {} (diagonal)",
                diagonal_text(&c.interactor_strings)
            );
        }
        None => {
            let _ = writeln!(s, "    ξ_m (not diagonal) =");
            grid(s, "      ", &c.interactor_strings);
        }
    }
    if !c.kp_exact.is_empty() {
        kp_block(s, c, view.exact);
    }
    let a = &c.assumptions;
    let _ = writeln!(
        s,
        "    minor signs {}; (A1) minimum phase {}; (A2) stabilizable {}, detectable {};",
        if c.minor_signs.is_empty() {
            "-"
        } else {
            &c.minor_signs
        },
        yes(a.minimum_phase),
        yes(a.stabilizable),
        yes(a.detectable),
    );
    let _ = writeln!(
        s,
        "    (A3) full rank {}; (A4) minors nonzero {}",
        yes(a.full_rank),
        yes(a.minors_nonzero)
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
        let kf = kf_of(n, view.kf)
            .as_ref()
            .map_or("none (pole at 0)".to_string(), |k| {
                let k: Vec<String> = k.iter().map(|x| shown_text(x, view.exact)).collect();
                format!("({})", k.join(", "))
            });
        let kf = match view.kf {
            KfConvention::Moving => kf,
            KfConvention::Text => format!("{kf} for the text's f_o = f(x_o, u_o)"),
        };
        let _ = writeln!(
            s,
            "    nominal controller: K_r* = K_p⁻¹, K_x* from ξ_m; closed loop = ξ_m⁻¹: {}; D_s signs {}",
            yes(n.closed_loop_is_reference_model),
            n.ds_signs
        );
        wrap_into(s, &format!("k_f* = {kf}"), "      ", "        ");
    }
}

/// K_p as an aligned matrix: exact when every entry is short (or with `--exact`, when the
/// matrix fits), else to 6 significant digits; with `--exact` and too wide, one entry a line.
fn kp_block(s: &mut String, c: &ConditionReport, exact: bool) {
    let value = |i: usize, j: usize| c.kp_value.get(i).and_then(|r| r.get(j)).copied();
    let rows: Vec<Vec<String>> = c
        .kp_exact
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
        for (i, r) in c.kp_exact.iter().enumerate() {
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

/// Every line of `text` broken at spaces into lines of at most 100 columns;
/// a continuation line is indented four columns past its line's indent.
pub fn fit(text: &str) -> String {
    let mut s = String::new();
    for line in text.lines() {
        let body = line.trim_start_matches(' ');
        let indent = " ".repeat(line.len() - body.len());
        wrap_into(&mut s, body, &indent, &format!("{indent}    "));
    }
    s
}

/// `text` after `first`, broken at spaces into lines of at most 100 columns,
/// continuation lines after `rest`.
pub(crate) fn wrap_into(s: &mut String, text: &str, first: &str, rest: &str) {
    let mut line = first.to_string();
    let mut fresh = true;
    for word in text.split(' ') {
        let width = line.chars().count() + usize::from(!fresh) + word.chars().count();
        if !fresh && width > WIDTH {
            let _ = writeln!(s, "{line}");
            line = rest.to_string();
            fresh = true;
        }
        if !fresh {
            line.push(' ');
        }
        // A word longer than a line (a long expression) is cut at the margin.
        for c in word.chars() {
            if line.chars().count() >= WIDTH {
                let _ = writeln!(s, "{line}");
                line = rest.to_string();
            }
            line.push(c);
        }
        fresh = false;
    }
    let _ = writeln!(s, "{line}");
}

/// `items` joined by spaces after `first`, broken between items (never inside one) into
/// lines of at most 100 columns, continuation lines after `rest`.
/// The width of each of the first `count` columns: its widest cell, the header's included.
pub(crate) fn column_widths<const N: usize>(
    head: &[String; N],
    rows: &[[String; N]],
    count: usize,
) -> Vec<usize> {
    (0..count)
        .map(|k| {
            rows.iter()
                .chain([head])
                .map(|r| r[k].chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect()
}

pub(crate) fn wrap_items(s: &mut String, items: &[String], first: &str, rest: &str) {
    let mut line = first.to_string();
    let mut fresh = true;
    for item in items {
        if !fresh && line.chars().count() + 1 + item.chars().count() > WIDTH {
            let _ = writeln!(s, "{line}");
            line = rest.to_string();
            fresh = true;
        }
        if !fresh {
            line.push(' ');
        }
        line.push_str(item);
        fresh = false;
    }
    let _ = writeln!(s, "{line}");
}

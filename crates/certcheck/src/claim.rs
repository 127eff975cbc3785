//! The human-readable claim of a family, bound to what is checked: the
//! family kind (name, with or without "failed") fixes the angle, the
//! variables (names and order) and the condition text, which the checker
//! rebuilds from the variables and compares; the stated degree range must
//! map into the angle variables' bounds ([`crate::angle`]); radicals stand
//! exactly for √2 (r2) and √3 (r3) with boxes that contain them.
//!
//! A new condition family is a new arm in [`kinds`] and in [`condition`].

use crate::angle::{Degrees, covers};
use crate::strict::Check;
use rotorproof_field::{OrderedField, Q};
use rotorproof_poly::{Bound, Interval};

/// One bounded variable of a family.
#[derive(Clone, Debug)]
pub struct Variable {
    pub name: String,
    pub interval: Interval,
}

/// What a family kind fixes.
pub(crate) struct Kind {
    pub angle: &'static str,
    /// Half-angle tangents bound to the stated degrees.
    pub angle_vars: &'static [&'static str],
    /// Further variables allowed after the angle variables, in any order
    /// (fixed_attitude's parameter box); `None` = exactly the listed ones.
    pub params: &'static [&'static str],
    /// Variables that must follow (radicals), in this order.
    pub tail: &'static [&'static str],
    /// The stated degree range must be this closed point (hover at ψ = 0).
    pub point: Option<i64>,
}

const RADICALS: &[&str] = &["r2", "r3"];

const ATTITUDE: &[&str] = &["t_phi", "t_theta", "t_psi"];
/// Parameters a fixed-attitude family may make symbolic.
const BOX: &[&str] = &["m", "J_x", "J_y", "J_z", "g"];
const COMPENSATOR: &str = ", K_pc of G·W_c, W_c = diag(1/(s+2)^2, 1, 1, 1)";

/// The kinds family `name` may be, with "failed" present or not; the
/// variables pick one ([`pick`]).
pub(crate) fn kinds(name: &str, failure: bool) -> Check<Vec<Kind>> {
    let k = |angle, angle_vars, params, tail, point| Kind {
        angle,
        angle_vars,
        params,
        tail,
        point,
    };
    Ok(match (name, failure) {
        ("hover" | "hover_compensated", false) => vec![k("psi", &["t_psi"], &[], &[], None)],
        ("cruise_x" | "cruise_x_compensated", false) => {
            vec![k("theta", &["t_theta"], &[], &[], None)]
        }
        ("cruise_y", false) => vec![k("phi", &["t_phi"], &[], &[], None)],
        ("vertical_climb", false) => vec![k("psi", &[], &["zdot"], &[], Some(0))],
        ("fixed_attitude", false) => vec![k("phi, theta, psi", ATTITUDE, BOX, &[], None)],
        ("hover", true) => {
            vec![
                k("psi", &[], &[], RADICALS, Some(0)),
                k("psi", &["t_psi"], &[], RADICALS, None),
            ]
        }
        ("cruise_x", true) => vec![k("theta", &["t_theta"], &[], RADICALS, None)],
        (other, f) => {
            return Err(format!(
                "unknown family '{}'{}",
                crate::strict::clip(other),
                if f { " with 'failed'" } else { "" }
            ));
        }
    })
}

/// The first of `kinds` whose variables these are, or why none fits.
pub(crate) fn pick(kinds: Vec<Kind>, vars: &[Variable]) -> Check<Kind> {
    let mut why = String::new();
    for k in kinds {
        match check_variables(&k, vars) {
            Ok(()) => return Ok(k),
            Err(e) => why = e,
        }
    }
    Err(why)
}

fn list(r: &[usize]) -> String {
    format!(
        "[{}]",
        r.iter()
            .map(usize::to_string)
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// "[a, b)", "(-∞, b]": the prover's interval text.
fn interval_text(iv: &Interval) -> String {
    let lo = match &iv.lo {
        Bound::Open(x) => format!("({x}"),
        Bound::Closed(x) => format!("[{x}"),
        _ => "(-inf".into(),
    };
    let hi = match &iv.hi {
        Bound::Open(x) => format!("{x})"),
        Bound::Closed(x) => format!("{x}]"),
        _ => "+inf)".into(),
    };
    format!("{lo}, {hi}")
}

/// "name(angle symbolic, t_angle = tan(angle/2))".
fn symbolic(name: &str, angle: &str) -> String {
    format!("{name}({angle} symbolic, t_{angle} = tan({angle}/2))")
}

/// The condition text the prover writes for this kind and these variables.
pub(crate) fn condition(name: &str, vars: &[Variable], failed: Option<&[usize]>) -> String {
    let has = |n: &str| vars.iter().any(|v| v.name == n);
    let base = match name {
        "hover" if failed.is_some() && !has("t_psi") => "hover(psi = 0)".to_string(),
        "hover" => symbolic("hover", "psi"),
        "cruise_x" => symbolic("cruise_x", "theta"),
        "cruise_y" => symbolic("cruise_y", "phi"),
        "hover_compensated" => symbolic("hover", "psi") + COMPENSATOR,
        "cruise_x_compensated" => symbolic("cruise_x", "theta") + COMPENSATOR,
        "vertical_climb" => {
            let z = vars
                .iter()
                .find(|v| v.name == "zdot")
                .map(|v| interval_text(&v.interval));
            format!(
                "vertical_climb(zdot symbolic in m/s, zdot ∈ {}; level, psi = 0)",
                z.unwrap_or_default()
            )
        }
        _ => {
            let ranges: Vec<String> = vars
                .iter()
                .filter(|v| !v.name.starts_with("t_"))
                .map(|v| format!("{} ∈ {}", v.name, interval_text(&v.interval)))
                .collect();
            format!(
                "fixed_attitude(phi, theta, psi symbolic, t_* = tan(*/2); {})",
                ranges.join(", ")
            )
        }
    };
    match failed {
        Some(r) => format!(
            "{base} with K_p·C_a(I−σ)·C_d, failed {}, r2 = √2, r3 = √3",
            list(r)
        ),
        None => base,
    }
}

/// The variables are exactly those the kind names, in order, distinct.
pub(crate) fn check_variables(k: &Kind, vars: &[Variable]) -> Check<()> {
    let names: Vec<&str> = vars.iter().map(|v| v.name.as_str()).collect();
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) {
            return Err(format!("variable '{n}' is listed twice"));
        }
    }
    let head = k.angle_vars.len();
    let tail_at = names.len().checked_sub(k.tail.len()).filter(|&t| t >= head);
    let shape_ok = tail_at.is_some_and(|t| {
        names[..head] == *k.angle_vars
            && names[t..] == *k.tail
            && names[head..t].iter().all(|n| k.params.contains(n))
    });
    if !shape_ok {
        let mut want: Vec<String> = k.angle_vars.iter().map(|s| s.to_string()).collect();
        if !k.params.is_empty() {
            want.push(format!("any of {}", k.params.join(", ")));
        }
        want.extend(k.tail.iter().map(|s| s.to_string()));
        return Err(format!(
            "variables [{}] are not [{}]",
            names.join(", "),
            want.join(", ")
        ));
    }
    Ok(())
}

/// The stated degrees map into every angle variable's bounds.
pub(crate) fn check_degrees(k: &Kind, d: &Degrees, vars: &[Variable]) -> Check<()> {
    d.validate()?;
    if let Some(p) = k.point
        && !d.is_point(&Q::from(p))
    {
        return Err(format!(
            "degrees must be the point [{p}, {p}] for this condition"
        ));
    }
    for name in k.angle_vars {
        let v = vars
            .iter()
            .find(|v| v.name == *name)
            .ok_or_else(|| format!("no variable '{name}'"))?;
        covers(d, &v.interval.lo, &v.interval.hi)
            .map_err(|e| format!("degrees vs '{name}': {e}"))?;
    }
    Ok(())
}

/// The square a radical variable stands for, from its name.
pub(crate) fn radical_square(name: &str) -> Option<Q> {
    match name {
        "r2" => Some(Q::from(2)),
        "r3" => Some(Q::from(3)),
        _ => None,
    }
}

/// Radical `name` with stated `square`: the square matches the name and the
/// variable's closed box [lo, hi] has 0 < lo, lo² < square < hi².
pub(crate) fn check_radical(name: &str, square: &Q, vars: &[Variable]) -> Check<()> {
    let want = radical_square(name)
        .ok_or_else(|| format!("radical '{}' is not r2 or r3", crate::strict::clip(name)))?;
    if *square != want {
        return Err(format!("radical '{name}' has square {square}, not {want}"));
    }
    let v = vars
        .iter()
        .find(|v| v.name == name)
        .ok_or_else(|| format!("radical '{name}' is not a variable"))?;
    let (Bound::Closed(lo), Bound::Closed(hi)) = (&v.interval.lo, &v.interval.hi) else {
        return Err(format!("radical '{name}' needs closed bounds"));
    };
    if !(lo.is_positive() && lo.clone() * lo.clone() < want && want < hi.clone() * hi.clone()) {
        return Err(format!(
            "the bounds [{lo}, {hi}] of '{name}' do not enclose the square root of {want}"
        ));
    }
    Ok(())
}

//! The human-readable claim of a family, bound to what is checked: the
//! family kind (name, with or without "failed") fixes the angle, the
//! variables (names and order) and the condition text, which the checker
//! rebuilds from the variables and compares; the stated degree range must
//! map into the angle variables' bounds ([`crate::angle`]); radicals stand
//! exactly for √2 (r2) and √3 (r3) with boxes that contain them.
//!
//! A new condition family is a new arm in [`kind`].

use crate::Check;
use crate::angle::{Degrees, covers};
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

/// The kind of family `name`, with "failed" present or not.
pub(crate) fn kind(name: &str, failure: bool) -> Check<Kind> {
    let k = |angle, angle_vars, params, tail, point| Kind {
        angle,
        angle_vars,
        params,
        tail,
        point,
    };
    Ok(match (name, failure) {
        ("hover", false) => k("psi", &["t_psi"], &[], &[], None),
        ("cruise_x", false) => k("theta", &["t_theta"], &[], &[], None),
        ("fixed_attitude", false) => k(
            "phi, theta, psi",
            &["t_phi", "t_theta", "t_psi"],
            &["m", "J_x", "J_y", "J_z"],
            &[],
            None,
        ),
        ("hover", true) => k("psi", &[], &[], RADICALS, Some(0)),
        ("cruise_x", true) => k("theta", &["t_theta"], &[], RADICALS, None),
        (other, f) => {
            return Err(format!(
                "unknown family '{}'{}",
                crate::strict::clip(other),
                if f { " with 'failed'" } else { "" }
            ));
        }
    })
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

/// The condition text the prover writes for this kind and these variables.
pub(crate) fn condition(name: &str, vars: &[Variable], failed: Option<&[usize]>) -> String {
    let base = match (name, failed.is_some()) {
        ("hover", true) => "hover(psi = 0)".to_string(),
        ("hover", false) => "hover(psi symbolic, t_psi = tan(psi/2))".to_string(),
        ("cruise_x", _) => "cruise_x(theta symbolic, t_theta = tan(theta/2))".to_string(),
        _ => {
            let ranges: Vec<String> = vars
                .iter()
                .filter(|v| !v.name.starts_with("t_"))
                .map(|v| match (&v.interval.lo, &v.interval.hi) {
                    (Bound::Closed(a), Bound::Closed(b)) => format!("{} ∈ [{a}, {b}]", v.name),
                    _ => format!("{} ∈ ?", v.name),
                })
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
    for v in &vars[head..vars.len() - k.tail.len()] {
        closed_range(v)?;
    }
    Ok(())
}

/// A parameter's range: closed, finite, lo < hi.
fn closed_range(v: &Variable) -> Check<(Q, Q)> {
    match (&v.interval.lo, &v.interval.hi) {
        (Bound::Closed(a), Bound::Closed(b)) if a < b => Ok((a.clone(), b.clone())),
        _ => Err(format!("variable '{}' needs closed bounds lo < hi", v.name)),
    }
}

/// The stated degrees map into every angle variable's bounds.
pub(crate) fn check_degrees(k: &Kind, d: &Degrees, vars: &[Variable]) -> Check<()> {
    d.validate()?;
    if let Some(p) = k.point
        && !d.is_point(&Q::from(p))
    {
        return Err(format!("degrees must be the point [{p}, {p}] for this condition"));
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

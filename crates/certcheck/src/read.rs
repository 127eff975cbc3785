//! The values several proof checks read: a proof's strings and signs,
//! polynomials, bounds, a family variable's interval, and a proof's variables
//! with their closed box.

use crate::strict::{Check, Limits, clip, object, rational};
use rotorproof_field::{Q, Sign};
use rotorproof_poly::{Bound, Interval, Poly};
use serde_json::Value;

pub(crate) fn str_at(v: &Value, key: &str) -> Check<String> {
    v.get(key)
        .and_then(Value::as_str)
        .map(str::to_string)
        .ok_or_else(|| format!("missing string '{key}'"))
}

pub(crate) fn sign_of(s: &str) -> Check<Sign> {
    match s {
        "+" => Ok(Sign::Positive),
        "-" => Ok(Sign::Negative),
        other => Err(format!("sign '{}' is not + or -", clip(other))),
    }
}

pub(crate) fn poly(v: Option<&Value>, what: &str) -> Check<Poly<Q>> {
    let arr = v
        .and_then(Value::as_array)
        .ok_or_else(|| format!("{what}: not an array"))?;
    if arr.len() as u64 > Limits::DEGREE + 1 {
        return Err(format!(
            "{what}: degree too large ({}, limit {})",
            arr.len() - 1,
            Limits::DEGREE
        ));
    }
    let cs: Check<Vec<Q>> = arr.iter().map(|c| rational(c, what)).collect();
    Ok(Poly::from_coeffs(cs?))
}

pub(crate) fn bound(v: Option<&Value>, what: &str) -> Check<Bound> {
    let v = v.ok_or_else(|| format!("{what}: missing"))?;
    match v.as_str() {
        Some("-inf") => return Ok(Bound::NegInf),
        Some("+inf") => return Ok(Bound::PosInf),
        _ => {}
    }
    let m = object(v, what, &["open", "closed"])?;
    match (m.get("open"), m.get("closed")) {
        (Some(x), None) => Ok(Bound::Open(rational(x, what)?)),
        (None, Some(x)) => Ok(Bound::Closed(rational(x, what)?)),
        _ => Err(format!("{what}: not a bound")),
    }
}

/// The bounds of the family variable `name` (the raw "variables" array).
pub(crate) fn variable(vars: &[Value], name: &str) -> Check<Interval> {
    let v = vars
        .iter()
        .find(|v| v.get("name").and_then(Value::as_str) == Some(name));
    let v = v.ok_or_else(|| format!("variable '{}' has no bounds", clip(name)))?;
    Ok(Interval::new(
        bound(v.get("lo"), "lo")?,
        bound(v.get("hi"), "hi")?,
    ))
}

/// The closed box of the named variables (finite bounds only).
pub(crate) fn closed_box(vars: &[Value], names: &[String]) -> Check<(Vec<Q>, Vec<Q>)> {
    let (mut lo, mut hi) = (Vec::new(), Vec::new());
    for n in names {
        let iv = variable(vars, n)?;
        match (iv.lo, iv.hi) {
            (Bound::Open(a) | Bound::Closed(a), Bound::Open(b) | Bound::Closed(b)) if a < b => {
                lo.push(a);
                hi.push(b);
            }
            _ => return Err(format!("variable '{n}' needs finite bounds lo < hi")),
        }
    }
    Ok((lo, hi))
}

/// The proof's variables: distinct names of family variables.
pub(crate) fn proof_vars(p: &Value) -> Check<Vec<String>> {
    let names = p
        .get("vars")
        .and_then(Value::as_array)
        .ok_or("missing 'vars'")?;
    if names.is_empty() || names.len() > Limits::VARS {
        return Err(format!(
            "'vars': {} variables (need 1 to {})",
            names.len(),
            Limits::VARS
        ));
    }
    let names: Option<Vec<String>> = names
        .iter()
        .map(|n| n.as_str().map(str::to_string))
        .collect();
    let names = names.ok_or("'vars' must be strings")?;
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) {
            return Err(format!("'vars' lists '{}' twice", clip(n)));
        }
    }
    Ok(names)
}

//! Re-verification of factored proofs: each side's stored polynomial must
//! equal unit · Π factors exactly (recomputed here), and every factor's sign
//! is re-verified on its own: a Sturm factor (one variable) by the same
//! checks as a Sturm proof on that variable's interval as stated, a
//! Bernstein factor by its subdivision tree on the closed box of its
//! variables. The side's sign is then sign(unit) · Π factor signs, and the
//! minor is rebuilt from the two sides.

use crate::{Check, bernstein, check_side, closed_box, lift, rational, sign_of, str_at, variable};
use rotorproof_field::{OrderedField, Sign};
use rotorproof_multipoly::{MPoly, RatFunc, Var};
use serde_json::Value;

/// The keys an object may have; anything else is rejected.
fn only_keys(v: &Value, allowed: &[&str], what: &str) -> Check<()> {
    let obj = v
        .as_object()
        .ok_or_else(|| format!("{what}: not an object"))?;
    match obj.keys().find(|k| !allowed.contains(&k.as_str())) {
        Some(k) => Err(format!("{what}: unknown key '{k}'")),
        None => Ok(()),
    }
}

fn names(v: Option<&Value>, what: &str) -> Check<Vec<String>> {
    let arr = v
        .and_then(Value::as_array)
        .ok_or_else(|| format!("{what}: missing 'vars'"))?;
    let names: Option<Vec<String>> = arr.iter().map(|n| n.as_str().map(str::to_string)).collect();
    let names = names.ok_or_else(|| format!("{what}: 'vars' must be strings"))?;
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) {
            return Err(format!("{what}: variable '{n}' listed twice"));
        }
    }
    Ok(names)
}

/// One factor: its polynomial and its verified sign on the box.
fn factor(f: &Value, scope: &[String], vars: &[Value], what: &str) -> Check<(MPoly, Sign)> {
    match str_at(f, "method")
        .map_err(|e| format!("{what}: {e}"))?
        .as_str()
    {
        "sturm" => {
            only_keys(f, &["method", "var", "sample", "poly"], what)?;
            let var = str_at(f, "var").map_err(|e| format!("{what}: {e}"))?;
            if !scope.contains(&var) {
                return Err(format!(
                    "{what}: variable '{var}' is not among the proof's 'vars'"
                ));
            }
            let iv = variable(vars, &var)?;
            let sample = rational(
                f.get("sample")
                    .ok_or_else(|| format!("{what}: missing 'sample'"))?,
                "sample",
            )?;
            if !iv.contains(&sample) {
                return Err(format!(
                    "{what}: sample {sample} is outside the interval of '{var}'"
                ));
            }
            let (p, s) = check_side(f.get("poly"), what, &iv, &sample)?;
            Ok((lift(&p, &var), s))
        }
        "bernstein" => {
            only_keys(f, &["method", "vars", "poly"], what)?;
            let ns = names(f.get("vars"), what)?;
            if let Some(n) = ns.iter().find(|n| !scope.contains(n)) {
                return Err(format!(
                    "{what}: variable '{n}' is not among the proof's 'vars'"
                ));
            }
            let (lo, hi) = closed_box(vars, &ns)?;
            let vs: Vec<Var> = ns.iter().map(|n| Var::new(n)).collect();
            bernstein::check_side(f.get("poly"), what, &vs, &lo, &hi)
        }
        other => Err(format!("{what}: unknown factor method '{other}'")),
    }
}

/// One side: the stored polynomial, after checking it is the product of its
/// verified factors, and its sign.
fn side(v: Option<&Value>, what: &str, scope: &[String], vars: &[Value]) -> Check<(MPoly, Sign)> {
    let v = v.ok_or_else(|| format!("missing '{what}'"))?;
    only_keys(v, &["terms", "unit", "factors", "sign"], what)?;
    let vs: Vec<Var> = scope.iter().map(|n| Var::new(n)).collect();
    let p = bernstein::terms(v, &vs, what)?;
    let unit = rational(
        v.get("unit")
            .ok_or_else(|| format!("{what}: missing 'unit'"))?,
        what,
    )?;
    if unit.sign() == Sign::Zero {
        return Err(format!("{what}: the unit is zero"));
    }
    let fs = v
        .get("factors")
        .and_then(Value::as_array)
        .ok_or_else(|| format!("{what}: missing 'factors'"))?;
    let (mut product, mut sign) = (MPoly::constant(unit.clone()), unit.sign());
    for (i, f) in fs.iter().enumerate() {
        let (q, s) = factor(f, scope, vars, &format!("{what} factor {}", i + 1))?;
        product = &product * &q;
        sign = sign.times(s);
    }
    if product != p {
        return Err(format!(
            "{what}: unit · Π factors is not the stored polynomial"
        ));
    }
    if sign_of(&str_at(v, "sign")?)? != sign {
        return Err(format!(
            "{what}: stored sign differs from sign(unit) · Π factor signs"
        ));
    }
    Ok((p, sign))
}

/// Checks a `factored` proof of `minor`; returns the verified sign.
pub(crate) fn check_factored(minor: &str, p: &Value, vars: &[Value]) -> Check<Sign> {
    only_keys(
        p,
        &[
            "minor",
            "sign",
            "method",
            "vars",
            "numerator",
            "denominator",
        ],
        "factored proof",
    )?;
    let scope = names(p.get("vars"), "factored proof")?;
    let (n, sn) = side(p.get("numerator"), "numerator", &scope, vars)?;
    let (d, sd) = side(p.get("denominator"), "denominator", &scope, vars)?;
    let rebuilt = RatFunc::new(n, d).ok_or("zero denominator")?;
    if rebuilt.to_string() != minor {
        return Err(format!(
            "the stored polynomials give '{rebuilt}', not the minor '{minor}'"
        ));
    }
    Ok(sn.times(sd))
}

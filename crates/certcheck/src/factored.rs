//! Re-verification of factored proofs: each side's stored polynomial must
//! equal unit · Π factors exactly (recomputed here), and every factor's sign
//! is re-verified on its own: a Sturm factor (one variable) by the same
//! checks as a Sturm proof on that variable's interval as stated, a
//! Bernstein factor by its subdivision tree on the closed box of its
//! variables. The side's sign is then sign(unit) · Π factor signs, and the
//! minor is compared with the two sides as a rational function. Products are
//! charged to the certificate's work budget, so a hostile list of factors
//! ends as "too large", not as a long multiplication.

use crate::read::{closed_box, proof_vars, sign_of, str_at, variable};
use crate::strict::{Check, Limits, clip, object, rational};
use crate::sturm::{check_side, lift};
use crate::{bernstein, minor};
use rotorproof_field::{OrderedField, Sign};
use rotorproof_multipoly::{MPoly, Var};
use serde_json::Value;
use std::cell::Cell;

/// Factors of one side.
const FACTORS: usize = 64;

/// One factor: its polynomial and its verified sign on the box.
fn factor(
    f: &Value,
    scope: &[String],
    vars: &[Value],
    what: &str,
    budget: &Cell<u64>,
) -> Check<(MPoly, Sign)> {
    let method = str_at(f, "method").map_err(|e| format!("{what}: {e}"))?;
    match method.as_str() {
        "sturm" => {
            object(f, what, &["method", "var", "sample", "poly"])?;
            let var = str_at(f, "var").map_err(|e| format!("{what}: {e}"))?;
            if !scope.contains(&var) {
                return Err(format!(
                    "{what}: variable '{}' is not among the proof's 'vars'",
                    clip(&var)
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
            let (p, s) = check_side(f.get("poly"), what, &iv, &sample, budget)?;
            Ok((lift(&p, &var), s))
        }
        "bernstein" => {
            object(f, what, &["method", "vars", "poly"])?;
            let ns = proof_vars(f).map_err(|e| format!("{what}: {e}"))?;
            if let Some(n) = ns.iter().find(|n| !scope.contains(n)) {
                return Err(format!(
                    "{what}: variable '{}' is not among the proof's 'vars'",
                    clip(n)
                ));
            }
            let (lo, hi) = closed_box(vars, &ns)?;
            let vs: Vec<Var> = ns.iter().map(|n| Var::new(n)).collect();
            bernstein::check_side(f.get("poly"), what, &vs, &lo, &hi, budget)
        }
        other => Err(format!("{what}: unknown factor method '{}'", clip(other))),
    }
}

/// `a · b`, charged terms(a) · terms(b) work units.
fn times(a: &MPoly, b: &MPoly, budget: &Cell<u64>) -> Check<MPoly> {
    let cost = (a.terms().len() as u64).max(1) * (b.terms().len() as u64).max(1);
    budget.set(
        budget
            .get()
            .checked_sub(cost)
            .ok_or("certificate too large: the work limit is exhausted")?,
    );
    let p = a * b;
    if p.terms().len() > Limits::TERMS {
        return Err(format!(
            "product of factors too large (more than {} terms)",
            Limits::TERMS
        ));
    }
    Ok(p)
}

/// One side: the stored polynomial, after checking it is the product of its
/// verified factors, and its sign.
fn side(
    v: Option<&Value>,
    what: &str,
    scope: &[String],
    vars: &[Value],
    budget: &Cell<u64>,
) -> Check<(MPoly, Sign)> {
    let v = v.ok_or_else(|| format!("missing '{what}'"))?;
    object(v, what, &["terms", "unit", "factors", "sign"])?;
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
    if fs.len() > FACTORS {
        return Err(format!(
            "{what}: too many factors ({}, limit {FACTORS})",
            fs.len()
        ));
    }
    let (mut product, mut sign) = (MPoly::constant(unit.clone()), unit.sign());
    for (i, f) in fs.iter().enumerate() {
        let (q, s) = factor(f, scope, vars, &format!("{what} factor {}", i + 1), budget)?;
        product = times(&product, &q, budget)?;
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
pub(crate) fn check_factored(
    minor: &str,
    p: &Value,
    vars: &[Value],
    budget: &Cell<u64>,
) -> Check<Sign> {
    object(
        p,
        "factored proof",
        &[
            "minor",
            "sign",
            "method",
            "vars",
            "numerator",
            "denominator",
        ],
    )?;
    let scope = proof_vars(p).map_err(|e| format!("factored proof: {e}"))?;
    let (n, sn) = side(p.get("numerator"), "numerator", &scope, vars, budget)?;
    let (d, sd) = side(p.get("denominator"), "denominator", &scope, vars, budget)?;
    minor::check_is(minor, &n, &d)?;
    Ok(sn.times(sd))
}

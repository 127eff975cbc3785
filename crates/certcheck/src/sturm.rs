//! Re-verification of Sturm proofs (one variable): each side's square-free
//! part and Sturm sequence are recomputed, its roots in the interval recounted
//! (0) and its sign re-evaluated at the sample.

use crate::minor;
use crate::read::{poly, sign_of, str_at, variable};
use crate::strict::{Check, Limits, object, rational, small_uint};
use rotorproof_field::{Q, Sign};
use rotorproof_multipoly::{MPoly, Monomial, Var};
use rotorproof_poly::{Interval, Poly, count_real_roots, sign_at, sturm_sequence};
use serde_json::Value;
use std::cell::Cell;

/// `Σ c_i v^i` as a multivariate polynomial.
pub(crate) fn lift(p: &Poly<Q>, v: &str) -> MPoly {
    MPoly::from_terms(
        p.coeffs()
            .iter()
            .enumerate()
            .map(|(i, c)| (Monomial::power(Var::new(v), i as u32), c.clone())),
    )
}

pub(crate) fn check_sturm(
    minor: &str,
    p: &Value,
    vars: &[Value],
    budget: &Cell<u64>,
) -> Check<Sign> {
    object(
        p,
        "proof",
        &[
            "minor",
            "sign",
            "method",
            "var",
            "sample",
            "numerator",
            "denominator",
        ],
    )?;
    let var = str_at(p, "var")?;
    let iv = variable(vars, &var)?;
    let sample = rational(p.get("sample").ok_or("missing 'sample'")?, "sample")?;
    if !iv.contains(&sample) {
        return Err(format!("sample {sample} is outside the interval"));
    }
    let n = check_side(p.get("numerator"), "numerator", &iv, &sample, budget)?;
    let d = check_side(p.get("denominator"), "denominator", &iv, &sample, budget)?;
    minor::check_is(minor, &lift(&n.0, &var), &lift(&d.0, &var))?;
    Ok(n.1.times(d.1))
}

/// One side's polynomial and its verified sign on the interval.
pub(crate) fn check_side(
    v: Option<&Value>,
    what: &str,
    iv: &Interval,
    sample: &Q,
    budget: &Cell<u64>,
) -> Check<(Poly<Q>, Sign)> {
    let v = v.ok_or_else(|| format!("missing '{what}'"))?;
    object(
        v,
        what,
        &["coeffs", "square_free", "sturm", "roots", "sign"],
    )?;
    let p = poly(v.get("coeffs"), what)?;
    if p.is_zero() {
        return Err(format!("{what} is zero"));
    }
    let cost = (p.coeffs().len() as u64).pow(2);
    budget.set(
        budget
            .get()
            .checked_sub(cost)
            .ok_or("certificate too large: the work limit is exhausted")?,
    );
    let sq = p.square_free_part();
    if poly(v.get("square_free"), what)? != sq {
        return Err(format!(
            "{what}: stored square-free part is not the square-free part of the polynomial"
        ));
    }
    let arr = v
        .get("sturm")
        .and_then(Value::as_array)
        .ok_or_else(|| format!("{what}: missing 'sturm'"))?;
    if arr.len() as u64 > Limits::DEGREE + 1 {
        return Err(format!("{what}: Sturm sequence too long"));
    }
    let stored: Check<Vec<Poly<Q>>> = arr.iter().map(|x| poly(Some(x), what)).collect();
    if stored? != sturm_sequence(&sq) {
        return Err(format!(
            "{what}: stored Sturm sequence is not the Sturm sequence of the square-free part"
        ));
    }
    let roots = count_real_roots(&p, iv).ok_or_else(|| format!("{what} is zero"))?;
    let stored_roots = small_uint(
        v.get("roots")
            .ok_or_else(|| format!("{what}: missing 'roots'"))?,
        Limits::DEGREE,
        what,
    )?;
    if roots != 0 || stored_roots != 0 {
        return Err(format!(
            "{what}: {roots} real roots in the interval (certificate says {stored_roots})"
        ));
    }
    let s = sign_at(&p, sample);
    if sign_of(&str_at(v, "sign")?)? != s {
        return Err(format!(
            "{what}: stored sign differs from the sign at the sample"
        ));
    }
    Ok((p, s))
}

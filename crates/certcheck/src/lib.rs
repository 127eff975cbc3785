//! The independent certificate checker (issue #5): reads a
//! `rotorproof-certificate/1` JSON value and re-verifies every claim from
//! the stored data alone, recomputing with the exact arithmetic crates
//! (field, poly, multipoly) and nothing else of rotorproof. For each Sturm
//! proof it rebuilds the minor from the stored numerator and denominator and
//! compares it with the stated minor, recomputes the square-free part and
//! the Sturm sequence and compares them with the stored ones, recounts the
//! distinct roots in the stated interval (must be 0), re-evaluates the signs
//! at the sample point (which must lie in the interval) and checks that the
//! signs spell the stated pattern. A family may name radical variables
//! (r2 standing for √2): their bounds must be closed and enclose the root
//! (0 < lo, lo² < 2 < hi²), so a sign proved on the box holds at the root.
//!
//! Invariants: `Ok` only when every claim re-verifies; any malformed or
//! inconsistent field is a one-line reason naming where it is. It never
//! panics on input.
//!
//! It deliberately does not know how the minors were derived (dynamics,
//! interactor): it certifies claims about the stored polynomials; binding
//! them to a model is the job of re-proving in CI.

mod bernstein;
mod factored;

use rotorproof_field::{OrderedField, Q, Sign};
use rotorproof_multipoly::{MPoly, Monomial, RatFunc, Var};
use rotorproof_poly::{count_real_roots, sign_at, sturm_sequence, Bound, Interval, Poly};
use serde_json::Value;

/// The only format this checker knows.
pub const FORMAT: &str = "rotorproof-certificate/1";

type Check<T> = Result<T, String>;

/// Re-verifies `cert`; `Err` carries the first reason it is invalid.
pub fn check(cert: &Value) -> Check<Summary> {
    let format = cert.get("format").and_then(Value::as_str).ok_or("missing 'format'")?;
    if format != FORMAT {
        return Err(format!("unknown format '{format}' (expected {FORMAT})"));
    }
    let fams = cert.get("families").and_then(Value::as_array).ok_or("missing 'families' array")?;
    if fams.is_empty() {
        return Err("'families' is empty: nothing is certified".into());
    }
    let mut summary = Summary::default();
    for (i, f) in fams.iter().enumerate() {
        let pattern = check_family(f).map_err(|e| format!("families[{i}]: {e}"))?;
        let failed = failed_rotors(f).map_err(|e| format!("families[{i}]: {e}"))?;
        let name = str_at(f, "name").unwrap_or_default();
        let name = match failed {
            Some(r) if r.is_empty() => format!("{name} [no failure]"),
            Some(r) => format!("{name} [failed {}]", r.iter().map(u64::to_string).collect::<Vec<_>>().join(",")),
            None => name,
        };
        summary.families.push((name, pattern));
    }
    Ok(summary)
}

/// The families and the patterns that re-verified.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct Summary {
    pub families: Vec<(String, String)>,
}

fn str_at(v: &Value, key: &str) -> Check<String> {
    v.get(key).and_then(Value::as_str).map(str::to_string).ok_or_else(|| format!("missing string '{key}'"))
}

fn rational(v: &Value, what: &str) -> Check<Q> {
    let s = v.as_str().ok_or_else(|| format!("{what}: not a string"))?;
    Q::parse(s).map_err(|e| format!("{what}: {e}"))
}

fn poly(v: Option<&Value>, what: &str) -> Check<Poly<Q>> {
    let arr = v.and_then(Value::as_array).ok_or_else(|| format!("{what}: not an array"))?;
    let cs: Check<Vec<Q>> = arr.iter().map(|c| rational(c, what)).collect();
    Ok(Poly::from_coeffs(cs?))
}

fn bound(v: Option<&Value>, what: &str) -> Check<Bound> {
    let v = v.ok_or_else(|| format!("{what}: missing"))?;
    match v.as_str() {
        Some("-inf") => return Ok(Bound::NegInf),
        Some("+inf") => return Ok(Bound::PosInf),
        _ => {}
    }
    if let Some(x) = v.get("open") {
        return Ok(Bound::Open(rational(x, what)?));
    }
    if let Some(x) = v.get("closed") {
        return Ok(Bound::Closed(rational(x, what)?));
    }
    Err(format!("{what}: not a bound"))
}

fn variable(vars: &[Value], name: &str) -> Check<Interval> {
    let v = vars.iter().find(|v| v.get("name").and_then(Value::as_str) == Some(name));
    let v = v.ok_or_else(|| format!("variable '{name}' has no bounds"))?;
    Ok(Interval::new(bound(v.get("lo"), "lo")?, bound(v.get("hi"), "hi")?))
}

fn sign_of(s: &str) -> Check<Sign> {
    match s {
        "+" => Ok(Sign::Positive),
        "-" => Ok(Sign::Negative),
        other => Err(format!("sign '{other}' is not + or -")),
    }
}

/// Returns the pattern that re-verified.
fn check_family(f: &Value) -> Check<String> {
    let vars = f.get("variables").and_then(Value::as_array).ok_or("missing 'variables'")?;
    let minors = f.get("minors").and_then(Value::as_array).ok_or("missing 'minors'")?;
    let proofs = f.get("proofs").and_then(Value::as_array).ok_or("missing 'proofs'")?;
    let pattern = str_at(f, "pattern")?;
    if proofs.len() != minors.len() || pattern.chars().count() != minors.len() {
        return Err(format!("{} minors, {} proofs, pattern '{pattern}'", minors.len(), proofs.len()));
    }
    check_radicals(f, vars)?;
    let mut proved = String::new();
    for (k, (m, p)) in minors.iter().zip(proofs).enumerate() {
        let m = m.as_str().ok_or("a minor is not a string")?;
        let s = check_proof(m, p, vars).map_err(|e| format!("minor {}: {e}", k + 1))?;
        proved.push(s.symbol());
    }
    if proved != pattern {
        return Err(format!("the proofs give '{proved}', the certificate states '{pattern}'"));
    }
    Ok(pattern)
}

/// "failed" (optional): the failed rotors, numbered from 1.
fn failed_rotors(f: &Value) -> Check<Option<Vec<u64>>> {
    let Some(v) = f.get("failed") else { return Ok(None) };
    let arr = v.as_array().ok_or("'failed' is not an array")?;
    let r: Option<Vec<u64>> = arr.iter().map(|x| x.as_u64().filter(|&j| j >= 1)).collect();
    r.map(Some).ok_or_else(|| "'failed' must hold rotor numbers from 1".into())
}

/// Each radical variable (optional "radicals": [{ "var", "square" }]) must
/// have closed bounds 0 < lo, lo² < square < hi²: then its square root lies in
/// the box and every sign proved on the box holds there.
fn check_radicals(f: &Value, vars: &[Value]) -> Check<()> {
    let Some(rs) = f.get("radicals") else { return Ok(()) };
    let rs = rs.as_array().ok_or("'radicals' is not an array")?;
    for r in rs {
        let name = str_at(r, "var")?;
        let sq = rational(r.get("square").ok_or("a radical lacks 'square'")?, "square")?;
        let iv = variable(vars, &name)?;
        let (Bound::Closed(lo), Bound::Closed(hi)) = (&iv.lo, &iv.hi) else {
            return Err(format!("radical '{name}' needs closed bounds"));
        };
        let inside = lo.is_positive() && (lo * lo) < sq && sq < (hi * hi);
        if !inside {
            return Err(format!("the bounds [{lo}, {hi}] of '{name}' do not enclose the square root of {sq}"));
        }
    }
    Ok(())
}

fn check_proof(minor: &str, p: &Value, vars: &[Value]) -> Check<Sign> {
    let claimed = sign_of(&str_at(p, "sign")?)?;
    let got = match str_at(p, "method")?.as_str() {
        "constant" => check_constant(minor, p)?,
        "sturm" => check_sturm(minor, p, vars)?,
        "bernstein" => check_bernstein(minor, p, vars)?,
        "factored" => factored::check_factored(minor, p, vars)?,
        other => return Err(format!("unknown method '{other}'")),
    };
    if got != claimed {
        return Err(format!("claimed sign {} but the data give {}", claimed.symbol(), got.symbol()));
    }
    Ok(got)
}

fn check_constant(minor: &str, p: &Value) -> Check<Sign> {
    let c = rational(p.get("value").ok_or("missing 'value'")?, "value")?;
    if RatFunc::constant(c.clone()).to_string() != minor {
        return Err(format!("value {c} is not the minor '{minor}'"));
    }
    Ok(c.sign())
}

/// `Σ c_i v^i` as a multivariate polynomial.
fn lift(p: &Poly<Q>, v: &str) -> MPoly {
    MPoly::from_terms(p.coeffs().iter().enumerate().map(|(i, c)| (Monomial::power(Var::new(v), i as u32), c.clone())))
}

fn check_sturm(minor: &str, p: &Value, vars: &[Value]) -> Check<Sign> {
    let var = str_at(p, "var")?;
    let iv = variable(vars, &var)?;
    let sample = rational(p.get("sample").ok_or("missing 'sample'")?, "sample")?;
    if !iv.contains(&sample) {
        return Err(format!("sample {sample} is outside the interval"));
    }
    let n = check_side(p.get("numerator"), "numerator", &iv, &sample)?;
    let d = check_side(p.get("denominator"), "denominator", &iv, &sample)?;
    let rebuilt = RatFunc::new(lift(&n.0, &var), lift(&d.0, &var)).ok_or("zero denominator")?;
    if rebuilt.to_string() != minor {
        return Err(format!("the stored polynomials give '{rebuilt}', not the minor '{minor}'"));
    }
    Ok(n.1.times(d.1))
}

/// One side's polynomial and its verified sign on the interval.
fn check_side(v: Option<&Value>, what: &str, iv: &Interval, sample: &Q) -> Check<(Poly<Q>, Sign)> {
    let v = v.ok_or_else(|| format!("missing '{what}'"))?;
    let p = poly(v.get("coeffs"), what)?;
    if p.is_zero() {
        return Err(format!("{what} is zero"));
    }
    let sq = p.square_free_part();
    if poly(v.get("square_free"), what)? != sq {
        return Err(format!("{what}: stored square-free part is not the square-free part of the polynomial"));
    }
    let arr = v.get("sturm").and_then(Value::as_array).ok_or_else(|| format!("{what}: missing 'sturm'"))?;
    let stored: Check<Vec<Poly<Q>>> = arr.iter().map(|x| poly(Some(x), what)).collect();
    if stored? != sturm_sequence(&sq) {
        return Err(format!("{what}: stored Sturm sequence is not the Sturm sequence of the square-free part"));
    }
    let roots = count_real_roots(&p, iv).ok_or_else(|| format!("{what} is zero"))?;
    let stored_roots = v.get("roots").and_then(Value::as_u64).ok_or_else(|| format!("{what}: missing 'roots'"))?;
    if roots != 0 || stored_roots != 0 {
        return Err(format!("{what}: {roots} real roots in the interval (certificate says {stored_roots})"));
    }
    let s = sign_at(&p, sample);
    if sign_of(&str_at(v, "sign")?)? != s {
        return Err(format!("{what}: stored sign differs from the sign at the sample"));
    }
    Ok((p, s))
}


/// The closed box of the named variables (finite bounds only).
fn closed_box(vars: &[Value], names: &[String]) -> Check<(Vec<Q>, Vec<Q>)> {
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

fn check_bernstein(minor: &str, p: &Value, vars: &[Value]) -> Check<Sign> {
    let names = p.get("vars").and_then(Value::as_array).ok_or("missing 'vars'")?;
    let names: Option<Vec<String>> = names.iter().map(|n| n.as_str().map(str::to_string)).collect();
    let names = names.ok_or("'vars' must be strings")?;
    let (lo, hi) = closed_box(vars, &names)?;
    let vs: Vec<Var> = names.iter().map(|n| Var::new(n)).collect();
    let (n, sn) = bernstein::check_side(p.get("numerator"), "numerator", &vs, &lo, &hi)?;
    let (d, sd) = bernstein::check_side(p.get("denominator"), "denominator", &vs, &lo, &hi)?;
    let rebuilt = RatFunc::new(n, d).ok_or("zero denominator")?;
    if rebuilt.to_string() != minor {
        return Err(format!("the stored polynomials give '{rebuilt}', not the minor '{minor}'"));
    }
    Ok(sn.times(sd))
}

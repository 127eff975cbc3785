//! Strict reading of the certificate's JSON: every object may hold only the
//! keys the format names, every number is a short exact rational in the
//! plain form the writer uses, and the sizes that drive the checking time
//! are bounded ([`Limits`]), so a hostile certificate is rejected in bounded
//! time instead of exhausting memory or time.

use rotorproof_field::Q;
use serde_json::{Map, Value};

/// A check's result: the reason it failed, naming where.
pub(crate) type Check<T> = Result<T, String>;

/// The documented limits (docs/certificates.md). A certificate beyond
/// them is invalid ("… too large"), never a crash or a hang.
pub struct Limits;

impl Limits {
    /// Characters of one rational ("-123/456").
    pub const NUMBER_CHARS: usize = 400;
    /// Degree of a polynomial in any one variable (Sturm and Bernstein).
    pub const DEGREE: u64 = 48;
    /// Variables of one Bernstein proof, and of one family.
    pub const VARS: usize = 12;
    /// Terms of one Bernstein polynomial.
    pub const TERMS: usize = 4096;
    /// Bernstein coefficients per leaf, Π (n_i + 1).
    pub const COEFFS: u64 = 100_000;
    /// Depth of a Bernstein tree and its number of leaves.
    pub const DEPTH: usize = 40;
    pub const LEAVES: usize = 4096;
    /// Work units for the whole certificate: a Bernstein leaf costs its
    /// coefficients × terms, a Sturm side (degree + 1)². The largest shipped
    /// certificate uses about a tenth of it; at the limit a check takes
    /// seconds (a degree-48 leaf costs ~2400 units, ~40 ms).
    pub const WORK: u64 = 300_000;
    /// Families of one certificate, and rotors of the failure geometry.
    pub const FAMILIES: usize = 4096;
    pub const ROTORS: usize = 16;
}

/// The object at `v`, with every key among `allowed`.
pub(crate) fn object<'a>(
    v: &'a Value,
    what: &str,
    allowed: &[&str],
) -> Check<&'a Map<String, Value>> {
    let m = v
        .as_object()
        .ok_or_else(|| format!("{what}: not an object"))?;
    if let Some(k) = m.keys().find(|k| !allowed.contains(&k.as_str())) {
        return Err(format!("{what}: unknown key '{}'", clip(k)));
    }
    Ok(m)
}

/// At most ~60 characters of an offending value.
pub(crate) fn clip(s: &str) -> String {
    if s.chars().count() <= 60 {
        s.to_string()
    } else {
        format!("{}…", s.chars().take(60).collect::<String>())
    }
}

pub(crate) fn field<'a>(m: &'a Map<String, Value>, key: &str, what: &str) -> Check<&'a Value> {
    m.get(key).ok_or_else(|| format!("{what}: missing '{key}'"))
}

pub(crate) fn string<'a>(m: &'a Map<String, Value>, key: &str, what: &str) -> Check<&'a str> {
    field(m, key, what)?
        .as_str()
        .ok_or_else(|| format!("{what}.{key}: not a string"))
}

pub(crate) fn array<'a>(m: &'a Map<String, Value>, key: &str, what: &str) -> Check<&'a Vec<Value>> {
    field(m, key, what)?
        .as_array()
        .ok_or_else(|| format!("{what}.{key}: not an array"))
}

pub(crate) fn boolean(m: &Map<String, Value>, key: &str, what: &str) -> Check<bool> {
    field(m, key, what)?
        .as_bool()
        .ok_or_else(|| format!("{what}.{key}: not true or false"))
}

/// A non-negative integer no larger than `max`.
pub(crate) fn small_uint(v: &Value, max: u64, what: &str) -> Check<u64> {
    let n = v
        .as_u64()
        .ok_or_else(|| format!("{what}: not a non-negative integer"))?;
    if n > max {
        return Err(format!("{what}: {n} is too large (limit {max})"));
    }
    Ok(n)
}

/// An exact rational written as the writer writes it: `-?digits(/digits)?`,
/// at most [`Limits::NUMBER_CHARS`] characters (no exponent form, which
/// would let a short string stand for a huge number).
pub(crate) fn rational(v: &Value, what: &str) -> Check<Q> {
    let s = v.as_str().ok_or_else(|| format!("{what}: not a string"))?;
    if s.len() > Limits::NUMBER_CHARS {
        return Err(format!(
            "{what}: number too large ({} characters, limit {})",
            s.len(),
            Limits::NUMBER_CHARS
        ));
    }
    let digits = |t: &str| !t.is_empty() && t.bytes().all(|b| b.is_ascii_digit());
    let body = s.strip_prefix('-').unwrap_or(s);
    let plain = match body.split_once('/') {
        Some((n, d)) => digits(n) && digits(d),
        None => digits(body),
    };
    if !plain {
        return Err(format!(
            "{what}: '{}' is not an exact rational like -3/4",
            clip(s)
        ));
    }
    Q::parse(s).map_err(|e| format!("{what}: {}", clip(&e.to_string())))
}

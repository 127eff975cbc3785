//! Exact numbers in and out of PX4's decimal text.

use num_bigint::BigInt;
use num_traits::{One, Zero};
use rotorproof_field::{NumberLimits, OrderedField, Q, Q23, quote};

/// Decimal places of an exported value that is not a short decimal (PX4 stores float32,
/// about 7 significant digits; nine places keep the annotation check meaningful).
pub(crate) const PLACES: u32 = 9;

fn pow10(k: u32) -> BigInt {
    num_traits::pow(BigInt::from(10), k as usize)
}

/// A decimal value as PX4 writes it ("0.43", "-1", "1.5e-3"), exactly; fractions are refused
/// (PX4 stores floats, its files hold decimals).
pub(crate) fn decimal(text: &str) -> Result<Q, String> {
    if text.contains('/') {
        return Err(format!(
            "{} is not a decimal number (PX4 files hold decimals)",
            quote(text)
        ));
    }
    Q::parse_within(text, &NumberLimits::INPUT).map_err(|e| e.to_string())
}

/// Half a unit in the last place of a decimal's text: the precision it was printed with.
pub(crate) fn half_ulp(text: &str) -> Q {
    let t = text.trim();
    let (mantissa, exp) = match t.find(['e', 'E']) {
        Some(i) => (&t[..i], t[i + 1..].parse::<i64>().unwrap_or(0)),
        None => (t, 0),
    };
    let places = mantissa.split_once('.').map_or(0, |(_, f)| f.len()) as i64;
    let e = exp - places;
    let ulp = if e >= 0 {
        Q::from_big(pow10(e as u32).into())
    } else {
        Q::new(1, pow10(e.unsigned_abs() as u32))
    };
    ulp / Q::from(2)
}

/// ⌊v⌋ exactly, by bisection between bounds from the coordinates (no double involved).
fn floor(v: &Q23) -> BigInt {
    let c = v.coords();
    let bound =
        c[0].abs() + c[1].abs() * Q::from(2) + c[2].abs() * Q::from(2) + c[3].abs() * Q::from(3);
    let m = bound.floor() + BigInt::one();
    let (mut lo, mut hi) = (-m.clone(), m + BigInt::one()); // lo ≤ v < hi
    while &hi - &lo > BigInt::one() {
        let mid: BigInt = (&lo + &hi) >> 1;
        if Q23::from(Q::from_big(mid.clone().into())) <= *v {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// `v` rounded (half away from zero) to `places` decimal places, all places written.
pub(crate) fn rounded(v: &Q23, places: u32) -> String {
    let scaled = v.clone() * Q23::from(Q::from_big(pow10(places).into()));
    let neg = scaled.is_negative();
    let mag = if neg { -scaled } else { scaled };
    let f = floor(&mag);
    let frac = mag - Q23::from(Q::from_big(f.clone().into()));
    let r = if frac >= Q23::from(Q::new(1, 2)) {
        f + BigInt::one()
    } else {
        f
    };
    let digits = r.to_string();
    let width = places as usize + 1;
    let padded = format!("{digits:0>width$}");
    let (int, fr) = padded.split_at(padded.len() - places as usize);
    let sign = if neg && !r.is_zero() { "-" } else { "" };
    if places == 0 {
        format!("{sign}{int}")
    } else {
        format!("{sign}{int}.{fr}")
    }
}

/// The short decimal text of `v` when it has one (rational, at most [`PLACES`] decimal
/// places, at most 24 characters): PX4 then gets the exact value and needs no annotation.
pub(crate) fn short_decimal(v: &Q23) -> Option<String> {
    let q = v.to_q()?;
    let scaled = q.clone() * Q::from_big(pow10(PLACES).into());
    if !scaled.is_integer() {
        return None;
    }
    let text = q.to_decimal_string();
    (text.len() <= 24).then_some(text)
}

/// Whether `exact` lies within the printed precision of `text`'s value.
pub(crate) fn within_precision(exact: &Q23, printed: &Q, text: &str) -> bool {
    let diff = (exact.clone() - Q23::from(printed.clone())).abs();
    diff <= Q23::from(half_ulp(text))
}

//! The texts of request values read into the engine's types: exact numbers, doubles
//! read exactly first, degree ranges, inertias, rotor patterns, the failure policies,
//! and the vocabulary the requests are written in ([`Q`], [`Scheme`], [`Law`]). Each
//! error is one line saying what the text should be; the caller names the field.

use crate::{DegRange, PolicyRequest, default_reverse_fraction};
use rotorproof_failures::Policy;
use rotorproof_field::{NumberLimits, OrderedField};

pub use rotorproof_codegen::robust::Law;
pub use rotorproof_codegen::{SCHEMES, Scheme};
pub use rotorproof_field::{Q, quote};

/// A number's exact value, its text within [`NumberLimits::INPUT`].
pub fn exact(s: &str) -> Result<Q, String> {
    Q::parse_within(s, &NumberLimits::INPUT).map_err(|e| e.to_string())
}

/// A number as a double (exact text first, so "1e400" is refused, not infinite).
pub fn real(s: &str) -> Result<f64, String> {
    Ok(exact(s)?.to_f64())
}

/// A positive exact number.
pub fn positive_exact(s: &str) -> Result<Q, String> {
    let q = exact(s)?;
    if q.is_positive() {
        Ok(q)
    } else {
        Err(format!("must be positive (got {q})"))
    }
}

/// A positive double.
pub fn positive_real(s: &str) -> Result<f64, String> {
    let t = real(s)?;
    if t > 0.0 {
        Ok(t)
    } else {
        Err(format!("must be positive (got {})", quote(s)))
    }
}

/// A double ≥ 0 (an adaptation gain).
pub fn gain(s: &str) -> Result<f64, String> {
    let g = real(s)?;
    if g >= 0.0 {
        Ok(g)
    } else {
        Err(format!("{} is not a non-negative number", quote(s)))
    }
}

/// An exact number in [0, 1].
pub fn unit_fraction(s: &str) -> Result<Q, String> {
    let q = exact(s)?;
    if q.is_negative() || q > Q::from(1) {
        Err(format!("must lie in [0, 1] (got {q})"))
    } else {
        Ok(q)
    }
}

/// A reference-model pole: a positive exact number.
pub fn pole(s: &str) -> Result<Q, String> {
    let q = exact(s)?;
    if q.is_positive() {
        Ok(q)
    } else {
        Err(format!(
            "{} is not a positive exact number (e.g. 3 or 5/2)",
            quote(s)
        ))
    }
}

/// "LO,HI" with LO ≤ HI, exact decimals or fractions.
pub fn pair(s: &str) -> Result<(Q, Q), String> {
    let (lo, hi) = s
        .split_once(',')
        .ok_or_else(|| format!("{} is not LO,HI", quote(s)))?;
    let (lo, hi) = (exact(lo.trim())?, exact(hi.trim())?);
    if lo > hi {
        return Err(format!("need LO <= HI (got {})", quote(s)));
    }
    Ok((lo, hi))
}

/// "LO,HI" (closed) or "(LO,HI)" (open, LO < HI), degrees in (−180, 180).
pub fn deg_range(s: &str) -> Result<DegRange, String> {
    let t = s.trim();
    let inner = t.strip_prefix('(').and_then(|x| x.strip_suffix(')'));
    let (lo, hi) = pair(inner.unwrap_or(t))?;
    let open = inner.is_some();
    if lo <= Q::from(-180) || hi >= Q::from(180) || (open && lo == hi) {
        return Err(format!(
            "need -180 < LO <= HI < 180, LO < HI when open (got {})",
            quote(s)
        ));
    }
    Ok((lo, open, hi, open))
}

/// "LO,HI": closed bounds in degrees, −180 < LO ≤ HI < 180.
pub fn theta(s: &str) -> Result<(Q, Q), String> {
    let (lo, hi) = s
        .split_once(',')
        .ok_or_else(|| format!("{} is not LO,HI in degrees", quote(s)))?;
    let (lo, hi) = (exact(lo.trim())?, exact(hi.trim())?);
    if lo > hi || lo <= Q::from(-180) || hi >= Q::from(180) {
        return Err(format!("need -180 < LO <= HI < 180 (got {})", quote(s)));
    }
    Ok((lo, hi))
}

/// "JX,JY,JZ": three positive exact numbers.
pub fn inertia(s: &str) -> Result<[Q; 3], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let [a, b, c] = parts[..] else {
        return Err(format!("{} is not JX,JY,JZ (three numbers)", quote(s)));
    };
    let entry = |t: &str, name: &str| positive_exact(t).map_err(|e| format!("{name} {e}"));
    Ok([entry(a, "J_x")?, entry(b, "J_y")?, entry(c, "J_z")?])
}

/// Rotor patterns: "{},{1},{1,4}" (rotors from 1).
pub fn patterns(s: &str) -> Result<Vec<Vec<usize>>, String> {
    rotorproof_codegen::parse_patterns(s)
}

/// "1,2.5" → [1.0, 2.5]; each a positive frequency in rad/s (empty: no basis).
pub fn basis(s: &str) -> Result<Vec<f64>, String> {
    s.split(',')
        .map(str::trim)
        .filter(|t| !t.is_empty())
        .map(|t| {
            let w = real(t)?;
            if w > 0.0 {
                Ok(w)
            } else {
                Err(format!("{} is not a positive frequency in rad/s", quote(t)))
            }
        })
        .collect()
}

/// `px4-stop-opposite`, or `px4-reverse-opposite` with an optional `:FRAC` in (0, 1].
pub fn policy(s: &str) -> Result<PolicyRequest, String> {
    let (name, fraction) = s.split_once(':').map_or((s, None), |(n, f)| (n, Some(f)));
    let wanted = || {
        format!(
            "expected {}[:FRAC] (got {})",
            crate::POLICIES.join(" or "),
            quote(s)
        )
    };
    match (name, fraction) {
        ("px4-stop-opposite", None) => Ok(PolicyRequest {
            policy: Policy::StopOpposite,
            default_fraction: false,
        }),
        ("px4-reverse-opposite", f) => {
            let fraction = match f {
                Some(f) => exact(f)?,
                None => default_reverse_fraction(),
            };
            if !fraction.is_positive() || fraction > Q::from(1) {
                return Err(format!("FRAC must lie in (0, 1] (got {fraction})"));
            }
            Ok(PolicyRequest {
                policy: Policy::ReverseOpposite { fraction },
                default_fraction: f.is_none(),
            })
        }
        _ => Err(wanted()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_are_exact_and_bounded() {
        assert_eq!(pair("1/3, 1/2"), Ok((Q::new(1, 3), Q::new(1, 2))));
        assert!(pair("1/2,1/3").is_err());
        assert_eq!(
            deg_range("(-90,90)"),
            Ok((Q::from(-90), true, Q::from(90), true))
        );
        assert!(deg_range("(10,10)").is_err());
        assert_eq!(
            deg_range("10,10"),
            Ok((Q::from(10), false, Q::from(10), false))
        );
        assert!(deg_range("-180,0").is_err());
        assert!(theta("-170,180").is_err());
        assert!(unit_fraction("1").is_ok() && unit_fraction("1001/1000").is_err());
    }

    #[test]
    fn doubles_are_read_exactly_first() {
        assert!(real("1e400").is_err());
        assert_eq!(positive_real("0.001"), Ok(0.001));
        assert!(positive_real("0").is_err() && gain("-1").is_err());
        assert_eq!(basis("1, 2.5,"), Ok(vec![1.0, 2.5]));
        assert!(basis("1,0").is_err());
    }

    #[test]
    fn inertia_names_the_bad_entry() {
        let e = inertia("1,0,1").unwrap_err();
        assert!(e.starts_with("J_y "), "{e}");
        assert!(inertia("1,1").is_err());
    }

    #[test]
    fn a_reverse_fraction_lies_in_the_unit_interval() {
        assert!(policy("px4-reverse-opposite:0").is_err());
        let p = policy("px4-reverse-opposite").unwrap();
        assert!(p.default_fraction);
        assert!(policy("px4-stop-opposite:1/2").is_err());
    }
}

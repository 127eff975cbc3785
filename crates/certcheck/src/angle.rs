//! The checker's own angle map, written independently of the prover's: a
//! family stating α ∈ ⟨lo°, hi°⟩ must prove its signs on a t-interval that
//! contains the image t = tan(α/2) of the whole stated range (openness
//! respected). t is increasing on (−180°, 180°), so it suffices to compare
//! each stated t bound with tan(lo/2) and tan(hi/2) exactly.
//!
//! tan(α/2) is 0 at 0° and ±1 at ±90°; otherwise it is enclosed in a
//! rational interval: π from Machin's formula π = 16·atan(1/5) − 4·atan(1/239)
//! (alternating series, so partial sums of even and odd length bracket it),
//! x = |α|·π/360 ∈ (0, π/2), and sin x, cos x from Taylor partial sums (for
//! 0 < x < √6 the tails alternate with decreasing terms from the second
//! term of cos on, so consecutive partial sums bracket the value). A
//! comparison is decided only when the rational bound lies strictly outside
//! the enclosure; the enclosure is refined a few times, and if it still does
//! not separate them the bound is reported as undecidable (invalid).

use rotorproof_field::{Field, OrderedField, Q};
use rotorproof_poly::Bound;
use std::cmp::Ordering;
use std::sync::Mutex;

/// (series terms, decimal digits of the outward rounding) per refinement.
const LEVELS: [(i64, u32); 4] = [(8, 12), (16, 24), (32, 48), (64, 96)];

/// Σ_{k ≤ n} (−1)^k x^{2k+1}/(2k+1), the atan series (0 < x < 1: an upper
/// bound for even n, a lower one for odd n).
fn atan_sum(x: &Q, n: i64) -> Q {
    let x2 = x.clone() * x.clone();
    let (mut power, mut sum) = (x.clone(), Q::from(0));
    for k in 0..=n {
        let term = power.clone() / Q::from(2 * k + 1);
        sum = if k % 2 == 0 { sum + term } else { sum - term };
        power = power * x2.clone();
    }
    sum
}

/// Σ_{k ≤ n} (−1)^k x^{2k+r}/(2k+r)! with r = 1 (sin) or 0 (cos).
fn taylor(x: &Q, r: i64, n: i64) -> Q {
    let x2 = x.clone() * x.clone();
    let mut term = if r == 1 { x.clone() } else { Q::from(1) };
    let mut sum = term.clone();
    for k in 1..=n {
        let j = 2 * k + r;
        term = -(term * x2.clone()) / Q::from((j - 1) * j);
        sum = sum + term.clone();
    }
    sum
}

fn scale(digits: u32) -> Q {
    (0..digits).fold(Q::from(1), |s, _| s * Q::from(10))
}

fn floor_to(q: &Q, digits: u32) -> Q {
    let s = scale(digits);
    Q::from((q.clone() * s.clone()).floor()) / s
}

fn ceil_to(q: &Q, digits: u32) -> Q {
    -floor_to(&-q.clone(), digits)
}

/// π ∈ [lo, hi]; `n` even makes the atan sum an upper bound, n + 1 a lower one.
fn pi_bounds(n: i64) -> (Q, Q) {
    let (a5, b239) = (Q::new(1, 5), Q::new(1, 239));
    let hi = Q::from(16) * atan_sum(&a5, n) - Q::from(4) * atan_sum(&b239, n + 1);
    let lo = Q::from(16) * atan_sum(&a5, n + 1) - Q::from(4) * atan_sum(&b239, n);
    (lo, hi)
}

/// tan(α/2) ∈ [lo, hi] for 0 < α < 180 (degrees), or `None` when this
/// refinement cannot bound cos away from 0.
fn enclosure(alpha: &Q, (n, digits): (i64, u32)) -> Option<(Q, Q)> {
    let (p_lo, p_hi) = pi_bounds(n);
    let x_lo = floor_to(&(alpha.clone() * p_lo / Q::from(360)), digits);
    let x_hi = ceil_to(&(alpha.clone() * p_hi / Q::from(360)), digits);
    // n even: the partial sum is above the value; n + 1: below.
    let (sin_lo, cos_hi) = (taylor(&x_lo, 1, n + 1), taylor(&x_lo, 0, n));
    let (sin_hi, cos_lo) = (taylor(&x_hi, 1, n), taylor(&x_hi, 0, n + 1));
    if !cos_lo.is_positive() || !cos_hi.is_positive() || !x_lo.is_positive() {
        return None;
    }
    let lo = if sin_lo.is_positive() {
        sin_lo / cos_hi
    } else {
        Q::from(0)
    };
    Some((lo, sin_hi / cos_lo))
}

/// The exact value of tan(α/2) when it is rational in the cases the map
/// knows exactly: α ∈ {0, ±90}.
fn exact(alpha: &Q) -> Option<Q> {
    if alpha.is_zero() {
        Some(Q::from(0))
    } else if alpha.abs() == Q::from(90) {
        Some(alpha.clone() / Q::from(90))
    } else {
        None
    }
}

/// Comparisons already decided (certificates repeat the same few bounds).
type Decided = ((Q, Q), Option<Ordering>);
static DECIDED: Mutex<Vec<Decided>> = Mutex::new(Vec::new());

/// How the rational `t` compares with tan(α/2), for |α| < 180; `None` when
/// the enclosures do not separate them.
pub(crate) fn compare(t: &Q, alpha: &Q) -> Option<Ordering> {
    let key = (t.clone(), alpha.clone());
    if let Some((_, o)) = DECIDED.lock().ok()?.iter().find(|(k, _)| *k == key) {
        return *o;
    }
    let o = compare_uncached(t, alpha);
    if let Ok(mut d) = DECIDED.lock()
        && d.len() < 256
    {
        d.push((key, o));
    }
    o
}

fn compare_uncached(t: &Q, alpha: &Q) -> Option<Ordering> {
    if let Some(e) = exact(alpha) {
        return Some(t.cmp(&e));
    }
    // tan is odd: compare −t with tan(|α|/2) and flip.
    let (t_abs, flip) = if alpha.is_negative() {
        (-t.clone(), true)
    } else {
        (t.clone(), false)
    };
    let abs = alpha.abs();
    for level in LEVELS {
        let Some((lo, hi)) = enclosure(&abs, level) else {
            continue;
        };
        let o = if t_abs < lo {
            Ordering::Less
        } else if t_abs > hi {
            Ordering::Greater
        } else {
            continue;
        };
        return Some(if flip { o.reverse() } else { o });
    }
    None
}

/// A stated angle range in degrees.
#[derive(Clone, Debug, PartialEq)]
pub struct Degrees {
    pub lo: Q,
    pub lo_open: bool,
    pub hi: Q,
    pub hi_open: bool,
}

impl Degrees {
    /// Inside (−180°, 180°) and not empty.
    pub(crate) fn validate(&self) -> Result<(), String> {
        let limit = Q::from(180);
        if self.lo.abs() >= limit || self.hi.abs() >= limit {
            return Err(format!(
                "degrees [{}, {}] leave (−180°, 180°)",
                self.lo, self.hi
            ));
        }
        if self.lo > self.hi || (self.lo == self.hi && (self.lo_open || self.hi_open)) {
            return Err(format!("degrees ⟨{}, {}⟩ are empty", self.lo, self.hi));
        }
        Ok(())
    }

    /// The stated range is the single closed point `deg`.
    pub(crate) fn is_point(&self, deg: &Q) -> bool {
        !self.lo_open && !self.hi_open && &self.lo == deg && &self.hi == deg
    }
}

/// Every t = tan(α/2) with α in `d` satisfies the variable bounds `lo`, `hi`.
pub(crate) fn covers(d: &Degrees, lo: &Bound, hi: &Bound) -> Result<(), String> {
    let undecided = |a: &Q| format!("cannot decide the bound against tan({a}°/2) exactly");
    match lo {
        Bound::NegInf => {}
        Bound::PosInf => return Err("lower bound +inf".into()),
        Bound::Closed(l) | Bound::Open(l) => {
            let o = compare(l, &d.lo).ok_or_else(|| undecided(&d.lo))?;
            // A closed t bound may equal the image; an open one only when the degree end is open too.
            let ok = o == Ordering::Less
                || (o == Ordering::Equal && (matches!(lo, Bound::Closed(_)) || d.lo_open));
            if !ok {
                return Err(format!(
                    "lower bound {l} does not contain tan({}°/2) and above",
                    d.lo
                ));
            }
        }
    }
    match hi {
        Bound::PosInf => {}
        Bound::NegInf => return Err("upper bound -inf".into()),
        Bound::Closed(h) | Bound::Open(h) => {
            let o = compare(h, &d.hi).ok_or_else(|| undecided(&d.hi))?;
            let ok = o == Ordering::Greater
                || (o == Ordering::Equal && (matches!(hi, Bound::Closed(_)) || d.hi_open));
            if !ok {
                return Err(format!(
                    "upper bound {h} does not contain tan({}°/2) and below",
                    d.hi
                ));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tan_of_thirty_degrees_half_is_bracketed() {
        // tan 15° = 2 − √3 ≈ 0.26795; 0.2679 < it < 0.2680 since
        // (2 − 0.2679)² = 3.00017… > 3 and (2 − 0.268)² = 2.999824 < 3.
        let a = Q::from(30);
        assert_eq!(compare(&Q::new(2679, 10000), &a), Some(Ordering::Less));
        assert_eq!(compare(&Q::new(2680, 10000), &a), Some(Ordering::Greater));
        assert_eq!(
            compare(&Q::new(-2679, 10000), &-a.clone()),
            Some(Ordering::Greater)
        );
        assert_eq!(compare(&Q::new(-2680, 10000), &-a), Some(Ordering::Less));
    }

    #[test]
    fn exact_points_keep_openness() {
        let d = Degrees {
            lo: Q::from(-90),
            lo_open: true,
            hi: Q::from(90),
            hi_open: true,
        };
        assert!(covers(&d, &Bound::Open(Q::from(-1)), &Bound::Open(Q::from(1))).is_ok());
        let closed = Degrees {
            lo_open: false,
            ..d.clone()
        };
        assert!(covers(&closed, &Bound::Open(Q::from(-1)), &Bound::Open(Q::from(1))).is_err());
        assert!(
            covers(
                &closed,
                &Bound::Closed(Q::from(-1)),
                &Bound::Open(Q::from(1))
            )
            .is_ok()
        );
        assert!(
            covers(
                &d,
                &Bound::Open(Q::new(-1, 10)),
                &Bound::Open(Q::new(1, 10))
            )
            .is_err()
        );
    }

    #[test]
    fn near_the_pole_is_undecided_not_wrong() {
        // tan(89.9999…°) is huge; 10⁶ is below it, and 10⁴⁰ above it.
        let a = Q::new(1799999, 10000);
        assert_eq!(compare(&Q::from(1_000_000), &a), Some(Ordering::Less));
        let huge = (0..40).fold(Q::from(1), |s, _| s * Q::from(10));
        assert_eq!(compare(&huge, &a), Some(Ordering::Greater));
    }
}

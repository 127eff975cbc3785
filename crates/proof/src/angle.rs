//! Angle bounds in degrees → bounds on the half-angle tangent t = tan(α/2).
//!
//! t is increasing in α on (−180°, 180°), so an angle interval maps to a t
//! interval. 0° and ±90° map exactly (t = 0, ±1), so (−90°, 90°) is exactly
//! t ∈ (−1, 1). Any other bound is replaced by a sound rational OUTER bound:
//! with π between 314159265358979/10¹⁴ and 314159265358980/10¹⁴, the half
//! angle x lies in a rational interval; sin and cos are bounded by Taylor
//! partial sums (for 0 ≤ x < 3 the tails alternate with decreasing terms, so
//! consecutive partial sums bracket the value); tan x ≤ sin⁺/cos⁻ and
//! tan x ≥ sin⁻/cos⁺; the result is rounded outward to a multiple of 10⁻⁶.
//! An outer bound is closed (the exact endpoint is irrational or unknown),
//! so proofs over it hold on the requested interval a fortiori.

use rotorproof_field::{Field, OrderedField, Q};
use rotorproof_poly::{Bound, Interval};

fn pi_lo() -> Q {
    Q::new(314_159_265_358_979_i64, 100_000_000_000_000_i64)
}

fn pi_hi() -> Q {
    Q::new(314_159_265_358_980_i64, 100_000_000_000_000_i64)
}

/// Σ_{k ≤ n} (−1)^k x^{2k+odd}/(2k+odd)!: sin for `odd` = 1, cos for 0.
fn partial(x: &Q, odd: i64, n: i64) -> Q {
    let mut term = if odd == 1 { x.clone() } else { Q::one() };
    let mut sum = term.clone();
    let x2 = x * x;
    for k in 1..=n {
        let j = 2 * k + odd;
        term = -(term * x2.clone()) / Q::from((j - 1) * j);
        sum = sum + term.clone();
    }
    sum
}

/// Rational bounds (lo, hi) on tan x for a rational x in [0, 3/2]: even
/// truncation is above, odd below.
fn tan_bounds(x: &Q) -> (Q, Q) {
    let (s_hi, s_lo) = (partial(x, 1, 12), partial(x, 1, 13));
    let (c_hi, c_lo) = (partial(x, 0, 12), partial(x, 0, 13));
    (s_lo / c_hi, s_hi / c_lo)
}

const SCALE: i64 = 1_000_000;

fn round_down(q: &Q) -> Q {
    Q::from((q.clone() * Q::from(SCALE)).floor()) / Q::from(SCALE)
}

fn round_up(q: &Q) -> Q {
    -round_down(&-q.clone())
}

/// An outer bound [lo, hi] on tan(α/2) for |α| < 180° in degrees: exact when
/// α ∈ {0, ±90} (lo = hi).
pub fn half_tan_bounds(deg: &Q) -> Result<(Q, Q), String> {
    let abs = deg.abs();
    if abs >= Q::from(180) {
        return Err(format!("angle {deg}° is outside (−180°, 180°)"));
    }
    if abs.is_zero() || abs == Q::from(90) {
        let t = if abs.is_zero() {
            Q::zero()
        } else {
            deg.clone() / Q::from(90)
        };
        return Ok((t.clone(), t));
    }
    // The half angle |α|/2 in radians lies in [|α|·π⁻/360, |α|·π⁺/360] ⊂ [0, π/2).
    let x_lo = abs.clone() * pi_lo() / Q::from(360);
    let x_hi = abs.clone() * pi_hi() / Q::from(360);
    let (lo, hi) = (
        round_down(&tan_bounds(&x_lo).0),
        round_up(&tan_bounds(&x_hi).1),
    );
    Ok(if deg.is_negative() {
        (-hi, -lo)
    } else {
        (lo, hi)
    })
}

/// The t-interval for an angle interval in degrees: exact ends keep their
/// openness, outer-bounded ends become closed.
pub fn half_tan_interval(
    lo_deg: &Q,
    lo_open: bool,
    hi_deg: &Q,
    hi_open: bool,
) -> Result<Interval, String> {
    if lo_deg > hi_deg {
        return Err(format!("angle interval [{lo_deg}°, {hi_deg}°] is empty"));
    }
    let (lo_a, lo_b) = half_tan_bounds(lo_deg)?;
    let (hi_a, hi_b) = half_tan_bounds(hi_deg)?;
    let lo = if lo_a == lo_b && lo_open {
        Bound::Open(lo_a)
    } else {
        Bound::Closed(lo_a)
    };
    let hi = if hi_a == hi_b && hi_open {
        Bound::Open(hi_b)
    } else {
        Bound::Closed(hi_b)
    };
    Ok(Interval::new(lo, hi))
}

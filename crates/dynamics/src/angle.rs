//! Exact angles through the tangent half-angle t = tan(α/2):
//! sin α = 2t/(1+t²), cos α = (1−t²)/(1+t²), so every rational t (or
//! rational function of symbols) gives an exact point on the unit circle and
//! sin² + cos² = 1 holds identically. The angle α = 2·atan(t) itself is
//! generally irrational and never enters an expression.

use crate::DynamicsError;
use crate::vars::check_free_of_model_vars;
use rotorproof_field::{Field, Q};
use rotorproof_multipoly::RatFunc;
use std::fmt;

/// An angle given by its half-angle tangent t, exact rational or symbolic.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Angle {
    t: RatFunc,
}

impl Angle {
    pub fn zero() -> Angle {
        Angle { t: RatFunc::zero() }
    }

    /// The angle 2·atan(t) for an exact rational t.
    pub fn from_half_tan(t: Q) -> Angle {
        Angle {
            t: RatFunc::constant(t),
        }
    }

    /// A symbolic angle whose half-angle tangent is the variable `name`
    /// (e.g. "t_psi"); rejected if `name` is a model variable.
    pub fn symbol(name: &str) -> Result<Angle, DynamicsError> {
        Angle::from_half_tan_expr(RatFunc::var(name))
    }

    /// The angle whose half-angle tangent is the expression `t`.
    pub fn from_half_tan_expr(t: RatFunc) -> Result<Angle, DynamicsError> {
        check_free_of_model_vars(&t)?;
        Ok(Angle { t })
    }

    /// A rational stand-in for `degrees` (in (−180, 180)): t is the best
    /// rational approximation of tan(degrees/2) with denominator at most
    /// `max_denominator`, from the continued fraction of the double.
    ///
    /// The result is an exact angle 2·atan(t) that differs from `degrees`
    /// (most multiples of 15° have irrational t, e.g. tan 15° = 2 − √3), so it
    /// is for numeric display conditions only; exact statements about such an
    /// angle use [`Angle::symbol`] and substitute later in a field that has
    /// the value (e.g. Q(√2, √3)).
    pub fn from_degrees_approx(degrees: f64, max_denominator: u64) -> Result<Angle, DynamicsError> {
        if !degrees.is_finite() || degrees.abs() >= 180.0 {
            return Err(DynamicsError::InvalidAngle {
                reason: format!("{degrees}° is not in the open interval (-180, 180)"),
            });
        }
        if max_denominator == 0 || max_denominator > MAX_DENOMINATOR {
            return Err(DynamicsError::InvalidAngle {
                reason: format!("denominator bound {max_denominator} not in 1..={MAX_DENOMINATOR}"),
            });
        }
        let t = (degrees.to_radians() / 2.0).tan();
        let (n, d) = best_rational(t, max_denominator as i128);
        Ok(Angle::from_half_tan(Q::new(n, d)))
    }

    /// The half-angle tangent t.
    pub fn half_tan(&self) -> &RatFunc {
        &self.t
    }

    pub fn sin(&self) -> RatFunc {
        (q(2) * self.t.clone()) / self.one_plus_t2()
    }

    pub fn cos(&self) -> RatFunc {
        (RatFunc::one() - Field::pow(&self.t, 2)) / self.one_plus_t2()
    }

    /// tan α = 2t/(1−t²); `None` at α = ±90° (t = ±1).
    pub fn tan(&self) -> Option<RatFunc> {
        (q(2) * self.t.clone()).checked_div(&(RatFunc::one() - Field::pow(&self.t, 2)))
    }

    pub fn is_zero(&self) -> bool {
        self.t.is_zero()
    }

    /// 2·atan(t) in degrees when t is a constant, for display only.
    pub fn degrees_f64(&self) -> Option<f64> {
        use rotorproof_field::OrderedField;
        self.t
            .as_constant()
            .map(|t| 2.0 * t.to_f64().atan().to_degrees())
    }

    /// The same angle with a symbol of t replaced (e.g. t_psi := 1/3).
    pub(crate) fn map_t(&self, f: impl Fn(&RatFunc) -> Option<RatFunc>) -> Option<Angle> {
        f(&self.t).map(|t| Angle { t })
    }

    /// 1 + t² never vanishes for real t, and as a rational function over Q it
    /// is never the zero function, so dividing by it is safe.
    fn one_plus_t2(&self) -> RatFunc {
        RatFunc::one() + Field::pow(&self.t, 2)
    }
}

fn q(n: i64) -> RatFunc {
    RatFunc::from(n)
}

/// Keeps every convergent's numerator and denominator well inside i128.
const MAX_DENOMINATOR: u64 = 1 << 40;

/// The best rational approximation n/d of `x` with 0 < d ≤ `bound`
/// (convergents, then the best semiconvergent before the bound). Checked
/// arithmetic: a step that would overflow ends the expansion early.
fn best_rational(x: f64, bound: i128) -> (i128, i128) {
    let (mut h0, mut h1) = (0i128, 1i128);
    let (mut k0, mut k1) = (1i128, 0i128);
    let step = |a: i128, p1: i128, p0: i128| a.checked_mul(p1).and_then(|v| v.checked_add(p0));
    let mut r = x;
    for _ in 0..64 {
        let a = r.floor();
        let ai = a as i128;
        let (Some(h2), Some(k2)) = (step(ai, h1, h0), step(ai, k1, k0)) else {
            break;
        };
        if k2 > bound {
            // Largest semiconvergent within the bound, kept if it is closer.
            let s = (bound - k0) / k1.max(1);
            let err = |h: i128, k: i128| (x - h as f64 / k as f64).abs();
            if let (Some(hs), Some(ks)) = (step(s, h1, h0), step(s, k1, k0))
                && ks > 0
                && err(hs, ks) < err(h1, k1)
            {
                return (hs, ks);
            }
            break;
        }
        (h0, h1, k0, k1) = (h1, h2, k1, k2);
        let frac = r - a;
        if frac.abs() < 1e-12 {
            break;
        }
        r = 1.0 / frac;
    }
    (h1, k1.max(1))
}

impl fmt::Display for Angle {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.t.is_zero() {
            return write!(f, "0");
        }
        write!(f, "2*atan({})", self.t)
    }
}

//! Vertical climb (4.13) with the climb rate ż symbolic over a range, and the
//! part of that range where the trim does not exist physically.
//!
//! The trim thrust F_z(ż) comes from the model's own trim (affine in ż:
//! gravity plus linear drag). Where F_z ≤ 0 the rotors would have to pull,
//! and where F_z > n·f_max (when the model states f_max) they cannot push
//! hard enough: [`climb_range`] reports those parts of the requested range
//! and the feasible rest, on which the minors are then proved. At F_z = 0
//! the minors Δ2…Δ4 of K_p vanish (K_p's translational rows scale with the
//! thrust), so a range that reaches into F_z ≤ 0 is also a counterexample
//! of the pattern, which [`vertical_climb`] alone (without the exclusion)
//! shows.

use crate::{Family, interval_text};
use rotorproof_airframe::Airframe;
use rotorproof_design::{airframe_model, symbolic_interactor};
use rotorproof_dynamics::{Condition, trim};
use rotorproof_field::{Field, OrderedField, Q};
use rotorproof_interactor::leading_minors;
use rotorproof_multipoly::{RatFunc, Var};
use rotorproof_poly::{Bound, Interval};
use rotorproof_proof::{ProofError, VarBound, interior_point};

/// The climb-rate variable (m/s, along the model's z_E).
pub const ZDOT: &str = "zdot";

fn err(e: impl std::fmt::Display) -> ProofError {
    ProofError(e.to_string())
}

fn condition() -> Condition {
    Condition::vertical_climb(RatFunc::var(ZDOT))
}

/// The trim thrust F_z as (α, β) with F_z = α·ż + β.
pub fn trim_thrust(a: &Airframe) -> Result<(Q, Q), ProofError> {
    let model = airframe_model(a).map_err(err)?;
    let t = trim(&model, &condition()).map_err(err)?;
    let f = t
        .u_o
        .first()
        .ok_or_else(|| ProofError("the model has no thrust input".into()))?;
    let v = Var::new(ZDOT);
    let p = f
        .as_polynomial()
        .filter(|p| p.degree_in(&v) <= 1 && p.variables().iter().all(|w| *w == v));
    let p = p.ok_or_else(|| ProofError(format!("the trim thrust {f} is not affine in {ZDOT}")))?;
    let c = p.coeffs_in(&v);
    let at = |i: usize| {
        c.get(i)
            .and_then(|x| x.as_constant())
            .unwrap_or_else(Q::zero)
    };
    Ok((at(1), at(0)))
}

/// A requested climb range split into its feasible part and the excluded parts.
#[derive(Clone, Debug)]
pub struct ClimbRange {
    pub requested: Interval,
    /// (α, β): F_z = α·ż + β.
    pub thrust: (Q, Q),
    /// n·f_max when the model states f_max.
    pub thrust_limit: Option<Q>,
    /// Where 0 < F_z ≤ n·f_max inside the requested range (`None`: nowhere).
    pub feasible: Option<Interval>,
    /// The excluded parts and why ("trim thrust ≤ 0", "trim thrust > n·f_max").
    pub excluded: Vec<(Interval, &'static str)>,
}

fn flip(b: &Bound) -> Bound {
    match b {
        Bound::Open(x) => Bound::Closed(x.clone()),
        Bound::Closed(x) => Bound::Open(x.clone()),
        other => other.clone(),
    }
}

/// The tighter of two lower bounds.
fn max_lo(a: &Bound, b: &Bound) -> Bound {
    use Bound::*;
    match (a, b) {
        (NegInf, x) | (x, NegInf) => x.clone(),
        (PosInf, _) | (_, PosInf) => PosInf,
        (Open(x) | Closed(x), Open(y) | Closed(y)) if x != y => {
            if x > y {
                a.clone()
            } else {
                b.clone()
            }
        }
        (Open(_), _) => a.clone(),
        _ => b.clone(),
    }
}

/// The tighter of two upper bounds.
fn min_hi(a: &Bound, b: &Bound) -> Bound {
    let neg = |b: &Bound| match b {
        Bound::Open(x) => Bound::Open(-x.clone()),
        Bound::Closed(x) => Bound::Closed(-x.clone()),
        Bound::NegInf => Bound::PosInf,
        Bound::PosInf => Bound::NegInf,
    };
    neg(&max_lo(&neg(a), &neg(b)))
}

fn intersect(a: &Interval, b: &Interval) -> Interval {
    Interval::new(max_lo(&a.lo, &b.lo), min_hi(&a.hi, &b.hi))
}

/// {ż : 0 < α·ż + β ≤ limit} as an interval (possibly empty).
fn feasible_set(alpha: &Q, beta: &Q, limit: Option<&Q>) -> Interval {
    let everywhere = Interval::new(Bound::NegInf, Bound::PosInf);
    let nowhere = Interval::new(Bound::PosInf, Bound::NegInf);
    if alpha.is_zero() {
        let ok = beta.is_positive() && limit.is_none_or(|u| beta <= u);
        return if ok { everywhere } else { nowhere };
    }
    let zero = -beta.clone() / alpha.clone();
    let top = limit.map(|u| (u.clone() - beta.clone()) / alpha.clone());
    if alpha.is_positive() {
        Interval::new(Bound::Open(zero), top.map_or(Bound::PosInf, Bound::Closed))
    } else {
        Interval::new(top.map_or(Bound::NegInf, Bound::Closed), Bound::Open(zero))
    }
}

/// The feasible part of `requested` and what is excluded.
pub fn climb_range(a: &Airframe, requested: &Interval) -> Result<ClimbRange, ProofError> {
    if requested.is_empty() {
        return Err(ProofError(format!(
            "the climb range {} is empty",
            interval_text(requested)
        )));
    }
    if a.rotors.iter().any(|r| r.f_min.is_negative()) {
        return Err(ProofError(
            "the climb family does not handle reversible motors (f_min < 0) yet".into(),
        ));
    }
    let (alpha, beta) = trim_thrust(a)?;
    // Untilted rotors: the total thrust reaches Σ f_max_j.
    let limit = a
        .rotors
        .iter()
        .try_fold(Q::from(0), |sum, r| Some(sum + r.f_max.clone()?));
    let fset = feasible_set(&alpha, &beta, limit.as_ref());
    let inside = intersect(requested, &fset);
    let mut parts = Vec::new();
    if fset.is_empty() {
        parts.push(requested.clone());
    } else {
        parts.push(Interval::new(
            requested.lo.clone(),
            min_hi(&requested.hi, &flip(&fset.lo)),
        ));
        parts.push(Interval::new(
            max_lo(&requested.lo, &flip(&fset.hi)),
            requested.hi.clone(),
        ));
    }
    let excluded = parts
        .into_iter()
        .filter(|p| !p.is_empty())
        .map(|p| {
            let f = alpha.clone() * interior_point(&p) + beta.clone();
            (
                p,
                if f.is_positive() {
                    "trim thrust > n·f_max"
                } else {
                    "trim thrust ≤ 0"
                },
            )
        })
        .collect();
    Ok(ClimbRange {
        requested: requested.clone(),
        thrust: (alpha, beta),
        thrust_limit: limit,
        feasible: (!inside.is_empty()).then_some(inside),
        excluded,
    })
}

/// Vertical climb with ż symbolic over `zdot` (no exclusion: pass the
/// feasible part of [`climb_range`] to prove only where the trim exists).
pub fn vertical_climb(a: &Airframe, zdot: Interval) -> Result<Family, ProofError> {
    if zdot.is_empty() {
        return Err(ProofError(format!(
            "the climb range {} is empty",
            interval_text(&zdot)
        )));
    }
    let model = airframe_model(a).map_err(err)?;
    let inter = symbolic_interactor(&model, &condition()).map_err(err)?;
    let minors = leading_minors(&inter.kp).map_err(err)?;
    Ok(Family {
        name: "vertical_climb".into(),
        condition: format!(
            "vertical_climb({ZDOT} symbolic in m/s, {ZDOT} ∈ {}; level, psi = 0)",
            interval_text(&zdot)
        ),
        angle: "psi".into(),
        degrees: (Q::zero(), false, Q::zero(), false),
        vars: vec![VarBound {
            name: ZDOT.into(),
            interval: zdot,
        }],
        minors,
        failed: None,
        radicals: vec![],
    })
}

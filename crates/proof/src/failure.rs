//! Failure families: K_p·M_σ with M_σ = C_a(I − σ)·C_d for every compensable
//! failure pattern σ, at hover (ψ = 0) and over a cruise θ range.
//!
//! M_σ has entries in Q(√2, √3), which a [`RatFunc`] over Q cannot hold.
//! Each entry a + b√2 + c√3 + d√6 is written as the polynomial
//! a + b·r2 + c·r3 + d·r2·r3 in two new variables, so every minor of
//! K_p(t)·M_σ becomes a rational function F(t, r2, r3) over Q with
//! F(t, √2, √3) the true minor (the substitution is a ring homomorphism
//! Q[t, r2, r3] → Q(√2, √3)[t], and the reduced denominator divides a
//! product of K_p's denominators, which depend on t alone and do not vanish
//! where K_p is defined). The box gives r2 and r3 closed rational intervals
//! that contain √2 and √3 ([`radical_box`]); a sign proved constant on the
//! whole box holds in particular at r2 = √2, r3 = √3. The converse is not
//! claimed: a failure on the box is reported as a failure (sound, possibly
//! pessimistic), never as a counterexample of the true minor.

use crate::families::Family;
use crate::{angle, ProofError, VarBound};
use rotorproof_airframe::Airframe;
use rotorproof_design::{airframe_model, symbolic_interactor};
use rotorproof_dynamics::{Angle, Condition};
use rotorproof_failures::{analyze, distributor, masked_effectiveness};
use rotorproof_field::{Field, Q, Q23};
use rotorproof_matrix::Matrix;
use rotorproof_multipoly::RatFunc;
use rotorproof_poly::Interval;

/// The variables standing for √2 and √3, with their squares and their
/// enclosures (10⁻⁶ wide: 1.414213² < 2 < 1.414214², 1.732050² < 3 < 1.732051²).
pub fn radical_box() -> Vec<(VarBound, Q)> {
    let iv = |lo: i64, hi: i64| Interval::closed(Q::new(lo, 1_000_000), Q::new(hi, 1_000_000));
    vec![
        (VarBound { name: "r2".into(), interval: iv(1_414_213, 1_414_214) }, Q::from(2)),
        (VarBound { name: "r3".into(), interval: iv(1_732_050, 1_732_051) }, Q::from(3)),
    ]
}

/// a + b√2 + c√3 + d√6 ↦ a + b·r2 + c·r3 + d·r2·r3.
fn lift(x: &Q23) -> RatFunc {
    let [a, b, c, d] = x.coords().clone();
    let (r2, r3) = (RatFunc::var("r2"), RatFunc::var("r3"));
    let k = |q: Q| RatFunc::constant(q);
    k(a) + k(b) * r2.clone() + k(c) * r3.clone() + k(d) * r2 * r3
}

fn err(e: impl std::fmt::Display) -> ProofError {
    ProofError(e.to_string())
}

/// The symbolic K_p of one condition (no symbol for hover at ψ = 0).
fn kp(a: &Airframe, cond: &Condition) -> Result<Matrix<RatFunc>, ProofError> {
    let model = airframe_model(a).map_err(err)?;
    Ok(symbolic_interactor(&model, cond).map_err(err)?.kp)
}

/// One condition before the patterns are applied.
struct Base {
    name: &'static str,
    condition: String,
    angle: &'static str,
    degrees: (Q, bool, Q, bool),
    angle_vars: Vec<VarBound>,
    kp: Matrix<RatFunc>,
}

fn bases(a: &Airframe, theta_deg: (Q, bool, Q, bool)) -> Result<Vec<Base>, ProofError> {
    let t = Angle::symbol("t_theta").map_err(err)?;
    let (lo, lo_open, hi, hi_open) = &theta_deg;
    let t_iv = angle::half_tan_interval(lo, *lo_open, hi, *hi_open).map_err(ProofError)?;
    Ok(vec![
        Base {
            name: "hover",
            condition: "hover(psi = 0)".into(),
            angle: "psi",
            degrees: (Q::zero(), false, Q::zero(), false),
            angle_vars: vec![],
            kp: kp(a, &Condition::hover(Angle::zero()))?,
        },
        Base {
            name: "cruise_x",
            condition: "cruise_x(theta symbolic, t_theta = tan(theta/2))".into(),
            angle: "theta",
            degrees: theta_deg,
            angle_vars: vec![VarBound { name: "t_theta".into(), interval: t_iv }],
            kp: kp(a, &Condition::cruise_x(t))?,
        },
    ])
}

/// The families for every compensable pattern with up to `max_failures`
/// failed rotors (the empty pattern included), hover first, then cruise x
/// over `theta_deg`, patterns in the order of the failure analysis.
pub fn failure_families(a: &Airframe, max_failures: usize, theta_deg: (Q, bool, Q, bool)) -> Result<Vec<Family>, ProofError> {
    let analysis = analyze(a, max_failures).map_err(err)?;
    let ca = a.effectiveness();
    let cd = distributor(a).ok_or_else(|| ProofError("no distributor: C_a has rank < 4".into()))?;
    let radicals = radical_box();
    let mut out = Vec::new();
    for base in bases(a, theta_deg)? {
        for v in analysis.compensable() {
            let m = (&masked_effectiveness(&ca, v.pattern) * &cd).map(lift);
            let product = base.kp.checked_mul(&m).map_err(err)?;
            let failed = v.pattern.failed();
            let mut vars = base.angle_vars.clone();
            vars.extend(radicals.iter().map(|(b, _)| b.clone()));
            out.push(Family {
                name: base.name.to_string(),
                condition: format!("{} with K_p·C_a(I−σ)·C_d, failed {failed:?}, r2 = √2, r3 = √3", base.condition),
                angle: base.angle.to_string(),
                degrees: base.degrees.clone(),
                vars,
                minors: product.leading_principal_minors(),
                failed: Some(failed),
                radicals: radicals.iter().map(|(b, sq)| (b.name.clone(), sq.clone())).collect(),
            });
        }
    }
    Ok(out)
}

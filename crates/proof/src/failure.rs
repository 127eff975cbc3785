//! Failure families: K_p·M_σ with M_σ = C_a(I − σ)·C_d for every compensable
//! failure pattern σ, at hover (ψ = 0, or ψ symbolic over a range) and over
//! a cruise θ range.
//!
//! M_σ has entries in Q(√2, √3), which a [`RatFunc`] over Q cannot hold.
//! Each entry a + b√2 + c√3 + d√6 is written as the polynomial
//! a + b·r2 + c·r3 + d·r2·r3 in two new variables, so every minor of
//! K_p(t)·M_σ becomes a rational function F(t, r2, r3) over Q with
//! F(t, √2, √3) the true minor (the substitution is a ring homomorphism
//! Q\[t, r2, r3] → Q(√2, √3)\[t], and the reduced denominator divides a
//! product of K_p's denominators, which depend on t alone and do not vanish
//! where K_p is defined). The box gives r2 and r3 closed rational intervals
//! that contain √2 and √3 ([`radical_box`]); a sign proved constant on the
//! whole box holds in particular at r2 = √2, r3 = √3. The converse is not
//! claimed: a failure on the box is reported as a failure (sound, possibly
//! pessimistic), never as a counterexample of the true minor.

use crate::families::Family;
use crate::{ProofError, VarBound, angle};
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
        (
            VarBound {
                name: "r2".into(),
                interval: iv(1_414_213, 1_414_214),
            },
            Q::from(2),
        ),
        (
            VarBound {
                name: "r3".into(),
                interval: iv(1_732_050, 1_732_051),
            },
            Q::from(3),
        ),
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

/// Hover at ψ = 0, or with ψ symbolic over `psi_deg`.
fn hover_base(a: &Airframe, psi_deg: Option<(Q, bool, Q, bool)>) -> Result<Base, ProofError> {
    let Some(deg) = psi_deg else {
        return Ok(Base {
            name: "hover",
            condition: "hover(psi = 0)".into(),
            angle: "psi",
            degrees: (Q::zero(), false, Q::zero(), false),
            angle_vars: vec![],
            kp: kp(a, &Condition::hover(Angle::zero()))?,
        });
    };
    let iv = angle::half_tan_interval(&deg.0, deg.1, &deg.2, deg.3).map_err(ProofError)?;
    Ok(Base {
        name: "hover",
        condition: "hover(psi symbolic, t_psi = tan(psi/2))".into(),
        angle: "psi",
        degrees: deg,
        angle_vars: vec![VarBound {
            name: "t_psi".into(),
            interval: iv,
        }],
        kp: kp(a, &Condition::hover(Angle::symbol("t_psi").map_err(err)?))?,
    })
}

fn bases(
    a: &Airframe,
    psi_deg: Option<(Q, bool, Q, bool)>,
    theta_deg: (Q, bool, Q, bool),
) -> Result<Vec<Base>, ProofError> {
    let t = Angle::symbol("t_theta").map_err(err)?;
    let (lo, lo_open, hi, hi_open) = &theta_deg;
    let t_iv = angle::half_tan_interval(lo, *lo_open, hi, *hi_open).map_err(ProofError)?;
    Ok(vec![
        hover_base(a, psi_deg)?,
        Base {
            name: "cruise_x",
            condition: "cruise_x(theta symbolic, t_theta = tan(theta/2))".into(),
            angle: "theta",
            degrees: theta_deg,
            angle_vars: vec![VarBound {
                name: "t_theta".into(),
                interval: t_iv,
            }],
            kp: kp(a, &Condition::cruise_x(t))?,
        },
    ])
}

/// The families for every compensable pattern with up to `max_failures`
/// failed rotors (the empty pattern included), hover first, then cruise x
/// over `theta_deg`, patterns in the order of the failure analysis.
pub fn failure_families(
    a: &Airframe,
    max_failures: usize,
    theta_deg: (Q, bool, Q, bool),
) -> Result<Vec<Family>, ProofError> {
    failure_families_with_psi(a, max_failures, None, theta_deg)
}

/// As [`failure_families`], with the hover families at ψ symbolic over
/// `psi_deg` (e.g. the open (−90°, 90°), proved by the factored method)
/// instead of ψ = 0 when it is given.
pub fn failure_families_with_psi(
    a: &Airframe,
    max_failures: usize,
    psi_deg: Option<(Q, bool, Q, bool)>,
    theta_deg: (Q, bool, Q, bool),
) -> Result<Vec<Family>, ProofError> {
    let analysis = analyze(a, max_failures).map_err(err)?;
    let ca = a.effectiveness();
    let cd = distributor(a).ok_or_else(|| ProofError("no distributor: C_a has rank < 4".into()))?;
    let radicals = radical_box();
    let mut out = Vec::new();
    for base in bases(a, psi_deg, theta_deg)? {
        for v in analysis.compensable() {
            let m = (&masked_effectiveness(&ca, v.pattern) * &cd).map(lift);
            let product = base.kp.checked_mul(&m).map_err(err)?;
            let failed = v.pattern.failed();
            let mut vars = base.angle_vars.clone();
            vars.extend(radicals.iter().map(|(b, _)| b.clone()));
            out.push(Family {
                name: base.name.to_string(),
                condition: format!(
                    "{} with K_p·C_a(I−σ)·C_d, failed {failed:?}, r2 = √2, r3 = √3",
                    base.condition
                ),
                angle: base.angle.to_string(),
                degrees: base.degrees.clone(),
                vars,
                minors: product.leading_principal_minors(),
                failed: Some(failed),
                radicals: radicals
                    .iter()
                    .map(|(b, sq)| (b.name.clone(), sq.clone()))
                    .collect(),
            });
        }
    }
    Ok(out)
}

/// `p` reduced modulo r² − square for every radical variable r: each r^e
/// becomes square^⌊e/2⌋·r^(e mod 2), so the result agrees with `p` at the
/// roots and has degree ≤ 1 in each radical variable.
fn reduce(
    p: &rotorproof_multipoly::MPoly,
    radicals: &[(String, Q)],
) -> rotorproof_multipoly::MPoly {
    use rotorproof_multipoly::{MPoly, Monomial};
    MPoly::from_terms(p.terms().map(|(m, c)| {
        let mut c = c.clone();
        let factors =
            m.factors().iter().map(
                |(v, e)| match radicals.iter().find(|(n, _)| n == v.name()) {
                    Some((_, sq)) => {
                        (0..e / 2).for_each(|_| c = c.clone() * sq.clone());
                        (v.clone(), e % 2)
                    }
                    None => (v.clone(), *e),
                },
            );
        let m = Monomial::new(factors.collect::<Vec<_>>());
        (m, c)
    }))
}

/// The minor at the true roots (r2 = √2, r3 = √3), as a rational function
/// over Q when it no longer involves the radical variables; `None` when it
/// still does (an odd power of √2 or √3 remains).
pub fn at_radicals(f: &RatFunc, radicals: &[(String, Q)]) -> Option<RatFunc> {
    let r = RatFunc::new(reduce(f.numer(), radicals), reduce(f.denom(), radicals))?;
    let free = r
        .variables()
        .iter()
        .all(|v| !radicals.iter().any(|(n, _)| n == v.name()));
    free.then_some(r)
}

/// For a failure family whose minor `k` (from 0) was not proved on the
/// radical box: the exact outcome of that minor at the true roots over the
/// family's angle, when it can be had. Free of radicals after [`at_radicals`]:
/// decided over Q as usual. One radical r = √s left, one angle variable t:
/// the numerator is a(t) + b(t)·√s, whose zeros are among the real roots of
/// the norm a² − s·b² ∈ Q\[t\]; between consecutive roots (of the norm and the
/// denominator) the sign is constant, and at a rational probe it is decided
/// exactly (a + b√s against 0 by comparing a² with s·b²). A counterexample
/// here is one of the true minor, its sign changes isolated exactly.
pub fn exact_outcome(fam: &Family, k: usize, limits: &crate::Limits) -> Option<crate::SignOutcome> {
    let minor = fam.minors.get(k)?;
    let bx: Vec<VarBound> = fam
        .vars
        .iter()
        .filter(|b| !fam.radicals.iter().any(|(n, _)| *n == b.name))
        .cloned()
        .collect();
    if let Some(f) = at_radicals(minor, &fam.radicals) {
        return crate::prove_sign(&f, &bx, limits).ok();
    }
    let (n, d) = (
        reduce(minor.numer(), &fam.radicals),
        reduce(minor.denom(), &fam.radicals),
    );
    let left: Vec<&(String, Q)> = fam
        .radicals
        .iter()
        .filter(|(r, _)| n.variables().iter().any(|v| v.name() == r))
        .collect();
    let ([(r, sq)], [t]) = (left.as_slice(), bx.as_slice()) else {
        return None;
    };
    let (rv, tv) = (
        rotorproof_multipoly::Var::new(r),
        rotorproof_multipoly::Var::new(&t.name),
    );
    let uni = |p: &rotorproof_multipoly::MPoly| crate::univariate::to_univariate(p, &tv);
    let c = n.coeffs_in(&rv);
    let zero = rotorproof_multipoly::MPoly::zero();
    let (a, b, den) = (
        uni(c.first().unwrap_or(&zero))?,
        uni(c.get(1).unwrap_or(&zero))?,
        uni(&d)?,
    );
    let norm = a.mul_ref(&a).sub_ref(&b.mul_ref(&b).scale(sq));
    if norm.is_zero() || c.len() > 2 {
        return None;
    }
    let sign =
        |x: &Q| sign_with_root(&a.eval(x), &b.eval(x), sq).times(rotorproof_poly::sign_at(&den, x));
    norm_counterexample(
        &norm.mul_ref(&den).square_free_part(),
        t,
        sign,
        &limits.root_width,
    )
}

/// sign(a + b·√s) for rationals a, b and a non-square s > 0.
fn sign_with_root(a: &Q, b: &Q, s: &Q) -> rotorproof_field::Sign {
    use rotorproof_field::{OrderedField, Sign};
    let (sa, sb) = (a.sign(), b.sign());
    if sb == Sign::Zero || sa == sb {
        return sa;
    }
    if sa == Sign::Zero {
        return sb;
    }
    let (a2, b2) = (a.clone() * a.clone(), b.clone() * b.clone() * s.clone());
    if a2 > b2 { sa } else { sb }
}

/// The sign between the isolated roots of `p` on `t`'s interval, probed
/// exactly: a counterexample with the roots where the sign changes.
fn norm_counterexample(
    p: &rotorproof_poly::Poly<Q>,
    t: &VarBound,
    sign: impl Fn(&Q) -> rotorproof_field::Sign,
    width: &Q,
) -> Option<crate::SignOutcome> {
    use rotorproof_poly::Bound;
    let end = |b: &Bound| match b {
        Bound::Open(x) | Bound::Closed(x) => Some(x.clone()),
        _ => None,
    };
    let (lo, hi) = (end(&t.interval.lo)?, end(&t.interval.hi)?);
    let roots = if p.is_constant() {
        vec![]
    } else {
        crate::univariate::snap(
            p,
            rotorproof_poly::isolate_real_roots(p, &t.interval, width)?,
        )
    };
    let mut cuts = vec![lo];
    for r in &roots {
        cuts.push(r.lo().clone());
        cuts.push(r.hi().clone());
    }
    cuts.push(hi);
    let probes: Vec<Q> = cuts
        .chunks(2)
        .map(|w| (w[0].clone() + w[1].clone()) * Q::new(1, 2))
        .collect();
    // A probe on an open end (a root isolated against it) says nothing.
    let signs: Vec<Option<rotorproof_field::Sign>> = probes
        .iter()
        .map(|x| t.interval.contains(x).then(|| sign(x)))
        .collect();
    let reference = crate::interior_point(&t.interval);
    let reference_sign = sign(&reference);
    let changes: Vec<crate::RootInterval> = roots
        .iter()
        .enumerate()
        .filter(|(i, _)| matches!((signs[*i], signs[i + 1]), (Some(a), Some(b)) if a != b))
        .map(|(_, r)| r.clone())
        .collect();
    let (x, s) = probes
        .iter()
        .zip(&signs)
        .find_map(|(x, s)| s.filter(|s| *s != reference_sign).map(|s| (x, s)))?;
    let at = |x: &Q| vec![(t.name.clone(), x.clone())];
    Some(crate::SignOutcome::Counterexample(Box::new(
        crate::Counterexample {
            reference: at(&reference),
            reference_sign,
            witness: Some((at(x), s)),
            var: t.name.clone(),
            zeros: changes.clone(),
            sign_changes: changes,
        },
    )))
}

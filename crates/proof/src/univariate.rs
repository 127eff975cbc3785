//! One variable: Sturm counts of numerator and denominator on the interval.
//! f = N/D (reduced) has one nonzero sign on I exactly when neither N nor D
//! has a real root in I; otherwise the roots are isolated and the sign is
//! probed exactly between them.

use crate::{Counterexample, Limits, ProofError, SignOutcome, SignProof, VarBound, interior_point};
use rotorproof_field::{Field, OrderedField, Q, Sign};
use rotorproof_multipoly::{MPoly, RatFunc, Var};
use rotorproof_poly::{
    Bound, Interval, Poly, RootInterval, count_real_roots, isolate_real_roots, sign_at,
    sturm_sequence,
};

/// Sturm data of one polynomial on the interval.
#[derive(Clone, Debug)]
pub struct PolySturm {
    pub poly: Poly<Q>,
    pub square_free: Poly<Q>,
    pub sturm: Vec<Poly<Q>>,
    /// Distinct real roots in the interval (0 for a proof).
    pub roots: usize,
    /// Sign at the sample point (hence everywhere on the interval).
    pub sign: Sign,
}

/// The one-variable proof: both counts are 0, and the sample fixes the sign.
#[derive(Clone, Debug)]
pub struct SturmProof {
    pub var: String,
    pub interval: Interval,
    pub sample: Q,
    pub numer: PolySturm,
    pub denom: PolySturm,
}

/// `p` (with no variable but `v`) as a dense univariate polynomial.
pub fn to_univariate(p: &MPoly, v: &Var) -> Option<Poly<Q>> {
    let coeffs: Option<Vec<Q>> = p.coeffs_in(v).iter().map(MPoly::as_constant).collect();
    Some(Poly::from_coeffs(coeffs?))
}

pub(crate) fn sturm_data(p: &Poly<Q>, iv: &Interval, sample: &Q) -> Option<PolySturm> {
    let square_free = p.square_free_part();
    Some(PolySturm {
        poly: p.clone(),
        sturm: sturm_sequence(&square_free),
        roots: count_real_roots(p, iv)?,
        sign: sign_at(p, sample),
        square_free,
    })
}

pub(crate) fn prove(f: &RatFunc, b: &VarBound, limits: &Limits) -> Result<SignOutcome, ProofError> {
    let v = Var::new(&b.name);
    let bad = || ProofError(format!("'{}' is not a polynomial in {} alone", f, b.name));
    let n = to_univariate(f.numer(), &v).ok_or_else(bad)?;
    let d = to_univariate(f.denom(), &v).ok_or_else(bad)?;
    let sample = interior_point(&b.interval);
    let numer =
        sturm_data(&n, &b.interval, &sample).ok_or_else(|| ProofError("zero numerator".into()))?;
    let denom = sturm_data(&d, &b.interval, &sample)
        .ok_or_else(|| ProofError("zero denominator".into()))?;
    if numer.roots == 0 && denom.roots == 0 {
        let sign = numer.sign.times(denom.sign);
        let proof = SturmProof {
            var: b.name.clone(),
            interval: b.interval.clone(),
            sample,
            numer,
            denom,
        };
        return Ok(SignOutcome::Proved {
            sign,
            proof: SignProof::Sturm(proof),
        });
    }
    Ok(SignOutcome::Counterexample(Box::new(counterexample(
        &n,
        &d,
        b,
        &sample,
        &limits.root_width,
    ))))
}

/// Odd-multiplicity part of `p`: where it changes sign.
fn odd_part(p: &Poly<Q>) -> Poly<Q> {
    p.square_free_decomposition()
        .into_iter()
        .filter(|(_, m)| m % 2 == 1)
        .fold(Poly::one(), |acc, (f, _)| acc.mul_ref(&f))
}

fn isolate(p: &Poly<Q>, iv: &Interval, width: &Q) -> Vec<RootInterval> {
    if p.is_constant() {
        return vec![];
    }
    snap(p, isolate_real_roots(p, iv, width).unwrap_or_default())
}

/// The rational with the smallest denominator in (a, b) (`None`: b = +∞),
/// a < b, by continued fractions.
fn simplest(a: &Q, b: Option<&Q>) -> Q {
    if a.is_negative() {
        return match b {
            Some(b) if b.is_positive() => Q::zero(),
            Some(b) => -simplest(&-b.clone(), Some(&-a.clone())),
            None => Q::zero(),
        };
    }
    let next = Q::from(a.floor()) + Q::one();
    if b.is_none_or(|b| &next < b) {
        return next;
    }
    let fl = Q::from(a.floor());
    let inv = |x: &Q| Q::one() / (x.clone() - fl.clone());
    // a, b lie in [fl, fl + 1); 1/(x − fl) reverses the order.
    let b = b.map(inv).unwrap_or_else(Q::one);
    let hi = (a != &fl).then(|| inv(a));
    fl + Q::one() / simplest(&b, hi.as_ref())
}

/// An isolating interval whose simplest rational is a root of the
/// square-free `p` becomes that exact root (the interval holds one root).
pub fn snap(p: &Poly<Q>, roots: Vec<RootInterval>) -> Vec<RootInterval> {
    let sq = p.square_free_part();
    roots
        .into_iter()
        .map(|r| match &r {
            RootInterval::Open { lo, hi } => {
                let c = simplest(lo, Some(hi));
                if lo < &c && &c < hi && sq.eval(&c).is_zero() {
                    RootInterval::Exact(c)
                } else {
                    r
                }
            }
            RootInterval::Exact(_) => r,
        })
        .collect()
}

fn sign_of(n: &Poly<Q>, d: &Poly<Q>, x: &Q) -> Sign {
    sign_at(n, x).times(sign_at(d, x))
}

/// Points strictly between (and beyond) the isolated roots, inside `iv`.
fn probes(roots: &[RootInterval], iv: &Interval) -> Vec<Q> {
    let half = Q::new(1, 2);
    let mut ends: Vec<(Q, Q)> = Vec::new();
    let lo = match &iv.lo {
        Bound::Open(a) | Bound::Closed(a) => Some(a.clone()),
        _ => None,
    };
    let hi = match &iv.hi {
        Bound::Open(b) | Bound::Closed(b) => Some(b.clone()),
        _ => None,
    };
    let mut prev = lo
        .clone()
        .unwrap_or_else(|| roots.first().map_or(Q::zero(), |r| r.lo() - &Q::one()));
    for r in roots {
        ends.push((prev.clone(), r.lo().clone()));
        prev = r.hi().clone();
    }
    let last = hi.unwrap_or_else(|| prev.clone() + Q::one() + Q::one());
    ends.push((prev, last));
    ends.into_iter()
        .map(|(a, b)| (a + b) * half.clone())
        .filter(|x| iv.contains(x))
        .collect()
}

fn counterexample(n: &Poly<Q>, d: &Poly<Q>, b: &VarBound, sample: &Q, width: &Q) -> Counterexample {
    let nd = n.mul_ref(d);
    let zeros = isolate(&nd.square_free_part(), &b.interval, width);
    let sign_changes = isolate(&odd_part(&nd), &b.interval, width);
    let reference_sign = sign_of(n, d, sample);
    let at = |x: &Q| vec![(b.name.clone(), x.clone())];
    let mut candidates = probes(&zeros, &b.interval);
    // A rational zero of the numerator is itself a witness (sign 0).
    candidates.extend(zeros.iter().filter_map(|r| match r {
        RootInterval::Exact(x) if d.eval(x) != Q::zero() => Some(x.clone()),
        _ => None,
    }));
    let witness = candidates
        .iter()
        .map(|x| (x, sign_of(n, d, x)))
        .find(|(x, s)| *s != reference_sign && d.eval(x) != Q::zero())
        .map(|(x, s)| (at(x), s));
    Counterexample {
        reference: at(sample),
        reference_sign,
        witness,
        var: b.name.clone(),
        sign_changes,
        zeros,
    }
}

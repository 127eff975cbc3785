//! Several variables, factored: each side (numerator, denominator) of a
//! reduced N/D written as unit · Π factors, every factor with its own sign
//! proof. A factor in one variable is proved by Sturm on that variable's
//! interval exactly as stated (open and infinite bounds included); the rest,
//! a factor in several variables, by Bernstein subdivision on the closed box
//! of its variables. This decides boxes Bernstein cannot: on the open cube
//! (−90°, 90°)³ the cosines 1 − t² vanish on the boundary, never inside, so
//! the closure has no strict Bernstein sign but each factor has a Sturm one.
//!
//! The one-variable factors are found exactly: for a variable v, group the
//! terms of p by their monomial in the other variables; each group is a
//! polynomial in v alone, and their gcd g(v) divides p (p = g·p'). This is
//! done for each variable in turn; what is left is the residual.
//!
//! When a one-variable factor has a root inside its interval the minor is
//! restricted to the line through the box's reference point along that
//! variable and decided by Sturm there: a sign change on the line is a
//! counterexample of the minor, with its exact locations.

use crate::bernstein::{PolyOutcome, prove_poly_on};
use crate::univariate::{self, sturm_data};
use crate::{
    BernsteinTree, Counterexample, Limits, PolySturm, SignOutcome, SignProof, VarBound,
    interior_point,
};
use rotorproof_field::{Field, OrderedField, Q, Sign};
use rotorproof_multipoly::{MPoly, Monomial, RatFunc, Var};
use rotorproof_poly::Poly;
use std::collections::BTreeMap;

/// A one-variable factor and its Sturm data on that variable's interval.
#[derive(Clone, Debug)]
pub struct SturmFactor {
    pub var: String,
    pub sample: Q,
    pub data: PolySturm,
}

/// A factor and why its sign is constant on the box.
#[derive(Clone, Debug)]
pub enum Factor {
    Sturm(SturmFactor),
    /// The residual: its variables and its subdivision tree on their closed box.
    Bernstein {
        vars: Vec<VarBound>,
        tree: BernsteinTree,
    },
}

impl Factor {
    /// The factor as a polynomial in its variables.
    pub fn poly(&self) -> MPoly {
        match self {
            Factor::Sturm(s) => lift(&s.data.poly, &Var::new(&s.var)),
            Factor::Bernstein { tree, .. } => tree.poly.clone(),
        }
    }

    pub fn sign(&self) -> Sign {
        match self {
            Factor::Sturm(s) => s.data.sign,
            Factor::Bernstein { tree, .. } => tree.sign,
        }
    }
}

/// p = unit · Π factors, with sign(p) = sign(unit) · Π sign(factor).
#[derive(Clone, Debug)]
pub struct FactoredSide {
    pub poly: MPoly,
    pub unit: Q,
    pub factors: Vec<Factor>,
    pub sign: Sign,
}

/// Factored proofs of the numerator and the denominator over `vars`.
#[derive(Clone, Debug)]
pub struct FactoredProof {
    pub vars: Vec<VarBound>,
    pub numer: FactoredSide,
    pub denom: FactoredSide,
}

/// Σ c_i v^i as a polynomial in v.
fn lift(p: &Poly<Q>, v: &Var) -> MPoly {
    MPoly::from_terms(
        p.coeffs()
            .iter()
            .enumerate()
            .map(|(i, c)| (Monomial::power(v.clone(), i as u32), c.clone())),
    )
}

/// The monic gcd of p's coefficients as polynomials in v alone (one per
/// monomial of the other variables): the largest factor of p in v only.
fn univariate_part(p: &MPoly, v: &Var) -> Poly<Q> {
    let mut groups: BTreeMap<Monomial, Vec<Q>> = BTreeMap::new();
    for (m, c) in p.terms() {
        let e = m.exponent(v) as usize;
        let rest = Monomial::new(m.factors().iter().filter(|(w, _)| w != v).cloned());
        let coeffs = groups.entry(rest).or_default();
        if coeffs.len() <= e {
            coeffs.resize(e + 1, Q::zero());
        }
        coeffs[e] = c.clone();
    }
    let mut g: Option<Poly<Q>> = None;
    for coeffs in groups.into_values() {
        let q = Poly::from_coeffs(coeffs);
        let next = match g {
            None => q.monic(),
            Some(g) => g.gcd(&q),
        };
        if next.is_constant() {
            return Poly::one();
        }
        g = Some(next);
    }
    g.unwrap_or_else(Poly::one)
}

/// One factor before its proof.
enum Piece {
    One(Var, Poly<Q>),
    Residual(MPoly),
}

/// p = unit · Π pieces.
fn split(p: &MPoly, bx: &[VarBound]) -> (Q, Vec<Piece>) {
    let mut rest = p.clone();
    let mut pieces = Vec::new();
    for b in bx {
        let v = Var::new(&b.name);
        if rest.degree_in(&v) == 0 {
            continue;
        }
        let g = univariate_part(&rest, &v);
        if g.is_constant() {
            continue;
        }
        // g divides rest by construction.
        if let Some(q) = rest.div_exact(&lift(&g, &v)) {
            rest = q;
            pieces.push(Piece::One(v, g));
        }
    }
    if let Some(c) = rest.as_constant() {
        return (c, pieces);
    }
    let unit = rest.unit();
    pieces.push(Piece::Residual(rest.normalized()));
    (unit, pieces)
}

/// Why a side has no factored proof.
enum Failed {
    /// The factor in `var` has a root inside its interval.
    Root(String),
    /// The residual takes the other sign at this point of its variables.
    Witness(Vec<(String, Q)>),
    Undecided,
}

fn bound_of<'a>(bx: &'a [VarBound], v: &Var) -> &'a VarBound {
    // Every variable of the side is a variable of the box (checked by prove_sign).
    bx.iter().find(|b| b.name == v.name()).unwrap_or(&bx[0])
}

fn prove_piece(
    piece: Piece,
    bx: &[VarBound],
    limits: &Limits,
    used: &mut usize,
) -> Result<Factor, Failed> {
    match piece {
        Piece::One(v, g) => {
            let b = bound_of(bx, &v);
            let sample = interior_point(&b.interval);
            let data =
                sturm_data(&g, &b.interval, &sample).ok_or_else(|| Failed::Root(b.name.clone()))?;
            if data.roots > 0 {
                return Err(Failed::Root(b.name.clone()));
            }
            Ok(Factor::Sturm(SturmFactor {
                var: b.name.clone(),
                sample,
                data,
            }))
        }
        Piece::Residual(r) => {
            let sub: Vec<VarBound> = bx
                .iter()
                .filter(|b| r.degree_in(&Var::new(&b.name)) > 0)
                .cloned()
                .collect();
            let budget = limits.max_subdivisions.saturating_sub(*used);
            let (out, n) = prove_poly_on(&r, &sub, budget).map_err(|_| Failed::Undecided)?;
            *used += n;
            match out {
                PolyOutcome::Proved(tree) => Ok(Factor::Bernstein { vars: sub, tree }),
                PolyOutcome::Witness(x) => Err(Failed::Witness(
                    sub.iter().map(|b| b.name.clone()).zip(x).collect(),
                )),
                PolyOutcome::Undecided => Err(Failed::Undecided),
            }
        }
    }
}

fn prove_side(
    p: &MPoly,
    bx: &[VarBound],
    limits: &Limits,
    used: &mut usize,
) -> Result<FactoredSide, Failed> {
    let (unit, pieces) = split(p, bx);
    let factors = pieces
        .into_iter()
        .map(|x| prove_piece(x, bx, limits, used))
        .collect::<Result<Vec<_>, _>>()?;
    let sign = factors.iter().fold(unit.sign(), |s, f| s.times(f.sign()));
    Ok(FactoredSide {
        poly: p.clone(),
        unit,
        factors,
        sign,
    })
}

/// The box's reference point (interior points of every bound).
fn reference(bx: &[VarBound]) -> Vec<(String, Q)> {
    bx.iter()
        .map(|b| (b.name.clone(), interior_point(&b.interval)))
        .collect()
}

fn sign_at(f: &RatFunc, point: &[(String, Q)]) -> Option<Sign> {
    let at: BTreeMap<Var, Q> = point
        .iter()
        .map(|(n, x)| (Var::new(n), x.clone()))
        .collect();
    f.eval(&at).map(|v| v.sign())
}

/// f on the line through the reference point along `var`: a Sturm
/// counterexample there is one of f (the other coordinates attached).
fn line_counterexample(
    f: &RatFunc,
    bx: &[VarBound],
    var: &str,
    limits: &Limits,
) -> Option<SignOutcome> {
    let rest: Vec<(String, Q)> = reference(bx)
        .into_iter()
        .filter(|(n, _)| n != var)
        .collect();
    let fixed: BTreeMap<Var, Q> = rest.iter().map(|(n, x)| (Var::new(n), x.clone())).collect();
    let line = f.substitute_all(&fixed)?;
    let b = bx.iter().find(|b| b.name == var)?;
    let SignOutcome::Counterexample(mut c) = univariate::prove(&line, b, limits).ok()? else {
        return None;
    };
    let full = |p: &mut Vec<(String, Q)>| {
        p.extend(rest.iter().cloned());
        p.sort_by_key(|(n, _)| bx.iter().position(|b| &b.name == n));
    };
    full(&mut c.reference);
    if let Some((p, _)) = c.witness.as_mut() {
        full(p);
    }
    Some(SignOutcome::Counterexample(c))
}

/// A residual witness moved into the full box: a counterexample when f's
/// sign there differs from its sign at the reference point.
fn residual_counterexample(
    f: &RatFunc,
    bx: &[VarBound],
    at: &[(String, Q)],
) -> Option<SignOutcome> {
    let refp = reference(bx);
    let mut w = refp.clone();
    for (n, x) in at {
        if let Some(slot) = w.iter_mut().find(|(m, _)| m == n) {
            slot.1 = x.clone();
        }
    }
    let (rs, ws) = (sign_at(f, &refp)?, sign_at(f, &w)?);
    (rs != ws).then(|| {
        let var = String::new();
        SignOutcome::Counterexample(Box::new(Counterexample {
            reference: refp,
            reference_sign: rs,
            witness: Some((w, ws)),
            var,
            sign_changes: vec![],
            zeros: vec![],
        }))
    })
}

/// A factored proof, a counterexample, or `None` (the method does not
/// decide: fall back to plain Bernstein).
pub(crate) fn prove(f: &RatFunc, bx: &[VarBound], limits: &Limits) -> Option<SignOutcome> {
    let mut used = 0;
    let failed = match prove_side(f.numer(), bx, limits, &mut used) {
        Ok(numer) => match prove_side(f.denom(), bx, limits, &mut used) {
            Ok(denom) => {
                let sign = numer.sign.times(denom.sign);
                let proof = FactoredProof {
                    vars: bx.to_vec(),
                    numer,
                    denom,
                };
                return Some(SignOutcome::Proved {
                    sign,
                    proof: SignProof::Factored(proof),
                });
            }
            Err(e) => e,
        },
        Err(e) => e,
    };
    match failed {
        Failed::Root(var) => line_counterexample(f, bx, &var, limits),
        Failed::Witness(at) => residual_counterexample(f, bx, &at),
        Failed::Undecided => None,
    }
}

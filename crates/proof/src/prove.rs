//! Which method decides a box: none for a constant, Sturm for one variable,
//! Bernstein or the factored method (each falling back on the other) for several.

use crate::{
    Counterexample, Limits, ProofError, SignOutcome, SignProof, VarBound, bernstein, factored,
    univariate,
};
use rotorproof_field::{Field, OrderedField, Q, Sign};
use rotorproof_multipoly::RatFunc;
use rotorproof_poly::Bound;

/// Decides whether `f` has one nonzero sign on `bx`: Sturm for one
/// variable, Bernstein subdivision for several.
pub fn prove_sign(
    f: &RatFunc,
    bx: &[VarBound],
    limits: &Limits,
) -> Result<SignOutcome, ProofError> {
    for v in f.variables() {
        if !bx.iter().any(|b| b.name == v.name()) {
            return Err(ProofError(format!(
                "variable '{}' has no bounds in the box",
                v.name()
            )));
        }
    }
    if let Some(b) = bx.iter().find(|b| b.interval.is_empty()) {
        return Err(ProofError(format!("the bounds of '{}' are empty", b.name)));
    }
    let used: Vec<VarBound> = bx
        .iter()
        .filter(|b| f.variables().iter().any(|v| v.name() == b.name))
        .cloned()
        .collect();
    match used.len() {
        0 => Ok(constant_outcome(f)),
        1 => univariate::prove(f, &used[0], limits),
        _ => several(f, &used, limits),
    }
}

/// Several variables. A closed box goes to Bernstein first (its proofs are
/// the stable certificates); an open or unbounded one, where Bernstein only
/// sees the closure, to the factored method first. Each falls back on the
/// other when it does not decide.
fn several(f: &RatFunc, bx: &[VarBound], limits: &Limits) -> Result<SignOutcome, ProofError> {
    let closed = |b: &Bound| matches!(b, Bound::Closed(_));
    if bx
        .iter()
        .all(|b| closed(&b.interval.lo) && closed(&b.interval.hi))
    {
        let out = bernstein::prove(f, bx, limits)?;
        return Ok(match out {
            SignOutcome::Undecided { .. } => factored::prove(f, bx, limits).unwrap_or(out),
            // A Bernstein witness locates nothing: a factor's root, when there is one, does.
            SignOutcome::Counterexample(_) => match factored::prove(f, bx, limits) {
                Some(SignOutcome::Counterexample(c)) if !c.sign_changes.is_empty() => {
                    SignOutcome::Counterexample(c)
                }
                _ => out,
            },
            proved => proved,
        });
    }
    match factored::prove(f, bx, limits) {
        Some(out) => Ok(out),
        None => bernstein::prove(f, bx, limits),
    }
}

fn constant_outcome(f: &RatFunc) -> SignOutcome {
    let c = f.as_constant().unwrap_or_else(Q::zero);
    let sign = c.sign();
    if sign == Sign::Zero {
        let cx = Counterexample {
            reference: vec![],
            reference_sign: Sign::Zero,
            witness: None,
            var: String::new(),
            sign_changes: vec![],
            zeros: vec![],
        };
        return SignOutcome::Counterexample(Box::new(cx));
    }
    SignOutcome::Proved {
        sign,
        proof: SignProof::Constant,
    }
}

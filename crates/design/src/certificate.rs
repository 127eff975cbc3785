//! Exact sign certificates for symbolic quantities such as the minors Δ_k of
//! a symbolic K_p.
//!
//! A polynomial whose variables are all positive and whose coefficients all
//! have one sign has that sign. A half-angle tangent t with the angle in
//! (−90°, 90°) ranges over (−1, 1); the substitution t = (1 − u)/(1 + u)
//! maps u ∈ (0, ∞) onto it, so after it u is one more positive variable
//! (1 − t² = 4u/(1+u)², 1 + t² = 2(1+u²)/(1+u)², cos α = 2u/(1+u²)).
//! Applying the test to numerator and denominator is a sufficient
//! certificate: when it fails the answer is "undecided", never a guess.

use rotorproof_field::{Field, OrderedField, Sign};
use rotorproof_multipoly::{MPoly, RatFunc, Var};
use std::collections::BTreeSet;

/// The sign of `r` for every assignment with the variables `positive` > 0
/// and each of `unit_half_tans` in (−1, 1), when certified; `None` when the
/// certificate does not apply (mixed coefficient signs, or another variable).
pub fn certify_sign(r: &RatFunc, positive: &[&str], unit_half_tans: &[&str]) -> Option<Sign> {
    if r.is_zero() {
        return Some(Sign::Zero);
    }
    let mut allowed: BTreeSet<Var> = positive.iter().map(|v| Var::new(v)).collect();
    let mut r = r.clone();
    for t in unit_half_tans {
        let u = RatFunc::var(format!("u_{t}").as_str());
        let t_of_u = (RatFunc::one() - u.clone()) / (RatFunc::one() + u);
        r = r.substitute_ratfunc(&Var::new(t), &t_of_u)?;
        allowed.insert(Var::new(&format!("u_{t}")));
    }
    Some(poly_sign(r.numer(), &allowed)?.times(poly_sign(r.denom(), &allowed)?))
}

/// The common sign of every coefficient of a nonzero `p` in `allowed` variables.
fn poly_sign(p: &MPoly, allowed: &BTreeSet<Var>) -> Option<Sign> {
    if !p.variables().is_subset(allowed) {
        return None;
    }
    let mut signs = p.terms().map(|(_, c)| c.sign());
    let first = signs.next()?;
    signs.all(|s| s == first).then_some(first)
}

/// The certified signs of `values` as a pattern, '?' where undecided.
pub fn certified_pattern(values: &[RatFunc], positive: &[&str], unit_half_tans: &[&str]) -> String {
    values
        .iter()
        .map(|v| certify_sign(v, positive, unit_half_tans).map_or('?', Sign::symbol))
        .collect()
}

//! Re-verification of Bernstein subdivision trees, written independently of
//! the prover: each leaf's coefficients come straight from the definition
//! b_I = Σ_{J ≤ I} Π_i C(I_i, J_i)/C(n_i, J_i) · a_J, with a_J the power
//! coefficients of p(lo + (hi − lo)·u) on the leaf box.
//!
//! Work is bounded before it is done: degrees, terms, coefficients per
//! leaf, depth and leaves are limited ([`Limits`]), and every leaf draws
//! (coefficients × terms) from the certificate's work budget.

use crate::minor;
use crate::read::{closed_box, proof_vars, sign_of, str_at};
use crate::strict::{Check, Limits, object, rational, small_uint};
use rotorproof_field::{OrderedField, Q, Sign};
use rotorproof_multipoly::{MPoly, Monomial, Var};
use serde_json::Value;
use std::cell::Cell;

pub(crate) fn terms(v: &Value, vars: &[Var], what: &str) -> Check<MPoly> {
    let arr = v
        .get("terms")
        .and_then(Value::as_array)
        .ok_or_else(|| format!("{what}: missing 'terms'"))?;
    if arr.len() > Limits::TERMS {
        return Err(format!(
            "{what}: too many terms ({}, limit {})",
            arr.len(),
            Limits::TERMS
        ));
    }
    let mut out = Vec::new();
    for t in arr {
        object(t, &format!("{what}: term"), &["c", "e"])?;
        let c = rational(
            t.get("c")
                .ok_or_else(|| format!("{what}: a term lacks 'c'"))?,
            what,
        )?;
        let e = t
            .get("e")
            .and_then(Value::as_array)
            .ok_or_else(|| format!("{what}: a term lacks 'e'"))?;
        if e.len() != vars.len() {
            return Err(format!(
                "{what}: a term has {} exponents for {} variables",
                e.len(),
                vars.len()
            ));
        }
        let exps: Check<Vec<u32>> = e.iter().map(|x| exponent(x, what)).collect();
        out.push((Monomial::new(vars.iter().cloned().zip(exps?)), c));
    }
    Ok(MPoly::from_terms(out))
}

/// An exponent within [`Limits::DEGREE`]: "invalid: degree too large" otherwise.
fn exponent(x: &Value, what: &str) -> Check<u32> {
    match x.as_u64() {
        Some(e) if e > Limits::DEGREE => Err(format!(
            "{what}: degree too large ({e}, limit {})",
            Limits::DEGREE
        )),
        _ => small_uint(x, Limits::DEGREE, &format!("{what}: exponent")).map(|e| e as u32),
    }
}

fn choose(n: u32, k: u32) -> Q {
    (0..k).fold(Q::from(1), |acc, i| {
        acc * Q::from(i64::from(n - i)) / Q::from(i64::from(i + 1))
    })
}

/// Every Bernstein coefficient of `p` on the box [lo, hi] has sign `want`.
fn leaf_ok(p: &MPoly, vars: &[Var], lo: &[Q], hi: &[Q], want: Sign) -> bool {
    let mut q = p.clone();
    for (i, v) in vars.iter().enumerate() {
        let x = MPoly::constant(lo[i].clone()) + MPoly::var(v.clone()).scale(&(&hi[i] - &lo[i]));
        q = q.substitute_poly(v, &x);
    }
    let n: Vec<u32> = vars.iter().map(|v| p.degree_in(v)).collect();
    let power: Vec<(Vec<u32>, Q)> = q
        .terms()
        .map(|(m, c)| (vars.iter().map(|v| m.exponent(v)).collect(), c.clone()))
        .collect();
    // weight[k][i][j] = C(i, j)/C(n_k, j), computed once per leaf.
    let weight: Vec<Vec<Vec<Q>>> = n
        .iter()
        .map(|&nk| {
            (0..=nk)
                .map(|i| (0..=i).map(|j| choose(i, j) / choose(nk, j)).collect())
                .collect()
        })
        .collect();
    let mut index = vec![0u32; vars.len()];
    loop {
        let b = power
            .iter()
            .filter(|(j, _)| j.iter().zip(&index).all(|(j, i)| j <= i))
            .fold(Q::from(0), |acc, (j, a)| {
                // The small weights first, then one product with the (large) coefficient.
                let w = (0..vars.len()).fold(Q::from(1), |w, k| {
                    w * weight[k][index[k] as usize][j[k] as usize].clone()
                });
                acc + w * a.clone()
            });
        if b.sign() != want {
            return false;
        }
        // Next multi-index (odometer); done when it wraps.
        let mut k = vars.len();
        loop {
            if k == 0 {
                return true;
            }
            k -= 1;
            if index[k] < n[k] {
                index[k] += 1;
                break;
            }
            index[k] = 0;
        }
    }
}

/// The polynomial, the leaf sign and the limits a tree walk draws on.
struct Walk<'a> {
    p: &'a MPoly,
    vars: &'a [Var],
    want: Sign,
    /// Work units one leaf costs.
    leaf_cost: u64,
    budget: &'a Cell<u64>,
    leaves: Cell<usize>,
}

/// Walks the tree over [lo, hi], checking splits and every leaf; returns the
/// number of leaves.
fn check_tree(w: &Walk, node: &Value, depth: usize, lo: Vec<Q>, hi: Vec<Q>) -> Check<usize> {
    let (p, vars, want) = (w.p, w.vars, w.want);
    if depth > Limits::DEPTH {
        return Err(format!("tree too deep (limit {})", Limits::DEPTH));
    }
    if let Some(s) = node.get("leaf") {
        object(node, "leaf", &["leaf"])?;
        w.leaves.set(w.leaves.get() + 1);
        if w.leaves.get() > Limits::LEAVES {
            return Err(format!("too many leaves (limit {})", Limits::LEAVES));
        }
        let left = w
            .budget
            .get()
            .checked_sub(w.leaf_cost)
            .ok_or("certificate too large: the work limit is exhausted")?;
        w.budget.set(left);
        let s = sign_of(s.as_str().ok_or("leaf sign is not a string")?)?;
        if s != want {
            return Err(format!(
                "a leaf claims {} in a tree of sign {}",
                s.symbol(),
                want.symbol()
            ));
        }
        return if leaf_ok(p, vars, &lo, &hi, want) {
            Ok(1)
        } else {
            Err("a leaf's Bernstein coefficients do not all have its sign".into())
        };
    }
    object(node, "split", &["split", "at", "lo", "hi"])?;
    let var = node
        .get("split")
        .and_then(Value::as_u64)
        .ok_or("a node is neither a leaf nor a split")? as usize;
    if var >= vars.len() {
        return Err(format!("split variable index {var} out of range"));
    }
    let at = rational(node.get("at").ok_or("a split lacks 'at'")?, "at")?;
    if !(lo[var] < at && at < hi[var]) {
        return Err(format!("split point {at} is not inside the box"));
    }
    let (low, high) = (
        node.get("lo").ok_or("a split lacks 'lo'")?,
        node.get("hi").ok_or("a split lacks 'hi'")?,
    );
    let (mut hi_l, mut lo_h) = (hi.clone(), lo.clone());
    hi_l[var] = at.clone();
    lo_h[var] = at;
    Ok(check_tree(w, low, depth + 1, lo, hi_l)? + check_tree(w, high, depth + 1, lo_h, hi)?)
}

/// One side (numerator or denominator): its polynomial and verified sign.
pub(crate) fn check_side(
    v: Option<&Value>,
    what: &str,
    vars: &[Var],
    lo: &[Q],
    hi: &[Q],
    budget: &Cell<u64>,
) -> Check<(MPoly, Sign)> {
    let v = v.ok_or_else(|| format!("missing '{what}'"))?;
    object(v, what, &["terms", "sign", "tree"])?;
    let p = terms(v, vars, what)?;
    let coeffs = vars
        .iter()
        .map(|x| u64::from(p.degree_in(x)) + 1)
        .try_fold(1u64, |acc, n| acc.checked_mul(n));
    let coeffs = coeffs.filter(|&c| c <= Limits::COEFFS);
    let coeffs = coeffs.ok_or_else(|| {
        format!(
            "{what}: too many Bernstein coefficients per leaf (limit {})",
            Limits::COEFFS
        )
    })?;
    let want = sign_of(&str_at(v, "sign")?)?;
    let tree = v
        .get("tree")
        .ok_or_else(|| format!("{what}: missing 'tree'"))?;
    let walk = Walk {
        p: &p,
        vars,
        want,
        leaf_cost: coeffs * (p.terms().len() as u64).max(1),
        budget,
        leaves: Cell::new(0),
    };
    check_tree(&walk, tree, 0, lo.to_vec(), hi.to_vec()).map_err(|e| format!("{what}: {e}"))?;
    Ok((p, want))
}

pub(crate) fn check_bernstein(
    minor: &str,
    p: &Value,
    vars: &[Value],
    budget: &Cell<u64>,
) -> Check<Sign> {
    object(
        p,
        "proof",
        &[
            "minor",
            "sign",
            "method",
            "vars",
            "numerator",
            "denominator",
        ],
    )?;
    let names = proof_vars(p)?;
    let (lo, hi) = closed_box(vars, &names)?;
    let vs: Vec<Var> = names.iter().map(|n| Var::new(n)).collect();
    let (n, sn) = check_side(p.get("numerator"), "numerator", &vs, &lo, &hi, budget)?;
    let (d, sd) = check_side(p.get("denominator"), "denominator", &vs, &lo, &hi, budget)?;
    minor::check_is(minor, &n, &d)?;
    Ok(sn.times(sd))
}

//! Re-verification of Bernstein subdivision trees, written independently of
//! the prover: each leaf's coefficients come straight from the definition
//! b_I = Σ_{J ≤ I} Π_i C(I_i, J_i)/C(n_i, J_i) · a_J, with a_J the power
//! coefficients of p(lo + (hi − lo)·u) on the leaf box.

use crate::{rational, sign_of, str_at, Check};
use rotorproof_field::{OrderedField, Q, Sign};
use rotorproof_multipoly::{MPoly, Monomial, Var};
use serde_json::Value;

pub(crate) fn terms(v: &Value, vars: &[Var], what: &str) -> Check<MPoly> {
    let arr = v.get("terms").and_then(Value::as_array).ok_or_else(|| format!("{what}: missing 'terms'"))?;
    let mut out = Vec::new();
    for t in arr {
        let c = rational(t.get("c").ok_or_else(|| format!("{what}: a term lacks 'c'"))?, what)?;
        let e = t.get("e").and_then(Value::as_array).ok_or_else(|| format!("{what}: a term lacks 'e'"))?;
        if e.len() != vars.len() {
            return Err(format!("{what}: a term has {} exponents for {} variables", e.len(), vars.len()));
        }
        let exps: Option<Vec<u32>> = e.iter().map(|x| x.as_u64().and_then(|x| u32::try_from(x).ok())).collect();
        let exps = exps.ok_or_else(|| format!("{what}: bad exponent"))?;
        out.push((Monomial::new(vars.iter().cloned().zip(exps)), c));
    }
    Ok(MPoly::from_terms(out))
}

fn choose(n: u32, k: u32) -> Q {
    (0..k).fold(Q::from(1), |acc, i| acc * Q::from(i64::from(n - i)) / Q::from(i64::from(i + 1)))
}

/// Every Bernstein coefficient of `p` on the box [lo, hi] has sign `want`.
fn leaf_ok(p: &MPoly, vars: &[Var], lo: &[Q], hi: &[Q], want: Sign) -> bool {
    let mut q = p.clone();
    for (i, v) in vars.iter().enumerate() {
        let x = MPoly::constant(lo[i].clone()) + MPoly::var(v.clone()).scale(&(&hi[i] - &lo[i]));
        q = q.substitute_poly(v, &x);
    }
    let n: Vec<u32> = vars.iter().map(|v| p.degree_in(v)).collect();
    let power: Vec<(Vec<u32>, Q)> = q.terms().map(|(m, c)| (vars.iter().map(|v| m.exponent(v)).collect(), c.clone())).collect();
    let mut index = vec![0u32; vars.len()];
    loop {
        let b = power.iter().filter(|(j, _)| j.iter().zip(&index).all(|(j, i)| j <= i)).fold(Q::from(0), |acc, (j, a)| {
            let w = (0..vars.len()).fold(Q::from(1), |w, k| w * choose(index[k], j[k]) / choose(n[k], j[k]));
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

/// Walks the tree over [lo, hi], checking splits and every leaf; returns the
/// number of leaves.
pub(crate) fn check_tree(node: &Value, p: &MPoly, vars: &[Var], lo: Vec<Q>, hi: Vec<Q>, want: Sign) -> Check<usize> {
    if let Some(s) = node.get("leaf") {
        let s = sign_of(s.as_str().ok_or("leaf sign is not a string")?)?;
        if s != want {
            return Err(format!("a leaf claims {} in a tree of sign {}", s.symbol(), want.symbol()));
        }
        return if leaf_ok(p, vars, &lo, &hi, want) {
            Ok(1)
        } else {
            Err("a leaf's Bernstein coefficients do not all have its sign".into())
        };
    }
    let var = node.get("split").and_then(Value::as_u64).ok_or("a node is neither a leaf nor a split")? as usize;
    if var >= vars.len() {
        return Err(format!("split variable index {var} out of range"));
    }
    let at = rational(node.get("at").ok_or("a split lacks 'at'")?, "at")?;
    if !(lo[var] < at && at < hi[var]) {
        return Err(format!("split point {at} is not inside the box"));
    }
    let (low, high) = (node.get("lo").ok_or("a split lacks 'lo'")?, node.get("hi").ok_or("a split lacks 'hi'")?);
    let (mut hi_l, mut lo_h) = (hi.clone(), lo.clone());
    hi_l[var] = at.clone();
    lo_h[var] = at;
    Ok(check_tree(low, p, vars, lo, hi_l, want)? + check_tree(high, p, vars, lo_h, hi, want)?)
}

/// One side (numerator or denominator): its polynomial and verified sign.
pub(crate) fn check_side(v: Option<&Value>, what: &str, vars: &[Var], lo: &[Q], hi: &[Q]) -> Check<(MPoly, Sign)> {
    let v = v.ok_or_else(|| format!("missing '{what}'"))?;
    let p = terms(v, vars, what)?;
    let want = sign_of(&str_at(v, "sign")?)?;
    let tree = v.get("tree").ok_or_else(|| format!("{what}: missing 'tree'"))?;
    check_tree(tree, &p, vars, lo.to_vec(), hi.to_vec(), want).map_err(|e| format!("{what}: {e}"))?;
    Ok((p, want))
}

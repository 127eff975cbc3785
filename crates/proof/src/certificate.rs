//! The certificate: what was proved and the proof data, as JSON.
//!
//! Format `rotorproof-certificate/1` (every number an exact rational as a
//! string, e.g. "-3/4"; polynomials as coefficient arrays, constant term first):
//!
//! ```text
//! { "format": "rotorproof-certificate/1",
//!   "model": string,
//!   "failure_geometry"?: { "columns": [[q23; 4]] (C_a, one column per rotor),
//!                          "weight": q (m·g), "f_max": q | null }
//!                        (present exactly when some family has "failed"),
//!   "families": [ {
//!       "name": "hover" | "cruise_x",
//!       "condition": string (e.g. "hover(psi symbolic, t_psi = tan(psi/2))"),
//!       "angle": "psi" | "theta",
//!       "degrees": { "lo": q, "lo_open": bool, "hi": q, "hi_open": bool },
//!       "variables": [ { "name": "t_psi", "lo": bound, "hi": bound } ],
//!       "minors": [string] (Δ_1 … Δ_k of K_p, as the multipoly crate prints them),
//!       "pattern": "+---",
//!       "proofs": [ one per minor, in order:
//!           { "minor": k, "sign": "+"|"-", "method": "constant", "value": q }
//!         | { "minor": k, "sign": "+"|"-", "method": "sturm", "var": name, "sample": q,
//!             "numerator": sturm, "denominator": sturm }
//!         | { "minor": k, "sign": "+"|"-", "method": "bernstein", "vars": [name],
//!             "numerator": bern, "denominator": bern }
//!         | { "minor": k, "sign": "+"|"-", "method": "factored", "vars": [name],
//!             "numerator": fside, "denominator": fside } ],
//!       "failed"?: [int] (failure families: the failed rotors, from 1; [] for none),
//!       "radicals"?: [ { "var": name, "square": q } ] } ] }
//! bound: { "open": q } | { "closed": q } | "-inf" | "+inf"
//! q23:   [q, q, q, q] (a + b√2 + c√3 + d√6)
//! sturm: { "coeffs": [q], "square_free": [q], "sturm": [[q]], "roots": 0, "sign": "+"|"-" }
//! bern:  { "terms": [ { "c": q, "e": [int] (exponent of each of "vars") } ], "sign": "+"|"-",
//!          "tree": node }
//! node:  { "leaf": "+"|"-" } | { "split": int (index into "vars"), "at": q, "lo": node, "hi": node }
//! fside: { "terms": [ { "c": q, "e": [int] (exponent of each of "vars") } ], "unit": q,
//!          "factors": [factor], "sign": "+"|"-" }
//! factor: { "method": "sturm", "var": name, "sample": q, "poly": sturm }
//!       | { "method": "bernstein", "vars": [name], "poly": bern }
//! ```
//!
//! A factored side claims terms = unit · Π factors (the checker multiplies
//! out and compares exactly) and sign = sign(unit) · Π factor signs. A Sturm
//! factor is a polynomial in its one variable with no root in that
//! variable's interval as stated (open or infinite bounds included), its
//! sample inside; a Bernstein factor is proved on the closed box of its
//! variables ([`crate::factored`]).
//!
//! A Bernstein tree's root box is the closure of the variables' bounds; a
//! split at `at` (strictly inside the current range of that variable) gives
//! the children [lo, at] and [at, hi], so the leaves cover the box. The
//! checker recomputes each leaf's Bernstein coefficients from the stored
//! terms and the leaf box and checks they all have the leaf's sign.
//!
//! What the checker (crates/certcheck) re-verifies, and its limits, are in
//! the README's certificate section: the proofs, and that the stated claim
//! (family kind, condition, angle, variables, degrees → t-bounds, radicals,
//! compensable failure pattern from "failure_geometry") is what they prove.
//! The t-interval is an exact or outer image of the degree bounds
//! ([`crate::angle`]); radical boxes come from [`crate::failure`].

use crate::{
    BernsteinNode, BernsteinProof, BernsteinTree, Bound, Interval, MinorOutcome, PatternProof,
    PolySturm, SignProof, SturmProof,
};
use rotorproof_airframe::Airframe;
use rotorproof_field::{Q, Q23, Sign};
use rotorproof_multipoly::Var;
use rotorproof_poly::Poly;
use serde_json::{Value, json};

pub const FORMAT: &str = "rotorproof-certificate/1";

/// One proved family as it goes into the certificate.
pub struct FamilyEntry<'a> {
    pub name: &'a str,
    pub condition: &'a str,
    pub angle: &'a str,
    pub degrees: &'a (Q, bool, Q, bool),
    pub proof: &'a PatternProof,
    /// Failure families: the failed rotors (from 1), written as "failed".
    pub failed: Option<&'a [usize]>,
    /// Variables standing for square roots and their squares, written as
    /// "radicals" when non-empty.
    pub radicals: &'a [(String, Q)],
}

impl<'a> FamilyEntry<'a> {
    /// The certificate entry of a family and its proof.
    pub fn of(f: &'a crate::families::Family, proof: &'a PatternProof) -> FamilyEntry<'a> {
        FamilyEntry {
            name: &f.name,
            condition: &f.condition,
            angle: &f.angle,
            degrees: &f.degrees,
            proof,
            failed: f.failed.as_deref(),
            radicals: &f.radicals,
        }
    }
}

fn q(x: &Q) -> Value {
    Value::String(x.to_string())
}

fn poly(p: &Poly<Q>) -> Value {
    Value::Array(p.coeffs().iter().map(q).collect())
}

fn sign(s: Sign) -> Value {
    Value::String(s.symbol().to_string())
}

fn bound(b: &Bound) -> Value {
    match b {
        Bound::NegInf => json!("-inf"),
        Bound::PosInf => json!("+inf"),
        Bound::Open(x) => json!({ "open": q(x) }),
        Bound::Closed(x) => json!({ "closed": q(x) }),
    }
}

fn interval(name: &str, iv: &Interval) -> Value {
    json!({ "name": name, "lo": bound(&iv.lo), "hi": bound(&iv.hi) })
}

fn sturm_json(s: &PolySturm) -> Value {
    json!({
        "coeffs": poly(&s.poly),
        "square_free": poly(&s.square_free),
        "sturm": s.sturm.iter().map(poly).collect::<Vec<_>>(),
        "roots": s.roots,
        "sign": sign(s.sign),
    })
}

fn sturm_proof(p: &SturmProof) -> Value {
    json!({ "method": "sturm", "var": p.var, "sample": q(&p.sample),
            "numerator": sturm_json(&p.numer), "denominator": sturm_json(&p.denom) })
}

fn node(n: &BernsteinNode) -> Value {
    match n {
        BernsteinNode::Leaf { sign: s } => json!({ "leaf": sign(*s) }),
        BernsteinNode::Split { var, at, children } => {
            json!({ "split": var, "at": q(at), "lo": node(&children[0]), "hi": node(&children[1]) })
        }
    }
}

fn bern_tree(t: &BernsteinTree, vars: &[Var]) -> Value {
    let terms: Vec<Value> = t
        .poly
        .terms()
        .map(|(m, c)| json!({ "c": q(c), "e": vars.iter().map(|v| m.exponent(v)).collect::<Vec<_>>() }))
        .collect();
    json!({ "terms": terms, "sign": sign(t.sign), "tree": node(&t.root) })
}

fn bernstein_proof(b: &BernsteinProof) -> Value {
    let vars: Vec<Var> = b.vars.iter().map(|v| Var::new(&v.name)).collect();
    json!({ "method": "bernstein", "vars": b.vars.iter().map(|v| v.name.clone()).collect::<Vec<_>>(),
            "numerator": bern_tree(&b.numer, &vars), "denominator": bern_tree(&b.denom, &vars) })
}

fn factor_json(f: &crate::Factor) -> Value {
    match f {
        crate::Factor::Sturm(s) => {
            json!({ "method": "sturm", "var": s.var, "sample": q(&s.sample), "poly": sturm_json(&s.data) })
        }
        crate::Factor::Bernstein { vars, tree } => {
            let vs: Vec<Var> = vars.iter().map(|v| Var::new(&v.name)).collect();
            json!({ "method": "bernstein", "vars": vars.iter().map(|v| v.name.clone()).collect::<Vec<_>>(),
                    "poly": bern_tree(tree, &vs) })
        }
    }
}

fn factored_side(s: &crate::FactoredSide, vars: &[Var]) -> Value {
    let terms: Vec<Value> = s
        .poly
        .terms()
        .map(|(m, c)| json!({ "c": q(c), "e": vars.iter().map(|v| m.exponent(v)).collect::<Vec<_>>() }))
        .collect();
    json!({ "terms": terms, "unit": q(&s.unit), "factors": s.factors.iter().map(factor_json).collect::<Vec<_>>(),
            "sign": sign(s.sign) })
}

fn factored_proof(f: &crate::FactoredProof) -> Value {
    let vars: Vec<Var> = f.vars.iter().map(|v| Var::new(&v.name)).collect();
    json!({ "method": "factored", "vars": f.vars.iter().map(|v| v.name.clone()).collect::<Vec<_>>(),
            "numerator": factored_side(&f.numer, &vars), "denominator": factored_side(&f.denom, &vars) })
}

/// The proof of minor `k` (from 1), or `None` when it was not proved.
fn minor_proof(k: usize, minor: &rotorproof_multipoly::RatFunc, o: &MinorOutcome) -> Option<Value> {
    let MinorOutcome::Proved { sign: s, proof } = o else {
        return None;
    };
    let mut v = match proof {
        SignProof::Constant => json!({ "method": "constant", "value": q(&minor.as_constant()?) }),
        SignProof::Sturm(p) => sturm_proof(p),
        SignProof::Bernstein(b) => bernstein_proof(b),
        SignProof::Factored(f) => factored_proof(f),
    };
    v["minor"] = json!(k);
    v["sign"] = sign(*s);
    Some(v)
}

fn family(f: &FamilyEntry) -> Option<Value> {
    let p = f.proof;
    let proofs: Option<Vec<Value>> = p
        .minors
        .iter()
        .zip(&p.outcomes)
        .enumerate()
        .map(|(i, (m, o))| minor_proof(i + 1, m, o))
        .collect();
    let (lo, lo_open, hi, hi_open) = f.degrees;
    let mut v = json!({
        "name": f.name,
        "condition": f.condition,
        "angle": f.angle,
        "degrees": { "lo": q(lo), "lo_open": lo_open, "hi": q(hi), "hi_open": hi_open },
        "variables": p.vars.iter().map(|v| interval(&v.name, &v.interval)).collect::<Vec<_>>(),
        "minors": p.minors.iter().map(|m| m.to_string()).collect::<Vec<_>>(),
        "pattern": p.pattern()?,
        "proofs": proofs?,
    });
    if let Some(failed) = f.failed {
        v["failed"] = json!(failed);
    }
    if !f.radicals.is_empty() {
        let r: Vec<Value> = f
            .radicals
            .iter()
            .map(|(n, sq)| json!({ "var": n, "square": q(sq) }))
            .collect();
        v["radicals"] = Value::Array(r);
    }
    Some(v)
}

fn q23(x: &Q23) -> Value {
    Value::Array(x.coords().iter().map(q).collect())
}

/// "failure_geometry" for the failure families of `a`: C_a's columns (one
/// per rotor, each [a, b, c, d] = a + b√2 + c√3 + d√6 per row thrust, roll,
/// pitch, yaw), the weight m·g and the thrust limit (null = none), from
/// which the checker decides each pattern's compensability itself.
pub fn failure_geometry(a: &Airframe) -> Value {
    let ca = a.effectiveness();
    let columns: Vec<Value> = (0..ca.cols())
        .map(|j| Value::Array((0..4).map(|i| q23(&ca[(i, j)])).collect()))
        .collect();
    json!({
        "columns": columns,
        "weight": q(&(a.mass.clone() * a.g.clone())),
        "f_max": a.f_max.as_ref().map_or(Value::Null, q),
    })
}

/// The certificate for `families`, or `None` if any of them is not fully
/// proved (only proofs are certified).
pub fn to_json(model: &str, families: &[FamilyEntry]) -> Option<Value> {
    let fams: Option<Vec<Value>> = families.iter().map(family).collect();
    Some(json!({ "format": FORMAT, "model": model, "families": fams? }))
}

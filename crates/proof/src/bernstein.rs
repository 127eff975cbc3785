//! Several variables: Bernstein expansion with de Casteljau subdivision, in
//! exact rationals, for the numerator and the denominator separately.
//!
//! On a box the polynomial lies between the least and the greatest of its
//! Bernstein coefficients, so coefficients of one strict sign prove that
//! sign on the (closed) box. Otherwise the box is halved along the next
//! variable (round robin) and both halves are tried, up to
//! [`Limits::max_subdivisions`] halvings ("undecided" beyond). Each box's
//! centre is evaluated exactly; a centre whose sign differs from the whole
//! box's centre is a counterexample (centres lie strictly inside the box, so
//! open bounds are respected). Open bounds are proved on their closure,
//! which is stronger.

use crate::tensor::{Tensor, split, to_bernstein, unit_power_tensor};
use crate::{Counterexample, Limits, ProofError, SignOutcome, SignProof, VarBound};
use rotorproof_field::{OrderedField, Q, Sign};
use rotorproof_multipoly::{MPoly, RatFunc, Var};
use rotorproof_poly::Bound;
use std::collections::BTreeMap;

/// A subdivision tree: a leaf whose Bernstein coefficients all have `sign`,
/// or a split of variable `var` (index into the box) at `at`, children low
/// then high.
#[derive(Clone, Debug)]
pub enum BernsteinNode {
    Leaf {
        sign: Sign,
    },
    Split {
        var: usize,
        at: Q,
        children: Box<[BernsteinNode; 2]>,
    },
}

impl BernsteinNode {
    pub fn leaves(&self) -> usize {
        match self {
            BernsteinNode::Leaf { .. } => 1,
            BernsteinNode::Split { children, .. } => children[0].leaves() + children[1].leaves(),
        }
    }
}

/// A polynomial and the tree proving its sign on the box.
#[derive(Clone, Debug)]
pub struct BernsteinTree {
    pub poly: MPoly,
    pub sign: Sign,
    pub root: BernsteinNode,
}

/// Trees for the numerator and the denominator over the box `vars`.
#[derive(Clone, Debug)]
pub struct BernsteinProof {
    pub vars: Vec<VarBound>,
    pub numer: BernsteinTree,
    pub denom: BernsteinTree,
}

pub(crate) enum PolyOutcome {
    Proved(BernsteinTree),
    Witness(Vec<Q>),
    Undecided,
}

struct Search<'a> {
    p: &'a MPoly,
    vars: Vec<Var>,
    sign: Sign,
    budget: usize,
    used: usize,
}

fn closed_box(bx: &[VarBound]) -> Result<(Vec<Q>, Vec<Q>), ProofError> {
    let end = |b: &Bound, name: &str| match b {
        Bound::Open(x) | Bound::Closed(x) => Ok(x.clone()),
        _ => Err(ProofError(format!(
            "'{name}' needs finite bounds for a Bernstein proof"
        ))),
    };
    let lo = bx
        .iter()
        .map(|b| end(&b.interval.lo, &b.name))
        .collect::<Result<Vec<_>, _>>()?;
    let hi = bx
        .iter()
        .map(|b| end(&b.interval.hi, &b.name))
        .collect::<Result<Vec<_>, _>>()?;
    Ok((lo, hi))
}

fn centre(lo: &[Q], hi: &[Q]) -> Vec<Q> {
    lo.iter()
        .zip(hi)
        .map(|(a, b)| (a + b) * Q::new(1, 2))
        .collect()
}

fn eval_at(p: &MPoly, vars: &[Var], x: &[Q]) -> Sign {
    let point: BTreeMap<Var, Q> = vars.iter().cloned().zip(x.iter().cloned()).collect();
    p.eval(&point).map_or(Sign::Zero, |v| v.sign())
}

fn common_sign(t: &Tensor) -> Option<Sign> {
    let first = t.data.first()?.sign();
    (first != Sign::Zero && t.data.iter().all(|c| c.sign() == first)).then_some(first)
}

/// Deeper boxes are tiny and their rationals huge: stop there (undecided).
const MAX_DEPTH: usize = 256;

enum Step {
    Node(BernsteinNode),
    Witness(Vec<Q>),
    OutOfBudget,
}

impl Search<'_> {
    fn node(&mut self, t: Tensor, lo: Vec<Q>, hi: Vec<Q>, depth: usize) -> Step {
        let c = centre(&lo, &hi);
        if eval_at(self.p, &self.vars, &c) != self.sign {
            return Step::Witness(c);
        }
        if common_sign(&t) == Some(self.sign) {
            return Step::Node(BernsteinNode::Leaf { sign: self.sign });
        }
        if self.used >= self.budget || depth >= MAX_DEPTH {
            return Step::OutOfBudget;
        }
        self.used += 1;
        let axes: Vec<usize> = (0..self.vars.len()).filter(|&i| t.dims[i] > 1).collect();
        let axis = axes[depth % axes.len()];
        let (tl, th) = split(&t, axis);
        let (mut hi_l, mut lo_h) = (hi.clone(), lo.clone());
        hi_l[axis] = c[axis].clone();
        lo_h[axis] = c[axis].clone();
        let low = match self.node(tl, lo, hi_l, depth + 1) {
            Step::Node(n) => n,
            other => return other,
        };
        let high = match self.node(th, lo_h, hi, depth + 1) {
            Step::Node(n) => n,
            other => return other,
        };
        Step::Node(BernsteinNode::Split {
            var: axis,
            at: c[axis].clone(),
            children: Box::new([low, high]),
        })
    }
}

fn prove_poly(p: &MPoly, vars: &[Var], lo: &[Q], hi: &[Q], budget: usize) -> (PolyOutcome, usize) {
    let sign = eval_at(p, vars, &centre(lo, hi));
    if sign == Sign::Zero {
        return (PolyOutcome::Witness(centre(lo, hi)), 0);
    }
    let t = to_bernstein(unit_power_tensor(p, vars, lo, hi));
    if p.is_constant() {
        return (
            PolyOutcome::Proved(BernsteinTree {
                poly: p.clone(),
                sign,
                root: BernsteinNode::Leaf { sign },
            }),
            0,
        );
    }
    let mut s = Search {
        p,
        vars: vars.to_vec(),
        sign,
        budget,
        used: 0,
    };
    let out = match s.node(t, lo.to_vec(), hi.to_vec(), 0) {
        Step::Node(root) => PolyOutcome::Proved(BernsteinTree {
            poly: p.clone(),
            sign,
            root,
        }),
        Step::Witness(x) => PolyOutcome::Witness(x),
        Step::OutOfBudget => PolyOutcome::Undecided,
    };
    (out, s.used)
}

/// One polynomial on the closure of `bx` (the residual of a factored proof).
pub(crate) fn prove_poly_on(
    p: &MPoly,
    bx: &[VarBound],
    budget: usize,
) -> Result<(PolyOutcome, usize), ProofError> {
    let (lo, hi) = closed_box(bx)?;
    let vars: Vec<Var> = bx.iter().map(|b| Var::new(&b.name)).collect();
    Ok(prove_poly(p, &vars, &lo, &hi, budget))
}

fn sign_of_f(f: &RatFunc, vars: &[Var], x: &[Q]) -> Sign {
    eval_at(f.numer(), vars, x).times(eval_at(f.denom(), vars, x))
}

pub(crate) fn prove(
    f: &RatFunc,
    bx: &[VarBound],
    limits: &Limits,
) -> Result<SignOutcome, ProofError> {
    let (lo, hi) = closed_box(bx)?;
    let vars: Vec<Var> = bx.iter().map(|b| Var::new(&b.name)).collect();
    let (n, used_n) = prove_poly(f.numer(), &vars, &lo, &hi, limits.max_subdivisions);
    let (d, used_d) = prove_poly(
        f.denom(),
        &vars,
        &lo,
        &hi,
        limits.max_subdivisions.saturating_sub(used_n),
    );
    let named = |x: &[Q]| {
        bx.iter()
            .map(|b| b.name.clone())
            .zip(x.iter().cloned())
            .collect::<Vec<_>>()
    };
    let c = centre(&lo, &hi);
    let reference_sign = sign_of_f(f, &vars, &c);
    let witness = |x: Vec<Q>, used: usize| {
        if sign_of_f(f, &vars, &x) == reference_sign {
            // Numerator and denominator flip together there: no witness for f.
            return SignOutcome::Undecided { subdivisions: used };
        }
        let cx = Counterexample {
            reference: named(&c),
            reference_sign,
            witness: Some((named(&x), sign_of_f(f, &vars, &x))),
            var: String::new(),
            sign_changes: vec![],
            zeros: vec![],
        };
        SignOutcome::Counterexample(Box::new(cx))
    };
    Ok(match (n, d) {
        (PolyOutcome::Proved(numer), PolyOutcome::Proved(denom)) => SignOutcome::Proved {
            sign: numer.sign.times(denom.sign),
            proof: SignProof::Bernstein(BernsteinProof {
                vars: bx.to_vec(),
                numer,
                denom,
            }),
        },
        (PolyOutcome::Witness(x), _) | (_, PolyOutcome::Witness(x)) => witness(x, used_n + used_d),
        _ => SignOutcome::Undecided {
            subdivisions: used_n + used_d,
        },
    })
}

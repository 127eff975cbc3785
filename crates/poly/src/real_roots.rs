//! Exact real-root counting and isolation by Sturm sequences, for polynomials
//! over an ordered (real) field, probed at rational points through `F::from_q`.
//!
//! Counting uses the square-free part `q` of `p` and its Sturm sequence. With
//! `V(x)` the number of sign changes (zeros skipped) along the sequence at `x`,
//! `V` is right-continuous and drops by one exactly at each root, so
//! `V(a) − V(b)` is the number of distinct roots in the half-open `(a, b]`,
//! whether or not `a` or `b` are roots; the other interval shapes follow by
//! testing the endpoints directly.

use crate::Poly;
use rotorproof_field::{Field, OrderedField, Q, Sign};

/// One end of an [`Interval`]: a rational point, open or closed, or infinity.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Bound {
    NegInf,
    Open(Q),
    Closed(Q),
    PosInf,
}

/// A real interval with rational (or infinite) ends, e.g. `(0, ∞)` or `[−1, 2)`.
/// Ends in the wrong order give the empty interval.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Interval {
    pub lo: Bound,
    pub hi: Bound,
}

impl Interval {
    pub fn new(lo: Bound, hi: Bound) -> Interval {
        Interval { lo, hi }
    }

    /// The whole real line.
    pub fn all() -> Interval {
        Interval::new(Bound::NegInf, Bound::PosInf)
    }

    /// `(a, b)`.
    pub fn open(a: Q, b: Q) -> Interval {
        Interval::new(Bound::Open(a), Bound::Open(b))
    }

    /// `[a, b]`.
    pub fn closed(a: Q, b: Q) -> Interval {
        Interval::new(Bound::Closed(a), Bound::Closed(b))
    }

    /// `(0, ∞)`.
    pub fn positive() -> Interval {
        Interval::new(Bound::Open(Q::zero()), Bound::PosInf)
    }

    /// `(−∞, 0)`.
    pub fn negative() -> Interval {
        Interval::new(Bound::NegInf, Bound::Open(Q::zero()))
    }

    pub fn contains(&self, x: &Q) -> bool {
        let above_lo = match &self.lo {
            Bound::NegInf => true,
            Bound::Open(a) => a < x,
            Bound::Closed(a) => a <= x,
            Bound::PosInf => false,
        };
        let below_hi = match &self.hi {
            Bound::PosInf => true,
            Bound::Open(b) => x < b,
            Bound::Closed(b) => x <= b,
            Bound::NegInf => false,
        };
        above_lo && below_hi
    }

    pub fn is_empty(&self) -> bool {
        use Bound::*;
        match (&self.lo, &self.hi) {
            (PosInf, _) | (_, NegInf) => true,
            (NegInf, _) | (_, PosInf) => false,
            (Closed(a), Closed(b)) => a > b,
            (Open(a) | Closed(a), Open(b) | Closed(b)) => a >= b,
        }
    }
}

/// A root-isolating interval: a rational root hit exactly, or an open
/// interval with rational ends containing exactly one (simple, distinct) root.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum RootInterval {
    Exact(Q),
    Open { lo: Q, hi: Q },
}

impl RootInterval {
    pub fn lo(&self) -> &Q {
        match self {
            RootInterval::Exact(x) => x,
            RootInterval::Open { lo, .. } => lo,
        }
    }

    pub fn hi(&self) -> &Q {
        match self {
            RootInterval::Exact(x) => x,
            RootInterval::Open { hi, .. } => hi,
        }
    }

    pub fn width(&self) -> Q {
        self.hi() - self.lo()
    }

    pub fn contains(&self, x: &Q) -> bool {
        match self {
            RootInterval::Exact(r) => r == x,
            RootInterval::Open { lo, hi } => lo < x && x < hi,
        }
    }
}

/// The exact sign of `p(x)` at a rational point.
pub fn sign_at<F: OrderedField>(p: &Poly<F>, x: &Q) -> Sign {
    p.eval(&F::from_q(x)).sign()
}

/// The sign of `p` on `(M, ∞)` for large `M` (`Zero` only for `p = 0`).
fn sign_at_pos_inf<F: OrderedField>(p: &Poly<F>) -> Sign {
    p.leading_coeff().map_or(Sign::Zero, F::sign)
}

/// The sign of `p` on `(−∞, −M)` for large `M`.
fn sign_at_neg_inf<F: OrderedField>(p: &Poly<F>) -> Sign {
    let s = sign_at_pos_inf(p);
    if p.degree().is_some_and(|d| d % 2 == 1) {
        s.flip()
    } else {
        s
    }
}

/// The Sturm sequence `p, p', −rem(p, p'), …` down to the last nonzero
/// remainder (a constant multiple of `gcd(p, p')`). Each member after the
/// first two is divided by the absolute value of its leading coefficient:
/// positive scaling leaves every sign, hence every count, unchanged and
/// keeps the numbers small. Empty for `p = 0`.
pub fn sturm_sequence<F: OrderedField>(p: &Poly<F>) -> Vec<Poly<F>> {
    signed_remainder_sequence(p, &p.derivative())
}

/// `a, b, −rem(a, b), …` with the positive normalisation described at
/// [`sturm_sequence`]; stops before the first zero. Empty when `a = 0`.
pub(crate) fn signed_remainder_sequence<F: OrderedField>(a: &Poly<F>, b: &Poly<F>) -> Vec<Poly<F>> {
    if a.is_zero() {
        return Vec::new();
    }
    let mut seq = vec![a.clone()];
    let mut next = b.clone();
    while !next.is_zero() {
        seq.push(next);
        let n = seq.len();
        let (_, r) = seq[n - 2]
            .div_rem(&seq[n - 1])
            .expect("sequence members are nonzero");
        next = match r.leading_coeff().map(|c| c.abs().inv().expect("nonzero")) {
            Some(k) => r.scale(&-k),
            None => Poly::zero(),
        };
    }
    seq
}

fn count_changes(signs: impl Iterator<Item = Sign>) -> usize {
    let mut last = Sign::Zero;
    let mut changes = 0;
    for s in signs.filter(|s| *s != Sign::Zero) {
        if last != Sign::Zero && s != last {
            changes += 1;
        }
        last = s;
    }
    changes
}

/// Sign changes along `seq` at the rational point `x`, zeros skipped.
pub fn sign_variations<F: OrderedField>(seq: &[Poly<F>], x: &Q) -> usize {
    let xf = F::from_q(x);
    count_changes(seq.iter().map(|p| p.eval(&xf).sign()))
}

pub(crate) fn variations_at_pos_inf<F: OrderedField>(seq: &[Poly<F>]) -> usize {
    count_changes(seq.iter().map(sign_at_pos_inf))
}

pub(crate) fn variations_at_neg_inf<F: OrderedField>(seq: &[Poly<F>]) -> usize {
    count_changes(seq.iter().map(sign_at_neg_inf))
}

/// Square-free part, its Sturm sequence, and the count in `(a, b]` helpers.
struct Sturm<F> {
    q: Poly<F>,
    seq: Vec<Poly<F>>,
}

impl<F: OrderedField> Sturm<F> {
    fn new(p: &Poly<F>) -> Sturm<F> {
        let q = p.square_free_part();
        let seq = sturm_sequence(&q);
        Sturm { q, seq }
    }

    fn var(&self, x: &Q) -> usize {
        sign_variations(&self.seq, x)
    }

    fn is_root(&self, x: &Q) -> bool {
        sign_at(&self.q, x) == Sign::Zero
    }

    /// Roots in `(a, b]` from the variations at its ends (`a` left of `b`).
    fn between(va: usize, vb: usize) -> usize {
        va.checked_sub(vb)
            .expect("Sturm variations do not increase left to right")
    }

    fn count(&self, iv: &Interval) -> usize {
        if iv.is_empty() {
            return 0;
        }
        let va = match &iv.lo {
            Bound::Open(a) | Bound::Closed(a) => self.var(a),
            _ => variations_at_neg_inf(&self.seq),
        };
        let vb = match &iv.hi {
            Bound::Open(b) | Bound::Closed(b) => self.var(b),
            _ => variations_at_pos_inf(&self.seq),
        };
        let mut n = Self::between(va, vb);
        if let Bound::Closed(a) = &iv.lo {
            n += usize::from(self.is_root(a));
        }
        if let Bound::Open(b) = &iv.hi {
            n -= usize::from(self.is_root(b));
        }
        n
    }
}

/// The number of DISTINCT real roots of `p` in `iv`, exactly. `None` for the
/// zero polynomial, which vanishes everywhere.
pub fn count_real_roots<F: OrderedField>(p: &Poly<F>, iv: &Interval) -> Option<usize> {
    if p.is_zero() {
        return None;
    }
    Some(Sturm::new(p).count(iv))
}

/// The number of real roots of `p` in `iv` counted with multiplicity, from
/// the square-free decomposition. `None` for the zero polynomial.
pub fn count_real_roots_with_multiplicity<F: OrderedField>(
    p: &Poly<F>,
    iv: &Interval,
) -> Option<usize> {
    if p.is_zero() {
        return None;
    }
    Some(
        p.square_free_decomposition()
            .iter()
            .map(|(f, m)| m * Sturm::new(f).count(iv))
            .sum(),
    )
}

/// A rational (integer) upper bound for `x ≥ 0`: the float guess is only a
/// starting point, the test is exact.
fn rational_upper_bound<F: OrderedField>(x: &F) -> Q {
    let guess = x.to_f64();
    let start = if guess.is_finite() && guess > 0.0 && guess < 1e15 {
        guess.ceil() as i64
    } else {
        1
    };
    let mut c = Q::from(start.max(1));
    while F::from_q(&c) < *x {
        c = c * Q::from(2);
    }
    c
}

/// A rational `B > 0` with every complex root `z` of `p` satisfying `|z| < B`
/// (Cauchy: `B = 1 + max |aᵢ/aₙ|`, each ratio rounded up to an integer).
/// `None` for the zero polynomial; 1 for nonzero constants.
pub fn cauchy_root_bound<F: OrderedField>(p: &Poly<F>) -> Option<Q> {
    let lc = p.leading_coeff()?;
    let lc_inv = lc.inv().expect("a trimmed leading coefficient is nonzero");
    let n = p.coeffs().len() - 1;
    let max = p.coeffs()[..n]
        .iter()
        .filter(|a| !a.is_zero())
        .map(|a| rational_upper_bound(&a.mul_ref(&lc_inv).abs()))
        .max()
        .unwrap_or_else(Q::zero);
    Some(Q::one() + max)
}

/// An open subinterval `(a, b)` still to be split, with the variations at its
/// ends and whether `b` is a root (so it is excluded from the count).
struct Pending {
    a: Q,
    b: Q,
    va: usize,
    vb: usize,
    b_is_root: bool,
}

enum Task {
    Split(Pending),
    Point(Q),
}

/// Disjoint isolating intervals for the distinct real roots of `p` in `iv`,
/// sorted left to right, each of width ≤ `width`. Rational roots met exactly
/// (at a closed end of `iv` or at a bisection point) come back as
/// [`RootInterval::Exact`]. `None` for the zero polynomial or `width ≤ 0`.
pub fn isolate_real_roots<F: OrderedField>(
    p: &Poly<F>,
    iv: &Interval,
    width: &Q,
) -> Option<Vec<RootInterval>> {
    if p.is_zero() || *width <= Q::zero() {
        return None;
    }
    let mut out = Vec::new();
    if iv.is_empty() {
        return Some(out);
    }
    let st = Sturm::new(p);
    let bound =
        cauchy_root_bound(&st.q).expect("the square-free part of a nonzero polynomial is nonzero");
    if let Bound::Closed(a) = &iv.lo
        && st.is_root(a)
    {
        out.push(RootInterval::Exact(a.clone()));
    }
    // Every root lies strictly inside (−B, B), so clipping loses nothing.
    let a = match &iv.lo {
        Bound::Open(a) | Bound::Closed(a) => a.clone().max(-bound.clone()),
        _ => -bound.clone(),
    };
    let b = match &iv.hi {
        Bound::Open(b) | Bound::Closed(b) => b.clone().min(bound.clone()),
        _ => bound.clone(),
    };
    if a < b {
        let first = Pending {
            va: st.var(&a),
            vb: st.var(&b),
            b_is_root: st.is_root(&b),
            a,
            b: b.clone(),
        };
        bisect(&st, first, width, &mut out);
    }
    // In the degenerate [b, b] the low end has already reported b.
    let reported_at_lo = matches!((&iv.lo, &iv.hi), (Bound::Closed(a), Bound::Closed(b)) if a == b);
    if let Bound::Closed(b) = &iv.hi
        && st.is_root(b)
        && !reported_at_lo
    {
        out.push(RootInterval::Exact(b.clone()));
    }
    Some(out)
}

/// Depth-first bisection, left half first, so the output comes out sorted.
fn bisect<F: OrderedField>(st: &Sturm<F>, first: Pending, width: &Q, out: &mut Vec<RootInterval>) {
    let mut stack = vec![Task::Split(first)];
    let half = Q::new(1, 2);
    while let Some(task) = stack.pop() {
        let seg = match task {
            Task::Point(m) => {
                out.push(RootInterval::Exact(m));
                continue;
            }
            Task::Split(seg) => seg,
        };
        let n = Sturm::<F>::between(seg.va, seg.vb) - usize::from(seg.b_is_root);
        if n == 0 {
            continue;
        }
        if n == 1 && &seg.b - &seg.a <= *width {
            out.push(RootInterval::Open {
                lo: seg.a,
                hi: seg.b,
            });
            continue;
        }
        let m = (&seg.a + &seg.b) * half.clone();
        let (vm, m_is_root) = (st.var(&m), st.is_root(&m));
        stack.push(Task::Split(Pending {
            a: m.clone(),
            b: seg.b,
            va: vm,
            vb: seg.vb,
            b_is_root: seg.b_is_root,
        }));
        if m_is_root {
            stack.push(Task::Point(m.clone()));
        }
        stack.push(Task::Split(Pending {
            a: seg.a,
            b: m,
            va: seg.va,
            vb: vm,
            b_is_root: m_is_root,
        }));
    }
}

//! Multivariate gcd over Q, computed on integer polynomials.
//!
//! Strategy, cheapest first (every step is exact; heuristics are verified):
//! 1. constants, monomial factors and variables present in only one operand
//!    are peeled off structurally (the gcd cannot contain such a variable,
//!    so it is the gcd of the coefficients with respect to it);
//! 2. modular images give a rigorous upper bound on the gcd's degree in each
//!    variable; a zero bound removes the variable the same way, and bounds of
//!    zero everywhere prove coprimality without any big arithmetic;
//! 3. trial division when one operand may itself be the gcd;
//! 4. for small inputs the heuristic GCDHEU (evaluate at a large integer,
//!    recurse, rebuild ξ-adically), whose cost grows exponentially with the
//!    number of variables; otherwise, or when it gives up, Brown's modular
//!    algorithm ([`crate::modgcd`]). Either candidate is accepted only if it
//!    divides both operands AND reaches the degree bounds in every variable,
//!    which proves it is the gcd (a common divisor of maximal degree);
//! 5. failing all that, the subresultant PRS over Z[rest][x], always correct
//!    but prone to coefficient growth.

use crate::modgcd::{inv_mod, modular_gcd};
use crate::sparse::{Sparse, Z};
use crate::var::{Monomial, Var};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::collections::BTreeSet;

fn one() -> Z {
    Z::constant(BigInt::one())
}

/// The gcd over Q of two integer polynomials, normalised: integer-primitive
/// with a positive leading coefficient (zero only when both are zero).
pub(crate) fn zgcd(a: &Z, b: &Z) -> Z {
    if a.is_zero() {
        return b.normalized();
    }
    if b.is_zero() {
        return a.normalized();
    }
    if a.is_constant() || b.is_constant() {
        return one();
    }
    let (ma, mb) = (a.monomial_content(), b.monomial_content());
    let m = ma.gcd(&mb);
    let a1 = strip_monomial(a, &ma);
    let b1 = strip_monomial(b, &mb);
    let g = core(&a1, &b1);
    g.mul_term(&m, &BigInt::one()).normalized()
}

fn strip_monomial(p: &Z, m: &Monomial) -> Z {
    if m.is_one() {
        return p.normalized();
    }
    // `m` is the monomial content, so it divides every term.
    p.div_monomial(m).unwrap_or_else(|| p.clone()).normalized()
}

/// gcd of normalised polynomials without monomial factors.
fn core(a: &Z, b: &Z) -> Z {
    if a.is_constant() || b.is_constant() {
        return one();
    }
    if a == b {
        return a.clone();
    }
    let (va, vb) = (a.variables(), b.variables());
    let only_a: BTreeSet<Var> = va.difference(&vb).cloned().collect();
    let only_b: BTreeSet<Var> = vb.difference(&va).cloned().collect();
    if !only_a.is_empty() || !only_b.is_empty() {
        return gcd_of_coeffs(a, &only_a, b, &only_b);
    }
    let vars: Vec<Var> = va.into_iter().collect();
    let mut bounds = degree_bounds(a, b, &vars, 0);
    let absent: BTreeSet<Var> = vars
        .iter()
        .zip(&bounds)
        .filter(|(_, d)| **d == 0)
        .map(|(v, _)| v.clone())
        .collect();
    if absent.len() == vars.len() {
        return one();
    }
    if !absent.is_empty() {
        return gcd_of_coeffs(a, &absent, b, &absent);
    }
    let reaches =
        |h: &Z, bounds: &[u32]| vars.iter().zip(bounds).all(|(v, d)| h.degree_in(v) == *d);
    // One operand may be the gcd itself (common when reducing fractions).
    for (x, y) in [(b, a), (a, b)] {
        if reaches(x, &bounds) && y.div_exact(x).is_some() {
            return x.clone();
        }
    }
    // The heuristic is fastest on small inputs but grows exponentially with
    // the number of variables; the modular method scales.
    let small = vars.len() <= 2 || {
        // Evaluation sizes in the heuristic grow like this product.
        let spread: u64 = vars
            .iter()
            .map(|v| 1 + a.degree_in(v).max(b.degree_in(v)) as u64)
            .product();
        a.terms.len() + b.terms.len() <= HEU_MAX_TERMS && spread <= HEU_MAX_SPREAD
    };
    let mut refined = false;
    for method in [Method::Heuristic, Method::Modular] {
        let found = match method {
            Method::Heuristic if small => {
                let mut budget = HEU_BUDGET;
                heu(a, b, &mut budget)
            }
            Method::Heuristic => None,
            Method::Modular => modular_gcd(a, b, &vars),
        };
        let Some(h) = found.map(|h| h.normalized()) else {
            continue;
        };
        if reaches(&h, &bounds) {
            return h;
        }
        // A common divisor short of the bounds: either the bounds came from
        // unlucky points (retry them once) or the candidate is not maximal.
        if !refined {
            refined = true;
            let fresh = degree_bounds(a, b, &vars, 1);
            bounds
                .iter_mut()
                .zip(fresh)
                .for_each(|(d, f)| *d = (*d).min(f));
            if reaches(&h, &bounds) {
                return h;
            }
        }
    }
    prs(a, b)
}

#[derive(Clone, Copy)]
enum Method {
    Heuristic,
    Modular,
}

/// Seeds for the evaluation points of [`degree_bounds`], one per attempt.
const SEEDS: [u64; 2] = [0x0DDB_1A5E_5BAD_5EED, 0x7F4A_7C15_F39C_C060];

/// The gcd when it is known not to involve the variables `sa` (in `a`) and
/// `sb` (in `b`): then it divides every coefficient with respect to them.
fn gcd_of_coeffs(a: &Z, sa: &BTreeSet<Var>, b: &Z, sb: &BTreeSet<Var>) -> Z {
    let mut parts = a.coeffs_wrt(sa);
    parts.extend(b.coeffs_wrt(sb));
    gcd_many(parts)
}

/// The gcd of a list, smallest first so it collapses to 1 early.
pub(crate) fn gcd_many(mut parts: Vec<Z>) -> Z {
    parts.retain(|p| !p.is_zero());
    parts.sort_by_key(|p| p.terms.len());
    let mut it = parts.into_iter();
    let Some(first) = it.next() else {
        return Z::zero();
    };
    let mut g = first.normalized();
    for p in it {
        if g.is_constant() {
            return one();
        }
        g = zgcd(&g, &p);
    }
    g
}

// ---------------------------------------------------------------------------
// Degree bounds from modular images.

const PRIMES: [u64; 2] = [2_147_483_647, 2_147_483_629];

/// A deterministic generator (splitmix64): results never depend on it, only
/// the speed does, and determinism keeps runs reproducible.
struct SplitMix(u64);

impl SplitMix {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
}

fn mod_p(c: &BigInt, p: u64) -> u64 {
    c.mod_floor(&BigInt::from(p)).to_u64().unwrap_or(0)
}

/// Upper bounds on `deg_v gcd(a, b)` for each `v` in `vars`.
///
/// For `x` among the variables, the others are set to random residues mod
/// p. When neither leading coefficient in `x` vanishes there, the image of
/// the gcd keeps its `x`-degree and divides both images, so the degree of the
/// images' gcd bounds it from above. Unlucky points (or primes) only weaken
/// the bound; `attempt` picks fresh ones so that a caller can retry.
fn degree_bounds(a: &Z, b: &Z, vars: &[Var], attempt: usize) -> Vec<u32> {
    let (ea, eb) = (Exps::new(a, vars), Exps::new(b, vars));
    let mut bounds: Vec<u32> = ea
        .degs
        .iter()
        .zip(&eb.degs)
        .map(|(x, y)| *x.min(y))
        .collect();
    let p = PRIMES[attempt % PRIMES.len()];
    let mut rng = SplitMix(
        SEEDS[attempt % SEEDS.len()] ^ ((a.terms.len() as u64) << 20) ^ b.terms.len() as u64,
    );
    let point: Vec<u64> = vars.iter().map(|_| 1 + rng.next() % (p - 1)).collect();
    let (va, vb) = (ea.values(&point, p), eb.values(&point, p));
    for (k, bound) in bounds.iter_mut().enumerate() {
        let ia = ea.image(&va, &point, k, p);
        let ib = eb.image(&vb, &point, k, p);
        let lucky =
            degree(&ia) == Some(ea.degs[k] as usize) && degree(&ib) == Some(eb.degs[k] as usize);
        if lucky {
            let d = degree(&gcd_mod(ia, ib, p)).unwrap_or(0) as u32;
            *bound = (*bound).min(d);
        }
    }
    bounds
}

/// Exponent vectors over `vars`, computed once for all primes and points.
struct Exps<'a> {
    terms: Vec<(Vec<u32>, &'a BigInt)>,
    degs: Vec<u32>,
}

impl<'a> Exps<'a> {
    fn new(a: &'a Z, vars: &[Var]) -> Exps<'a> {
        let mut degs = vec![0u32; vars.len()];
        let terms = a
            .terms
            .iter()
            .map(|(m, c)| {
                let mut ex = vec![0u32; vars.len()];
                for (v, e) in m.factors() {
                    if let Ok(i) = vars.binary_search(v) {
                        ex[i] = *e;
                        degs[i] = degs[i].max(*e);
                    }
                }
                (ex, c)
            })
            .collect();
        Exps { terms, degs }
    }

    /// Each term's value at `point`, mod p.
    fn values(&self, point: &[u64], p: u64) -> Vec<u64> {
        let powers = power_table(point, &self.degs, p);
        self.terms
            .iter()
            .map(|(ex, c)| {
                ex.iter()
                    .enumerate()
                    .fold(mod_p(c, p), |acc, (i, e)| acc * powers[i][*e as usize] % p)
            })
            .collect()
    }

    /// The univariate image in variable `k` (dense, index = power) with the
    /// others at `point`: each term's value with its `x_k` factor divided out.
    fn image(&self, values: &[u64], point: &[u64], k: usize, p: u64) -> Vec<u64> {
        let inv = inv_mod(point[k], p);
        let inv_powers = power_table(&[inv], &[self.degs[k]], p).swap_remove(0);
        let mut out = vec![0u64; self.degs[k] as usize + 1];
        for ((ex, _), val) in self.terms.iter().zip(values) {
            let e = ex[k] as usize;
            out[e] = (out[e] + val * inv_powers[e]) % p;
        }
        trim(&mut out);
        out
    }
}

/// `table[i][e] = x_i^e mod p` for `e <= degs[i]`.
fn power_table(x: &[u64], degs: &[u32], p: u64) -> Vec<Vec<u64>> {
    x.iter()
        .zip(degs)
        .map(|(xi, d)| {
            let mut row = Vec::with_capacity(*d as usize + 1);
            let mut acc = 1u64;
            for _ in 0..=*d {
                row.push(acc);
                acc = acc * xi % p;
            }
            row
        })
        .collect()
}

fn trim(v: &mut Vec<u64>) {
    while v.last() == Some(&0) {
        v.pop();
    }
}

fn degree(v: &[u64]) -> Option<usize> {
    v.iter().rposition(|c| *c != 0)
}

/// Euclid's algorithm over Z/p (only the degree of the result is used).
fn gcd_mod(mut a: Vec<u64>, mut b: Vec<u64>, p: u64) -> Vec<u64> {
    trim(&mut a);
    trim(&mut b);
    while !b.is_empty() {
        let db = b.len() - 1;
        let inv = inv_mod(b[db], p);
        while a.len() > db {
            let da = a.len() - 1;
            let f = a[da] * inv % p;
            for (i, bc) in b.iter().enumerate() {
                let idx = da - db + i;
                a[idx] = (a[idx] + p - f * bc % p) % p;
            }
            trim(&mut a);
        }
        std::mem::swap(&mut a, &mut b);
    }
    a
}

// ---------------------------------------------------------------------------
// GCDHEU (Char, Geddes & Gonnet), as in the multivariate form used by
// computer algebra systems, with a global attempt budget and a size cap so a
// failing heuristic costs little before the modular method takes over.

const HEU_BUDGET: u32 = 24;
/// Inputs up to this many terms in total try the heuristic first.
const HEU_MAX_TERMS: usize = 60;
/// ... and at most this product of (degree + 1) over the variables.
const HEU_MAX_SPREAD: u64 = 1 << 10;
const HEU_MAX_BITS: u64 = 20_000;

/// A common divisor of `f` and `g` (meant to be their gcd, integer content
/// included), or `None` when the heuristic gives up.
fn heu(f: &Z, g: &Z, budget: &mut u32) -> Option<Z> {
    if f.is_zero() || g.is_zero() {
        return None;
    }
    let c = f.int_content().gcd(&g.int_content());
    if f.is_constant() || g.is_constant() {
        return Some(Z::constant(c));
    }
    let f = divide_ints(f, &c);
    let g = divide_ints(g, &c);
    let x = f.variables().union(&g.variables()).next().cloned()?;
    let (nf, ng) = (f.max_norm(), g.max_norm());
    let lf = f.leading().map(|t| t.1.abs()).unwrap_or_else(BigInt::one);
    let lg = g.leading().map(|t| t.1.abs()).unwrap_or_else(BigInt::one);
    let bound: BigInt = BigInt::from(2) * (&nf).min(&ng) + 29u32;
    let mut xi = (&bound).min(&(BigInt::from(99) * bound.sqrt())).clone();
    xi = xi.max(BigInt::from(2) * (&nf / &lf).min(&ng / &lg) + 2u32);
    for _ in 0..6 {
        if *budget == 0 || xi.bits() > HEU_MAX_BITS {
            return None;
        }
        *budget -= 1;
        let ff = f.eval_var(&x, &xi);
        let gg = g.eval_var(&x, &xi);
        if !ff.is_zero()
            && !gg.is_zero()
            && let Some(hh) = heu(&ff, &gg, budget)
        {
            let h = interpolate(&hh, &x, &xi).int_primitive();
            if !h.is_zero() && f.div_exact(&h).is_some() && g.div_exact(&h).is_some() {
                return Some(h.scale(&c));
            }
        }
        xi = &xi * BigInt::from(73794) * xi.sqrt().sqrt() / BigInt::from(27011);
    }
    None
}

/// The heuristic with a fresh budget, normalised (tests cross-check it).
pub(crate) fn heu_top(a: &Z, b: &Z) -> Option<Z> {
    let mut budget = HEU_BUDGET;
    heu(a, b, &mut budget).map(|h| h.normalized())
}

fn divide_ints(p: &Z, c: &BigInt) -> Z {
    if c.is_one() {
        return p.clone();
    }
    Sparse {
        terms: p.terms.iter().map(|(m, d)| (m.clone(), d / c)).collect(),
    }
}

/// Rebuilds `h(x)` from its value `h(ξ)` by the symmetric ξ-adic expansion
/// of each integer coefficient.
fn interpolate(h: &Z, x: &Var, xi: &BigInt) -> Z {
    let half = xi / BigInt::from(2);
    let mut rest = h.clone();
    let mut out = Vec::new();
    let mut i = 0u32;
    while !rest.is_zero() {
        let mut digit = Vec::new();
        let mut next = Vec::new();
        for (m, c) in &rest.terms {
            let mut r = c.mod_floor(xi);
            if r > half {
                r -= xi;
            }
            let q = (c - &r) / xi;
            if !r.is_zero() {
                digit.push((m.clone(), r));
            }
            if !q.is_zero() {
                next.push((m.clone(), q));
            }
        }
        let p = Monomial::power(x.clone(), i);
        out.extend(digit.into_iter().map(|(m, c)| (m.mul(&p), c)));
        rest = Sparse { terms: next };
        i += 1;
    }
    Sparse::from_terms(out)
}

// ---------------------------------------------------------------------------
// Subresultant PRS over Z[rest][x].

type UPoly = Vec<Z>;

/// Always-correct fallback; inputs nonzero and integer-primitive.
pub(crate) fn prs(a: &Z, b: &Z) -> Z {
    // The main variable: smallest combined degree keeps the sequence short.
    let vars = a.variables();
    let x = vars
        .iter()
        .filter(|v| a.degree_in(v) > 0 && b.degree_in(v) > 0)
        .min_by_key(|v| a.degree_in(v) + b.degree_in(v))
        .cloned();
    let Some(x) = x else { return one() };
    let (ua, ca) = primitive_x(a.coeffs_in(&x));
    let (ub, cb) = primitive_x(b.coeffs_in(&x));
    let c = zgcd(&ca, &cb);
    let (u, v) = if ua.len() >= ub.len() {
        (ua, ub)
    } else {
        (ub, ua)
    };
    let last = subresultant_last(u, v);
    let g = if last.len() <= 1 {
        one()
    } else {
        Z::from_coeffs_in(&x, &primitive_x(last).0)
    };
    g.mul(&c).normalized()
}

/// Splits off the content in Z[rest]: `(p / cont, cont)`.
fn primitive_x(p: UPoly) -> (UPoly, Z) {
    let cont = gcd_many(p.clone());
    if cont.is_constant() {
        return (p, one());
    }
    let q = p
        .iter()
        .map(|c| c.div_exact(&cont).unwrap_or_else(|| c.clone()))
        .collect();
    (q, cont)
}

fn trim_u(p: &mut UPoly) {
    while p.last().is_some_and(|c| c.is_zero()) {
        p.pop();
    }
}

/// `lc(v)^(deg u - deg v + 1) * u  mod  v`.
fn prem(u: &UPoly, v: &UPoly) -> UPoly {
    let mut r = u.clone();
    let dv = v.len() - 1;
    let lv = &v[dv];
    let mut steps = (u.len() - v.len() + 1) as u32;
    while r.len() > dv {
        let dr = r.len() - 1;
        let lr = r[dr].clone();
        for c in r.iter_mut() {
            *c = c.mul(lv);
        }
        for (j, vc) in v.iter().enumerate() {
            let idx = dr - dv + j;
            r[idx] = r[idx].sub(&lr.mul(vc));
        }
        trim_u(&mut r);
        steps = steps.saturating_sub(1);
    }
    if steps > 0 {
        let f = lv.pow(steps);
        for c in r.iter_mut() {
            *c = c.mul(&f);
        }
    }
    r
}

/// The last nonzero element of the subresultant PRS of `u`, `v`
/// (`deg u >= deg v`, `v != 0`): its primitive part is the primitive gcd.
///
/// Divisions by `g·h^δ` are exact by the subresultant theorem; if one ever
/// were not, dividing by the content instead keeps the gcd all the same.
fn subresultant_last(mut u: UPoly, mut v: UPoly) -> UPoly {
    let mut g = one();
    let mut h = one();
    loop {
        if v.len() <= 1 {
            return v;
        }
        let delta = (u.len() - v.len()) as u32;
        let r = prem(&u, &v);
        if r.is_empty() {
            return v;
        }
        let divisor = g.mul(&h.pow(delta));
        let next = r
            .iter()
            .map(|c| c.div_exact(&divisor))
            .collect::<Option<UPoly>>();
        u = v;
        v = next.unwrap_or_else(|| primitive_x(r).0);
        g = u[u.len() - 1].clone();
        h = match delta {
            0 => h,
            1 => g.clone(),
            d => g
                .pow(d)
                .div_exact(&h.pow(d - 1))
                .unwrap_or_else(|| g.pow(d)),
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn z(terms: &[(&[(&str, u32)], i64)]) -> Z {
        Sparse::from_terms(
            terms
                .iter()
                .map(|(m, c)| {
                    (
                        Monomial::new(m.iter().map(|(v, e)| (Var::new(v), *e))),
                        BigInt::from(*c),
                    )
                })
                .collect(),
        )
    }

    #[test]
    fn prs_and_heu_agree_on_a_planted_factor() {
        // (x + y + 1) * (x - y^2) and (x + y + 1) * (x*y + 3)
        let f = z(&[(&[("x", 1)], 1), (&[("y", 1)], 1), (&[], 1)]);
        let a = f.mul(&z(&[(&[("x", 1)], 1), (&[("y", 2)], -1)]));
        let b = f.mul(&z(&[(&[("x", 1), ("y", 1)], 1), (&[], 3)]));
        assert_eq!(prs(&a, &b), f);
        let mut budget = HEU_BUDGET;
        assert_eq!(
            heu(&a, &b, &mut budget).map(|h| h.normalized()),
            Some(f.clone())
        );
        assert_eq!(zgcd(&a, &b), f);
    }

    #[test]
    fn degree_bounds_prove_coprimality() {
        let a = z(&[(&[("x", 2)], 1), (&[("y", 1)], 1)]);
        let b = z(&[(&[("x", 1), ("y", 1)], 1), (&[], 1)]);
        let vars = vec![Var::new("x"), Var::new("y")];
        assert_eq!(degree_bounds(&a, &b, &vars, 0), vec![0, 0]);
        let sq = a.mul(&a);
        assert_eq!(degree_bounds(&sq, &a.mul(&b), &vars, 1), vec![2, 1]);
    }
}

//! Brown's dense modular gcd: images modulo word-sized primes, computed by
//! evaluation/interpolation one variable at a time, combined by the Chinese
//! remainder theorem and verified by exact division over Z.
//!
//! Monomials are packed into a `u128`, eight bits per variable with the first
//! variable in the top byte, so that numeric order is lexicographic order and
//! dropping the last variable is a shift. This caps the method at 16
//! variables and degree 127 per variable (sums of two exponents stay below a
//! byte); outside those limits the caller falls back to the PRS.
//!
//! Correctness does not rest on luck: an image's leading monomial is never
//! below that of the true gcd (primes and points that could lower it are
//! rejected), so a candidate with that leading monomial which divides both
//! operands is the gcd.

use crate::sparse::{Sparse, Z};
use crate::var::{Monomial, Var};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, ToPrimitive, Zero};
use std::sync::LazyLock;

type Key = u128;
/// A polynomial mod p: terms by strictly decreasing key, nonzero coefficients.
type PPoly = Vec<(Key, u64)>;
/// Dense univariate mod p, index = degree, no trailing zeros (empty = 0).
type UPoly = Vec<u64>;

const MAX_VARS: usize = 16;
const MAX_DEG: u32 = 127;

/// Word-sized primes, largest first (products of residues fit in u64).
static PRIMES: LazyLock<Vec<u64>> = LazyLock::new(|| {
    let mut ps = Vec::new();
    let mut n: u64 = (1 << 31) - 1;
    while ps.len() < 96 {
        if is_prime(n) {
            ps.push(n);
        }
        n -= 2;
    }
    ps
});

/// Deterministic Miller–Rabin; bases 2, 3, 5, 7 are exact below 3.2e9.
fn is_prime(n: u64) -> bool {
    if n < 2 || n.is_multiple_of(2) {
        return n == 2;
    }
    let (mut d, mut s) = (n - 1, 0);
    while d.is_multiple_of(2) {
        d /= 2;
        s += 1;
    }
    'bases: for a in [2u64, 3, 5, 7] {
        if a % n == 0 {
            continue;
        }
        let mut x = pow_mod(a, d, n);
        if x == 1 || x == n - 1 {
            continue;
        }
        for _ in 1..s {
            x = x * x % n;
            if x == n - 1 {
                continue 'bases;
            }
        }
        return false;
    }
    true
}

pub(crate) fn pow_mod(mut b: u64, mut e: u64, p: u64) -> u64 {
    let mut acc = 1u64;
    b %= p;
    while e > 0 {
        if e & 1 == 1 {
            acc = acc * b % p;
        }
        b = b * b % p;
        e >>= 1;
    }
    acc
}

/// Inverse modulo a prime, by Fermat's little theorem.
pub(crate) fn inv_mod(a: u64, p: u64) -> u64 {
    pow_mod(a, p - 2, p)
}

/// Byte `i` (variable `i` of `k`) of a packed key.
fn exp_of(key: Key, i: usize, k: usize) -> u32 {
    ((key >> (8 * (k - 1 - i))) & 0xFF) as u32
}

/// A small deterministic generator for evaluation points.
struct Points(u64);

impl Points {
    fn next(&mut self, p: u64) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        1 + (self.0 >> 33) % (p - 1)
    }
}

// ---------------------------------------------------------------------------
// Entry point.

/// The primitive gcd of nonzero primitive integer polynomials over `vars`
/// (sorted, containing every variable of both), or `None` when out of range
/// or out of primes.
pub(crate) fn modular_gcd(a: &Z, b: &Z, vars: &[Var]) -> Option<Z> {
    let k = vars.len();
    if k == 0 || k > MAX_VARS {
        return None;
    }
    let pa = pack(a, vars)?;
    let pb = pack(b, vars)?;
    let degs_a = degrees(&pa, k);
    let degs_b = degrees(&pb, k);
    let (la, lb) = (&pa.first()?.1, &pb.first()?.1);
    let gamma = la.gcd(lb);
    let mut acc: Option<(Vec<(Key, BigInt)>, BigInt)> = None;
    let mut last_sym: Option<Vec<(Key, BigInt)>> = None;
    let mut pts = Points(0x2545_F491_4F6C_DD1D);
    for &p in PRIMES.iter() {
        let pbig = BigInt::from(p);
        if (la % &pbig).is_zero() || (lb % &pbig).is_zero() {
            continue;
        }
        let (ap, bp) = (reduce(&pa, p), reduce(&pb, p));
        let Some(g) = pgcd(&ap, &bp, k, p, &mut pts) else {
            continue;
        };
        if g.len() == 1 && g[0].0 == 0 {
            return Some(Z::constant(BigInt::one()));
        }
        let gm = to_u64(&gamma, p);
        let g: PPoly = g.into_iter().map(|(key, c)| (key, c * gm % p)).collect();
        let lead = |t: &[(Key, BigInt)]| t.first().map(|x| x.0);
        let Some(&(glead, _)) = g.first() else {
            continue;
        };
        acc = match acc {
            Some((ref cur, ref m)) if lead(cur) == Some(glead) => Some(crt(cur, m, &g, p)),
            // A larger leading monomial means p is unlucky: ignore it.
            Some((ref cur, _)) if lead(cur) < Some(glead) => acc,
            // First image, or all earlier primes were unlucky.
            _ => Some((
                g.iter().map(|(key, c)| (*key, BigInt::from(*c))).collect(),
                pbig.clone(),
            )),
        };
        let Some((cur, m)) = &acc else { continue };
        let sym = symmetric(cur, m);
        // Stable across a prime, or so small next to the modulus that the
        // image is very likely exact already: worth a trial division.
        let tiny = sym.iter().all(|(_, c)| c.bits() * 2 + 8 < m.bits());
        if tiny || last_sym.as_ref() == Some(&sym) {
            let h = unpack(&sym, vars).int_primitive();
            let fits = vars
                .iter()
                .enumerate()
                .all(|(i, v)| h.degree_in(v) <= degs_a[i].min(degs_b[i]));
            if fits && a.div_exact(&h).is_some() && b.div_exact(&h).is_some() {
                return Some(h);
            }
        }
        last_sym = Some(sym);
    }
    None
}

fn pack(a: &Z, vars: &[Var]) -> Option<Vec<(Key, BigInt)>> {
    let k = vars.len();
    let mut out = Vec::with_capacity(a.terms.len());
    for (m, c) in &a.terms {
        let mut key: Key = 0;
        for (v, e) in m.factors() {
            let i = vars.binary_search(v).ok()?;
            if *e > MAX_DEG {
                return None;
            }
            key |= (*e as Key) << (8 * (k - 1 - i));
        }
        out.push((key, c.clone()));
    }
    out.sort_by_key(|t| std::cmp::Reverse(t.0));
    Some(out)
}

fn unpack(terms: &[(Key, BigInt)], vars: &[Var]) -> Z {
    let k = vars.len();
    let terms = terms
        .iter()
        .filter(|(_, c)| !c.is_zero())
        .map(|(key, c)| {
            let m = Monomial::new(
                vars.iter()
                    .enumerate()
                    .map(|(i, v)| (v.clone(), exp_of(*key, i, k))),
            );
            (m, c.clone())
        })
        .collect();
    Sparse::from_terms(terms)
}

fn degrees<C>(terms: &[(Key, C)], k: usize) -> Vec<u32> {
    (0..k)
        .map(|i| {
            terms
                .iter()
                .map(|(key, _)| exp_of(*key, i, k))
                .max()
                .unwrap_or(0)
        })
        .collect()
}

fn to_u64(c: &BigInt, p: u64) -> u64 {
    c.mod_floor(&BigInt::from(p)).to_u64().unwrap_or(0)
}

fn reduce(a: &[(Key, BigInt)], p: u64) -> PPoly {
    a.iter()
        .map(|(key, c)| (*key, to_u64(c, p)))
        .filter(|(_, c)| *c != 0)
        .collect()
}

/// Combines images mod `m` and mod `p` (same leading monomial) into one mod `m·p`.
fn crt(
    cur: &[(Key, BigInt)],
    m: &BigInt,
    g: &[(Key, u64)],
    p: u64,
) -> (Vec<(Key, BigInt)>, BigInt) {
    let minv = inv_mod(to_u64(m, p), p);
    let lift = |c_m: &BigInt, c_p: u64| -> BigInt {
        let diff = (c_p + p - to_u64(c_m, p)) % p;
        c_m + m * BigInt::from(diff * minv % p)
    };
    let zero = BigInt::zero();
    let mut out = Vec::with_capacity(cur.len().max(g.len()));
    let (mut i, mut j) = (0, 0);
    while i < cur.len() || j < g.len() {
        let ki = cur.get(i).map(|t| t.0);
        let kj = g.get(j).map(|t| t.0);
        match (ki, kj) {
            (Some(x), Some(y)) if x == y => {
                out.push((x, lift(&cur[i].1, g[j].1)));
                i += 1;
                j += 1;
            }
            (Some(x), Some(y)) if x > y => {
                out.push((x, lift(&cur[i].1, 0)));
                i += 1;
            }
            (Some(x), None) => {
                out.push((x, lift(&cur[i].1, 0)));
                i += 1;
            }
            (_, Some(y)) => {
                out.push((y, lift(&zero, g[j].1)));
                j += 1;
            }
            (None, None) => break,
        }
    }
    out.retain(|(_, c)| !c.is_zero());
    (out, m * BigInt::from(p))
}

/// Residues in (-m/2, m/2].
fn symmetric(cur: &[(Key, BigInt)], m: &BigInt) -> Vec<(Key, BigInt)> {
    let half: BigInt = m / 2u32;
    cur.iter()
        .map(|(key, c)| (*key, if c > &half { c - m } else { c.clone() }))
        .collect()
}

// ---------------------------------------------------------------------------
// Univariate arithmetic mod p.

fn utrim(a: &mut UPoly) {
    while a.last() == Some(&0) {
        a.pop();
    }
}

fn ueval(a: &[u64], x: u64, p: u64) -> u64 {
    a.iter().rev().fold(0, |acc, c| (acc * x + c) % p)
}

fn umul(a: &[u64], b: &[u64], p: u64) -> UPoly {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut out = vec![0u64; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] = (out[i + j] + x * y) % p;
        }
    }
    utrim(&mut out);
    out
}

fn uscale(a: &[u64], c: u64, p: u64) -> UPoly {
    let mut out: UPoly = a.iter().map(|x| x * c % p).collect();
    utrim(&mut out);
    out
}

fn uadd(a: &[u64], b: &[u64], p: u64) -> UPoly {
    let mut out = vec![0u64; a.len().max(b.len())];
    for (i, o) in out.iter_mut().enumerate() {
        *o = (a.get(i).copied().unwrap_or(0) + b.get(i).copied().unwrap_or(0)) % p;
    }
    utrim(&mut out);
    out
}

/// Quotient and remainder by a nonzero divisor.
fn udivrem(a: &[u64], b: &[u64], p: u64) -> (UPoly, UPoly) {
    if b.len() == 1 {
        // Constant divisor: contents are usually 1.
        let q = if b[0] == 1 {
            a.to_vec()
        } else {
            uscale(a, inv_mod(b[0], p), p)
        };
        return (q, Vec::new());
    }
    let mut r = a.to_vec();
    utrim(&mut r);
    if r.len() < b.len() {
        return (Vec::new(), r);
    }
    let db = b.len() - 1;
    let inv = inv_mod(b[db], p);
    let mut q = vec![0u64; r.len() - db];
    while r.len() > db {
        let dr = r.len() - 1;
        let f = r[dr] * inv % p;
        q[dr - db] = f;
        for (i, bc) in b.iter().enumerate() {
            let idx = dr - db + i;
            r[idx] = (r[idx] + p - f * bc % p) % p;
        }
        utrim(&mut r);
    }
    utrim(&mut q);
    (q, r)
}

fn umonic(a: &[u64], p: u64) -> UPoly {
    match a.last() {
        Some(&l) => uscale(a, inv_mod(l, p), p),
        None => Vec::new(),
    }
}

/// Monic gcd of several polynomials, stopping as soon as it is 1.
fn ucontent<'a>(us: impl Iterator<Item = &'a UPoly>, p: u64) -> UPoly {
    let mut g: UPoly = Vec::new();
    for u in us {
        g = ugcd(&g, u, p);
        if g.len() == 1 {
            break;
        }
    }
    g
}

fn ugcd(a: &[u64], b: &[u64], p: u64) -> UPoly {
    let (mut a, mut b) = (a.to_vec(), b.to_vec());
    utrim(&mut a);
    utrim(&mut b);
    while !b.is_empty() {
        let r = udivrem(&a, &b, p).1;
        a = b;
        b = r;
    }
    umonic(&a, p)
}

// ---------------------------------------------------------------------------
// Multivariate mod p over k packed variables; the last one is `y`.

/// Groups terms by their key without `y`: (rest key, coefficient in Z_p[y]).
/// Keys are sorted, so equal rest keys are adjacent.
fn split_last(a: &[(Key, u64)]) -> Vec<(Key, UPoly)> {
    let mut out: Vec<(Key, UPoly)> = Vec::new();
    for (key, c) in a {
        let (rest, e) = (key >> 8, (key & 0xFF) as usize);
        if out.last().is_none_or(|(r, _)| *r != rest) {
            out.push((rest, Vec::new()));
        }
        if let Some((_, u)) = out.last_mut() {
            if u.len() <= e {
                u.resize(e + 1, 0);
            }
            u[e] = *c;
        }
    }
    out
}

fn join_last(groups: &[(Key, UPoly)]) -> PPoly {
    let mut out = Vec::new();
    for (rest, u) in groups {
        for e in (0..u.len()).rev() {
            if u[e] != 0 {
                out.push(((rest << 8) | e as Key, u[e]));
            }
        }
    }
    out
}

/// `a` with `y := x`, as a polynomial in the first k-1 variables.
fn eval_last(a: &[(Key, u64)], x: u64, p: u64) -> PPoly {
    let mut out: PPoly = Vec::new();
    for (rest, u) in split_last(a) {
        let v = ueval(&u, x, p);
        if v != 0 {
            out.push((rest, v));
        }
    }
    out
}

fn monic(a: &[(Key, u64)], p: u64) -> PPoly {
    match a.first() {
        Some(&(_, l)) => {
            let inv = inv_mod(l, p);
            a.iter().map(|(key, c)| (*key, c * inv % p)).collect()
        }
        None => Vec::new(),
    }
}

fn is_unit(a: &[(Key, u64)]) -> bool {
    a.len() == 1 && a[0].0 == 0
}

/// Exact division mod p by lex leading terms, `None` if `h` does not divide
/// `a`. Quotient exponents are capped by `deg a - deg h`, which both proves
/// non-divisibility early and keeps packed sums within their bytes.
fn pdiv_exact(a: &[(Key, u64)], h: &[(Key, u64)], k: usize, p: u64) -> Option<PPoly> {
    let (&(hl, hc), rest_h) = h.split_first()?;
    let (da, dh) = (degrees(a, k), degrees(h, k));
    let cap: Vec<u32> = (0..k)
        .map(|i| da[i].checked_sub(dh[i]))
        .collect::<Option<_>>()?;
    let inv = inv_mod(hc, p);
    let mut rem: std::collections::BTreeMap<Key, u64> = a.iter().copied().collect();
    let mut quot = Vec::new();
    while let Some((key, c)) = rem.pop_last() {
        let mut qk: Key = 0;
        for (i, limit) in cap.iter().enumerate() {
            let (e, f) = (exp_of(key, i, k), exp_of(hl, i, k));
            if e < f || e - f > *limit {
                return None;
            }
            qk |= ((e - f) as Key) << (8 * (k - 1 - i));
        }
        let qc = c * inv % p;
        for &(hk, hcoef) in rest_h {
            let t = rem.entry(qk + hk).or_insert(0);
            *t = (*t + p - qc * hcoef % p) % p;
            if *t == 0 {
                rem.remove(&(qk + hk));
            }
        }
        quot.push((qk, qc));
    }
    Some(quot)
}

/// Monic gcd (lex leading coefficient 1) of nonzero polynomials mod p in
/// `k` variables; `None` if no good evaluation sequence was found.
fn pgcd(a: &[(Key, u64)], b: &[(Key, u64)], k: usize, p: u64, pts: &mut Points) -> Option<PPoly> {
    if k == 1 {
        let (ua, ub) = (dense_univariate(a), dense_univariate(b));
        let g = ugcd(&ua, &ub, p);
        return Some(join_last(&[(0, g)]));
    }
    let (ga, gb) = (split_last(a), split_last(b));
    let (ca, cb) = (
        ucontent(ga.iter().map(|(_, u)| u), p),
        ucontent(gb.iter().map(|(_, u)| u), p),
    );
    let c = ugcd(&ca, &cb, p);
    let ppa: Vec<(Key, UPoly)> = ga.iter().map(|(r, u)| (*r, udivrem(u, &ca, p).0)).collect();
    let ppb: Vec<(Key, UPoly)> = gb.iter().map(|(r, u)| (*r, udivrem(u, &cb, p).0)).collect();
    // Primitive parts free of the other variables: the gcd is the content's.
    if (ppa.len() == 1 && ppa[0].0 == 0) || (ppb.len() == 1 && ppb[0].0 == 0) {
        return Some(join_last(&[(0, c)]));
    }
    let gamma = ugcd(&ppa.first()?.1, &ppb.first()?.1, p);
    let dy = |g: &[(Key, UPoly)]| {
        g.iter()
            .map(|(_, u)| u.len().saturating_sub(1))
            .max()
            .unwrap_or(0)
    };
    let limit = gamma.len().saturating_sub(1) + dy(&ppa).min(dy(&ppb));
    let (pa, pb) = (join_last(&ppa), join_last(&ppb));

    // Newton interpolation in y of gamma(α) * monic image at α.
    let mut interp: Option<Vec<(Key, UPoly)>> = None;
    let mut q: UPoly = vec![1];
    let mut used: Vec<u64> = Vec::new();
    let mut count = 0usize;
    let mut tries = 0usize;
    while tries < 4 * limit + 24 {
        tries += 1;
        let alpha = pts.next(p);
        if used.contains(&alpha) {
            continue;
        }
        let gam = ueval(&gamma, alpha, p);
        if gam == 0 {
            continue;
        }
        let (ea, eb) = (eval_last(&pa, alpha, p), eval_last(&pb, alpha, p));
        let img = pgcd(&ea, &eb, k - 1, p, pts)?;
        if is_unit(&img) {
            return Some(join_last(&[(0, c)]));
        }
        let img: PPoly = img.into_iter().map(|(key, v)| (key, v * gam % p)).collect();
        let &(ilead, _) = img.first()?;
        let lead = |t: &[(Key, UPoly)]| t.first().map(|x| x.0);
        let changed = match &interp {
            Some(cur) if lead(cur) == Some(ilead) => {
                let (next, changed) = newton_step(cur, &q, alpha, &img, p);
                interp = Some(next);
                changed
            }
            // A larger leading monomial means α is unlucky.
            Some(cur) if lead(cur) < Some(ilead) => continue,
            _ => {
                interp = Some(img.iter().map(|(key, v)| (*key, vec![*v])).collect());
                q = vec![1];
                used.clear();
                count = 0;
                true
            }
        };
        q = umul(&q, &[(p - alpha) % p, 1], p);
        used.push(alpha);
        count += 1;
        if !changed || count > limit {
            let Some(cur) = &interp else { continue };
            let cont = ucontent(cur.iter().map(|(_, u)| u), p);
            let h: Vec<(Key, UPoly)> = cur
                .iter()
                .map(|(r, u)| (*r, udivrem(u, &cont, p).0))
                .collect();
            let h = join_last(&h);
            if pdiv_exact(&pa, &h, k, p).is_some() && pdiv_exact(&pb, &h, k, p).is_some() {
                let with_content: Vec<(Key, UPoly)> = split_last(&h)
                    .into_iter()
                    .map(|(r, u)| (r, umul(&u, &c, p)))
                    .collect();
                return Some(monic(&join_last(&with_content), p));
            }
        }
    }
    None
}

fn dense_univariate(a: &[(Key, u64)]) -> UPoly {
    let mut u = Vec::new();
    for (key, c) in a {
        let e = *key as usize;
        if u.len() <= e {
            u.resize(e + 1, 0);
        }
        u[e] = *c;
    }
    u
}

/// One Newton step: the interpolant through the old points and `(α, img)`.
/// Returns whether anything changed (no change hints that it is complete).
fn newton_step(
    cur: &[(Key, UPoly)],
    q: &[u64],
    alpha: u64,
    img: &[(Key, u64)],
    p: u64,
) -> (Vec<(Key, UPoly)>, bool) {
    let qinv = inv_mod(ueval(q, alpha, p), p);
    let mut out = Vec::with_capacity(cur.len().max(img.len()));
    let mut changed = false;
    let (mut i, mut j) = (0, 0);
    let mut push = |key: Key, u: &[u64], v: u64, out: &mut Vec<(Key, UPoly)>| {
        let diff = (v + p - ueval(u, alpha, p)) % p;
        let next = if diff == 0 {
            u.to_vec()
        } else {
            uadd(u, &uscale(q, diff * qinv % p, p), p)
        };
        changed |= diff != 0;
        if !next.is_empty() {
            out.push((key, next));
        }
    };
    while i < cur.len() || j < img.len() {
        match (cur.get(i), img.get(j)) {
            (Some((ck, u)), Some((ik, v))) if ck == ik => {
                push(*ck, u, *v, &mut out);
                i += 1;
                j += 1;
            }
            (Some((ck, u)), Some((ik, _))) if ck > ik => {
                push(*ck, u, 0, &mut out);
                i += 1;
            }
            (Some((ck, u)), None) => {
                push(*ck, u, 0, &mut out);
                i += 1;
            }
            (_, Some((ik, v))) => {
                push(*ik, &[], *v, &mut out);
                j += 1;
            }
            (None, None) => break,
        }
    }
    (out, changed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_traits::Signed;

    #[test]
    fn primes_are_prime_and_descending() {
        assert_eq!(PRIMES[0], 2_147_483_647);
        assert!(PRIMES.windows(2).all(|w| w[0] > w[1]));
        assert!(!is_prime(2_147_483_649) && is_prime(2_147_483_629) && !is_prime(561));
    }

    #[test]
    fn signed_leading_coefficients_are_handled() {
        let x = Var::new("x");
        let y = Var::new("y");
        let t = |ex: u32, ey: u32, c: i64| {
            (
                Monomial::new([(x.clone(), ex), (y.clone(), ey)]),
                BigInt::from(c),
            )
        };
        // (-3x + 2y)(x y + 1) and (-3x + 2y)(x - 5)
        let f = Sparse::from_terms(vec![t(1, 0, -3), t(0, 1, 2)]);
        let a = f.mul(&Sparse::from_terms(vec![t(1, 1, 1), t(0, 0, 1)]));
        let b = f.mul(&Sparse::from_terms(vec![t(1, 0, 1), t(0, 0, -5)]));
        let g = modular_gcd(&a, &b, &[x, y]).map(|g| g.normalized());
        assert_eq!(g, Some(f.normalized()));
        assert!(f.leading().is_some_and(|(_, c)| c.is_negative()));
    }
}

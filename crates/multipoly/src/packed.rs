//! Fast paths for the two heavy sparse operations, multiplication and exact
//! division: monomials are packed into a `u128` (one byte per variable, the
//! alphabetically first variable in the top byte, so numeric order is
//! lexicographic order and multiplication is addition). Applies to at most
//! 16 variables with exponents that cannot overflow a byte; otherwise the
//! callers use the general representation. Results are converted back and
//! sorted in the crate's graded-lex order, so they are identical to what the
//! general code produces.

use crate::coef::{Coef, subtract_term};
use crate::var::{Monomial, Var};
use std::collections::{BTreeMap, HashMap};
use std::hash::{BuildHasherDefault, Hasher};

type Key = u128;

/// The terms of a sparse polynomial, in its canonical order.
type Terms<C> = [(Monomial, C)];

const MAX_VARS: usize = 16;

/// The variables of some polynomials, in order, each with a byte of the key.
pub(crate) struct Packing {
    vars: Vec<Var>,
}

pub(crate) enum DivPlan {
    Packed(Packing, Key),
    /// Some degree of the divisor exceeds the dividend's.
    NotDivisible,
    General,
}

/// Largest exponent of each variable over all terms.
fn degree_table<C>(ps: &[&Terms<C>]) -> BTreeMap<Var, [u32; 2]> {
    let mut t: BTreeMap<Var, [u32; 2]> = BTreeMap::new();
    for (slot, p) in ps.iter().enumerate() {
        for (m, _) in p.iter() {
            for (v, e) in m.factors() {
                let entry = t.entry(v.clone()).or_insert([0, 0]);
                entry[slot] = entry[slot].max(*e);
            }
        }
    }
    t
}

impl Packing {
    /// Packing for `a * b`: exponent sums must fit in a byte.
    pub fn for_product<C>(a: &Terms<C>, b: &Terms<C>) -> Option<Packing> {
        let t = degree_table(&[a, b]);
        let fits = t.len() <= MAX_VARS && t.values().all(|[x, y]| x + y <= 255);
        fits.then(|| Packing {
            vars: t.into_keys().collect(),
        })
    }

    /// Plan for `a / d`: the quotient is capped by `deg a - deg d`, so
    /// exponents of `a` fitting in a byte suffice.
    pub fn for_division<C>(a: &Terms<C>, d: &Terms<C>) -> DivPlan {
        let t = degree_table(&[a, d]);
        if t.values().any(|[x, y]| y > x) {
            return DivPlan::NotDivisible;
        }
        if t.len() > MAX_VARS || t.values().any(|[x, _]| *x > 255) {
            return DivPlan::General;
        }
        let n = t.len();
        let cap = t.values().enumerate().fold(0, |k, (i, [x, y])| {
            k | (((x - y) as Key) << (8 * (n - 1 - i)))
        });
        DivPlan::Packed(
            Packing {
                vars: t.into_keys().collect(),
            },
            cap,
        )
    }

    fn key(&self, m: &Monomial) -> Key {
        let n = self.vars.len();
        let mut key: Key = 0;
        for (v, e) in m.factors() {
            // Every variable of the packed polynomials is in `vars`.
            if let Ok(i) = self.vars.binary_search(v) {
                key |= (*e as Key) << (8 * (n - 1 - i));
            }
        }
        key
    }

    fn monomial(&self, key: Key) -> Monomial {
        let n = self.vars.len();
        let factors = (0..n)
            .filter_map(|i| {
                let e = ((key >> (8 * (n - 1 - i))) & 0xFF) as u32;
                (e > 0).then(|| (self.vars[i].clone(), e))
            })
            .collect();
        Monomial::from_sorted(factors)
    }

    fn pack<C: Coef>(&self, p: &Terms<C>) -> Vec<(Key, C)> {
        p.iter().map(|(m, c)| (self.key(m), c.clone())).collect()
    }

    /// Back to canonical graded-lex order: total degree, then the key.
    fn unpack<C: Coef>(&self, mut terms: Vec<(Key, C)>) -> Vec<(Monomial, C)> {
        let mut keyed: Vec<(u32, Key, C)> = terms
            .drain(..)
            .map(|(k, c)| (key_degree(k), k, c))
            .collect();
        keyed.sort_unstable_by_key(|t| std::cmp::Reverse((t.0, t.1)));
        keyed
            .into_iter()
            .map(|(_, k, c)| (self.monomial(k), c))
            .collect()
    }
}

fn key_degree(key: Key) -> u32 {
    key.to_le_bytes().iter().map(|b| *b as u32).sum()
}

/// Byte-wise `a >= b` (so `a - b` is a valid key), via per-byte borrow check.
fn key_divides(b: Key, a: Key) -> bool {
    let (ab, bb) = (a.to_le_bytes(), b.to_le_bytes());
    ab.iter().zip(&bb).all(|(x, y)| x >= y)
}

fn key_within(q: Key, cap: Key) -> bool {
    key_divides(q, cap)
}

/// A multiplicative hash for packed keys (they are not adversarial).
#[derive(Default)]
struct KeyHasher(u64);

impl Hasher for KeyHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for b in bytes {
            self.0 = (self.0.rotate_left(5) ^ *b as u64).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
        }
    }
    fn write_u128(&mut self, k: u128) {
        let folded = (k as u64) ^ ((k >> 64) as u64).rotate_left(29);
        self.0 = (self.0 ^ folded).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        self.0 ^= self.0 >> 32;
    }
}

pub(crate) fn mul<C: Coef>(a: &Terms<C>, b: &Terms<C>, pk: &Packing) -> Vec<(Monomial, C)> {
    let (pa, pb) = (pk.pack(a), pk.pack(b));
    let mut acc: HashMap<Key, C, BuildHasherDefault<KeyHasher>> =
        HashMap::with_capacity_and_hasher(pa.len() * pb.len() / 2 + 1, Default::default());
    for (ka, ca) in &pa {
        for (kb, cb) in &pb {
            let prod = ca.mul(cb);
            acc.entry(ka + kb)
                .and_modify(|c| *c = c.add(&prod))
                .or_insert(prod);
        }
    }
    pk.unpack(acc.into_iter().filter(|(_, c)| !c.is_zero()).collect())
}

/// Exact division by lex-leading terms on packed keys; see
/// `Sparse::div_exact` for why the first failure proves non-divisibility.
pub(crate) fn div_exact<C: Coef>(
    a: &Terms<C>,
    d: &Terms<C>,
    pk: &Packing,
    cap: Key,
) -> Option<Vec<(Monomial, C)>> {
    let pd = {
        let mut t = pk.pack(d);
        t.sort_unstable_by_key(|t| std::cmp::Reverse(t.0));
        t
    };
    let ((dl, dc), rest) = pd.split_first()?;
    let mut rem: BTreeMap<Key, C> = pk.pack(a).into_iter().collect();
    let mut quot = Vec::new();
    while let Some((k, c)) = rem.pop_last() {
        if !key_divides(*dl, k) {
            return None;
        }
        let qk = k - dl;
        // The quotient of an exact division has degrees deg a - deg d.
        if !key_within(qk, cap) {
            return None;
        }
        let qc = c.div_exact(dc)?;
        for (kd, cd) in rest {
            let sub = cd.mul(&qc);
            subtract_term(&mut rem, qk + kd, &sub);
        }
        quot.push((qk, qc));
    }
    Some(pk.unpack(quot))
}

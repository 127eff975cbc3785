//! Named variables and monomials over them.

use std::cmp::Ordering;
use std::collections::BTreeSet;
use std::fmt;
use std::sync::{Arc, LazyLock, Mutex};

/// A named parameter such as `m`, `J_x` or `t`.
///
/// Variables compare by name (byte order, so `J_x < c_t < m`); the name is the
/// whole identity. Names are interned so that clones are cheap and equal
/// variables usually share storage, which makes comparisons a pointer check.
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct Var(Arc<str>);

static NAMES: LazyLock<Mutex<BTreeSet<Arc<str>>>> = LazyLock::new(|| Mutex::new(BTreeSet::new()));

impl Var {
    pub fn new(name: &str) -> Var {
        // A poisoned lock still holds a valid set: interning only ever inserts.
        let mut names = NAMES.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(existing) = names.get(name) {
            return Var(existing.clone());
        }
        let arc: Arc<str> = Arc::from(name);
        names.insert(arc.clone());
        Var(arc)
    }

    pub fn name(&self) -> &str {
        &self.0
    }
}

impl Ord for Var {
    fn cmp(&self, other: &Var) -> Ordering {
        if Arc::ptr_eq(&self.0, &other.0) {
            Ordering::Equal
        } else {
            self.0.cmp(&other.0)
        }
    }
}

impl PartialOrd for Var {
    fn partial_cmp(&self, other: &Var) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl From<&str> for Var {
    fn from(name: &str) -> Var {
        Var::new(name)
    }
}

impl From<&Var> for Var {
    fn from(v: &Var) -> Var {
        v.clone()
    }
}

impl fmt::Display for Var {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl fmt::Debug for Var {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

/// A power product `x1^e1 * ... * xk^ek`: factors sorted by variable, every
/// exponent positive, so equal monomials have equal representations.
///
/// Monomials are totally ordered by graded lexicographic order: higher total
/// degree first, ties broken lexicographically with the alphabetically first
/// variable most significant. This order fixes "leading term" everywhere in
/// the crate (normalisation, display, division).
#[derive(Clone, PartialEq, Eq, Hash, Default)]
pub struct Monomial {
    degree: u32,
    factors: Vec<(Var, u32)>,
}

fn add_exp(a: u32, b: u32) -> u32 {
    // Exponents beyond u32 cannot be represented; overflow is a usage error like integer overflow.
    a.checked_add(b).expect("monomial exponent overflow")
}

impl Monomial {
    /// The empty product, 1.
    pub fn one() -> Monomial {
        Monomial::default()
    }

    /// `v^e` (the unit monomial when `e == 0`).
    pub fn power(v: Var, e: u32) -> Monomial {
        if e == 0 {
            return Monomial::one();
        }
        Monomial {
            degree: e,
            factors: vec![(v, e)],
        }
    }

    /// The product of the given powers, in any order, repeats allowed.
    pub fn new(factors: impl IntoIterator<Item = (Var, u32)>) -> Monomial {
        let mut fs: Vec<(Var, u32)> = factors.into_iter().filter(|(_, e)| *e > 0).collect();
        fs.sort_by(|a, b| a.0.cmp(&b.0));
        let mut out: Vec<(Var, u32)> = Vec::with_capacity(fs.len());
        for (v, e) in fs {
            match out.last_mut() {
                Some((lv, le)) if *lv == v => *le = add_exp(*le, e),
                _ => out.push((v, e)),
            }
        }
        Monomial::from_sorted(out)
    }

    /// Caller guarantees sorted distinct variables with positive exponents.
    pub(crate) fn from_sorted(factors: Vec<(Var, u32)>) -> Monomial {
        let degree = factors.iter().fold(0, |d, (_, e)| add_exp(d, *e));
        Monomial { degree, factors }
    }

    pub fn is_one(&self) -> bool {
        self.factors.is_empty()
    }

    /// Total degree.
    pub fn degree(&self) -> u32 {
        self.degree
    }

    /// The (variable, exponent) pairs, sorted by variable, exponents positive.
    pub fn factors(&self) -> &[(Var, u32)] {
        &self.factors
    }

    pub fn exponent(&self, v: &Var) -> u32 {
        self.factors
            .binary_search_by(|(w, _)| w.cmp(v))
            .map_or(0, |i| self.factors[i].1)
    }

    pub fn variables(&self) -> impl Iterator<Item = &Var> {
        self.factors.iter().map(|(v, _)| v)
    }

    pub fn mul(&self, other: &Monomial) -> Monomial {
        if self.is_one() {
            return other.clone();
        }
        if other.is_one() {
            return self.clone();
        }
        let (a, b) = (&self.factors, &other.factors);
        let mut out = Vec::with_capacity(a.len() + b.len());
        let (mut i, mut j) = (0, 0);
        while i < a.len() && j < b.len() {
            match a[i].0.cmp(&b[j].0) {
                Ordering::Less => {
                    out.push(a[i].clone());
                    i += 1;
                }
                Ordering::Greater => {
                    out.push(b[j].clone());
                    j += 1;
                }
                Ordering::Equal => {
                    out.push((a[i].0.clone(), add_exp(a[i].1, b[j].1)));
                    i += 1;
                    j += 1;
                }
            }
        }
        out.extend_from_slice(&a[i..]);
        out.extend_from_slice(&b[j..]);
        Monomial {
            degree: add_exp(self.degree, other.degree),
            factors: out,
        }
    }

    /// `self / other` when `other` divides `self`.
    pub fn div(&self, other: &Monomial) -> Option<Monomial> {
        if other.degree > self.degree {
            return None;
        }
        let mut out = Vec::with_capacity(self.factors.len());
        let mut j = 0;
        for (v, e) in &self.factors {
            if j < other.factors.len() && other.factors[j].0 == *v {
                let oe = other.factors[j].1;
                j += 1;
                match e.cmp(&oe) {
                    Ordering::Less => return None,
                    Ordering::Equal => {}
                    Ordering::Greater => out.push((v.clone(), e - oe)),
                }
            } else if j < other.factors.len() && other.factors[j].0 < *v {
                return None;
            } else {
                out.push((v.clone(), *e));
            }
        }
        if j < other.factors.len() {
            return None;
        }
        Some(Monomial {
            degree: self.degree - other.degree,
            factors: out,
        })
    }

    pub fn divides(&self, other: &Monomial) -> bool {
        other.div(self).is_some()
    }

    /// The greatest common divisor: the minimum exponent of each variable.
    pub fn gcd(&self, other: &Monomial) -> Monomial {
        let mut out = Vec::new();
        let mut j = 0;
        for (v, e) in &self.factors {
            while j < other.factors.len() && other.factors[j].0 < *v {
                j += 1;
            }
            if j < other.factors.len() && other.factors[j].0 == *v {
                out.push((v.clone(), (*e).min(other.factors[j].1)));
            }
        }
        Monomial::from_sorted(out)
    }

    /// Splits off the power of `v`: `self = v^e * rest`.
    pub(crate) fn split(&self, v: &Var) -> (u32, Monomial) {
        match self.factors.binary_search_by(|(w, _)| w.cmp(v)) {
            Ok(i) => {
                let mut f = self.factors.clone();
                let (_, e) = f.remove(i);
                (
                    e,
                    Monomial {
                        degree: self.degree - e,
                        factors: f,
                    },
                )
            }
            Err(_) => (0, self.clone()),
        }
    }

    /// Splits into the part over the variables in `set` and the rest.
    pub(crate) fn split_set(&self, set: &BTreeSet<Var>) -> (Monomial, Monomial) {
        let (inside, outside): (Vec<_>, Vec<_>) = self
            .factors
            .iter()
            .cloned()
            .partition(|(v, _)| set.contains(v));
        (
            Monomial::from_sorted(inside),
            Monomial::from_sorted(outside),
        )
    }
}

impl Ord for Monomial {
    fn cmp(&self, other: &Monomial) -> Ordering {
        self.degree
            .cmp(&other.degree)
            .then_with(|| lex_cmp(&self.factors, &other.factors))
    }
}

impl PartialOrd for Monomial {
    fn partial_cmp(&self, other: &Monomial) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// Lexicographic comparison of exponent vectors, earliest variable most significant.
fn lex_cmp(a: &[(Var, u32)], b: &[(Var, u32)]) -> Ordering {
    for (x, y) in a.iter().zip(b) {
        match x.0.cmp(&y.0) {
            // `a` has a positive exponent on a variable where `b` has zero.
            Ordering::Less => return Ordering::Greater,
            Ordering::Greater => return Ordering::Less,
            Ordering::Equal => match x.1.cmp(&y.1) {
                Ordering::Equal => {}
                o => return o,
            },
        }
    }
    a.len().cmp(&b.len())
}

impl fmt::Display for Monomial {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_one() {
            return f.write_str("1");
        }
        for (i, (v, e)) in self.factors.iter().enumerate() {
            if i > 0 {
                f.write_str("*")?;
            }
            if *e == 1 {
                write!(f, "{v}")?;
            } else {
                write!(f, "{v}^{e}")?;
            }
        }
        Ok(())
    }
}

impl fmt::Debug for Monomial {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

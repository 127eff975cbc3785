//! The failure geometry a certificate carries ("failure_geometry": the
//! effectiveness columns of C_a in Q(√2, √3), the weight m·g and the thrust
//! limit) and the checker's own exact compensability test, written
//! independently of the failures crate.
//!
//! A pattern is compensable when the hover wrench w = (m·g, 0, 0, 0) lies
//! strictly inside the wrenches the working rotors produce with thrusts in
//! [0, f_max] (or [0, ∞) without a limit). With A the working columns:
//! A must have rank 4; every facet of the zonotope (or cone) is parallel to
//! the hyperplane of three independent columns, with normal ξ (ξ·v =
//! det[v a b c]); along ξ the set spans [−T·N, T·P], P = Σ max(0, ξ·a_j),
//! N = Σ max(0, −ξ·a_j). So w is interior iff −T·N < ξ·w < T·P for every
//! such ξ; for T = ∞ this reads: ξ·w > 0 needs P > 0, ξ·w < 0 needs N > 0,
//! ξ·w = 0 needs both. Every decision is a sign in Q(√2, √3).

use crate::strict::Check;
use crate::strict::{Limits, array, field, object, rational};
use rotorproof_field::{Field, OrderedField, Q, Q23, Sign};
use serde_json::Value;
use std::sync::{Arc, Mutex, OnceLock};

/// C_a's columns (one per rotor), m·g and the optional thrust limit.
#[derive(Clone, Debug)]
pub struct Geometry {
    pub columns: Vec<[Q23; 4]>,
    pub weight: Q,
    pub f_max: Option<Q>,
    table: OnceLock<Arc<Vec<Facet>>>,
}

impl Geometry {
    pub fn new(columns: Vec<[Q23; 4]>, weight: Q, f_max: Option<Q>) -> Geometry {
        Geometry {
            columns,
            weight,
            f_max,
            table: OnceLock::new(),
        }
    }
}

fn q23(v: &Value, what: &str) -> Check<Q23> {
    let a = v
        .as_array()
        .filter(|a| a.len() == 4)
        .ok_or_else(|| format!("{what}: not [a, b, c, d] (a + b√2 + c√3 + d√6)"))?;
    let c: Vec<Q> = a.iter().map(|x| rational(x, what)).collect::<Check<_>>()?;
    let [x, y, z, w]: [Q; 4] = c
        .try_into()
        .map_err(|_| format!("{what}: not four numbers"))?;
    Ok(Q23::new(x, y, z, w))
}

/// Reads "failure_geometry".
pub(crate) fn parse(v: &Value) -> Check<Geometry> {
    let what = "failure_geometry";
    let m = object(v, what, &["columns", "weight", "f_max"])?;
    let cols = array(m, "columns", what)?;
    if cols.len() < 4 || cols.len() > Limits::ROTORS {
        return Err(format!(
            "{what}.columns: {} rotors (need 4 to {})",
            cols.len(),
            Limits::ROTORS
        ));
    }
    let mut columns = Vec::new();
    for (j, c) in cols.iter().enumerate() {
        let w = format!("{what}.columns[{j}]");
        let e = c
            .as_array()
            .filter(|e| e.len() == 4)
            .ok_or_else(|| format!("{w}: not 4 entries"))?;
        let e: Vec<Q23> = e
            .iter()
            .enumerate()
            .map(|(i, x)| q23(x, &format!("{w}[{i}]")))
            .collect::<Check<_>>()?;
        columns.push(e.try_into().map_err(|_| format!("{w}: not 4 entries"))?);
    }
    let weight = rational(field(m, "weight", what)?, &format!("{what}.weight"))?;
    if !weight.is_positive() {
        return Err(format!("{what}.weight: must be positive"));
    }
    let f_max = match field(m, "f_max", what)? {
        Value::Null => None,
        x => Some(rational(x, &format!("{what}.f_max"))?).filter(|f| f.is_positive()),
    };
    if f_max.is_none() && !m["f_max"].is_null() {
        return Err(format!("{what}.f_max: must be positive or null"));
    }
    Ok(Geometry::new(columns, weight, f_max))
}

fn det3(m: [[&Q23; 3]; 3]) -> Q23 {
    let d2 = |a: &Q23, b: &Q23, c: &Q23, d: &Q23| a.clone() * d.clone() - b.clone() * c.clone();
    m[0][0].clone() * d2(m[1][1], m[1][2], m[2][1], m[2][2])
        - m[0][1].clone() * d2(m[1][0], m[1][2], m[2][0], m[2][2])
        + m[0][2].clone() * d2(m[1][0], m[1][1], m[2][0], m[2][1])
}

/// ξ with ξ·v = det[v a b c] (cofactor expansion along the first column).
fn normal(a: &[Q23; 4], b: &[Q23; 4], c: &[Q23; 4]) -> [Q23; 4] {
    std::array::from_fn(|r| {
        let rows: Vec<usize> = (0..4).filter(|&i| i != r).collect();
        let d = det3([0, 1, 2].map(|k| [&a[rows[k]], &b[rows[k]], &c[rows[k]]]));
        if r % 2 == 0 { d } else { -d }
    })
}

fn dot(x: &[Q23; 4], y: &[Q23; 4]) -> Q23 {
    (0..4).fold(Q23::zero(), |s, i| s + x[i].clone() * y[i].clone())
}

/// One facet candidate: the rotors spanning it, ξ·a_j for every rotor (and
/// its sign), and ξ·w. Pattern-independent, so computed once per geometry.
#[derive(Clone, Debug, PartialEq)]
struct Facet {
    rotors: [usize; 3],
    dots: Vec<(Q23, Sign)>,
    at_hover: Q23,
}

fn facets(g: &Geometry) -> Vec<Facet> {
    let c = &g.columns;
    let w = [
        Q23::from(g.weight.clone()),
        Q23::zero(),
        Q23::zero(),
        Q23::zero(),
    ];
    let mut out = Vec::new();
    for i in 0..c.len() {
        for j in i + 1..c.len() {
            for l in j + 1..c.len() {
                let xi = normal(&c[i], &c[j], &c[l]);
                if xi.iter().all(Field::is_zero) {
                    continue;
                }
                let dots = c.iter().map(|a| dot(&xi, a)).map(|d| {
                    let s = d.sign();
                    (d, s)
                });
                out.push(Facet {
                    rotors: [i, j, l],
                    dots: dots.collect(),
                    at_hover: dot(&xi, &w),
                });
            }
        }
    }
    out
}

/// Facet tables already built, by geometry (a certificate's families, and
/// repeated checks of one model's certificates, share one).
type Cached = (Vec<[Q23; 4]>, Q, Arc<Vec<Facet>>);
static TABLES: Mutex<Vec<Cached>> = Mutex::new(Vec::new());

fn cached_facets(g: &Geometry) -> Arc<Vec<Facet>> {
    let hit = TABLES.lock().ok().and_then(|t| {
        t.iter()
            .find(|(c, w, _)| *c == g.columns && *w == g.weight)
            .map(|e| e.2.clone())
    });
    hit.unwrap_or_else(|| {
        let t = Arc::new(facets(g));
        if let Ok(mut all) = TABLES.lock() {
            if all.len() >= 32 {
                all.remove(0);
            }
            all.push((g.columns.clone(), g.weight.clone(), t.clone()));
        }
        t
    })
}

impl Geometry {
    /// Whether the pattern (failed rotors from 1) is compensable.
    pub fn compensable(&self, failed: &[usize]) -> bool {
        let table = self.table.get_or_init(|| cached_facets(self));
        let working: Vec<bool> = (0..self.columns.len())
            .map(|j| !failed.contains(&(j + 1)))
            .collect();
        let t = self.f_max.clone().map(Q23::from);
        let mut rank4 = false;
        for f in table
            .iter()
            .filter(|f| f.rotors.iter().all(|&r| working[r]))
        {
            let dots: Vec<&(Q23, Sign)> = f
                .dots
                .iter()
                .zip(&working)
                .filter(|(_, w)| **w)
                .map(|(d, _)| d)
                .collect();
            rank4 |= dots.iter().any(|(_, s)| *s != Sign::Zero);
            if !inside_slab(&dots, &f.at_hover, t.as_ref()) {
                return false;
            }
        }
        rank4
    }
}

/// −T·N < h < T·P (T finite), or its limit for T = ∞.
fn inside_slab(dots: &[&(Q23, Sign)], h: &Q23, t: Option<&Q23>) -> bool {
    let sum = |s: Sign| {
        dots.iter()
            .filter(|(_, ds)| *ds == s)
            .fold(Q23::zero(), |acc, (d, _)| acc + d.abs())
    };
    let (p, n) = (sum(Sign::Positive), sum(Sign::Negative));
    match t {
        Some(t) => -(t.clone() * n) < *h && *h < t.clone() * p,
        None => match h.sign() {
            Sign::Positive => p.is_positive(),
            Sign::Negative => n.is_positive(),
            Sign::Zero => p.is_positive() && n.is_positive(),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A quadrotor-like plus frame: thrust, roll, pitch and yaw-reaction rows.
    fn plus(f_max: Option<Q>) -> Geometry {
        let e = |x: [i64; 4]| x.map(Q23::from);
        let columns = vec![
            e([1, 0, 1, 1]),
            e([1, -1, 0, -1]),
            e([1, 0, -1, 1]),
            e([1, 1, 0, -1]),
        ];
        Geometry::new(columns, Q::from(2), f_max)
    }

    #[test]
    fn the_full_quad_is_compensable_and_any_loss_is_not() {
        let g = plus(None);
        assert!(g.compensable(&[]));
        for r in 1..=4 {
            assert!(!g.compensable(&[r]), "rotor {r}");
        }
    }

    #[test]
    fn the_thrust_limit_decides_at_the_hover_share() {
        // Four equal shares of the weight 2: T must exceed 1/2.
        assert!(!plus(Some(Q::new(1, 2))).compensable(&[]));
        assert!(plus(Some(Q::new(51, 100))).compensable(&[]));
    }
}

//! The real field Q(√2, √3) in the basis 1, √2, √3, √6.

use crate::{Field, Interval, OrderedField, Q, Sign};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::Zero;
use std::cmp::Ordering;
use std::fmt;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// `a + b√2 + c√3 + d√6` with rational a, b, c, d.
///
/// The basis is linearly independent over Q, so the coordinates are unique:
/// equality and the zero test are coordinate-wise and exact.
#[derive(Clone, PartialEq, Eq, Hash, Default)]
pub struct Q23 {
    c: [Q; 4],
}

/// e_i·e_j = k·e_m for the basis e = (1, √2, √3, √6), as (k, m).
const BASIS_PRODUCT: [[(i64, usize); 4]; 4] = [
    [(1, 0), (1, 1), (1, 2), (1, 3)],
    [(1, 1), (2, 0), (1, 3), (2, 2)],
    [(1, 2), (1, 3), (3, 0), (3, 1)],
    [(1, 3), (2, 2), (3, 1), (6, 0)],
];

/// `u + v√2`, the subfield Q(√2) used to decide signs and inverses.
type Q2 = (Q, Q);

fn q2_sign((u, v): &Q2) -> Sign {
    let (su, sv) = (u.sign(), v.sign());
    if su == sv || sv == Sign::Zero {
        return su;
    }
    if su == Sign::Zero {
        return sv;
    }
    // Opposite signs: the larger of u² and 2v² wins (they are never equal, √2 ∉ Q).
    let t = u * u - Q::from(2) * v * v;
    su.times(t.sign())
}

fn q2_mul((a, b): &Q2, (c, d): &Q2) -> Q2 {
    (a * c + Q::from(2) * b * d, a * d + b * c)
}

impl Q23 {
    pub fn new(a: Q, b: Q, c: Q, d: Q) -> Q23 {
        Q23 { c: [a, b, c, d] }
    }

    pub fn sqrt2() -> Q23 {
        Q23::new(Q::zero(), Q::one(), Q::zero(), Q::zero())
    }

    pub fn sqrt3() -> Q23 {
        Q23::new(Q::zero(), Q::zero(), Q::one(), Q::zero())
    }

    pub fn sqrt6() -> Q23 {
        Q23::new(Q::zero(), Q::zero(), Q::zero(), Q::one())
    }

    /// The coordinates (a, b, c, d) of `a + b√2 + c√3 + d√6`.
    pub fn coords(&self) -> &[Q; 4] {
        &self.c
    }

    /// `Some(q)` when the value is rational.
    pub fn to_q(&self) -> Option<Q> {
        self.c[1..]
            .iter()
            .all(Q::is_zero)
            .then(|| self.c[0].clone())
    }

    pub fn scale(&self, k: &Q) -> Q23 {
        Q23 {
            c: self.c.clone().map(|x| x * k.clone()),
        }
    }

    /// The image under the automorphism √2 ↦ s2·√2, √3 ↦ s3·√3.
    fn conjugate(&self, flip2: bool, flip3: bool) -> Q23 {
        let [a, b, c, d] = self.c.clone();
        let b = if flip2 { -b } else { b };
        let c = if flip3 { -c } else { c };
        let d = if flip2 != flip3 { -d } else { d };
        Q23::new(a, b, c, d)
    }

    /// Split as `P + Q·√3` with P, Q in Q(√2).
    fn split3(&self) -> (Q2, Q2) {
        let [a, b, c, d] = self.c.clone();
        ((a, b), (c, d))
    }

    fn terms_f64(&self) -> [f64; 4] {
        let r = [1.0, std::f64::consts::SQRT_2, 3f64.sqrt(), 6f64.sqrt()];
        std::array::from_fn(|i| self.c[i].to_f64() * r[i])
    }
}

impl From<Q> for Q23 {
    fn from(q: Q) -> Q23 {
        Q23::new(q, Q::zero(), Q::zero(), Q::zero())
    }
}

impl From<i64> for Q23 {
    fn from(n: i64) -> Q23 {
        Q23::from(Q::from(n))
    }
}

impl Add for Q23 {
    type Output = Q23;
    fn add(self, rhs: Q23) -> Q23 {
        let [a, b, c, d] = self.c;
        let [e, f, g, h] = rhs.c;
        Q23::new(a + e, b + f, c + g, d + h)
    }
}

impl Sub for Q23 {
    type Output = Q23;
    fn sub(self, rhs: Q23) -> Q23 {
        self + (-rhs)
    }
}

impl Neg for Q23 {
    type Output = Q23;
    fn neg(self) -> Q23 {
        Q23 {
            c: self.c.map(|x| -x),
        }
    }
}

impl Mul for Q23 {
    type Output = Q23;
    fn mul(self, rhs: Q23) -> Q23 {
        self.mul_ref(&rhs)
    }
}

impl Div for Q23 {
    type Output = Q23;
    /// x/y = x·σ₃(y)·σ₂(y·σ₃(y)) / N(y), with σ₃: √3 → −√3, σ₂: √2 → −√2 and
    /// the rational norm N(y) = y·σ₃(y)·σ₂(y·σ₃(y)). Both operands are first
    /// scaled by one common denominator, so the products run over integers
    /// without a gcd, and each coordinate is reduced once at the end.
    fn div(self, rhs: Q23) -> Q23 {
        assert!(!rhs.is_zero(), "Q23: division by zero");
        if let Some(q) = rhs.to_q() {
            return self.scale(&q.inv().expect("nonzero"));
        }
        let common = self
            .c
            .iter()
            .chain(&rhs.c)
            .fold(BigInt::from(1), |l, c| l.lcm(&c.denom()));
        let int = |x: &Q23| x.c.each_ref().map(|c| c.numer() * (&common / c.denom()));
        let (x, y) = (int(&self), int(&rhs));
        let m = z_mul(&y, &conj(&y, 3));
        let norm = z_mul(&m, &conj(&m, 2));
        let num = z_mul(&z_mul(&x, &conj(&y, 3)), &conj(&m, 2));
        let [a, b, c, d] = num.map(|n| Q::new(n, norm[0].clone()));
        Q23::new(a, b, c, d)
    }
}

/// Products in Z[√2, √3] (coordinates on 1, √2, √3, √6).
fn z_mul(a: &[BigInt; 4], b: &[BigInt; 4]) -> [BigInt; 4] {
    let mut out: [BigInt; 4] = std::array::from_fn(|_| BigInt::zero());
    for (i, x) in a.iter().enumerate().filter(|(_, x)| !x.is_zero()) {
        for (j, y) in b.iter().enumerate().filter(|(_, y)| !y.is_zero()) {
            let (k, m) = BASIS_PRODUCT[i][j];
            out[m] += x * y * k;
        }
    }
    out
}

/// σ₂ (√2 → −√2, so √6 → −√6) for `root` 2, σ₃ (√3 → −√3, √6 → −√6) for 3.
fn conj(a: &[BigInt; 4], root: u32) -> [BigInt; 4] {
    let flip = if root == 2 { [1, 3] } else { [2, 3] };
    std::array::from_fn(|i| {
        if flip.contains(&i) {
            -&a[i]
        } else {
            a[i].clone()
        }
    })
}

impl Field for Q23 {
    fn zero() -> Q23 {
        Q23::default()
    }
    fn one() -> Q23 {
        Q23::from(Q::one())
    }
    fn is_zero(&self) -> bool {
        self.c.iter().all(Q::is_zero)
    }
    fn from_q(q: &Q) -> Q23 {
        Q23::from(q.clone())
    }
    /// Coordinate by coordinate, skipping zeros: geometry is mostly sparse
    /// (r·cos θ has one or two terms), and each skipped product saves a gcd.
    fn mul_ref(&self, rhs: &Q23) -> Q23 {
        let mut out: [Q; 4] = std::array::from_fn(|_| Q::zero());
        for (i, x) in self.c.iter().enumerate().filter(|(_, x)| !x.is_zero()) {
            for (j, y) in rhs.c.iter().enumerate().filter(|(_, y)| !y.is_zero()) {
                let (k, m) = BASIS_PRODUCT[i][j];
                let p = x * y;
                let p = if k == 1 { p } else { Q::from(k) * p };
                out[m] = &out[m] + &p;
            }
        }
        let [a, b, c, d] = out;
        Q23::new(a, b, c, d)
    }
    /// (P + Q√3)⁻¹ = (P − Q√3) / (P² − 3Q²), then the same step in Q(√2).
    fn inv(&self) -> Option<Q23> {
        if self.is_zero() {
            return None;
        }
        let (p, q) = self.split3();
        let (p2, q2) = (q2_mul(&p, &p), q2_mul(&q, &q));
        let n: Q2 = (
            &p2.0 - &(Q::from(3) * q2.0.clone()),
            &p2.1 - &(Q::from(3) * q2.1),
        );
        let norm = &n.0 * &n.0 - &(Q::from(2) * (&n.1 * &n.1));
        let n_inv = Q23::new(&n.0 / &norm, -(&n.1 / &norm), Q::zero(), Q::zero());
        Some(self.conjugate(false, true) * n_inv)
    }
}

impl OrderedField for Q23 {
    /// Exact: sign(P + Q√3) from the signs of P, Q and of P² − 3Q², all in Q(√2).
    fn sign(&self) -> Sign {
        let (p, q) = self.split3();
        let (sp, sq) = (q2_sign(&p), q2_sign(&q));
        if sp == sq || sq == Sign::Zero {
            return sp;
        }
        if sp == Sign::Zero {
            return sq;
        }
        let (p2, q2) = (q2_mul(&p, &p), q2_mul(&q, &q));
        let three = Q::from(3);
        let t: Q2 = (p2.0 - three.clone() * q2.0, p2.1 - three * q2.1);
        sp.times(q2_sign(&t))
    }

    /// Sums the terms in f64; when they cancel, re-evaluates with integer
    /// square roots at growing precision until the error bound is negligible.
    fn to_f64(&self) -> f64 {
        if self.is_zero() {
            return 0.0;
        }
        let t = self.terms_f64();
        let direct: f64 = t.iter().sum();
        let scale: f64 = t.iter().map(|x| x.abs()).sum();
        if direct.abs() > 1e-6 * scale {
            return direct;
        }
        let mut bits = 128u32;
        loop {
            let (approx, err) = self.approx_at(bits);
            if approx.abs() > Q::from(1 << 20) * err.clone() || bits > 1 << 16 {
                return approx.to_f64();
            }
            bits *= 2;
        }
    }
}

impl Q23 {
    /// A rational approximation and a bound on its error, from √k ≈ ⌊√(k·4^bits)⌋/2^bits.
    fn approx_at(&self, bits: u32) -> (Q, Q) {
        use num_bigint::BigInt;
        let one = BigInt::from(1);
        let denom = Q::from(one.clone() << bits);
        let root = |k: u32| Q::from((BigInt::from(k) << (2 * bits)).sqrt()) / denom.clone();
        let roots = [Q::one(), root(2), root(3), root(6)];
        let approx = (0..4).fold(Q::zero(), |acc, i| acc + &self.c[i] * &roots[i]);
        let err = self.c[1..].iter().fold(Q::zero(), |acc, x| acc + x.abs()) / denom;
        (approx, err)
    }
}

impl Q23 {
    /// An interval enclosing a + b√2 + c√3 + d√6, from the coordinates'
    /// intervals and enclosures of the square roots.
    pub fn to_interval(&self) -> Interval {
        let roots = root_intervals();
        let c = self.coords();
        let mut acc = c[0].to_interval();
        for i in 1..4 {
            if !Field::is_zero(&c[i]) {
                acc = acc + c[i].to_interval() * roots[i - 1];
            }
        }
        acc
    }
}

/// √2, √3, √6, each one ulp outwards from the nearest double.
fn root_intervals() -> [Interval; 3] {
    [2f64, 3.0, 6.0].map(|v| Interval::around(v.sqrt(), 1))
}

impl Ord for Q23 {
    fn cmp(&self, other: &Q23) -> Ordering {
        match (self.clone() - other.clone()).sign() {
            Sign::Negative => Ordering::Less,
            Sign::Zero => Ordering::Equal,
            Sign::Positive => Ordering::Greater,
        }
    }
}

impl PartialOrd for Q23 {
    fn partial_cmp(&self, other: &Q23) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// `1/2 + 3√2/4 - √6`: a radical's rational coefficient is split around it,
/// so `√3/2` never reads as 1/(2√3).
impl fmt::Display for Q23 {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        const ROOT: [&str; 4] = ["", "√2", "√3", "√6"];
        let mut first = true;
        for (i, c) in self.c.iter().enumerate() {
            if c.is_zero() {
                continue;
            }
            let sep = match (first, c.is_negative()) {
                (true, true) => "-",
                (true, false) => "",
                (false, true) => " - ",
                (false, false) => " + ",
            };
            let mag = c.abs();
            let (num, den) = (mag.numer().clone(), mag.denom().clone());
            let num = if i > 0 && num == 1.into() {
                String::new()
            } else {
                num.to_string()
            };
            let den = if den == 1.into() {
                String::new()
            } else {
                format!("/{den}")
            };
            write!(f, "{sep}{num}{}{den}", ROOT[i])?;
            first = false;
        }
        if first {
            write!(f, "0")?;
        }
        Ok(())
    }
}

impl fmt::Debug for Q23 {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

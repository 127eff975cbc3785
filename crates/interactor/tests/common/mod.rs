//! Shared test inputs: small hand-built systems and the small-angle quadrotor
//! linearisations, derived here from the nonlinear model (3.1)–(3.9) only as
//! toy inputs (the dynamics crate owns the real linearisation).
#![allow(dead_code)]

use proptest::prelude::*;
use rotorproof_field::{Field, Q};
use rotorproof_interactor::{StateSpace, realize_diagonal};
use rotorproof_matrix::Matrix;
use rotorproof_poly::{Poly, RatFn};

pub fn q(n: i64, d: i64) -> Q {
    Q::new(n, d)
}

pub fn qi(n: i64) -> Q {
    Q::from(n)
}

/// A matrix over F from integer rows.
pub fn mat<F: Field>(rows: &[&[i64]]) -> Matrix<F> {
    Matrix::from_rows(
        rows.iter()
            .map(|r| r.iter().map(|&x| F::from_i64(x)).collect())
            .collect(),
    )
    .expect("rectangular literal")
}

/// s + a as a polynomial.
pub fn lin<F: Field>(a: &F) -> Poly<F> {
    Poly::from_coeffs(vec![a.clone(), F::one()])
}

/// num/den from coefficient lists (low to high).
pub fn ratfn(num: &[i64], den: &[i64]) -> RatFn<Q> {
    let p = |c: &[i64]| Poly::from_coeffs(c.iter().map(|&x| Q::from(x)).collect());
    RatFn::new(p(num), p(den)).expect("nonzero denominator")
}

/// A (generally non-minimal) realisation of a p×m transfer matrix with
/// strictly proper entries: one controllable-canonical block per nonzero
/// entry, fed by its input and read by its output.
pub fn realize_entries<F: Field>(g: &[Vec<RatFn<F>>]) -> StateSpace<F> {
    let p = g.len();
    let m = g.first().map_or(0, Vec::len);
    let mut blocks = Vec::new();
    for (i, row) in g.iter().enumerate() {
        for (j, w) in row.iter().enumerate() {
            if !w.is_zero() {
                let r = realize_diagonal(std::slice::from_ref(w)).expect("proper nonzero entry");
                assert!(r.d[(0, 0)].is_zero(), "entries must be strictly proper");
                blocks.push((i, j, r));
            }
        }
    }
    let n: usize = blocks.iter().map(|(_, _, r)| r.a.rows()).sum();
    let mut a = Matrix::zeros(n, n);
    let mut b = Matrix::zeros(n, m);
    let mut c = Matrix::zeros(p, n);
    let mut off = 0;
    for (i, j, r) in &blocks {
        let q = r.a.rows();
        for x in 0..q {
            for y in 0..q {
                a[(off + x, off + y)] = r.a[(x, y)].clone();
            }
            b[(off + x, *j)] = r.b[(x, 0)].clone();
            c[(*i, off + x)] = r.c[(0, x)].clone();
        }
        off += q;
    }
    StateSpace::new(a, b, c).expect("consistent shapes")
}

/// Physical parameters of the quadrotor toy model.
#[derive(Clone, Debug)]
pub struct QuadParams<F> {
    pub m: F,
    pub jx: F,
    pub jy: F,
    pub jz: F,
    pub g: F,
    pub ct: F,
    pub cr: F,
}

impl QuadParams<Q> {
    pub fn numeric() -> Self {
        QuadParams {
            m: q(3, 2),
            jx: q(1, 50),
            jy: q(1, 40),
            jz: q(1, 25),
            g: q(981, 100),
            ct: q(1, 10),
            cr: q(1, 100),
        }
    }
}

impl QuadParams<rotorproof_multipoly::RatFunc> {
    /// m, J, c_t, c_r symbolic; g = 9.81.
    pub fn symbolic() -> Self {
        let v = rotorproof_multipoly::RatFunc::var;
        QuadParams {
            m: v("m"),
            jx: v("J_x"),
            jy: v("J_y"),
            jz: v("J_z"),
            g: rotorproof_multipoly::RatFunc::from(q(981, 100)),
            ct: v("c_t"),
            cr: v("c_r"),
        }
    }
}

impl<F: Field> QuadParams<F> {
    pub fn map<G: Field>(&self, f: impl Fn(&F) -> G) -> QuadParams<G> {
        QuadParams {
            m: f(&self.m),
            jx: f(&self.jx),
            jy: f(&self.jy),
            jz: f(&self.jz),
            g: f(&self.g),
            ct: f(&self.ct),
            cr: f(&self.cr),
        }
    }
}

/// The linearisation at zero body rates, state
/// (x, y, z, ẋ, ẏ, ż, φ, θ, ψ, p, q, r), input (F_z, T_x, T_y, T_z),
/// output (z, y, x, ψ):
///
/// ```text
///   [ẍ ÿ z̈]ᵀ = At·[φ θ ψ]ᵀ + bt·F_z − (c_t/m)·[ẋ ẏ ż]ᵀ
///   [φ̇ θ̇ ψ̇]ᵀ = Aw·[p q r]ᵀ            (the A_s block vanishes at zero rates)
///   J_x ṗ = T_x − c_r p,  J_y q̇ = T_y − c_r q,  J_z ṙ = T_z − c_r r
/// ```
///
/// (the gyroscopic products qr, pr, pq of (3.4)–(3.6) have zero derivative
/// at zero rates).
pub fn quad_linear<F: Field>(
    p: &QuadParams<F>,
    at: [[F; 3]; 3],
    bt: [F; 3],
    aw: [[F; 3]; 3],
) -> StateSpace<F> {
    let mut a = Matrix::zeros(12, 12);
    let mut b = Matrix::zeros(12, 4);
    let drag = p.ct.clone() / p.m.clone();
    for k in 0..3 {
        a[(k, 3 + k)] = F::one();
        a[(3 + k, 3 + k)] = -drag.clone();
        for l in 0..3 {
            a[(3 + k, 6 + l)] = at[k][l].clone();
            a[(6 + k, 9 + l)] = aw[k][l].clone();
        }
        b[(3 + k, 0)] = bt[k].clone();
    }
    for (k, j) in [&p.jx, &p.jy, &p.jz].into_iter().enumerate() {
        a[(9 + k, 9 + k)] = -(p.cr.clone() / j.clone());
        b[(9 + k, 1 + k)] = F::one() / j.clone();
    }
    let mut c = Matrix::zeros(4, 12);
    for (row, state) in [2usize, 1, 0, 8].into_iter().enumerate() {
        c[(row, state)] = F::one();
    }
    StateSpace::new(a, b, c).expect("12-state quadrotor shapes")
}

/// Hover at yaw ψ (φ = θ = 0, zero rates, F_z = mg). Differentiating
/// (3.1)–(3.3) there:
/// ∂ẍ/∂φ = (CφSψ − SφSθCψ)F_z/m = g·Sψ,   ∂ẍ/∂θ = CφCθCψ·F_z/m = g·Cψ,
/// ∂ÿ/∂φ = −(SφSθSψ + CφCψ)F_z/m = −g·Cψ, ∂ÿ/∂θ = CφCθSψ·F_z/m = g·Sψ,
/// the ψ-derivatives and z̈'s angle derivatives vanish, ∂z̈/∂F_z = 1/m,
/// ∂ẍ/∂F_z = ∂ÿ/∂F_z = 0; (3.7)–(3.9) give φ̇ = p, θ̇ = q, ψ̇ = r.
pub fn quad_hover<F: Field>(p: &QuadParams<F>, sin: &F, cos: &F) -> StateSpace<F> {
    let g = &p.g;
    let z = F::zero;
    let at = [
        [g.mul_ref(sin), g.mul_ref(cos), z()],
        [-g.mul_ref(cos), g.mul_ref(sin), z()],
        [z(), z(), z()],
    ];
    let bt = [z(), z(), F::one() / p.m.clone()];
    quad_linear(p, at, bt, identity3())
}

/// Uniform motion along x_E at pitch θ (φ = ψ = 0, zero rates,
/// F_z = mg/Cθ, ẋ = mg·Tθ/c_t). Differentiating (3.1)–(3.3):
/// ∂ẍ/∂θ = CφCθCψ·F_z/m = g, ∂ẍ/∂F_z = Sθ/m,
/// ∂ÿ/∂φ = −(SφSθSψ + CφCψ)F_z/m = −g/Cθ, ∂ÿ/∂ψ = (CφSθCψ + SφSψ)F_z/m = g·Tθ,
/// ∂z̈/∂θ = −CφSθ·F_z/m = −g·Tθ, ∂z̈/∂F_z = Cθ/m, the rest zero;
/// (3.7)–(3.9): φ̇ = p + Tθ·r, θ̇ = q, ψ̇ = r/Cθ.
pub fn quad_pitch<F: Field>(p: &QuadParams<F>, sin: &F, cos: &F) -> StateSpace<F> {
    let g = &p.g;
    let z = F::zero;
    let tan = sin.clone() / cos.clone();
    let at = [
        [z(), g.clone(), z()],
        [-(g.clone() / cos.clone()), z(), g.mul_ref(&tan)],
        [z(), -g.mul_ref(&tan), z()],
    ];
    let bt = [sin.clone() / p.m.clone(), z(), cos.clone() / p.m.clone()];
    let aw = [
        [F::one(), z(), tan],
        [z(), F::one(), z()],
        [z(), z(), F::one() / cos.clone()],
    ];
    quad_linear(p, at, bt, aw)
}

fn identity3<F: Field>() -> [[F; 3]; 3] {
    let e = |i: usize, j: usize| if i == j { F::one() } else { F::zero() };
    [
        [e(0, 0), e(0, 1), e(0, 2)],
        [e(1, 0), e(1, 1), e(1, 2)],
        [e(2, 0), e(2, 1), e(2, 2)],
    ]
}

/// (sin, cos) = (2t/(1+t²), (1−t²)/(1+t²)): rational points on the circle.
pub fn half_angle<F: Field>(t: &F) -> (F, F) {
    let one = F::one();
    let d = one.add_ref(&t.mul_ref(t));
    (
        F::from_i64(2).mul_ref(t) / d.clone(),
        one.sub_ref(&t.mul_ref(t)) / d,
    )
}

/// Expected hover K_p (derived in `interactor.rs` tests): rows z, y, x, ψ.
pub fn hover_kp<F: Field>(p: &QuadParams<F>, sin: &F, cos: &F) -> Matrix<F> {
    let z = F::zero;
    let g = &p.g;
    Matrix::from_rows(vec![
        vec![F::one() / p.m.clone(), z(), z(), z()],
        vec![
            z(),
            -(g.mul_ref(cos) / p.jx.clone()),
            g.mul_ref(sin) / p.jy.clone(),
            z(),
        ],
        vec![
            z(),
            g.mul_ref(sin) / p.jx.clone(),
            g.mul_ref(cos) / p.jy.clone(),
            z(),
        ],
        vec![z(), z(), z(), F::one() / p.jz.clone()],
    ])
    .expect("4x4")
}

/// Small integers, zero-heavy, for random systems.
pub fn small_int() -> impl Strategy<Value = i64> {
    prop_oneof![3 => Just(0i64), 4 => -2i64..=2]
}

/// (A, B, C) from row-major integer entries: n states, m inputs, p outputs.
pub fn system_from(
    n: usize,
    m: usize,
    p: usize,
    a: Vec<i64>,
    b: Vec<i64>,
    c: Vec<i64>,
) -> StateSpace<Q> {
    let f = |v: Vec<i64>| v.into_iter().map(Q::from).collect::<Vec<_>>();
    StateSpace::new(
        Matrix::from_row_major(n, n, f(a)).unwrap(),
        Matrix::from_row_major(n, m, f(b)).unwrap(),
        Matrix::from_row_major(p, n, f(c)).unwrap(),
    )
    .unwrap()
}

/// A random (A, B, C) with n states, m inputs, p outputs and small integer entries.
pub fn random_system(n: usize, m: usize, p: usize) -> impl Strategy<Value = StateSpace<Q>> {
    (
        proptest::collection::vec(small_int(), n * n),
        proptest::collection::vec(small_int(), n * m),
        proptest::collection::vec(small_int(), p * n),
    )
        .prop_map(move |(a, b, c)| system_from(n, m, p, a, b, c))
}

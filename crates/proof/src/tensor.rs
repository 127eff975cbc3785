//! Dense coefficient tensors of a polynomial on the unit box, in the power
//! or the Bernstein basis, with de Casteljau halving along one axis.

use rotorproof_field::{Field, Q};
use rotorproof_multipoly::{MPoly, Var};

/// Coefficients indexed by a multi-index (last axis fastest).
#[derive(Clone, Debug)]
pub(crate) struct Tensor {
    pub dims: Vec<usize>,
    pub data: Vec<Q>,
}

impl Tensor {
    fn stride(&self, axis: usize) -> usize {
        self.dims[axis + 1..].iter().product()
    }

    /// The start of every fiber along `axis`.
    fn fibers(&self, axis: usize) -> Vec<usize> {
        let stride = self.stride(axis);
        let block = stride * self.dims[axis];
        (0..self.data.len())
            .filter(|i| i % block < stride)
            .collect()
    }

    fn map_fibers(&mut self, axis: usize, f: impl Fn(&[Q]) -> Vec<Q>) {
        let stride = self.stride(axis);
        for start in self.fibers(axis) {
            let fiber: Vec<Q> = (0..self.dims[axis])
                .map(|j| self.data[start + j * stride].clone())
                .collect();
            for (j, v) in f(&fiber).into_iter().enumerate() {
                self.data[start + j * stride] = v;
            }
        }
    }
}

/// p(lo + (hi − lo)·u) in the power basis of u ∈ [0, 1]^k.
pub(crate) fn unit_power_tensor(p: &MPoly, vars: &[Var], lo: &[Q], hi: &[Q]) -> Tensor {
    let mut q = p.clone();
    for (i, v) in vars.iter().enumerate() {
        let affine =
            MPoly::constant(lo[i].clone()) + MPoly::var(v.clone()).scale(&(&hi[i] - &lo[i]));
        q = q.substitute_poly(v, &affine);
    }
    let dims: Vec<usize> = vars.iter().map(|v| p.degree_in(v) as usize + 1).collect();
    let mut t = Tensor {
        data: vec![Q::zero(); dims.iter().product()],
        dims,
    };
    for (m, c) in q.terms() {
        let idx = vars
            .iter()
            .enumerate()
            .fold(0, |acc, (i, v)| acc * t.dims[i] + m.exponent(v) as usize);
        t.data[idx] = c.clone();
    }
    t
}

fn binomial(n: usize, k: usize) -> Q {
    (0..k).fold(Q::one(), |acc, i| {
        acc * Q::from((n - i) as i64) / Q::from((i + 1) as i64)
    })
}

/// b_j = Σ_{i ≤ j} C(j, i)/C(n, i)·a_i along one axis.
fn power_to_bernstein_1d(a: &[Q]) -> Vec<Q> {
    let n = a.len() - 1;
    (0..=n)
        .map(|j| {
            (0..=j).fold(Q::zero(), |acc, i| {
                acc + binomial(j, i) / binomial(n, i) * a[i].clone()
            })
        })
        .collect()
}

pub(crate) fn to_bernstein(mut t: Tensor) -> Tensor {
    for axis in 0..t.dims.len() {
        t.map_fibers(axis, power_to_bernstein_1d);
    }
    t
}

/// de Casteljau at 1/2: the left (`left` = true) or right half's coefficients.
fn halve_1d(b: &[Q], left: bool) -> Vec<Q> {
    let half = Q::new(1, 2);
    let mut row = b.to_vec();
    let mut out = Vec::with_capacity(b.len());
    for _ in 0..b.len() {
        out.push(if left {
            row[0].clone()
        } else {
            row[row.len() - 1].clone()
        });
        row = row
            .windows(2)
            .map(|w| (w[0].clone() + w[1].clone()) * half.clone())
            .collect();
    }
    if !left {
        out.reverse();
    }
    out
}

/// The Bernstein coefficients of the two halves along `axis`.
pub(crate) fn split(t: &Tensor, axis: usize) -> (Tensor, Tensor) {
    let (mut l, mut r) = (t.clone(), t.clone());
    l.map_fibers(axis, |f| halve_1d(f, true));
    r.map_fibers(axis, |f| halve_1d(f, false));
    (l, r)
}

//! The Ch. 8 law once more, straight from (8.31)–(8.51) with dynamic matrices:
//! what the generated `failure` crate is checked (property (a)) and benchmarked
//! against. It shares the exact design and the zero-order-hold matrices with the
//! generator and nothing else; θ(t) comes from sin and cos of ω·k·T.

use super::design::FailureDesign;
use crate::bank::bank;
use crate::literal::dense;
use crate::literal::nearest_f64;
use crate::reference::{Filter, filters};
use nalgebra::{DMatrix, DVector};
use rotorproof_field::{OrderedField, Q23};
use rotorproof_matrix::Matrix;

/// γ_λ, γ_χ, γ_Υ of (8.48)–(8.50).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FailureGains {
    pub lambda: f64,
    pub chi: f64,
    pub upsilon: f64,
    /// The priority allocation of the command ([`crate::allocate`]).
    pub allocate: bool,
    /// The rate limit of the reference ([`crate::shaping`]).
    pub shape: bool,
}

fn dense23(m: &Matrix<Q23>) -> DMatrix<f64> {
    DMatrix::from_fn(m.rows(), m.cols(), |i, j| nearest_f64(&m[(i, j)]))
}

/// The law with its state.
#[derive(Clone, Debug)]
pub struct FailureReference {
    gains: FailureGains,
    t: f64,
    steps: u64,
    basis: Vec<f64>,
    r_scale: Vec<f64>,
    c: DMatrix<f64>,
    ca: DMatrix<f64>,
    kp_inv: DMatrix<f64>,
    theta_star_t: DMatrix<f64>,
    lambdas: Vec<DMatrix<f64>>,
    /// Λ_0 row by row (the allocation's directions), trim thrusts and ranges.
    alloc_d: Vec<[f64; 4]>,
    trim: Vec<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    /// The reference channels' rate limits and the shaped reference.
    rate_limit: Vec<f64>,
    r_shaped: Vec<f64>,
    chi: DVector<f64>,
    lambda: DVector<f64>,
    upsilon: DMatrix<f64>,
    reference: Vec<Filter>,
    ebar: Vec<Filter>,
    h: Filter,
    states: Vec<Vec<DVector<f64>>>,
    /// y_m of the last step (zero before the first), for the simulator's error.
    y_m: Vec<f64>,
}

impl FailureReference {
    pub fn new(d: &FailureDesign, t: f64, basis: &[f64], gains: FailureGains) -> FailureReference {
        let m = &d.mrac;
        let (k, mo, nr) = (m.kmax(), m.outputs(), d.rotors());
        let (p, q) = (m.states() + mo, 1 + 2 * basis.len());
        let zeros = |count: usize| vec![DVector::zeros(k); count];
        let mut chi = DVector::zeros(d.patterns.len());
        chi[0] = 1.0;
        FailureReference {
            gains,
            t,
            steps: 0,
            basis: basis.to_vec(),
            r_scale: m
                .row_degrees
                .iter()
                .map(|&ki| m.shift.to_f64().powi(ki as i32))
                .collect(),
            c: dense(m.plant.c()),
            ca: dense23(&d.ca),
            kp_inv: dense(&m.kr),
            theta_star_t: dense(&d.theta_star_t()),
            lambdas: d.lambdas.iter().map(dense23).collect(),
            alloc_d: (0..nr)
                .map(|j| std::array::from_fn(|k| nearest_f64(&d.lambdas[0][(j, k)])))
                .collect(),
            trim: d.trim_rotor().iter().map(nearest_f64).collect(),
            lo: d.f_min.iter().map(rotorproof_field::Q::to_f64).collect(),
            hi: d
                .f_max
                .iter()
                .map(|f| f.as_ref().map_or(f64::MAX, rotorproof_field::Q::to_f64))
                .collect(),
            rate_limit: d.rate_limit.iter().map(nearest_f64).collect(),
            r_shaped: vec![0.0; mo],
            chi,
            lambda: DVector::from_element(nr, 1.0),
            upsilon: DMatrix::zeros(nr, q),
            reference: filters(&bank(&m.shift, &m.row_degrees, k, t)),
            ebar: filters(&crate::bank::ebar_bank(m, t)),
            h: filters(&bank(&m.shift, &[k], k, t)).remove(0),
            // W_m, ξ_m h (per output), then h of ω, θ and v.
            states: vec![zeros(mo), zeros(mo), zeros(p), zeros(q), zeros(nr)],
            y_m: vec![0.0; mo],
        }
    }

    /// The law the generator would bake for these options (scheme `failure`).
    pub fn for_options(
        o: &crate::Options<'_>,
        gains: FailureGains,
    ) -> Result<FailureReference, crate::CodegenError> {
        let a = rotorproof_airframe::parse_model(o.model_text)
            .map_err(|e| crate::CodegenError(format!("{}: {e}", o.model_path)))?;
        let d = super::design::failure_design(&a, o)?;
        Ok(FailureReference::new(
            &d,
            o.sample_time,
            o.basis_frequencies,
            gains,
        ))
    }

    pub fn chi(&self) -> &DVector<f64> {
        &self.chi
    }
    pub fn lambda(&self) -> &DVector<f64> {
        &self.lambda
    }
    pub fn upsilon(&self) -> &DMatrix<f64> {
        &self.upsilon
    }
    /// The reference model's output y_m = W_m\[r\] of the last step.
    pub fn y_m(&self) -> &[f64] {
        &self.y_m
    }
    /// The same law and state with other adaptation gains (the baseline: zero).
    pub fn with_gains(self, gains: FailureGains) -> FailureReference {
        FailureReference { gains, ..self }
    }

    /// Σ_i χ_i Λ_i Θ*ᵀ s.
    fn allocated(&self, s: &DVector<f64>) -> DVector<f64> {
        let ts = &self.theta_star_t * s;
        self.lambdas
            .iter()
            .zip(self.chi.iter())
            .fold(DVector::zeros(self.ca.ncols()), |acc, (l, c)| {
                acc + l * &ts * *c
            })
    }

    /// h(s) on every component of `u`, with the state bank `bank`.
    fn h_all(&mut self, bank: usize, u: &DVector<f64>) -> DVector<f64> {
        let states = &mut self.states[bank];
        DVector::from_iterator(
            u.len(),
            (0..u.len()).map(|j| self.h.step(&mut states[j], u[j])),
        )
    }

    /// One sample of (8.31)–(8.51), explicit Euler for the laws; the rotor commands v.
    pub fn step(&mut self, x: &[f64], r: &[f64]) -> Vec<f64> {
        let r = self.shaped(r);
        let r: Vec<f64> = r.iter().zip(&self.r_scale).map(|(v, k)| v * k).collect();
        let omega = DVector::from_iterator(x.len() + r.len(), x.iter().chain(&r).copied());
        let time = self.steps as f64 * self.t;
        self.steps += 1;
        let theta = DVector::from_iterator(
            1 + 2 * self.basis.len(),
            std::iter::once(1.0).chain(
                self.basis
                    .iter()
                    .flat_map(|w| [(w * time).sin(), (w * time).cos()]),
            ),
        );
        let v = self.allocated(&omega) + &self.upsilon * &theta;
        let y = &self.c * DVector::from_column_slice(x);
        let mo = y.len();
        let mut filtered = DVector::zeros(mo);
        for i in 0..mo {
            let y_m = self.reference[i].step(&mut self.states[0][i], r[i]);
            filtered[i] = self.ebar[i].step(&mut self.states[1][i], y[i] - y_m);
            self.y_m[i] = y_m;
        }
        let e_bar = &self.kp_inv * filtered;
        let eta = self.h_all(2, &omega);
        let zeta = self.h_all(3, &theta);
        let v = if self.gains.allocate {
            self.prioritized(&v)
        } else {
            v
        };
        let h_v = self.h_all(4, &v);
        let xi = self.allocated(&eta) + &self.upsilon * &zeta - h_v;
        let eps = &e_bar + &self.ca * self.lambda.component_mul(&xi);
        let m2 = 1.0 + xi.norm_squared() + eta.norm_squared() + zeta.norm_squared();
        self.adapt(&eps, &eta, &zeta, &xi, m2);
        v.as_slice().to_vec()
    }

    /// The reference after command shaping: each channel moves toward r by at most
    /// RATE_LIMIT·T per step (r itself with shaping off).
    fn shaped(&mut self, r: &[f64]) -> Vec<f64> {
        if !self.gains.shape {
            return r.to_vec();
        }
        for ((s, r), rho) in self.r_shaped.iter_mut().zip(r).zip(&self.rate_limit) {
            let most = rho * self.t;
            *s += (r - *s).max(-most).min(most);
        }
        self.r_shaped.clone()
    }

    /// The allocated command: v when trim + v is inside the ranges, else w = C_a v
    /// allocated by [`crate::allocate::desaturate`] about the clipped base trim + v − Λ_0 w.
    fn prioritized(&self, v: &DVector<f64>) -> DVector<f64> {
        let n = v.len();
        let thrust: Vec<f64> = (0..n).map(|j| self.trim[j] + v[j]).collect();
        if (0..n).all(|j| self.lo[j] <= thrust[j] && thrust[j] <= self.hi[j]) {
            return v.clone();
        }
        let wv = &self.ca * v;
        let Ok(w) = <[f64; 4]>::try_from(wv.as_slice()) else {
            return v.clone();
        };
        let base: Vec<f64> = (0..n)
            .map(|j| thrust[j] - (0..4).map(|k| self.alloc_d[j][k] * w[k]).sum::<f64>())
            .collect();
        let f = crate::allocate::desaturate(&self.alloc_d, &self.lo, &self.hi, &base, &w);
        DVector::from_iterator(n, (0..n).map(|j| f[j] - self.trim[j]))
    }

    /// (8.48) λ̇_j = −γ_λ C_ajᵀε ξ_j/m²; (8.49) χ̇_i = −γ_χ ηᵀΘ*Λ_iᵀC_aᵀε/m²;
    /// (8.50) Υ̇ = −γ_Υ C_aᵀε ζᵀ/m².
    fn adapt(
        &mut self,
        eps: &DVector<f64>,
        eta: &DVector<f64>,
        zeta: &DVector<f64>,
        xi: &DVector<f64>,
        m2: f64,
    ) {
        let (s, g) = (self.t / m2, self.gains);
        let ca_eps = self.ca.transpose() * eps;
        let theta_eta = &self.theta_star_t * eta;
        for (chi, l) in self.chi.iter_mut().zip(&self.lambdas) {
            *chi -= s * g.chi * (l * &theta_eta).dot(&ca_eps);
        }
        self.lambda -= ca_eps.component_mul(xi) * (s * g.lambda);
        self.upsilon -= &ca_eps * zeta.transpose() * (s * g.upsilon);
    }
}

//! The adaptive law of the `mrac` and `distributed` crates written once more,
//! straight from (7.48)–(7.58) / (9.27)–(9.48) with dynamic matrices: what the
//! generated fixed-size code is checked against (property (a) of the issue) and
//! benchmarked against. It shares the design and the zero-order-hold matrices
//! with the generator and nothing else: no fixed-size arrays, no iterator code,
//! β(t) from sin and cos of ω·k·T instead of the crate's rotation recurrence.

use crate::bank::{Bank, bank, ebar_bank};
use crate::design::MracDesign;
use crate::distributed::distributed_design;
use crate::literal::dense;
use crate::robust::Robust;
use crate::{CodegenError, Options, Scheme};
use nalgebra::{DMatrix, DVector};
use rotorproof_airframe::parse_model;
use rotorproof_field::{OrderedField, Q};

/// One SISO filter y = c·z + d·u, z ← A z + b u.
#[derive(Clone, Debug)]
pub(crate) struct Filter {
    a: DMatrix<f64>,
    b: DVector<f64>,
    c: DVector<f64>,
    d: f64,
}

impl Filter {
    pub(crate) fn step(&self, z: &mut DVector<f64>, u: f64) -> f64 {
        let y = self.c.dot(z) + self.d * u;
        *z = &self.a * &*z + &self.b * u;
        y
    }
}

pub(crate) fn filters(b: &Bank) -> Vec<Filter> {
    (0..b.ad.len())
        .map(|i| Filter {
            a: b.ad[i].clone(),
            b: DVector::from_vec(b.bd[i].clone()),
            c: DVector::from_vec(b.cd[i].clone()),
            d: b.dd[i].to_f64(),
        })
        .collect()
}

/// A discrete MIMO system (Ad, Bd, C, D): W_c after the zero-order hold.
type Discrete = (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>);

/// Adaptation gains γ_θ, γ_l, γ_ψ and the robust modifications: the generated crate's
/// `Gains`, field for field.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceGains {
    pub theta: f64,
    pub l: f64,
    pub psi: f64,
    pub dead_zone: f64,
    pub sigma: f64,
    pub projection: bool,
    pub saturation_aware: bool,
    /// The priority allocation of a rotor crate's command ([`crate::allocate`]).
    pub allocate: bool,
    /// The rate limit of a rotor crate's reference ([`crate::shaping`]).
    pub shape: bool,
}

impl ReferenceGains {
    /// The gradient law with one gain γ for all three laws, unmodified and unallocated
    /// (`Gains::UNMODIFIED`).
    pub fn uniform(g: f64) -> ReferenceGains {
        ReferenceGains {
            theta: g,
            l: g,
            psi: g,
            dead_zone: 0.0,
            sigma: 0.0,
            projection: false,
            saturation_aware: false,
            allocate: false,
            shape: false,
        }
    }

    /// A crate's `Gains::DEFAULT`: γ and the modifications of its options (`aware`: its
    /// `SATURATION_AWARE`).
    pub fn defaults(gamma: f64, r: &Robust, aware: bool) -> ReferenceGains {
        ReferenceGains {
            dead_zone: r.dead_zone,
            sigma: r.sigma,
            projection: r.radius > 0.0,
            saturation_aware: aware,
            allocate: true,
            shape: true,
            ..ReferenceGains::uniform(gamma)
        }
    }

    /// `Gains::ZERO`: nothing adapts; the reference shaped, the command allocated.
    pub fn zero() -> ReferenceGains {
        ReferenceGains {
            allocate: true,
            shape: true,
            ..ReferenceGains::uniform(0.0)
        }
    }
}

/// The rotors' trim thrusts, ranges, C_a and C_d (row by row), for the allocation and
/// the saturation-aware estimation error.
#[derive(Clone, Debug)]
struct Ranges {
    trim: Vec<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    ca: DMatrix<f64>,
    cd: Vec<[f64; 4]>,
}

/// The law with its state, in dynamic matrices.
#[derive(Clone, Debug)]
pub struct MracReference {
    gains: ReferenceGains,
    c: DMatrix<f64>,
    ds: DVector<f64>,
    /// a^k_i: the reference enters scaled so that y_m → r.
    r_scale: Vec<f64>,
    distributor: Option<DMatrix<f64>>,
    basis: Vec<f64>,
    t: f64,
    steps: u64,
    theta_t: DMatrix<f64>,
    theta_l: DMatrix<f64>,
    psi: DMatrix<f64>,
    reference: Vec<Filter>,
    ebar: Vec<Filter>,
    h: Filter,
    ref_z: Vec<DVector<f64>>,
    ebar_z: Vec<DVector<f64>>,
    zeta_z: Vec<DVector<f64>>,
    hu_z: Vec<DVector<f64>>,
    /// W_c and its state, when the design has one.
    compensator: Option<Discrete>,
    comp_z: DVector<f64>,
    /// The initial estimates, S and the projection radii of the robust modifications.
    theta_t0: DMatrix<f64>,
    theta_l0: DMatrix<f64>,
    psi0: DMatrix<f64>,
    s: DMatrix<f64>,
    radii: [f64; 3],
    ranges: Option<Ranges>,
    /// The reference channels' rate limits (rotor crates) and the shaped reference.
    rate_limit: Option<Vec<f64>>,
    r_shaped: Vec<f64>,
    /// y_m of the last step (zero before the first), for the simulator's error.
    y_m: Vec<f64>,
}

/// What one step produced: the command the crate returns and the virtual u.
#[derive(Clone, Debug, PartialEq)]
pub struct ReferenceStep {
    pub command: Vec<f64>,
    pub u: Vec<f64>,
}

impl MracReference {
    /// The law for a design at sample time `t`, basis frequencies `basis`, and
    /// the distributor when the crate commands rotors.
    pub fn new(
        d: &MracDesign,
        t: f64,
        basis: &[f64],
        distributor: Option<DMatrix<f64>>,
        gains: ReferenceGains,
        radius: f64,
    ) -> MracReference {
        let (k, m) = (d.kmax(), d.outputs());
        let p = d.regressor_states() + m + 2 * basis.len() + 1;
        let compensator = d.compensator.as_ref().map(|r| {
            let (ad, bd) = crate::discrete::zoh(&r.a, &r.b, t);
            (ad, bd, dense(&r.c), dense(&r.d))
        });
        let zeros = |count: usize| vec![DVector::zeros(k); count];
        let (theta_t0, theta_l0, psi0, s) = (
            dense(&d.theta_t0(2 * basis.len())),
            dense(&d.theta0()),
            dense(&d.psi0()),
            dense(&d.s),
        );
        let radii = crate::robust::radii(radius, &theta_l0, &psi0, &theta_t0, &s);
        MracReference {
            gains,
            c: dense(d.plant.c()),
            ds: DVector::from_iterator(m, d.ds.iter().map(Q::to_f64)),
            r_scale: d
                .row_degrees
                .iter()
                .map(|&k| d.shift.to_f64().powi(k as i32))
                .collect(),
            distributor,
            basis: basis.to_vec(),
            t,
            steps: 0,
            theta_t: theta_t0.clone(),
            theta_l: theta_l0.clone(),
            psi: psi0.clone(),
            theta_t0,
            theta_l0,
            psi0,
            s,
            radii,
            ranges: None,
            rate_limit: None,
            r_shaped: vec![0.0; m],
            reference: filters(&bank(&d.shift, &d.row_degrees, k, t)),
            ebar: filters(&ebar_bank(d, t)),
            h: filters(&bank(&d.shift, &[k], k, t)).remove(0),
            ref_z: zeros(m),
            ebar_z: zeros(m),
            zeta_z: zeros(p),
            hu_z: zeros(m),
            compensator,
            comp_z: DVector::zeros(d.compensator_states()),
            y_m: vec![0.0; m],
        }
    }

    /// The law the generator would bake for these options (schemes `mrac` and
    /// `distributed`; the `failure` scheme has its own law).
    pub fn for_options(
        o: &Options<'_>,
        gains: ReferenceGains,
    ) -> Result<MracReference, CodegenError> {
        let a = parse_model(o.model_text)
            .map_err(|e| CodegenError(format!("{}: {e}", o.model_path)))?;
        match o.scheme {
            Scheme::Mrac => Ok(MracReference::new(
                &o.mrac_design(&a)?,
                o.sample_time,
                o.basis_frequencies,
                None,
                gains,
                o.robust.radius,
            )),
            Scheme::Distributed => {
                let d = distributed_design(&a, o)?;
                let cd = DMatrix::from_fn(d.cd.rows(), d.cd.cols(), |i, j| {
                    crate::literal::nearest_f64(&d.cd[(i, j)])
                });
                let mut law = MracReference::new(
                    &d.mrac,
                    o.sample_time,
                    o.basis_frequencies,
                    Some(cd),
                    gains,
                    o.robust.radius,
                );
                law.rate_limit = Some(
                    d.rate_limit
                        .iter()
                        .map(crate::literal::nearest_f64)
                        .collect(),
                );
                law.ranges = Some(Ranges {
                    trim: d
                        .trim_rotor()
                        .iter()
                        .map(crate::literal::nearest_f64)
                        .collect(),
                    lo: d.f_min.iter().map(Q::to_f64).collect(),
                    hi: d
                        .f_max
                        .iter()
                        .map(|f| f.as_ref().map_or(f64::MAX, Q::to_f64))
                        .collect(),
                    ca: DMatrix::from_fn(d.ca.rows(), d.ca.cols(), |i, j| {
                        crate::literal::nearest_f64(&d.ca[(i, j)])
                    }),
                    cd: (0..d.cd.rows())
                        .map(|j| {
                            std::array::from_fn(|k| crate::literal::nearest_f64(&d.cd[(j, k)]))
                        })
                        .collect(),
                });
                Ok(law)
            }
            Scheme::Failure => Err(CodegenError(
                "the reference law covers the mrac and distributed schemes".into(),
            )),
        }
    }

    pub fn theta_t(&self) -> &DMatrix<f64> {
        &self.theta_t
    }
    pub fn theta_l(&self) -> &DMatrix<f64> {
        &self.theta_l
    }
    pub fn psi(&self) -> &DMatrix<f64> {
        &self.psi
    }
    /// The reference model's output y_m = W_m\[r\] of the last step.
    pub fn y_m(&self) -> &[f64] {
        &self.y_m
    }
    /// The same law and state with other adaptation gains (the baseline: zero).
    pub fn with_gains(self, gains: ReferenceGains) -> MracReference {
        MracReference { gains, ..self }
    }

    /// ω = [x; r; β(kT); 1] (6.20), (9.28).
    fn regressor(&mut self, x: &[f64], r: &[f64]) -> DVector<f64> {
        let time = self.steps as f64 * self.t;
        self.steps += 1;
        let beta = self
            .basis
            .iter()
            .flat_map(|w| [(w * time).sin(), (w * time).cos()]);
        let xc = self.comp_z.iter().copied();
        let len = x.len() + self.comp_z.len() + r.len() + 2 * self.basis.len() + 1;
        DVector::from_iterator(
            len,
            x.iter()
                .copied()
                .chain(xc)
                .chain(r.iter().copied())
                .chain(beta)
                .chain([1.0]),
        )
    }

    /// One sample of (7.48)–(7.58), explicit Euler for the laws.
    pub fn step(&mut self, x: &[f64], r: &[f64]) -> ReferenceStep {
        let m = self.ds.len();
        let r = self.shaped(r);
        let r: Vec<f64> = r.iter().zip(&self.r_scale).map(|(v, k)| v * k).collect();
        let r = &r[..];
        let omega = self.regressor(x, r);
        let y = &self.c * DVector::from_column_slice(x);
        let mut e_bar = DVector::zeros(m);
        for i in 0..m {
            let y_m = self.reference[i].step(&mut self.ref_z[i], r[i]);
            e_bar[i] = self.ebar[i].step(&mut self.ebar_z[i], y[i] - y_m);
            self.y_m[i] = y_m;
        }
        let zeta = DVector::from_iterator(
            omega.len(),
            (0..omega.len()).map(|j| self.h.step(&mut self.zeta_z[j], omega[j])),
        );
        let u = &self.theta_t * &omega;
        let applied = match &self.compensator {
            Some((ad, bd, c, d)) => {
                let y = c * &self.comp_z + d * &u;
                self.comp_z = ad * &self.comp_z + bd * &u;
                y
            }
            None => u.clone(),
        };
        let v = match &self.distributor {
            Some(cd) => (cd * &applied).as_slice().to_vec(),
            None => applied.as_slice().to_vec(),
        };
        let command = self.allocated(&v, &applied);
        let delivered = self.delivered(&u, &v, &command);
        let h_u = DVector::from_iterator(
            m,
            (0..m).map(|i| self.h.step(&mut self.hu_z[i], delivered[i])),
        );
        let xi = &self.theta_t * &zeta - h_u;
        let eps = &e_bar + &self.theta_l * &e_bar + &self.psi * &xi;
        let eta2: f64 = (1..m)
            .map(|i| (0..i).map(|j| e_bar[j] * e_bar[j]).sum::<f64>())
            .sum();
        let m2 = 1.0 + zeta.norm_squared() + xi.norm_squared() + eta2;
        self.adapt(&eps, &e_bar, &zeta, &xi, m2);
        ReferenceStep {
            command,
            u: u.as_slice().to_vec(),
        }
    }

    /// The reference after command shaping: each channel moves toward r by at most
    /// RATE_LIMIT·T per step (r itself unless shaping a rotor crate's reference).
    fn shaped(&mut self, r: &[f64]) -> Vec<f64> {
        let Some(limit) = self.rate_limit.as_ref().filter(|_| self.gains.shape) else {
            return r.to_vec();
        };
        for ((s, r), rho) in self.r_shaped.iter_mut().zip(r).zip(limit) {
            let most = rho * self.t;
            *s += (r - *s).max(-most).min(most);
        }
        self.r_shaped.clone()
    }

    /// The rotor command: v = C_d·u_c, or with the allocation on, v when trim + v is
    /// inside the ranges and else [`crate::allocate::desaturate`] about the trim, minus it.
    fn allocated(&self, v: &[f64], u_c: &DVector<f64>) -> Vec<f64> {
        let Some(r) = self.ranges.as_ref().filter(|_| self.gains.allocate) else {
            return v.to_vec();
        };
        let thrust: Vec<f64> = v.iter().zip(&r.trim).map(|(v, t)| t + v).collect();
        if (0..v.len()).all(|j| r.lo[j] <= thrust[j] && thrust[j] <= r.hi[j]) {
            return v.to_vec();
        }
        let Ok(w) = <[f64; 4]>::try_from(u_c.as_slice()) else {
            return v.to_vec();
        };
        let f = crate::allocate::desaturate(&r.cd, &r.lo, &r.hi, &r.trim, &w);
        f.iter().zip(&r.trim).map(|(f, t)| f - t).collect()
    }

    /// The virtual command the rotors deliver: u + C_a·(v_sat − v), v_sat the rotor
    /// command `out` clipped to the thrust ranges (u itself unless saturation-aware, or
    /// with W_c between u and the rotors).
    fn delivered(&self, u: &DVector<f64>, v: &[f64], out: &[f64]) -> DVector<f64> {
        let aware = self.gains.saturation_aware && self.compensator.is_none();
        let Some(r) = self.ranges.as_ref().filter(|_| aware) else {
            return u.clone();
        };
        let cut = DVector::from_iterator(
            v.len(),
            (0..v.len()).map(|j| (r.trim[j] + out[j]).clamp(r.lo[j], r.hi[j]) - r.trim[j] - v[j]),
        );
        u + &r.ca * cut
    }

    /// One explicit Euler step of the continuous-time law [`law_rates`], then the projection.
    fn adapt(
        &mut self,
        eps: &DVector<f64>,
        e_bar: &DVector<f64>,
        zeta: &DVector<f64>,
        xi: &DVector<f64>,
        m2: f64,
    ) {
        let dev = Deviations {
            theta_l: &self.theta_l - &self.theta_l0,
            psi: &self.psi - &self.psi0,
            theta_t: &self.theta_t - &self.theta_t0,
        };
        let dist2 = [
            dev.theta_l.norm_squared(),
            dev.psi.norm_squared(),
            crate::robust::s_norm(&dev.theta_t, &self.s).powi(2),
        ];
        let sigma = std::array::from_fn(|b| {
            crate::robust::switching_sigma(self.gains.sigma, dist2[b], self.radii[b] / 2.0)
        });
        let signals = LawSignals {
            eps,
            e_bar,
            zeta,
            xi,
            m2,
        };
        let r = law_rates(&self.ds, self.gains, &signals, Some((&dev, sigma)));
        self.theta_l += r.theta_l * self.t;
        self.theta_t += r.theta_t * self.t;
        self.psi += r.psi * self.t;
        if self.gains.projection {
            let [rl, rp, rt] = self.radii;
            crate::robust::project_box(&mut self.theta_l, &self.theta_l0, rl, None);
            crate::robust::project_box(&mut self.psi, &self.psi0, rp, Some(&self.ds));
            crate::robust::project_s_ball(&mut self.theta_t, &self.theta_t0, &self.s, rt);
        }
    }
}

/// Estimates minus their initial values: θ_l − θ_l(0), Ψ − Ψ(0), Θᵀ − Θᵀ(0).
#[derive(Clone, Debug)]
pub struct Deviations {
    pub theta_l: DMatrix<f64>,
    pub psi: DMatrix<f64>,
    pub theta_t: DMatrix<f64>,
}

/// The signals the adaptive law reads at one instant.
#[derive(Clone, Copy, Debug)]
pub struct LawSignals<'a> {
    pub eps: &'a DVector<f64>,
    pub e_bar: &'a DVector<f64>,
    pub zeta: &'a DVector<f64>,
    pub xi: &'a DVector<f64>,
    pub m2: f64,
}

/// d/dt of the estimates, the continuous-time law the crates integrate:
/// (7.55) θ̇_i = −γ_l ε_i η_i / m² (the strictly lower triangle, η_i = (ē_1 … ē_{i−1}));
/// (7.56) Θ̇ᵀ = −γ_θ D_s ε ζᵀ / m²; (7.57) Ψ̇ = −γ_ψ ε ξᵀ / m² (= (9.45)–(9.47)); the
/// gradient terms scaled by the dead-zone factor, and with `leak` = (x − x(0), σ_s per
/// block θ_l, Ψ, Θᵀ) each block also −γ·σ_s·(x − x(0)) (crates/codegen/src/robust.rs).
#[derive(Clone, Debug, PartialEq)]
pub struct LawRates {
    pub theta_l: DMatrix<f64>,
    pub theta_t: DMatrix<f64>,
    pub psi: DMatrix<f64>,
}

pub fn law_rates(
    ds: &DVector<f64>,
    g: ReferenceGains,
    s: &LawSignals<'_>,
    leak: Option<(&Deviations, [f64; 3])>,
) -> LawRates {
    let f = crate::robust::dead_zone_factor(s.eps.norm_squared(), s.m2, g.dead_zone) / s.m2;
    let mut lower = s.eps * s.e_bar.transpose();
    lower.fill_upper_triangle(0.0, 0);
    let ds_eps =
        DVector::from_iterator(s.eps.len(), s.eps.iter().zip(ds.iter()).map(|(e, d)| e * d));
    let mut r = LawRates {
        theta_l: lower * (-g.l * f),
        theta_t: ds_eps * s.zeta.transpose() * (-g.theta * f),
        psi: s.eps * s.xi.transpose() * (-g.psi * f),
    };
    if let Some((dev, [sl, sp, st])) = leak {
        r.theta_l -= &dev.theta_l * (g.l * sl);
        r.psi -= &dev.psi * (g.psi * sp);
        r.theta_t -= &dev.theta_t * (g.theta * st);
    }
    r
}

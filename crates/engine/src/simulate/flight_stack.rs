//! The flight-stack arm of a campaign: the frozen baseline flown as PX4's
//! control allocator flies it after a detected motor failure. The baseline's
//! command is read back as the wrench it asks for (C_a·u, the design's C_a);
//! until a failure is detected it flies unchanged; from the failure time plus
//! the detection delay on, the failed rotors' columns are removed and the
//! wrench is allocated by the minimum-norm pseudo-inverse of the rest, then
//! desaturated with the generated crates' priorities (yaw first, thrust
//! shifted, roll and pitch last: `rotorproof_codegen::allocate`). Every failure
//! kind counts as detected: the stack stops commanding that rotor.

use rotorproof_airframe::Airframe;
use rotorproof_codegen::allocate::{AXES, desaturate};
use rotorproof_failures::{Pattern, allocation};
use rotorproof_field::OrderedField;
use rotorproof_sim::{Command, Controller, Failure, STATES};
use std::collections::BTreeMap;

/// The re-allocation for one detected failed set.
struct Allocator {
    cd: Vec<[f64; AXES]>,
    base: Vec<f64>,
}

pub struct FlightStack {
    inner: Box<dyn Controller>,
    /// C_a row by row (F_z, T_x, T_y, T_z), the design's.
    ca: [Vec<f64>; AXES],
    lo: Vec<f64>,
    hi: Vec<f64>,
    /// The hover wrench of the design.
    hover: [f64; AXES],
    /// (detection time, rotor from 0), in time order.
    detections: Vec<(f64, usize)>,
    samples: u64,
    exact_ca: rotorproof_matrix::Matrix<rotorproof_field::Q23>,
    allocators: BTreeMap<u32, Option<Allocator>>,
}

impl FlightStack {
    /// Wraps `inner` for the airframe it was designed for, knowing `failures`
    /// `delay` seconds after each happens.
    pub fn new(
        inner: Box<dyn Controller>,
        a: &Airframe,
        failures: &[Failure],
        delay: f64,
    ) -> FlightStack {
        let exact_ca = a.effectiveness();
        let ca = std::array::from_fn(|i| {
            (0..a.rotor_count())
                .map(|j| exact_ca[(i, j)].to_f64())
                .collect()
        });
        let mut detections: Vec<(f64, usize)> =
            failures.iter().map(|f| (f.time + delay, f.rotor)).collect();
        detections.sort_by(|x, y| x.0.total_cmp(&y.0));
        FlightStack {
            inner,
            ca,
            lo: a.rotors.iter().map(|r| r.f_min.to_f64()).collect(),
            hi: a
                .rotors
                .iter()
                .map(|r| r.f_max.as_ref().map_or(f64::MAX, OrderedField::to_f64))
                .collect(),
            hover: [(a.mass.clone() * a.g.clone()).to_f64(), 0.0, 0.0, 0.0],
            detections,
            samples: 0,
            exact_ca,
            allocators: BTreeMap::new(),
        }
    }

    /// The failed set detected by time `t`, as a bit mask.
    fn detected(&self, t: f64) -> u32 {
        self.detections
            .iter()
            .filter(|(at, _)| *at <= t)
            .fold(0, |m, (_, r)| m | 1 << r)
    }

    /// The pseudo-inverse of the working columns and the trim it gives, made
    /// once per failed set; `None` when they cannot span the wrench (the stack
    /// then keeps the baseline's command).
    fn prepare(&mut self, mask: u32) {
        let (ca, hover) = (&self.exact_ca, self.hover);
        self.allocators.entry(mask).or_insert_with(|| {
            let lambda = allocation(ca, Pattern(mask))?;
            let cd: Vec<[f64; AXES]> = (0..lambda.rows())
                .map(|j| std::array::from_fn(|k| lambda[(j, k)].to_f64()))
                .collect();
            let base = cd
                .iter()
                .map(|row| (0..AXES).map(|k| row[k] * hover[k]).sum())
                .collect();
            Some(Allocator { cd, base })
        });
    }

    fn wrench_of(&self, u: &[f64]) -> [f64; AXES] {
        std::array::from_fn(|i| self.ca[i].iter().zip(u).map(|(a, b)| a * b).sum())
    }
}

impl Controller for FlightStack {
    fn sample_time(&self) -> f64 {
        self.inner.sample_time()
    }

    fn step(&mut self, x: &[f64; STATES], r: &[f64; 4]) -> Command {
        let t = self.samples as f64 * self.inner.sample_time();
        self.samples += 1;
        let command = self.inner.step(x, r);
        let mask = self.detected(t);
        if mask == 0 {
            return command;
        }
        let w = match &command {
            Command::Rotors(u) => self.wrench_of(u),
            Command::Wrench(w) => std::array::from_fn(|k| w.get(k).copied().unwrap_or(0.0)),
        };
        self.prepare(mask);
        let Some(Some(al)) = self.allocators.get(&mask) else {
            return command;
        };
        let demand: [f64; AXES] = std::array::from_fn(|k| w[k] - self.hover[k]);
        Command::Rotors(desaturate(&al.cd, &self.lo, &self.hi, &al.base, &demand))
    }

    fn model_output(&self) -> [f64; 4] {
        self.inner.model_output()
    }

    fn estimates(&self) -> Vec<f64> {
        self.inner.estimates()
    }

    fn estimate_names(&self) -> Vec<String> {
        self.inner.estimate_names()
    }

    fn faults(&self) -> u32 {
        self.inner.faults()
    }
}

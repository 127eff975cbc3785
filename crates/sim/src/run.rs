//! The closed loop: fixed-step RK4 on the nonlinear plant, the controller
//! sampled every T = its sample time with its command held between samples
//! (zero-order hold), the failure model and saturation between command and
//! plant, and the measurements of the run.

use crate::failure::{FailureState, clip};
use crate::noise::NoiseState;
use crate::plant::{Plant, STATES};
use crate::rk4::rk4_step;
use crate::scenario::Scenario;
use rotorproof_json::PathError;

/// What a controller asks for, in absolute units (trims already added).
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// (F_z, T_x, T_y, T_z): distributed to the rotors by the plant's C_d.
    Wrench(Vec<f64>),
    /// One thrust per rotor.
    Rotors(Vec<f64>),
}

/// A sampled controller in the loop. Implementations translate to and from
/// their own coordinates (deviations from a trim); the simulator sees only
/// absolute states, references and commands.
pub trait Controller {
    /// Seconds between samples.
    fn sample_time(&self) -> f64;
    /// One sample at state x_p and reference r = (z_E, y_E, x_E, ψ).
    fn step(&mut self, x: &[f64; STATES], r: &[f64; 4]) -> Command;
    /// The reference model output y_m of the last sample (absolute); the
    /// tracking error measured is e = y − y_m, the error the MRAC drives to zero.
    fn model_output(&self) -> [f64; 4];
    /// Parameter estimates worth plotting (names from `estimate_names`).
    fn estimates(&self) -> Vec<f64>;
    fn estimate_names(&self) -> Vec<String>;
    /// Samples the controller rejected (non-finite input or result).
    fn faults(&self) -> u32;
}

/// One recorded instant.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    pub t: f64,
    /// The plant state x_p.
    pub x: [f64; STATES],
    pub y: [f64; 4],
    pub y_m: [f64; 4],
    pub r: [f64; 4],
    /// Delivered rotor thrusts.
    pub u: Vec<f64>,
    pub estimates: Vec<f64>,
}

/// What was measured over a run.
#[derive(Clone, Debug, PartialEq)]
pub struct Metrics {
    /// RMS of e = y − y_m per output over the run.
    pub rms_error: [f64; 4],
    /// RMS of y − r per output (reference, not reference model).
    pub rms_reference_error: [f64; 4],
    /// max |e_i| over the acceptance window at the end.
    pub final_error: [f64; 4],
    pub peak_thrust: f64,
    /// Seconds during which some rotor command lay outside [f_min, f_max].
    pub saturation_time: f64,
    /// Every state stayed finite and within ± the acceptance bound.
    pub bounded: bool,
    /// When the bound was first exceeded (the run stops there).
    pub diverged_at: Option<f64>,
    pub controller_faults: u32,
    /// Simulated time actually covered.
    pub simulated: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    pub samples: Vec<Sample>,
    pub metrics: Metrics,
    pub estimate_names: Vec<String>,
    /// The thrust each lock-in-place failure held, in the scenario's order
    /// (`None` for other kinds, or a lock not reached): the plant that was flown.
    pub lock_values: Vec<Option<f64>>,
}

impl Metrics {
    /// Bounded, covering the whole acceptance window and, when the scenario
    /// states them, every final error within its bound.
    pub fn accepts(&self, s: &Scenario) -> bool {
        let within = s
            .acceptance
            .final_error
            .is_none_or(|b| self.final_error.iter().zip(b).all(|(e, b)| *e <= b));
        self.bounded && self.covers_window(s) && within
    }

    /// Whether the run simulated at least the acceptance window (a shorter run judges nothing).
    pub fn covers_window(&self, s: &Scenario) -> bool {
        self.simulated >= s.acceptance.window * (1.0 - 1e-9)
    }
}

/// Whole number of plant steps per `period`, or an error naming `field`.
fn steps_per(period: f64, h: f64, field: &str, what: &str) -> Result<usize, PathError> {
    let n = (period / h).round();
    if n < 1.0 || (n * h - period).abs() > 1e-9 * period.max(1.0) {
        return Err(PathError::new(
            field,
            format!("{what} {period} s is not a whole multiple of the plant step {h} s"),
        ));
    }
    Ok(n as usize)
}

/// Accumulates the per-step measurements.
struct Meter {
    sum_e2: [f64; 4],
    sum_r2: [f64; 4],
    count: usize,
    final_error: [f64; 4],
    peak: f64,
    saturated: f64,
    window_start: f64,
}

impl Meter {
    fn add(&mut self, t: f64, y: &[f64; 4], y_m: &[f64; 4], r: &[f64; 4], u: &[f64]) {
        for i in 0..4 {
            let e = y[i] - y_m[i];
            self.sum_e2[i] += e * e;
            self.sum_r2[i] += (y[i] - r[i]).powi(2);
            if t >= self.window_start {
                self.final_error[i] = self.final_error[i].max(e.abs());
            }
        }
        self.count += 1;
        self.peak = u.iter().fold(self.peak, |m, x| m.max(*x));
    }

    fn rms(sum: &[f64; 4], n: usize) -> [f64; 4] {
        sum.map(|s| (s / n.max(1) as f64).sqrt())
    }
}

/// What a run keeps besides its metrics.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Recording {
    /// A [`Sample`] every `record_every` seconds and at the end (what `simulate` does).
    Samples,
    /// No samples (`Run::samples` empty): the metrics are the same, bit for bit.
    MetricsOnly,
}

/// `k % n == 0` for k = 0, 1, 2, … (one call per k), without a division per step.
struct Every {
    n: usize,
    left: usize,
}

impl Every {
    fn new(n: usize) -> Every {
        Every {
            n: n.max(1),
            left: 0,
        }
    }

    fn tick(&mut self) -> bool {
        let now = self.left == 0;
        self.left = if now { self.n - 1 } else { self.left - 1 };
        now
    }
}

/// Runs `scenario` on `plant` with `ctrl`; `progress` gets the fraction done now and then.
pub fn simulate(
    plant: &Plant,
    s: &Scenario,
    ctrl: &mut dyn Controller,
    progress: &mut dyn FnMut(f64),
) -> Result<Run, PathError> {
    simulate_with(plant, s, ctrl, progress, Recording::Samples)
}

/// [`simulate`], keeping samples or not.
pub fn simulate_with(
    plant: &Plant,
    s: &Scenario,
    ctrl: &mut dyn Controller,
    progress: &mut dyn FnMut(f64),
    recording: Recording,
) -> Result<Run, PathError> {
    let h = s.plant_step;
    let per_sample = steps_per(
        ctrl.sample_time(),
        h,
        "plant_step",
        "the controller's sample time",
    )?;
    let per_record = steps_per(s.record_every, h, "record_every", "record_every")?;
    let steps = (s.horizon / h).round() as usize;
    let (mut sample_now, mut record_now) = (Every::new(per_sample), Every::new(per_record));
    let mut report_now = Every::new(steps / 100);
    let mut failures = FailureState::new(&s.failures);
    let mut noise = s.sensor_noise.as_ref().map(NoiseState::new);
    let mut x = s.initial_state;
    let mut m = Meter {
        sum_e2: [0.0; 4],
        sum_r2: [0.0; 4],
        count: 0,
        final_error: [0.0; 4],
        peak: 0.0,
        saturated: 0.0,
        window_start: s.horizon - s.acceptance.window,
    };
    let (mut v, mut y_m) = (vec![0.0; plant.rotors()], [0.0; 4]);
    let mut saturating = false;
    let mut samples = Vec::new();
    // The time of the last sample, recorded or not: what the run covered.
    let mut last_sample = None;
    let mut diverged_at = None;
    for k in 0..=steps {
        let t = k as f64 * h;
        let (y, r) = (plant.output(&x), s.reference.at(t));
        if sample_now.tick() {
            // The controller sees the noisy state; the plant and the errors stay true.
            let seen = noise.as_mut().map_or(x, |n| n.seen(&x));
            v = rotor_commands(plant, ctrl.step(&seen, &r))?;
            y_m = ctrl.model_output();
            saturating = v.iter().zip(&plant.ranges).any(|(c, r)| clip(*c, *r) != *c);
        }
        if saturating {
            m.saturated += h;
        }
        let u = failures.apply(t, &v, &plant.ranges);
        m.add(t, &y, &y_m, &r, &u);
        if record_now.tick() || k == steps {
            last_sample = Some(t);
            if recording == Recording::Samples {
                samples.push(Sample {
                    t,
                    x,
                    y,
                    y_m,
                    r,
                    u: u.clone(),
                    estimates: ctrl.estimates(),
                });
            }
        }
        if !within(&x, s.acceptance.bound) {
            diverged_at = Some(t);
            break;
        }
        if k == steps {
            break;
        }
        let w = plant.wrench(&u);
        x = rk4_step(&|_t, x: &[f64; STATES]| plant.derivative(x, &w), t, &x, h);
        if report_now.tick() {
            progress(k as f64 / steps as f64);
        }
    }
    let metrics = Metrics {
        rms_error: Meter::rms(&m.sum_e2, m.count),
        rms_reference_error: Meter::rms(&m.sum_r2, m.count),
        final_error: if diverged_at.is_some() {
            [f64::INFINITY; 4]
        } else {
            m.final_error
        },
        peak_thrust: m.peak,
        saturation_time: m.saturated,
        bounded: diverged_at.is_none(),
        diverged_at,
        controller_faults: ctrl.faults(),
        simulated: last_sample.unwrap_or(0.0),
    };
    Ok(Run {
        samples,
        metrics,
        estimate_names: ctrl.estimate_names(),
        lock_values: failures.lock_values().to_vec(),
    })
}

fn within(x: &[f64; STATES], bound: f64) -> bool {
    x.iter().all(|v| v.is_finite() && v.abs() <= bound)
}

fn rotor_commands(plant: &Plant, c: Command) -> Result<Vec<f64>, PathError> {
    let v = match c {
        Command::Wrench(w) if w.len() == 4 => plant.distribute(&w),
        Command::Rotors(u) if u.len() == plant.rotors() => u,
        Command::Wrench(w) => {
            return Err(PathError::new(
                "controller",
                format!("returned a wrench of {} components, not 4", w.len()),
            ));
        }
        Command::Rotors(u) => {
            return Err(PathError::new(
                "controller",
                format!(
                    "commands {} rotors, the airframe has {}",
                    u.len(),
                    plant.rotors()
                ),
            ));
        }
    };
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::PlantOverrides;

    /// Altitude and attitude hold, its estimate the sample count.
    struct Hold(u32);

    impl Controller for Hold {
        fn sample_time(&self) -> f64 {
            0.002
        }
        fn step(&mut self, x: &[f64; STATES], r: &[f64; 4]) -> Command {
            self.0 += 1;
            let att = |a: f64, rate: f64| -0.05 * a - 0.01 * rate;
            let fz = 2.0 * (9.8 + 4.0 * (r[0] - x[2]) - 4.0 * x[5]);
            Command::Wrench(vec![fz, att(x[6], x[9]), att(x[7], x[10]), 1e-3])
        }
        fn model_output(&self) -> [f64; 4] {
            [1.0, 0.0, 0.0, 0.0]
        }
        fn estimates(&self) -> Vec<f64> {
            vec![self.0 as f64]
        }
        fn estimate_names(&self) -> Vec<String> {
            vec!["samples".into()]
        }
        fn faults(&self) -> u32 {
            0
        }
    }

    fn both(extra: &str) -> (Run, Run) {
        let model = include_str!("../../../models/quad-x.json");
        let plant = Plant::new(
            &rotorproof_airframe::parse_model(model).unwrap(),
            &PlantOverrides::default(),
        )
        .unwrap();
        let s = Scenario::parse(&format!(
            r#"{{"name": "t", "controller": "test", "horizon": 3, "plant_step": 0.001,
            "record_every": 0.01, "reference": [{{"from": 0, "z_E": 1}}],
            "sensor_noise": {{"noise_seed": 3, "attitude": 0.01, "rate": 0.05}},
            "failures": [{{"rotor": 2, "time": 1, "type": "loss_of_effectiveness", "k": 0.5}}]
            {extra}}}"#
        ))
        .unwrap();
        let fly = |r| simulate_with(&plant, &s, &mut Hold(0), &mut |_| {}, r).unwrap();
        (fly(Recording::Samples), fly(Recording::MetricsOnly))
    }

    #[test]
    fn metrics_do_not_depend_on_recording() {
        let (with, without) = both("");
        assert_eq!(with.metrics, without.metrics);
        assert!(with.metrics.bounded && with.metrics.simulated == 3.0);
        assert_eq!((with.samples.len(), without.samples.len()), (301, 0));
        // t = 1: samples at 0, 0.002, …, 1.
        assert_eq!(with.samples[100].estimates, vec![501.0]);
    }

    #[test]
    fn a_divergence_between_samples_covers_up_to_the_last_sample() {
        // A bound of 0.5 on every state: left between two recorded instants.
        let (with, without) = both(r#", "acceptance": {"bound": 0.5, "window": 1}"#);
        let at = with.metrics.diverged_at.expect("leaves the bound");
        let last = with.samples.last().unwrap().t;
        assert!(last < at && with.metrics.simulated == last, "{at} {last}");
        assert_eq!(with.metrics, without.metrics);
    }

    #[test]
    fn every_n_is_k_mod_n() {
        for n in [1, 2, 7] {
            let mut e = Every::new(n);
            assert!((0..50).all(|k| e.tick() == (k % n == 0)));
        }
        let mut e = Every::new(0);
        assert!((0..5).all(|_| e.tick()));
    }
}

//! The loop machinery with hand-written controllers (crates/sim knows no
//! generated crate): sampling and zero-order hold, divergence detection,
//! failures between command and plant, and the compensability gate.

use rotorproof_sim::{
    Command, Controller, Failure, FailureKind, Plant, PlantOverrides, STATES, Scenario,
    first_noncompensable, simulate,
};

fn airframe(file: &str) -> rotorproof_airframe::Airframe {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/").to_string() + file;
    rotorproof_airframe::parse_model(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn scenario(extra: &str) -> Scenario {
    // `extra` may set its own horizon: keys are unique in strict JSON.
    let horizon = if extra.contains("\"horizon\"") {
        ""
    } else {
        r#""horizon": 2, "#
    };
    let text = format!(
        r#"{{"name": "t", "controller": "test", {horizon}"plant_step": 0.001, "record_every": 0.001,
        "reference": [{{"from": 0, "z_E": 1}}] {extra}}}"#
    );
    Scenario::parse(&text).unwrap()
}

/// A PD altitude hold with attitude damping; counts its samples; command = its sample count
/// on the yaw torque (scaled by m, so m = 0 means no command at all) makes the hold visible.
struct Pd {
    t_s: f64,
    samples: u32,
    m: f64,
}

impl Controller for Pd {
    fn sample_time(&self) -> f64 {
        self.t_s
    }
    fn step(&mut self, x: &[f64; STATES], r: &[f64; 4]) -> Command {
        self.samples += 1;
        let fz = self.m * (9.8 + 4.0 * (r[0] - x[2]) - 4.0 * x[5]);
        let att = |a: f64, rate: f64| -0.05 * a - 0.01 * rate;
        Command::Wrench(vec![
            fz,
            att(x[6], x[9]),
            att(x[7], x[10]),
            1e-4 * self.m * self.samples as f64,
        ])
    }
    fn model_output(&self) -> [f64; 4] {
        [1.0, 0.0, 0.0, 0.0]
    }
    fn estimates(&self) -> Vec<f64> {
        vec![self.samples as f64]
    }
    fn estimate_names(&self) -> Vec<String> {
        vec!["samples".into()]
    }
    fn faults(&self) -> u32 {
        0
    }
}

#[test]
fn controller_is_sampled_at_its_rate_and_held_between_samples() {
    let plant = Plant::new(&airframe("quad-x.json"), &PlantOverrides::default()).unwrap();
    let mut c = Pd {
        t_s: 0.01,
        samples: 0,
        m: 2.0,
    };
    let run = simulate(&plant, &scenario(""), &mut c, &mut |_| {}).unwrap();
    // t = 0, 0.01, ..., 2.0: 201 samples.
    assert_eq!(c.samples, 201);
    // The recorded thrusts change only at sample instants (every 10 plant steps).
    let changes: Vec<usize> = run
        .samples
        .windows(2)
        .enumerate()
        .filter(|(_, w)| w[0].u != w[1].u)
        .map(|(k, _)| k + 1)
        .collect();
    assert!(
        !changes.is_empty() && changes.iter().all(|k| k % 10 == 0),
        "{:?}",
        &changes[..changes.len().min(10)]
    );
    assert!(run.metrics.bounded);
    // The PD loop (double pole at −2, plus drag) lifts the quad to 1 − 5e⁻⁴ ≈ 0.91 m by 2 s
    // without drag; 0.886 measured with it.
    let z = run.samples.last().unwrap().y[0];
    assert!(z > 0.85 && z < 0.92, "z = {z}");
}

#[test]
fn a_sample_time_that_is_not_a_multiple_of_the_step_is_refused() {
    let plant = Plant::new(&airframe("quad-x.json"), &PlantOverrides::default()).unwrap();
    let mut c = Pd {
        t_s: 0.0015,
        samples: 0,
        m: 2.0,
    };
    let e = simulate(&plant, &scenario(""), &mut c, &mut |_| {}).unwrap_err();
    assert_eq!(e.path, "plant_step", "{e}");
}

#[test]
fn free_fall_is_detected_as_unbounded() {
    let plant = Plant::new(&airframe("quad-x.json"), &PlantOverrides::default()).unwrap();
    // m = 0: no thrust at all, and a bound of 10 m.
    let mut c = Pd {
        t_s: 0.001,
        samples: 0,
        m: 0.0,
    };
    let s = scenario(r#", "horizon": 5, "acceptance": {"bound": 10, "window": 1}"#);
    let run = simulate(&plant, &s, &mut c, &mut |_| {}).unwrap();
    let t = run.metrics.diverged_at.expect("leaves the bound");
    // The bound is on every state: the sink rate reaches 10 m/s first. With drag −0.25·ż,
    // ż = −39.2(1 − e^(−t/4)), so |ż| = 10 at t = −4 ln(1 − 10/39.2) = 1.1775 s.
    let expected = -4.0 * (1.0f64 - 10.0 / 39.2).ln();
    assert!(
        !run.metrics.bounded && (t - expected).abs() < 2e-3,
        "{t} vs {expected}"
    );
    assert!(!run.metrics.accepts(&s));
}

#[test]
fn a_locked_rotor_delivers_its_lock_value_in_the_loop() {
    let plant = Plant::new(&airframe("quad-x.json"), &PlantOverrides::default()).unwrap();
    let mut c = Pd {
        t_s: 0.001,
        samples: 0,
        m: 2.0,
    };
    let s = scenario(
        r#", "failures": [{"rotor": 2, "time": 1, "type": "lock_in_place", "value": 3.5}]"#,
    );
    let run = simulate(&plant, &s, &mut c, &mut |_| {}).unwrap();
    for smp in &run.samples {
        let locked = smp.u[1] == 3.5;
        assert_eq!(locked, smp.t >= 1.0, "t = {}: u = {:?}", smp.t, smp.u);
    }
}

#[test]
fn compensability_gate_follows_the_exact_analysis() {
    let fail = |rotor: usize, time: f64| Failure {
        rotor: rotor - 1,
        time,
        kind: FailureKind::LossOfControl {
            u0: 0.0,
            terms: vec![],
        },
    };
    let quad = airframe("quad-x.json");
    assert_eq!(
        first_noncompensable(&quad, &[fail(1, 5.0)]).unwrap(),
        Some((vec![1], 5.0))
    );
    assert_eq!(first_noncompensable(&quad, &[]).unwrap(), None);
    let hexa = airframe("hexa-nnppnp.json");
    assert_eq!(
        first_noncompensable(&hexa, &[fail(1, 10.0), fail(4, 30.0)]).unwrap(),
        None
    );
    assert_eq!(
        first_noncompensable(&hexa, &[fail(1, 10.0), fail(3, 30.0)]).unwrap(),
        Some((vec![1, 3], 30.0))
    );
    // {2} alone is not compensable on NNPPNP (Fig. 3.2 numbering), whatever comes later.
    assert_eq!(
        first_noncompensable(&hexa, &[fail(2, 1.0), fail(5, 3.0)]).unwrap(),
        Some((vec![2], 1.0))
    );
}

/// Commands the hover wrench whatever it sees, and records what it sees.
struct Spy {
    seen: Vec<[f64; STATES]>,
}

impl Controller for Spy {
    fn sample_time(&self) -> f64 {
        0.001
    }
    fn step(&mut self, x: &[f64; STATES], _r: &[f64; 4]) -> Command {
        self.seen.push(*x);
        Command::Wrench(vec![2.0 * 9.8, 0.0, 0.0, 0.0])
    }
    fn model_output(&self) -> [f64; 4] {
        [0.0; 4]
    }
    fn estimates(&self) -> Vec<f64> {
        vec![]
    }
    fn estimate_names(&self) -> Vec<String> {
        vec![]
    }
    fn faults(&self) -> u32 {
        0
    }
}

#[test]
fn sensor_noise_reaches_the_controller_only_and_follows_its_seed() {
    let plant = Plant::new(&airframe("quad-x.json"), &PlantOverrides::default()).unwrap();
    let fly = |noise: &str| {
        let s = scenario(&format!(r#", "horizon": 4, "sensor_noise": {noise}"#));
        let mut c = Spy { seen: vec![] };
        let run = simulate(&plant, &s, &mut c, &mut |_| {}).unwrap();
        (run, c.seen)
    };
    let sigma = [0.01, 0.02, 0.003, 0.05];
    let noise = |seed: u64, dist: &str| {
        format!(
            r#"{{"noise_seed": {seed}, "distribution": "{dist}", "position": {}, "velocity": {}, "attitude": {}, "rate": {}}}"#,
            sigma[0], sigma[1], sigma[2], sigma[3]
        )
    };
    let (a, seen_a) = fly(&noise(5, "gaussian"));
    let (b, seen_b) = fly(&noise(5, "gaussian"));
    let (c, seen_c) = fly(&noise(6, "gaussian"));
    let (u, seen_u) = fly(&noise(5, "uniform"));
    assert_eq!((&a, &seen_a), (&b, &seen_b), "same seed, same run");
    assert_ne!(seen_a, seen_c, "another seed, other noise");
    // The command ignores what it sees, so the plant (and its measurements) never change.
    assert_eq!(
        (a.samples.clone(), a.metrics.clone()),
        (c.samples, c.metrics)
    );
    assert_eq!(a.samples, u.samples);
    for (seen, bounded) in [(&seen_a, None), (&seen_u, Some(3f64.sqrt()))] {
        let mut s2 = [0.0; 4];
        for (x, smp) in seen.iter().zip(&a.samples) {
            for i in 0..STATES {
                let d = x[i] - smp.x[i];
                s2[i / 3] += d * d / 3.0;
                if let Some(k) = bounded {
                    assert!(d.abs() <= k * sigma[i / 3] * (1.0 + 1e-12), "{d}");
                }
            }
        }
        for g in 0..4 {
            let sd = (s2[g] / seen.len() as f64).sqrt();
            assert!((sd / sigma[g] - 1.0).abs() < 0.05, "group {g}: {sd}");
        }
    }
}

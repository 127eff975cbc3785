//! One plant step (RK4 of the nonlinear model, four evaluations of f) and one
//! step of the generated hexa-nnppnp-distributed controller, alone and together,
//! and one simulated second of the closed loop (2000 plant steps, 1000
//! controller steps) with and without samples: where the time of a campaign run goes.

use criterion::{Criterion, criterion_group, criterion_main};
use hexa_nnppnp_distributed::constants as c;
use rotorproof_sim::{
    Command, Controller, INPUTS, Plant, PlantOverrides, Recording, STATES, Scenario, rk4_step,
    simulate_with,
};
use std::hint::black_box;

const MODEL: &str = include_str!("../../../models/flight/hexa-nnppnp-tw25.json");
const SCENARIO: &str = include_str!("../../../models/scenarios/hexa-ch9-case1.json");
const H: f64 = 0.0005;

fn plant() -> Plant {
    let a = rotorproof_airframe::parse_model(MODEL).expect("model");
    Plant::new(&a, &PlantOverrides::default()).expect("plant")
}

/// A state near hover with every angle and rate nonzero, so no term vanishes.
fn state() -> [f64; STATES] {
    std::array::from_fn(|i| 0.01 * (i as f64 + 1.0))
}

/// The generated crate behind the simulator's trait (absolute rotor thrusts).
struct Hexa(hexa_nnppnp_distributed::Controller);

impl Controller for Hexa {
    fn sample_time(&self) -> f64 {
        c::SAMPLE_TIME
    }
    fn step(&mut self, x: &[f64; STATES], r: &[f64; 4]) -> Command {
        let u = self.0.step(x, r);
        Command::Rotors(u.iter().zip(c::TRIM_ROTOR).map(|(a, b)| a + b).collect())
    }
    fn model_output(&self) -> [f64; 4] {
        self.0.signals().y_m
    }
    fn estimates(&self) -> Vec<f64> {
        Vec::new()
    }
    fn estimate_names(&self) -> Vec<String> {
        Vec::new()
    }
    fn faults(&self) -> u32 {
        self.0.fault_count()
    }
}

/// One second of hexa-ch9-case1 (the hover from 0.8 s, the failure at 0.5 s).
fn one_second() -> Scenario {
    let text = SCENARIO
        .replace("\"horizon\": 120", "\"horizon\": 1")
        .replace("\"from\": 4", "\"from\": 0.8")
        .replace("\"time\": 20", "\"time\": 0.5")
        .replace("\"window\": 5", "\"window\": 0.5");
    Scenario::parse(&text).expect("scenario")
}

fn bench(cr: &mut Criterion) {
    let p = plant();
    let x = state();
    let w: [f64; INPUTS] = p.wrench(&c::TRIM_ROTOR);
    let r = [0.1; 4];
    cr.bench_function("plant step (RK4, 4 f evaluations)", |b| {
        b.iter(|| {
            let w = black_box(&w);
            rk4_step(
                &|_t, x: &[f64; STATES]| p.derivative(x, w),
                0.0,
                black_box(&x),
                H,
            )
        })
    });
    cr.bench_function("plant output h(x)", |b| b.iter(|| p.output(black_box(&x))));
    let mut ctl = hexa_nnppnp_distributed::Controller::new();
    cr.bench_function("controller step", |b| {
        b.iter(|| ctl.step(black_box(&x), black_box(&r)))
    });
    let mut ctl = hexa_nnppnp_distributed::Controller::new();
    cr.bench_function("plant step + controller step", |b| {
        b.iter(|| {
            let u = ctl.step(black_box(&x), black_box(&r));
            let v: [f64; 6] = std::array::from_fn(|j| c::TRIM_ROTOR[j] + u[j]);
            let w = p.wrench(&v);
            rk4_step(
                &|_t, x: &[f64; STATES]| p.derivative(x, &w),
                0.0,
                black_box(&x),
                H,
            )
        })
    });
    let s = one_second();
    let mut g = cr.benchmark_group("closed loop");
    g.sample_size(20);
    for (name, r) in [
        ("simulate 1 s, samples", Recording::Samples),
        ("simulate 1 s, metrics only", Recording::MetricsOnly),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                let mut ctl = Hexa(hexa_nnppnp_distributed::Controller::new());
                simulate_with(&p, &s, &mut ctl, &mut |_| {}, r).expect("run")
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

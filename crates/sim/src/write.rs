//! The scenario file of a [`Scenario`] (serde-derived, keys in the order of
//! the table in docs/simulation.md): what [`Scenario::to_json`] writes. Doubles are written in
//! their shortest round-trip form and scale factors exactly, so
//! `Scenario::parse` reads back an equal scenario (tested on every shipped one).

use crate::failure::FailureKind;
use crate::reference::Signal;
use crate::scenario::Scenario;
use serde::Serialize;

#[derive(Serialize)]
struct ScenarioFile<'a> {
    name: &'a str,
    note: &'a str,
    #[serde(skip_serializing_if = "Option::is_none")]
    model: Option<&'a str>,
    controller: &'a str,
    horizon: f64,
    plant_step: f64,
    record_every: f64,
    plant_overrides: Overrides,
    initial_state: [f64; 12],
    reference: Vec<Segment>,
    failures: Vec<Failure>,
    acceptance: Acceptance,
    #[serde(skip_serializing_if = "Option::is_none")]
    sensor_noise: Option<Noise>,
}

/// Scale factors as exact text ("5171/5000").
#[derive(Serialize)]
struct Overrides {
    mass_scale: String,
    inertia_scale: String,
    cm_scale: String,
}

#[derive(Serialize)]
struct Segment {
    from: f64,
    #[serde(rename = "z_E")]
    z_e: SignalFile,
    #[serde(rename = "y_E")]
    y_e: SignalFile,
    #[serde(rename = "x_E")]
    x_e: SignalFile,
    psi: SignalFile,
}

/// A number, `{"ramp": {...}}` or `{"sine": {...}}`.
#[derive(Serialize)]
#[serde(untagged)]
enum SignalFile {
    Const(f64),
    Ramp { ramp: Ramp },
    Sine { sine: SineSignal },
}

#[derive(Serialize)]
struct Ramp {
    value: f64,
    slope: f64,
}

#[derive(Serialize)]
struct SineSignal {
    offset: f64,
    amplitude: f64,
    omega: f64,
    phase: f64,
}

#[derive(Serialize)]
struct Failure {
    rotor: usize,
    time: f64,
    #[serde(rename = "type")]
    kind: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    k: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    value: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    u0: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    terms: Option<Vec<Term>>,
}

#[derive(Serialize)]
struct Term {
    amplitude: f64,
    omega: f64,
    phase: f64,
}

#[derive(Serialize)]
struct Acceptance {
    window: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    final_error: Option<[f64; 4]>,
    bound: f64,
}

#[derive(Serialize)]
struct Noise {
    noise_seed: u64,
    distribution: &'static str,
    position: f64,
    velocity: f64,
    attitude: f64,
    rate: f64,
}

fn signal(s: &Signal) -> SignalFile {
    match s {
        Signal::Const(c) => SignalFile::Const(*c),
        Signal::Ramp { value, slope } => SignalFile::Ramp {
            ramp: Ramp {
                value: *value,
                slope: *slope,
            },
        },
        Signal::Sine {
            offset,
            amplitude,
            omega,
            phase,
        } => SignalFile::Sine {
            sine: SineSignal {
                offset: *offset,
                amplitude: *amplitude,
                omega: *omega,
                phase: *phase,
            },
        },
    }
}

fn failure(f: &crate::failure::Failure) -> Failure {
    let mut out = Failure {
        rotor: f.rotor + 1,
        time: f.time,
        kind: "",
        k: None,
        value: None,
        u0: None,
        terms: None,
    };
    match &f.kind {
        FailureKind::LossOfEffectiveness { k } => {
            out.kind = "loss_of_effectiveness";
            out.k = Some(*k);
        }
        FailureKind::LockInPlace { value } => {
            out.kind = "lock_in_place";
            out.value = *value;
        }
        FailureKind::LossOfControl { u0, terms } => {
            out.kind = "loss_of_control";
            out.u0 = Some(*u0);
            out.terms = Some(
                terms
                    .iter()
                    .map(|t| Term {
                        amplitude: t.amplitude,
                        omega: t.omega,
                        phase: t.phase,
                    })
                    .collect(),
            );
        }
    }
    out
}

impl Scenario {
    /// The scenario as a scenario file's text (pretty JSON, keys in the order of
    /// docs/simulation.md, a final newline): `Scenario::parse` of it gives back an equal scenario.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(&ScenarioFile::of(self)).expect("a scenario file serializes")
            + "\n"
    }
}

impl<'a> ScenarioFile<'a> {
    fn of(s: &'a Scenario) -> ScenarioFile<'a> {
        let o = &s.overrides;
        ScenarioFile {
            name: &s.name,
            note: &s.note,
            model: s.model.as_deref(),
            controller: &s.controller,
            horizon: s.horizon,
            plant_step: s.plant_step,
            record_every: s.record_every,
            plant_overrides: Overrides {
                mass_scale: o.mass_scale.to_string(),
                inertia_scale: o.inertia_scale.to_string(),
                cm_scale: o.cm_scale.to_string(),
            },
            initial_state: s.initial_state,
            reference: s
                .reference
                .segments
                .iter()
                .map(|g| {
                    let [z_e, y_e, x_e, psi] = g.outputs.each_ref().map(signal);
                    Segment {
                        from: g.from,
                        z_e,
                        y_e,
                        x_e,
                        psi,
                    }
                })
                .collect(),
            failures: s.failures.iter().map(failure).collect(),
            acceptance: Acceptance {
                window: s.acceptance.window,
                final_error: s.acceptance.final_error,
                bound: s.acceptance.bound,
            },
            sensor_noise: s.sensor_noise.as_ref().map(|n| Noise {
                noise_seed: n.seed,
                distribution: n.distribution.name(),
                position: n.position,
                velocity: n.velocity,
                attitude: n.attitude,
                rate: n.rate,
            }),
        }
    }
}

//! Scenario files (JSON) → a validated [`Scenario`]; every error is a
//! [`PathError`] naming its JSON path (`failures[1].k`) and the problem. Unknown
//! keys are errors, so a misspelt field is never silently ignored. The walking
//! ([`Node`], [`Obj`](rotorproof_json::Obj)) is rotorproof-json's, the same as
//! for model files; this module knows the scenario format. Checks that need the airframe (a rotor number
//! beyond the frame) are made by [`Scenario::check_against`].

use crate::failure::{Failure, FailureKind, Sine};
use crate::noise::{Distribution, SensorNoise};
use crate::plant::PlantOverrides;
use crate::reference::{Reference, Segment, Signal};
use rotorproof_field::{Q, quote};
use rotorproof_json::{Limits, Node, PathError};
use serde_json::Value;

/// The longest horizon a scenario (or `--horizon`) may ask for, seconds.
pub const MAX_HORIZON: f64 = 1000.0;
/// The plant step's range, seconds.
pub const PLANT_STEP_RANGE: (f64, f64) = (1e-6, 0.1);
/// At most this many plant steps per run (horizon / plant_step): bounds the time of a run.
pub const MAX_STEPS: f64 = 2_000_000.0;
/// At most this many recorded samples per run (horizon / record_every): bounds its memory.
pub const MAX_RECORDS: f64 = 100_000.0;

/// The largest standard deviation `sensor_noise` accepts per state group (m, m/s, rad, rad/s).
pub const MAX_NOISE_STD: f64 = 10.0;

/// Names of the reference outputs, in the order of y = (z_E, y_E, x_E, ψ).
pub const OUTPUT_NAMES: [&str; 4] = ["z_E", "y_E", "x_E", "psi"];

/// What "the scenario passed" means for the adaptive controller.
#[derive(Clone, Debug, PartialEq)]
pub struct Acceptance {
    /// The final window [horizon − window, horizon] in seconds.
    pub window: f64,
    /// max |e_i| over the final window must not exceed this, per output (e = y − y_m).
    pub final_error: Option<[f64; 4]>,
    /// Every state component must stay within ±bound (positions m, angles rad, rates).
    pub bound: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    pub name: String,
    pub note: String,
    /// The model file the scenario was written for (informational; the CLI checks it).
    pub model: Option<String>,
    /// The generated controller crate by package name.
    pub controller: String,
    pub horizon: f64,
    pub plant_step: f64,
    pub record_every: f64,
    pub overrides: PlantOverrides,
    pub initial_state: [f64; 12],
    pub reference: Reference,
    pub failures: Vec<Failure>,
    pub acceptance: Acceptance,
    /// Noise on the state the controller sees (`None`: it sees the true state).
    pub sensor_noise: Option<SensorNoise>,
}

type Res<T> = Result<T, PathError>;

fn positive(n: &Node, x: f64) -> Res<f64> {
    if x > 0.0 {
        Ok(x)
    } else {
        n.err(format!("must be positive (got {x})"))
    }
}

/// A scale factor read exactly (its text), positive.
fn scale(n: Node) -> Res<Q> {
    n.positive()
}

fn parse_overrides(n: Node) -> Res<PlantOverrides> {
    let o = n.object()?;
    o.known(&["mass_scale", "inertia_scale", "cm_scale"])?;
    Ok(PlantOverrides {
        mass_scale: o.opt("mass_scale", scale)?.unwrap_or_else(|| Q::from(1)),
        inertia_scale: o.opt("inertia_scale", scale)?.unwrap_or_else(|| Q::from(1)),
        cm_scale: o.opt("cm_scale", scale)?.unwrap_or_else(|| Q::from(1)),
    })
}

/// A whole number in [0, 2^64).
fn seed(n: Node) -> Res<u64> {
    let q = n.number()?;
    match q.is_integer().then(|| q.to_string().parse::<u64>()) {
        Some(Ok(s)) => Ok(s),
        _ => n.err(format!("expected a whole number in [0, 2^64), got {q}")),
    }
}

/// A standard deviation in [0, `MAX_NOISE_STD`].
fn noise_std(n: Node) -> Res<f64> {
    match n.float()? {
        x if (0.0..=MAX_NOISE_STD).contains(&x) => Ok(x),
        x => n.err(format!(
            "a standard deviation must lie in [0, {MAX_NOISE_STD}] (got {x})"
        )),
    }
}

const NOISE_GROUPS: [&str; 4] = ["position", "velocity", "attitude", "rate"];

fn parse_noise(n: Node) -> Res<SensorNoise> {
    let o = n.object()?;
    o.known(&[&["noise_seed", "distribution"], &NOISE_GROUPS[..]].concat())?;
    let distribution = o
        .opt("distribution", |n| {
            n.one_of(
                &[
                    ("gaussian", Distribution::Gaussian),
                    ("uniform", Distribution::Uniform),
                ],
                "'gaussian' or 'uniform'",
            )
        })?
        .unwrap_or(Distribution::Gaussian);
    let std = |k: &'static str| Ok(o.opt(k, noise_std)?.unwrap_or(0.0));
    Ok(SensorNoise {
        seed: o.req("noise_seed", seed)?,
        distribution,
        position: std("position")?,
        velocity: std("velocity")?,
        attitude: std("attitude")?,
        rate: std("rate")?,
    })
}

fn parse_signal(n: Node) -> Res<Signal> {
    if let Value::Number(_) | Value::String(_) = n.value() {
        return Ok(Signal::Const(n.float()?));
    }
    let o = n.object()?;
    let ramp = o.opt("ramp", |n| {
        let r = n.object()?;
        r.known(&["value", "slope"])?;
        Ok(Signal::Ramp {
            value: r.opt("value", |n| n.float())?.unwrap_or(0.0),
            slope: r.req("slope", |n| n.float())?,
        })
    })?;
    let sine = o.opt("sine", |n| {
        let s = n.object()?;
        s.known(&["offset", "amplitude", "omega", "phase"])?;
        Ok(Signal::Sine {
            offset: s.opt("offset", |n| n.float())?.unwrap_or(0.0),
            amplitude: s.req("amplitude", |n| n.float())?,
            omega: s.req("omega", |n| n.float())?,
            phase: s.opt("phase", |n| n.float())?.unwrap_or(0.0),
        })
    })?;
    let signal = match (ramp, sine) {
        (Some(signal), None) | (None, Some(signal)) => signal,
        _ => return n.err("expected a number, {\"ramp\": {...}} or {\"sine\": {...}}"),
    };
    o.finish()?;
    Ok(signal)
}

fn parse_reference(n: Node, horizon: f64) -> Res<Reference> {
    let items = n.items()?;
    if items.is_empty() {
        return n.err("needs at least one segment");
    }
    let mut segments: Vec<Segment> = Vec::new();
    for (i, item) in items.into_iter().enumerate() {
        let o = item.object()?;
        o.known(&["from", "z_E", "y_E", "x_E", "psi"])?;
        let from = o.req("from", |n| {
            let from = n.float()?;
            if i == 0 && from != 0.0 {
                return n.err(format!("the first segment must start at 0 (got {from})"));
            }
            if let Some(prev) = segments.last().filter(|s| from <= s.from) {
                return n.err(format!(
                    "segments must start in increasing order ({from} after {})",
                    prev.from
                ));
            }
            if from >= horizon {
                return n.err(format!("starts at or after the horizon {horizon}"));
            }
            Ok(from)
        })?;
        let signal = |k: &'static str| -> Res<Signal> {
            Ok(o.opt(k, parse_signal)?.unwrap_or(Signal::Const(0.0)))
        };
        let outputs = [
            signal("z_E")?,
            signal("y_E")?,
            signal("x_E")?,
            signal("psi")?,
        ];
        segments.push(Segment { from, outputs });
    }
    Ok(Reference { segments })
}

fn parse_sines(n: Node) -> Res<Vec<Sine>> {
    n.items()?
        .into_iter()
        .map(|t| {
            let o = t.object()?;
            o.known(&["amplitude", "omega", "phase"])?;
            Ok(Sine {
                amplitude: o.req("amplitude", |n| n.float())?,
                omega: o.opt("omega", |n| n.float())?.unwrap_or(0.0),
                phase: o.opt("phase", |n| n.float())?.unwrap_or(0.0),
            })
        })
        .collect()
}

fn parse_failure(n: Node, horizon: f64) -> Res<Failure> {
    let o = n.object()?;
    let kind_name = o.req("type", |n| n.string())?;
    let extra: &[&str] = match kind_name {
        "loss_of_effectiveness" => &["k"],
        "lock_in_place" => &["value"],
        "loss_of_control" => &["u0", "terms"],
        other => {
            return Err(o.error_at(
                "type",
                format!(
                    "unknown failure type {} (loss_of_effectiveness, lock_in_place, loss_of_control)",
                    quote(other)
                ),
            ));
        }
    };
    o.known(&[&["rotor", "time", "type"], extra].concat())?;
    let rotor = o.req("rotor", |n| match n.count()? {
        0 => n.err("expected a rotor number from 1"),
        r => Ok(r),
    })?;
    let time = o.req("time", |n| {
        let time = n.float()?;
        if (0.0..=horizon).contains(&time) {
            Ok(time)
        } else {
            n.err(format!("must lie in [0, horizon = {horizon}] (got {time})"))
        }
    })?;
    let kind = match kind_name {
        "loss_of_effectiveness" => FailureKind::LossOfEffectiveness {
            k: o.req("k", |n| match n.float()? {
                k if k > 0.0 && k < 1.0 => Ok(k),
                k => n.err(format!(
                    "the delivered fraction k must lie in (0, 1) (got {k})"
                )),
            })?,
        },
        "lock_in_place" => FailureKind::LockInPlace {
            value: o.opt("value", |n| match n.float()? {
                x if x < 0.0 => n.err(format!("a thrust cannot be negative (got {x})")),
                x => Ok(x),
            })?,
        },
        _ => FailureKind::LossOfControl {
            u0: o.opt("u0", |n| n.float())?.unwrap_or(0.0),
            terms: o.opt("terms", parse_sines)?.unwrap_or_default(),
        },
    };
    Ok(Failure {
        rotor: rotor - 1,
        time,
        kind,
    })
}

/// The acceptance when the scenario gives none (or leaves a key out).
fn default_acceptance(horizon: f64) -> Acceptance {
    Acceptance {
        window: horizon.min(5.0),
        final_error: None,
        bound: 1000.0,
    }
}

fn parse_acceptance(n: Node, horizon: f64) -> Res<Acceptance> {
    let default = default_acceptance(horizon);
    let o = n.object()?;
    o.known(&["window", "final_error", "bound"])?;
    let window = o
        .opt("window", |n| {
            let w = positive(&n, n.float()?)?;
            if w > horizon {
                return n.err(format!("exceeds the horizon {horizon}"));
            }
            Ok(w)
        })?
        .unwrap_or(default.window);
    let bound = o
        .opt("bound", |n| positive(&n, n.float()?))?
        .unwrap_or(default.bound);
    let final_error = o.opt("final_error", |n| {
        floats(&n, "4 bounds (z_E, y_E, x_E, psi)", |x| {
            positive(x, x.float()?)
        })
    })?;
    Ok(Acceptance {
        window,
        final_error,
        bound,
    })
}

/// Exactly `N` numbers, each read by `each`.
fn floats<'a, const N: usize>(
    n: &Node<'a>,
    what: &str,
    each: impl Fn(&Node<'a>) -> Res<f64>,
) -> Res<[f64; N]> {
    let items = n.items_exactly(N, |len| format!("expected {what}, got {len}"))?;
    let mut out = [0.0; N];
    for (o, x) in out.iter_mut().zip(&items) {
        *o = each(x)?;
    }
    Ok(out)
}

fn check_horizon(h: f64, path: &str) -> Res<f64> {
    if h > 0.0 && h <= MAX_HORIZON {
        return Ok(h);
    }
    Err(PathError::new(
        path,
        format!("must lie in (0, {MAX_HORIZON}] seconds (got {h})"),
    ))
}

fn check_plant_step(n: Node) -> Res<f64> {
    let h = n.float()?;
    let (lo, hi) = PLANT_STEP_RANGE;
    if (lo..=hi).contains(&h) {
        return Ok(h);
    }
    n.err(format!("must lie in [{lo}, {hi}] seconds (got {h})"))
}

/// The run covers at least one plant step and stays within the step and record budgets.
fn check_run_length(horizon: f64, plant_step: f64, record_every: f64, path: &str) -> Res<()> {
    let problem = if horizon < plant_step {
        format!("{horizon} s is shorter than one plant step ({plant_step} s)")
    } else if horizon / plant_step > MAX_STEPS {
        format!("{horizon} s at plant_step {plant_step} s is more than {MAX_STEPS} steps")
    } else if horizon / record_every > MAX_RECORDS {
        format!("{horizon} s at record_every {record_every} s is more than {MAX_RECORDS} samples")
    } else {
        return Ok(());
    };
    Err(PathError::new(path, problem))
}

/// The keys of a scenario file (`$schema` is informational).
const KEYS: [&str; 14] = [
    "name",
    "note",
    "model",
    "controller",
    "horizon",
    "plant_step",
    "record_every",
    "plant_overrides",
    "initial_state",
    "reference",
    "failures",
    "acceptance",
    "sensor_noise",
    "$schema",
];

impl Scenario {
    pub fn parse(text: &str) -> Res<Scenario> {
        let v = rotorproof_json::parse(text, &Limits::INPUT)?;
        let o = Node::root(&v).object()?;
        o.known(&KEYS)?;
        let string = |n: Node| n.string().map(str::to_string);
        let name = o.req("name", string)?;
        let note = o.opt("note", string)?.unwrap_or_default();
        let model = o.opt("model", string)?;
        let controller = o.req("controller", string)?;
        let horizon = o.req("horizon", |n| check_horizon(n.float()?, n.path()))?;
        let plant_step = o.opt("plant_step", check_plant_step)?.unwrap_or(0.0005);
        let record_every = o
            .opt("record_every", |n| positive(&n, n.float()?))?
            .unwrap_or(0.01);
        if record_every < plant_step {
            return Err(o.error_at(
                "record_every",
                format!("must be at least plant_step = {plant_step}"),
            ));
        }
        check_run_length(horizon, plant_step, record_every, "horizon")?;
        let failures = o
            .opt("failures", |n| {
                n.items()?
                    .into_iter()
                    .map(|f| parse_failure(f, horizon))
                    .collect::<Res<Vec<_>>>()
            })?
            .unwrap_or_default();
        Ok(Scenario {
            name,
            note,
            model,
            controller,
            horizon,
            plant_step,
            record_every,
            overrides: o
                .opt("plant_overrides", parse_overrides)?
                .unwrap_or_default(),
            initial_state: o
                .opt("initial_state", |n| {
                    floats(&n, "the 12 states of x_p", Node::float)
                })?
                .unwrap_or([0.0; 12]),
            reference: o.req("reference", |n| parse_reference(n, horizon))?,
            failures,
            acceptance: o
                .opt("acceptance", |n| parse_acceptance(n, horizon))?
                .unwrap_or_else(|| default_acceptance(horizon)),
            sensor_noise: o.opt("sensor_noise", parse_noise)?,
        })
    }

    /// Replaces the horizon (`--horizon`), validated like the file's: in
    /// (0, `MAX_HORIZON`], at least one plant step, within the step and
    /// record budgets. The acceptance window shrinks to fit a shorter horizon.
    pub fn set_horizon(&mut self, horizon: f64, path: &str) -> Res<()> {
        let horizon = check_horizon(horizon, path)?;
        check_run_length(horizon, self.plant_step, self.record_every, path)?;
        self.horizon = horizon;
        self.acceptance.window = self.acceptance.window.min(horizon);
        Ok(())
    }

    /// Checks that need the airframe: every failed rotor exists.
    pub fn check_against(&self, rotors: usize) -> Res<()> {
        match self.failures.iter().position(|f| f.rotor >= rotors) {
            Some(i) => Err(PathError::new(
                format!("failures[{i}].rotor"),
                format!(
                    "rotor {} does not exist (the airframe has {rotors})",
                    self.failures[i].rotor + 1
                ),
            )),
            None => Ok(()),
        }
    }
}

//! Scenario files (JSON) → a validated [`Scenario`]; every error names its JSON
//! path (`failures[1].k`) and the problem. Unknown keys are errors, so a misspelt
//! field is never silently ignored. Checks that need the airframe (a rotor number
//! beyond the frame) are made by [`Scenario::check_against`].

use crate::SimError;
use crate::failure::{Failure, FailureKind, Sine};
use crate::plant::PlantOverrides;
use crate::reference::{Reference, Segment, Signal};
use rotorproof_field::{NumberLimits, OrderedField, Q, quote, shorten_key};
use rotorproof_json::Limits;
use serde_json::{Map, Value};

/// The longest horizon a scenario (or `--horizon`) may ask for, seconds.
pub const MAX_HORIZON: f64 = 1000.0;
/// The plant step's range, seconds.
pub const PLANT_STEP_RANGE: (f64, f64) = (1e-6, 0.1);
/// At most this many plant steps per run (horizon / plant_step): bounds the time of a run.
pub const MAX_STEPS: f64 = 2_000_000.0;
/// At most this many recorded samples per run (horizon / record_every): bounds its memory.
pub const MAX_RECORDS: f64 = 100_000.0;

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
}

type Res<T> = Result<T, SimError>;

fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

fn object<'a>(v: &'a Value, path: &str) -> Res<&'a Map<String, Value>> {
    v.as_object()
        .ok_or_else(|| SimError::new(path, "expected an object"))
}

/// Rejects keys outside `allowed`.
fn known_keys(m: &Map<String, Value>, path: &str, allowed: &[&str]) -> Res<()> {
    match m.keys().find(|k| !allowed.contains(&k.as_str())) {
        Some(k) => Err(SimError::new(
            join(path, &shorten_key(k)),
            format!("unknown field (known: {})", allowed.join(", ")),
        )),
        None => Ok(()),
    }
}

/// A value as an error shows it: scalars quoted (shortened), containers by kind.
fn shown(v: &Value) -> String {
    match v {
        Value::String(s) => quote(s),
        Value::Array(_) => "an array".into(),
        Value::Object(_) => "an object".into(),
        other => quote(&other.to_string()),
    }
}

/// The exact value of a number or numeric string, its text within [`NumberLimits::INPUT`].
fn exact(v: &Value, path: &str) -> Res<Q> {
    let text = match v {
        Value::Number(n) => n.to_string(),
        Value::String(s) => s.clone(),
        _ => {
            return Err(SimError::new(
                path,
                format!("expected a number, got {}", shown(v)),
            ));
        }
    };
    Q::parse_within(&text, &NumberLimits::INPUT).map_err(|e| SimError::new(path, e.to_string()))
}

fn number(v: &Value, path: &str) -> Res<f64> {
    let x = exact(v, path)?.to_f64();
    if x.is_finite() {
        Ok(x)
    } else {
        Err(SimError::new(
            path,
            format!("{} is out of the floating-point range", shown(v)),
        ))
    }
}

fn opt_number(m: &Map<String, Value>, path: &str, key: &str) -> Res<Option<f64>> {
    m.get(key).map(|v| number(v, &join(path, key))).transpose()
}

fn req<'a>(m: &'a Map<String, Value>, path: &str, key: &str) -> Res<&'a Value> {
    m.get(key)
        .ok_or_else(|| SimError::new(join(path, key), "missing"))
}

fn positive(x: f64, path: &str) -> Res<f64> {
    if x > 0.0 {
        Ok(x)
    } else {
        Err(SimError::new(path, format!("must be positive (got {x})")))
    }
}

fn string(v: &Value, path: &str) -> Res<String> {
    v.as_str()
        .map(str::to_string)
        .ok_or_else(|| SimError::new(path, format!("expected a string, got {}", shown(v))))
}

fn array<'a>(v: &'a Value, path: &str) -> Res<&'a Vec<Value>> {
    v.as_array()
        .ok_or_else(|| SimError::new(path, "expected an array"))
}

/// A scale factor read exactly (its text), positive.
fn scale(m: &Map<String, Value>, path: &str, key: &str) -> Res<Q> {
    let p = join(path, key);
    let Some(v) = m.get(key) else {
        return Ok(Q::from(1));
    };
    let q = exact(v, &p)?;
    if q.is_positive() {
        Ok(q)
    } else {
        Err(SimError::new(
            p,
            format!("must be positive (got {})", shown(v)),
        ))
    }
}

fn parse_overrides(v: Option<&Value>, path: &str) -> Res<PlantOverrides> {
    let Some(v) = v else {
        return Ok(PlantOverrides::default());
    };
    let m = object(v, path)?;
    known_keys(m, path, &["mass_scale", "inertia_scale"])?;
    Ok(PlantOverrides {
        mass_scale: scale(m, path, "mass_scale")?,
        inertia_scale: scale(m, path, "inertia_scale")?,
    })
}

fn parse_signal(v: &Value, path: &str) -> Res<Signal> {
    if let Value::Number(_) | Value::String(_) = v {
        return Ok(Signal::Const(number(v, path)?));
    }
    let m = object(v, path)?;
    match (m.get("ramp"), m.get("sine"), m.len()) {
        (Some(r), None, 1) => {
            let p = join(path, "ramp");
            let rm = object(r, &p)?;
            known_keys(rm, &p, &["value", "slope"])?;
            Ok(Signal::Ramp {
                value: opt_number(rm, &p, "value")?.unwrap_or(0.0),
                slope: number(req(rm, &p, "slope")?, &join(&p, "slope"))?,
            })
        }
        (None, Some(s), 1) => {
            let p = join(path, "sine");
            let sm = object(s, &p)?;
            known_keys(sm, &p, &["offset", "amplitude", "omega", "phase"])?;
            Ok(Signal::Sine {
                offset: opt_number(sm, &p, "offset")?.unwrap_or(0.0),
                amplitude: number(req(sm, &p, "amplitude")?, &join(&p, "amplitude"))?,
                omega: number(req(sm, &p, "omega")?, &join(&p, "omega"))?,
                phase: opt_number(sm, &p, "phase")?.unwrap_or(0.0),
            })
        }
        _ => Err(SimError::new(
            path,
            "expected a number, {\"ramp\": {...}} or {\"sine\": {...}}",
        )),
    }
}

fn parse_reference(v: &Value, path: &str, horizon: f64) -> Res<Reference> {
    let items = array(v, path)?;
    if items.is_empty() {
        return Err(SimError::new(path, "needs at least one segment"));
    }
    let mut segments: Vec<Segment> = Vec::new();
    for (i, item) in items.iter().enumerate() {
        let p = format!("{path}[{i}]");
        let m = object(item, &p)?;
        let mut allowed = vec!["from"];
        allowed.extend(OUTPUT_NAMES);
        known_keys(m, &p, &allowed)?;
        let from = number(req(m, &p, "from")?, &join(&p, "from"))?;
        let expected_first = i == 0 && from != 0.0;
        if expected_first {
            return Err(SimError::new(
                join(&p, "from"),
                format!("the first segment must start at 0 (got {from})"),
            ));
        }
        if let Some(prev) = segments.last().filter(|s| from <= s.from) {
            return Err(SimError::new(
                join(&p, "from"),
                format!(
                    "segments must start in increasing order ({from} after {})",
                    prev.from
                ),
            ));
        }
        if from >= horizon {
            return Err(SimError::new(
                join(&p, "from"),
                format!("starts at or after the horizon {horizon}"),
            ));
        }
        let signal = |k: &str| {
            m.get(k)
                .map_or(Ok(Signal::Const(0.0)), |s| parse_signal(s, &join(&p, k)))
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

fn parse_sines(v: Option<&Value>, path: &str) -> Res<Vec<Sine>> {
    let Some(v) = v else { return Ok(Vec::new()) };
    array(v, path)?
        .iter()
        .enumerate()
        .map(|(i, t)| {
            let p = format!("{path}[{i}]");
            let m = object(t, &p)?;
            known_keys(m, &p, &["amplitude", "omega", "phase"])?;
            Ok(Sine {
                amplitude: number(req(m, &p, "amplitude")?, &join(&p, "amplitude"))?,
                omega: opt_number(m, &p, "omega")?.unwrap_or(0.0),
                phase: opt_number(m, &p, "phase")?.unwrap_or(0.0),
            })
        })
        .collect()
}

fn parse_failure(v: &Value, path: &str, horizon: f64) -> Res<Failure> {
    let m = object(v, path)?;
    let kind_name = string(req(m, path, "type")?, &join(path, "type"))?;
    let extra: &[&str] = match kind_name.as_str() {
        "loss_of_effectiveness" => &["k"],
        "lock_in_place" => &["value"],
        "loss_of_control" => &["u0", "terms"],
        other => {
            return Err(SimError::new(
                join(path, "type"),
                format!(
                    "unknown failure type {} (loss_of_effectiveness, lock_in_place, loss_of_control)",
                    quote(other)
                ),
            ));
        }
    };
    let mut allowed = vec!["rotor", "time", "type"];
    allowed.extend(extra);
    known_keys(m, path, &allowed)?;
    let rp = join(path, "rotor");
    let rotor = req(m, path, "rotor")?
        .as_u64()
        .filter(|r| *r >= 1)
        .ok_or_else(|| SimError::new(&rp, "expected a rotor number from 1"))?;
    let tp = join(path, "time");
    let time = number(req(m, path, "time")?, &tp)?;
    if !(0.0..=horizon).contains(&time) {
        return Err(SimError::new(
            tp,
            format!("must lie in [0, horizon = {horizon}] (got {time})"),
        ));
    }
    let kind = match kind_name.as_str() {
        "loss_of_effectiveness" => {
            let kp = join(path, "k");
            let k = number(req(m, path, "k")?, &kp)?;
            if !(k > 0.0 && k < 1.0) {
                return Err(SimError::new(
                    kp,
                    format!("the delivered fraction k must lie in (0, 1) (got {k})"),
                ));
            }
            FailureKind::LossOfEffectiveness { k }
        }
        "lock_in_place" => {
            let value = opt_number(m, path, "value")?;
            if let Some(x) = value.filter(|x| *x < 0.0) {
                return Err(SimError::new(
                    join(path, "value"),
                    format!("a thrust cannot be negative (got {x})"),
                ));
            }
            FailureKind::LockInPlace { value }
        }
        _ => FailureKind::LossOfControl {
            u0: opt_number(m, path, "u0")?.unwrap_or(0.0),
            terms: parse_sines(m.get("terms"), &join(path, "terms"))?,
        },
    };
    Ok(Failure {
        rotor: rotor as usize - 1,
        time,
        kind,
    })
}

fn parse_acceptance(v: Option<&Value>, path: &str, horizon: f64) -> Res<Acceptance> {
    let default = Acceptance {
        window: horizon.min(5.0),
        final_error: None,
        bound: 1000.0,
    };
    let Some(v) = v else { return Ok(default) };
    let m = object(v, path)?;
    known_keys(m, path, &["window", "final_error", "bound"])?;
    let wp = join(path, "window");
    let window = opt_number(m, path, "window")?.map_or(Ok(default.window), |w| positive(w, &wp))?;
    if window > horizon {
        return Err(SimError::new(wp, format!("exceeds the horizon {horizon}")));
    }
    let bound = opt_number(m, path, "bound")?
        .map_or(Ok(default.bound), |b| positive(b, &join(path, "bound")))?;
    let final_error = match m.get("final_error") {
        None => None,
        Some(v) => {
            let p = join(path, "final_error");
            let a = array(v, &p)?;
            if a.len() != 4 {
                return Err(SimError::new(
                    p,
                    format!("expected 4 bounds (z_E, y_E, x_E, psi), got {}", a.len()),
                ));
            }
            let mut out = [0.0; 4];
            for (i, (o, x)) in out.iter_mut().zip(a).enumerate() {
                *o = positive(number(x, &format!("{p}[{i}]"))?, &format!("{p}[{i}]"))?;
            }
            Some(out)
        }
    };
    Ok(Acceptance {
        window,
        final_error,
        bound,
    })
}

fn parse_initial(v: Option<&Value>, path: &str) -> Res<[f64; 12]> {
    let Some(v) = v else { return Ok([0.0; 12]) };
    let a = array(v, path)?;
    if a.len() != 12 {
        return Err(SimError::new(
            path,
            format!("expected the 12 states of x_p, got {}", a.len()),
        ));
    }
    let mut x = [0.0; 12];
    for (i, (xi, e)) in x.iter_mut().zip(a).enumerate() {
        *xi = number(e, &format!("{path}[{i}]"))?;
    }
    Ok(x)
}

fn check_horizon(h: f64, path: &str) -> Res<f64> {
    if h > 0.0 && h <= MAX_HORIZON {
        return Ok(h);
    }
    Err(SimError::new(
        path,
        format!("must lie in (0, {MAX_HORIZON}] seconds (got {h})"),
    ))
}

fn check_plant_step(h: f64) -> Res<f64> {
    let (lo, hi) = PLANT_STEP_RANGE;
    if (lo..=hi).contains(&h) {
        return Ok(h);
    }
    Err(SimError::new(
        "plant_step",
        format!("must lie in [{lo}, {hi}] seconds (got {h})"),
    ))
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
    Err(SimError::new(path, problem))
}

const KEYS: [&str; 13] = [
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
    "$schema",
];

impl Scenario {
    pub fn parse(text: &str) -> Res<Scenario> {
        let v = rotorproof_json::parse(text, &Limits::INPUT)
            .map_err(|e| SimError::new(e.path, e.problem))?;
        let m = object(&v, "")?;
        known_keys(m, "", &KEYS)?;
        let name = string(req(m, "", "name")?, "name")?;
        let note = m
            .get("note")
            .map_or(Ok(String::new()), |n| string(n, "note"))?;
        let model = m.get("model").map(|s| string(s, "model")).transpose()?;
        let controller = string(req(m, "", "controller")?, "controller")?;
        let horizon = check_horizon(number(req(m, "", "horizon")?, "horizon")?, "horizon")?;
        let plant_step = opt_number(m, "", "plant_step")?.map_or(Ok(0.0005), check_plant_step)?;
        let record_every =
            opt_number(m, "", "record_every")?.map_or(Ok(0.01), |r| positive(r, "record_every"))?;
        if record_every < plant_step {
            return Err(SimError::new(
                "record_every",
                format!("must be at least plant_step = {plant_step}"),
            ));
        }
        check_run_length(horizon, plant_step, record_every, "horizon")?;
        let failures = match m.get("failures") {
            None => Vec::new(),
            Some(v) => array(v, "failures")?
                .iter()
                .enumerate()
                .map(|(i, f)| parse_failure(f, &format!("failures[{i}]"), horizon))
                .collect::<Res<Vec<_>>>()?,
        };
        Ok(Scenario {
            name,
            note,
            model,
            controller,
            horizon,
            plant_step,
            record_every,
            overrides: parse_overrides(m.get("plant_overrides"), "plant_overrides")?,
            initial_state: parse_initial(m.get("initial_state"), "initial_state")?,
            reference: parse_reference(req(m, "", "reference")?, "reference", horizon)?,
            failures,
            acceptance: parse_acceptance(m.get("acceptance"), "acceptance", horizon)?,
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
            Some(i) => Err(SimError::new(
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

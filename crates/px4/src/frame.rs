//! Parameters → exact rotors in rotorproof's body frame (FLU).

use crate::lines::{Format, Lines, split};
use crate::number::{decimal, within_precision};
use crate::{DEFAULT_KM, MAX_ROTORS, MIN_ROTORS, PX4_ROTORS_MAX, Px4Error};
use rotorproof_field::{Field, OrderedField, Q, Q23, quote, shorten};
use std::collections::BTreeSet;

/// Which way a rotor turns, seen from above.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rotation {
    /// Counter-clockwise: PX4's KM > 0, rotorproof's P.
    CounterClockwise,
    /// Clockwise: PX4's KM < 0, rotorproof's N.
    Clockwise,
}

/// One rotor in rotorproof's body frame (x forward, y left, z up), exactly.
#[derive(Clone, Debug, PartialEq)]
pub struct Px4Rotor {
    pub x: Q23,
    pub y: Q23,
    pub z: Q23,
    pub rotation: Rotation,
    /// |KM|, the drag-to-thrust ratio (> 0).
    pub c_m: Q,
    /// `CA_ROTORi_CT` (> 0) when the file sets it: the thrust at full command (N), since PX4
    /// models thrust = CT·u² with u ≤ 1. `None`: absent (PX4's default is 6.5).
    pub ct: Option<Q>,
}

/// What a PX4 file says about a multirotor.
#[derive(Clone, Debug, PartialEq)]
pub struct Px4Frame {
    pub format: Format,
    /// The `# @name` metadata, when present.
    pub name: Option<String>,
    /// PX4's rotor i (from 0) is `rotors[i]`.
    pub rotors: Vec<Px4Rotor>,
    /// What the reader assumed or wants the user to know (defaults used, PX4's limits).
    pub notes: Vec<String>,
    /// Lines that set nothing this reader uses (other parameters, shell commands).
    pub ignored: usize,
}

/// The suffixes of `CA_ROTORi_…` this reader interprets.
const READ: [&str; 8] = ["PX", "PY", "PZ", "AX", "AY", "AZ", "CT", "KM"];

/// `CA_ROTOR<i>_<suffix>` → (i, suffix), for a canonical decimal index.
fn rotor_param(name: &str) -> Option<(usize, &str)> {
    let rest = name.strip_prefix("CA_ROTOR")?;
    let (index, suffix) = rest.split_once('_')?;
    if index.is_empty()
        || !index.bytes().all(|b| b.is_ascii_digit())
        || (index.len() > 1 && index.starts_with('0'))
    {
        return None;
    }
    Some((index.parse().ok()?, suffix))
}

struct Reader<'a> {
    source: &'a str,
    lines: Lines,
    used: BTreeSet<String>,
    /// Parameters read whose text has more significant digits than a float32 holds.
    long: Vec<String>,
}

/// Significant digits of a decimal's mantissa.
fn significant_digits(text: &str) -> usize {
    let mantissa = text.split(['e', 'E']).next().unwrap_or("");
    let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
    digits.trim_start_matches('0').trim_end_matches('0').len()
}

impl Reader<'_> {
    fn err(&self, name: &str, problem: String) -> Px4Error {
        Px4Error {
            source: self.source.to_string(),
            line: self
                .lines
                .params
                .get(name)
                .map(|p| p.line)
                .or_else(|| self.lines.exact.get(name).map(|e| e.line)),
            param: Some(name.to_string()),
            problem,
        }
    }

    /// The exact value of a parameter: its decimal, or its `rotorproof-exact` annotation
    /// when the decimal lies within its printed precision of it.
    fn value(&mut self, name: &str) -> Result<Option<Q23>, Px4Error> {
        let Some(p) = self.lines.params.get(name) else {
            return Ok(None);
        };
        self.used.insert(name.to_string());
        let text = p.value.clone();
        let q = decimal(&text).map_err(|e| self.err(name, e))?;
        match self.lines.exact.get(name) {
            None => {
                if significant_digits(&text) > 9 {
                    self.long.push(name.to_string());
                }
                Ok(Some(Q23::from(q)))
            }
            Some(e) if within_precision(&e.value, &q, &text) => Ok(Some(e.value.clone())),
            Some(e) => Err(self.err(
                name,
                format!(
                    "{} is not within its printed precision of the rotorproof-exact value {} \
                     (line {}): the value was edited; fix or delete the annotation",
                    quote(&text),
                    shorten(&e.value.to_string()),
                    e.line
                ),
            )),
        }
    }

    fn rational(&mut self, name: &str) -> Result<Option<Q>, Px4Error> {
        match self.value(name)? {
            None => Ok(None),
            Some(v) => v.to_q().map(Some).ok_or_else(|| {
                self.err(name, format!("{} is not rational", shorten(&v.to_string())))
            }),
        }
    }

    fn integer(&mut self, name: &str) -> Result<Option<i64>, Px4Error> {
        match self.rational(name)? {
            None => Ok(None),
            Some(q) if !q.is_integer() => Err(self.err(
                name,
                format!("{} is not a whole number", shorten(&q.to_string())),
            )),
            Some(q) => i64::try_from(q.floor()).map(Some).map_err(|_| {
                self.err(name, format!("{} is out of range", shorten(&q.to_string())))
            }),
        }
    }
}

const AIRFRAMES: [&str; 10] = [
    "Multirotor",
    "Fixed-wing",
    "Standard VTOL",
    "Tiltrotor VTOL",
    "Tailsitter VTOL",
    "Rover (Ackermann)",
    "Rover (Differential)",
    "Motors (6DOF)",
    "Multirotor with Tilt",
    "Custom",
];

/// Reads a PX4 airframe script or QGroundControl `.params` file (detected from its lines);
/// `source` names it in errors (`octo.params:14: CA_ROTOR3_PX: …`).
pub fn read(bytes: &[u8], source: &str) -> Result<Px4Frame, Px4Error> {
    let lines = split(bytes, source)?;
    let mut r = Reader {
        source,
        lines,
        used: BTreeSet::new(),
        long: Vec::new(),
    };
    let mut notes = vec![format!("{} is {}", source, r.lines.format.describe())];

    if let Some(a) = r.integer("CA_AIRFRAME")?
        && a != 0
    {
        let what = usize::try_from(a)
            .ok()
            .and_then(|i| AIRFRAMES.get(i))
            .map_or_else(|| "unknown".to_string(), |s| s.to_string());
        return Err(r.err(
            "CA_AIRFRAME",
            format!("{a} ({what}) is not a multirotor: only CA_AIRFRAME 0 is imported"),
        ));
    }
    let Some(count) = r.integer("CA_ROTOR_COUNT")? else {
        return Err(Px4Error {
            source: source.to_string(),
            line: None,
            param: Some("CA_ROTOR_COUNT".into()),
            problem: "missing: the file does not say how many rotors the airframe has".into(),
        });
    };
    let n = usize::try_from(count)
        .ok()
        .filter(|n| (MIN_ROTORS..=MAX_ROTORS).contains(n))
        .ok_or_else(|| {
            r.err(
                "CA_ROTOR_COUNT",
                format!("{count} rotors: rotorproof handles {MIN_ROTORS} to {MAX_ROTORS}"),
            )
        })?;
    if n > PX4_ROTORS_MAX {
        notes.push(format!(
            "CA_ROTOR_COUNT {n}: PX4 itself allocates at most {PX4_ROTORS_MAX} rotors \
             (NUM_ROTORS_MAX; 8 in releases before v1.14)"
        ));
    }
    // Parameters of rotors beyond the count (PX4 ignores them; here they are a mismatch).
    let names: Vec<String> = r.lines.params.keys().cloned().collect();
    for name in &names {
        if let Some((i, suffix)) = rotor_param(name)
            && i >= n
            && READ.contains(&suffix)
        {
            return Err(r.err(
                name,
                format!(
                    "rotor {i} is beyond CA_ROTOR_COUNT {n} (rotors 0 to {}): count and \
                     rotors disagree",
                    n - 1
                ),
            ));
        }
    }
    for name in r.lines.exact.keys() {
        if !r.lines.params.contains_key(name) {
            return Err(r.err(
                name,
                "rotorproof-exact annotates a parameter the file does not set".into(),
            ));
        }
    }

    let mut rotors = Vec::with_capacity(n);
    let (mut default_km, mut no_ct) = (Vec::new(), Vec::new());
    for i in 0..n {
        let p = |s: &str| format!("CA_ROTOR{i}_{s}");
        let px = r.value(&p("PX"))?;
        let py = r.value(&p("PY"))?;
        if px.is_none() && py.is_none() {
            return Err(Px4Error {
                source: source.to_string(),
                line: None,
                param: Some(format!("CA_ROTOR{i}")),
                problem: format!(
                    "missing: neither {} nor {} is set (CA_ROTOR_COUNT is {n}, rotors 0 to {})",
                    p("PX"),
                    p("PY"),
                    n - 1
                ),
            });
        }
        let pz = r.value(&p("PZ"))?;
        for axis in ["AX", "AY"] {
            if let Some(a) = r.value(&p(axis))?
                && !a.is_zero()
            {
                return Err(r.err(&p(axis), "tilted thrust axes are not imported".into()));
            }
        }
        if let Some(az) = r.value(&p("AZ"))?
            && !az.is_negative()
        {
            return Err(r.err(
                &p("AZ"),
                format!(
                    "{}: the thrust axis must point up (AZ < 0 in PX4's FRD frame); tilted \
                     thrust axes are not imported",
                    shorten(&az.to_string())
                ),
            ));
        }
        let km = match r.rational(&p("KM"))? {
            Some(k) => k,
            None => {
                default_km.push(i);
                Q::parse(DEFAULT_KM).expect("a decimal")
            }
        };
        let rotation = if km.is_positive() {
            Rotation::CounterClockwise
        } else if km.is_negative() {
            Rotation::Clockwise
        } else {
            return Err(r.err(
                &p("KM"),
                "0 gives no spin direction (KM > 0: counter-clockwise, KM < 0: clockwise)".into(),
            ));
        };
        let ct = r.rational(&p("CT"))?;
        if let Some(c) = &ct
            && !c.is_positive()
        {
            return Err(r.err(
                &p("CT"),
                format!(
                    "{}: the thrust coefficient must be positive",
                    shorten(&c.to_string())
                ),
            ));
        }
        if ct.is_none() {
            no_ct.push(i);
        }
        let zero = || Q23::from(0);
        rotors.push(Px4Rotor {
            x: px.unwrap_or_else(zero),
            y: -py.unwrap_or_else(zero),
            z: -pz.unwrap_or_else(zero),
            rotation,
            c_m: km.abs(),
            ct,
        });
    }
    for name in ["CA_AIRFRAME", "CA_ROTOR_COUNT"] {
        r.used.insert(name.to_string());
    }
    let ignored = r.lines.other
        + r.lines
            .params
            .keys()
            .filter(|k| !r.used.contains(*k))
            .count();
    notes.push(
        "PX4's body frame is FRD: x = PX, y = -PY, z = -PZ; PX4 rotor i (from 0) is rotor i + 1 \
         here; KM > 0 is counter-clockwise (P), KM < 0 clockwise (N), c_m = |KM|"
            .to_string(),
    );
    if !default_km.is_empty() {
        notes.push(format!(
            "KM absent for PX4 rotor(s) {}: PX4's default {DEFAULT_KM} (counter-clockwise)",
            list(&default_km)
        ));
    }
    if !no_ct.is_empty() {
        notes.push(format!(
            "CT absent for PX4 rotor(s) {} (PX4's default is {})",
            list(&no_ct),
            crate::DEFAULT_CT
        ));
    }
    if let Some(first) = r.long.first() {
        notes.push(format!(
            "{} value(s) ({first}, …) have more significant digits than PX4's float32 holds \
             and are read exactly as written (QGroundControl writes 0.15 as \
             0.15000000596046448): round them in the file to analyse the intended decimals",
            r.long.len()
        ));
    }
    if ignored > 0 {
        notes.push(format!(
            "{ignored} line(s) ignored: other parameters and commands set nothing of the rotor \
             geometry"
        ));
    }
    Ok(Px4Frame {
        format: r.lines.format,
        name: r.lines.name.clone(),
        rotors,
        notes,
        ignored,
    })
}

fn list(v: &[usize]) -> String {
    v.iter()
        .map(usize::to_string)
        .collect::<Vec<_>>()
        .join(", ")
}

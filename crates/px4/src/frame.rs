//! Parameters → exact rotors in rotorproof's body frame (FLU).

use crate::lines::{Format, Lines, split};
use crate::number::{decimal, within_precision};
use crate::{DEFAULT_KM, DEFAULT_REV_THR_FRAC, MAX_ROTORS, MIN_ROTORS, PX4_ROTORS_MAX, Px4Error};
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
    /// Its bit is set in `CA_R_REV`: PX4's allocator gives it the command range [−1, 1], so
    /// it thrusts down as far as up (f_min = −f_max).
    pub reversible: bool,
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
    /// Float32 values printed with float64 digits, read as their shortest decimal
    /// (name, text, shortest).
    float32: Vec<(String, String, String)>,
}

/// Significant digits of a decimal's mantissa.
fn significant_digits(text: &str) -> usize {
    let mantissa = text.split(['e', 'E']).next().unwrap_or("");
    let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
    digits.trim_start_matches('0').trim_end_matches('0').len()
}

/// The shortest decimal that reads back as the same float32, when `text` is a float32 value
/// printed with a float64's digits (QGroundControl writes PX4's 0.05f as
/// 0.05000000074505806): the text's nearest double is exactly a float32. Parsing only
/// recognises the pattern; the value returned is read exactly like any other decimal.
fn float32_shortest(text: &str) -> Option<String> {
    let single: f32 = text.parse().ok()?;
    let double: f64 = text.parse().ok()?;
    if !single.is_finite() || f64::from(single) != double {
        return None;
    }
    let short = format!("{single}");
    (significant_digits(&short) < significant_digits(text)).then_some(short)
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
            None if significant_digits(&text) > 9 => match float32_shortest(&text) {
                Some(short) => {
                    let v = decimal(&short).map_err(|e| self.err(name, e))?;
                    self.float32.push((name.to_string(), text, short));
                    Ok(Some(Q23::from(v)))
                }
                None => {
                    self.long.push(name.to_string());
                    Ok(Some(Q23::from(q)))
                }
            },
            None => Ok(Some(Q23::from(q))),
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

/// `CA_AIRFRAME`'s values (src/modules/control_allocator/module.yaml, PX4 v1.15).
const AIRFRAMES: [&str; 13] = [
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
    "Helicopter (tail ESC)",
    "Helicopter (tail Servo)",
    "Helicopter (Coaxial)",
];

/// What the reader makes of a `CA_AIRFRAME`.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    /// Every rotor lifts: its axis must point up.
    Multirotor,
    /// A VTOL: the rotors whose axis points up are the hover (multicopter) set; the others
    /// (pushers, pullers) are left out.
    Vtol,
}

fn airframe_name(a: i64) -> String {
    usize::try_from(a)
        .ok()
        .and_then(|i| AIRFRAMES.get(i))
        .map_or_else(|| "not a value PX4 defines".to_string(), |s| s.to_string())
}

/// The airframe type, with the note that says how it is read.
fn airframe_kind(r: &mut Reader, notes: &mut Vec<String>) -> Result<Kind, Px4Error> {
    let a = r.integer("CA_AIRFRAME")?.unwrap_or(0);
    let what = airframe_name(a);
    match a {
        0 => Ok(Kind::Multirotor),
        8 => {
            notes.push(
                "CA_AIRFRAME 8 (Multirotor with Tilt): the rotors are analysed at their static \
                 axes (CA_ROTORi_AX/AY/AZ); the tilt servos (CA_ROTORi_TILT, CA_SV_TL*) that \
                 turn them in flight are not modelled"
                    .into(),
            );
            Ok(Kind::Multirotor)
        }
        2..=4 => {
            notes.push(format!(
                "CA_AIRFRAME {a} ({what}): the multicopter lift rotors (thrust axis up) are \
                 analysed, as in hover; rotors thrusting along another axis, control surfaces \
                 and tilt servos are left out"
            ));
            Ok(Kind::Vtol)
        }
        _ => Err(r.err(
            "CA_AIRFRAME",
            format!(
                "{a} ({what}) has no multicopter rotor set: rotorproof imports CA_AIRFRAME 0 \
                 (Multirotor), 2 to 4 (the lift rotors of a VTOL) and 8 (Multirotor with Tilt)"
            ),
        )),
    }
}

/// Whether a rotor's thrust axis points straight up; `Err` for a tilted axis, which the
/// reader cannot give exactly in rotorproof's model.
fn axis_up(r: &mut Reader, i: usize) -> Result<Result<(), String>, Px4Error> {
    let p = |s: &str| format!("CA_ROTOR{i}_{s}");
    let ax = r.value(&p("AX"))?.unwrap_or_else(|| Q23::from(0));
    let ay = r.value(&p("AY"))?.unwrap_or_else(|| Q23::from(0));
    let az = r.value(&p("AZ"))?.unwrap_or_else(|| Q23::from(-1));
    if ax.is_zero() && ay.is_zero() && az.is_negative() {
        return Ok(Ok(()));
    }
    let text = |v: &Q23| shorten(&v.to_string());
    Ok(Err(format!(
        "axis ({}, {}, {}) (FRD)",
        text(&ax),
        text(&ay),
        text(&az)
    )))
}

/// Reads a PX4 airframe script or QGroundControl `.params` file (detected from its lines);
/// `source` names it in errors (`octo.params:14: CA_ROTOR3_PX: …`).
pub fn read(bytes: &[u8], source: &str) -> Result<Px4Frame, Px4Error> {
    let lines = split(bytes, source)?;
    let mut r = Reader {
        source,
        lines,
        used: BTreeSet::new(),
        long: Vec::new(),
        float32: Vec::new(),
    };
    let mut notes = vec![format!("{} is {}", source, r.lines.format.describe())];
    let kind = airframe_kind(&mut r, &mut notes)?;
    let n = rotor_count(&mut r, kind, &mut notes)?;
    beyond_count(&mut r, n, &mut notes)?;
    let rev = checked_annotations(&mut r)?;
    let mut seen = Seen::default();
    let mut rotors = Vec::with_capacity(n);
    for i in 0..n {
        if let Some(rotor) = read_rotor(&mut r, i, n, kind, rev, &mut seen)? {
            seen.indices.push(i);
            rotors.push(rotor);
        }
    }
    if !(MIN_ROTORS..=MAX_ROTORS).contains(&rotors.len()) {
        let lift = if kind == Kind::Vtol { " lift" } else { "" };
        return Err(r.err(
            "CA_ROTOR_COUNT",
            format!(
                "{}{lift} rotors: rotorproof analyses {MIN_ROTORS} to {MAX_ROTORS}",
                rotors.len()
            ),
        ));
    }
    for name in ["CA_AIRFRAME", "CA_ROTOR_COUNT"] {
        r.used.insert(name.to_string());
    }
    duplicates(&r, &mut notes)?;
    notes.push(frame_note(&seen.indices));
    if !seen.left_out.is_empty() {
        notes.push(format!(
            "PX4 rotor(s) {} left out: not lift rotors (their thrust axis is not straight up)",
            seen.left_out.join(", ")
        ));
    }
    reversible_notes(&mut r, rev, &seen.indices, &mut notes)?;
    let ignored = r.lines.other
        + r.lines
            .params
            .keys()
            .filter(|k| !r.used.contains(*k))
            .count();
    defaults_and_digits(&r, &seen, ignored, &mut notes);
    Ok(Px4Frame {
        format: r.lines.format,
        name: r.lines.name.clone(),
        rotors,
        notes,
        ignored,
    })
}

/// `CA_ROTOR_COUNT`, within what rotorproof and PX4 handle.
fn rotor_count(r: &mut Reader, kind: Kind, notes: &mut Vec<String>) -> Result<usize, Px4Error> {
    let Some(count) = r.integer("CA_ROTOR_COUNT")? else {
        return Err(Px4Error {
            source: r.source.to_string(),
            line: None,
            param: Some("CA_ROTOR_COUNT".into()),
            problem: "missing: the file does not say how many rotors the airframe has (PX4's \
                      default is 0)"
                .into(),
        });
    };
    let n = usize::try_from(count)
        .ok()
        .filter(|&n| n <= MAX_ROTORS.max(PX4_ROTORS_MAX))
        .ok_or_else(|| {
            r.err(
                "CA_ROTOR_COUNT",
                format!(
                    "{count} rotors: rotorproof handles {MIN_ROTORS} to {MAX_ROTORS} (PX4 \
                     itself at most {PX4_ROTORS_MAX})"
                ),
            )
        })?;
    if kind == Kind::Multirotor && n < MIN_ROTORS {
        return Err(r.err(
            "CA_ROTOR_COUNT",
            format!("{n} rotors: rotorproof analyses {MIN_ROTORS} to {MAX_ROTORS}"),
        ));
    }
    if n > PX4_ROTORS_MAX {
        notes.push(format!(
            "CA_ROTOR_COUNT {n}: PX4 itself allocates at most {PX4_ROTORS_MAX} rotors \
             (NUM_ROTORS_MAX; 8 in releases before v1.14)"
        ));
    }
    Ok(n)
}

/// Every `rotorproof-exact` annotation names a parameter the file sets; `CA_R_REV` (0 when
/// absent) is a bitmask.
fn checked_annotations(r: &mut Reader) -> Result<i64, Px4Error> {
    for name in r.lines.exact.keys() {
        if !r.lines.params.contains_key(name) {
            return Err(r.err(
                name,
                "rotorproof-exact annotates a parameter the file does not set".into(),
            ));
        }
    }
    let rev = r.integer("CA_R_REV")?.unwrap_or(0);
    if rev < 0 {
        return Err(r.err(
            "CA_R_REV",
            format!("{rev}: a bitmask of rotors is not negative"),
        ));
    }
    Ok(rev)
}

/// What the rotors lacked or left out, for the notes.
#[derive(Default)]
struct Seen {
    /// Rotors without KM (PX4's default used).
    default_km: Vec<usize>,
    /// Rotors without CT.
    no_ct: Vec<usize>,
    /// VTOL rotors that do not lift, with their axis.
    left_out: Vec<String>,
    /// PX4's index of each rotor read, in order.
    indices: Vec<usize>,
}

/// PX4's rotor `i` of `n`, in rotorproof's frame; `None` for a VTOL rotor that does not lift.
fn read_rotor(
    r: &mut Reader,
    i: usize,
    n: usize,
    kind: Kind,
    rev: i64,
    seen: &mut Seen,
) -> Result<Option<Px4Rotor>, Px4Error> {
    let p = |s: &str| format!("CA_ROTOR{i}_{s}");
    let px = r.value(&p("PX"))?;
    let py = r.value(&p("PY"))?;
    if px.is_none() && py.is_none() {
        return Err(Px4Error {
            source: r.source.to_string(),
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
    match (axis_up(r, i)?, kind) {
        (Ok(()), _) => {}
        (Err(axis), Kind::Vtol) => {
            seen.left_out.push(format!("{i} ({axis})"));
            return Ok(None);
        }
        (Err(axis), Kind::Multirotor) => {
            let name = ["AX", "AY", "AZ"]
                .into_iter()
                .map(p)
                .find(|s| r.lines.params.contains_key(s))
                .unwrap_or_else(|| p("AZ"));
            return Err(r.err(
                &name,
                format!(
                    "{axis} is not straight up: a model file tilts a rotor only about its \
                     arm by a multiple of 15°, which PX4's axes do not state"
                ),
            ));
        }
    }
    let (rotation, c_m) = spin(r, i, seen)?;
    let ct = thrust_coefficient(r, i, seen)?;
    let zero = || Q23::from(0);
    Ok(Some(Px4Rotor {
        x: px.unwrap_or_else(zero),
        y: -py.unwrap_or_else(zero),
        z: -pz.unwrap_or_else(zero),
        rotation,
        c_m,
        ct,
        reversible: i < 63 && rev & (1 << i) != 0,
    }))
}

/// The rotation and c_m = |KM| of rotor `i` (PX4's default KM when absent).
fn spin(r: &mut Reader, i: usize, seen: &mut Seen) -> Result<(Rotation, Q), Px4Error> {
    let name = format!("CA_ROTOR{i}_KM");
    let km = match r.rational(&name)? {
        Some(k) => k,
        None => {
            seen.default_km.push(i);
            Q::parse(DEFAULT_KM).expect("a decimal")
        }
    };
    let rotation = if km.is_positive() {
        Rotation::CounterClockwise
    } else if km.is_negative() {
        Rotation::Clockwise
    } else {
        return Err(r.err(
            &name,
            "0 gives no spin direction (KM > 0: counter-clockwise, KM < 0: clockwise)".into(),
        ));
    };
    Ok((rotation, km.abs()))
}

/// `CA_ROTORi_CT` when set (positive).
fn thrust_coefficient(r: &mut Reader, i: usize, seen: &mut Seen) -> Result<Option<Q>, Px4Error> {
    let name = format!("CA_ROTOR{i}_CT");
    let ct = r.rational(&name)?;
    if let Some(c) = &ct
        && !c.is_positive()
    {
        return Err(r.err(
            &name,
            format!(
                "{}: the thrust coefficient must be positive",
                shorten(&c.to_string())
            ),
        ));
    }
    if ct.is_none() {
        seen.no_ct.push(i);
    }
    Ok(ct)
}

/// The frame conversion and the rotor numbering (`indices`: PX4's index of each rotor read).
fn frame_note(indices: &[usize]) -> String {
    let numbering = if indices.iter().enumerate().all(|(k, &i)| k == i) {
        "PX4 rotor i (from 0) is rotor i + 1 here".to_string()
    } else {
        let pairs: Vec<String> = indices
            .iter()
            .enumerate()
            .map(|(k, i)| format!("{i} → {}", k + 1))
            .collect();
        format!("PX4 rotors are numbered here {}", pairs.join(", "))
    };
    format!(
        "PX4's body frame is FRD: x = PX, y = -PY, z = -PZ; {numbering}; KM > 0 is \
         counter-clockwise (P), KM < 0 clockwise (N), c_m = |KM|"
    )
}

/// The defaults PX4 supplied, the digits read and the lines ignored.
fn defaults_and_digits(r: &Reader, seen: &Seen, ignored: usize, notes: &mut Vec<String>) {
    if !seen.default_km.is_empty() {
        notes.push(format!(
            "KM absent for PX4 rotor(s) {}: PX4's default {DEFAULT_KM} (counter-clockwise)",
            list(&seen.default_km)
        ));
    }
    if !seen.no_ct.is_empty() {
        notes.push(format!(
            "CT absent for PX4 rotor(s) {} (PX4's default is {})",
            list(&seen.no_ct),
            crate::DEFAULT_CT
        ));
    }
    if let Some((first, text, short)) = r.float32.first() {
        notes.push(format!(
            "{} value(s) ({first} {text}, …) are float32 values printed with float64 digits \
             and are read as the shortest decimal giving the same float32 ({text} → {short})",
            r.float32.len()
        ));
    }
    if let Some(first) = r.long.first() {
        notes.push(format!(
            "{} value(s) ({first}, …) have more significant digits than PX4's float32 holds \
             and are read exactly as written: round them in the file to analyse the intended \
             decimals",
            r.long.len()
        ));
    }
    if ignored > 0 {
        notes.push(format!(
            "{ignored} line(s) ignored: other parameters and commands set nothing of the rotor \
             geometry"
        ));
    }
}

/// Rotor parameters beyond `CA_ROTOR_COUNT`: a QGroundControl dump lists every slot PX4
/// registers, which PX4 ignores and so does the reader (noted); an airframe script that sets
/// one disagrees with its own count.
fn beyond_count(r: &mut Reader, n: usize, notes: &mut Vec<String>) -> Result<(), Px4Error> {
    let beyond: Vec<(usize, String)> = r
        .lines
        .params
        .keys()
        .filter_map(|name| match rotor_param(name) {
            Some((i, suffix)) if i >= n && READ.contains(&suffix) => Some((i, name.clone())),
            _ => None,
        })
        .collect();
    let Some((first, name)) = beyond.first() else {
        return Ok(());
    };
    if r.lines.format == Format::AirframeScript {
        let rotors = match n {
            0 => "none".to_string(),
            _ => format!("0 to {}", n - 1),
        };
        return Err(r.err(
            name,
            format!(
                "rotor {first} is beyond CA_ROTOR_COUNT {n} (rotors {rotors}): PX4 would ignore \
                 it, but a script that sets it disagrees with its own count"
            ),
        ));
    }
    let mut slots: Vec<usize> = beyond.iter().map(|(i, _)| *i).collect();
    slots.sort_unstable();
    slots.dedup();
    notes.push(format!(
        "rotor slot(s) {} beyond CA_ROTOR_COUNT {n} ignored, as PX4 ignores them \
         (QGroundControl lists every slot PX4 registers)",
        slots
            .iter()
            .map(|i| format!("CA_ROTOR{i}"))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    for (_, name) in beyond {
        r.used.insert(name);
    }
    Ok(())
}

/// A parameter set twice: an error when the reader uses it (the file contradicts itself on
/// the geometry), else a note (PX4 keeps the later value of a parameter nothing here reads).
fn duplicates(r: &Reader, notes: &mut Vec<String>) -> Result<(), Px4Error> {
    let mut unused = Vec::new();
    for (name, first) in &r.lines.duplicates {
        let last = r.lines.params[name].line;
        if r.used.contains(name) {
            return Err(r.err(name, format!("set twice, on lines {first} and {last}")));
        }
        unused.push(format!("{name} (lines {first} and {last})"));
    }
    if !unused.is_empty() {
        notes.push(format!(
            "set twice, the later value kept as PX4's shell does: {}; they set nothing of the \
             rotor geometry",
            unused.join(", ")
        ));
    }
    Ok(())
}

/// Notes on `CA_R_REV` and `CA_REV_THR_FRAC` (both marked used).
fn reversible_notes(
    r: &mut Reader,
    rev: i64,
    indices: &[usize],
    notes: &mut Vec<String>,
) -> Result<(), Px4Error> {
    let frac = r.value("CA_REV_THR_FRAC")?;
    let set: Vec<usize> = indices
        .iter()
        .copied()
        .filter(|&i| i < 63 && rev & (1 << i) != 0)
        .collect();
    if !set.is_empty() {
        notes.push(format!(
            "CA_R_REV {rev}: PX4 rotor(s) {} reversible; PX4's allocator gives a CA_R_REV motor \
             the command range [-1, 1] (ControlAllocator.cpp), so f_min = -f_max",
            list(&set)
        ));
    }
    let frac_text = frac.map_or_else(
        || format!("{DEFAULT_REV_THR_FRAC} (default)"),
        |f| shorten(&f.to_string()),
    );
    if !set.is_empty() || r.lines.params.contains_key("CA_REV_THR_FRAC") {
        notes.push(format!(
            "CA_REV_THR_FRAC {frac_text}: the reverse thrust fraction PX4 applies only to the \
             motor its failure policy (CA_FAILURE_MODE 2) reverses at run time, not to CA_R_REV \
             motors; not applied to f_min"
        ));
    }
    Ok(())
}

fn list(v: &[usize]) -> String {
    v.iter()
        .map(usize::to_string)
        .collect::<Vec<_>>()
        .join(", ")
}

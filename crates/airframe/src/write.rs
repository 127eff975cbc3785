//! Model files out: the document an importer writes, and the one an
//! [`Airframe`] with explicit geometry reads back as.
//!
//! Every number is written as exact text (a short decimal, a fraction, or
//! Q(√2,√3) as `Q23` prints it), so [`crate::parse_model`] of
//! [`ModelFile::to_json`] gives back exactly the values that went in. Keys
//! keep the order of the schema: name and description, geometry, motors, body,
//! envelope.

use crate::model::{
    Airframe, AngleSpec, ConditionKind, CruiseSpec, DEFAULT_MAX_DENOMINATOR, Envelope,
    OperatingCondition, Rotor,
};
use rotorproof_field::{Q, Q23};
use serde::ser::SerializeMap;
use serde::{Serialize, Serializer};

/// A model file with explicit rotor positions.
#[derive(Clone, Debug, Serialize)]
pub struct ModelFile {
    pub name: String,
    pub description: String,
    pub frame: Frame,
    pub spins: String,
    pub c_m: PerRotor,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub f_max: Option<PerRotor>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub f_min: Option<PerRotor>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub testing_order: Option<Vec<usize>>,
    pub mass: String,
    pub inertia: Inertia,
    pub drag: Drag,
    pub g: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub envelope: Option<EnvelopeFile>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Frame {
    pub explicit: Vec<Position>,
}

/// One hub: Cartesian (x forward, y left, z up) or polar (`r`, `deg`
/// counter-clockwise from x_B, a multiple of 15), each with an optional z.
#[derive(Clone, Debug, Serialize)]
#[serde(untagged)]
pub enum Position {
    Cartesian {
        x: String,
        y: String,
        #[serde(skip_serializing_if = "Option::is_none")]
        z: Option<String>,
    },
    Polar {
        r: String,
        deg: i64,
        #[serde(skip_serializing_if = "Option::is_none")]
        z: Option<String>,
    },
}

/// One value for every rotor, or one per rotor.
#[derive(Clone, Debug, Serialize)]
#[serde(untagged)]
pub enum PerRotor {
    All(String),
    Each(Vec<String>),
}

impl PerRotor {
    /// The shortest form: one value when every rotor has the same.
    pub fn of(values: &[Q]) -> PerRotor {
        match values.split_first() {
            Some((first, rest)) if rest.iter().all(|v| v == first) => PerRotor::All(exact_q(first)),
            _ => PerRotor::Each(values.iter().map(exact_q).collect()),
        }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct Inertia {
    #[serde(rename = "J_x")]
    pub j_x: String,
    #[serde(rename = "J_y")]
    pub j_y: String,
    #[serde(rename = "J_z")]
    pub j_z: String,
}

impl Inertia {
    /// (J_x, J_y, J_z) as exact text.
    pub fn of(j: &[Q; 3]) -> Inertia {
        Inertia {
            j_x: exact_q(&j[0]),
            j_y: exact_q(&j[1]),
            j_z: exact_q(&j[2]),
        }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct Drag {
    pub c_t: String,
    pub c_r: String,
    /// `per_mass` for −(c_t/m)·ξ̇; absent: the default −c_t·ξ̇.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub law: Option<String>,
}

/// The `envelope` object: its operating conditions as the model file spells
/// them (and `max_denominator` when it is not the default). The envelope's
/// expectations and proof ranges are the model author's statements and are
/// not written.
#[derive(Clone, Debug, Serialize)]
pub struct EnvelopeFile {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_denominator: Option<u64>,
    pub conditions: Vec<ConditionFile>,
}

impl EnvelopeFile {
    /// The conditions of `e`, read back by [`crate::parse_model`] as the same
    /// conditions (kinds, values as written, names).
    pub fn of(e: &Envelope) -> EnvelopeFile {
        EnvelopeFile {
            max_denominator: (e.max_denominator != DEFAULT_MAX_DENOMINATOR)
                .then_some(e.max_denominator),
            conditions: e.conditions.iter().map(ConditionFile::of).collect(),
        }
    }
}

/// One condition: `kind`, `name` only when it is not the one the reader
/// derives, then the values of that kind in the schema's order.
#[derive(Clone, Debug)]
pub struct ConditionFile {
    pub kind: &'static str,
    pub name: Option<String>,
    pub values: Vec<(&'static str, String)>,
}

impl ConditionFile {
    pub fn of(c: &OperatingCondition) -> ConditionFile {
        let mut values = Vec::new();
        match &c.kind {
            ConditionKind::Hover { psi } => nonzero_angle(&mut values, "psi", psi),
            ConditionKind::VerticalClimb { zdot } => values.push(("zdot", exact_q(zdot))),
            ConditionKind::CruiseX(spec) => cruise(&mut values, "theta", spec),
            ConditionKind::CruiseY(spec) => cruise(&mut values, "phi", spec),
            ConditionKind::FixedAttitude { phi, theta, psi } => {
                nonzero_angle(&mut values, "phi", phi);
                nonzero_angle(&mut values, "theta", theta);
                nonzero_angle(&mut values, "psi", psi);
            }
        }
        ConditionFile {
            kind: c.kind.name(),
            name: (c.name != crate::parse::default_name(&c.kind)).then(|| c.name.clone()),
            values,
        }
    }
}

/// `<axis>_deg` or `<axis>_half_tan`, as the condition holds it.
fn angle(values: &mut Vec<(&'static str, String)>, axis: &'static str, a: &AngleSpec) {
    let (deg_key, t_key) = crate::parse::angle_keys(axis);
    values.push(match a {
        AngleSpec::Degrees(d) => (deg_key, exact_q(d)),
        AngleSpec::HalfTan(t) => (t_key, exact_q(t)),
    });
}

/// An optional angle: absent reads back as [`AngleSpec::zero`] (so "0°" is written).
fn nonzero_angle(values: &mut Vec<(&'static str, String)>, axis: &'static str, a: &AngleSpec) {
    if *a != AngleSpec::zero() {
        angle(values, axis, a);
    }
}

/// A cruise needs its speed or its angle, even a zero one.
fn cruise(values: &mut Vec<(&'static str, String)>, axis: &'static str, spec: &CruiseSpec) {
    match spec {
        CruiseSpec::Speed(v) => values.push(("speed", exact_q(v))),
        CruiseSpec::Angle(a) => angle(values, axis, a),
    }
}

impl Serialize for ConditionFile {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("kind", self.kind)?;
        if let Some(name) = &self.name {
            m.serialize_entry("name", name)?;
        }
        for (key, value) in &self.values {
            m.serialize_entry(key, value)?;
        }
        m.end()
    }
}

/// Exact text of a rational: a decimal when it terminates, else "p/q".
pub fn exact_q(x: &Q) -> String {
    x.to_decimal_string()
}

/// Exact text of an element of Q(√2,√3), readable by the model parser.
pub fn exact_q23(x: &Q23) -> String {
    x.to_q().map_or_else(|| x.to_string(), |r| exact_q(&r))
}

impl ModelFile {
    /// The explicit-geometry model file of `a` (regular frames become their
    /// exact Cartesian positions; envelope, expectations, distributor and
    /// proof ranges are not written). Refuses tilted rotors, which an
    /// explicit Cartesian position cannot carry.
    pub fn of(a: &Airframe) -> Result<ModelFile, String> {
        if a.is_tilted() {
            return Err(format!(
                "{}: tilted rotors cannot be written with explicit positions",
                a.name
            ));
        }
        let each = |f: fn(&Rotor) -> Q| a.rotors.iter().map(f).collect::<Vec<Q>>();
        let zero = Q23::from(0);
        let frame = Frame {
            explicit: a
                .rotors
                .iter()
                .map(|r| Position::Cartesian {
                    x: exact_q23(&r.x),
                    y: exact_q23(&r.y),
                    z: (r.z != zero).then(|| exact_q23(&r.z)),
                })
                .collect(),
        };
        let f_max: Option<Vec<Q>> = a.rotors.iter().map(|r| r.f_max.clone()).collect();
        let f_min = each(|r| r.f_min.clone());
        let reverses = f_min.iter().any(|f| *f != Q::from(0));
        Ok(ModelFile {
            name: a.name.clone(),
            description: a.description.clone(),
            frame,
            spins: a.arrangement(),
            c_m: PerRotor::of(&each(|r| r.c_m.clone())),
            f_max: f_max.as_deref().map(PerRotor::of),
            f_min: reverses.then(|| PerRotor::of(&f_min)),
            testing_order: a.testing_order.clone(),
            mass: exact_q(&a.mass),
            inertia: Inertia::of(&a.inertia),
            drag: Drag {
                c_t: exact_q(&a.c_t),
                c_r: exact_q(&a.c_r),
                law: a.drag_per_mass.then(|| "per_mass".to_string()),
            },
            g: exact_q(&a.g),
            envelope: None,
        })
    }

    /// The model file's text: pretty JSON with a final newline.
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).expect("strings and numbers only");
        s.push('\n');
        s
    }
}

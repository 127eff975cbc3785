//! Model files out: the document an importer writes, and the one an
//! [`Airframe`] with explicit geometry reads back as.
//!
//! Every number is written as exact text (a short decimal, a fraction, or
//! Q(√2,√3) as `Q23` prints it), so [`crate::parse_model`] of
//! [`ModelFile::to_json`] gives back exactly the values that went in. Keys
//! keep the order of the schema: name and description, geometry, motors, body.

use crate::model::{Airframe, Rotor};
use rotorproof_field::{Q, Q23};
use serde::Serialize;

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
        })
    }

    /// The model file's text: pretty JSON with a final newline.
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).expect("strings and numbers only");
        s.push('\n');
        s
    }
}

//! PX4 airframe scripts and QGroundControl `.params` files (rotorproof-px4's formats) to
//! model files and back: positions converted exactly to rotorproof's FLU frame, spins from
//! the sign of KM, c_m = |KM|, f_max from the request or each rotor's CT; mass, inertia,
//! drag, g and the envelope from the request or the stated defaults.

use crate::{
    DEFAULT_DRAG, DEFAULT_G, DEFAULT_INERTIA, DEFAULT_MASS, ImportEnvelope, ImportReport,
    OptionNames, check_name, envelope_of,
};
use rotorproof_airframe::{
    Airframe, Drag, Frame, Inertia, ModelFile, PerRotor, Position, Spin, exact_q, exact_q23,
    parse_model,
};
use rotorproof_field::{Field, OrderedField, Q, Q23, quote};
use rotorproof_px4::{DEFAULT_CT, Px4Frame, Px4Rotor, Rotation};
use std::path::PathBuf;

/// Where the PX4 file comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum Px4Input {
    /// A file; its name (without directories) is what errors and the description cite.
    File(PathBuf),
    /// Bytes already read, with the name to cite.
    Text { name: String, bytes: Vec<u8> },
}

/// What `import px4` is asked.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportPx4Request {
    pub input: Px4Input,
    /// kg, > 0 [default: [`DEFAULT_MASS`]].
    pub mass: Option<Q>,
    /// (J_x, J_y, J_z) in kg·m², each > 0 [default: [`DEFAULT_INERTIA`]].
    pub inertia: Option<[Q; 3]>,
    /// Every rotor's thrust limit in N, > 0 [default: each rotor's `CA_ROTORi_CT`].
    pub f_max: Option<Q>,
    /// The model's name [default: the file's `# @name`, else the file name].
    pub name: Option<String>,
    /// The operating envelope written [default: [`ImportEnvelope::Hover`]].
    pub envelope: Option<ImportEnvelope>,
    /// How the notes and the description name the options.
    pub names: OptionNames,
}

impl ImportPx4Request {
    /// A request with every option at its default.
    pub fn new(input: Px4Input) -> ImportPx4Request {
        ImportPx4Request {
            input,
            mass: None,
            inertia: None,
            f_max: None,
            name: None,
            envelope: None,
            names: OptionNames::default(),
        }
    }
}

fn q(s: &str) -> Q {
    Q::parse(s).expect("a constant decimal")
}

/// How f_max was found, for the description; a default is marked "(default" so tables can
/// flag it ([`crate::defaulted_inputs`]).
fn ct_description(rotors: &[Px4Rotor]) -> String {
    let absent: Vec<String> = rotors
        .iter()
        .enumerate()
        .filter(|(_, r)| r.ct.is_none())
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    let full = "the thrust at full command";
    if absent.is_empty() {
        format!("f_max = CA_ROTORi_CT, {full}")
    } else if absent.len() == rotors.len() {
        format!("f_max {DEFAULT_CT} N (default: PX4's CA_ROTORi_CT, {full}; the file sets no CT)")
    } else {
        format!(
            "f_max = CA_ROTORi_CT, {full}; rotor(s) {} {DEFAULT_CT} N (default: PX4's CT)",
            absent.join(", ")
        )
    }
}

/// Checks a request's own values, naming the field (before any file is read).
pub fn check(req: &ImportPx4Request) -> Result<(), String> {
    let positive = |what: &str, v: &Q| {
        if v.is_positive() {
            Ok(())
        } else {
            Err(format!("{what}: must be positive (got {v})"))
        }
    };
    if let Some(m) = &req.mass {
        positive("mass", m)?;
    }
    if let Some(j) = &req.inertia {
        for v in j {
            positive("inertia", v)?;
        }
    }
    if let Some(f) = &req.f_max {
        positive("f_max", f)?;
    }
    check_name(&req.name)
}

/// What the conversion adds to the file: notes for stderr, clauses for the description.
#[derive(Default)]
struct Said {
    notes: Vec<String>,
    described: Vec<String>,
}

impl Said {
    /// A default: announced and described alike.
    fn both(&mut self, text: String) {
        self.notes.push(text.clone());
        self.described.push(text);
    }
}

/// f_max per rotor: the request's for all, else each rotor's CT (PX4's default where absent).
fn f_max(req: &ImportPx4Request, frame: &Px4Frame, said: &mut Said) -> Vec<Q> {
    let flag = req.names.of("f_max");
    match &req.f_max {
        Some(f) => {
            let f_text = exact_q(f);
            said.notes.push(format!(
                "f_max {f_text} N for every rotor ({flag}; CA_ROTORi_CT not used)"
            ));
            said.described.push(format!("f_max {f_text} N ({flag})"));
            vec![f.clone(); frame.rotors.len()]
        }
        None => {
            said.notes.push(format!(
                "f_max per rotor = CA_ROTORi_CT (PX4's default {DEFAULT_CT} where absent): PX4 \
                 models thrust = CT·u² with the command u ≤ 1, so CT is the thrust at full \
                 command (N); give {flag} to set another limit"
            ));
            said.described.push(ct_description(&frame.rotors));
            frame
                .rotors
                .iter()
                .map(|r| r.ct.clone().unwrap_or_else(|| q(DEFAULT_CT)))
                .collect()
        }
    }
}

/// A CA_R_REV rotor thrusts down as far as up (PX4's command range [-1, 1]).
fn f_min(frame: &Px4Frame, f_max: &[Q], said: &mut Said) -> Option<Vec<Q>> {
    let reversed = frame.rotors.iter().any(|r| r.reversible);
    if reversed {
        said.described
            .push("f_min = -f_max for the CA_R_REV rotors".to_string());
    }
    reversed.then(|| {
        frame
            .rotors
            .iter()
            .zip(f_max)
            .map(|(r, f)| if r.reversible { -f.clone() } else { Q::from(0) })
            .collect()
    })
}

fn mass(req: &ImportPx4Request, said: &mut Said) -> String {
    let flag = req.names.of("mass");
    match &req.mass {
        Some(m) => {
            said.described
                .push(format!("mass {} kg ({flag})", exact_q(m)));
            exact_q(m)
        }
        None => {
            said.both(format!(
                "mass {DEFAULT_MASS} kg (default: PX4 files hold no mass; give {flag} KG)"
            ));
            DEFAULT_MASS.to_string()
        }
    }
}

fn inertia(req: &ImportPx4Request, said: &mut Said) -> Vec<String> {
    let flag = req.names.of("inertia");
    match &req.inertia {
        Some(j) => {
            let j: Vec<String> = j.iter().map(exact_q).collect();
            said.described
                .push(format!("inertia {} kg·m² ({flag})", j.join(", ")));
            j
        }
        None => {
            said.both(format!(
                "inertia J_x, J_y, J_z = {} kg·m² (default: PX4's Gazebo Iris; PX4 files hold no \
                 inertia; give {flag} JX,JY,JZ)",
                DEFAULT_INERTIA.join(", ")
            ));
            DEFAULT_INERTIA.map(str::to_string).to_vec()
        }
    }
}

/// The model's rotors as PX4 placed and turned them.
fn geometry(rotors: &[Px4Rotor]) -> (Frame, String) {
    let frame = Frame {
        explicit: rotors
            .iter()
            .map(|r| Position::Cartesian {
                x: exact_q23(&r.x),
                y: exact_q23(&r.y),
                z: (!r.z.is_zero()).then(|| exact_q23(&r.z)),
            })
            .collect(),
    };
    let spins = rotors
        .iter()
        .map(|r| match r.rotation {
            Rotation::CounterClockwise => 'P',
            Rotation::Clockwise => 'N',
        })
        .collect();
    (frame, spins)
}

/// Reads a PX4 airframe script or QGroundControl `.params` file (`bytes`, cited as
/// `source`) into a model file; each default used is announced in a note and in the
/// model's description.
pub fn import(req: &ImportPx4Request, source: &str, bytes: &[u8]) -> Result<ImportReport, String> {
    check(req)?;
    let frame = rotorproof_px4::read(bytes, source).map_err(|e| e.to_string())?;
    let mut said = Said {
        notes: frame.notes.clone(),
        described: Vec::new(),
    };
    let name = match (&req.name, &frame.name) {
        (Some(n), _) => n.trim().to_string(),
        (None, Some(n)) => n.clone(),
        (None, None) => source.to_string(),
    };
    let f_max = f_max(req, &frame, &mut said);
    let f_min = f_min(&frame, &f_max, &mut said);
    let mass = mass(req, &mut said);
    let inertia = inertia(req, &mut said);
    said.both(format!(
        "drag c_t = {}, c_r = {} (default: the dissertation's Table 6.1) and g = {DEFAULT_G} m/s² \
         (default)",
        DEFAULT_DRAG[0], DEFAULT_DRAG[1]
    ));
    let (envelope, envelope_note) = envelope_of(req.envelope);
    said.both(envelope_note);
    let at_name = frame
        .name
        .as_ref()
        .map_or_else(String::new, |n| format!(" (@name {})", quote(n)));
    let description = format!(
        "Imported from PX4 file {source}{at_name}, {}, by rotorproof import px4. {}.",
        frame.format.describe(),
        said.described.join("; ")
    );
    let (geometry, spins) = geometry(&frame.rotors);
    let c_m: Vec<Q> = frame.rotors.iter().map(|r| r.c_m.clone()).collect();
    let model = ModelFile {
        name,
        description,
        frame: geometry,
        spins,
        c_m: PerRotor::of(&c_m),
        f_max: Some(PerRotor::of(&f_max)),
        f_min: f_min.map(|f| PerRotor::of(&f)),
        testing_order: None,
        mass,
        inertia: Inertia {
            j_x: inertia[0].clone(),
            j_y: inertia[1].clone(),
            j_z: inertia[2].clone(),
        },
        drag: Drag {
            c_t: DEFAULT_DRAG[0].to_string(),
            c_r: DEFAULT_DRAG[1].to_string(),
            law: None,
        },
        g: DEFAULT_G.to_string(),
        envelope,
    };
    let text = model.to_json();
    // The importer never hands out a model the model reader refuses.
    parse_model(&text)
        .map_err(|e| format!("{source}: the imported model does not validate: {e}"))?;
    Ok(ImportReport {
        model: text,
        notes: said.notes,
        ignored: frame.ignored,
    })
}

/// The PX4 airframe script of an airframe: `# @name`, `CA_AIRFRAME 0`, `CA_ROTOR_COUNT` and
/// each rotor's `CA_ROTORi_PX/PY/PZ/KM` (and CT = f_max when the model has a thrust limit),
/// in PX4's FRD frame; values that are not short decimals carry a `# rotorproof-exact`
/// annotation, so importing the output gives the same geometry, spins and c_m exactly.
pub fn export(airframe: &Airframe) -> Result<String, String> {
    let up = [Q23::zero(), Q23::zero(), Q23::one()];
    let mut rotors = Vec::with_capacity(airframe.rotors.len());
    for (i, r) in airframe.rotors.iter().enumerate() {
        if r.thrust_dir != up {
            return Err(format!(
                "rotor {}: tilted thrust axes are not exported (PX4's CA_AIRFRAME 0 rotors \
                 thrust along -z of FRD)",
                i + 1
            ));
        }
        rotors.push(Px4Rotor {
            x: r.x.clone(),
            y: r.y.clone(),
            z: r.z.clone(),
            rotation: match r.spin {
                Spin::P => Rotation::CounterClockwise,
                Spin::N => Rotation::Clockwise,
            },
            c_m: r.c_m.clone(),
            ct: r.f_max.clone(),
            reversible: full_reverse(r),
        });
    }
    let mut script = rotorproof_px4::export(&airframe.name, &rotors);
    // PX4 has a parameter for the full range [-f_max, f_max] only (CA_R_REV).
    let reversible: Vec<String> = airframe
        .rotors
        .iter()
        .enumerate()
        .filter(|(_, r)| r.f_min.is_negative() && !full_reverse(r))
        .map(|(i, r)| format!("{} (f_min {})", i + 1, exact_q(&r.f_min)))
        .collect();
    if !reversible.is_empty() {
        script += &format!(
            "# rotorproof: reversible rotors {} are not written: PX4's CA_R_REV gives a motor \
             the full range f_min = -f_max only\n",
            reversible.join(", ")
        );
    }
    Ok(script)
}

/// Whether a rotor's range is [-f_max, f_max], which PX4 writes as a `CA_R_REV` bit.
fn full_reverse(r: &rotorproof_airframe::Rotor) -> bool {
    r.f_min.is_negative() && r.f_max.as_ref() == Some(&-r.f_min.clone())
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEXA: &[u8] = include_bytes!("../../../models/real/px4/1105_rc_hexa_x_sih.hil");

    fn request(names: OptionNames) -> ImportPx4Request {
        ImportPx4Request {
            mass: Some(Q::from(2)),
            names,
            ..ImportPx4Request::new(Px4Input::Text {
                name: "hexa".into(),
                bytes: HEXA.to_vec(),
            })
        }
    }

    /// The description and the notes name an option as the request spells it, and by its
    /// field when it does not.
    #[test]
    fn written_text_names_options_as_the_request_spells_them() {
        let spelled = request(OptionNames::new(|f| Some(format!("<{f}>"))));
        let r = import(&spelled, "hexa", HEXA).unwrap();
        assert!(r.model.contains("mass 2 kg (<mass>)"), "{}", r.model);
        assert!(
            r.notes
                .iter()
                .any(|n| n.contains("give <inertia> JX,JY,JZ"))
        );
        let plain = import(&request(OptionNames::default()), "hexa", HEXA).unwrap();
        assert!(plain.model.contains("mass 2 kg (mass)"), "{}", plain.model);
        assert!(
            plain
                .notes
                .iter()
                .any(|n| n.contains("give inertia JX,JY,JZ"))
        );
    }
}

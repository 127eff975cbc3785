//! `import px4` and `export px4`: PX4 airframe scripts and QGroundControl `.params` files to
//! model files and back (the formats are rotorproof-px4's; this module adds what PX4 files do
//! not hold — mass, inertia, drag, g, thrust limits — and writes the model file).

use super::{ImportEnvelope, ImportReport, envelope_of};
use crate::EngineError;
use rotorproof_airframe::{
    Airframe, Drag, Frame, Inertia, ModelFile, PerRotor, Position, Spin, exact_q, exact_q23,
    parse_model,
};
use rotorproof_field::{Field, OrderedField, Q, Q23, quote};
use rotorproof_px4::{DEFAULT_CT, Px4Rotor, Rotation};
use std::path::{Path, PathBuf};

use super::{DEFAULT_DRAG, DEFAULT_G, DEFAULT_INERTIA, DEFAULT_MASS, MAX_NAME_CHARS};

/// Where the PX4 file comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum Px4Input {
    /// A file; its name (without directories) is what errors and the description cite.
    File(PathBuf),
    /// Bytes already read, with the name to cite.
    Text { name: String, bytes: Vec<u8> },
}

/// `rotorproof import px4 FILE [--mass KG] [--inertia JX,JY,JZ] [--f-max N] [--name S]`.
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
        }
    }
}

fn q(s: &str) -> Q {
    Q::parse(s).expect("a constant decimal")
}

fn read_input(input: &Px4Input) -> Result<(String, Vec<u8>), EngineError> {
    match input {
        Px4Input::Text { name, bytes } => Ok((name.clone(), bytes.clone())),
        Px4Input::File(path) => {
            let name = path.file_name().map_or_else(
                || path.display().to_string(),
                |n| n.to_string_lossy().into_owned(),
            );
            let bytes = crate::input::read_bytes(path, crate::input::Format::Px4)?;
            Ok((name, bytes))
        }
    }
}

/// How f_max was found, for the description; a default is marked "(default" so tables can
/// flag it ([`super::defaulted_inputs`]).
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

/// Checks a request's own values (flags), naming the option.
fn check(req: &ImportPx4Request) -> Result<(), EngineError> {
    let positive = |what: &str, v: &Q| {
        if v.is_positive() {
            Ok(())
        } else {
            Err(EngineError::Input(format!(
                "{what}: must be positive (got {v})"
            )))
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
    if let Some(n) = &req.name
        && (n.trim().is_empty()
            || n.chars().count() > MAX_NAME_CHARS
            || n.chars().any(char::is_control))
    {
        return Err(EngineError::Input(format!(
            "name: {} must be 1 to {MAX_NAME_CHARS} characters without control characters",
            quote(n)
        )));
    }
    Ok(())
}

/// Reads a PX4 airframe script or QGroundControl `.params` file into a model file: positions
/// converted exactly to rotorproof's FLU frame, spins from the sign of KM, c_m = |KM|,
/// f_max = `--f-max` or each rotor's CT; mass, inertia, drag, g and the operating envelope
/// from the request or the stated defaults, each announced in a note and in the model's
/// description.
pub fn import_px4(req: &ImportPx4Request) -> Result<ImportReport, EngineError> {
    check(req)?;
    let (source, bytes) = read_input(&req.input)?;
    let frame = rotorproof_px4::read(&bytes, &source).map_err(EngineError::input)?;
    let mut notes = frame.notes.clone();
    let mut described = Vec::new();

    let name = match (&req.name, &frame.name) {
        (Some(n), _) => n.trim().to_string(),
        (None, Some(n)) => n.clone(),
        (None, None) => source.clone(),
    };
    let f_max: Vec<Q> = match &req.f_max {
        Some(f) => {
            let f_text = exact_q(f);
            notes.push(format!(
                "f_max {f_text} N for every rotor (--f-max; CA_ROTORi_CT not used)"
            ));
            described.push(format!("f_max {f_text} N (--f-max)"));
            vec![f.clone(); frame.rotors.len()]
        }
        None => {
            notes.push(format!(
                "f_max per rotor = CA_ROTORi_CT (PX4's default {DEFAULT_CT} where absent): PX4 \
                 models thrust = CT·u² with the command u ≤ 1, so CT is the thrust at full \
                 command (N); give --f-max to set another limit"
            ));
            described.push(ct_description(&frame.rotors));
            frame
                .rotors
                .iter()
                .map(|r| r.ct.clone().unwrap_or_else(|| q(DEFAULT_CT)))
                .collect()
        }
    };
    // A CA_R_REV rotor thrusts down as far as up (PX4's command range [-1, 1]).
    let f_min = frame.rotors.iter().any(|r| r.reversible).then(|| {
        frame
            .rotors
            .iter()
            .zip(&f_max)
            .map(|(r, f)| if r.reversible { -f.clone() } else { Q::from(0) })
            .collect::<Vec<Q>>()
    });
    if f_min.is_some() {
        described.push("f_min = -f_max for the CA_R_REV rotors".to_string());
    }
    let mass = match &req.mass {
        Some(m) => {
            described.push(format!("mass {} kg (--mass)", exact_q(m)));
            exact_q(m)
        }
        None => {
            let m =
                format!("mass {DEFAULT_MASS} kg (default: PX4 files hold no mass; give --mass KG)");
            notes.push(m.clone());
            described.push(m);
            DEFAULT_MASS.to_string()
        }
    };
    let inertia = match &req.inertia {
        Some(j) => {
            let j: Vec<String> = j.iter().map(exact_q).collect();
            described.push(format!("inertia {} kg·m² (--inertia)", j.join(", ")));
            j
        }
        None => {
            let i = format!(
                "inertia J_x, J_y, J_z = {} kg·m² (default: PX4's Gazebo Iris; PX4 files hold no \
                 inertia; give --inertia JX,JY,JZ)",
                DEFAULT_INERTIA.join(", ")
            );
            notes.push(i.clone());
            described.push(i);
            DEFAULT_INERTIA.map(str::to_string).to_vec()
        }
    };
    let drag = format!(
        "drag c_t = {}, c_r = {} (default: the dissertation's Table 6.1) and g = {DEFAULT_G} m/s² \
         (default)",
        DEFAULT_DRAG[0], DEFAULT_DRAG[1]
    );
    notes.push(drag.clone());
    described.push(drag);
    let (envelope, envelope_note) = envelope_of(req.envelope);
    notes.push(envelope_note.clone());
    described.push(envelope_note);

    let at_name = frame
        .name
        .as_ref()
        .map_or_else(String::new, |n| format!(" (@name {})", quote(n)));
    let description = format!(
        "Imported from PX4 file {source}{at_name}, {}, by rotorproof import px4. {}.",
        frame.format.describe(),
        described.join("; ")
    );
    let rotors = &frame.rotors;
    let model = ModelFile {
        name,
        description,
        frame: Frame {
            explicit: rotors
                .iter()
                .map(|r| Position::Cartesian {
                    x: exact_q23(&r.x),
                    y: exact_q23(&r.y),
                    z: (!r.z.is_zero()).then(|| exact_q23(&r.z)),
                })
                .collect(),
        },
        spins: rotors
            .iter()
            .map(|r| match r.rotation {
                Rotation::CounterClockwise => 'P',
                Rotation::Clockwise => 'N',
            })
            .collect(),
        c_m: PerRotor::of(&rotors.iter().map(|r| r.c_m.clone()).collect::<Vec<Q>>()),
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
    parse_model(&text).map_err(|e| {
        EngineError::Input(format!(
            "{source}: the imported model does not validate: {e}"
        ))
    })?;
    Ok(ImportReport {
        model: text,
        notes,
        ignored: frame.ignored,
    })
}

/// The PX4 airframe script of an airframe: `# @name`, `CA_AIRFRAME 0`, `CA_ROTOR_COUNT` and
/// each rotor's `CA_ROTORi_PX/PY/PZ/KM` (and CT = f_max when the model has a thrust limit),
/// in PX4's FRD frame; values that are not short decimals carry a `# rotorproof-exact`
/// annotation, so `import px4` of the output gives the same geometry, spins and c_m exactly.
pub fn export_px4(airframe: &Airframe) -> Result<String, EngineError> {
    let up = [Q23::zero(), Q23::zero(), Q23::one()];
    let mut rotors = Vec::with_capacity(airframe.rotors.len());
    for (i, r) in airframe.rotors.iter().enumerate() {
        if r.thrust_dir != up {
            return Err(EngineError::Input(format!(
                "rotor {}: tilted thrust axes are not exported (PX4's CA_AIRFRAME 0 rotors \
                 thrust along -z of FRD)",
                i + 1
            )));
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

/// [`export_px4`] of a model file.
pub fn export_px4_file(path: &Path) -> Result<String, EngineError> {
    export_px4(&crate::input::load_file(path)?)
}

//! `import ardupilot` (a CLASS/TYPE of ArduPilot's frame table, or a FRAME_CLASS 15
//! script) and `export ardupilot` (a FRAME_CLASS 15 script from a model file).

use super::{ImportEnvelope, ImportReport, envelope_of};
use crate::EngineError;
use rotorproof_airframe::{Drag, Frame, Inertia, ModelFile, PerRotor, Spin, exact_q, exact_q23};
use rotorproof_ardupilot::frame::{self, Position};
use rotorproof_ardupilot::lua::{self, ExportRotor};
use rotorproof_field::{Field, OrderedField, Q, Q23, quote};
use serde::Serialize;
use std::path::PathBuf;

/// Where the frame comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum ArdupilotSource {
    /// `CLASS/TYPE` by name or number (`OCTAQUAD/X`, `4/1`).
    Table(String),
    /// A FRAME_CLASS 15 script (`MotorsMatrix:add_motor_raw` calls).
    Script(PathBuf),
}

/// What `import ardupilot` is asked. `None` values take the stated defaults (announced
/// in the notes and written into the model's description).
#[derive(Debug, Clone, PartialEq)]
pub struct ArdupilotImportRequest {
    pub source: ArdupilotSource,
    /// Arm length in m (> 0): required for a table frame; for a script the length of a
    /// factor 1 (default: the script's `-- rotorproof-scale:` line).
    pub arm_length: Option<Q>,
    pub mass: Option<Q>,
    pub inertia: Option<[Q; 3]>,
    pub f_max: Option<Q>,
    pub c_m: Option<Q>,
    pub name: Option<String>,
    /// The operating envelope written [default: [`ImportEnvelope::Hover`]].
    pub envelope: Option<ImportEnvelope>,
}

impl ArdupilotImportRequest {
    pub fn new(source: ArdupilotSource) -> ArdupilotImportRequest {
        ArdupilotImportRequest {
            source,
            arm_length: None,
            mass: None,
            inertia: None,
            f_max: None,
            c_m: None,
            name: None,
            envelope: None,
        }
    }
}

/// What `export ardupilot` is asked.
#[derive(Debug, Clone, PartialEq)]
pub struct ArdupilotExportRequest {
    pub model: PathBuf,
    /// The model's x_B is this many degrees clockwise of the nose (an OCTA/X import: 22.5);
    /// the factors are then turned into ArduPilot's axes. `None`: the rotation the model's
    /// description states (written by `import ardupilot`), else 0.
    pub rotate_deg: Option<Q>,
}

/// The rotation an imported model's description states ("rotated about z_B by 22.5°").
fn stated_rotation(description: &str) -> Option<Q> {
    let rest = description.split("rotated about z_B by ").nth(1)?;
    let deg = rest.split('°').next()?;
    Q::parse_within(deg, &rotorproof_field::NumberLimits::INPUT).ok()
}

/// The script and what the export decided.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct ArdupilotExportReport {
    /// The Lua script (FRAME_CLASS 15).
    pub script: String,
    pub notes: Vec<String>,
}

/// The source file and commit the table was transcribed from.
const TABLE_SOURCE: &str = "ArduPilot/ardupilot libraries/AP_Motors/AP_MotorsMatrix.cpp at \
                            0189a4b1937118d69c43b8d171f93d28b6681e8f";

use super::{DEFAULT_DRAG, DEFAULT_G, DEFAULT_INERTIA, DEFAULT_MASS};

/// The drag-to-thrust ratio when `--c-m` is not given (ArduPilot stores none; Table 6.1 of
/// the dissertation). The other defaults are every importer's (`super`).
const DEFAULT_C_M: &str = "0.0025";
const DRAG_C_T: &str = DEFAULT_DRAG[0];
const DRAG_C_R: &str = DEFAULT_DRAG[1];
const G: &str = DEFAULT_G;

fn positive(q: &Q, flag: &str) -> Result<(), EngineError> {
    if q.is_positive() {
        Ok(())
    } else {
        Err(EngineError::Input(format!(
            "{flag}: must be positive (got {q})"
        )))
    }
}

fn q(text: &str) -> Q {
    Q::parse(text).unwrap_or_else(|_| Q::from(0))
}

/// The physical values: flags, else the defaults (each default a note).
struct Physical {
    mass: Q,
    inertia: [Q; 3],
    c_m: Q,
    f_max: Option<Q>,
    defaults: Vec<String>,
}

fn physical(req: &ArdupilotImportRequest) -> Result<Physical, EngineError> {
    let mut defaults = Vec::new();
    let mass = match &req.mass {
        Some(m) => {
            positive(m, "mass")?;
            m.clone()
        }
        None => {
            defaults.push(format!("mass {DEFAULT_MASS} kg"));
            q(DEFAULT_MASS)
        }
    };
    let inertia = match &req.inertia {
        Some(j) => {
            for (v, n) in j.iter().zip(["J_x", "J_y", "J_z"]) {
                positive(v, &format!("inertia {n}"))?;
            }
            j.clone()
        }
        None => {
            defaults.push(format!(
                "inertia J_x, J_y, J_z = {} kg·m²",
                DEFAULT_INERTIA.join(", ")
            ));
            DEFAULT_INERTIA.map(q)
        }
    };
    let c_m = match &req.c_m {
        Some(c) => {
            positive(c, "c_m")?;
            c.clone()
        }
        None => {
            defaults.push(format!("c_m {DEFAULT_C_M}"));
            q(DEFAULT_C_M)
        }
    };
    if let Some(f) = &req.f_max {
        positive(f, "f_max")?;
    } else {
        defaults.push("no thrust limit (thrusts in [0, ∞); give --f-max N)".to_string());
    }
    defaults.push(format!("drag c_t {DRAG_C_T}, c_r {DRAG_C_R}, g {G}"));
    Ok(Physical {
        mass,
        inertia,
        c_m,
        f_max: req.f_max.clone(),
        defaults,
    })
}

/// Distinct values as exact text, in first-seen order.
fn dedup_q(v: &[Q]) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for t in v.iter().map(exact_q) {
        if !out.contains(&t) {
            out.push(t);
        }
    }
    out
}

/// Runs `import ardupilot`.
pub fn import_ardupilot(req: &ArdupilotImportRequest) -> Result<ImportReport, EngineError> {
    if let Some(a) = &req.arm_length {
        positive(a, "arm_length")?;
    }
    if let Some(n) = &req.name
        && (n.trim().is_empty()
            || n.chars().count() > super::MAX_NAME_CHARS
            || n.chars().any(char::is_control))
    {
        return Err(EngineError::Input(format!(
            "name: {} must be 1 to {} characters without control characters",
            quote(n),
            super::MAX_NAME_CHARS
        )));
    }
    let phys = physical(req)?;
    let mut notes = Vec::new();
    let (default_name, source_text, positions, spins, orders, yaws, ignored) = match &req.source {
        ArdupilotSource::Table(spec) => {
            let found = frame::lookup(spec).map_err(EngineError::input)?;
            let arm = req.arm_length.clone().ok_or_else(|| {
                EngineError::Input(format!(
                    "arm_length: required for {} (ArduPilot's table has angles, no lengths)",
                    found.label()
                ))
            })?;
            let g = frame::geometry(&found, &arm).map_err(EngineError::input)?;
            let type_number = rotorproof_ardupilot::table::TYPE_NUMBERS
                .iter()
                .find(|(n, _)| *n == found.type_name)
                .map_or(0, |&(_, k)| k);
            if found.frame.types.is_empty() {
                notes.push(format!(
                    "{}: ArduPilot uses its default {} layout for this FRAME_TYPE",
                    found.label(),
                    found.class.name
                ));
            }
            notes.extend(g.notes.iter().cloned());
            let positions = g
                .motors
                .iter()
                .map(|m| match &m.position {
                    Position::Polar { r, deg } => rotorproof_airframe::Position::Polar {
                        r: exact_q(r),
                        deg: *deg,
                        z: None,
                    },
                    Position::Cartesian { x, y } => rotorproof_airframe::Position::Cartesian {
                        x: exact_q(x),
                        y: exact_q(y),
                        z: None,
                    },
                })
                .collect();
            let yaws: Vec<Q> = g.motors.iter().map(|m| m.yaw.clone()).collect();
            let spins: String = g
                .motors
                .iter()
                .map(|m| if m.ccw { 'P' } else { 'N' })
                .collect();
            let orders = g.motors.iter().map(|m| m.testing_order).collect();
            let text = format!(
                "{} (FRAME_CLASS {}, FRAME_TYPE {type_number}) from {TABLE_SOURCE}, arm {} m",
                found.label(),
                found.class.number,
                arm.to_decimal_string()
            );
            (
                format!("ArduPilot {}", found.label()),
                text,
                positions,
                spins,
                orders,
                yaws,
                0,
            )
        }
        ArdupilotSource::Script(path) => {
            let shown = path.display().to_string();
            let text = crate::input::read_text(path, crate::input::Format::LuaScript)?;
            let script =
                lua::read_script(&text).map_err(|e| EngineError::Input(format!("{shown}: {e}")))?;
            let scale: Q23 = match (&req.arm_length, &script.scale) {
                (Some(a), Some(s)) if Q23::from(a.clone()) != *s => {
                    notes.push(format!(
                        "the arm length {} replaces the rotorproof-scale {s} of {shown}",
                        exact_q(a)
                    ));
                    Q23::from(a.clone())
                }
                (Some(a), _) => Q23::from(a.clone()),
                (None, Some(s)) => s.clone(),
                (None, None) => {
                    return Err(EngineError::Input(format!(
                        "arm_length: required for {shown} (the script's factors carry no length \
                         and it has no '-- rotorproof-scale:' line)"
                    )));
                }
            };
            let mut yaws = Vec::new();
            for m in &script.motors {
                yaws.push(m.yaw.abs().to_q().ok_or_else(|| {
                    EngineError::Input(format!(
                        "{shown}: line {}: yaw factor {} is irrational: c_m must be rational",
                        m.line, m.yaw
                    ))
                })?);
            }
            if let Some(r) = &script.rotation_deg {
                notes.push(frame::rotation_note(&shown, r));
            }
            if script.inexact > 0 {
                notes.push(format!(
                    "{shown}: {} factor(s) without an exact comment were read as the decimals they \
                     spell (0.7071067811865476 is not √2/2): the geometry is that rational \
                     approximation",
                    script.inexact
                ));
            }
            if script.ignored > 0 {
                notes.push(format!(
                    "{shown}: {} statement(s) that set up no motor were ignored",
                    script.ignored
                ));
            }
            let positions = script
                .motors
                .iter()
                .map(|m| rotorproof_airframe::Position::Cartesian {
                    x: exact_q23(&(scale.clone() * m.pitch.clone())),
                    y: exact_q23(&(scale.clone() * m.roll.clone())),
                    z: (!m.z.is_zero()).then(|| exact_q23(&m.z)),
                })
                .collect();
            let spins = script
                .motors
                .iter()
                .map(|m| if m.yaw.is_positive() { 'P' } else { 'N' })
                .collect();
            let orders = script.motors.iter().map(|m| m.testing_order).collect();
            let label = script.frame_string.clone().unwrap_or_else(|| {
                path.file_name()
                    .map_or(shown.clone(), |f| f.to_string_lossy().into_owned())
            });
            (
                format!("ArduPilot script {label}"),
                format!(
                    "the FRAME_CLASS 15 script {} (frame string {}), a factor of 1 = {scale} m",
                    path.file_name()
                        .map_or(shown.clone(), |f| f.to_string_lossy().into_owned()),
                    quote(&label)
                ),
                positions,
                spins,
                orders,
                yaws,
                script.ignored,
            )
        }
    };
    // c_m per rotor: the given (or default) c_m scaled by |yaw factor| over the largest.
    let largest = yaws.iter().max().cloned().unwrap_or_else(|| Q::from(1));
    let c_ms: Vec<Q> = yaws
        .iter()
        .map(|y| phys.c_m.clone() * y.clone() / largest.clone())
        .collect();
    if yaws.iter().any(|y| *y != largest) {
        notes.push(format!(
            "yaw factors differ in size ({}): rotor j's c_m is c_m·|yaw_j|/{} (the drag torque \
             per unit thrust ArduPilot's mixer assumes)",
            dedup_q(&yaws).join(", "),
            exact_q(&largest)
        ));
    }
    let defaults = if phys.defaults.is_empty() {
        String::new()
    } else {
        format!(
            " Defaults (not in ArduPilot's data): {}.",
            phys.defaults.join("; ")
        )
    };
    for d in &phys.defaults {
        notes.push(format!("default: {d}"));
    }
    notes.push(
        "conversion: angle a clockwise from the nose → deg = −a counter-clockwise from x_B \
         (x forward, y left); yaw factor +1 (CCW) → P, −1 (CW) → N; rotor j = ArduPilot motor j"
            .to_string(),
    );
    let (envelope, envelope_note) = envelope_of(req.envelope);
    notes.push(envelope_note);
    let decisions: Vec<&String> = notes
        .iter()
        .filter(|n| !n.starts_with("default:") && !n.starts_with("conversion:"))
        .collect();
    let description = format!(
        "Imported by rotorproof import ardupilot: {source_text}. Rotor j = ArduPilot motor j; \
         ArduPilot's angle a clockwise from the nose is deg = -a here (x forward, y left); \
         yaw factor +1 (CCW) is P, -1 (CW) is N; testing_order is ArduPilot's.{}{defaults}",
        decisions
            .iter()
            .map(|n| format!(" {n}."))
            .collect::<String>()
    );
    let model = ModelFile {
        name: req.name.clone().unwrap_or(default_name),
        description,
        frame: Frame {
            explicit: positions,
        },
        spins,
        c_m: PerRotor::of(&c_ms),
        f_max: phys.f_max.as_ref().map(|f| PerRotor::All(exact_q(f))),
        f_min: None,
        testing_order: Some(orders),
        mass: exact_q(&phys.mass),
        inertia: Inertia::of(&phys.inertia),
        drag: Drag {
            c_t: DRAG_C_T.into(),
            c_r: DRAG_C_R.into(),
            law: None,
        },
        g: G.into(),
        envelope,
    };
    let text = model.to_json();
    // Self-check: the model reads back (names the field if a conversion went wrong).
    rotorproof_airframe::parse_model(&text)
        .map_err(|e| EngineError::Input(format!("the imported model does not read back: {e}")))?;
    Ok(ImportReport {
        model: text,
        notes,
        ignored,
    })
}

/// Runs `export ardupilot`.
pub fn export_ardupilot(
    req: &ArdupilotExportRequest,
) -> Result<ArdupilotExportReport, EngineError> {
    let airframe = crate::input::load_file(&req.model)?;
    let shown = req.model.display().to_string();
    if let Some(i) = airframe
        .rotors
        .iter()
        .position(|r| !(r.thrust_dir[0].is_zero() && r.thrust_dir[1].is_zero()))
    {
        // A tilted rotor's thrust has a horizontal part the matrix cannot hold.
        return Err(EngineError::Input(format!(
            "{shown}: rotor {} is tilted: ArduPilot's motor matrix has no thrust direction",
            i + 1
        )));
    }
    let n = airframe.rotors.len();
    let mut notes = Vec::new();
    let orders: Vec<usize> = match &airframe.testing_order {
        Some(o) => o.clone(),
        None => {
            notes.push(format!(
                "{shown}: no testing_order: the motor test follows the rotor numbers"
            ));
            (1..=n).collect()
        }
    };
    let largest = airframe
        .rotors
        .iter()
        .map(|r| r.c_m.clone())
        .max()
        .unwrap_or_else(|| Q::from(1));
    let rotors: Vec<ExportRotor> = airframe
        .rotors
        .iter()
        .zip(&orders)
        .map(|(r, &o)| ExportRotor {
            x: r.x.clone(),
            y: r.y.clone(),
            z: r.z.clone(),
            ccw: r.spin == Spin::P,
            yaw: r.c_m.clone() / largest.clone(),
            testing_order: o,
        })
        .collect();
    if airframe.rotors.iter().all(|r| r.c_m == largest) {
        notes.push(format!(
            "{shown}: {n} rotors, one c_m ({}): every yaw factor is ±1",
            exact_q(&largest)
        ));
    } else {
        notes.push(format!(
            "{shown}: c_m differs per rotor: yaw factor = ±c_m_j/{} (ArduPilot normalises it)",
            exact_q(&largest)
        ));
    }
    if airframe
        .rotors
        .iter()
        .any(|r| r.f_max.is_some() || !r.f_min.is_zero())
    {
        notes.push(format!(
            "{shown}: thrust limits (f_max, f_min) are not part of ArduPilot's motor matrix and \
             are not exported"
        ));
    }
    if airframe.rotors.iter().any(|r| !r.z.is_zero()) {
        notes.push(format!(
            "{shown}: rotor heights z are not used by ArduPilot; they are kept in the exact comments"
        ));
    }
    let (s, radius) = lua::scale(&rotors);
    notes.push(format!(
        "factors are positions divided by s = {s} m ({}); ArduPilot normalises each axis",
        if radius {
            "the largest rotor distance"
        } else {
            "the largest |x| or |y|"
        }
    ));
    if let Some(r) = &req.rotate_deg
        && r.clone().abs() >= Q::from(360)
    {
        return Err(EngineError::Input(format!(
            "rotate_deg: {r} is not in (-360, 360) degrees"
        )));
    }
    let rotation = match &req.rotate_deg {
        Some(r) => Some(r.clone()),
        None => stated_rotation(&airframe.description).inspect(|r| {
            notes.push(format!(
                "{shown}: its description says the frame was rotated about z_B by {}° at import: \
                 the factors are turned back into ArduPilot's axes (nose forward; --rotate-deg 0 \
                 writes the model's axes)",
                exact_q(r)
            ));
        }),
    }
    .filter(|r| !r.is_zero());
    Ok(ArdupilotExportReport {
        script: lua::write_script(&airframe.name, &rotors, rotation.as_ref()),
        notes,
    })
}

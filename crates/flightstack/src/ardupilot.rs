//! ArduPilot frames to model files and back: a CLASS/TYPE of ArduPilot's frame table or a
//! FRAME_CLASS 15 script (rotorproof-ardupilot's readers) to a model file, and a model
//! file to a FRAME_CLASS 15 script.

use crate::{
    DEFAULT_DRAG, DEFAULT_G, DEFAULT_INERTIA, DEFAULT_MASS, ImportEnvelope, ImportReport,
    OptionNames, check_name, envelope_of,
};
use rotorproof_airframe::{
    Airframe, Drag, Frame, Inertia, ModelFile, PerRotor, Spin, exact_q, exact_q23,
};
use rotorproof_ardupilot::frame::{self, Found, Position};
use rotorproof_ardupilot::lua::{self, ExportRotor, Script};
use rotorproof_field::{Field, OrderedField, Q, Q23, quote};
use serde::Serialize;
use std::path::{Path, PathBuf};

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
    /// How the notes and the description name the options.
    pub names: OptionNames,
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
            names: OptionNames::default(),
        }
    }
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

/// The drag-to-thrust ratio when the request gives none (ArduPilot stores none; Table 6.1
/// of the dissertation). The other defaults are every importer's (the crate root's).
const DEFAULT_C_M: &str = "0.0025";
const DRAG_C_T: &str = DEFAULT_DRAG[0];
const DRAG_C_R: &str = DEFAULT_DRAG[1];
const G: &str = DEFAULT_G;

fn positive(q: &Q, field: &str) -> Result<(), String> {
    if q.is_positive() {
        Ok(())
    } else {
        Err(format!("{field}: must be positive (got {q})"))
    }
}

fn q(text: &str) -> Q {
    Q::parse(text).unwrap_or_else(|_| Q::from(0))
}

/// Checks a request's own values, naming the field (before any file is read).
pub fn check(req: &ArdupilotImportRequest) -> Result<(), String> {
    if let Some(a) = &req.arm_length {
        positive(a, "arm_length")?;
    }
    check_name(&req.name)?;
    if let Some(m) = &req.mass {
        positive(m, "mass")?;
    }
    if let Some(j) = &req.inertia {
        for (v, n) in j.iter().zip(["J_x", "J_y", "J_z"]) {
            positive(v, &format!("inertia {n}"))?;
        }
    }
    if let Some(c) = &req.c_m {
        positive(c, "c_m")?;
    }
    if let Some(f) = &req.f_max {
        positive(f, "f_max")?;
    }
    Ok(())
}

/// The physical values: the request's, else the defaults (each default a note).
struct Physical {
    mass: Q,
    inertia: [Q; 3],
    c_m: Q,
    defaults: Vec<String>,
}

fn physical(req: &ArdupilotImportRequest) -> Physical {
    let mut defaults = Vec::new();
    let mut or_default = |given: &Option<Q>, default: &str, note: String| {
        given.clone().unwrap_or_else(|| {
            defaults.push(note);
            q(default)
        })
    };
    let mass = or_default(&req.mass, DEFAULT_MASS, format!("mass {DEFAULT_MASS} kg"));
    let inertia = match &req.inertia {
        Some(j) => j.clone(),
        None => {
            defaults.push(format!(
                "inertia J_x, J_y, J_z = {} kg·m²",
                DEFAULT_INERTIA.join(", ")
            ));
            DEFAULT_INERTIA.map(q)
        }
    };
    let c_m = match &req.c_m {
        Some(c) => c.clone(),
        None => {
            defaults.push(format!("c_m {DEFAULT_C_M}"));
            q(DEFAULT_C_M)
        }
    };
    if req.f_max.is_none() {
        defaults.push(format!(
            "no thrust limit (thrusts in [0, ∞); give {} N)",
            req.names.of("f_max")
        ));
    }
    defaults.push(format!("drag c_t {DRAG_C_T}, c_r {DRAG_C_R}, g {G}"));
    Physical {
        mass,
        inertia,
        c_m,
        defaults,
    }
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

/// The rotors read from the table or the script, before c_m and the defaults.
struct Layout {
    default_name: String,
    /// What the description says the frame was imported from.
    source_text: String,
    positions: Vec<rotorproof_airframe::Position>,
    spins: String,
    orders: Vec<usize>,
    /// |yaw factor| per rotor.
    yaws: Vec<Q>,
    ignored: usize,
}

fn table_layout(
    req: &ArdupilotImportRequest,
    spec: &str,
    notes: &mut Vec<String>,
) -> Result<Layout, String> {
    let found = frame::lookup(spec).map_err(|e| e.to_string())?;
    let arm = req.arm_length.clone().ok_or_else(|| {
        format!(
            "arm_length: required for {} (ArduPilot's table has angles, no lengths)",
            found.label()
        )
    })?;
    let g = frame::geometry(&found, &arm).map_err(|e| e.to_string())?;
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
    Ok(Layout {
        default_name: format!("ArduPilot {}", found.label()),
        source_text: table_text(&found, &arm),
        positions,
        spins: g
            .motors
            .iter()
            .map(|m| if m.ccw { 'P' } else { 'N' })
            .collect(),
        orders: g.motors.iter().map(|m| m.testing_order).collect(),
        yaws: g.motors.iter().map(|m| m.yaw.clone()).collect(),
        ignored: 0,
    })
}

/// "OCTA/X (FRAME_CLASS 3, FRAME_TYPE 1) from …, arm 0.25 m".
fn table_text(found: &Found, arm: &Q) -> String {
    let type_number = rotorproof_ardupilot::table::TYPE_NUMBERS
        .iter()
        .find(|(n, _)| *n == found.type_name)
        .map_or(0, |&(_, k)| k);
    format!(
        "{} (FRAME_CLASS {}, FRAME_TYPE {type_number}) from {TABLE_SOURCE}, arm {} m",
        found.label(),
        found.class.number,
        arm.to_decimal_string()
    )
}

/// The length of a factor 1: the request's arm length, else the script's scale line.
fn script_scale(
    req: &ArdupilotImportRequest,
    script: &Script,
    shown: &str,
    notes: &mut Vec<String>,
) -> Result<Q23, String> {
    match (&req.arm_length, &script.scale) {
        (Some(a), Some(s)) if Q23::from(a.clone()) != *s => {
            notes.push(format!(
                "the arm length {} replaces the rotorproof-scale {s} of {shown}",
                exact_q(a)
            ));
            Ok(Q23::from(a.clone()))
        }
        (Some(a), _) => Ok(Q23::from(a.clone())),
        (None, Some(s)) => Ok(s.clone()),
        (None, None) => Err(format!(
            "arm_length: required for {shown} (the script's factors carry no length \
             and it has no '-- rotorproof-scale:' line)"
        )),
    }
}

/// What reading the script decided beyond the motors.
fn script_notes(script: &Script, shown: &str, notes: &mut Vec<String>) {
    if let Some(r) = &script.rotation_deg {
        notes.push(frame::rotation_note(shown, r));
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
}

fn script_layout(
    req: &ArdupilotImportRequest,
    path: &Path,
    text: &str,
    notes: &mut Vec<String>,
) -> Result<Layout, String> {
    let shown = path.display().to_string();
    let script = lua::read_script(text).map_err(|e| format!("{shown}: {e}"))?;
    let scale = script_scale(req, &script, &shown, notes)?;
    let mut yaws = Vec::new();
    for m in &script.motors {
        yaws.push(m.yaw.abs().to_q().ok_or_else(|| {
            format!(
                "{shown}: line {}: yaw factor {} is irrational: c_m must be rational",
                m.line, m.yaw
            )
        })?);
    }
    script_notes(&script, &shown, notes);
    let positions = script
        .motors
        .iter()
        .map(|m| rotorproof_airframe::Position::Cartesian {
            x: exact_q23(&(scale.clone() * m.pitch.clone())),
            y: exact_q23(&(scale.clone() * m.roll.clone())),
            z: (!m.z.is_zero()).then(|| exact_q23(&m.z)),
        })
        .collect();
    let file = path
        .file_name()
        .map_or(shown.clone(), |f| f.to_string_lossy().into_owned());
    let label = script.frame_string.clone().unwrap_or_else(|| file.clone());
    Ok(Layout {
        default_name: format!("ArduPilot script {label}"),
        source_text: format!(
            "the FRAME_CLASS 15 script {file} (frame string {}), a factor of 1 = {scale} m",
            quote(&label)
        ),
        positions,
        spins: script
            .motors
            .iter()
            .map(|m| if m.yaw.is_positive() { 'P' } else { 'N' })
            .collect(),
        orders: script.motors.iter().map(|m| m.testing_order).collect(),
        yaws,
        ignored: script.ignored,
    })
}

/// c_m per rotor: the given (or default) c_m scaled by |yaw factor| over the largest.
fn rotor_c_m(c_m: &Q, yaws: &[Q], notes: &mut Vec<String>) -> Vec<Q> {
    let largest = yaws.iter().max().cloned().unwrap_or_else(|| Q::from(1));
    if yaws.iter().any(|y| *y != largest) {
        notes.push(format!(
            "yaw factors differ in size ({}): rotor j's c_m is c_m·|yaw_j|/{} (the drag torque \
             per unit thrust ArduPilot's mixer assumes)",
            dedup_q(yaws).join(", "),
            exact_q(&largest)
        ));
    }
    yaws.iter()
        .map(|y| c_m.clone() * y.clone() / largest.clone())
        .collect()
}

/// The model's description: the source, the conventions, every decision and the defaults.
fn description(source_text: &str, notes: &[String], defaults: &[String]) -> String {
    let defaults = if defaults.is_empty() {
        String::new()
    } else {
        format!(
            " Defaults (not in ArduPilot's data): {}.",
            defaults.join("; ")
        )
    };
    let decisions: String = notes
        .iter()
        .filter(|n| !n.starts_with("default:") && !n.starts_with("conversion:"))
        .map(|n| format!(" {n}."))
        .collect();
    format!(
        "Imported by rotorproof import ardupilot: {source_text}. Rotor j = ArduPilot motor j; \
         ArduPilot's angle a clockwise from the nose is deg = -a here (x forward, y left); \
         yaw factor +1 (CCW) is P, -1 (CW) is N; testing_order is ArduPilot's.{decisions}{defaults}"
    )
}

/// Converts the table frame, or the script whose text is `script` (read by the caller
/// from the request's path), to a model file. Checks the request first ([`check`]).
pub fn import(req: &ArdupilotImportRequest, script: Option<&str>) -> Result<ImportReport, String> {
    check(req)?;
    let phys = physical(req);
    let mut notes = Vec::new();
    let layout = match &req.source {
        ArdupilotSource::Table(spec) => table_layout(req, spec, &mut notes)?,
        ArdupilotSource::Script(path) => {
            let text = script.ok_or_else(|| format!("{}: not read", path.display()))?;
            script_layout(req, path, text, &mut notes)?
        }
    };
    let c_ms = rotor_c_m(&phys.c_m, &layout.yaws, &mut notes);
    notes.extend(phys.defaults.iter().map(|d| format!("default: {d}")));
    notes.push(
        "conversion: angle a clockwise from the nose → deg = −a counter-clockwise from x_B \
         (x forward, y left); yaw factor +1 (CCW) → P, −1 (CW) → N; rotor j = ArduPilot motor j"
            .to_string(),
    );
    let (envelope, envelope_note) = envelope_of(req.envelope);
    notes.push(envelope_note);
    let model = ModelFile {
        name: req.name.clone().unwrap_or(layout.default_name),
        description: description(&layout.source_text, &notes, &phys.defaults),
        frame: Frame {
            explicit: layout.positions,
        },
        spins: layout.spins,
        c_m: PerRotor::of(&c_ms),
        f_max: req.f_max.as_ref().map(|f| PerRotor::All(exact_q(f))),
        f_min: None,
        testing_order: Some(layout.orders),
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
        .map_err(|e| format!("the imported model does not read back: {e}"))?;
    Ok(ImportReport {
        model: text,
        notes,
        ignored: layout.ignored,
    })
}

/// The rotation an imported model's description states ("rotated about z_B by 22.5°").
fn stated_rotation(description: &str) -> Option<Q> {
    let rest = description.split("rotated about z_B by ").nth(1)?;
    let deg = rest.split('°').next()?;
    Q::parse_within(deg, &rotorproof_field::NumberLimits::INPUT).ok()
}

/// What `export ardupilot` is asked, the model read.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ExportOptions {
    /// The model's x_B is this many degrees clockwise of the nose (an OCTA/X import: 22.5);
    /// the factors are then turned into ArduPilot's axes. `None`: the rotation the model's
    /// description states (written by `import ardupilot`), else 0.
    pub rotate_deg: Option<Q>,
    /// How the notes name the options.
    pub names: OptionNames,
}

/// The motors of `airframe` as the script writes them, and what the export decided.
fn export_rotors(airframe: &Airframe, shown: &str, notes: &mut Vec<String>) -> Vec<ExportRotor> {
    let n = airframe.rotors.len();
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
    airframe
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
        .collect()
}

/// What the script does not hold of the model.
fn export_limits(airframe: &Airframe, shown: &str, notes: &mut Vec<String>) {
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
}

/// The rotation turned back: the request's, else the one the description states.
fn export_rotation(
    airframe: &Airframe,
    o: &ExportOptions,
    shown: &str,
    notes: &mut Vec<String>,
) -> Result<Option<Q>, String> {
    if let Some(r) = &o.rotate_deg
        && r.clone().abs() >= Q::from(360)
    {
        return Err(format!("rotate_deg: {r} is not in (-360, 360) degrees"));
    }
    let rotation = match &o.rotate_deg {
        Some(r) => Some(r.clone()),
        None => stated_rotation(&airframe.description).inspect(|r| {
            notes.push(format!(
                "{shown}: its description says the frame was rotated about z_B by {}° at import: \
                 the factors are turned back into ArduPilot's axes (nose forward; {} 0 \
                 writes the model's axes)",
                exact_q(r),
                o.names.of("rotate_deg")
            ));
        }),
    };
    Ok(rotation.filter(|r| !r.is_zero()))
}

/// The FRAME_CLASS 15 script of `airframe` (cited as `shown`).
pub fn export(
    airframe: &Airframe,
    shown: &str,
    o: &ExportOptions,
) -> Result<ArdupilotExportReport, String> {
    if let Some(i) = airframe
        .rotors
        .iter()
        .position(|r| !(r.thrust_dir[0].is_zero() && r.thrust_dir[1].is_zero()))
    {
        // A tilted rotor's thrust has a horizontal part the matrix cannot hold.
        return Err(format!(
            "{shown}: rotor {} is tilted: ArduPilot's motor matrix has no thrust direction",
            i + 1
        ));
    }
    let mut notes = Vec::new();
    let rotors = export_rotors(airframe, shown, &mut notes);
    export_limits(airframe, shown, &mut notes);
    let (s, radius) = lua::scale(&rotors);
    notes.push(format!(
        "factors are positions divided by s = {s} m ({}); ArduPilot normalises each axis",
        if radius {
            "the largest rotor distance"
        } else {
            "the largest |x| or |y|"
        }
    ));
    let rotation = export_rotation(airframe, o, shown, &mut notes)?;
    Ok(ArdupilotExportReport {
        script: lua::write_script(&airframe.name, &rotors, rotation.as_ref()),
        notes,
    })
}

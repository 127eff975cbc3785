//! `CLASS/TYPE` → a table entry → exact rotor positions in rotorproof's body frame.

use crate::Error;
use crate::table::{CLASS_NUMBERS, CLASSES, FrameClass, FrameDef, MotorDef, TYPE_NUMBERS, Yaw};
use rotorproof_field::trig::multiple_of_15;
use rotorproof_field::{Field, NumberLimits, OrderedField, Q, quote};

/// A table entry found by [`lookup`].
#[derive(Clone, Copy, Debug)]
pub struct Found {
    pub class: &'static FrameClass,
    pub frame: &'static FrameDef,
    /// The FRAME_TYPE asked for (canonical name); differs from the entry's names only
    /// for Y6's `default:` layout.
    pub type_name: &'static str,
}

impl Found {
    /// "OCTAQUAD/X".
    pub fn label(&self) -> String {
        format!("{}/{}", self.class.name, self.type_name)
    }
}

/// A name or a number from a table of (name, number), case-insensitive.
fn by_name_or_number(text: &str, table: &[(&'static str, u8)]) -> Option<(&'static str, u8)> {
    let t = text.trim();
    if let Ok(n) = t.parse::<u8>() {
        return table.iter().copied().find(|&(_, k)| k == n);
    }
    table
        .iter()
        .copied()
        .find(|(name, _)| name.eq_ignore_ascii_case(t))
}

fn names(types: &[&str]) -> String {
    types
        .iter()
        .map(|t| {
            let n = TYPE_NUMBERS
                .iter()
                .find(|(name, _)| name == t)
                .map_or(0, |&(_, n)| n);
            format!("{t}={n}")
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The types a class supports, for error messages: "PLUS (0), X (1), …".
pub fn valid_types(class: &FrameClass) -> String {
    let mut types: Vec<&str> = class
        .frames
        .iter()
        .flat_map(|f| f.types.iter().copied())
        .collect();
    types.sort_by_key(|t| TYPE_NUMBERS.iter().position(|(n, _)| n == t));
    let listed = names(&types);
    if class.frames.iter().any(|f| f.types.is_empty()) {
        format!(
            "{listed}; any other type: ArduPilot's default {} layout",
            class.name
        )
    } else {
        listed
    }
}

/// `OCTAQUAD/X`, `4/1`, `octaquad/x`: a class and a type, by name or number.
pub fn lookup(spec: &str) -> Result<Found, Error> {
    let classes = || {
        CLASSES
            .iter()
            .map(|c| format!("{}={}", c.name, c.number))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let Some((class_text, type_text)) = spec.split_once('/') else {
        return Err(Error(format!(
            "{} is not CLASS/TYPE (e.g. OCTAQUAD/X or 4/1; classes: {})",
            quote(spec),
            classes()
        )));
    };
    let Some((class_name, _)) = by_name_or_number(class_text, CLASS_NUMBERS) else {
        return Err(Error(format!(
            "{} is not an ArduPilot FRAME_CLASS (classes with a motor matrix: {})",
            quote(class_text),
            classes()
        )));
    };
    let Some(class) = CLASSES.iter().find(|c| c.name == class_name) else {
        return Err(Error(format!(
            "FRAME_CLASS {class_name} has no motor matrix in AP_MotorsMatrix (classes: {})",
            classes()
        )));
    };
    let Some((type_name, _)) = by_name_or_number(type_text, TYPE_NUMBERS) else {
        return Err(Error(format!(
            "{} is not an ArduPilot FRAME_TYPE ({} supports {})",
            quote(type_text),
            class.name,
            valid_types(class)
        )));
    };
    let frame = class
        .frames
        .iter()
        .find(|f| f.types.contains(&type_name))
        .or_else(|| class.frames.iter().find(|f| f.types.is_empty()));
    match frame {
        Some(frame) => Ok(Found {
            class,
            frame,
            type_name,
        }),
        None => Err(Error(format!(
            "{}/{type_name} is not a frame ArduPilot supports ({} supports {})",
            class.name,
            class.name,
            valid_types(class)
        ))),
    }
}

/// Where one rotor is, exactly.
#[derive(Clone, Debug, PartialEq)]
pub enum Position {
    /// `{"r": arm, "deg": deg}`: deg counter-clockwise from x_B, a multiple of 15.
    Polar { r: Q, deg: i64 },
    /// `{"x", "y"}`: x forward, y left (m).
    Cartesian { x: Q, y: Q },
}

/// One ArduPilot motor in rotorproof's body frame (x forward, y left, z up).
#[derive(Clone, Debug, PartialEq)]
pub struct Motor {
    /// ArduPilot's motor number, from 1 (the source's array index + 1).
    pub number: usize,
    pub position: Position,
    /// Counter-clockwise seen from above (rotorproof's P); else clockwise (N).
    pub ccw: bool,
    /// |yaw factor| (> 0): 1 but for the V frames' 0.7981; the importer scales the
    /// rotor's c_m by it relative to the largest.
    pub yaw: Q,
    pub testing_order: usize,
}

/// An imported frame: rotors in motor-number order and what the conversion did.
#[derive(Clone, Debug, PartialEq)]
pub struct Geometry {
    pub motors: Vec<Motor>,
    /// When the arm angles are not multiples of 15° but their differences are: the angle
    /// (clockwise from the nose, degrees) of motor 1's arm, which became x_B.
    pub rotation_deg: Option<Q>,
    /// One sentence per decision (rotation, raw factors, Y6 arm angles, coaxial pairs).
    pub notes: Vec<String>,
}

fn exact(text: &str, what: &str) -> Result<Q, Error> {
    Q::parse_within(text, &NumberLimits::INPUT).map_err(|e| Error(format!("{what}: {e}")))
}

/// (counter-clockwise, |yaw factor|); a zero factor (no yaw torque) is refused by name.
fn spin(label: &str, number: usize, yaw: Yaw) -> Result<(bool, Q), Error> {
    match yaw {
        Yaw::Ccw => Ok((true, Q::from(1))),
        Yaw::Cw => Ok((false, Q::from(1))),
        Yaw::Factor(t) => {
            let q = exact(t, "yaw factor")?;
            if q.is_zero() {
                return Err(Error(format!(
                    "{label}: motor {number} has yaw factor 0 (no differential torque for yaw): \
                     rotorproof's rotors all produce drag torque (c_m > 0)"
                )));
            }
            Ok((q.is_positive(), q.abs()))
        }
    }
}

/// The exact geometry of a table entry with arm length `arm` (m, > 0).
pub fn geometry(found: &Found, arm: &Q) -> Result<Geometry, Error> {
    let label = found.label();
    let defs = found.frame.motors;
    let mut notes = Vec::new();
    if defs.iter().any(|d| matches!(d, MotorDef::RollPitch { .. })) {
        return Err(Error(format!(
            "{label}: roll and pitch angles differ per motor (a V-tail with tilted rear \
             motors): write its tilted rotors in a model file"
        )));
    }
    let spins: Vec<(bool, Q)> = defs
        .iter()
        .enumerate()
        .map(|(i, d)| spin(&label, i + 1, d.yaw()))
        .collect::<Result<_, _>>()?;
    let order = |i: usize| usize::from(defs[i].testing_order());
    // Angles clockwise from the nose, when the entry has them.
    let angles: Option<Vec<Q>> = match found.frame.arm_angles {
        Some(arms) => {
            notes.push(format!(
                "{label}: ArduPilot gives raw roll/pitch factors; they are the factors of arms at \
                 {}° (clockwise from the nose) with each axis scaled, and normalise_rpy_factors() \
                 makes the two identical, so the real arm angles are imported",
                dedup(arms).join("°, ")
            ));
            Some(
                arms.iter()
                    .map(|t| exact(t, "arm angle"))
                    .collect::<Result<_, _>>()?,
            )
        }
        None => match defs[0] {
            MotorDef::Angle { .. } => Some(
                defs.iter()
                    .map(|d| match d {
                        MotorDef::Angle { deg, .. } => exact(deg, "angle"),
                        _ => Err(Error(format!("{label}: mixed motor definitions"))),
                    })
                    .collect::<Result<_, _>>()?,
            ),
            MotorDef::RollPitch { .. } | MotorDef::Raw { .. } => None,
        },
    };
    let motors = match angles {
        Some(angles) => {
            let (degs, rotation) = exact_angles(found, &angles)?;
            if let Some(r) = &rotation {
                notes.push(rotation_note(&label, r));
            }
            let motors = (0..defs.len())
                .map(|i| Motor {
                    number: i + 1,
                    position: Position::Polar {
                        r: arm.clone(),
                        deg: degs[i],
                    },
                    ccw: spins[i].0,
                    yaw: spins[i].1.clone(),
                    testing_order: order(i),
                })
                .collect();
            return finish(&label, motors, rotation, notes);
        }
        None => {
            notes.push(format!(
                "{label}: ArduPilot gives raw roll/pitch factors, not arm angles: rotor j is at \
                 arm × (pitch_j, roll_j) (x forward, y left), the true geometry up to a positive \
                 scaling of each axis; counts and thrust-to-weight thresholds do not change under \
                 such a scaling, the ACAI and K_p values do"
            ));
            defs.iter()
                .enumerate()
                .map(|(i, d)| {
                    let MotorDef::Raw { roll, pitch, .. } = d else {
                        return Err(Error(format!("{label}: mixed motor definitions")));
                    };
                    Ok(Motor {
                        number: i + 1,
                        position: Position::Cartesian {
                            x: arm.clone() * exact(pitch, "pitch factor")?,
                            y: arm.clone() * exact(roll, "roll factor")?,
                        },
                        ccw: spins[i].0,
                        yaw: spins[i].1.clone(),
                        testing_order: order(i),
                    })
                })
                .collect::<Result<Vec<_>, _>>()?
        }
    };
    finish(&label, motors, None, notes)
}

fn dedup(items: &[&'static str]) -> Vec<&'static str> {
    let mut out: Vec<&str> = Vec::new();
    for i in items {
        if !out.contains(i) {
            out.push(i);
        }
    }
    out
}

/// The note (and model description) of a rotated frame: what changes, what does not.
pub fn rotation_note(label: &str, rotation: &Q) -> String {
    format!(
        "{label}: the arm angles (motor 1 at {r}° clockwise from the nose) are not multiples \
         of 15°, so not exact in Q(√2,√3), but their differences are: the frame is rotated about \
         z_B by {r}°, x_B points along motor 1's arm ({r}° clockwise from the nose). This \
         changes the axes of the roll/pitch rows of C_a, of K_p, of the distributor and of any \
         generated controller (all in the rotated axes); it does not change compensability, the \
         counts, the thrust-to-weight thresholds or the ACAI (a rotation about z_B maps the \
         attainable set onto itself with the hover wrench fixed)",
        r = rotation.to_decimal_string()
    )
}

/// Degrees counter-clockwise (multiples of 15) for clockwise angles `a`, rotating the
/// frame by motor 1's angle when that makes every angle exact.
fn exact_angles(found: &Found, angles: &[Q]) -> Result<(Vec<i64>, Option<Q>), Error> {
    let ccw_15 = |a: &Q| multiple_of_15(&-a.clone()).map(|k| k * 15);
    if let Some(d) = angles.iter().map(ccw_15).collect::<Option<Vec<i64>>>() {
        return Ok((d.into_iter().map(normalize).collect(), None));
    }
    let first = angles[0].clone();
    let rotated: Option<Vec<i64>> = angles
        .iter()
        .map(|a| ccw_15(&(a.clone() - first.clone())))
        .collect();
    if let Some(d) = rotated {
        return Ok((d.into_iter().map(normalize).collect(), Some(first)));
    }
    let label = found.label();
    if found.class.name == "DECA" {
        return Err(Error(format!(
            "{label}: arm angles of 36° need √5, which is not in Q(√2,√3)"
        )));
    }
    Err(Error(format!(
        "{label}: the arm angles differ by amounts that are not multiples of 15°, so no \
         rotation makes them exact in Q(√2,√3)"
    )))
}

/// An angle in (−180, 180].
fn normalize(deg: i64) -> i64 {
    let d = deg.rem_euclid(360);
    if d > 180 { d - 360 } else { d }
}

fn finish(
    label: &str,
    motors: Vec<Motor>,
    rotation_deg: Option<Q>,
    mut notes: Vec<String>,
) -> Result<Geometry, Error> {
    let mut pairs = Vec::new();
    for i in 0..motors.len() {
        for j in i + 1..motors.len() {
            if motors[i].position == motors[j].position {
                pairs.push(format!("{}+{}", motors[i].number, motors[j].number));
            }
        }
    }
    if !pairs.is_empty() {
        notes.push(format!(
            "{label}: coaxial pairs {} share a position; ArduPilot stores no height, so both \
             rotors of a pair are written at z = 0 (for untilted rotors z enters the wrench only \
             through the moment arm of a tilted thrust, so the 4-DOF analysis does not depend on it)",
            pairs.join(", ")
        ));
    }
    Ok(Geometry {
        motors,
        rotation_deg,
        notes,
    })
}

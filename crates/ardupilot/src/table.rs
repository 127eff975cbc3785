//! ArduPilot's multirotor frame table, transcribed as data.
//!
//! Source: ArduPilot/ardupilot, `libraries/AP_Motors/AP_MotorsMatrix.cpp` at commit
//! 0189a4b1937118d69c43b8d171f93d28b6681e8f (the `setup_*_matrix` functions: every
//! `MotorDef` / `MotorDefRaw` array and `add_motor` call of QUAD, HEXA, OCTA, OCTAQUAD,
//! DODECAHEXA, Y6 and DECA), and the `motor_frame_class` / `motor_frame_type` enums of
//! `libraries/AP_Motors/AP_Motors_Class.h` (the version that has `MOTOR_FRAME_TYPE_Y4 = 19`
//! and `MOTOR_FRAME_DYNAMIC_SCRIPTING_MATRIX = 17`). Nothing here is computed: each row is
//! what the source writes, in its order (motor number = position in the array, from 1).
//!
//! ArduPilot's conventions: an angle is measured clockwise from the nose, seen from above
//! (`add_motor` turns it into the raw factors roll = cos(angle + 90°), pitch = cos(angle));
//! the yaw factor is −1 for a clockwise propeller (`AP_MOTORS_MATRIX_YAW_FACTOR_CW`) and +1
//! for a counter-clockwise one (`..._CCW`); the testing order is the order of the motor test.

/// How the source defines one motor.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MotorDef {
    /// `add_motor(num, angle, yaw, order)`: one angle for roll and pitch (decimal text).
    Angle {
        deg: &'static str,
        yaw: Yaw,
        order: u8,
    },
    /// `add_motor(num, roll_deg, pitch_deg, yaw, order)`: different roll and pitch angles
    /// (the V-tail quads).
    RollPitch {
        roll_deg: &'static str,
        pitch_deg: &'static str,
        yaw: Yaw,
        order: u8,
    },
    /// `add_motor_raw(num, roll, pitch, yaw, order)`: raw factors (decimal text).
    Raw {
        roll: &'static str,
        pitch: &'static str,
        yaw: Yaw,
        order: u8,
    },
}

impl MotorDef {
    pub fn yaw(&self) -> Yaw {
        match *self {
            MotorDef::Angle { yaw, .. }
            | MotorDef::RollPitch { yaw, .. }
            | MotorDef::Raw { yaw, .. } => yaw,
        }
    }

    pub fn testing_order(&self) -> u8 {
        match *self {
            MotorDef::Angle { order, .. }
            | MotorDef::RollPitch { order, .. }
            | MotorDef::Raw { order, .. } => order,
        }
    }
}

/// A yaw factor as the source writes it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Yaw {
    /// `AP_MOTORS_MATRIX_YAW_FACTOR_CW` = −1.
    Cw,
    /// `AP_MOTORS_MATRIX_YAW_FACTOR_CCW` = +1.
    Ccw,
    /// A literal factor (decimal text), e.g. the V frames' 0.7981 or the NYT frames' 0.
    Factor(&'static str),
}

/// Which ArduPilot builds have a frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Builds {
    All,
    /// `#if APM_BUILD_TYPE(APM_BUILD_ArduPlane)`: QuadPlane only.
    PlaneOnly,
}

/// One FRAME_TYPE of a FRAME_CLASS.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FrameDef {
    /// The FRAME_TYPE names it answers to (`X`; DECA's table serves `X` and `CW_X`); the
    /// empty list marks Y6's `default:` case, used for every other FRAME_TYPE.
    pub types: &'static [&'static str],
    /// `_frame_type_string` as the source sets it ("X_REV" for BF_X_REV).
    pub type_string: &'static str,
    pub builds: Builds,
    pub motors: &'static [MotorDef],
    /// For raw-factor frames whose factors are a per-axis scaling of arms at equal
    /// angles: those angles (clockwise from the nose, per motor). Only Y6: its raw
    /// (±1, 0.5), (0, −1) are the factors of arms at ±60° and 180° with the roll axis
    /// scaled by 2/√3, and `normalise_rpy_factors()` (each axis scaled to ±0.5) makes
    /// the two identical (tests/table.rs checks this on every Y6 entry).
    pub arm_angles: Option<&'static [&'static str]>,
}

/// One FRAME_CLASS and its frame types.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FrameClass {
    pub name: &'static str,
    pub number: u8,
    pub frames: &'static [FrameDef],
}

/// `motor_frame_class` (AP_Motors_Class.h): every class, also those without a matrix.
pub const CLASS_NUMBERS: &[(&str, u8)] = &[
    ("UNDEFINED", 0),
    ("QUAD", 1),
    ("HEXA", 2),
    ("OCTA", 3),
    ("OCTAQUAD", 4),
    ("Y6", 5),
    ("HELI", 6),
    ("TRI", 7),
    ("SINGLE", 8),
    ("COAX", 9),
    ("TAILSITTER", 10),
    ("HELI_DUAL", 11),
    ("DODECAHEXA", 12),
    ("HELI_QUAD", 13),
    ("DECA", 14),
    ("SCRIPTING_MATRIX", 15),
    ("6DOF_SCRIPTING", 16),
    ("DYNAMIC_SCRIPTING_MATRIX", 17),
];

/// `motor_frame_type` (AP_Motors_Class.h).
pub const TYPE_NUMBERS: &[(&str, u8)] = &[
    ("PLUS", 0),
    ("X", 1),
    ("V", 2),
    ("H", 3),
    ("VTAIL", 4),
    ("ATAIL", 5),
    ("PLUSREV", 6),
    ("Y6B", 10),
    ("Y6F", 11),
    ("BF_X", 12),
    ("DJI_X", 13),
    ("CW_X", 14),
    ("I", 15),
    ("NYT_PLUS", 16),
    ("NYT_X", 17),
    ("BF_X_REV", 18),
    ("Y4", 19),
];

use Builds::{All, PlaneOnly};
use Yaw::{Ccw, Cw, Factor};

const fn a(deg: &'static str, yaw: Yaw, order: u8) -> MotorDef {
    MotorDef::Angle { deg, yaw, order }
}

const fn raw(roll: &'static str, pitch: &'static str, yaw: Yaw, order: u8) -> MotorDef {
    MotorDef::Raw {
        roll,
        pitch,
        yaw,
        order,
    }
}

const fn rp(roll_deg: &'static str, pitch_deg: &'static str, yaw: Yaw, order: u8) -> MotorDef {
    MotorDef::RollPitch {
        roll_deg,
        pitch_deg,
        yaw,
        order,
    }
}

const fn frame(types: &'static [&'static str], motors: &'static [MotorDef]) -> FrameDef {
    FrameDef {
        types,
        type_string: match types.first() {
            Some(t) => t,
            None => "default",
        },
        builds: All,
        motors,
        arm_angles: None,
    }
}

const QUAD: &[FrameDef] = &[
    frame(
        &["PLUS"],
        &[
            a("90", Ccw, 2),
            a("-90", Ccw, 4),
            a("0", Cw, 1),
            a("180", Cw, 3),
        ],
    ),
    frame(
        &["X"],
        &[
            a("45", Ccw, 1),
            a("-135", Ccw, 3),
            a("-45", Cw, 4),
            a("135", Cw, 2),
        ],
    ),
    FrameDef {
        builds: PlaneOnly,
        ..frame(
            &["NYT_PLUS"],
            &[
                a("90", Factor("0"), 2),
                a("-90", Factor("0"), 4),
                a("0", Factor("0"), 1),
                a("180", Factor("0"), 3),
            ],
        )
    },
    FrameDef {
        builds: PlaneOnly,
        ..frame(
            &["NYT_X"],
            &[
                a("45", Factor("0"), 1),
                a("-135", Factor("0"), 3),
                a("-45", Factor("0"), 4),
                a("135", Factor("0"), 2),
            ],
        )
    },
    frame(
        &["BF_X"],
        &[
            a("135", Cw, 2),
            a("45", Ccw, 1),
            a("-135", Ccw, 3),
            a("-45", Cw, 4),
        ],
    ),
    FrameDef {
        type_string: "X_REV",
        ..frame(
            &["BF_X_REV"],
            &[
                a("135", Ccw, 2),
                a("45", Cw, 1),
                a("-135", Cw, 3),
                a("-45", Ccw, 4),
            ],
        )
    },
    frame(
        &["DJI_X"],
        &[
            a("45", Ccw, 1),
            a("-45", Cw, 4),
            a("-135", Ccw, 3),
            a("135", Cw, 2),
        ],
    ),
    frame(
        &["CW_X"],
        &[
            a("45", Ccw, 1),
            a("135", Cw, 2),
            a("-135", Ccw, 3),
            a("-45", Cw, 4),
        ],
    ),
    frame(
        &["V"],
        &[
            a("45", Factor("0.7981"), 1),
            a("-135", Factor("1.0000"), 3),
            a("-45", Factor("-0.7981"), 4),
            a("135", Factor("-1.0000"), 2),
        ],
    ),
    frame(
        &["H"],
        &[
            a("45", Cw, 1),
            a("-135", Cw, 3),
            a("-45", Ccw, 4),
            a("135", Ccw, 2),
        ],
    ),
    frame(
        &["VTAIL"],
        &[
            rp("60", "60", Factor("0"), 1),
            rp("0", "-160", Cw, 3),
            rp("-60", "-60", Factor("0"), 4),
            rp("0", "160", Ccw, 2),
        ],
    ),
    frame(
        &["ATAIL"],
        &[
            rp("60", "60", Factor("0"), 1),
            rp("0", "-160", Ccw, 3),
            rp("-60", "-60", Factor("0"), 4),
            rp("0", "160", Cw, 2),
        ],
    ),
    frame(
        &["PLUSREV"],
        &[
            a("90", Cw, 2),
            a("-90", Cw, 4),
            a("0", Ccw, 1),
            a("180", Ccw, 3),
        ],
    ),
    frame(
        &["Y4"],
        &[
            raw("-1.0", "1.000", Ccw, 1),
            raw("0.0", "-1.000", Cw, 2),
            raw("0.0", "-1.000", Ccw, 3),
            raw("1.0", "1.000", Cw, 4),
        ],
    ),
];

const HEXA: &[FrameDef] = &[
    frame(
        &["PLUS"],
        &[
            a("0", Cw, 1),
            a("180", Ccw, 4),
            a("-120", Cw, 5),
            a("60", Ccw, 2),
            a("-60", Ccw, 6),
            a("120", Cw, 3),
        ],
    ),
    frame(
        &["X"],
        &[
            a("90", Cw, 2),
            a("-90", Ccw, 5),
            a("-30", Cw, 6),
            a("150", Ccw, 3),
            a("30", Ccw, 1),
            a("-150", Cw, 4),
        ],
    ),
    frame(
        &["H"],
        &[
            raw("-1.0", "0.0", Cw, 2),
            raw("1.0", "0.0", Ccw, 5),
            raw("1.0", "1.0", Cw, 6),
            raw("-1.0", "-1.0", Ccw, 3),
            raw("-1.0", "1.0", Ccw, 1),
            raw("1.0", "-1.0", Cw, 4),
        ],
    ),
    frame(
        &["DJI_X"],
        &[
            a("30", Ccw, 1),
            a("-30", Cw, 6),
            a("-90", Ccw, 5),
            a("-150", Cw, 4),
            a("150", Ccw, 3),
            a("90", Cw, 2),
        ],
    ),
    frame(
        &["CW_X"],
        &[
            a("30", Ccw, 1),
            a("90", Cw, 2),
            a("150", Ccw, 3),
            a("-150", Cw, 4),
            a("-90", Ccw, 5),
            a("-30", Cw, 6),
        ],
    ),
];

const OCTA: &[FrameDef] = &[
    frame(
        &["PLUS"],
        &[
            a("0", Cw, 1),
            a("180", Cw, 5),
            a("45", Ccw, 2),
            a("135", Ccw, 4),
            a("-45", Ccw, 8),
            a("-135", Ccw, 6),
            a("-90", Cw, 7),
            a("90", Cw, 3),
        ],
    ),
    frame(
        &["X"],
        &[
            a("22.5", Cw, 1),
            a("-157.5", Cw, 5),
            a("67.5", Ccw, 2),
            a("157.5", Ccw, 4),
            a("-22.5", Ccw, 8),
            a("-112.5", Ccw, 6),
            a("-67.5", Cw, 7),
            a("112.5", Cw, 3),
        ],
    ),
    frame(
        &["V"],
        &[
            raw("0.83", "0.34", Cw, 7),
            raw("-0.67", "-0.32", Cw, 3),
            raw("0.67", "-0.32", Ccw, 6),
            raw("-0.50", "-1.00", Ccw, 4),
            raw("1.00", "1.00", Ccw, 8),
            raw("-0.83", "0.34", Ccw, 2),
            raw("-1.00", "1.00", Cw, 1),
            raw("0.50", "-1.00", Cw, 5),
        ],
    ),
    frame(
        &["H"],
        &[
            raw("-1.0", "1.0", Cw, 1),
            raw("1.0", "-1.0", Cw, 5),
            raw("-1.0", "0.333", Ccw, 2),
            raw("-1.0", "-1.0", Ccw, 4),
            raw("1.0", "1.0", Ccw, 8),
            raw("1.0", "-0.333", Ccw, 6),
            raw("1.0", "0.333", Cw, 7),
            raw("-1.0", "-0.333", Cw, 3),
        ],
    ),
    frame(
        &["I"],
        &[
            raw("0.333", "-1.0", Cw, 5),
            raw("-0.333", "1.0", Cw, 1),
            raw("1.0", "-1.0", Ccw, 6),
            raw("0.333", "1.0", Ccw, 8),
            raw("-0.333", "-1.0", Ccw, 4),
            raw("-1.0", "1.0", Ccw, 2),
            raw("-1.0", "-1.0", Cw, 3),
            raw("1.0", "1.0", Cw, 7),
        ],
    ),
    frame(
        &["DJI_X"],
        &[
            a("22.5", Ccw, 1),
            a("-22.5", Cw, 8),
            a("-67.5", Ccw, 7),
            a("-112.5", Cw, 6),
            a("-157.5", Ccw, 5),
            a("157.5", Cw, 4),
            a("112.5", Ccw, 3),
            a("67.5", Cw, 2),
        ],
    ),
    frame(
        &["CW_X"],
        &[
            a("22.5", Ccw, 1),
            a("67.5", Cw, 2),
            a("112.5", Ccw, 3),
            a("157.5", Cw, 4),
            a("-157.5", Ccw, 5),
            a("-112.5", Cw, 6),
            a("-67.5", Ccw, 7),
            a("-22.5", Cw, 8),
        ],
    ),
];

const OCTAQUAD: &[FrameDef] = &[
    frame(
        &["PLUS"],
        &[
            a("0", Ccw, 1),
            a("-90", Cw, 7),
            a("180", Ccw, 5),
            a("90", Cw, 3),
            a("-90", Ccw, 8),
            a("0", Cw, 2),
            a("90", Ccw, 4),
            a("180", Cw, 6),
        ],
    ),
    frame(
        &["X"],
        &[
            a("45", Ccw, 1),
            a("-45", Cw, 7),
            a("-135", Ccw, 5),
            a("135", Cw, 3),
            a("-45", Ccw, 8),
            a("45", Cw, 2),
            a("135", Ccw, 4),
            a("-135", Cw, 6),
        ],
    ),
    frame(
        &["V"],
        &[
            a("45", Factor("0.7981"), 1),
            a("-45", Factor("-0.7981"), 7),
            a("-135", Factor("1.0000"), 5),
            a("135", Factor("-1.0000"), 3),
            a("-45", Factor("0.7981"), 8),
            a("45", Factor("-0.7981"), 2),
            a("135", Factor("1.0000"), 4),
            a("-135", Factor("-1.0000"), 6),
        ],
    ),
    frame(
        &["H"],
        &[
            a("45", Cw, 1),
            a("-45", Ccw, 7),
            a("-135", Cw, 5),
            a("135", Ccw, 3),
            a("-45", Cw, 8),
            a("45", Ccw, 2),
            a("135", Cw, 4),
            a("-135", Ccw, 6),
        ],
    ),
    frame(
        &["CW_X"],
        &[
            a("45", Ccw, 1),
            a("45", Cw, 2),
            a("135", Cw, 3),
            a("135", Ccw, 4),
            a("-135", Ccw, 5),
            a("-135", Cw, 6),
            a("-45", Cw, 7),
            a("-45", Ccw, 8),
        ],
    ),
    frame(
        &["BF_X"],
        &[
            a("135", Cw, 3),
            a("45", Ccw, 1),
            a("-135", Ccw, 5),
            a("-45", Cw, 7),
            a("135", Ccw, 4),
            a("45", Cw, 2),
            a("-135", Cw, 6),
            a("-45", Ccw, 8),
        ],
    ),
    FrameDef {
        type_string: "X_REV",
        ..frame(
            &["BF_X_REV"],
            &[
                a("135", Ccw, 3),
                a("45", Cw, 1),
                a("-135", Cw, 5),
                a("-45", Ccw, 7),
                a("135", Cw, 4),
                a("45", Ccw, 2),
                a("-135", Ccw, 6),
                a("-45", Cw, 8),
            ],
        )
    },
];

const DODECAHEXA: &[FrameDef] = &[
    frame(
        &["PLUS"],
        &[
            a("0", Ccw, 1),
            a("0", Cw, 2),
            a("60", Cw, 3),
            a("60", Ccw, 4),
            a("120", Ccw, 5),
            a("120", Cw, 6),
            a("180", Cw, 7),
            a("180", Ccw, 8),
            a("-120", Ccw, 9),
            a("-120", Cw, 10),
            a("-60", Cw, 11),
            a("-60", Ccw, 12),
        ],
    ),
    frame(
        &["X"],
        &[
            a("30", Ccw, 1),
            a("30", Cw, 2),
            a("90", Cw, 3),
            a("90", Ccw, 4),
            a("150", Ccw, 5),
            a("150", Cw, 6),
            a("-150", Cw, 7),
            a("-150", Ccw, 8),
            a("-90", Ccw, 9),
            a("-90", Cw, 10),
            a("-30", Cw, 11),
            a("-30", Ccw, 12),
        ],
    ),
];

/// Y6's three arms, clockwise from the nose, for the raw factors (−1, ·), (0, ·), (1, ·).
const Y6_ARMS_B: &[&str] = &["60", "60", "180", "180", "-60", "-60"];
const Y6_ARMS_F: &[&str] = &["180", "60", "-60", "180", "60", "-60"];
const Y6_ARMS_DEFAULT: &[&str] = &["60", "-60", "-60", "180", "60", "180"];

const Y6: &[FrameDef] = &[
    FrameDef {
        arm_angles: Some(Y6_ARMS_B),
        ..frame(
            &["Y6B"],
            &[
                raw("-1.0", "0.500", Cw, 1),
                raw("-1.0", "0.500", Ccw, 2),
                raw("0.0", "-1.000", Cw, 3),
                raw("0.0", "-1.000", Ccw, 4),
                raw("1.0", "0.500", Cw, 5),
                raw("1.0", "0.500", Ccw, 6),
            ],
        )
    },
    FrameDef {
        arm_angles: Some(Y6_ARMS_F),
        ..frame(
            &["Y6F"],
            &[
                raw("0.0", "-1.000", Ccw, 3),
                raw("-1.0", "0.500", Ccw, 1),
                raw("1.0", "0.500", Ccw, 5),
                raw("0.0", "-1.000", Cw, 4),
                raw("-1.0", "0.500", Cw, 2),
                raw("1.0", "0.500", Cw, 6),
            ],
        )
    },
    FrameDef {
        arm_angles: Some(Y6_ARMS_DEFAULT),
        ..frame(
            &[],
            &[
                raw("-1.0", "0.666", Ccw, 2),
                raw("1.0", "0.666", Cw, 5),
                raw("1.0", "0.666", Ccw, 6),
                raw("0.0", "-1.333", Cw, 4),
                raw("-1.0", "0.666", Cw, 1),
                raw("0.0", "-1.333", Ccw, 3),
            ],
        )
    },
];

const DECA: &[FrameDef] = &[
    frame(
        &["PLUS"],
        &[
            a("0", Ccw, 1),
            a("36", Cw, 2),
            a("72", Ccw, 3),
            a("108", Cw, 4),
            a("144", Ccw, 5),
            a("180", Cw, 6),
            a("-144", Ccw, 7),
            a("-108", Cw, 8),
            a("-72", Ccw, 9),
            a("-36", Cw, 10),
        ],
    ),
    FrameDef {
        type_string: "X/CW_X",
        ..frame(
            &["X", "CW_X"],
            &[
                a("18", Ccw, 1),
                a("54", Cw, 2),
                a("90", Ccw, 3),
                a("126", Cw, 4),
                a("162", Ccw, 5),
                a("-162", Cw, 6),
                a("-126", Ccw, 7),
                a("-90", Cw, 8),
                a("-54", Ccw, 9),
                a("-18", Cw, 10),
            ],
        )
    },
];

/// Every FRAME_CLASS with a motor matrix, in the order of `setup_motors`.
pub const CLASSES: &[FrameClass] = &[
    FrameClass {
        name: "QUAD",
        number: 1,
        frames: QUAD,
    },
    FrameClass {
        name: "HEXA",
        number: 2,
        frames: HEXA,
    },
    FrameClass {
        name: "OCTA",
        number: 3,
        frames: OCTA,
    },
    FrameClass {
        name: "OCTAQUAD",
        number: 4,
        frames: OCTAQUAD,
    },
    FrameClass {
        name: "DODECAHEXA",
        number: 12,
        frames: DODECAHEXA,
    },
    FrameClass {
        name: "Y6",
        number: 5,
        frames: Y6,
    },
    FrameClass {
        name: "DECA",
        number: 14,
        frames: DECA,
    },
];

//! PX4 airframes in and out: this crate reads a PX4 airframe script
//! (`ROMFS/px4fmu_common/init.d/airframes/NNNN_name`: `param set-default NAME VALUE` or
//! `param set NAME VALUE` lines and `# @name` metadata) or a QGroundControl `.params` file
//! (tab-separated `VEHICLE COMPONENT NAME VALUE TYPE`, `#` comments), detects which, and turns
//! PX4's control-allocation geometry (`CA_AIRFRAME`, `CA_ROTOR_COUNT`,
//! `CA_ROTORi_PX/PY/PZ/AX/AY/AZ/CT/KM`, src/modules/control_allocator/module.yaml) into exact
//! rotors in rotorproof's body frame; and it writes such rotors back as an airframe script
//! ([`export`]).
//!
//! Invariants: every number is exact — decimal text is read with
//! [`Q::parse_within`] and [`NumberLimits::INPUT`], never through a double, and a value
//! that is not a short decimal is exported as a rounded decimal together with a full-line
//! `# rotorproof-exact NAME = VALUE` annotation that [`read`] uses only when the decimal lies
//! within its printed precision of it, so `read(export(r))` gives `r` back exactly. Frames:
//! PX4's body frame is FRD (x forward, y right, z down), rotorproof's is FLU, so
//! x = PX, y = −PY, z = −PZ; KM > 0 is a counter-clockwise rotor (P), KM < 0 clockwise (N),
//! c_m = |KM|. Absent parameters take module.yaml's defaults (AX = AY = 0, AZ = −1,
//! KM = 0.05, PZ = 0; CT is reported absent, its default being 6.5); a rotor with neither PX
//! nor PY is refused as missing. `CA_R_REV` marks rotors reversible (PX4's command range
//! [−1, 1]). A VTOL's (`CA_AIRFRAME` 2 to 4) lift rotors are those whose axis points up, the
//! others are left out with a note; `CA_AIRFRAME` 8 is read at its static axes; a float32
//! printed with float64 digits (0.05000000074505806) is read as its shortest decimal; every
//! such reading is stated in [`Px4Frame::notes`]. Input is bounded before it is read ([`MAX_FILE_BYTES`],
//! [`MAX_LINE_BYTES`], 4..=16 rotors) and every error is one line naming the file, the line
//! and the parameter ([`Px4Error`]); duplicate parameters are errors naming both lines; no
//! input panics.
//!
//! This crate deliberately knows nothing of model files, mass, inertia or drag (PX4 files do
//! not hold them), failures or printing; it reads no files (the engine hands it bytes).
//!
//! ```
//! use rotorproof_px4::{Q23, Rotation, export, read};
//!
//! let script = "param set-default CA_ROTOR_COUNT 4\n\
//!     param set-default CA_ROTOR0_PX 0.15\nparam set-default CA_ROTOR0_PY 0.15\n\
//!     param set-default CA_ROTOR1_PX -0.15\nparam set-default CA_ROTOR1_PY -0.15\n\
//!     param set-default CA_ROTOR2_PX 0.15\nparam set-default CA_ROTOR2_PY -0.15\n\
//!     param set-default CA_ROTOR2_KM -0.05\n\
//!     param set-default CA_ROTOR3_PX -0.15\nparam set-default CA_ROTOR3_PY 0.15\n\
//!     param set-default CA_ROTOR3_KM -0.05\n";
//! let frame = read(script.as_bytes(), "4001_quad_x").unwrap();
//! // FRD → FLU: PX4's rotor 0 at PY = 0.15 (right) is at y = −0.15 (left is positive).
//! assert_eq!(frame.rotors[0].y, Q23::parse("-3/20").unwrap());
//! assert_eq!(frame.rotors[2].rotation, Rotation::Clockwise);
//! assert_eq!(read(export("quad", &frame.rotors).as_bytes(), "x").unwrap().rotors, frame.rotors);
//! ```

mod export;
mod frame;
mod lines;
mod number;

pub use export::export;
pub use frame::{Px4Frame, Px4Rotor, Rotation, read};
pub use lines::Format;

pub use rotorproof_field::{NumberLimits, Q, Q23};

/// The largest input accepted (bytes): real airframe scripts are a few kB.
pub const MAX_FILE_BYTES: usize = 1 << 20;
/// The longest line accepted (bytes).
pub const MAX_LINE_BYTES: usize = 4096;
/// The fewest rotors rotorproof analyses.
pub const MIN_ROTORS: usize = 4;
/// The most rotors rotorproof analyses (PX4 itself takes at most [`PX4_ROTORS_MAX`]).
pub const MAX_ROTORS: usize = 16;
/// PX4's own limit (`NUM_ROTORS_MAX` in ActuatorEffectivenessRotors.hpp; 8 in older releases).
pub const PX4_ROTORS_MAX: usize = 12;
/// PX4's default thrust coefficient `CA_ROTORi_CT` (module.yaml).
pub const DEFAULT_CT: &str = "6.5";
/// PX4's default `CA_REV_THR_FRAC` (module.yaml): the reverse thrust fraction of the motor
/// the failure policy reverses at run time.
pub const DEFAULT_REV_THR_FRAC: &str = "0.4";
/// PX4's default moment ratio `CA_ROTORi_KM` (module.yaml): counter-clockwise.
pub const DEFAULT_KM: &str = "0.05";

/// A PX4 input that cannot be imported: one line, `FILE:LINE: PARAMETER: problem` (the line
/// and the parameter when known).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Px4Error {
    pub source: String,
    pub line: Option<usize>,
    pub param: Option<String>,
    pub problem: String,
}

impl std::fmt::Display for Px4Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.source)?;
        if let Some(l) = self.line {
            write!(f, ":{l}")?;
        }
        if let Some(p) = &self.param {
            write!(f, ": {p}")?;
        }
        write!(f, ": {}", self.problem)
    }
}

impl std::error::Error for Px4Error {}

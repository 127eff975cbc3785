//! ArduPilot frames for rotorproof: the multirotor frame table of ArduPilot's
//! `AP_MotorsMatrix` ([`table`], transcribed data with its source commit), its exact
//! conversion to rotorproof's body frame ([`frame`]: `CLASS/TYPE` by name or number →
//! rotor positions, spins and testing order), and FRAME_CLASS 15 scripts ([`lua`]: the
//! `MotorsMatrix:add_motor_raw` script `export ardupilot` writes, and a reader of such
//! scripts, ours and ArduPilot's own examples).
//!
//! Invariants: every number is exact (decimal text is read with
//! `Q::parse_within(…, NumberLimits::INPUT)`, never through a double); angles become
//! positions only when they are exact in Q(√2,√3) (multiples of 15°, possibly after one
//! stated rotation of the whole frame about z_B), otherwise the frame is refused by name
//! (DECA's 36° needs √5); conventions are converted, never guessed: ArduPilot's angle a
//! clockwise from the nose becomes `deg = −a` counter-clockwise from x_B (x forward, y left),
//! yaw factor +1 (CCW) becomes spin P and −1 (CW) spin N, motor j stays rotor j, and its
//! testing order is kept. Every error is one line ([`Error`]) naming the frame, the motor or
//! the script line. Floats appear only in the Lua literals written for ArduPilot.
//!
//! This crate deliberately knows nothing of model files, failures or the command line: the
//! engine turns a [`frame::Geometry`] or a [`lua::Script`] into a model file and a model's
//! rotors into [`lua::ExportRotor`]s.

pub mod frame;
pub mod lua;
pub mod table;

/// A one-line error naming the frame, motor or script line and the problem.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error(pub String);

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Error {}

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
//!
//! ```
//! use rotorproof_ardupilot::frame::{Position, geometry, lookup};
//! use rotorproof_field::Q;
//!
//! // FRAME_CLASS 3 / FRAME_TYPE 1: motor 1's arm is 22.5° clockwise of the nose.
//! let octa = lookup("3/1").unwrap();
//! assert_eq!(octa.label(), "OCTA/X");
//! let g = geometry(&octa, &Q::new(1, 2)).unwrap();
//! // Not exact as it stands: rotated by motor 1's angle, motor 1 lies on x_B.
//! assert_eq!(g.rotation_deg, Some(Q::new(45, 2)));
//! assert_eq!(g.motors[0].position, Position::Polar { r: Q::new(1, 2), deg: 0 });
//! assert!(!g.motors[0].ccw && g.motors[0].testing_order == 1);
//! // DECA needs √5.
//! assert!(geometry(&lookup("DECA/X").unwrap(), &Q::from(1)).is_err());
//! ```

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

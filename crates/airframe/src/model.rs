//! The validated airframe.

use rotorproof_field::{Q, Q23};
use rotorproof_matrix::Matrix;
use std::collections::BTreeMap;

pub const MIN_ROTORS: usize = 4;
pub const MAX_ROTORS: usize = 16;

/// Spin direction seen from above (z_B up).
///
/// The dissertation's letters: P = counter-clockwise (rotors 1 and 3 of the
/// quadrotor in Fig. 3.1), whose drag reaction on the body is −c_m·f about
/// z_B; N = clockwise, +c_m·f. This is the sign convention of (3.34).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Spin {
    P,
    N,
}

impl Spin {
    pub fn letter(self) -> char {
        match self {
            Spin::P => 'P',
            Spin::N => 'N',
        }
    }

    pub fn from_letter(c: char) -> Option<Spin> {
        match c {
            'P' => Some(Spin::P),
            'N' => Some(Spin::N),
            _ => None,
        }
    }

    /// The sign of the yaw reaction torque per unit thrust: −1 for P, +1 for N.
    pub fn yaw_sign(self) -> i64 {
        match self {
            Spin::P => -1,
            Spin::N => 1,
        }
    }
}

/// One rotor: hub position in the body frame and unit thrust direction.
#[derive(Clone, Debug, PartialEq)]
pub struct Rotor {
    pub x: Q23,
    pub y: Q23,
    /// Unit thrust direction (n_x, n_y, n_z); (0, 0, 1) for an untilted rotor.
    pub thrust_dir: [Q23; 3],
    pub spin: Spin,
}

/// A name the dissertation uses that is not the literal arrangement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Alias {
    /// What the user (or the text) wrote.
    pub written: String,
    /// Why it means the resolved arrangement.
    pub note: String,
}

/// What the model's author states the analysis must find; `verify` exits 1
/// when the mathematics disagrees.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Expectations {
    /// Number of failed rotors → number of compensable patterns.
    pub compensable_counts: BTreeMap<usize, usize>,
    /// The minimal non-compensable failure sets (rotors numbered from 1).
    pub minimal_uncompensable: Option<Vec<Vec<usize>>>,
}

/// A validated multirotor model. Physical units: SI.
#[derive(Clone, Debug, PartialEq)]
pub struct Airframe {
    pub name: String,
    pub description: String,
    pub rotors: Vec<Rotor>,
    /// Arm length of a regular frame (the d of (3.34)); `None` for explicit geometry.
    pub arm_length: Option<Q>,
    /// Drag-to-thrust ratio of a rotor (c_m).
    pub c_m: Q,
    /// Per-rotor thrust limit; `None` means thrusts in [0, ∞).
    pub f_max: Option<Q>,
    pub mass: Q,
    /// (J_x, J_y, J_z).
    pub inertia: [Q; 3],
    /// Translational drag c_t and rotational drag c_r.
    pub c_t: Q,
    pub c_r: Q,
    pub g: Q,
    /// A designer-given distributor C_d (n × 4); `None` = minimum-norm right inverse of C_a.
    pub distributor: Option<Matrix<Q23>>,
    pub expect: Expectations,
    /// Set when the arrangement was reached through a dissertation name.
    pub resolved_from: Option<Alias>,
}

impl Airframe {
    pub fn rotor_count(&self) -> usize {
        self.rotors.len()
    }

    /// The spin letters from rotor 1, e.g. "PNPNNP".
    pub fn arrangement(&self) -> String {
        self.rotors.iter().map(|r| r.spin.letter()).collect()
    }

    /// The hover wrench (m·g, 0, 0, 0) in the rows (F_z, T_x, T_y, T_z).
    pub fn hover_wrench(&self) -> [Q23; 4] {
        let w = Q23::from(self.mass.clone() * self.g.clone());
        [w, Q23::from(0), Q23::from(0), Q23::from(0)]
    }

    /// Whether any rotor is tilted (thrust not along z_B).
    pub fn is_tilted(&self) -> bool {
        self.rotors.iter().any(|r| !(r.thrust_dir[0] == Q23::from(0) && r.thrust_dir[1] == Q23::from(0)))
    }
}

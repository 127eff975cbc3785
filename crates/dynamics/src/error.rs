//! The one error type of the crate: every way user data (parameters, angles,
//! conditions, effectiveness matrices) can fail to give a linearization.

use std::fmt;

/// Why a model, trim or linearization could not be built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DynamicsError {
    /// A symbol chosen by the caller collides with a state, input or
    /// trigonometric variable of the model (e.g. naming an angle symbol "phi").
    ReservedName { name: String },
    /// A parameter value the equations cannot use (a zero mass or inertia).
    InvalidParameter { param: &'static str, reason: String },
    /// A parameter value refers to another parameter that is not kept
    /// symbolic, which a simultaneous substitution cannot honour.
    ParameterCycle {
        param: &'static str,
        refers_to: &'static str,
    },
    /// A denominator vanishes at the operating point (θ = ±90°, m = 0, ...).
    Singular { what: String },
    /// An angle itself (not its sine or cosine) survives in an expression
    /// and is not exactly zero, so it has no rational value.
    NonRationalAngle { angle: String },
    /// An angle request that cannot be met (degrees out of range, bad bound).
    InvalidAngle { reason: String },
    /// The trim equations are not affine in the unknowns, so the exact
    /// linear solve does not apply.
    NotAffine { condition: String },
    /// f(x_o, u_o) = 0 has no solution at this condition (e.g. an
    /// under-actuated vehicle hovering at nonzero roll).
    NoTrim { condition: String },
    /// f(x_o, u_o) = 0 has a family of solutions: the condition fixes too little.
    TrimUnderdetermined {
        condition: String,
        unknowns: usize,
        rank: usize,
    },
    /// A matrix or vector of the wrong shape.
    Shape {
        what: &'static str,
        expected: (usize, usize),
        found: (usize, usize),
    },
    /// No input of the effectiveness map produces the trim wrench.
    TrimUnreachable,
}

impl fmt::Display for DynamicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DynamicsError::ReservedName { name } => {
                write!(
                    f,
                    "'{name}' is a model variable and cannot be used as a symbol"
                )
            }
            DynamicsError::InvalidParameter { param, reason } => {
                write!(f, "parameter {param}: {reason}")
            }
            DynamicsError::ParameterCycle { param, refers_to } => write!(
                f,
                "parameter {param} refers to {refers_to}, which is not kept symbolic"
            ),
            DynamicsError::Singular { what } => {
                write!(f, "singular at the operating point: {what}")
            }
            DynamicsError::NonRationalAngle { angle } => {
                write!(
                    f,
                    "the angle {angle} itself has no rational value at this point"
                )
            }
            DynamicsError::InvalidAngle { reason } => write!(f, "invalid angle: {reason}"),
            DynamicsError::NotAffine { condition } => {
                write!(
                    f,
                    "trim equations of '{condition}' are not affine in the unknowns"
                )
            }
            DynamicsError::NoTrim { condition } => write!(f, "no trim exists at '{condition}'"),
            DynamicsError::TrimUnderdetermined {
                condition,
                unknowns,
                rank,
            } => write!(
                f,
                "trim at '{condition}' is not unique: {unknowns} unknowns, rank {rank}"
            ),
            DynamicsError::Shape {
                what,
                expected,
                found,
            } => write!(
                f,
                "{what}: expected {}x{}, found {}x{}",
                expected.0, expected.1, found.0, found.1
            ),
            DynamicsError::TrimUnreachable => {
                write!(f, "the effectiveness matrix cannot produce the trim inputs")
            }
        }
    }
}

impl std::error::Error for DynamicsError {}

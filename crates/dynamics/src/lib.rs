//! Multirotor rigid-body dynamics, exactly: the nonlinear models of Sheng
//! (2019) — under-actuated (3.1)–(3.9) with inputs (F_z, T_x, T_y, T_z) and
//! outputs (z_E, y_E, x_E, ψ), fully-actuated (3.17)–(3.25) with inputs
//! (F_x, F_y, F_z, T_x, T_y, T_z) and outputs (x_E, y_E, z_E, φ, θ, ψ), state
//! x_p = (x_E, y_E, z_E, ẋ_E, ẏ_E, ż_E, φ, θ, ψ, p, q, r) as (3.10) — the
//! operating conditions of Ch. 4 with their trims, and exact linearizations
//! (A, B, C, offset) at them, optionally through an effectiveness matrix C_a.
//!
//! Invariants. The models are written once, as vectors of rational functions
//! ([`RatFunc`]) in named variables; sin and cos of each attitude angle are
//! the variables S_phi, C_phi, ... and derivatives with respect to an angle
//! use the chain-rule derivation ∂/∂φ + C_φ·∂/∂S_φ − S_φ·∂/∂C_φ, so every
//! Jacobian is computed from the nonlinear equations and no linearized matrix
//! is written anywhere. Trims are solved, not typed: f(x_o, u_o) = 0 (but for
//! the position rates, which equal the trim velocity of a steady motion) is
//! an exact linear system in the trim inputs and free velocities, and every
//! returned trim has been checked to make it vanish identically. Angles enter
//! only through t = tan(α/2) ([`Angle`]), exact rational or symbolic (an angle
//! such as 30°, t = 2 − √3, is kept symbolic and substituted later in a field
//! that contains it, or replaced by [`Angle::from_degrees_approx`] for numeric
//! display only), and parameters ([`Params`]) are exact rationals or symbols, so results are
//! exact elements of Q(symbols); symbolic results hold wherever their
//! denominators are nonzero. Translational drag is −c_t·ξ̇ by default
//! ([`Drag::Absolute`], as the dissertation's linear models and numbers use)
//! or −(c_t/m)·ξ̇ as (3.1) is printed ([`Drag::PerMass`]).
//!
//! ```
//! use rotorproof_dynamics::{linearize, Angle, Condition, Drag, Model, RatFunc};
//! use rotorproof_field::Field;
//!
//! let model = Model::under_actuated(Drag::Absolute);
//! let lin = linearize(&model, &Condition::cruise_x(Angle::symbol("t_theta")?))?;
//! assert!(lin.is_trim());
//! // The cruise speed g·tanθ/c_t, tanθ = 2t/(1 − t²), came out of the trim solve.
//! let t = RatFunc::var("t_theta");
//! let tan = RatFunc::from(2) * &t / (RatFunc::one() - &t * &t);
//! let speed = RatFunc::var("g") * tan / RatFunc::var("c_t");
//! assert!((&lin.x_o.velocity[0] - &speed).is_zero());
//! # Ok::<(), rotorproof_dynamics::DynamicsError>(())
//! ```
//!
//! This crate deliberately knows nothing of transfer matrices, interactors,
//! high-frequency gains, actuator failures, airframe geometry or printing; it
//! returns values and typed errors ([`DynamicsError`]).

mod angle;
mod condition;
mod error;
mod linearize;
mod model;
mod params;
mod point;
mod residual;
mod vars;

pub use angle::Angle;
pub use condition::{Condition, Trim, Velocity, trim};
pub use error::DynamicsError;
pub use linearize::{Linearization, linearize, linearize_at, with_effectiveness};
pub use model::{Actuation, Drag, Model};
pub use params::{Param, Params};
pub use point::State;
pub use residual::{residual, steady_residual};
pub use rotorproof_multipoly::RatFunc;
pub use vars::{INPUT_NAMES, STATE_NAMES};

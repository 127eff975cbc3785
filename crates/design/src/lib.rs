//! The MRAC design conditions of an airframe at its operating conditions
//! (dissertation §2.3, Ch. 4, §7.2): for every condition of the model's
//! envelope ([`rotorproof_airframe::Envelope`]) the under-actuated model
//! (3.1)–(3.9) with the airframe's m, J_x, J_y, J_z, c_t, c_r and g is
//! trimmed and linearized exactly ([`rotorproof_dynamics`]), and the plant
//! (A, B, C) with inputs (F_z, T_x, T_y, T_z) and outputs (z_E, y_E, x_E, ψ)
//! yields the modified left interactor ξ_m(s) with d_i = (s + 1)^{k_i}, the
//! high-frequency gain K_p, its leading principal minors and their signs,
//! and the verdicts of (A1)–(A4) ([`rotorproof_interactor::design_conditions`]),
//! returned as a [`ConditionReport`] per condition ([`analyze_envelope`]).
//!
//! Multirotors with more than four rotors are analysed through C_a and the
//! distributor: the rotor thrusts are f = C_d·v and the body wrench is
//! C_a·f, so the plant the controller sees is (A, B·C_a·C_d, C), and when
//! C_a·C_d = I (as every distributor must satisfy, (9.9)) it is exactly the
//! wrench plant above, with K_p·C_a·C_d = K_p. Each report carries that check
//! ([`DistributorPlant`]), computed over Q(√2, √3) with the distributor
//! `verify` uses (the model's, else the minimum-norm right inverse of C_a).
//! One input compensator W_c(s) (7.11) can be applied across the envelope
//! ([`compensate_envelope`], [`thrust_lag_compensator`]).
//!
//! A condition is feasible when its trim wrench (F_z, T_x, T_y, T_z) lies
//! strictly inside what the rotors produce with thrusts in [f_min, f_max]
//! (decided exactly by [`rotorproof_failures::unreachable`], the test that
//! decides compensability); otherwise the report carries the reason
//! (`ConditionReport::infeasible`: negative trim thrust, more than the
//! rotors give, …) and [`Assumptions::all_hold`] is false, since (A1)–(A4)
//! describe the linearization at a point the aircraft cannot be in.
//!
//! k_f* of (6.18) is reported in two conventions ([`NominalReport`]): the
//! moving nominal (offset f(x_o, u_o) − (ξ̇_o, 0, …, 0), exactly zero at a
//! trim, so k_f* = 0: the controller tracks deviations from the nominal
//! motion x_o + ξ̇_o·t) and the text's f_o = f(x_o, u_o) of (3.14), whose
//! position rows are the cruise velocity (deviations from the fixed point x_o).
//!
//! Invariants: every verdict is exact. Each operating angle is an exact
//! rational half-angle tangent t; an angle given in degrees (or a cruise
//! given by speed) is replaced by a documented rational t whose angle is
//! reported next to the request ([`ResolvedAngle`], module [`point`]), and
//! all results hold exactly at that point. Translational drag is −c_t·ξ̇
//! ([`DRAG`]). The symbolic path ([`symbolic_interactor`]) runs the same
//! pipeline over Q(parameters, t), and [`certify_sign`] decides the sign of
//! a symbolic minor under positivity by a sufficient certificate or answers
//! "undecided".
//!
//! A condition that cannot be analysed is a [`rotorproof_json::PathError`]
//! at its place in the model file (`envelope.conditions[3].speed`).
//!
//! This crate deliberately knows nothing of model-file syntax (the airframe
//! crate parses the envelope), of failure patterns beyond asking for the
//! distributor, of adaptive laws, or of printing: it returns values.

mod analysis;
mod certificate;
mod compensation;
mod display;
mod params;
pub mod point;
mod symbolic;

pub use analysis::{
    Assumptions, ConditionReport, DistributorPlant, NominalReport, analyze_envelope, default_shift,
};
pub use certificate::{certified_pattern, certify_sign};
pub use compensation::{
    CompensatedCondition, Compensation, compensate_envelope, thrust_lag_compensator,
};
pub use display::{matrix_strings, poly_matrix_strings, poly_string};
pub use params::{DRAG, airframe_drag, airframe_model, airframe_params, drag_coefficient};
pub use point::{ResolvedAngle, ResolvedCondition, resolve, tan_of_half};
pub use symbolic::{symbolic_interactor, symbolic_plant};

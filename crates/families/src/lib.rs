//! The condition families `prove` handles (issue #5 onwards): for an
//! airframe, the symbolic K_p of a flight condition with one or more
//! quantities symbolic (an attitude angle through its half-angle tangent,
//! the climb rate, mass, inertia, gravity) and its leading principal minors
//! over a box of those variables, ready for the generic sign proofs of
//! `rotorproof-proof`. [`attitude`] builds hover, cruise x and y and the
//! general fixed attitude over parameter intervals, [`climb`] the vertical
//! climb over a ż range with its infeasible rates, [`compensated`] the K_pc
//! of G·W_c (7.11), [`failure`] the minors of K_p·C_a(I−σ)·C_d for every
//! compensable failure pattern (√2, √3 as variables r2, r3 over rational
//! enclosures; a minor the enclosure does not prove is decided at √2, √3
//! exactly), and [`certificate`] adds what of the certificate names
//! airframe concepts ("failed", "failure_geometry") to the generic document
//! of `rotorproof_proof::certificate`, with its JSON Schema.
//!
//! Invariants: every family is exact (rational K_p minors, rational boxes;
//! degree bounds become half-angle-tangent bounds only through
//! `rotorproof_proof::angle`, exact or outer); a family's text fields
//! (name, condition, angle) are the claim the independent checker
//! re-derives, so they change only together with `rotorproof-certcheck`.
//!
//! This crate knows which conditions and which minors, not how a sign is
//! proved (that is `rotorproof-proof`, which knows nothing of airframes);
//! it does not print, read files or parse command lines, and it does not
//! check certificates (the checker shares no code with it).

pub mod attitude;
pub mod certificate;
pub mod climb;
pub mod compensated;
pub mod failure;

pub use attitude::{
    Family, cruise_x, cruise_y, done_when_params, fixed_attitude, fixed_attitude_box, hover,
    interval_text, open_quarter,
};

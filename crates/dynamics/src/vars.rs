//! The model's variable names and the two symbolic operations everything else
//! is built from: simultaneous substitution and the angle-aware derivative.

use crate::DynamicsError;
use rotorproof_field::Field;
use rotorproof_multipoly::{MPoly, RatFunc, Var};
use std::collections::BTreeMap;

/// State names in the order of the dissertation's x_p, (3.10) and (3.26).
pub const STATE_NAMES: [&str; 12] = [
    "x_E", "y_E", "z_E", "xdot_E", "ydot_E", "zdot_E", "phi", "theta", "psi", "p", "q", "r",
];

/// Every input either model can have; the under-actuated model uses the last four.
pub const INPUT_NAMES: [&str; 6] = ["F_x", "F_y", "F_z", "T_x", "T_y", "T_z"];

/// The variables standing for sin and cos of each attitude angle.
pub const TRIG_NAMES: [(&str, &str, &str); 3] = [
    ("phi", "S_phi", "C_phi"),
    ("theta", "S_theta", "C_theta"),
    ("psi", "S_psi", "C_psi"),
];

/// Index of φ in the state vector; θ and ψ follow it.
pub const ATTITUDE_START: usize = 6;

pub fn v(name: &str) -> RatFunc {
    RatFunc::var(name)
}

pub fn q(n: i64) -> RatFunc {
    RatFunc::from(n)
}

/// Names a caller-chosen symbol may not take: they would be captured by the
/// substitutions that evaluate the model at an operating point.
pub fn is_reserved(name: &str) -> bool {
    STATE_NAMES.contains(&name)
        || INPUT_NAMES.contains(&name)
        || TRIG_NAMES.iter().any(|(_, s, c)| *s == name || *c == name)
}

/// Rejects a caller-supplied expression that mentions a model variable.
pub fn check_free_of_model_vars(r: &RatFunc) -> Result<(), DynamicsError> {
    match r.variables().into_iter().find(|x| is_reserved(x.name())) {
        Some(bad) => Err(DynamicsError::ReservedName {
            name: bad.name().to_string(),
        }),
        None => Ok(()),
    }
}

/// `r` with every variable of `map` replaced by its image at once (so an
/// image may mention a replaced variable without being substituted again);
/// `None` when the denominator becomes zero.
pub fn subst(r: &RatFunc, map: &BTreeMap<Var, RatFunc>) -> Option<RatFunc> {
    let num = subst_poly(r.numer(), map);
    let den = subst_poly(r.denom(), map);
    num.checked_div(&den)
}

fn subst_poly(p: &MPoly, map: &BTreeMap<Var, RatFunc>) -> RatFunc {
    p.terms()
        .map(|(mono, c)| {
            mono.factors()
                .iter()
                .fold(RatFunc::constant(c.clone()), |acc, (x, e)| {
                    let image = map.get(x).cloned().unwrap_or_else(|| RatFunc::var(x));
                    acc * Field::pow(&image, *e)
                })
        })
        .sum()
}

/// ∂r/∂x for a state variable x. For an attitude angle the trigonometric
/// variables are functions of it, so the derivative is the derivation
/// ∂/∂φ_explicit + C_φ·∂/∂S_φ − S_φ·∂/∂C_φ (chain rule with S' = C, C' = −S).
pub fn state_derivative(r: &RatFunc, state: &str) -> RatFunc {
    let x = Var::new(state);
    let explicit = r.derivative(&x);
    match TRIG_NAMES.iter().find(|(a, _, _)| *a == state) {
        None => explicit,
        Some((_, s, c)) => {
            let (sv, cv) = (Var::new(s), Var::new(c));
            explicit + v(c) * r.derivative(&sv) - v(s) * r.derivative(&cv)
        }
    }
}

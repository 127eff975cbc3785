//! The same pipeline over Q(symbols): parameters and angles left symbolic,
//! so a statement holds for every value where its denominators are nonzero.
//! (A1)–(A2) need signs of polynomial roots and are decided numerically per
//! condition only; K_p and its minors are decided here, with signs by
//! [`crate::certify_sign`].

use crate::analysis::default_shift;
use rotorproof_dynamics::{Condition, Model, RatFunc, linearize};
use rotorproof_interactor::{Interactor, StateSpace, left_interactor_with_shift};
use rotorproof_json::PathError;

/// (A, B, C) of `model` linearized at `cond`, entries in Q(symbols).
pub fn symbolic_plant(model: &Model, cond: &Condition) -> Result<StateSpace<RatFunc>, PathError> {
    let lin = linearize(model, cond).map_err(|e| PathError::new(&cond.name, e.to_string()))?;
    StateSpace::new(lin.a, lin.b, lin.c)
        .map_err(|e| PathError::new(&cond.name, format!("internal: {e}")))
}

/// ξ_m and K_p of `model` at `cond`, with d_i(s) = (s + 1)^{k_i}.
pub fn symbolic_interactor(
    model: &Model,
    cond: &Condition,
) -> Result<Interactor<RatFunc>, PathError> {
    let sys = symbolic_plant(model, cond)?;
    left_interactor_with_shift(sys.a(), sys.b(), sys.c(), &default_shift())
        .map_err(|e| PathError::new(&cond.name, e.to_string()))
}

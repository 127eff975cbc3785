//! The model's right-hand side at an operating point: f(x_o, u_o), and its steady part
//! (what a trim must make vanish and a linearization carries as its offset).

use crate::DynamicsError;
use crate::model::Model;
use crate::point::{State, eval, state_substitution};
use crate::vars::check_free_of_model_vars;
use rotorproof_field::Field;
use rotorproof_multipoly::{RatFunc, Var};
use std::collections::BTreeMap;

/// f(x_o, u_o) itself (position rows included).
pub fn residual(
    model: &Model,
    x_o: &State,
    u_o: &[RatFunc],
) -> Result<Vec<RatFunc>, DynamicsError> {
    let map = point_substitution(model, x_o, u_o)?;
    model
        .f()
        .iter()
        .map(|r| eval(r, &map, "f(x_o, u_o)"))
        .collect()
}

/// f(x_o, u_o) − (ξ̇_o, 0, …, 0): zero exactly when (x_o, u_o) is a steady
/// motion (every derivative but the position rates vanishes).
pub fn steady_residual(
    model: &Model,
    x_o: &State,
    u_o: &[RatFunc],
) -> Result<Vec<RatFunc>, DynamicsError> {
    let mut f = residual(model, x_o, u_o)?;
    for (fi, vi) in f.iter_mut().zip(&x_o.velocity) {
        *fi = fi.sub_ref(vi);
    }
    Ok(f)
}

pub(crate) fn point_substitution(
    model: &Model,
    x_o: &State,
    u_o: &[RatFunc],
) -> Result<BTreeMap<Var, RatFunc>, DynamicsError> {
    let inputs = model.input_vars();
    if u_o.len() != inputs.len() {
        return Err(DynamicsError::Shape {
            what: "u_o",
            expected: (inputs.len(), 1),
            found: (u_o.len(), 1),
        });
    }
    x_o.check()?;
    u_o.iter().try_for_each(check_free_of_model_vars)?;
    let mut map = state_substitution(x_o);
    map.extend(inputs.into_iter().zip(u_o.iter().cloned()));
    Ok(map)
}

//! Operating points: exact values for every state (angles as [`Angle`]s) and
//! input, and the substitution that evaluates model expressions there.

use crate::DynamicsError;
use crate::angle::Angle;
use crate::vars::{ATTITUDE_START, STATE_NAMES, TRIG_NAMES, check_free_of_model_vars, subst};
use rotorproof_field::Field;
use rotorproof_multipoly::{RatFunc, Var};
use std::collections::BTreeMap;

/// A state x_p with exact entries. Positions do not enter f, so conditions
/// leave them at 0 (any value gives the same linearization).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct State {
    pub position: [RatFunc; 3],
    pub velocity: [RatFunc; 3],
    /// (φ, θ, ψ).
    pub attitude: [Angle; 3],
    /// Body rates (p, q, r).
    pub rates: [RatFunc; 3],
}

impl Default for State {
    fn default() -> State {
        State {
            position: zeros(),
            velocity: zeros(),
            attitude: [Angle::zero(), Angle::zero(), Angle::zero()],
            rates: zeros(),
        }
    }
}

fn zeros() -> [RatFunc; 3] {
    [RatFunc::zero(), RatFunc::zero(), RatFunc::zero()]
}

impl State {
    /// The non-angle states with their names, in x_p order.
    fn plain_entries(&self) -> impl Iterator<Item = (&'static str, &RatFunc)> {
        let values = self
            .position
            .iter()
            .chain(&self.velocity)
            .chain(&self.rates);
        let names = STATE_NAMES[..ATTITUDE_START]
            .iter()
            .chain(&STATE_NAMES[ATTITUDE_START + 3..]);
        names.copied().zip(values)
    }

    pub(crate) fn check(&self) -> Result<(), DynamicsError> {
        for (_, r) in self.plain_entries() {
            check_free_of_model_vars(r)?;
        }
        self.attitude
            .iter()
            .try_for_each(|a| check_free_of_model_vars(a.half_tan()))
    }

    /// The same state with `f` applied to every entry (angles through their t).
    pub(crate) fn try_map(&self, f: impl Fn(&RatFunc) -> Option<RatFunc>) -> Option<State> {
        let map3 = |xs: &[RatFunc; 3]| -> Option<[RatFunc; 3]> {
            Some([f(&xs[0])?, f(&xs[1])?, f(&xs[2])?])
        };
        let a = &self.attitude;
        Some(State {
            position: map3(&self.position)?,
            velocity: map3(&self.velocity)?,
            attitude: [a[0].map_t(&f)?, a[1].map_t(&f)?, a[2].map_t(&f)?],
            rates: map3(&self.rates)?,
        })
    }
}

/// The substitution state (and trig) variables ↦ values at `state`. An angle
/// variable itself is mapped only when the angle is exactly zero; elsewhere it
/// has no rational value and [`eval`] reports it if it survives.
pub(crate) fn state_substitution(state: &State) -> BTreeMap<Var, RatFunc> {
    let mut map: BTreeMap<Var, RatFunc> = state
        .plain_entries()
        .map(|(n, r)| (Var::new(n), r.clone()))
        .collect();
    for ((name, s, c), angle) in TRIG_NAMES.iter().zip(&state.attitude) {
        map.insert(Var::new(s), angle.sin());
        map.insert(Var::new(c), angle.cos());
        if angle.is_zero() {
            map.insert(Var::new(name), RatFunc::zero());
        }
    }
    map
}

/// `r` evaluated by `map`; errors on a pole or a surviving nonzero angle.
pub(crate) fn eval(
    r: &RatFunc,
    map: &BTreeMap<Var, RatFunc>,
    what: &str,
) -> Result<RatFunc, DynamicsError> {
    let value = subst(r, map).ok_or_else(|| DynamicsError::Singular {
        what: what.to_string(),
    })?;
    let vars = value.variables();
    match TRIG_NAMES
        .iter()
        .find(|(a, _, _)| vars.contains(&Var::new(a)))
    {
        Some((a, _, _)) => Err(DynamicsError::NonRationalAngle {
            angle: a.to_string(),
        }),
        None => Ok(value),
    }
}

//! Operating conditions of Ch. 4 and their trims, solved from the model.
//!
//! A condition fixes the attitude, zero body rates and some velocities; the
//! trim inputs and the remaining velocities are the unknowns of
//! f(x_o, u_o) = 0 in every row but the three position rates, which equal the
//! velocity and only carry the nominal point along (a cruise is a steady
//! motion, x_o(t) = x_o + (ξ̇_o·t, 0, …)). With the rates fixed, f is affine in
//! the inputs and the velocities (thrust is linear in F, drag linear in ξ̇),
//! so the trim is one exact linear solve over the field of rational functions
//! in the symbols.

use crate::DynamicsError;
use crate::angle::Angle;
use crate::model::Model;
use crate::point::{State, eval, state_substitution};
use crate::vars::{STATE_NAMES, check_free_of_model_vars, subst};
use rotorproof_field::Field;
use rotorproof_matrix::Matrix;
use rotorproof_multipoly::{RatFunc, Var};
use std::collections::BTreeMap;

/// A velocity component of a condition.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Velocity {
    /// Prescribed (e.g. the climb rate ż_o).
    Fixed(RatFunc),
    /// Determined by the trim (e.g. the cruise speed of a pitched vehicle).
    Free,
}

/// An operating condition: attitude, velocities (fixed or free), zero rates.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Condition {
    pub name: String,
    /// (φ, θ, ψ).
    pub attitude: [Angle; 3],
    /// (ẋ_E, ẏ_E, ż_E).
    pub velocity: [Velocity; 3],
}

/// A solved trim: f(x_o, u_o) = (ξ̇_o, 0, …, 0) exactly (zero but for the
/// position rates, which equal the trim velocity).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Trim {
    pub x_o: State,
    pub u_o: Vec<RatFunc>,
}

fn still() -> [Velocity; 3] {
    [
        Velocity::Fixed(RatFunc::zero()),
        Velocity::Fixed(RatFunc::zero()),
        Velocity::Fixed(RatFunc::zero()),
    ]
}

impl Condition {
    pub fn new(name: &str, attitude: [Angle; 3], velocity: [Velocity; 3]) -> Condition {
        Condition {
            name: name.to_string(),
            attitude,
            velocity,
        }
    }

    /// General hover (4.1): yaw ψ_e, at rest.
    pub fn hover(psi: Angle) -> Condition {
        Condition::new("hover", [Angle::zero(), Angle::zero(), psi], still())
    }

    /// Vertical motion along z_E (4.13) at the given climb rate ż_o.
    pub fn vertical_climb(zdot: RatFunc) -> Condition {
        let v = [
            Velocity::Fixed(RatFunc::zero()),
            Velocity::Fixed(RatFunc::zero()),
            Velocity::Fixed(zdot),
        ];
        Condition::new(
            "vertical_climb",
            [Angle::zero(), Angle::zero(), Angle::zero()],
            v,
        )
    }

    /// Uniform motion along x_E (4.25) at pitch θ_o; ẋ_o from the trim.
    pub fn cruise_x(theta: Angle) -> Condition {
        let v = [
            Velocity::Free,
            Velocity::Fixed(RatFunc::zero()),
            Velocity::Fixed(RatFunc::zero()),
        ];
        Condition::new("cruise_x", [Angle::zero(), theta, Angle::zero()], v)
    }

    /// Uniform motion along y_E (4.40) at roll φ_o; ẏ_o from the trim.
    pub fn cruise_y(phi: Angle) -> Condition {
        let v = [
            Velocity::Fixed(RatFunc::zero()),
            Velocity::Free,
            Velocity::Fixed(RatFunc::zero()),
        ];
        Condition::new("cruise_y", [phi, Angle::zero(), Angle::zero()], v)
    }

    /// General fixed attitude (4.54) with ż = 0; ẋ, ẏ from the trim.
    pub fn fixed_attitude(phi: Angle, theta: Angle, psi: Angle) -> Condition {
        let v = [
            Velocity::Free,
            Velocity::Free,
            Velocity::Fixed(RatFunc::zero()),
        ];
        Condition::new("fixed_attitude", [phi, theta, psi], v)
    }

    /// Fully actuated special hover (§4.2.1): level, at rest.
    pub fn full_hover() -> Condition {
        Condition::new(
            "full_hover",
            [Angle::zero(), Angle::zero(), Angle::zero()],
            still(),
        )
    }

    /// Fully actuated hover at yaw ψ (§4.2.2).
    pub fn full_yaw(psi: Angle) -> Condition {
        Condition::new("full_yaw", [Angle::zero(), Angle::zero(), psi], still())
    }

    /// Fully actuated hover at pitch θ (§4.2.3); the body force solves R·F = (0, 0, m·g).
    pub fn full_pitch(theta: Angle) -> Condition {
        Condition::new("full_pitch", [Angle::zero(), theta, Angle::zero()], still())
    }

    /// Fully actuated hover at roll φ (§4.2.4); the body force solves R·F = (0, 0, m·g).
    pub fn full_roll(phi: Angle) -> Condition {
        Condition::new("full_roll", [phi, Angle::zero(), Angle::zero()], still())
    }

    /// Fully actuated hover at any attitude (φ, θ, ψ), at rest.
    pub fn full_attitude(phi: Angle, theta: Angle, psi: Angle) -> Condition {
        Condition::new("full_attitude", [phi, theta, psi], still())
    }

    fn check(&self) -> Result<(), DynamicsError> {
        for vel in &self.velocity {
            if let Velocity::Fixed(r) = vel {
                check_free_of_model_vars(r)?;
            }
        }
        self.attitude
            .iter()
            .try_for_each(|a| check_free_of_model_vars(a.half_tan()))
    }

    /// The state with free velocities left as their own variables.
    fn partial_state(&self) -> State {
        let vel = |i: usize| match &self.velocity[i] {
            Velocity::Fixed(r) => r.clone(),
            Velocity::Free => RatFunc::var(STATE_NAMES[3 + i]),
        };
        State {
            velocity: [vel(0), vel(1), vel(2)],
            attitude: self.attitude.clone(),
            ..State::default()
        }
    }

    fn free_velocity_vars(&self) -> Vec<Var> {
        (0..3)
            .filter(|i| self.velocity[*i] == Velocity::Free)
            .map(|i| Var::new(STATE_NAMES[3 + i]))
            .collect()
    }
}

/// Solves f(x_o, u_o) = 0 for the inputs and the free velocities of `cond`.
pub fn trim(model: &Model, cond: &Condition) -> Result<Trim, DynamicsError> {
    cond.check()?;
    let mut map = state_substitution(&cond.partial_state());
    // Free velocities stay symbolic: they are unknowns, not values.
    for x in cond.free_velocity_vars() {
        map.remove(&x);
    }
    let unknowns: Vec<Var> = model
        .input_vars()
        .into_iter()
        .chain(cond.free_velocity_vars())
        .collect();
    let residual: Vec<RatFunc> = model.f()[3..]
        .iter()
        .map(|r| eval(r, &map, &cond.name))
        .collect::<Result<_, _>>()?;
    let solution = solve_affine(&residual, &unknowns, &cond.name)?;
    let value = |x: &Var| solution.get(x).cloned().unwrap_or_else(RatFunc::zero);
    let mut x_o = cond.partial_state();
    for (i, vel) in cond.velocity.iter().enumerate() {
        if *vel == Velocity::Free {
            x_o.velocity[i] = value(&Var::new(STATE_NAMES[3 + i]));
        }
    }
    let u_o = model.input_vars().iter().map(value).collect();
    let trim = Trim { x_o, u_o };
    verify(model, &trim, &cond.name)?;
    Ok(trim)
}

/// The unique solution of the affine system `residual(unknowns) = 0`.
fn solve_affine(
    residual: &[RatFunc],
    unknowns: &[Var],
    name: &str,
) -> Result<BTreeMap<Var, RatFunc>, DynamicsError> {
    let n = unknowns.len();
    let at_zero: BTreeMap<Var, RatFunc> = unknowns
        .iter()
        .map(|x| (x.clone(), RatFunc::zero()))
        .collect();
    let not_affine = || DynamicsError::NotAffine {
        condition: name.to_string(),
    };
    let mut aug = Matrix::zeros(residual.len(), n + 1);
    for (i, r) in residual.iter().enumerate() {
        for (k, x) in unknowns.iter().enumerate() {
            let coeff = r.derivative(x);
            if coeff.variables().iter().any(|y| unknowns.contains(y)) {
                return Err(not_affine());
            }
            aug[(i, k)] = coeff;
        }
        aug[(i, n)] = -subst(r, &at_zero).ok_or_else(not_affine)?;
    }
    let (rref, pivots) = aug.rref();
    if pivots.contains(&n) {
        return Err(DynamicsError::NoTrim {
            condition: name.to_string(),
        });
    }
    if pivots.len() < n {
        return Err(DynamicsError::TrimUnderdetermined {
            condition: name.to_string(),
            unknowns: n,
            rank: pivots.len(),
        });
    }
    Ok(unknowns
        .iter()
        .enumerate()
        .map(|(k, x)| (x.clone(), rref[(k, n)].clone()))
        .collect())
}

/// The invariant of every trim: f − (ξ̇_o, 0, …) vanishes identically at it.
fn verify(model: &Model, trim: &Trim, name: &str) -> Result<(), DynamicsError> {
    let offset = crate::residual::steady_residual(model, &trim.x_o, &trim.u_o)?;
    if offset.iter().all(Field::is_zero) {
        Ok(())
    } else {
        Err(DynamicsError::NotAffine {
            condition: name.to_string(),
        })
    }
}

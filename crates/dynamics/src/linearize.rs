//! Exact linearization Δẋ = A·Δx + B·Δu + f(x_o, u_o), Δy = C·Δx, (3.14).
//! The Jacobians are differentiated symbolically from the model and only then
//! evaluated at the operating point, so every entry is what the derivative
//! gives there.

use crate::DynamicsError;
use crate::condition::{Condition, trim};
use crate::model::Model;
use crate::point::{State, eval};
use crate::residual::{point_substitution, steady_residual};
use crate::vars::check_free_of_model_vars;
use rotorproof_field::{Field, Q};
use rotorproof_matrix::Matrix;
use rotorproof_multipoly::{RatFunc, Var};
use std::collections::BTreeMap;

/// The linear model at an operating point (D = 0: the outputs are states).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Linearization {
    /// The condition's name, or "point" for [`linearize_at`].
    pub condition: String,
    /// ∂f/∂x at (x_o, u_o), 12 × 12.
    pub a: Matrix<RatFunc>,
    /// ∂f/∂u at (x_o, u_o), 12 × inputs.
    pub b: Matrix<RatFunc>,
    /// ∂h/∂x, outputs × 12.
    pub c: Matrix<RatFunc>,
    pub x_o: State,
    pub u_o: Vec<RatFunc>,
    /// f(x_o, u_o) − (ξ̇_o, 0, …, 0), the constant term of (3.14) for the
    /// deviation Δx from the nominal motion x_o(t) = x_o + (ξ̇_o·t, 0, …, 0).
    /// The position rows of f(x_o, u_o) are the velocity ξ̇_o itself, which
    /// moves the nominal point (a cruise is a steady motion, not a rest
    /// point), so they are taken out; at a trim the offset is exactly zero.
    pub offset: Vec<RatFunc>,
    pub state_names: Vec<String>,
    pub input_names: Vec<String>,
    pub output_names: Vec<String>,
}

impl Linearization {
    /// Whether (x_o, u_o) is a steady motion: the offset is exactly zero.
    pub fn is_trim(&self) -> bool {
        self.offset.iter().all(Field::is_zero)
    }

    /// Every matrix, vector and angle with the symbol `name` replaced by
    /// `value` (e.g. t_psi := 1/3, m := 3/2); errors on a pole there.
    pub fn substitute(&self, name: &str, value: &RatFunc) -> Result<Linearization, DynamicsError> {
        check_free_of_model_vars(value)?;
        let map: BTreeMap<Var, RatFunc> = [(Var::new(name), value.clone())].into_iter().collect();
        let one = |r: &RatFunc| eval(r, &map, name);
        let mat = |m: &Matrix<RatFunc>| -> Result<Matrix<RatFunc>, DynamicsError> {
            let data = m
                .as_slice()
                .iter()
                .map(one)
                .collect::<Result<Vec<_>, _>>()?;
            Matrix::from_row_major(m.rows(), m.cols(), data).map_err(|_| shape_error("matrix", m))
        };
        let vec = |v: &[RatFunc]| v.iter().map(one).collect::<Result<Vec<_>, _>>();
        let singular = || DynamicsError::Singular {
            what: name.to_string(),
        };
        Ok(Linearization {
            condition: self.condition.clone(),
            a: mat(&self.a)?,
            b: mat(&self.b)?,
            c: mat(&self.c)?,
            x_o: self.x_o.try_map(|r| one(r).ok()).ok_or_else(singular)?,
            u_o: vec(&self.u_o)?,
            offset: vec(&self.offset)?,
            state_names: self.state_names.clone(),
            input_names: self.input_names.clone(),
            output_names: self.output_names.clone(),
        })
    }

    /// [`Linearization::substitute`] with an exact rational.
    pub fn substitute_q(&self, name: &str, value: &Q) -> Result<Linearization, DynamicsError> {
        self.substitute(name, &RatFunc::constant(value.clone()))
    }
}

fn shape_error(what: &'static str, m: &Matrix<RatFunc>) -> DynamicsError {
    DynamicsError::Shape {
        what,
        expected: m.shape(),
        found: m.shape(),
    }
}

/// Trims `model` at `cond` and linearizes there (offset zero by construction).
pub fn linearize(model: &Model, cond: &Condition) -> Result<Linearization, DynamicsError> {
    let t = trim(model, cond)?;
    let mut lin = linearize_at(model, &t.x_o, &t.u_o)?;
    lin.condition = cond.name.clone();
    Ok(lin)
}

/// The linearization at an arbitrary point, equilibrium or not.
pub fn linearize_at(
    model: &Model,
    x_o: &State,
    u_o: &[RatFunc],
) -> Result<Linearization, DynamicsError> {
    let map = point_substitution(model, x_o, u_o)?;
    let at = |m: Matrix<RatFunc>, what: &str| -> Result<Matrix<RatFunc>, DynamicsError> {
        let data = m
            .as_slice()
            .iter()
            .map(|r| eval(r, &map, what))
            .collect::<Result<Vec<_>, _>>()?;
        Matrix::from_row_major(m.rows(), m.cols(), data).map_err(|_| shape_error("jacobian", &m))
    };
    Ok(Linearization {
        condition: "point".to_string(),
        a: at(model.state_jacobian(), "A")?,
        b: at(model.input_jacobian(), "B")?,
        c: at(model.output_jacobian(), "C")?,
        x_o: x_o.clone(),
        u_o: u_o.to_vec(),
        offset: steady_residual(model, x_o, u_o)?,
        state_names: model.state_names(),
        input_names: model.input_names(),
        output_names: model.output_names(),
    })
}

/// The linearization with inputs the actuator thrusts f_1..f_k through the
/// effectiveness matrix C_a (u_p = C_a·f): B becomes B·C_a and u_o the
/// minimum-norm thrusts producing the trim inputs (any exact preimage when
/// C_a lacks full row rank).
pub fn with_effectiveness(
    lin: &Linearization,
    ca: &Matrix<RatFunc>,
) -> Result<Linearization, DynamicsError> {
    let m = lin.b.cols();
    if ca.rows() != m {
        return Err(DynamicsError::Shape {
            what: "C_a",
            expected: (m, ca.cols()),
            found: ca.shape(),
        });
    }
    let b = lin.b.checked_mul(ca).map_err(|_| shape_error("C_a", ca))?;
    let w_o = Matrix::column(lin.u_o.clone());
    let thrusts = match ca.right_inverse_min_norm() {
        Some(lambda) => Some(&lambda * &w_o),
        None => ca.solve_any(&w_o),
    };
    let thrusts = thrusts.ok_or(DynamicsError::TrimUnreachable)?;
    Ok(Linearization {
        b,
        u_o: thrusts.col(0),
        input_names: (1..=ca.cols()).map(|i| format!("f_{i}")).collect(),
        ..lin.clone()
    })
}

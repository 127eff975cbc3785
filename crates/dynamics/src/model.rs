//! The nonlinear rigid-body models, written once as symbolic expressions:
//! (3.1)–(3.9) for the under-actuated vehicle and (3.17)–(3.25) for the
//! fully-actuated one differ only in the body-frame force (0, 0, F_z) versus
//! (F_x, F_y, F_z), so both come from [`rigid_body`].

use crate::DynamicsError;
use crate::params::{Param, Params};
use crate::vars::{INPUT_NAMES, STATE_NAMES, q, state_derivative, subst, v};
use rotorproof_matrix::Matrix;
use rotorproof_multipoly::{RatFunc, Var};

/// Which thrust directions the propulsion can produce.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Actuation {
    /// Thrust along z_B only; inputs (F_z, T_x, T_y, T_z), outputs
    /// (z_E, y_E, x_E, ψ) as (3.11).
    Under,
    /// Force in any body direction; inputs (F_x, F_y, F_z, T_x, T_y, T_z),
    /// outputs (x_E, y_E, z_E, φ, θ, ψ) as (3.27)–(3.28).
    Full,
}

/// How translational drag enters the accelerations.
///
/// The dissertation prints (3.1)–(3.3) and (3.17)–(3.19) with −(c_t/m)·ẋ, but
/// its linearized models (A_p has −c_t·I, (3.14)/(3.30)) and its numeric
/// examples use −c_t·ẋ, i.e. c_t is a drag coefficient per unit mass. The
/// default follows the linear models; [`Drag::PerMass`] reproduces the printed
/// nonlinear equations (and its trim (4.27), ẋ_o = m·g·tanθ_o/c_t).
/// Rotational drag is −c_r·p/J_x as (3.4)–(3.6) in both cases.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Drag {
    /// ẍ = ... − c_t·ẋ.
    #[default]
    Absolute,
    /// ẍ = ... − (c_t/m)·ẋ, as (3.1) is printed.
    PerMass,
}

/// ẋ_p = f(x_p, u_p) and y_p = h(x_p) as vectors of rational functions in
/// the state, input, trigonometric and parameter variables.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Model {
    actuation: Actuation,
    drag: Drag,
    params: Params,
    f: Vec<RatFunc>,
    h: Vec<RatFunc>,
}

impl Model {
    /// The model with every parameter symbolic.
    pub fn new(actuation: Actuation, drag: Drag) -> Model {
        let inputs: Vec<RatFunc> = input_names(actuation).iter().map(|n| v(n)).collect();
        let (force, torque) = match actuation {
            Actuation::Under => ([q(0), q(0), inputs[0].clone()], &inputs[1..4]),
            Actuation::Full => (
                [inputs[0].clone(), inputs[1].clone(), inputs[2].clone()],
                &inputs[3..6],
            ),
        };
        let torque = [torque[0].clone(), torque[1].clone(), torque[2].clone()];
        let f = rigid_body(&force, &torque, drag);
        let h = output_names(actuation).iter().map(|n| v(n)).collect();
        Model {
            actuation,
            drag,
            params: Params::symbolic(),
            f,
            h,
        }
    }

    pub fn under_actuated(drag: Drag) -> Model {
        Model::new(Actuation::Under, drag)
    }

    pub fn fully_actuated(drag: Drag) -> Model {
        Model::new(Actuation::Full, drag)
    }

    /// The same equations with the parameters replaced by `params` (all at
    /// once, starting from the symbolic model, so earlier values are
    /// replaced). Values must be nonzero where they divide and free of model
    /// variables.
    pub fn with_params(&self, params: &Params) -> Result<Model, DynamicsError> {
        params.check()?;
        let map = params.substitution();
        let apply = |rs: &[RatFunc]| -> Result<Vec<RatFunc>, DynamicsError> {
            rs.iter()
                .map(|r| {
                    subst(r, &map).ok_or_else(|| DynamicsError::Singular {
                        what: "parameter values".into(),
                    })
                })
                .collect()
        };
        let base = Model::new(self.actuation, self.drag);
        Ok(Model {
            f: apply(&base.f)?,
            h: apply(&base.h)?,
            params: params.clone(),
            ..base
        })
    }

    pub fn actuation(&self) -> Actuation {
        self.actuation
    }

    pub fn drag(&self) -> Drag {
        self.drag
    }

    pub fn params(&self) -> &Params {
        &self.params
    }

    /// f in the order of x_p (3.10): ẋ_E, ẏ_E, ż_E, ẍ_E, ÿ_E, z̈_E, φ̇, θ̇, ψ̇, ṗ, q̇, ṙ.
    pub fn f(&self) -> &[RatFunc] {
        &self.f
    }

    /// The output map h(x_p), linear in the states.
    pub fn h(&self) -> &[RatFunc] {
        &self.h
    }

    pub fn state_names(&self) -> Vec<String> {
        STATE_NAMES.iter().map(|s| s.to_string()).collect()
    }

    pub fn input_names(&self) -> Vec<String> {
        input_names(self.actuation)
            .iter()
            .map(|s| s.to_string())
            .collect()
    }

    pub fn output_names(&self) -> Vec<String> {
        output_names(self.actuation)
            .iter()
            .map(|s| s.to_string())
            .collect()
    }

    pub(crate) fn input_vars(&self) -> Vec<Var> {
        input_names(self.actuation)
            .iter()
            .map(|n| Var::new(n))
            .collect()
    }

    /// ∂f/∂x_p at a general point, in the trigonometric variables (angle
    /// columns by the chain-rule derivation, see `state_derivative`).
    pub fn state_jacobian(&self) -> Matrix<RatFunc> {
        jacobian(&self.f, &STATE_NAMES)
    }

    /// ∂f/∂u_p at a general point.
    pub fn input_jacobian(&self) -> Matrix<RatFunc> {
        jacobian(&self.f, input_names(self.actuation))
    }

    /// ∂h/∂x_p.
    pub fn output_jacobian(&self) -> Matrix<RatFunc> {
        jacobian(&self.h, &STATE_NAMES)
    }
}

fn input_names(a: Actuation) -> &'static [&'static str] {
    match a {
        Actuation::Under => &INPUT_NAMES[2..],
        Actuation::Full => &INPUT_NAMES,
    }
}

fn output_names(a: Actuation) -> &'static [&'static str] {
    match a {
        Actuation::Under => &["z_E", "y_E", "x_E", "psi"],
        Actuation::Full => &["x_E", "y_E", "z_E", "phi", "theta", "psi"],
    }
}

fn jacobian(fs: &[RatFunc], wrt: &[&str]) -> Matrix<RatFunc> {
    Matrix::from_fn(fs.len(), wrt.len(), |i, j| state_derivative(&fs[i], wrt[j]))
}

/// R_EB of (2.7), Z-Y-X Tait–Bryan angles, in the sine/cosine variables.
fn rotation() -> [[RatFunc; 3]; 3] {
    let (sf, cf) = (v("S_phi"), v("C_phi"));
    let (st, ct) = (v("S_theta"), v("C_theta"));
    let (sp, cp) = (v("S_psi"), v("C_psi"));
    [
        [
            &ct * &cp,
            &sf * &st * &cp - &cf * &sp,
            &sf * &sp + &cf * &st * &cp,
        ],
        [
            &ct * &sp,
            &cf * &cp + &sf * &st * &sp,
            &cf * &st * &sp - &sf * &cp,
        ],
        [-st.clone(), &sf * &ct, &cf * &ct],
    ]
}

/// W_η⁻¹ of (2.13), mapping body rates to Euler-angle rates; T_θ = S_θ/C_θ.
fn euler_rate_map() -> [[RatFunc; 3]; 3] {
    let (sf, cf) = (v("S_phi"), v("C_phi"));
    let (st, ct) = (v("S_theta"), v("C_theta"));
    let tt = &st / &ct;
    [
        [q(1), &sf * &tt, &cf * &tt],
        [q(0), cf.clone(), -sf.clone()],
        [q(0), &sf / &ct, &cf / &ct],
    ]
}

/// f of (3.1)–(3.9) / (3.17)–(3.25) for body force `force` and torque `torque`:
/// ξ̈ = R·F_B/m − g·e_z − drag, J·ν̇ = T − c_r·ν − ν × Jν (2.9), η̇ = W⁻¹·ν (2.12).
fn rigid_body(force: &[RatFunc; 3], torque: &[RatFunc; 3], drag: Drag) -> Vec<RatFunc> {
    let par = |p: Param| v(p.name());
    let (m, g, c_t, c_r) = (
        par(Param::Mass),
        par(Param::Gravity),
        par(Param::Ct),
        par(Param::Cr),
    );
    let inertia = [par(Param::Jx), par(Param::Jy), par(Param::Jz)];
    let vel = [v("xdot_E"), v("ydot_E"), v("zdot_E")];
    let nu = [v("p"), v("q"), v("r")];
    let drag_coeff = match drag {
        Drag::Absolute => c_t,
        Drag::PerMass => &c_t / &m,
    };
    let r = rotation();
    let mut f: Vec<RatFunc> = vel.to_vec();
    for i in 0..3 {
        let thrust: RatFunc = (0..3).map(|k| &r[i][k] * &force[k]).sum();
        let weight = if i == 2 { g.clone() } else { q(0) };
        f.push(thrust / &m - weight - &drag_coeff * &vel[i]);
    }
    let w = euler_rate_map();
    for row in &w {
        f.push((0..3).map(|k| &row[k] * &nu[k]).sum());
    }
    let j_nu = [
        &inertia[0] * &nu[0],
        &inertia[1] * &nu[1],
        &inertia[2] * &nu[2],
    ];
    for i in 0..3 {
        let (a, b) = ((i + 1) % 3, (i + 2) % 3);
        let gyro = &nu[a] * &j_nu[b] - &nu[b] * &j_nu[a];
        f.push((torque[i].clone() - &c_r * &nu[i] - gyro) / &inertia[i]);
    }
    f
}

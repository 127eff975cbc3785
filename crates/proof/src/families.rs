//! The condition families `prove` handles: the airframe's model with its
//! numeric parameters, one attitude angle symbolic (its half-angle tangent a
//! variable), and the leading principal minors of the symbolic K_p.

use crate::{angle, ProofError, VarBound};
use rotorproof_airframe::Airframe;
use rotorproof_design::{airframe_model, symbolic_interactor};
use rotorproof_dynamics::{Angle, Condition};
use rotorproof_field::Q;
use rotorproof_interactor::leading_minors;
use rotorproof_multipoly::RatFunc;

/// A family: its name, the condition text, the angle(s) and their bounds
/// in degrees, the box (half-angle tangents, parameters), and the minors
/// Δ_1 … Δ_4 of K_p.
#[derive(Clone, Debug)]
pub struct Family {
    pub name: String,
    pub condition: String,
    pub angle: String,
    pub degrees: (Q, bool, Q, bool),
    pub vars: Vec<VarBound>,
    pub minors: Vec<RatFunc>,
    /// Failure families ([`crate::failure`]): the failed rotors (from 1).
    pub failed: Option<Vec<usize>>,
    /// Variables standing for square roots, with their squares (r2 ↦ 2).
    pub radicals: Vec<(String, Q)>,
}

fn err(e: impl std::fmt::Display) -> ProofError {
    ProofError(e.to_string())
}

fn build(a: &Airframe, name: &str, angle_name: &str, var: &str, deg: (Q, bool, Q, bool)) -> Result<Family, ProofError> {
    let model = airframe_model(a).map_err(err)?;
    let t = Angle::symbol(var).map_err(err)?;
    let cond = match name {
        "hover" => Condition::hover(t),
        "cruise_x" => Condition::cruise_x(t),
        other => return Err(ProofError(format!("unknown family '{other}'"))),
    };
    let inter = symbolic_interactor(&model, &cond).map_err(err)?;
    let minors = leading_minors(&inter.kp).map_err(err)?;
    let interval = angle::half_tan_interval(&deg.0, deg.1, &deg.2, deg.3).map_err(ProofError)?;
    Ok(Family {
        name: name.to_string(),
        condition: format!("{name}({angle_name} symbolic, {var} = tan({angle_name}/2))"),
        angle: angle_name.to_string(),
        degrees: deg,
        vars: vec![VarBound { name: var.to_string(), interval }],
        minors,
        failed: None,
        radicals: vec![],
    })
}

/// Hover with ψ symbolic over the given degree bounds.
pub fn hover(a: &Airframe, deg: (Q, bool, Q, bool)) -> Result<Family, ProofError> {
    build(a, "hover", "psi", "t_psi", deg)
}

/// Cruise along x_E with θ symbolic over the given degree bounds.
pub fn cruise_x(a: &Airframe, deg: (Q, bool, Q, bool)) -> Result<Family, ProofError> {
    build(a, "cruise_x", "theta", "t_theta", deg)
}

/// The open interval (−90°, 90°).
pub fn open_quarter() -> (Q, bool, Q, bool) {
    (Q::from(-90), true, Q::from(90), true)
}

/// The quadrotor at the general fixed attitude with φ, θ, ψ symbolic over
/// `deg` each and each named parameter (m, J_x, J_y, J_z) symbolic over its
/// closed range (the others, c_t, c_r, g, are the airframe's).
pub fn fixed_attitude_box(a: &Airframe, deg: (Q, bool, Q, bool), params: &[(&str, Q, Q)]) -> Result<Family, ProofError> {
    use rotorproof_dynamics::{Model, Param, Params};
    use rotorproof_poly::Interval;
    let mut p = Params::symbolic().with(Param::Ct, a.c_t.clone()).with(Param::Cr, a.c_r.clone()).with(Param::Gravity, a.g.clone());
    let [jx, jy, jz] = a.inertia.clone();
    for (param, name, value) in [(Param::Mass, "m", a.mass.clone()), (Param::Jx, "J_x", jx), (Param::Jy, "J_y", jy), (Param::Jz, "J_z", jz)] {
        if !params.iter().any(|(n, _, _)| *n == name) {
            p = p.with(param, value);
        }
    }
    let model = Model::under_actuated(rotorproof_design::airframe_drag(a)).with_params(&p).map_err(err)?;
    let names = ["t_phi", "t_theta", "t_psi"];
    let angles: Vec<Angle> = names.iter().map(|n| Angle::symbol(n)).collect::<Result<_, _>>().map_err(err)?;
    let cond = Condition::fixed_attitude(angles[0].clone(), angles[1].clone(), angles[2].clone());
    let inter = symbolic_interactor(&model, &cond).map_err(err)?;
    let minors = leading_minors(&inter.kp).map_err(err)?;
    let t = angle::half_tan_interval(&deg.0, deg.1, &deg.2, deg.3).map_err(ProofError)?;
    let mut vars: Vec<VarBound> = names.iter().map(|n| VarBound { name: n.to_string(), interval: t.clone() }).collect();
    for (n, lo, hi) in params {
        if lo >= hi {
            return Err(ProofError(format!("the range of {n} is empty")));
        }
        vars.push(VarBound { name: n.to_string(), interval: Interval::closed(lo.clone(), hi.clone()) });
    }
    let ranges: Vec<String> = params.iter().map(|(n, lo, hi)| format!("{n} ∈ [{lo}, {hi}]")).collect();
    Ok(Family {
        name: "fixed_attitude".into(),
        condition: format!("fixed_attitude(phi, theta, psi symbolic, t_* = tan(*/2); {})", ranges.join(", ")),
        angle: "phi, theta, psi".into(),
        degrees: deg,
        vars,
        minors,
        failed: None,
        radicals: vec![],
    })
}

/// The Done-when box: m ∈ [1.5, 3] kg, J_x, J_y ∈ [0.004, 0.008], J_z ∈ [0.007, 0.012] kg·m².
pub fn done_when_params() -> Vec<(&'static str, Q, Q)> {
    vec![
        ("m", Q::new(3, 2), Q::from(3)),
        ("J_x", Q::new(4, 1000), Q::new(8, 1000)),
        ("J_y", Q::new(4, 1000), Q::new(8, 1000)),
        ("J_z", Q::new(7, 1000), Q::new(12, 1000)),
    ]
}

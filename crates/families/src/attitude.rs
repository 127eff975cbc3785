//! The attitude families: the airframe's model with its numeric
//! parameters, one attitude angle symbolic (its half-angle tangent a
//! variable), or the general fixed attitude with parameters over intervals,
//! and the leading principal minors of the symbolic K_p.

use rotorproof_airframe::Airframe;
use rotorproof_design::{airframe_model, symbolic_interactor};
use rotorproof_dynamics::{Angle, Condition};
use rotorproof_field::Q;
use rotorproof_interactor::leading_minors;
use rotorproof_multipoly::RatFunc;
use rotorproof_proof::{ProofError, VarBound, angle};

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

fn build(
    a: &Airframe,
    name: &str,
    angle_name: &str,
    var: &str,
    deg: (Q, bool, Q, bool),
) -> Result<Family, ProofError> {
    let model = airframe_model(a).map_err(err)?;
    let t = Angle::symbol(var).map_err(err)?;
    let cond = match name {
        "hover" => Condition::hover(t),
        "cruise_x" => Condition::cruise_x(t),
        "cruise_y" => Condition::cruise_y(t),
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
        vars: vec![VarBound {
            name: var.to_string(),
            interval,
        }],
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

/// Cruise along y_E (4.40) with φ symbolic over the given degree bounds.
pub fn cruise_y(a: &Airframe, deg: (Q, bool, Q, bool)) -> Result<Family, ProofError> {
    build(a, "cruise_y", "phi", "t_phi", deg)
}

/// The open interval (−90°, 90°).
pub fn open_quarter() -> (Q, bool, Q, bool) {
    (Q::from(-90), true, Q::from(90), true)
}

/// The quadrotor at the general fixed attitude with φ, θ, ψ symbolic over
/// `deg` each and each named parameter (m, J_x, J_y, J_z) symbolic over its
/// closed range (the others, c_t, c_r, g, are the airframe's).
pub fn fixed_attitude_box(
    a: &Airframe,
    deg: (Q, bool, Q, bool),
    params: &[(&str, Q, Q)],
) -> Result<Family, ProofError> {
    use rotorproof_poly::Interval;
    if let Some((n, _, _)) = params.iter().find(|(_, lo, hi)| lo >= hi) {
        return Err(ProofError(format!("the range of {n} is empty")));
    }
    let ranges: Vec<(&str, Interval)> = params
        .iter()
        .map(|(n, lo, hi)| (*n, Interval::closed(lo.clone(), hi.clone())))
        .collect();
    fixed_attitude(a, deg, &ranges)
}

/// The general fixed attitude (4.54) with φ, θ, ψ symbolic over `deg` each
/// and each named parameter (any of m, J_x, J_y, J_z, g) symbolic over its
/// interval, open, closed or unbounded (e.g. m ∈ (0, ∞)); the others are
/// the airframe's. On the open cube (−90°, 90°)³ every minor is a product of
/// one-signed factors (cosines 1 − t², 1 + t², the parameters), which the
/// factored method proves for every positive m, J, g.
pub fn fixed_attitude(
    a: &Airframe,
    deg: (Q, bool, Q, bool),
    params: &[(&str, rotorproof_poly::Interval)],
) -> Result<Family, ProofError> {
    use rotorproof_dynamics::{Model, Param, Params};
    let mut p = Params::symbolic()
        .with(Param::Ct, a.c_t.clone())
        .with(Param::Cr, a.c_r.clone());
    let [jx, jy, jz] = a.inertia.clone();
    let numeric = [
        (Param::Mass, "m", a.mass.clone()),
        (Param::Jx, "J_x", jx),
        (Param::Jy, "J_y", jy),
        (Param::Jz, "J_z", jz),
        (Param::Gravity, "g", a.g.clone()),
    ];
    if let Some((n, _)) = params
        .iter()
        .find(|(n, _)| !numeric.iter().any(|(_, m, _)| m == n))
    {
        return Err(ProofError(format!(
            "'{n}' is not one of m, J_x, J_y, J_z, g"
        )));
    }
    for (param, name, value) in numeric {
        if !params.iter().any(|(n, _)| *n == name) {
            p = p.with(param, value);
        }
    }
    let model = Model::under_actuated(rotorproof_design::airframe_drag(a))
        .with_params(&p)
        .map_err(err)?;
    let names = ["t_phi", "t_theta", "t_psi"];
    let angles: Vec<Angle> = names
        .iter()
        .map(|n| Angle::symbol(n))
        .collect::<Result<_, _>>()
        .map_err(err)?;
    let cond = Condition::fixed_attitude(angles[0].clone(), angles[1].clone(), angles[2].clone());
    let inter = symbolic_interactor(&model, &cond).map_err(err)?;
    let minors = leading_minors(&inter.kp).map_err(err)?;
    let t = angle::half_tan_interval(&deg.0, deg.1, &deg.2, deg.3).map_err(ProofError)?;
    let mut vars: Vec<VarBound> = names
        .iter()
        .map(|n| VarBound {
            name: n.to_string(),
            interval: t.clone(),
        })
        .collect();
    for (n, iv) in params {
        if iv.is_empty() {
            return Err(ProofError(format!("the range of {n} is empty")));
        }
        vars.push(VarBound {
            name: n.to_string(),
            interval: iv.clone(),
        });
    }
    let ranges: Vec<String> = params
        .iter()
        .map(|(n, iv)| format!("{n} ∈ {}", interval_text(iv)))
        .collect();
    Ok(Family {
        name: "fixed_attitude".into(),
        condition: format!(
            "fixed_attitude(phi, theta, psi symbolic, t_* = tan(*/2); {})",
            ranges.join(", ")
        ),
        angle: "phi, theta, psi".into(),
        degrees: deg,
        vars,
        minors,
        failed: None,
        radicals: vec![],
    })
}

/// "[a, b]", "(a, b)", "(0, +inf)" and the like.
pub fn interval_text(iv: &rotorproof_poly::Interval) -> String {
    use rotorproof_poly::Bound::*;
    let lo = match &iv.lo {
        Open(x) => format!("({x}"),
        Closed(x) => format!("[{x}"),
        _ => "(-inf".into(),
    };
    let hi = match &iv.hi {
        Open(x) => format!("{x})"),
        Closed(x) => format!("{x}]"),
        _ => "+inf)".into(),
    };
    format!("{lo}, {hi}")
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

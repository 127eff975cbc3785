//! The compensated gain K_pc of (7.11): K_p of G(s)·W_c(s) with the thrust
//! lag W_c = diag(1/(s+2)², 1, 1, 1) of the design crate, at hover with ψ
//! symbolic and in cruise along x_E with θ symbolic. The compensator is
//! realised in series with the symbolic plant and the interactor is
//! recomputed from the compensated (A, B, C), as the design stage does at
//! numeric conditions.

use crate::Family;
use rotorproof_airframe::Airframe;
use rotorproof_design::{airframe_model, default_shift, symbolic_plant, thrust_lag_compensator};
use rotorproof_dynamics::{Angle, Condition};
use rotorproof_field::Q;
use rotorproof_interactor::{compensate, leading_minors};
use rotorproof_multipoly::RatFunc;
use rotorproof_poly::RatFn;
use rotorproof_proof::{ProofError, VarBound, angle};

fn err(e: impl std::fmt::Display) -> ProofError {
    ProofError(e.to_string())
}

/// W_c with its rational coefficients embedded in Q(symbols).
fn compensator() -> Result<Vec<RatFn<RatFunc>>, ProofError> {
    thrust_lag_compensator()
        .iter()
        .map(|w| {
            let up = |p: &rotorproof_poly::Poly<Q>| p.map(|c| RatFunc::constant(c.clone()));
            RatFn::new(up(w.numer()), up(w.denom()))
                .ok_or_else(|| ProofError("W_c has a zero denominator".into()))
        })
        .collect()
}

/// K_pc's minors at `base` ("hover": ψ symbolic; "cruise_x": θ symbolic)
/// over the degree bounds `deg`.
pub fn compensated(
    a: &Airframe,
    base: &str,
    deg: (Q, bool, Q, bool),
) -> Result<Family, ProofError> {
    let (angle_name, var) = match base {
        "hover" => ("psi", "t_psi"),
        "cruise_x" => ("theta", "t_theta"),
        other => {
            return Err(ProofError(format!(
                "no compensated family '{other}' (hover, cruise_x)"
            )));
        }
    };
    let t = Angle::symbol(var).map_err(err)?;
    let cond = if base == "hover" {
        Condition::hover(t)
    } else {
        Condition::cruise_x(t)
    };
    let plant = symbolic_plant(&airframe_model(a).map_err(err)?, &cond).map_err(err)?;
    let report = compensate(&[plant], &compensator()?, &default_shift()).map_err(err)?;
    let inter = report
        .interactors
        .into_iter()
        .next()
        .ok_or_else(|| ProofError("no interactor".into()))?
        .map_err(err)?;
    let minors = leading_minors(&inter.kp).map_err(err)?;
    let interval = angle::half_tan_interval(&deg.0, deg.1, &deg.2, deg.3).map_err(ProofError)?;
    Ok(Family {
        name: format!("{base}_compensated"),
        condition: format!(
            "{base}({angle_name} symbolic, {var} = tan({angle_name}/2)), K_pc of G·W_c, W_c = diag(1/(s+2)^2, 1, 1, 1)"
        ),
        angle: angle_name.into(),
        degrees: deg,
        vars: vec![VarBound {
            name: var.into(),
            interval,
        }],
        minors,
        failed: None,
        radicals: vec![],
    })
}

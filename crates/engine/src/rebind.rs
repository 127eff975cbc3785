//! `check-cert --model`: binds a re-verified certificate to a model by
//! rebuilding every family's minors from the model, independently of the
//! prover's family code (crates/families is not used): the symbolic K_p comes
//! from the design crate's pipeline (dynamics → linearization → interactor,
//! the path `verify` uses, here at a symbolic condition), the failure
//! families' M_σ = C_a(I − σ)·C_d is formed here from the airframe's C_a and
//! distributor (the model's, else C_aᵀ(C_a·C_aᵀ)⁻¹), √2 and √3 are written
//! as r2 and r3, and each Δ_k is the determinant of the leading k × k block.
//! Minors are compared as rational functions (exact equality), the model
//! name and the failure geometry as exact values.

use rotorproof_airframe::Airframe;
use rotorproof_certcheck::{Family, Summary};
use rotorproof_design::{
    airframe_drag, airframe_model, default_shift, symbolic_interactor, symbolic_plant,
    thrust_lag_compensator,
};
use rotorproof_dynamics::{Angle, Condition, Model, Param, Params};
use rotorproof_field::{Field, Q23};
use rotorproof_interactor::compensate;
use rotorproof_matrix::Matrix;
use rotorproof_multipoly::RatFunc;
use rotorproof_poly::RatFn;

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

fn angle(name: &str) -> Result<Angle, String> {
    Angle::symbol(name).map_err(err)
}

/// The model with the fixed-attitude family's box parameters symbolic.
fn box_model(a: &Airframe, fam: &Family) -> Result<Model, String> {
    let symbolic = |n: &str| fam.variables.iter().any(|v| v.name == n);
    let [jx, jy, jz] = a.inertia.clone();
    let mut p = Params::symbolic()
        .with(Param::Ct, a.c_t.clone())
        .with(Param::Cr, a.c_r.clone());
    for (param, name, value) in [
        (Param::Mass, "m", a.mass.clone()),
        (Param::Jx, "J_x", jx),
        (Param::Jy, "J_y", jy),
        (Param::Jz, "J_z", jz),
        (Param::Gravity, "g", a.g.clone()),
    ] {
        if !symbolic(name) {
            p = p.with(param, value);
        }
    }
    Model::under_actuated(airframe_drag(a))
        .with_params(&p)
        .map_err(err)
}

/// The symbolic K_p of the family's condition (K_pc of G·W_c for the
/// compensated families).
fn kp(a: &Airframe, fam: &Family) -> Result<Matrix<RatFunc>, String> {
    let psi_symbolic = fam.variables.iter().any(|v| v.name == "t_psi");
    let (model, cond) = match fam.name.as_str() {
        "hover" | "hover_compensated" if psi_symbolic => (
            airframe_model(a).map_err(err)?,
            Condition::hover(angle("t_psi")?),
        ),
        "hover" => (
            airframe_model(a).map_err(err)?,
            Condition::hover(Angle::zero()),
        ),
        "cruise_x" | "cruise_x_compensated" => (
            airframe_model(a).map_err(err)?,
            Condition::cruise_x(angle("t_theta")?),
        ),
        "cruise_y" => (
            airframe_model(a).map_err(err)?,
            Condition::cruise_y(angle("t_phi")?),
        ),
        "vertical_climb" => (
            airframe_model(a).map_err(err)?,
            Condition::vertical_climb(RatFunc::var("zdot")),
        ),
        "fixed_attitude" => (
            box_model(a, fam)?,
            Condition::fixed_attitude(angle("t_phi")?, angle("t_theta")?, angle("t_psi")?),
        ),
        other => return Err(format!("no rebuild for family '{other}'")),
    };
    if fam.name.ends_with("_compensated") {
        return compensated_kp(&model, &cond);
    }
    Ok(symbolic_interactor(&model, &cond).map_err(err)?.kp)
}

/// K_pc of G·W_c, W_c the design crate's thrust lag (7.11), from the
/// symbolic plant at `cond`.
fn compensated_kp(model: &Model, cond: &Condition) -> Result<Matrix<RatFunc>, String> {
    let lift =
        |p: &rotorproof_poly::Poly<rotorproof_field::Q>| p.map(|c| RatFunc::constant(c.clone()));
    let wc: Option<Vec<RatFn<RatFunc>>> = thrust_lag_compensator()
        .iter()
        .map(|w| RatFn::new(lift(w.numer()), lift(w.denom())))
        .collect();
    let wc = wc.ok_or("W_c has a zero denominator")?;
    let plant = symbolic_plant(model, cond).map_err(err)?;
    let report = compensate(&[plant], &wc, &default_shift()).map_err(err)?;
    let inter = report
        .interactors
        .into_iter()
        .next()
        .ok_or("no interactor")?
        .map_err(err)?;
    Ok(inter.kp)
}

/// a + b√2 + c√3 + d√6 ↦ a + b·r2 + c·r3 + d·r2·r3.
fn lift(x: &Q23) -> RatFunc {
    let [a, b, c, d] = x.coords().clone().map(RatFunc::constant);
    let (r2, r3) = (RatFunc::var("r2"), RatFunc::var("r3"));
    a + b * r2.clone() + c * r3.clone() + d * r2 * r3
}

/// C_d: the model's distributor, else the minimum-norm right inverse of C_a.
fn distributor(a: &Airframe) -> Result<Matrix<Q23>, String> {
    if let Some(d) = &a.distributor {
        return Ok(d.clone());
    }
    let ca = a.effectiveness();
    let ct = ca.transpose();
    let gram = ca.checked_mul(&ct).map_err(err)?;
    let inv = gram.inverse().ok_or("C_a has rank < 4: no distributor")?;
    ct.checked_mul(&inv).map_err(err)
}

/// Δ_1 … Δ_n of `m`, each the determinant of its leading block.
fn minors(m: &Matrix<RatFunc>) -> Vec<RatFunc> {
    (1..=m.rows().min(m.cols()))
        .map(|k| {
            m.submatrix(&(0..k).collect::<Vec<_>>(), &(0..k).collect::<Vec<_>>())
                .determinant()
        })
        .collect()
}

/// The family's minors rebuilt from the model.
/// `base` keeps the K_p of the failure families' conditions (one per name,
/// shared by all their patterns).
pub fn rebuild(
    a: &Airframe,
    fam: &Family,
    base: &mut Vec<(String, Matrix<RatFunc>)>,
) -> Result<Vec<RatFunc>, String> {
    let Some(failed) = &fam.failed else {
        return Ok(minors(&kp(a, fam)?));
    };
    let k = match base.iter().find(|(n, _)| *n == fam.name) {
        Some((_, k)) => k.clone(),
        None => {
            let k = kp(a, fam)?;
            base.push((fam.name.clone(), k.clone()));
            k
        }
    };
    let ca = a.effectiveness();
    let masked = Matrix::from_fn(ca.rows(), ca.cols(), |i, j| {
        if failed.contains(&(j + 1)) {
            Q23::zero()
        } else {
            ca[(i, j)].clone()
        }
    });
    let m = masked.checked_mul(&distributor(a)?).map_err(err)?.map(lift);
    Ok(minors(&k.checked_mul(&m).map_err(err)?))
}

/// The model's failure geometry as the certificate states it.
fn geometry_differs(a: &Airframe, s: &Summary) -> Option<String> {
    let g = s.geometry.as_ref()?;
    let ca = a.effectiveness();
    let cols: Vec<[Q23; 4]> = (0..ca.cols())
        .map(|j| std::array::from_fn(|i| ca[(i, j)].clone()))
        .collect();
    if g.columns != cols {
        return Some("failure_geometry.columns differ from the model's C_a".into());
    }
    if g.weight != a.mass.clone() * a.g.clone() {
        return Some(format!(
            "failure_geometry.weight {} is not the model's m·g",
            g.weight
        ));
    }
    if a.has_per_rotor_limits() || g.f_max.as_ref() != a.uniform_f_max() {
        return Some("failure_geometry.f_max differs from the model's thrust limit".into());
    }
    None
}

/// Ok: one line per outcome (unindented); Err: the first family (or field) that differs.
pub fn bind(a: &Airframe, s: &Summary) -> Result<Vec<String>, String> {
    if s.model != a.name {
        return Err(format!(
            "certificate model '{}' is not the model's name '{}'",
            s.model, a.name
        ));
    }
    if let Some(e) = geometry_differs(a, s) {
        return Err(e);
    }
    let mut lines = Vec::new();
    let mut bound = 0;
    let mut base = Vec::new();
    for (i, fam) in s.families.iter().enumerate() {
        match rebuild(a, fam, &mut base) {
            Ok(rebuilt) if rebuilt.len() != fam.minors.len() => {
                return Err(format!(
                    "families[{i}] ({}): the model gives {} minors, the certificate {}",
                    fam.label(),
                    rebuilt.len(),
                    fam.minors.len()
                ));
            }
            Ok(rebuilt) => {
                if let Some(k) = rebuilt
                    .iter()
                    .zip(&fam.minors)
                    .position(|(r, m)| !m.equals_ratfunc(r))
                {
                    let m = &fam.minors[k];
                    let stored = RatFunc::new(m.numer.clone(), m.denom.clone())
                        .map_or_else(|| "?".to_string(), |r| r.to_string());
                    let (model, stored) =
                        rotorproof_field::quote_difference(&rebuilt[k].to_string(), &stored);
                    return Err(format!(
                        "families[{i}] ({}): Δ{} differs from the model's {model} (certificate {stored})",
                        fam.label(),
                        k + 1,
                    ));
                }
                bound += 1;
            }
            Err(e) => lines.push(format!("{}: not rebound ({e})", fam.label())),
        }
    }
    lines.insert(
        0,
        format!(
            "bound: name, {}minors of {bound} of {} families rebuilt from the model and equal",
            if s.geometry.is_some() {
                "failure geometry, "
            } else {
                ""
            },
            s.families.len()
        ),
    );
    Ok(lines)
}

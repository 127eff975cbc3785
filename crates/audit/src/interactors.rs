//! The printed ξ_m, K_p (K_pc) and sign claims of Ch. 4 and §7.2 against the
//! symbolic derivation: the linearized model at the condition with every
//! parameter and the operating angles symbolic (t = tan(angle/2)), the
//! interactor from its Markov parameters, and the minors' signs by exact
//! certificate under m, J_x, J_y, J_z, g > 0 (and the stated angle range).

use crate::expr::parse_expr;
use crate::finding::{Finding, finding, str_of};
use rotorproof_design::{DRAG, certify_sign, default_shift, symbolic_plant};
use rotorproof_dynamics::{Angle, Condition, Model, RatFunc};
use rotorproof_field::Field;
use rotorproof_interactor::{Interactor, compensate, lag, left_interactor_with_shift};
use rotorproof_matrix::Matrix;
use rotorproof_poly::RatFn;
use serde_json::Value;

/// Parameters a sign certificate may assume positive.
pub(crate) const POSITIVE: [&str; 5] = ["m", "J_x", "J_y", "J_z", "g"];
/// Parameter symbols a claim may use (s only inside ξ_m).
const PARAMS: [&str; 10] = [
    "m", "g", "J_x", "J_y", "J_z", "c_t", "c_r", "zdot_o", "s", "b",
];

/// The condition of a claim with its symbolic angles.
pub(crate) struct Setup {
    pub(crate) model: Model,
    pub(crate) cond: Condition,
    /// The attitude angles the condition leaves symbolic ("psi", ...).
    pub(crate) angles: Vec<&'static str>,
    pub(crate) compensated: bool,
}

pub(crate) fn t_var(angle: &str) -> String {
    format!("t_{angle}")
}

pub(crate) fn sym(angle: &str) -> Result<Angle, String> {
    Angle::symbol(&t_var(angle)).map_err(|e| e.to_string())
}

/// The named condition with each symbolic angle given by `angle` (its
/// half-angle tangent may be any expression, e.g. 1/u for angles near 180°).
pub(crate) fn condition(
    name: &str,
    angle: &dyn Fn(&str) -> Result<Angle, String>,
) -> Result<(Condition, Vec<&'static str>), String> {
    Ok(match name {
        "hover" => (Condition::hover(angle("psi")?), vec!["psi"]),
        "vertical_climb" => (Condition::vertical_climb(RatFunc::var("zdot_o")), vec![]),
        "cruise_x" => (Condition::cruise_x(angle("theta")?), vec!["theta"]),
        "cruise_y" => (Condition::cruise_y(angle("phi")?), vec!["phi"]),
        "fixed_attitude" => (
            Condition::fixed_attitude(angle("phi")?, angle("theta")?, angle("psi")?),
            vec!["phi", "theta", "psi"],
        ),
        "full_hover" => (Condition::full_hover(), vec![]),
        "full_yaw" => (Condition::full_yaw(angle("psi")?), vec!["psi"]),
        "full_pitch" => (Condition::full_pitch(angle("theta")?), vec!["theta"]),
        "full_roll" => (Condition::full_roll(angle("phi")?), vec!["phi"]),
        other => return Err(format!("claims: unknown condition '{other}'")),
    })
}

pub(crate) fn model_of(name: &str) -> Result<Model, String> {
    match name {
        "under" => Ok(Model::under_actuated(DRAG)),
        "full" => Ok(Model::fully_actuated(DRAG)),
        other => Err(format!("claims: unknown model '{other}'")),
    }
}

pub(crate) fn compensated(c: &Value) -> Result<bool, String> {
    match c["compensator"].as_str() {
        None => Ok(false),
        Some("thrust_lag") => Ok(true),
        Some(other) => Err(format!("claims: unknown compensator '{other}'")),
    }
}

pub(crate) fn setup(c: &Value) -> Result<Setup, String> {
    let model = model_of(&str_of(c, "model")?)?;
    let (cond, angles) = condition(&str_of(c, "condition")?, &|a| sym(a))?;
    Ok(Setup {
        model,
        cond,
        angles,
        compensated: compensated(c)?,
    })
}

/// ξ_m and K_p (K_pc of G·W_c with W_c = diag(1/(s+2)², 1, 1, 1) when
/// compensated; K_pc does not depend on the b of (7.11)).
pub(crate) fn derive(s: &Setup) -> Result<Interactor<RatFunc>, String> {
    let plant = symbolic_plant(&s.model, &s.cond).map_err(|e| e.to_string())?;
    let shift = default_shift();
    if !s.compensated {
        return left_interactor_with_shift(plant.a(), plant.b(), plant.c(), &shift)
            .map_err(|e| e.to_string());
    }
    let w: Vec<RatFn<RatFunc>> = vec![
        lag(&RatFunc::from(2), 2),
        RatFn::one(),
        RatFn::one(),
        RatFn::one(),
    ];
    let report = compensate(&[plant], &w, &shift).map_err(|e| e.to_string())?;
    report
        .interactors
        .into_iter()
        .next()
        .ok_or("no interactor")?
        .map_err(|e| e.to_string())
}

/// S_a, C_a, T_a of the condition's angles in t_a; the parameters as symbols.
pub(crate) fn symbol(angles: &[&str], name: &str) -> Option<RatFunc> {
    if PARAMS.contains(&name) {
        return Some(RatFunc::var(name));
    }
    let (f, angle) = name.split_once('_')?;
    if !angles.contains(&angle) {
        return None;
    }
    let t = RatFunc::var(t_var(angle).as_str());
    let t2 = t.clone() * t.clone();
    let two_t = RatFunc::from(2) * t;
    match f {
        "S" => two_t.checked_div(&(RatFunc::one() + t2)),
        "C" => (RatFunc::one() - t2.clone()).checked_div(&(RatFunc::one() + t2)),
        "T" => two_t.checked_div(&(RatFunc::one() - t2)),
        _ => None,
    }
}

pub(crate) fn text_matrix(
    c: &Value,
    key: &str,
    angles: &[&str],
) -> Result<Vec<Vec<(String, RatFunc)>>, String> {
    let rows = c[key]
        .as_array()
        .ok_or_else(|| format!("claims: '{key}' must be an array of rows"))?;
    rows.iter()
        .map(|r| {
            let cells = r
                .as_array()
                .ok_or("claims: a matrix row must be an array")?;
            cells
                .iter()
                .map(|x| {
                    let text = x.as_str().ok_or("claims: matrix entries are strings")?;
                    let value = parse_expr(text, &|n| symbol(angles, n))
                        .map_err(|e| format!("claims: {e}"))?;
                    Ok((text.to_string(), value))
                })
                .collect()
        })
        .collect()
}

/// The derived entry in terms of the printed one where a power of a cosine
/// (or a sign) explains the difference, else as a parameter expression times
/// sines, cosines and tangents when one fits, else in full.
fn explain(derived: &RatFunc, text: &RatFunc, text_str: &str, angles: &[&str]) -> String {
    if derived.is_zero() {
        return "0".to_string();
    }
    if let Some(ratio) = derived.checked_div(text) {
        if (ratio.clone() + RatFunc::one()).is_zero() {
            return format!("-({text_str})");
        }
        for a in angles {
            for k in [1i32, 2, -1, -2] {
                if (ratio.clone() - trig_power(angles, "C", a, k)).is_zero() {
                    return format!("({text_str}){}", factor_text("C", a, k));
                }
            }
        }
    }
    if let Some(form) = trig_form(derived, angles) {
        return form;
    }
    let vars = angles
        .iter()
        .map(|a| format!("t_{a} = tan({a}/2)"))
        .collect::<Vec<_>>();
    if vars.is_empty() {
        derived.to_string()
    } else {
        format!("{derived} (in {})", vars.join(", "))
    }
}

/// f_a^k for f ∈ {S, C, T}.
fn trig_power(angles: &[&str], f: &str, a: &str, k: i32) -> RatFunc {
    let base = symbol(angles, &format!("{f}_{a}")).unwrap_or_else(RatFunc::one);
    let p = Field::pow(&base, k.unsigned_abs());
    if k >= 0 {
        p
    } else {
        p.inv().unwrap_or_default()
    }
}

fn factor_text(f: &str, a: &str, k: i32) -> String {
    let pow = if k.abs() == 2 { "²" } else { "" };
    format!("{}{f}_{a}{pow}", if k > 0 { "·" } else { "/" })
}

/// `derived` = (expression free of angles)·Π f_a^k, searched over
/// f ∈ {C, S·C^k, T·C^k} per angle (one angle) or cosine powers (several).
fn trig_form(derived: &RatFunc, angles: &[&str]) -> Option<String> {
    let t_vars: Vec<_> = angles
        .iter()
        .map(|a| rotorproof_multipoly::Var::new(&t_var(a)))
        .collect();
    let mut candidates: Vec<Vec<(&str, &str, i32)>> = vec![Vec::new()];
    for a in angles {
        let mut next = Vec::new();
        for c in &candidates {
            for k in [0, 1, -1, 2, -2] {
                let extra: &[(&str, i32)] = if angles.len() == 1 {
                    &[("", 0), ("S", 1), ("T", 1)]
                } else {
                    &[("", 0)]
                };
                for (f, j) in extra {
                    let mut c = c.clone();
                    if k != 0 {
                        c.push(("C", *a, k));
                    }
                    if *j != 0 {
                        c.push((f, *a, *j));
                    }
                    next.push(c);
                }
            }
        }
        candidates = next;
    }
    candidates.sort_by_key(|c| c.iter().map(|(_, _, k)| k.abs()).sum::<i32>());
    for c in candidates {
        let factor: RatFunc = c
            .iter()
            .map(|(f, a, k)| trig_power(angles, f, a, *k))
            .product();
        let rest = derived.checked_div(&factor)?;
        if rest.variables().iter().all(|v| !t_vars.contains(v)) {
            let fs: String = c.iter().map(|(f, a, k)| factor_text(f, a, *k)).collect();
            return Some(if fs.is_empty() {
                rest.to_string()
            } else {
                format!("({rest}){fs}")
            });
        }
    }
    None
}

pub(crate) fn compare_matrix(
    text: &[Vec<(String, RatFunc)>],
    derived: &Matrix<RatFunc>,
    angles: &[&str],
) -> Vec<String> {
    let (rows, cols) = derived.shape();
    if text.len() != rows || text.iter().any(|r| r.len() != cols) {
        return vec![format!("shape differs: derived {rows}×{cols}")];
    }
    let mut d = Vec::new();
    for (i, row) in text.iter().enumerate() {
        for (j, (s, v)) in row.iter().enumerate() {
            let got = &derived[(i, j)];
            if !(got.clone() - v.clone()).is_zero() {
                d.push(format!(
                    "entry ({}, {}): text {s}, derived {}",
                    i + 1,
                    j + 1,
                    explain(got, v, s, angles)
                ));
            }
        }
    }
    d
}

/// ξ_m as rational functions of s.
pub(crate) fn xi_in_s(x: &Interactor<RatFunc>) -> Matrix<RatFunc> {
    let s = RatFunc::var("s");
    x.xi.map(|p| p.eval(&s))
}

fn compare_signs(c: &Value, x: &Interactor<RatFunc>, setup: &Setup) -> Result<Vec<String>, String> {
    let stated = str_of(c, "signs")?;
    let in_range = c["angles_in_range"].as_bool().unwrap_or(false);
    let units: Vec<String> = if in_range {
        setup.angles.iter().map(|a| t_var(a)).collect()
    } else {
        Vec::new()
    };
    let units: Vec<&str> = units.iter().map(String::as_str).collect();
    let minors = x.minors();
    if stated.chars().count() != minors.len() {
        return Ok(vec![format!(
            "{} minors derived, {} signs printed",
            minors.len(),
            stated.chars().count()
        )]);
    }
    let mut d = Vec::new();
    for (k, (m, want)) in minors.iter().zip(stated.chars()).enumerate() {
        match certify_sign(m, &POSITIVE, &units) {
            Some(s) if s.symbol() == want => {}
            Some(s) => d.push(format!("Δ_{}: text {want}, derived {} (Δ_{} = {m})", k + 1, s.symbol(), k + 1)),
            None => d.push(format!(
                "Δ_{} = {m} has no sign fixed by the stated conditions (m, J, g > 0{}): text {want}",
                k + 1,
                if in_range { ", angles in (-90°, 90°)" } else { "" }
            )),
        }
    }
    Ok(d)
}

/// One claim of the `interactors` list.
pub(crate) fn interactor_claim(c: &Value) -> Result<Finding, String> {
    let s = setup(c)?;
    let x = derive(&s)?;
    let what = match str_of(c, "claim")?.as_str() {
        "xi" => (
            "ξ_m",
            compare_matrix(
                &text_matrix(c, "matrix", &s.angles)?,
                &xi_in_s(&x),
                &s.angles,
            ),
        ),
        "kp" => (
            "K_p",
            compare_matrix(&text_matrix(c, "matrix", &s.angles)?, &x.kp, &s.angles),
        ),
        "signs" => ("signs", compare_signs(c, &x, &s)?),
        other => return Err(format!("claims: unknown claim '{other}'")),
    };
    let (name, details) = what;
    let ok = format!(
        "agrees: {name} derived from the linearized model with every parameter and angle symbolic"
    );
    finding(c, details, &ok)
}

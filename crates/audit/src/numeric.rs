//! Printed numeric gain matrices ((7.63)–(7.65)): K_pc of the built-in
//! quadrotor (Table 6.1 parameters) with W_c at an attitude angle in radians.
//! K_pc is derived symbolically in t = tan(α/2); t is enclosed in a rational
//! interval [t⁻, t⁺] from alternating Taylor bounds of sin and cos (the angle
//! is a rational number of radians, so the enclosure is rigorous), every
//! entry is evaluated exactly at the midpoint and compared with the printed
//! decimal to half a unit of its last printed digit (the only comparison a
//! rounded number allows), and the signs of the minors are proved by the
//! prover on the whole enclosure. The printed matrix's own minors are also
//! computed, exactly from the printed decimals.

use crate::finding::{Finding, Verdict, str_of};
use crate::ranges::{Piece, interactor_at, quad_model};
use rotorproof_dynamics::Angle;
use rotorproof_field::{Field, OrderedField, Q};
use rotorproof_interactor::{leading_minors, sign_pattern};
use rotorproof_matrix::Matrix;
use rotorproof_multipoly::Var;
use rotorproof_poly::Interval;
use rotorproof_proof::{Limits, MinorOutcome, VarBound, prove_pattern};
use serde_json::Value;
use std::collections::BTreeMap;

/// Σ_{k ≤ n} (−1)^k x^{2k+odd}/(2k+odd)!: sin for `odd` = 1, cos for 0.
fn partial(x: &Q, odd: i64, n: i64) -> Q {
    let mut term = if odd == 1 { x.clone() } else { Q::one() };
    let mut sum = term.clone();
    for k in 1..=n {
        let j = 2 * k + odd;
        term = -(term * x.clone() * x.clone()) / Q::from((j - 1) * j);
        sum = sum + term.clone();
    }
    sum
}

/// [tan⁻, tan⁺] ∋ tan x for a rational 0 ≤ x ≤ 1: consecutive partial sums
/// bracket sin and cos (alternating, decreasing terms), and cos > 0.
fn tan_enclosure(x: &Q) -> (Q, Q) {
    let (s_lo, s_hi) = (partial(x, 1, 9), partial(x, 1, 8));
    let (c_lo, c_hi) = (partial(x, 0, 9), partial(x, 0, 8));
    (s_lo / c_hi, s_hi / c_lo)
}

/// Half a unit of the last printed digit of a decimal.
fn half_unit(printed: &str) -> Q {
    let decimals = printed.split_once('.').map_or(0, |(_, f)| f.len()) as u32;
    Q::new(1, 2) / Field::pow(&Q::from(10), decimals)
}

fn printed_matrix(c: &Value) -> Result<Vec<Vec<(String, Q)>>, String> {
    let rows = c["matrix"]
        .as_array()
        .ok_or("claims: 'matrix' must be an array of rows")?;
    rows.iter()
        .map(|r| {
            r.as_array()
                .ok_or("claims: a matrix row must be an array")?
                .iter()
                .map(|x| {
                    let s = x.as_str().ok_or("claims: matrix entries are strings")?;
                    Ok((
                        s.to_string(),
                        Q::parse(s).map_err(|e| format!("claims: '{s}': {e}"))?,
                    ))
                })
                .collect()
        })
        .collect()
}

/// The claim's angle variable `t_<angle>` and a rational enclosure [lo, hi]
/// of tan(x/2) for its "radians" x ∈ [0, 1].
fn half_tangent_of(c: &Value) -> Result<(String, Q, Q), String> {
    let angle = str_of(c, "angle")?;
    let x = Q::parse(&str_of(c, "radians")?).map_err(|e| e.to_string())?;
    if x.is_negative() || x > Q::one() {
        return Err("claims: 'radians' must be in [0, 1]".into());
    }
    let (lo, hi) = tan_enclosure(&(x / Q::from(2)));
    Ok((format!("t_{angle}"), lo, hi))
}

/// One claim of the `numeric_gains` list.
pub(crate) fn numeric_gain_claim(c: &Value) -> Result<Finding, String> {
    let angle = str_of(c, "angle")?;
    let (var, lo, hi) = half_tangent_of(c)?;
    let p = Piece::half_tangent(&var);
    let comp = crate::interactors::compensated(c)?;
    let kp = interactor_at(
        quad_model()?,
        &str_of(c, "condition")?,
        Some((&angle, &p)),
        comp,
    )?
    .kp;
    let mid = (lo.clone() + hi.clone()) / Q::from(2);
    let at: BTreeMap<Var, Q> = [(Var::new(&var), mid)].into_iter().collect();
    let printed = printed_matrix(c)?;
    if printed.len() != kp.rows() || printed.iter().any(|r| r.len() != kp.cols()) {
        return Ok(fin(
            c,
            Verdict::Differs,
            vec![format!("shape differs: derived {:?}", kp.shape())],
        ));
    }
    let mut d = entry_diffs(&printed, &kp, &at)?;
    let minors = leading_minors(&kp).map_err(|e| e.to_string())?;
    let bx = [VarBound {
        name: var.clone(),
        interval: Interval::closed(lo, hi),
    }];
    let proof = prove_pattern(&minors, &bx, &Limits::default()).map_err(|e| e.to_string())?;
    let derived = proof.pattern();
    let stated = str_of(c, "signs")?;
    let own = Matrix::from_rows(
        printed
            .iter()
            .map(|r| r.iter().map(|(_, v)| v.clone()).collect())
            .collect(),
    )
    .map_err(|e| e.to_string())?;
    let own_pattern = sign_pattern(&own.leading_principal_minors());
    let mut details = vec![format!(
        "derived minor signs {} (proved on tan(α/2) ∈ [t⁻, t⁺]); the printed matrix's own: {own_pattern}",
        derived.clone().unwrap_or_else(|| "undecided".into())
    )];
    if derived.as_deref() != Some(stated.as_str()) {
        d.push(format!(
            "printed signs {stated}, derived {}",
            derived.unwrap_or_else(|| "undecided".into())
        ));
    }
    if proof
        .outcomes
        .iter()
        .any(|o| !matches!(o, MinorOutcome::Proved { .. }))
    {
        details.push("a minor is not of one sign on the enclosure".into());
    }
    let verdict = if d.is_empty() {
        Verdict::Agrees
    } else {
        Verdict::Differs
    };
    if d.is_empty() {
        details.insert(0, "every entry agrees to the printed digits".into());
    }
    d.extend(details);
    Ok(fin(c, verdict, d))
}

fn fin(c: &Value, verdict: Verdict, details: Vec<String>) -> Finding {
    let s = |k: &str| c[k].as_str().unwrap_or("?").to_string();
    Finding {
        equation: s("equation"),
        what: s("what"),
        verdict,
        details,
    }
}

/// The printed entries that differ from `derived` at `at` beyond their
/// rounding, as lines.
fn entry_diffs(
    printed: &[Vec<(String, Q)>],
    derived: &Matrix<rotorproof_multipoly::RatFunc>,
    at: &BTreeMap<Var, Q>,
) -> Result<Vec<String>, String> {
    let mut d = Vec::new();
    for (i, row) in printed.iter().enumerate() {
        for (j, (s, v)) in row.iter().enumerate() {
            let got = derived[(i, j)].eval(at).ok_or("a pole at the angle")?;
            if (got.clone() - v.clone()).abs() > half_unit(s) {
                d.push(format!(
                    "entry ({}, {}): printed {s}, derived {:.4}",
                    i + 1,
                    j + 1,
                    got.to_f64()
                ));
            }
        }
    }
    Ok(d)
}

/// One claim of the `numeric_states` list: a printed A or B of the plant
/// with W_c (7.61) in series (state (Δx_p, Δu_1, Δu̇_1) as (7.22)–(7.23)).
pub(crate) fn numeric_state_claim(c: &Value) -> Result<Finding, String> {
    use rotorproof_design::symbolic_plant;
    use rotorproof_interactor::{lag, series_with_compensator};
    use rotorproof_poly::RatFn;
    let angle = str_of(c, "angle")?;
    let (var, lo, hi) = half_tangent_of(c)?;
    let t = Angle::from_half_tan_expr(rotorproof_multipoly::RatFunc::var(var.as_str()))
        .map_err(|e| e.to_string())?;
    let (cond, _) = crate::interactors::condition(&str_of(c, "condition")?, &|a| {
        Ok(if a == angle { t.clone() } else { Angle::zero() })
    })?;
    let plant = symbolic_plant(&quad_model()?, &cond).map_err(|e| e.to_string())?;
    let one = RatFn::one();
    let w = vec![
        lag(&rotorproof_multipoly::RatFunc::from(2), 2),
        one.clone(),
        one.clone(),
        one,
    ];
    let series = series_with_compensator(&plant, &w).map_err(|e| e.to_string())?;
    let derived = match str_of(c, "matrix_name")?.as_str() {
        "A" => series.a().clone(),
        "B" => series.b().clone(),
        other => return Err(format!("claims: unknown matrix '{other}'")),
    };
    let at: BTreeMap<Var, Q> = [(Var::new(&var), (lo + hi) / Q::from(2))]
        .into_iter()
        .collect();
    let printed = printed_matrix(c)?;
    let (rows, cols) = (printed.len(), printed.first().map_or(0, Vec::len));
    if printed.iter().any(|r| r.len() != cols) {
        return Err("claims: rows of different lengths".into());
    }
    if (rows, cols) == derived.shape() {
        let d = entry_diffs(&printed, &derived, &at)?;
        let verdict = if d.is_empty() {
            Verdict::Agrees
        } else {
            Verdict::Differs
        };
        let d = if d.is_empty() {
            vec!["every entry agrees to the printed digits".into()]
        } else {
            d
        };
        return Ok(fin(c, verdict, d));
    }
    let mut d = vec![format!(
        "printed {rows}×{cols}, derived {}×{}",
        derived.rows(),
        derived.cols()
    )];
    // One surplus printed column: which one, if any, leaves the rest in agreement.
    if rows == derived.rows() && cols == derived.cols() + 1 {
        for k in 0..cols {
            let kept: Vec<Vec<(String, Q)>> = printed
                .iter()
                .map(|r| {
                    r.iter()
                        .enumerate()
                        .filter(|(j, _)| *j != k)
                        .map(|(_, e)| e.clone())
                        .collect()
                })
                .collect();
            let diffs = entry_diffs(&kept, &derived, &at)?;
            if diffs.len() <= 2 {
                d.push(format!(
                    "without printed column {}: {} entries differ",
                    k + 1,
                    diffs.len()
                ));
                d.extend(diffs.into_iter().map(|l| format!("  {l}")));
            }
        }
    }
    Ok(fin(c, Verdict::Differs, d))
}

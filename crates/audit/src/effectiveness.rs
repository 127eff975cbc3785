//! The claims about the effectiveness matrix C_a and what is computed from it:
//! printed C_a against the geometry, determinants, right inverses, the
//! compensable lists and the determinant tables.

use crate::finding::{Finding, Verdict, finding, matrix_of, rotors, str_of};
use rotorproof_airframe::{Airframe, WRENCH_ROWS_4, builtin};
use rotorproof_failures::{Pattern, allocation, analyze};
use rotorproof_field::{OrderedField, Q23};
use rotorproof_matrix::Matrix;
use serde_json::Value;
use std::collections::BTreeSet;

fn airframe(c: &Value) -> Result<Airframe, String> {
    builtin(&str_of(c, "frame")?, &str_of(c, "arrangement")?).map_err(|e| e.to_string())
}

/// Entry-by-entry differences of two 4 × n wrench matrices.
fn differences(text: &Matrix<Q23>, derived: &Matrix<Q23>) -> Vec<String> {
    if text.shape() != derived.shape() {
        return vec![format!(
            "shape {:?} in the text, {:?} derived",
            text.shape(),
            derived.shape()
        )];
    }
    let mut d = Vec::new();
    for i in 0..text.rows() {
        for j in 0..text.cols() {
            if text[(i, j)] != derived[(i, j)] {
                d.push(format!(
                    "row {}, rotor {}: text {}, derived {}",
                    WRENCH_ROWS_4[i],
                    j + 1,
                    text[(i, j)],
                    derived[(i, j)]
                ));
            }
        }
    }
    d
}

/// A printed C_a against the one derived from the geometry (d = c_m = 1).
pub(crate) fn effectiveness(c: &Value) -> Result<Finding, String> {
    let a = airframe(c)?;
    let derived = a
        .normalized_effectiveness()
        .ok_or("claims: audit airframes are regular")?;
    let text = matrix_of(&c["matrix"])?;
    let mut d = differences(&text, &derived);
    if !d.is_empty() {
        d.insert(
            0,
            format!(
                "derived for {} (spins {} from rotor 1, regular polygon):",
                a.name,
                a.arrangement()
            ),
        );
    }
    finding(c, d, "agrees with the geometry")
}

/// Printed matrices of the same airframe that disagree with each other.
pub(crate) fn consistency(ms: &[(String, Matrix<Q23>)]) -> Vec<Finding> {
    let mut out = Vec::new();
    for (i, (ei, mi)) in ms.iter().enumerate() {
        for (ej, mj) in &ms[i + 1..] {
            if mi.shape() != mj.shape() {
                continue;
            }
            let rows: Vec<&str> = (0..mi.rows())
                .filter(|&r| (0..mi.cols()).any(|k| mi[(r, k)] != mj[(r, k)]))
                .map(|r| WRENCH_ROWS_4[r])
                .collect();
            if !rows.is_empty() {
                out.push(Finding {
                    equation: ej.clone(),
                    what: format!("the same airframe's C_a printed twice, {ei} and {ej}"),
                    verdict: Verdict::Differs,
                    details: vec![format!(
                        "{ej} contradicts {ei} in row(s) {}",
                        rows.join(", ")
                    )],
                });
            }
        }
    }
    out
}

pub(crate) fn determinant(c: &Value) -> Result<Finding, String> {
    let a = airframe(c)?;
    let det = a
        .normalized_effectiveness()
        .ok_or("claims: regular airframe")?
        .determinant();
    let stated = Q23::parse(&str_of(c, "normalised_value")?).map_err(|e| e.to_string())?;
    let d = if det == stated {
        vec![]
    } else {
        vec![format!("text {stated}, derived {det} (d = c_m = 1)")]
    };
    finding(c, d, &format!("agrees: {det} at d = c_m = 1"))
}

/// A printed right inverse: is it one, for the text's own C_a and for the derived C_a?
pub(crate) fn right_inverse(
    c: &Value,
    text_matrices: &[(String, Matrix<Q23>)],
) -> Result<Finding, String> {
    let a = airframe(c)?;
    let lambda = matrix_of(&c["matrix"])?;
    let derived = a
        .normalized_effectiveness()
        .ok_or("claims: regular airframe")?;
    let own_eq = str_of(c, "text_effectiveness")?;
    let own = text_matrices
        .iter()
        .find(|(e, _)| *e == own_eq)
        .map(|(_, m)| m);
    let id = Matrix::<Q23>::identity(4);
    let mut d = Vec::new();
    if let Some(own) = own
        && own.checked_mul(&lambda).map_err(|e| e.to_string())? != id
    {
        d.push(format!("C_a of {own_eq} times it is not I"));
    }
    let with_derived = derived.checked_mul(&lambda).map_err(|e| e.to_string())?;
    if with_derived != id {
        d.push(format!(
            "the derived C_a times it is not I: {}",
            one_line(&with_derived)
        ));
    }
    let min_norm = allocation(&derived, Pattern(0));
    let is_min_norm = min_norm.as_ref() == Some(&lambda);
    let note = if is_min_norm {
        "; it is the minimum-norm right inverse"
    } else {
        ""
    };
    finding(
        c,
        d,
        &format!("a right inverse of the text's C_a and of the derived C_a{note}"),
    )
}

fn one_line(m: &Matrix<Q23>) -> String {
    let rows: Vec<String> = (0..m.rows())
        .map(|i| {
            (0..m.cols())
                .map(|j| m[(i, j)].to_string())
                .collect::<Vec<_>>()
                .join(", ")
        })
        .collect();
    format!("[{}]", rows.join("; "))
}

fn sets_of(v: &Value) -> BTreeSet<Vec<usize>> {
    v.as_array().into_iter().flatten().map(rotors).collect()
}

/// A Ch. 5 list of compensable patterns against the exact analysis.
pub(crate) fn compensable_list(c: &Value) -> Result<Finding, String> {
    let a = airframe(c)?;
    let k = c["max_failures"].as_u64().ok_or("claims: max_failures")? as usize;
    let analysis = analyze(&a, k).map_err(|e| e.to_string())?;
    let proved: BTreeSet<Vec<usize>> = analysis.compensable().map(|v| v.pattern.failed()).collect();
    let mut stated = sets_of(&c["compensable"]);
    let all_up_to = c["all_compensable_up_to"].as_u64().unwrap_or(0) as usize;
    stated.extend(
        analysis
            .verdicts
            .iter()
            .filter(|v| v.pattern.len() <= all_up_to)
            .map(|v| v.pattern.failed()),
    );
    let mut d: Vec<String> = stated
        .difference(&proved)
        .map(|s| {
            format!(
                "{} is listed as compensable; it is not",
                Pattern::from_failed(s)
            )
        })
        .collect();
    d.extend(
        proved
            .difference(&stated)
            .map(|s| format!("{} is compensable but not listed", Pattern::from_failed(s))),
    );
    let what = format!(
        "compensable patterns of {} {} as listed in Ch. 5",
        str_of(c, "frame")?,
        str_of(c, "arrangement")?
    );
    let verdict = if d.is_empty() {
        Verdict::Agrees
    } else {
        Verdict::Differs
    };
    let mut f = Finding {
        equation: str_of(c, "section")?,
        what,
        verdict,
        details: d,
    };
    if f.agrees() {
        f.details = vec![format!(
            "agrees: {} patterns up to {k} failures",
            proved.len()
        )];
    }
    Ok(f)
}

/// A printed table of det(C_a(I − σ)C_d): recomputed exactly from the text's
/// own matrices (to the printed digits) and from the derived C_a with its
/// minimum-norm distributor.
pub(crate) fn determinant_table(
    c: &Value,
    effectiveness: &[(String, Matrix<Q23>)],
    distributors: &[(String, Matrix<Q23>)],
) -> Result<Finding, String> {
    let find = |list: &[(String, Matrix<Q23>)], key: &str| -> Result<Matrix<Q23>, String> {
        let eq = str_of(c, key)?;
        list.iter()
            .find(|(e, _)| *e == eq)
            .map(|(_, m)| m.clone())
            .ok_or(format!("claims: no matrix {eq}"))
    };
    let (ca_text, cd_text) = (
        find(effectiveness, "effectiveness")?,
        find(distributors, "distributor")?,
    );
    let a = airframe(c)?;
    let ca = a
        .normalized_effectiveness()
        .ok_or("claims: regular airframe")?;
    let cd = allocation(&ca, Pattern(0)).ok_or("claims: C_a has full rank")?;
    // In the printed order, paired with the printed values (not a sorted set).
    let patterns: Vec<Vec<usize>> = c["patterns"]
        .as_array()
        .into_iter()
        .flatten()
        .map(rotors)
        .collect();
    let values = c["values"].as_array().ok_or("claims: values")?;
    let det = |ca: &Matrix<Q23>, cd: &Matrix<Q23>, p: Pattern| {
        (&rotorproof_failures::masked_effectiveness(ca, p) * cd).determinant()
    };
    let mut d = Vec::new();
    for (set, printed) in patterns.iter().zip(values) {
        let p = Pattern::from_failed(set);
        let printed: f64 = printed
            .as_str()
            .and_then(|s| s.parse().ok())
            .ok_or("claims: a printed value")?;
        let own = det(&ca_text, &cd_text, p);
        let derived = det(&ca, &cd, p);
        if (own.to_f64() - printed).abs() > 5e-5 {
            d.push(format!("{p}: printed {printed}, the text's own matrices give {} = {:.4}; the derived airframe gives {} = {:.4}",
                own, own.to_f64(), derived, derived.to_f64()));
        }
    }
    finding(
        c,
        d,
        "agrees with the text's own matrices to the printed digits",
    )
}

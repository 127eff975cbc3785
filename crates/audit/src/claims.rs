//! Each kind of claim and its check.

use rotorproof_airframe::{Airframe, WRENCH_ROWS_4, builtin};
use rotorproof_failures::{Pattern, allocation, analyze};
use rotorproof_field::{OrderedField, Q23};
use rotorproof_matrix::Matrix;
use serde_json::Value;
use std::collections::BTreeSet;

/// The transcribed claims, built into the binary.
pub const CLAIMS: &str = include_str!("../../../models/dissertation/claims.json");

/// What the computation says about a claim.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    Agrees,
    Differs,
    /// No computation decides it yet; the details say what is missing.
    NotCheckable,
}

/// One checked claim.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Finding {
    pub equation: String,
    pub what: String,
    pub verdict: Verdict,
    /// One line per disagreement (or a one-line confirmation).
    pub details: Vec<String>,
}

impl Finding {
    pub fn agrees(&self) -> bool {
        self.verdict == Verdict::Agrees
    }
}

/// Audits the built-in claims.
pub fn audit() -> Result<Vec<Finding>, String> {
    audit_claims(CLAIMS)
}

/// Audits claims given as JSON text.
pub fn audit_claims(text: &str) -> Result<Vec<Finding>, String> {
    let v: Value = rotorproof_json::parse(text, &rotorproof_json::Limits::INPUT)
        .map_err(|e| format!("claims: {e}"))?;
    let list = |key: &str| v[key].as_array().cloned().unwrap_or_default();
    let text_matrices: Vec<(String, Matrix<Q23>)> = list("effectiveness")
        .iter()
        .map(|c| Ok((str_of(c, "equation")?, matrix_of(&c["matrix"])?)))
        .collect::<Result<_, String>>()?;
    let mut out = Vec::new();
    for c in list("effectiveness") {
        out.push(effectiveness(&c)?);
    }
    out.extend(consistency(&text_matrices));
    for c in list("determinants") {
        out.push(determinant(&c)?);
    }
    for c in list("right_inverses") {
        out.push(right_inverse(&c, &text_matrices)?);
    }
    let distributors: Vec<(String, Matrix<Q23>)> = list("right_inverses")
        .iter()
        .map(|c| Ok((str_of(c, "equation")?, matrix_of(&c["matrix"])?)))
        .collect::<Result<_, String>>()?;
    for c in list("allocations") {
        out.push(crate::allocations::allocation_claim(&c, &text_matrices)?);
    }
    for c in list("determinant_tables") {
        out.push(determinant_table(&c, &text_matrices, &distributors)?);
    }
    for c in list("compensable_lists") {
        out.push(compensable_list(&c)?);
    }
    for c in list("interactors") {
        out.push(crate::interactors::interactor_claim(&c)?);
    }
    for c in list("linearizations") {
        out.push(crate::linearization::linearization_claim(&c)?);
    }
    for c in list("layouts") {
        out.push(crate::linearization::layout_claim(&c)?);
    }
    for c in list("sign_ranges") {
        out.push(crate::ranges::sign_range_claim(&c)?);
    }
    for c in list("numeric_gains") {
        out.push(crate::numeric::numeric_gain_claim(&c)?);
    }
    for c in list("failure_compensation") {
        out.push(crate::failure8::failure_claim(&c)?);
    }
    for c in list("numeric_states") {
        out.push(crate::numeric::numeric_state_claim(&c)?);
    }
    for c in list("propositions") {
        out.push(crate::propositions::proposition_claim(&c)?);
    }
    for c in list("pending") {
        let details = vec![format!("not checkable yet: {}", str_of(&c, "reason")?)];
        out.push(Finding {
            equation: str_of(&c, "equation")?,
            what: str_of(&c, "what")?,
            verdict: Verdict::NotCheckable,
            details,
        });
    }
    Ok(out)
}

impl Verdict {
    /// Differs when any check differs, else not checkable when any was
    /// undecided, else agrees.
    pub fn of(differ: bool, undecided: bool) -> Verdict {
        match (differ, undecided) {
            (true, _) => Verdict::Differs,
            (false, true) => Verdict::NotCheckable,
            (false, false) => Verdict::Agrees,
        }
    }
}

impl Finding {
    /// The finding of claim `c` (its "equation" and "what").
    pub(crate) fn of(c: &Value, verdict: Verdict, details: Vec<String>) -> Result<Finding, String> {
        Ok(Finding {
            equation: str_of(c, "equation")?,
            what: str_of(c, "what")?,
            verdict,
            details,
        })
    }
}

/// Rotor numbers of a JSON array of numbers.
pub(crate) fn rotors(v: &Value) -> Vec<usize> {
    v.as_array()
        .into_iter()
        .flatten()
        .filter_map(Value::as_u64)
        .map(|r| r as usize)
        .collect()
}

pub(crate) fn str_of(c: &Value, key: &str) -> Result<String, String> {
    c[key]
        .as_str()
        .map(str::to_string)
        .ok_or_else(|| format!("claims: '{key}' missing in {c}"))
}

pub(crate) fn matrix_of(v: &Value) -> Result<Matrix<Q23>, String> {
    let rows = v
        .as_array()
        .ok_or("claims: matrix must be an array of rows")?;
    let parsed: Result<Vec<Vec<Q23>>, String> = rows
        .iter()
        .map(|r| {
            r.as_array()
                .ok_or("claims: a matrix row must be an array")?
                .iter()
                .map(|x| Q23::parse(x.as_str().unwrap_or("?")).map_err(|e| e.to_string()))
                .collect()
        })
        .collect();
    Matrix::from_rows(parsed?).map_err(|e| format!("claims: {e}"))
}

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

pub(crate) fn finding(c: &Value, details: Vec<String>, ok_line: &str) -> Result<Finding, String> {
    let agrees = details.is_empty();
    Ok(Finding {
        equation: str_of(c, "equation")?,
        what: str_of(c, "what")?,
        verdict: if agrees {
            Verdict::Agrees
        } else {
            Verdict::Differs
        },
        details: if agrees {
            vec![ok_line.to_string()]
        } else {
            details
        },
    })
}

/// A printed C_a against the one derived from the geometry (d = c_m = 1).
fn effectiveness(c: &Value) -> Result<Finding, String> {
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
fn consistency(ms: &[(String, Matrix<Q23>)]) -> Vec<Finding> {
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

fn determinant(c: &Value) -> Result<Finding, String> {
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
fn right_inverse(c: &Value, text_matrices: &[(String, Matrix<Q23>)]) -> Result<Finding, String> {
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
fn compensable_list(c: &Value) -> Result<Finding, String> {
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
fn determinant_table(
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

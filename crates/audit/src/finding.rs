//! What every kind of claim check shares: the finding it returns and the
//! readers of the claims file's values.

use rotorproof_field::Q23;
use rotorproof_matrix::Matrix;
use serde_json::Value;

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

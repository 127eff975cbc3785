//! Error types. Each says which dimension, row or index was at fault, so a
//! failed design check can be traced to the offending operating point.

use std::fmt;

/// A state-space triple (A, B, C) whose shapes do not fit together.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SystemError {
    /// A must be square.
    NonSquareA { rows: usize, cols: usize },
    /// B must have as many rows as A.
    InputMatrixRows { states: usize, found: usize },
    /// C must have as many columns as A.
    OutputMatrixCols { states: usize, found: usize },
}

impl fmt::Display for SystemError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SystemError::NonSquareA { rows, cols } => write!(f, "A is {rows}x{cols}, not square"),
            SystemError::InputMatrixRows { states, found } => {
                write!(f, "B has {found} rows, A has {states} states")
            }
            SystemError::OutputMatrixCols { states, found } => {
                write!(f, "C has {found} columns, A has {states} states")
            }
        }
    }
}

impl std::error::Error for SystemError {}

/// Why no modified left interactor could be computed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum InteractorError {
    System(SystemError),
    /// The interactor is defined for square transfer matrices only.
    NotSquare {
        outputs: usize,
        inputs: usize,
    },
    /// The shift `a` in `(s + a)^k` must be positive so that the diagonal is stable.
    ShiftNotPositive,
    /// G(s) is not full rank: row `row` of G is a rational combination of
    /// the rows above it (or identically zero), so no interactor exists.
    NotFullRank {
        row: usize,
    },
}

impl fmt::Display for InteractorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InteractorError::System(e) => e.fmt(f),
            InteractorError::NotSquare { outputs, inputs } => {
                write!(
                    f,
                    "G(s) is {outputs}x{inputs}; the interactor needs a square transfer matrix"
                )
            }
            InteractorError::ShiftNotPositive => {
                write!(f, "the interactor shift a in (s+a)^k must be positive")
            }
            InteractorError::NotFullRank { row } => {
                write!(
                    f,
                    "{}",
                    not_full_rank(&format!("output {}", row + 1), "the outputs above it")
                )
            }
        }
    }
}

impl std::error::Error for InteractorError {}

fn not_full_rank(output: &str, above: &str) -> String {
    format!(
        "G(s) is not full rank: {output} depends on {above} (or is identically zero), no interactor exists"
    )
}

impl InteractorError {
    /// The message with the plant's output names (`z_E`, `ψ`, …) instead of
    /// indices; `outputs[i]` names output i (0-based, as `row`). Without a
    /// name for the row it is the Display text (outputs counted from 1).
    pub fn describe<S: AsRef<str>>(&self, outputs: &[S]) -> String {
        match self {
            InteractorError::NotFullRank { row } if *row < outputs.len() => {
                let above: Vec<&str> = outputs[..*row].iter().map(AsRef::as_ref).collect();
                let above = if above.is_empty() {
                    "nothing above it".to_string()
                } else {
                    above.join(", ")
                };
                not_full_rank(&format!("output {}", outputs[*row].as_ref()), &above)
            }
            other => other.to_string(),
        }
    }
}

impl From<SystemError> for InteractorError {
    fn from(e: SystemError) -> Self {
        InteractorError::System(e)
    }
}

/// Why `lim_{s→∞} ξ(s)G(s)` could not be taken.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LimitError {
    /// ξ is `rows`x`inner`, G is `g_rows`x`cols`.
    Shape {
        xi: (usize, usize),
        g: (usize, usize),
    },
    /// Entry (row, col) of ξ(s)G(s) is improper, so the limit is infinite.
    Diverges { row: usize, col: usize },
}

impl fmt::Display for LimitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LimitError::Shape { xi, g } => {
                write!(
                    f,
                    "xi is {}x{}, G is {}x{}: cannot multiply",
                    xi.0, xi.1, g.0, g.1
                )
            }
            LimitError::Diverges { row, col } => {
                write!(f, "entry ({row}, {col}) of xi(s)G(s) diverges as s -> oo")
            }
        }
    }
}

impl std::error::Error for LimitError {}

/// Why an LDS decomposition K_p = L_s D_s S could not be formed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LdsError {
    NotSquare {
        rows: usize,
        cols: usize,
    },
    /// Δ_k = 0 (1-based k): the LDU factorisation, hence the LDS one, needs
    /// every leading principal minor nonzero.
    ZeroMinor {
        k: usize,
    },
    /// One diagonal entry (or γ) is needed per row of K_p.
    WrongLength {
        expected: usize,
        found: usize,
    },
    /// γ_k (1-based) must be positive; (7.43) of the dissertation says γ ≥ 0,
    /// but γ_k = 0 would make D_s, hence K_p, singular.
    NonPositiveGamma {
        k: usize,
    },
    /// The prescribed D_s has a zero entry at k (1-based).
    ZeroScale {
        k: usize,
    },
}

impl fmt::Display for LdsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LdsError::NotSquare { rows, cols } => write!(f, "K_p is {rows}x{cols}, not square"),
            LdsError::ZeroMinor { k } => write!(f, "leading principal minor Delta_{k} is zero"),
            LdsError::WrongLength { expected, found } => {
                write!(f, "{found} diagonal entries given, {expected} needed")
            }
            LdsError::NonPositiveGamma { k } => write!(f, "gamma_{k} must be positive"),
            LdsError::ZeroScale { k } => write!(f, "D_s entry {k} is zero"),
        }
    }
}

impl std::error::Error for LdsError {}

/// Why an input compensator could not be applied.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CompensatorError {
    /// W_c(s) = diag(w_1..w_M) needs one entry per plant input.
    WrongLength { inputs: usize, found: usize },
    /// w_j is improper (not realisable by a state-space system).
    Improper { index: usize },
    /// w_j is zero, so W_c is singular.
    Zero { index: usize },
    /// No operating conditions were given.
    NoConditions,
    /// Operating condition `index` is not a valid (A, B, C) triple.
    System { index: usize, error: SystemError },
}

impl fmt::Display for CompensatorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CompensatorError::WrongLength { inputs, found } => {
                write!(
                    f,
                    "compensator has {found} diagonal entries, plant has {inputs} inputs"
                )
            }
            CompensatorError::Improper { index } => {
                write!(f, "compensator entry {index} is improper")
            }
            CompensatorError::Zero { index } => write!(f, "compensator entry {index} is zero"),
            CompensatorError::NoConditions => write!(f, "no operating conditions given"),
            CompensatorError::System { index, error } => {
                write!(f, "operating condition {index}: {error}")
            }
        }
    }
}

impl std::error::Error for CompensatorError {}

/// Why a zero polynomial could not be formed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ZeroError {
    System(SystemError),
    /// The system matrix [[sI−A, −B], [C, 0]] is square only for square G.
    NotSquare {
        outputs: usize,
        inputs: usize,
    },
}

impl fmt::Display for ZeroError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ZeroError::System(e) => e.fmt(f),
            ZeroError::NotSquare { outputs, inputs } => {
                write!(
                    f,
                    "zero polynomial needs a square system, got {outputs} outputs and {inputs} inputs"
                )
            }
        }
    }
}

impl std::error::Error for ZeroError {}

impl From<SystemError> for ZeroError {
    fn from(e: SystemError) -> Self {
        ZeroError::System(e)
    }
}

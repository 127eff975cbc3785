//! Exact prior information for multivariable model-reference adaptive
//! control of a linearised plant ẋ = Ax + Bu, y = Cx: Markov parameters
//! C·A^k·B and relative degrees ([`StateSpace`], [`markov_parameters`]), the
//! transfer matrix G(s) = C(sI − A)⁻¹B ([`transfer_matrix`]), the modified
//! left interactor ξ_m(s) with d_i(s) = (s + a)^{k_i} and the high-frequency
//! gain K_p = lim_{s→∞} ξ_m(s)G(s) ([`left_interactor_with_shift`]), the
//! leading principal minors of K_p, their sign pattern and the LDS
//! decomposition K_p = L_s·D_s·S ([`lds`]), diagonal input compensation
//! G(s)·W_c(s) across a set of operating conditions ([`compensate`]), and the
//! plant assumptions (A1)–(A4) ([`design_conditions`]).
//!
//! Invariants: everything is exact and written once over `F: Field`, so the
//! same code runs on numeric operating points over Q or Q(√2,√3) and on
//! symbolic ones over rational-function fields in the physical parameters;
//! only sign questions (Hurwitz tests, sign patterns, the γ-scaled LDS) ask
//! for an `OrderedField`. The interactor is built from Markov parameters
//! alone, and every [`Interactor`] it returns is lower triangular with
//! (s + a)-power diagonal and a finite, nonsingular K_p;
//! [`Interactor::check`] re-derives the limit independently by
//! rational-function arithmetic on G(s). Shapes are checked once
//! ([`SystemError`]); failures of the mathematics (G not full rank, a zero
//! minor) are typed errors that say which row or minor, never panics;
//! [`InteractorError::describe`] names the output instead of its index.
//!
//! This crate deliberately knows nothing of the aircraft, the nonlinear
//! model or its linearisation (the dynamics crate supplies A, B, C), the
//! adaptive laws themselves, or printing: results are values for callers to
//! report.
//!
//! ```
//! use rotorproof_field::Q;
//! use rotorproof_interactor::{left_interactor, verify_interactor};
//! use rotorproof_matrix::Matrix;
//!
//! let m = |rows: Vec<Vec<i64>>| Matrix::from_rows(rows.into_iter().map(|r| r.into_iter().map(Q::from).collect()).collect());
//! // y1 = 1/(s+1)·u1, y2 = 1/(s+2)·u1 + 1/(s+1)·u2: row 2's first Markov row
//! // (1, 1) is independent of row 1's (1, 0), so ξ_m = diag(s+1, s+1).
//! let a = m(vec![vec![-1, 0, 0], vec![0, -2, 0], vec![0, 0, -1]])?;
//! let b = m(vec![vec![1, 0], vec![1, 0], vec![0, 1]])?;
//! let c = m(vec![vec![1, 0, 0], vec![0, 1, 1]])?;
//! let x = left_interactor(&a, &b, &c).expect("G is full rank");
//! assert!(x.diagonal);
//! assert_eq!(x.row_degrees, vec![1, 1]);
//! assert_eq!(x.kp, m(vec![vec![1, 0], vec![1, 1]])?);
//! assert_eq!(x.sign_pattern(), "++");
//! assert!(verify_interactor(&a, &b, &c, &x).expect("shapes").is_valid());
//! # Ok::<(), rotorproof_matrix::ShapeError>(())
//! ```

mod compensator;
mod conditions;
mod error;
mod gain;
mod interactor;
mod matching;
mod system;
mod transfer;

pub use compensator::{
    CompensationReport, Realization, compensate, lag, realize_diagonal, series_with_compensator,
};
pub use conditions::{
    ControllabilitySplit, DesignReport, controllability_split, design_conditions, is_detectable,
    is_minimum_phase, is_stabilizable, uncontrollable_polynomial, unobservable_polynomial,
    zero_polynomial,
};
pub use error::{CompensatorError, InteractorError, LdsError, LimitError, SystemError, ZeroError};
pub use gain::{Lds, lds, lds_with_scale, leading_minors, minors_nonzero, sign_pattern};
pub use interactor::{
    Interactor, InteractorCheck, left_interactor, left_interactor_with_shift, limit_at_infinity,
    verify_interactor,
};
pub use matching::{Matching, closed_loop_matches, nominal_matching};
pub use system::{RelativeDegrees, StateSpace, markov_parameters, relative_degrees};
pub use transfer::{transfer_matrix, transfer_matrix_by_elimination};

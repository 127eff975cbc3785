//! Certified sign proofs (issue #5): given a rational function of a few
//! variables and a box with rational (open or closed) bounds, decide whether
//! its sign is constant on the box and return either a proof object or a
//! counterexample. One variable is decided by Sturm sequences of the
//! numerator and the denominator ([`prove_sign`] → [`SturmProof`]); when the
//! sign is not constant the answer carries a rational witness with the other
//! sign and every sign-change location, isolated to a requested width.
//! Several variables are decided by Bernstein expansion with de Casteljau
//! subdivision in exact rational arithmetic ([`BernsteinProof`]), ending in
//! "undecided after N subdivisions" under [`Limits`] rather than guessing.
//! Open or unbounded boxes, where Bernstein only sees the closure, go to the
//! [`factored`] method: each side a product of one-variable factors (Sturm
//! on the interval as stated) and a residual (Bernstein); a root of a factor
//! inside its interval is turned into a counterexample on a line of the box.
//! [`prove_pattern`] proves a whole sign pattern ("+---") of a list of minors.
//! Angle bounds in degrees become half-angle-tangent bounds ([`angle`]):
//! exact at 0° and ±90°, else a sound rational outer bound. [`certificate`]
//! owns the certificate document (`rotorproof-certificate/1`) of proved
//! patterns over boxes: typed values serialized with serde and described by
//! a JSON Schema (schemars), with extension points for fields a caller adds.
//!
//! Invariants: every decision is exact; a proof is returned only when the
//! claimed sign holds on the whole box (open bounds included as stated); a
//! witness lies in the box and is checked by exact evaluation; a certificate
//! is only built from complete proofs.
//!
//! Depends only on rotorproof-field, -poly and -multipoly (and serde,
//! schemars for the certificate). It knows nothing of airframes, conditions,
//! designs or rotor failures: which minors to prove over which box is the
//! caller's business (`rotorproof-families` builds the K_p minors of the
//! condition families and adds the failure fields of the certificate). It
//! knows nothing of printing, files or command lines, and it does not check
//! certificates (that is the checker's job, `rotorproof-certcheck`,
//! deliberately separate and sharing no code with this crate).

pub mod angle;
mod bernstein;
pub mod certificate;
pub mod factored;
mod pattern;
mod prove;
mod tensor;
mod univariate;

pub use bernstein::{BernsteinNode, BernsteinProof, BernsteinTree};
pub use factored::{Factor, FactoredProof, FactoredSide, SturmFactor};
pub use pattern::{MinorOutcome, PatternProof, prove_pattern};
pub use prove::prove_sign;
pub use rotorproof_field::{Q, Sign};
pub use rotorproof_multipoly::RatFunc;
pub use rotorproof_poly::{Bound, Interval, RootInterval};
pub use univariate::{PolySturm, SturmProof, snap as snap_roots, to_univariate};

/// One variable of a box and its rational bounds.
#[derive(Clone, Debug, PartialEq)]
pub struct VarBound {
    pub name: String,
    pub interval: Interval,
}

/// Limits that keep every proof bounded.
#[derive(Clone, Debug)]
pub struct Limits {
    /// Bernstein subdivisions before "undecided".
    pub max_subdivisions: usize,
    /// Width to which sign-change locations are isolated.
    pub root_width: Q,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            max_subdivisions: 20_000,
            root_width: Q::new(1, 1_000_000),
        }
    }
}

/// Why a sign is proved constant.
#[derive(Clone, Debug)]
pub enum SignProof {
    /// The function has no variables of the box (a nonzero constant).
    Constant,
    Sturm(SturmProof),
    Bernstein(BernsteinProof),
    /// Several variables, each side a product of factors with their own
    /// proofs ([`factored`]).
    Factored(FactoredProof),
}

/// A point of the box where the sign differs from the reference point's.
#[derive(Clone, Debug)]
pub struct Counterexample {
    /// Where the sign was first taken, and that sign.
    pub reference: Vec<(String, Q)>,
    pub reference_sign: Sign,
    /// A rational point with another sign (`None` when the only other sign
    /// is a zero at an irrational point, isolated in `zeros`).
    pub witness: Option<(Vec<(String, Q)>, Sign)>,
    /// The variable `sign_changes` and `zeros` lie in (empty when none are
    /// located, e.g. a Bernstein witness).
    pub var: String,
    /// One variable: every location where the sign changes (odd-multiplicity
    /// roots of numerator or denominator), isolated.
    pub sign_changes: Vec<RootInterval>,
    /// One variable: every zero and every pole in the box.
    pub zeros: Vec<RootInterval>,
}

/// The outcome of [`prove_sign`].
// One value per minor: the size of the proof variant does not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
pub enum SignOutcome {
    Proved { sign: Sign, proof: SignProof },
    Counterexample(Box<Counterexample>),
    Undecided { subdivisions: usize },
}

/// A box-level problem: the function has variables outside the box, or the
/// box is empty or unbounded where boundedness is needed.
#[derive(Clone, Debug, PartialEq)]
pub struct ProofError(pub String);

impl std::fmt::Display for ProofError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ProofError {}

/// A rational point strictly inside `iv` (bounded or not).
pub fn interior_point(iv: &Interval) -> Q {
    use Bound::*;
    match (&iv.lo, &iv.hi) {
        (Open(a) | Closed(a), Open(b) | Closed(b)) => (a + b) * Q::new(1, 2),
        (Open(a) | Closed(a), _) => a + &Q::one(),
        (_, Open(b) | Closed(b)) => b - &Q::one(),
        _ => Q::zero(),
    }
}

/// The angle in degrees of a half-angle tangent t (display only).
pub fn degrees_of_half_tan(t: &Q) -> f64 {
    2.0 * t.to_f64().atan().to_degrees()
}

use rotorproof_field::{Field, OrderedField};

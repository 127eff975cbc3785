//! A whole sign pattern: every minor proved, or the first one that is not.

use crate::{Counterexample, Limits, ProofError, SignOutcome, SignProof, VarBound, prove_sign};
use rotorproof_field::Sign;
use rotorproof_multipoly::RatFunc;

/// What happened to one minor.
// One value per minor: the size of the proof variant does not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
pub enum MinorOutcome {
    Proved { sign: Sign, proof: SignProof },
    Counterexample(Box<Counterexample>),
    Undecided { subdivisions: usize },
}

/// The minors, the box and each minor's outcome; `pattern` is `Some` only
/// when every sign is proved.
#[derive(Clone, Debug)]
pub struct PatternProof {
    pub vars: Vec<VarBound>,
    pub minors: Vec<RatFunc>,
    pub outcomes: Vec<MinorOutcome>,
}

impl PatternProof {
    /// The proven pattern, e.g. "+---", when every minor is proved.
    pub fn pattern(&self) -> Option<String> {
        self.outcomes
            .iter()
            .map(|o| match o {
                MinorOutcome::Proved { sign, .. } => Some(sign.symbol()),
                _ => None,
            })
            .collect()
    }

    /// The first minor (from 1) without a proof, with its outcome.
    pub fn failing(&self) -> Option<(usize, &MinorOutcome)> {
        self.outcomes
            .iter()
            .enumerate()
            .find(|(_, o)| !matches!(o, MinorOutcome::Proved { .. }))
            .map(|(i, o)| (i + 1, o))
    }
}

/// Proves the sign of every minor over `bx` (each minor is attempted, so a
/// failure report shows all of them).
pub fn prove_pattern(
    minors: &[RatFunc],
    bx: &[VarBound],
    limits: &Limits,
) -> Result<PatternProof, ProofError> {
    let outcomes = minors
        .iter()
        .map(|m| {
            Ok(match prove_sign(m, bx, limits)? {
                SignOutcome::Proved { sign, proof } => MinorOutcome::Proved { sign, proof },
                SignOutcome::Counterexample(c) => MinorOutcome::Counterexample(c),
                SignOutcome::Undecided { subdivisions } => MinorOutcome::Undecided { subdivisions },
            })
        })
        .collect::<Result<Vec<_>, ProofError>>()?;
    Ok(PatternProof {
        vars: bx.to_vec(),
        minors: minors.to_vec(),
        outcomes,
    })
}

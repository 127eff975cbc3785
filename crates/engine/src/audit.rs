//! `audit`: the seed audit of the dissertation's transcribed claims.

use crate::{EngineError, Outcome, Progress};
use rotorproof_audit::Verdict;
use serde::Serialize;

/// Every claim of `models/dissertation/claims.json` against the derivation.
#[derive(Debug, Serialize, schemars::JsonSchema)]
pub struct AuditReport {
    /// Always `Ok`: a claim that differs is a finding, not a failure (the exit code only).
    #[serde(skip)]
    pub outcome: Outcome,
    /// The findings, in the order of the claims file.
    pub claims: Vec<AuditClaim>,
}

/// One claim's verdict.
#[derive(Debug, Serialize, schemars::JsonSchema)]
pub struct AuditClaim {
    pub equation: String,
    pub what: String,
    pub verdict: AuditVerdict,
    pub details: Vec<String>,
}

/// Whether a transcribed claim agrees with the derivation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum AuditVerdict {
    Agrees,
    Differs,
    /// Not checkable yet.
    NotCheckable,
}

/// Runs the seed audit.
pub fn audit(progress: &dyn Progress) -> Result<AuditReport, EngineError> {
    progress.begin("auditing the dissertation's claims", 1);
    let findings = rotorproof_audit::audit().map_err(EngineError::Input)?;
    progress.finish();
    let claims = findings
        .into_iter()
        .map(|f| AuditClaim {
            equation: f.equation,
            what: f.what,
            verdict: match f.verdict {
                Verdict::Agrees => AuditVerdict::Agrees,
                Verdict::Differs => AuditVerdict::Differs,
                Verdict::NotCheckable => AuditVerdict::NotCheckable,
            },
            details: f.details,
        })
        .collect();
    Ok(AuditReport {
        outcome: Outcome::Ok,
        claims,
    })
}

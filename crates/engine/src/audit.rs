//! `audit`: the seed audit of the dissertation's transcribed claims.

use crate::{EngineError, Outcome, Progress};
use rotorproof_audit::{Finding, Verdict};
use serde::Serialize;

/// Every claim of `models/dissertation/claims.json` against the derivation.
#[derive(Debug, Serialize, schemars::JsonSchema)]
pub struct AuditReport {
    /// Always `Ok`: a claim that differs is a finding, not a failure.
    #[serde(skip)]
    pub outcome: Outcome,
    /// The findings, in the order of the claims file.
    #[serde(skip)]
    pub findings: Vec<Finding>,
    /// The same, as data.
    pub claims: Vec<AuditClaim>,
}

/// One claim's verdict.
#[derive(Debug, Serialize, schemars::JsonSchema)]
pub struct AuditClaim {
    pub equation: String,
    pub what: String,
    /// `agrees`, `differs` or `not_checkable`.
    pub verdict: &'static str,
    pub details: Vec<String>,
}

/// Runs the seed audit.
pub fn audit(progress: &dyn Progress) -> Result<AuditReport, EngineError> {
    progress.begin("auditing the dissertation's claims", 1);
    let findings = rotorproof_audit::audit().map_err(EngineError::Input)?;
    progress.finish();
    let claims = findings
        .iter()
        .map(|f| AuditClaim {
            equation: f.equation.clone(),
            what: f.what.clone(),
            verdict: match f.verdict {
                Verdict::Agrees => "agrees",
                Verdict::Differs => "differs",
                Verdict::NotCheckable => "not_checkable",
            },
            details: f.details.clone(),
        })
        .collect();
    Ok(AuditReport {
        outcome: Outcome::Ok,
        findings,
        claims,
    })
}

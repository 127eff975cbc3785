//! The text of `rotorproof audit`: the seed audit's claims, one block each, from the
//! engine's [`AuditReport`].

use crate::text::wrap_into;
use rotorproof_engine::{AuditReport, AuditVerdict};
use std::fmt::Write;

fn verdict_word(v: AuditVerdict) -> &'static str {
    match v {
        AuditVerdict::Agrees => "agrees ",
        AuditVerdict::Differs => "DIFFERS",
        AuditVerdict::NotCheckable => "NOT YET",
    }
}

/// The seed audit, one block per claim.
pub fn audit_text(r: &AuditReport) -> String {
    let mut s = String::new();
    let count = |v| r.claims.iter().filter(|c| c.verdict == v).count();
    let (differ, open) = (
        count(AuditVerdict::Differs),
        count(AuditVerdict::NotCheckable),
    );
    let _ = writeln!(
        s,
        "seed audit: {} claims, {differ} differ from the derivation, {open} not checkable yet\n",
        r.claims.len()
    );
    for c in &r.claims {
        wrap_into(
            &mut s,
            &format!("{} {} — {}", verdict_word(c.verdict), c.equation, c.what),
            "",
            "          ",
        );
        for d in &c.details {
            wrap_into(&mut s, d, "        ", "            ");
        }
    }
    s
}

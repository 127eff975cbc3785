//! verify's policy section: every single failure under a flight stack's
//! failure policy — the rotor the policy also stops or reverses, and the
//! exact verdicts of the configuration it leaves, in full and yaw free.

use crate::exact::ExactValue;
use rotorproof_airframe::Airframe;
use rotorproof_failures::{PatternVerdict, Policy, PolicyCase, apply_policy};
use rotorproof_field::Q;
use serde::Serialize;

/// The policies' names, as the command line takes them.
pub const POLICIES: [&str; 2] = ["px4-stop-opposite", "px4-reverse-opposite"];

/// PX4's default CA_REV_THR_FRAC.
pub fn default_reverse_fraction() -> Q {
    Q::new(2, 5)
}

/// A policy as asked for: whether its reverse fraction came from the default.
#[derive(Clone, Debug, PartialEq)]
pub struct PolicyRequest {
    pub policy: Policy,
    pub default_fraction: bool,
}

/// A configuration's verdict.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct PolicyVerdictDoc {
    pub compensable: bool,
    /// The least n·max f_max/(m·g) above which it is (ranges scaled
    /// together, a reversed rotor keeping its fraction); null: never.
    pub min_thrust_to_weight: Option<ExactValue>,
    pub acai: f64,
}

/// One single failure under the policy.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct PolicyCaseDoc {
    /// From 1.
    pub failed: usize,
    /// The rotor the policy stops or reverses; null when there is none.
    pub opposite: Option<usize>,
    /// Why the policy does not apply to this failure; null when it does.
    pub reason: Option<String>,
    /// Four outputs held; null when the policy does not apply.
    pub full: Option<PolicyVerdictDoc>,
    /// Yaw given up; null when the policy does not apply.
    pub yaw_free: Option<PolicyVerdictDoc>,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct PolicyDoc {
    /// The policy's name as the flight stack documents it.
    pub name: String,
    /// What it does to the rotors.
    pub action: String,
    /// Where the flight stack applies it (PX4: six-rotor geometries only).
    pub scope: String,
    pub cases: Vec<PolicyCaseDoc>,
    /// Single failures the policy's configuration compensates with the
    /// model's motors: in full, and yaw free.
    pub recovered: usize,
    pub recovered_yaw_free: usize,
}

fn verdict_doc(v: &PatternVerdict) -> PolicyVerdictDoc {
    PolicyVerdictDoc {
        compensable: v.compensable,
        min_thrust_to_weight: v
            .min_thrust_to_weight
            .as_ref()
            .map(|t| ExactValue::of(&t.value())),
        acai: v.acai,
    }
}

fn case_doc(c: &PolicyCase) -> PolicyCaseDoc {
    let reason = match (&c.opposite, &c.full) {
        (Err(why), _) => Some(format!("no opposite: {why}")),
        (Ok(o), None) => Some(format!(
            "rotor {o} has no thrust limit, so −fraction·f_max means nothing"
        )),
        (Ok(_), Some(_)) => None,
    };
    PolicyCaseDoc {
        failed: c.failed,
        opposite: c.opposite.as_ref().ok().copied(),
        reason,
        full: c.full.as_ref().map(verdict_doc),
        yaw_free: c.yaw_free.as_ref().map(verdict_doc),
    }
}

/// The section for `req` on `a`.
pub fn policy_doc(a: &Airframe, req: &PolicyRequest) -> PolicyDoc {
    let policy = &req.policy;
    let cases: Vec<PolicyCaseDoc> = apply_policy(a, policy).iter().map(case_doc).collect();
    let count = |f: fn(&PolicyCaseDoc) -> Option<&PolicyVerdictDoc>| {
        cases
            .iter()
            .filter(|c| f(c).is_some_and(|v| v.compensable))
            .count()
    };
    let (name, action) = match policy {
        Policy::StopOpposite => (
            "PX4 CA_FAILURE_MODE 1".to_string(),
            "the failed rotor removed, its opposite stopped".to_string(),
        ),
        Policy::ReverseOpposite { fraction } => (
            "PX4 CA_FAILURE_MODE 2".to_string(),
            format!(
                "the failed rotor removed, its opposite reversible down to -{}·f_max{}",
                fraction.to_decimal_string(),
                if req.default_fraction {
                    " (fraction: default, PX4's CA_REV_THR_FRAC)"
                } else {
                    ""
                }
            ),
        ),
    };
    PolicyDoc {
        name,
        action,
        scope: "PX4 applies it to six-rotor geometries only; the opposite is the \
                counter-rotating rotor nearest the failed rotor's antipode"
            .to_string(),
        recovered: count(|c| c.full.as_ref()),
        recovered_yaw_free: count(|c| c.yaw_free.as_ref()),
        cases,
    }
}

//! `rotorproof verify`: load an airframe, decide every failure pattern, report.

use crate::Exit;
use crate::cli::{KfConvention, Source, VerifyArgs};
use crate::report;
use rotorproof_airframe::{Airframe, builtin, parse_model};
use rotorproof_design::{
    Compensation, ConditionReport, analyze_envelope, compensate_envelope, thrust_lag_compensator,
};
use rotorproof_failures::{
    DistributorCheck, FailureAnalysis, Lattice, Unreachable, analyze, check_distributor,
    default_max_failures, hover_failure,
};

/// Everything `verify` found, for the table and JSON renderers.
pub struct Verification {
    pub airframe: Airframe,
    pub source: String,
    pub analysis: FailureAnalysis,
    pub lattice: Lattice,
    /// Why the aircraft cannot hover with every rotor working (`lattice.hovers`
    /// false); `None` when it hovers.
    pub hover_failure: Option<Unreachable>,
    pub distributor: Option<DistributorCheck>,
    /// The MRAC design conditions at every condition of the envelope.
    pub conditions: Vec<ConditionReport>,
    /// W_c = diag(1/(s+2)², 1, 1, 1) across the envelope; `None` without conditions.
    pub compensation: Option<Compensation>,
    /// Stated expectations the mathematics contradicts.
    pub broken_expectations: Vec<String>,
    pub notes: Vec<String>,
    pub kf_convention: KfConvention,
}

impl Verification {
    /// The verdict is honest only for an aircraft that hovers and can be at
    /// every envelope condition; otherwise `verify` exits 1.
    pub fn flyable(&self) -> bool {
        self.lattice.hovers && self.conditions.iter().all(ConditionReport::feasible)
    }
}

pub fn load(source: &Source) -> Result<(Airframe, String), String> {
    match source {
        Source::Builtin { frame, arrangement } => builtin(frame, arrangement)
            .map(|a| (a, "built-in".to_string()))
            .map_err(|e| e.to_string()),
        Source::File(path) => {
            let shown = path.display().to_string();
            let text =
                std::fs::read_to_string(path).map_err(|e| format!("{shown}: cannot read: {e}"))?;
            parse_model(&text)
                .map(|a| (a, shown.clone()))
                .map_err(|e| format!("{shown}: {e}"))
        }
    }
}

pub fn run(args: &VerifyArgs) -> Result<(Verification, Exit), String> {
    let (mut airframe, source) = load(&args.source)?;
    let mut notes = Vec::new();
    if let Some(alias) = &airframe.resolved_from {
        notes.push(format!(
            "note: '{}' resolved to {}: {}",
            alias.written,
            airframe.arrangement(),
            alias.note
        ));
    }
    if let Some(f) = &args.f_max {
        notes.push(format!(
            "note: thrust limit f_max = {f} N per rotor from --f-max"
        ));
        airframe.f_max = Some(f.clone());
    }
    let max_failures = args
        .max_failures
        .unwrap_or_else(|| default_max_failures(&airframe));
    let analysis = analyze(&airframe, max_failures).map_err(|e| e.to_string())?;
    let lattice = Lattice::new(&analysis);
    let hover_failure = hover_failure(&airframe, &analysis);
    let distributor = check_distributor(&airframe, &analysis);
    let conditions = analyze_envelope(&airframe).map_err(|e| format!("{source}: {e}"))?;
    let compensation = if conditions.is_empty() {
        None
    } else {
        Some(
            compensate_envelope(&conditions, &thrust_lag_compensator())
                .map_err(|e| format!("{source}: {e}"))?,
        )
    };
    let mut broken_expectations = check_expectations(&airframe, &analysis, &lattice);
    broken_expectations.extend(check_envelope_expectations(&airframe, &conditions));
    let v = Verification {
        airframe,
        source,
        analysis,
        lattice,
        hover_failure,
        distributor,
        conditions,
        compensation,
        broken_expectations,
        notes,
        kf_convention: args.kf_convention,
    };
    let exit = if v.broken_expectations.is_empty() && v.flyable() {
        Exit::Ok
    } else {
        Exit::Failed
    };
    if let Some(path) = &args.dot {
        std::fs::write(path, v.lattice.to_dot())
            .map_err(|e| format!("--dot {}: cannot write: {e}", path.display()))?;
        if !crate::cli::globals().quiet {
            eprintln!(
                "wrote {} (Graphviz DOT, the failure lattice: {} nodes)",
                path.display(),
                v.analysis.verdicts.len()
            );
        }
    }
    Ok((v, exit))
}

/// The envelope's stated signs and verdicts against every condition.
fn check_envelope_expectations(a: &Airframe, conditions: &[ConditionReport]) -> Vec<String> {
    let want = &a.envelope.expect;
    let mut broken = Vec::new();
    for c in conditions {
        if let Some(signs) = &want.kp_minor_signs
            && c.minor_signs != *signs
        {
            broken.push(format!(
                "expected K_p minor signs {signs} at '{}', found {}",
                c.name, c.minor_signs
            ));
        }
        if let Some(hold) = want.assumptions_hold
            && c.assumptions.all_hold() != hold
        {
            let failing: Vec<&str> = c
                .assumptions
                .named()
                .iter()
                .filter(|(_, v)| !v)
                .map(|(k, _)| *k)
                .collect();
            let failing = if failing.is_empty() {
                None
            } else {
                Some(format!("{} fail", failing.join(", ")))
            };
            let found = match (&c.infeasible, failing) {
                (None, None) => "all hold".to_string(),
                (None, Some(f)) => f,
                (Some(why), None) => format!("the trim infeasible ({why})"),
                (Some(why), Some(f)) => format!("the trim infeasible ({why}) and {f}"),
            };
            broken.push(format!(
                "expected (A1)-(A4) {} at '{}', found {found}",
                if hold { "to hold" } else { "to fail" },
                c.name
            ));
        }
    }
    broken
}

/// The model's stated counts and minimal sets against what was proved.
fn check_expectations(a: &Airframe, analysis: &FailureAnalysis, lattice: &Lattice) -> Vec<String> {
    let counts: std::collections::BTreeMap<usize, usize> = analysis.counts().into_iter().collect();
    let mut broken = Vec::new();
    for (&k, &want) in &a.expect.compensable_counts {
        match counts.get(&k) {
            Some(&got) if got == want => {}
            Some(&got) => broken.push(format!("expected {want} compensable patterns with {k} failed rotors, found {got}")),
            None => broken.push(format!(
                "expected counts for {k} failed rotors, but only patterns up to {} failures were analysed",
                analysis.max_failures
            )),
        }
    }
    if let Some(want) = &a.expect.minimal_uncompensable {
        let mut got: Vec<Vec<usize>> = lattice
            .minimal_uncompensable
            .iter()
            .map(|p| p.failed())
            .collect();
        let mut want = want.clone();
        got.sort();
        want.sort();
        if got != want {
            broken.push(format!(
                "expected minimal non-compensable sets {}, found {}",
                report::sets(&want),
                report::sets(&got)
            ));
        }
    }
    broken
}

/// For a model stating `envelope.expect.kp_minor_signs` whose aircraft cannot
/// hover: the proof over the hover and cruise families is not attempted, since
/// those are no operating conditions of it; the expectation is not met.
pub fn unflyable_proof(a: &Airframe) -> Vec<String> {
    a.envelope.expect.kp_minor_signs.iter().map(|signs| {
        format!("expected K_p minor signs {signs} not proved over the hover and cruise families: the aircraft cannot hover, so they are not operating conditions (rotorproof prove)")
    }).collect()
}

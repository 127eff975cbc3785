//! `rotorproof verify`: load an airframe, decide every failure pattern, report.

use crate::cli::{Source, VerifyArgs};
use crate::report;
use crate::Exit;
use rotorproof_airframe::{builtin, parse_model, Airframe};
use rotorproof_failures::{analyze, check_distributor, default_max_failures, DistributorCheck, FailureAnalysis, Lattice};

/// Everything `verify` found, for the table and JSON renderers.
pub struct Verification {
    pub airframe: Airframe,
    pub source: String,
    pub analysis: FailureAnalysis,
    pub lattice: Lattice,
    pub distributor: Option<DistributorCheck>,
    /// Stated expectations the mathematics contradicts.
    pub broken_expectations: Vec<String>,
    pub notes: Vec<String>,
}

pub fn load(source: &Source) -> Result<(Airframe, String), String> {
    match source {
        Source::Builtin { frame, arrangement } => {
            builtin(frame, arrangement).map(|a| (a, "built-in".to_string())).map_err(|e| e.to_string())
        }
        Source::File(path) => {
            let shown = path.display().to_string();
            let text = std::fs::read_to_string(path).map_err(|e| format!("{shown}: cannot read: {e}"))?;
            parse_model(&text).map(|a| (a, shown.clone())).map_err(|e| format!("{shown}: {e}"))
        }
    }
}

pub fn run(args: &VerifyArgs) -> Result<(Verification, Exit), String> {
    let (mut airframe, source) = load(&args.source)?;
    let mut notes = Vec::new();
    if let Some(alias) = &airframe.resolved_from {
        notes.push(format!("note: '{}' resolved to {}: {}", alias.written, airframe.arrangement(), alias.note));
    }
    if let Some(f) = &args.f_max {
        notes.push(format!("note: thrust limit f_max = {f} N per rotor from --f-max"));
        airframe.f_max = Some(f.clone());
    }
    let max_failures = args.max_failures.unwrap_or_else(|| default_max_failures(&airframe));
    let analysis = analyze(&airframe, max_failures).map_err(|e| e.to_string())?;
    let lattice = Lattice::new(&analysis);
    let distributor = check_distributor(&airframe, &analysis);
    let broken_expectations = check_expectations(&airframe, &analysis, &lattice);
    let exit = if broken_expectations.is_empty() { Exit::Ok } else { Exit::Failed };
    let v = Verification { airframe, source, analysis, lattice, distributor, broken_expectations, notes };
    if let Some(path) = &args.dot {
        std::fs::write(path, v.lattice.to_dot()).map_err(|e| format!("--dot {}: cannot write: {e}", path.display()))?;
    }
    Ok((v, exit))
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
        let mut got: Vec<Vec<usize>> = lattice.minimal_uncompensable.iter().map(|p| p.failed()).collect();
        let mut want = want.clone();
        got.sort();
        want.sort();
        if got != want {
            broken.push(format!("expected minimal non-compensable sets {}, found {}", report::sets(&want), report::sets(&got)));
        }
    }
    broken
}

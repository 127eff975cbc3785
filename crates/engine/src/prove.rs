//! `prove` and `check-cert`: the condition families and their range policy
//! (a request field, else the model's `proof` object, else the default),
//! the prover over every family, the certificate, `verify`'s proof of a
//! stated pattern, and re-checking a certificate (bound to a model on request).

use crate::input::{Format, load, load_file, read_text};
use crate::prove_doc::{ClimbNote, FamilyResult, climb_note, family_result};
use crate::{EngineError, Outcome, Progress, Source};
use rotorproof_airframe::{Airframe, DegreeRange};
use rotorproof_failures::default_max_failures;
use rotorproof_families::certificate::{FamilyEntry, certificate, to_text};
use rotorproof_families::climb::{ClimbRange, climb_range, vertical_climb};
use rotorproof_families::compensated::compensated;
use rotorproof_families::failure::{exact_outcome, failure_families_with_psi};
use rotorproof_families::{
    Family, cruise_x, cruise_y, done_when_params, fixed_attitude_box, hover, open_quarter,
};
use rotorproof_field::Q;
use rotorproof_proof::{
    Interval, Limits, MinorOutcome, PatternProof, SignOutcome, degrees_of_half_tan, prove_pattern,
};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Degrees (lo, lo open, hi, hi open).
pub type DegRange = (Q, bool, Q, bool);

/// What `prove` is asked: the airframe and the families beyond hover and cruise x.
#[derive(Debug, Clone, PartialEq)]
pub struct ProveRequest {
    pub source: Source,
    /// Write the certificate here (only when every family is proved).
    pub out: Option<PathBuf>,
    /// Closed cruise θ bounds in degrees; `None`: the model's, else (−90°, 90°).
    pub theta_deg: Option<(Q, Q)>,
    /// Also the fixed-attitude box (Bernstein).
    pub attitude_box: bool,
    /// Also every compensable failure pattern (K_p·C_a(I−σ)·C_d).
    pub failures: bool,
    /// Failure patterns of up to K failed rotors (default n − 4).
    pub max_failures: Option<usize>,
    /// The failure hover families over ψ ∈ R instead of ψ = 0.
    pub failures_psi: Option<DegRange>,
    /// Cruise along y_E (default φ ∈ (−90°, 90°), or `phi_deg`).
    pub cruise_y: bool,
    pub phi_deg: Option<DegRange>,
    /// Vertical climb over ż ∈ [LO, HI] m/s.
    pub climb: Option<(Q, Q)>,
    /// K_pc of G·W_c (7.11) at hover and cruise x.
    pub compensated: bool,
}

impl ProveRequest {
    /// The defaults of `rotorproof prove SOURCE`: hover and cruise x.
    pub fn new(source: Source) -> ProveRequest {
        ProveRequest {
            source,
            out: None,
            theta_deg: None,
            attitude_box: false,
            failures: false,
            max_failures: None,
            failures_psi: None,
            cruise_y: false,
            phi_deg: None,
            climb: None,
            compensated: false,
        }
    }
}

/// A family proved, with the exact decisions of its radical minors (index = minor − 1).
pub(crate) struct ProvedFamily {
    pub name: String,
    pub failed: Option<Vec<usize>>,
    pub pattern: Option<String>,
    pub family: Family,
    pub proof: PatternProof,
    pub exact: Vec<Option<SignOutcome>>,
}

/// The climb family's range over the requested rates.
pub(crate) struct Climb {
    pub range: ClimbRange,
    /// The requested [LO, HI] m/s.
    pub requested: (Q, Q),
    /// Whether some rate is feasible (else the family is not proved).
    pub feasible: bool,
}

/// What happened to the certificate a request asked for.
#[derive(Debug, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Written {
    /// Written to `path`, `bytes` long.
    Certificate { path: String, bytes: usize },
    /// Not written: not every family was proved.
    NotProved,
    /// Not written: the aircraft cannot hover with every rotor working.
    CannotHover,
}

/// The outcome of `prove`.
#[derive(Debug, Serialize, schemars::JsonSchema)]
pub struct ProveReport {
    /// `Ok` when every family proves the expected pattern (the exit code only).
    #[serde(skip)]
    pub outcome: Outcome,
    pub model: String,
    /// "cannot hover: …" (as verify's first line) when the intact aircraft cannot hover:
    /// the signs below still hold, the run fails and no certificate is written.
    pub hover_failure: Option<String>,
    /// The model's `envelope.expect.kp_minor_signs`, else "+---".
    pub expected: String,
    pub families: Vec<FamilyResult>,
    pub climb: Option<ClimbNote>,
    /// `None` when no certificate was asked for.
    pub certificate: Option<Written>,
    /// Wall time of the whole command, ms.
    pub elapsed_ms: f64,
}

fn degrees(r: &DegreeRange) -> DegRange {
    (r.lo.clone(), r.lo_open, r.hi.clone(), r.hi_open)
}

fn closed(lo: i64, hi: i64) -> DegRange {
    (Q::from(lo), false, Q::from(hi), false)
}

/// The climb family over the feasible part of `[lo, hi]` (`None` when no
/// rate is feasible: nothing to prove).
fn climb_family(a: &Airframe, (lo, hi): &(Q, Q)) -> Result<(Option<Family>, Climb), String> {
    let r = climb_range(a, &Interval::closed(lo.clone(), hi.clone())).map_err(|e| e.to_string())?;
    let family = match &r.feasible {
        None => None,
        Some(feasible) => Some(vertical_climb(a, feasible.clone()).map_err(|e| e.to_string())?),
    };
    let note = Climb {
        feasible: family.is_some(),
        range: r,
        requested: (lo.clone(), hi.clone()),
    };
    Ok((family, note))
}

/// The families to prove: hover and cruise x, and the requested ones. Ranges:
/// a request field, else the model's `proof` object, else the built-in range.
fn families(
    req: &ProveRequest,
    a: &Airframe,
    progress: &dyn Progress,
) -> Result<(Vec<Family>, Option<Climb>), String> {
    let pe = a.envelope.proof.clone().unwrap_or_default();
    let req_theta = req.theta_deg.clone().map(|(lo, hi)| (lo, false, hi, false));
    let psi = pe.hover_psi_deg.as_ref().map_or_else(open_quarter, degrees);
    let theta = req_theta
        .clone()
        .or_else(|| pe.cruise_theta_deg.as_ref().map(degrees))
        .unwrap_or_else(open_quarter);
    let mut fams = vec![hover(a, psi.clone()), cruise_x(a, theta.clone())];
    if req.attitude_box || pe.wants_attitude() {
        let att = pe
            .attitude_deg
            .as_ref()
            .map_or_else(|| closed(-60, 60), degrees);
        let params: Vec<(&str, Q, Q)> = if pe.param_box.is_empty() {
            done_when_params()
        } else {
            pe.param_box
                .iter()
                .map(|(n, lo, hi)| (n.as_str(), lo.clone(), hi.clone()))
                .collect()
        };
        fams.push(fixed_attitude_box(a, att, &params));
    }
    if req.cruise_y {
        fams.push(cruise_y(
            a,
            req.phi_deg.clone().unwrap_or_else(open_quarter),
        ));
    }
    if req.compensated {
        fams.push(compensated(a, "hover", psi));
        fams.push(compensated(a, "cruise_x", theta));
    }
    let mut fams: Vec<Family> = fams
        .into_iter()
        .collect::<Result<_, _>>()
        .map_err(|e| e.to_string())?;
    let mut climb = None;
    if let Some(range) = &req.climb {
        let (f, note) = climb_family(a, range)?;
        climb = Some(note);
        fams.extend(f);
    }
    if req.failures && a.has_per_rotor_limits() {
        return Err(format!(
            "failures: the rotors of {} differ in thrust range or reverse (f_min < 0); failure certificates carry one f_max for every rotor",
            a.name
        ));
    }
    if req.failures {
        progress.begin("deriving K_p·C_a(I−σ)·C_d for every compensable pattern", 1);
        let k = req.max_failures.unwrap_or_else(|| default_max_failures(a));
        let theta = req_theta
            .or_else(|| pe.failure_theta_deg.as_ref().map(degrees))
            .unwrap_or_else(|| closed(-30, 30));
        fams.extend(
            failure_families_with_psi(a, k, req.failures_psi.clone(), theta)
                .map_err(|e| e.to_string())?,
        );
        progress.advance(1);
    }
    Ok((fams, climb))
}

/// Proves the families of `req` and writes the certificate it asks for.
pub fn prove(req: &ProveRequest, progress: &dyn Progress) -> Result<ProveReport, EngineError> {
    let start = Instant::now();
    let (a, _) = load(&req.source)?;
    let hover_failure = hover_failure(&a)?;
    let proved = prove_airframe(req, &a, progress)?;
    let certificate = match &req.out {
        None => None,
        Some(_) if hover_failure.is_some() => Some(Written::CannotHover),
        Some(out) => Some(write_certificate(&a, &proved, out)?),
    };
    Ok(ProveReport {
        outcome: Outcome::of(proved.ok && hover_failure.is_none()),
        model: a.name.clone(),
        hover_failure,
        families: proved
            .families
            .iter()
            .map(|r| family_result(&r.family, &r.proof, &r.exact))
            .collect(),
        climb: proved
            .climb
            .as_ref()
            .map(|c| climb_note(&c.range, &c.requested, c.feasible)),
        expected: proved.expected,
        certificate,
        elapsed_ms: start.elapsed().as_secs_f64() * 1e3,
    })
}

/// verify's "cannot hover: …" when the intact pattern is not compensable.
fn hover_failure(a: &Airframe) -> Result<Option<String>, EngineError> {
    let analysis = rotorproof_failures::analyze(a, 0).map_err(EngineError::input)?;
    let hovers = analysis
        .get(rotorproof_failures::Pattern(0))
        .is_some_and(|v| v.compensable);
    let why = || rotorproof_failures::hover_failure(a, &analysis);
    Ok((!hovers).then(|| crate::patterns::cannot_hover(why().as_ref())))
}

/// The families of a request proved for an airframe already read.
pub(crate) struct Proved {
    /// The model's `envelope.expect.kp_minor_signs`, else "+---".
    pub expected: String,
    pub families: Vec<ProvedFamily>,
    pub climb: Option<Climb>,
    /// Every family proves the expected pattern (and a requested climb is feasible).
    pub ok: bool,
}

/// Proves the families of `req` (its `source` and `out` unused) for `a`.
pub(crate) fn prove_airframe(
    req: &ProveRequest,
    a: &Airframe,
    progress: &dyn Progress,
) -> Result<Proved, EngineError> {
    let expected = a
        .envelope
        .expect
        .kp_minor_signs
        .clone()
        .unwrap_or_else(|| "+---".into());
    progress.begin("deriving the symbolic K_p of each family", 1);
    let (fams, climb) = families(req, a, progress)?;
    progress.begin("proving the families", fams.len() as u64);
    let mut ok = climb.as_ref().is_none_or(|c| c.feasible);
    let mut results = Vec::new();
    for f in fams {
        let p =
            prove_pattern(&f.minors, &f.vars, &Limits::default()).map_err(EngineError::input)?;
        let pattern = p.pattern();
        ok &= pattern.as_deref() == Some(expected.as_str());
        let exact = if pattern.is_none() && !f.radicals.is_empty() {
            (0..p.outcomes.len())
                .map(|k| match &p.outcomes[k] {
                    MinorOutcome::Proved { .. } => None,
                    _ => exact_outcome(&f, k, &Limits::default()),
                })
                .collect()
        } else {
            Vec::new()
        };
        progress.advance(1);
        results.push(ProvedFamily {
            name: f.name.clone(),
            failed: f.failed.clone(),
            pattern,
            family: f,
            proof: p,
            exact,
        });
    }
    progress.finish();
    Ok(Proved {
        expected,
        families: results,
        climb,
        ok,
    })
}

/// The text `prove --out` writes for a proved run (the proof crate builds its JSON);
/// `None` when not every family was proved.
pub(crate) fn certificate_text(
    a: &Airframe,
    proved: &Proved,
) -> Result<Option<String>, EngineError> {
    let entries: Vec<FamilyEntry> = proved
        .families
        .iter()
        .map(|r| FamilyEntry::of(&r.family, &r.proof))
        .collect();
    match certificate(&a.name, a, &entries).filter(|_| proved.ok) {
        None => Ok(None),
        Some(cert) => to_text(&cert).map(Some).map_err(EngineError::input),
    }
}

/// Writes the certificate of a proved run.
fn write_certificate(a: &Airframe, proved: &Proved, out: &Path) -> Result<Written, EngineError> {
    let Some(body) = certificate_text(a, proved)? else {
        return Ok(Written::NotProved);
    };
    std::fs::write(out, &body).map_err(|e| EngineError::Io {
        path: out.display().to_string(),
        what: "cannot write: ",
        source: e,
    })?;
    Ok(Written::Certificate {
        path: out.display().to_string(),
        bytes: body.len(),
    })
}

/// A coordinate of a point ("t_theta = 1/2 (53.1301°)"); half-angle
/// tangents also in degrees. The text of witnesses in broken expectations.
pub(crate) fn point_text(v: &str, x: &Q) -> String {
    if v.starts_with("t_") {
        format!("{v} = {x} ({:.4}°)", degrees_of_half_tan(x))
    } else {
        format!("{v} = {x}")
    }
}

/// For `verify`: when the model states the K_p sign pattern, prove it over
/// the families `prove` uses without options (hover, cruise x, and the
/// fixed-attitude box when the model's `proof` object asks for it); one line
/// per family that does not prove it, with the witness when there is one.
pub(crate) fn proof_expectations(
    a: &Airframe,
    progress: &dyn Progress,
) -> Result<Vec<String>, EngineError> {
    let Some(expected) = a.envelope.expect.kp_minor_signs.clone() else {
        return Ok(vec![]);
    };
    let req = ProveRequest::new(Source::File(PathBuf::new()));
    let (fams, _) = families(&req, a, progress)?;
    progress.begin("proving the stated K_p minor signs", fams.len() as u64);
    let mut broken = Vec::new();
    for f in fams {
        let p =
            prove_pattern(&f.minors, &f.vars, &Limits::default()).map_err(EngineError::input)?;
        progress.advance(1);
        let found = match (p.pattern(), p.failing()) {
            (Some(pat), _) if pat == expected => continue,
            (Some(pat), _) => format!("pattern {pat}"),
            (None, Some((k, o))) => format!("Δ{k} not proved{}", witness_text(o)),
            (None, None) => "no pattern".into(),
        };
        let (lo, lo_open, hi, hi_open) = &f.degrees;
        let (l, r) = (
            if *lo_open { "(" } else { "[" },
            if *hi_open { ")" } else { "]" },
        );
        broken.push(format!(
            "expected K_p minor signs {expected} proved over {} ({} ∈ {l}{lo}°, {hi}°{r}), found {found} (rotorproof prove)",
            f.name, f.angle
        ));
    }
    Ok(broken)
}

/// ": witness sign - at t = …" for a counterexample, "" otherwise.
pub(crate) fn witness_text(o: &MinorOutcome) -> String {
    match o {
        MinorOutcome::Counterexample(c) => match &c.witness {
            Some((p, sign)) => {
                let at: Vec<String> = p.iter().map(|(v, x)| point_text(v, x)).collect();
                format!(": witness sign {} at {}", sign.symbol(), at.join(", "))
            }
            None => ": it vanishes or is undefined inside the range".into(),
        },
        MinorOutcome::Undecided { subdivisions } => {
            format!(": undecided after {subdivisions} subdivisions")
        }
        MinorOutcome::Proved { .. } => String::new(),
    }
}

/// What `check-cert` is asked.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckCertRequest {
    pub certificate: PathBuf,
    /// Also rebuild every family's minors from this model and compare.
    pub model: Option<PathBuf>,
}

/// The checker's verdict.
#[derive(Debug, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case", tag = "verdict")]
pub enum CertVerdict {
    /// Every proof re-verified (and, with a model, the bindings below).
    Valid {
        /// "hover +---", … one per family.
        families: Vec<String>,
        /// What a valid certificate establishes.
        verified: String,
        /// Without a model: what is taken as given (null with one).
        not_verified: Option<String>,
        /// With a model: what was bound to it (the first line) and the
        /// families not rebound, with why.
        bound: Option<Vec<String>>,
        /// What the certificate does not claim.
        not_claimed: String,
    },
    /// A proof or claim does not check.
    Invalid { reason: String },
    /// The certificate checks but is not the model's.
    InvalidForModel { model: String, reason: String },
}

/// The outcome of `check-cert`.
#[derive(Debug, Serialize, schemars::JsonSchema)]
pub struct CheckCertReport {
    /// `Ok` valid, `Failed` invalid.
    #[serde(skip)]
    pub outcome: Outcome,
    /// The certificate file as given.
    pub certificate: String,
    #[serde(flatten)]
    pub verdict: CertVerdict,
}

/// One line and bad input for an unreadable certificate.
pub(crate) fn read_json(path: &Path) -> Result<serde_json::Value, EngineError> {
    let text = read_text(path, Format::Certificate)?;
    rotorproof_json::parse(&text, &rotorproof_json::Limits::CERTIFICATE)
        .map_err(|e| EngineError::Input(format!("{}: {e}", path.display())))
}

/// Re-verifies a certificate, and with a model rebuilds its minors and compares.
pub fn check_cert(
    req: &CheckCertRequest,
    progress: &dyn Progress,
) -> Result<CheckCertReport, EngineError> {
    let certificate = req.certificate.display().to_string();
    let value = read_json(&req.certificate)?;
    // A file that says it is no certificate is bad input; a certificate that fails is invalid.
    let format = rotorproof_certcheck::FORMAT;
    if value.get("format").and_then(serde_json::Value::as_str) != Some(format) {
        return Err(EngineError::Input(format!(
            "{certificate}: not a rotorproof certificate (no \"format\": \"{format}\")"
        )));
    }
    let airframe = req.model.as_deref().map(load_file).transpose()?;
    progress.begin("re-verifying the certificate", 1);
    let verdict = match rotorproof_certcheck::check(&value) {
        Err(reason) => CertVerdict::Invalid {
            reason: reason.to_string(),
        },
        Ok(s) => {
            let families = s
                .families
                .iter()
                .map(|f| format!("{} {}", f.label(), f.pattern))
                .collect();
            match &airframe {
                None => valid(families, None),
                Some(a) => match crate::rebind::bind(a, &s) {
                    Ok(lines) => valid(families, Some(lines)),
                    Err(reason) => CertVerdict::InvalidForModel {
                        model: a.name.clone(),
                        reason,
                    },
                },
            }
        }
    };
    progress.finish();
    Ok(CheckCertReport {
        outcome: Outcome::of(matches!(verdict, CertVerdict::Valid { .. })),
        certificate,
        verdict,
    })
}

/// A valid verdict, with what it establishes (bound to a model when `bound`).
fn valid(families: Vec<String>, bound: Option<Vec<String>>) -> CertVerdict {
    CertVerdict::Valid {
        families,
        verified: rotorproof_certcheck::VERIFIED.into(),
        not_verified: bound
            .is_none()
            .then(|| rotorproof_certcheck::NOT_VERIFIED.into()),
        bound,
        not_claimed: rotorproof_certcheck::NOT_CLAIMED.into(),
    }
}

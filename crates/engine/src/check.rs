//! `check`: a repository's models re-proved for CI. Each model gets three checks —
//! `verify` (its own expectations), `prove` (its K_p sign pattern over its prove
//! options) and `certificate` (the stored certificate re-checked independently and
//! equal to a fresh proof's) — in one [`CheckDocument`] that the binary renders as
//! text, JUnit XML or workflow annotations. `update` rewrites the certificates of
//! models that prove but whose stored certificate is missing or differs.

use crate::check_manifest::{Entry, MANIFEST_NAME, certificate_beside, read_manifest};
use crate::input::{Format, read_text};
use crate::prove::point_text;
use crate::prove::{Proved, certificate_text, prove_airframe, read_json, witness_text};
use crate::stored_cert::{difference, family_label, implied_request};
use crate::{
    CertVerdict, CheckCertRequest, EngineError, NoProgress, Outcome, Progress, ProveRequest,
    Source, VerifyRequest, check_cert, load, verify,
};
use rotorproof_proof::MinorOutcome;
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The most models one check takes.
pub const MAX_CHECK_MODELS: usize = 256;

/// What `check` is asked.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckRequest {
    /// Model files; directories standing for their `*.json` models in name order
    /// (not `*.cert.json`), or read through their `rotorproof.toml`. Empty: `.`.
    pub paths: Vec<PathBuf>,
    /// Rewrite the certificates of models that prove but whose stored certificate is
    /// missing or differs.
    pub update: bool,
}

/// A check's verdict.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum CheckStatus {
    Passed,
    Failed,
    /// The certificate was missing or differed and has been written (`update`).
    Written,
}

/// One check of one model (a JUnit test case).
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct CheckCase {
    /// `verify`, `prove` or `certificate`.
    pub name: String,
    pub status: CheckStatus,
    /// One line: why it failed, or what was written; null when it passed.
    pub message: Option<String>,
    /// Every finding, one line each (the message is the first).
    pub details: Vec<String>,
    /// The file the finding is in (the model, or the certificate).
    pub file: String,
    /// The line in `file` (from 1) the finding points at; null: the whole file.
    pub line: Option<usize>,
    /// The request field that would fix it (`update`: write the certificate); null: none.
    pub remedy: Option<String>,
    /// Wall time of the check, ms.
    pub elapsed_ms: f64,
}

/// One model's checks (a JUnit test suite).
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct ModelChecks {
    /// The model file as given (joined to the manifest's directory).
    pub model: String,
    /// The model file's name without `.json`, as messages name it.
    pub name: String,
    /// The stored certificate's file.
    pub certificate: String,
    pub checks: Vec<CheckCase>,
}

/// The document of `check` (docs/schema/check.json).
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct CheckDocument {
    /// `Ok` when no check failed.
    #[serde(skip)]
    pub outcome: Outcome,
    /// The models in the order given (a directory's by name, a manifest's as listed).
    pub models: Vec<ModelChecks>,
}

impl CheckDocument {
    /// The certificates written (`update`): (file, why).
    pub fn written(&self) -> Vec<(&str, &str)> {
        self.models
            .iter()
            .flat_map(|m| &m.checks)
            .filter(|c| c.status == CheckStatus::Written)
            .map(|c| (c.file.as_str(), c.message.as_deref().unwrap_or("")))
            .collect()
    }
}

/// Checks every model of the request, in order.
pub fn check(req: &CheckRequest, progress: &dyn Progress) -> Result<CheckDocument, EngineError> {
    let here = [PathBuf::from(".")];
    let paths = if req.paths.is_empty() {
        &here[..]
    } else {
        &req.paths
    };
    let entries = expand(paths)?;
    progress.begin("checking the models", entries.len() as u64);
    let mut models = Vec::new();
    for e in &entries {
        models.push(check_model(e, req.update)?);
        progress.advance(1);
    }
    progress.finish();
    let ok = models
        .iter()
        .flat_map(|m| &m.checks)
        .all(|c| c.status != CheckStatus::Failed);
    Ok(CheckDocument {
        outcome: Outcome::of(ok),
        models,
    })
}

/// The entries of the paths: a file is a model, a directory its manifest's models or
/// its `*.json` models by name.
fn expand(paths: &[PathBuf]) -> Result<Vec<Entry>, EngineError> {
    let mut out = Vec::new();
    for p in paths {
        let meta = std::fs::metadata(p).map_err(|e| EngineError::read(p, e))?;
        let manifest = p.join(MANIFEST_NAME);
        if meta.is_dir() && manifest.exists() {
            out.extend(read_manifest(&tidy(&manifest))?);
        } else if meta.is_dir() {
            let models = directory_models(p)?;
            if models.is_empty() {
                return Err(EngineError::Input(format!(
                    "{}: no model files (*.json) and no {MANIFEST_NAME}",
                    p.display()
                )));
            }
            out.extend(models.into_iter().map(plain_entry));
        } else if p.file_name().is_some_and(|n| n == MANIFEST_NAME) {
            out.extend(read_manifest(p)?);
        } else {
            out.push(plain_entry(p.clone()));
        }
        if out.len() > MAX_CHECK_MODELS {
            return Err(EngineError::Input(format!(
                "check: more than {MAX_CHECK_MODELS} models"
            )));
        }
    }
    Ok(out)
}

/// `./x.json` as `x.json`: paths as a repository names them (CI annotations).
fn tidy(p: &Path) -> PathBuf {
    let mut p = p;
    while let Ok(rest) = p.strip_prefix(".") {
        if rest.as_os_str().is_empty() {
            break;
        }
        p = rest;
    }
    p.to_path_buf()
}

fn plain_entry(model: PathBuf) -> Entry {
    let model = tidy(&model);
    Entry {
        certificate: certificate_beside(&model),
        model,
        options: None,
    }
}

/// A directory's `*.json` files but its certificates, sorted by name.
fn directory_models(dir: &Path) -> Result<Vec<PathBuf>, EngineError> {
    let io = |e| EngineError::read(dir, e);
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(io)?
        .map(|e| e.map(|e| e.path()).map_err(io))
        .collect::<Result<_, _>>()?;
    files.retain(|f| {
        let name = f.file_name().and_then(|n| n.to_str()).unwrap_or("");
        f.is_file() && name.ends_with(".json") && !name.ends_with(".cert.json")
    });
    files.sort();
    Ok(files)
}

/// A check's result before timing.
struct Finding {
    status: CheckStatus,
    details: Vec<String>,
    file: String,
    line: Option<usize>,
    remedy: Option<&'static str>,
}

impl Finding {
    fn passed(file: String) -> Finding {
        Finding {
            status: CheckStatus::Passed,
            details: Vec::new(),
            file,
            line: None,
            remedy: None,
        }
    }

    fn case(self, name: &str, start: Instant) -> CheckCase {
        CheckCase {
            name: name.into(),
            status: self.status,
            message: self.details.first().cloned(),
            details: self.details,
            file: self.file,
            line: self.line,
            remedy: self.remedy.map(str::to_string),
            elapsed_ms: start.elapsed().as_secs_f64() * 1e3,
        }
    }
}

/// The three checks of one model.
fn check_model(e: &Entry, update: bool) -> Result<ModelChecks, EngineError> {
    let shown = e.model.display().to_string();
    let name = e
        .model
        .file_stem()
        .map_or_else(|| shown.clone(), |s| s.to_string_lossy().into_owned());
    let text = read_text(&e.model, Format::Model)?;
    let line = |path: &[&str]| rotorproof_json::key_line(&text, path);
    let start = Instant::now();
    let v = verify(
        &VerifyRequest::new(Source::File(e.model.clone())),
        &NoProgress,
    )?;
    let mut verified = Finding::passed(shown.clone());
    if v.outcome != Outcome::Ok {
        verified.status = CheckStatus::Failed;
        verified.details = verify_findings(&v);
        verified.line = line(&["envelope", "expect"]);
    }
    let mut checks = vec![verified.case("verify", start)];
    let start = Instant::now();
    let (a, _) = load(&Source::File(e.model.clone()))?;
    let request = e
        .options
        .clone()
        .unwrap_or_else(|| ProveRequest::new(Source::File(e.model.clone())));
    let proved = prove_airframe(&request, &a, &NoProgress)?;
    let mut prove = Finding::passed(shown.clone());
    if !proved.ok {
        prove.status = CheckStatus::Failed;
        prove.details = prove_findings(&name, &proved);
        prove.line = line(&["envelope", "expect", "kp_minor_signs"]);
    }
    checks.push(prove.case("prove", start));
    let start = Instant::now();
    let cert = certificate_check(e, &name, &a, (&request, &proved), update)?;
    checks.push(cert.case("certificate", start));
    Ok(ModelChecks {
        model: shown,
        name,
        certificate: e.certificate.display().to_string(),
        checks,
    })
}

/// Why verify fails: cannot hover, an infeasible condition, each broken expectation.
fn verify_findings(v: &crate::VerifyReport) -> Vec<String> {
    let doc = &v.document;
    let mut out: Vec<String> = doc.hover_failure.iter().cloned().collect();
    for c in doc.conditions.iter().filter(|c| !c.feasible) {
        out.push(format!(
            "INFEASIBLE: condition '{}': {}",
            c.name,
            c.infeasible_reason.clone().unwrap_or_default()
        ));
    }
    out.extend(
        doc.expectations
            .broken
            .iter()
            .map(|b| format!("EXPECTATION FAILED: {b}")),
    );
    out
}

/// One line per family that does not prove the expected pattern, naming the model, the
/// family and each minor whose sign is not the expected one.
fn prove_findings(name: &str, p: &Proved) -> Vec<String> {
    let mut out = Vec::new();
    if let Some(c) = p.climb.as_ref().filter(|c| !c.feasible) {
        let (lo, hi) = &c.requested;
        out.push(format!(
            "{name}: family vertical_climb: no feasible climb rate in [{lo}, {hi}] m/s"
        ));
    }
    for r in &p.families {
        let family = family_label(&r.name, r.failed.as_deref());
        let head = format!("{name}: family {family}");
        match (&r.pattern, r.proof.failing()) {
            (Some(pat), _) if *pat == p.expected => {}
            (Some(pat), _) => {
                for (k, (got, want)) in pat.chars().zip(p.expected.chars()).enumerate() {
                    if got != want {
                        out.push(format!(
                            "{head}: minor {} is {got} where {want} is expected",
                            k + 1
                        ));
                    }
                }
            }
            (None, Some((k, o))) => out.push(format!("{head}: {}", unproved(k, o, &p.expected))),
            (None, None) => out.push(format!("{head}: no pattern")),
        }
    }
    out
}

/// "minor 2 is + at t_psi = … where - is expected" for a witness of the other sign,
/// else "minor 2 is not proved: …".
fn unproved(k: usize, o: &MinorOutcome, expected: &str) -> String {
    let want = expected.chars().nth(k - 1).unwrap_or('?');
    let witness = match o {
        MinorOutcome::Counterexample(c) => c.witness.as_ref(),
        _ => None,
    };
    match witness {
        Some((at, sign)) => {
            let at: Vec<String> = at.iter().map(|(v, x)| point_text(v, x)).collect();
            format!(
                "minor {k} is {} at {} where {want} is expected",
                sign.symbol(),
                at.join(", ")
            )
        }
        None => format!("minor {k} is not proved{}", witness_text(o)),
    }
}

/// The stored certificate: present, valid for the model, equal to a fresh proof's (with
/// the manifest's options, else those the certificate implies); written on `update`.
fn certificate_check(
    e: &Entry,
    name: &str,
    a: &rotorproof_airframe::Airframe,
    (request, proved): (&ProveRequest, &Proved),
    update: bool,
) -> Result<Finding, EngineError> {
    let path = &e.certificate;
    let shown = path.display().to_string();
    let mut finding = Finding::passed(shown.clone());
    let stale = if !path.exists() {
        format!("{shown} is missing")
    } else {
        let stored = read_json(path)?;
        let implied;
        let options = match &e.options {
            Some(o) => o,
            None => {
                implied = implied_request(&stored, &e.model);
                &implied
            }
        };
        let fresh_proof;
        let fresh = if without_source(options) == without_source(request) {
            proved
        } else {
            fresh_proof = prove_airframe(options, a, &NoProgress)?;
            &fresh_proof
        };
        let Some(fresh_text) = certificate_text(a, fresh)? else {
            finding.status = CheckStatus::Failed;
            let why = prove_findings(name, fresh);
            finding.details = vec![format!(
                "{shown}: not compared: a fresh proof with its options does not prove every \
                 family ({})",
                why.first().map_or("", String::as_str)
            )];
            return Ok(finding);
        };
        let verdict = check_cert(
            &CheckCertRequest {
                certificate: path.clone(),
                model: Some(e.model.clone()),
            },
            &NoProgress,
        )?
        .verdict;
        let fresh_value =
            rotorproof_json::parse(&fresh_text, &rotorproof_json::Limits::CERTIFICATE)
                .map_err(EngineError::input)?;
        // A certificate of another version of the model is stale: say how it differs.
        match (verdict, difference(&stored, &fresh_value)) {
            (CertVerdict::Valid { .. }, None) => return Ok(finding),
            (CertVerdict::Invalid { reason }, _) => format!("{shown} is INVALID: {reason}"),
            (CertVerdict::InvalidForModel { model, reason }, None) => {
                format!("{shown} is INVALID for model {model}: {reason}")
            }
            (_, Some(d)) => format!("{shown} is stale: {d}"),
        }
    };
    if !update {
        finding.status = CheckStatus::Failed;
        finding.details = vec![stale];
        finding.remedy = Some("update");
        return Ok(finding);
    }
    write_fresh(e, a, request, proved, stale)
}

/// Writes the certificate a fresh proof gives (the manifest's options, else the
/// model's), then re-checks it; never for a model that does not prove.
fn write_fresh(
    e: &Entry,
    a: &rotorproof_airframe::Airframe,
    request: &ProveRequest,
    proved: &Proved,
    stale: String,
) -> Result<Finding, EngineError> {
    let path = &e.certificate;
    let shown = path.display().to_string();
    let mut finding = Finding::passed(shown.clone());
    let fresh;
    let proved = match &e.options {
        Some(_) => proved,
        None => {
            // A stale certificate keeps the options it was made with.
            let options = if path.exists() {
                read_json(path).map(|v| implied_request(&v, &e.model))?
            } else {
                request.clone()
            };
            fresh = prove_airframe(&options, a, &NoProgress)?;
            &fresh
        }
    };
    let Some(text) = certificate_text(a, proved)? else {
        finding.status = CheckStatus::Failed;
        finding.details = vec![format!(
            "{stale}; not written: the model does not prove every family"
        )];
        return Ok(finding);
    };
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|err| EngineError::io(dir, err))?;
    }
    std::fs::write(path, &text).map_err(|err| EngineError::Io {
        path: shown.clone(),
        what: "cannot write: ",
        source: err,
    })?;
    let recheck = check_cert(
        &CheckCertRequest {
            certificate: path.clone(),
            model: Some(e.model.clone()),
        },
        &NoProgress,
    )?;
    finding.status = CheckStatus::Written;
    finding.details = vec![format!("wrote {shown}: {}", stale_reason(&stale, &shown))];
    if recheck.outcome != Outcome::Ok {
        finding.status = CheckStatus::Failed;
        finding.details = vec![format!("{shown}: written but does not re-check")];
    }
    Ok(finding)
}

/// "it was missing", "it was stale: …" from "FILE is missing", "FILE is stale: …".
fn stale_reason(stale: &str, shown: &str) -> String {
    let rest = stale.strip_prefix(shown).unwrap_or(stale);
    format!("it was{}", rest.strip_prefix(" is").unwrap_or(rest))
}

/// A request's options, whatever airframe it names.
fn without_source(r: &ProveRequest) -> ProveRequest {
    ProveRequest {
        source: Source::File(PathBuf::new()),
        out: None,
        ..r.clone()
    }
}

//! `report`: verify a frame, write its document as `verify.json` and the page drawn
//! from that JSON text (and the model's rotor geometry) as `index.html`, both under the
//! request's `out` directory.

use crate::policy::{PolicyDoc, PolicyRequest, default_reverse_fraction, policy_doc};
use crate::{EngineError, Outcome, Progress, VerifyRequest};
use rotorproof_airframe::{Airframe, Spin};
use rotorproof_failures::Policy;
use rotorproof_field::{Field, OrderedField};
use rotorproof_report::{Frame, Page, PolicyView, RotorMark, VerifyView};
use std::path::{Path, PathBuf};

/// The page's file name under `out`.
pub const PAGE_FILE: &str = "index.html";
/// The verify document's file name under `out` (the page links it).
pub const VERIFY_FILE: &str = "verify.json";
/// The policy sections' file name under `out`: verify's `policy` for each of
/// PX4's failure modes (the page links it).
pub const POLICIES_FILE: &str = "policies.json";

/// What `report` is asked: the verify request and the directory to write.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportRequest {
    pub verify: VerifyRequest,
    /// Created if absent; the two files in it are replaced.
    pub out: PathBuf,
    /// The command line that writes the verify JSON, as the page names it.
    pub json_command: String,
}

/// The files written, and what verify found that the binary says on stderr.
#[derive(Debug)]
pub struct ReportReport {
    /// Verify's outcome (the page is written either way).
    pub outcome: Outcome,
    /// The page, then the verify JSON, as paths under `out`.
    pub written: Vec<PathBuf>,
    pub notes: Vec<String>,
    pub broken_expectations: Vec<String>,
    /// "cannot hover: …", or `None`.
    pub hover_failure: Option<String>,
}

/// Runs verify and writes the page and its document.
pub fn report(req: &ReportRequest, progress: &dyn Progress) -> Result<ReportReport, EngineError> {
    // A directory that cannot be made is refused before the analysis runs; one made for
    // a source that then fails is removed again (only if still empty).
    let existed = req.out.exists();
    std::fs::create_dir_all(&req.out).map_err(|e| out_error(&req.out, "cannot create", e))?;
    let found = crate::verify::find(&req.verify, progress).inspect_err(|_| {
        if !existed {
            let _ = std::fs::remove_dir(&req.out);
        }
    })?;
    let v = crate::verify::report_of(&found, &req.verify);
    v.resolve_exact();
    let json = serde_json::to_string_pretty(&v).map_err(EngineError::input)? + "\n";
    let policies = serde_json::to_string_pretty(&px4_policies(&found.airframe))
        .map_err(EngineError::input)?
        + "\n";
    let html = page(&found.airframe, &json, &policies, &req.json_command)?;
    let page_path = req.out.join(PAGE_FILE);
    let json_path = req.out.join(VERIFY_FILE);
    let policies_path = req.out.join(POLICIES_FILE);
    std::fs::write(&json_path, &json).map_err(|e| out_error(&json_path, "cannot write", e))?;
    std::fs::write(&policies_path, &policies)
        .map_err(|e| out_error(&policies_path, "cannot write", e))?;
    std::fs::write(&page_path, &html).map_err(|e| out_error(&page_path, "cannot write", e))?;
    Ok(ReportReport {
        outcome: v.outcome,
        written: vec![page_path, json_path, policies_path],
        notes: v.document.notes.clone(),
        broken_expectations: v.document.expectations.broken.clone(),
        hover_failure: v.document.hover_failure.clone(),
    })
}

/// PX4's two failure modes, the reverse fraction at PX4's default.
fn px4_policies(a: &Airframe) -> Vec<PolicyDoc> {
    [
        Policy::StopOpposite,
        Policy::ReverseOpposite {
            fraction: default_reverse_fraction(),
        },
    ]
    .into_iter()
    .map(|policy| {
        let default_fraction = matches!(policy, Policy::ReverseOpposite { .. });
        policy_doc(
            a,
            &PolicyRequest {
                policy,
                default_fraction,
            },
        )
    })
    .collect()
}

/// The page of the JSON texts: what the reader of the files sees is what is drawn.
pub fn page(
    airframe: &Airframe,
    verify_json: &str,
    policies: &str,
    json_command: &str,
) -> Result<String, EngineError> {
    let doc = VerifyView::from_json(verify_json)
        .map_err(|e| EngineError::Input(format!("the verify document: {e}")))?;
    let policies: Vec<PolicyView> = serde_json::from_str(policies)
        .map_err(|e| EngineError::Input(format!("the policy documents: {e}")))?;
    let frame = frame(airframe);
    Ok(rotorproof_report::render(&Page {
        doc: &doc,
        frame: &frame,
        json_href: VERIFY_FILE,
        json_command,
        policies: &policies,
        policies_href: POLICIES_FILE,
    }))
}

/// The rotors as drawn (doubles: display only).
pub fn frame(a: &Airframe) -> Frame {
    Frame {
        rotors: a
            .rotors
            .iter()
            .map(|r| RotorMark {
                x: r.x.to_f64(),
                y: r.y.to_f64(),
                z: r.z.to_f64(),
                spin: match r.spin {
                    Spin::P => rotorproof_report::Spin::P,
                    Spin::N => rotorproof_report::Spin::N,
                },
                tilted: !(r.thrust_dir[0].is_zero() && r.thrust_dir[1].is_zero()),
            })
            .collect(),
    }
}

/// `out DIR: cannot write: …` (the request field, the path, the system's reason).
fn out_error(path: &Path, what: &str, e: std::io::Error) -> EngineError {
    EngineError::Input(format!("out {}: {what}: {e}", path.display()))
}

//! `survey`: the designer's summary of several frames side by side — the
//! compensable patterns by number of failed rotors and the thrust-to-weight
//! that survives any k failures — from the same failure analysis `verify` runs
//! (no envelope, no proofs).

use crate::exact::ExactValue;
use crate::input::load_file;
use crate::patterns::model_thrust_to_weight;
use crate::{EngineError, Outcome, Progress};
use rotorproof_failures::{Outputs, analyze, analyze_outputs};
use serde::Serialize;
use std::path::PathBuf;

/// The most model files one survey takes.
pub const MAX_SURVEY_MODELS: usize = 256;

/// Which frames, to which depth.
#[derive(Debug, Clone, PartialEq)]
pub struct SurveyRequest {
    /// Model files, or directories standing for their `*.json` files in
    /// byte order of the names (so a table regenerates identically anywhere).
    pub models: Vec<PathBuf>,
    /// Patterns of up to K failed rotors (the same K for every frame, at most
    /// its rotor count).
    pub max_failures: usize,
}

/// One frame's row.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct SurveyRow {
    /// The model file as given.
    pub source: String,
    /// The model's name.
    pub name: String,
    /// n.
    pub rotors: usize,
    /// Spins from rotor 1.
    pub arrangement: String,
    /// Entry k: [compensable, total] patterns of k failed rotors.
    pub counts: Vec<[usize; 2]>,
    /// Entry k: the least thrust-to-weight n·max f_max/(m·g) above which every
    /// pattern of at most k failed rotors is compensable; null: never.
    pub survive_any: Vec<Option<ExactValue>>,
    /// The model's own n·max f_max/(m·g); null without a thrust limit.
    pub model_thrust_to_weight: Option<ExactValue>,
    /// Which inputs of `model_thrust_to_weight` ("mass", "f_max") an importer took from its
    /// defaults (empty: all from the model's source).
    pub model_thrust_to_weight_defaults: Vec<String>,
    /// The most k the model's motors survive (every pattern of at most k); null: cannot hover.
    pub survives: Option<usize>,
    /// `survive_any` with yaw given up ((F_z, T_x, T_y) held, T_z free).
    pub yaw_free_survive_any: Vec<Option<ExactValue>>,
    /// `survives` with yaw given up; null: cannot hover even so.
    pub yaw_free_survives: Option<usize>,
}

/// The document of `survey --json` (docs/schema/survey.json).
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct SurveyReport {
    #[serde(skip)]
    pub outcome: Outcome,
    /// K: patterns of up to K failed rotors, the same for every frame.
    pub max_failures: usize,
    /// One row per model file, in the order given (a directory's files by name).
    pub rows: Vec<SurveyRow>,
}

/// Surveys the frames in the order given; `Failed` when some frame cannot hover.
pub fn survey(req: &SurveyRequest, progress: &dyn Progress) -> Result<SurveyReport, EngineError> {
    let models = expand(&req.models)?;
    if models.is_empty() || models.len() > MAX_SURVEY_MODELS {
        return Err(EngineError::Input(format!(
            "survey: give 1 to {MAX_SURVEY_MODELS} model files (got {})",
            models.len()
        )));
    }
    progress.begin(
        "analysing the frames' failure patterns",
        models.len() as u64,
    );
    let mut rows = Vec::new();
    for path in &models {
        rows.push(row(path, req.max_failures)?);
        progress.advance(1);
    }
    progress.finish();
    let ok = rows.iter().all(|r| r.survives.is_some());
    Ok(SurveyReport {
        outcome: Outcome::of(ok),
        max_failures: req.max_failures,
        rows,
    })
}

/// Files as given; a directory becomes its `*.json` files, sorted by name.
fn expand(paths: &[PathBuf]) -> Result<Vec<PathBuf>, EngineError> {
    let mut out = Vec::new();
    for p in paths {
        if !p.is_dir() {
            out.push(p.clone());
            continue;
        }
        let io = |e| EngineError::Io {
            path: p.display().to_string(),
            what: "cannot read: ",
            source: e,
        };
        let mut files: Vec<PathBuf> = std::fs::read_dir(p)
            .map_err(io)?
            .map(|e| e.map(|e| e.path()).map_err(io))
            .collect::<Result<_, _>>()?;
        files.retain(|f| f.is_file() && f.extension().is_some_and(|x| x == "json"));
        files.sort();
        out.extend(files);
        if out.len() > MAX_SURVEY_MODELS {
            break;
        }
    }
    Ok(out)
}

fn row(path: &std::path::Path, max_failures: usize) -> Result<SurveyRow, EngineError> {
    let a = load_file(path)?;
    let shown = path.display().to_string();
    let analysis =
        analyze(&a, max_failures).map_err(|e| EngineError::Input(format!("{shown}: {e}")))?;
    let survival = analysis.survival();
    let free = analyze_outputs(&a, max_failures, Outputs::YawFree)
        .map_err(|e| EngineError::Input(format!("{shown}: {e}")))?
        .survival();
    let counts = analysis.tallies();
    Ok(SurveyRow {
        source: shown,
        name: a.name.clone(),
        rotors: a.rotor_count(),
        arrangement: a.arrangement(),
        counts,
        survive_any: survival
            .thresholds
            .iter()
            .map(|t| t.as_ref().map(ExactValue::of))
            .collect(),
        model_thrust_to_weight: model_thrust_to_weight(&a).as_ref().map(ExactValue::of),
        yaw_free_survive_any: free
            .thresholds
            .iter()
            .map(|t| t.as_ref().map(ExactValue::of))
            .collect(),
        yaw_free_survives: free.survives,
        model_thrust_to_weight_defaults: crate::import::defaulted_inputs(&a.description)
            .into_iter()
            .map(str::to_string)
            .collect(),
        survives: survival.survives,
    })
}

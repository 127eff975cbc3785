//! What the importers' command lines share: the common options (where the model goes, mass,
//! inertia, envelope) and the value parsers the flight-stack definitions use.

use clap::Args;
use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use rotorproof_engine::import::{IMPORT_ENVELOPES, ImportEnvelope};
use rotorproof_engine::values::{Q, positive_exact};
use std::path::PathBuf;

/// Any UTF-8 text (clap refuses a non-UTF-8 argument before this runs).
pub(crate) fn text(s: &str) -> Result<String, String> {
    Ok(s.to_string())
}

/// A path, as UTF-8 text: a non-UTF-8 argument is a usage error everywhere.
pub(crate) fn path(s: &str) -> Result<PathBuf, String> {
    Ok(PathBuf::from(s))
}

/// "JX,JY,JZ": three positive exact numbers.
pub(crate) fn inertia(s: &str) -> Result<Inertia, String> {
    rotorproof_engine::values::inertia(s).map(Inertia)
}

/// `--inertia`: three numbers (a newtype, so clap takes it as one value).
#[derive(Debug, Clone)]
pub(crate) struct Inertia(pub(crate) [Q; 3]);

/// The options every importer shares: where the model goes, and the mass and
/// inertia that no flight-stack file holds (defaults: the engine's, shown).
#[derive(Args, Debug)]
pub(crate) struct ImportCommon {
    /// Write the model to this file (an existing file only with --force) [default: stdout]
    #[arg(long, value_name = "MODEL.json", value_parser = path)]
    pub(crate) out: Option<PathBuf>,
    /// Overwrite the --out file if it exists
    #[arg(long)]
    pub(crate) force: bool,
    #[arg(
        long,
        value_name = "KG",
        value_parser = positive_exact,
        allow_hyphen_values = true,
        help = format!("Mass in kg, exact [default: {}]", rotorproof_engine::import::DEFAULT_MASS)
    )]
    pub(crate) mass: Option<Q>,
    #[arg(
        long,
        value_name = "JX,JY,JZ",
        value_parser = inertia,
        allow_hyphen_values = true,
        help = format!(
            "Inertia J_x,J_y,J_z in kg m^2, exact [default: {}]",
            rotorproof_engine::import::DEFAULT_INERTIA.join(",")
        )
    )]
    pub(crate) inertia: Option<Inertia>,
    /// The operating envelope written into the model (verify's design conditions, generate's
    /// hover) [default: hover]
    #[arg(long, value_name = "ENVELOPE", value_parser = envelope_parser())]
    pub(crate) envelope: Option<ImportEnvelope>,
}

/// What each importable envelope holds, for `--help` (the conditions from the engine).
fn envelope_help(e: ImportEnvelope) -> String {
    let names = |e: ImportEnvelope| {
        e.envelope().map_or_else(Vec::new, |env| {
            env.conditions.into_iter().map(|c| c.name).collect()
        })
    };
    match e {
        ImportEnvelope::Hover => "hover at psi = 0, the condition generate designs at".to_string(),
        ImportEnvelope::Standard => {
            format!("the built-in frames' envelope: {}", names(e).join(", "))
        }
        ImportEnvelope::None => "no conditions: verify analyses failures only".to_string(),
    }
}

/// The envelopes an importer writes, as possible values (so `--help` lists them).
fn envelope_parser() -> impl TypedValueParser<Value = ImportEnvelope> {
    let values = IMPORT_ENVELOPES.map(|e| PossibleValue::new(e.name()).help(envelope_help(e)));
    PossibleValuesParser::new(values)
        .try_map(|s| ImportEnvelope::parse(&s).map_err(|e| e.to_string()))
}

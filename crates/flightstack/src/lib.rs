//! PX4 and ArduPilot airframes to rotorproof model files and back. rotorproof-px4 and
//! rotorproof-ardupilot read and write the flight stacks' own formats and know nothing of
//! the model file; this crate converts between the two: it adds what the flight stacks'
//! files do not hold (mass, inertia, drag, g, thrust limits, the operating envelope), one
//! set of stated defaults for both stacks, each default used announced in a note and in
//! the model's description. One crate above both parsers, so that they stay free of the
//! model format and the defaults are written once.
//!
//! Invariants: a model it returns reads back through the model reader; it reads no
//! files (the caller hands it the bytes) and prints nothing; errors are one line naming
//! the request field or the input line. Written text names a request option as the
//! caller's [`OptionNames`] spell it (the binary gives its flags).

pub mod ardupilot;
pub mod px4;

use rotorproof_airframe::{Envelope, EnvelopeFile};
use rotorproof_field::quote;
use std::collections::BTreeMap;

/// The largest PX4 file read (bytes).
pub const PX4_MAX_BYTES: usize = rotorproof_px4::MAX_FILE_BYTES;
/// The largest ArduPilot FRAME_CLASS 15 script read (bytes).
pub const LUA_SCRIPT_MAX_BYTES: usize = rotorproof_ardupilot::lua::MAX_SCRIPT_BYTES;

/// The request options the converters' written text names: `mass`, `inertia`, `f_max`
/// (import) and `rotate_deg` (export).
pub const NAMED_OPTIONS: [&str; 4] = ["mass", "inertia", "f_max", "rotate_deg"];

/// How a note or a model's description names a request option: the caller's word for
/// each of [`NAMED_OPTIONS`] (the binary: its flag, `--mass`); an option without one is
/// named by its field.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct OptionNames(BTreeMap<String, String>);

impl OptionNames {
    /// Each of [`NAMED_OPTIONS`] as `spell` names it.
    pub fn new(spell: impl Fn(&str) -> Option<String>) -> OptionNames {
        let names = NAMED_OPTIONS
            .iter()
            .filter_map(|f| spell(f).map(|w| (f.to_string(), w)))
            .collect();
        OptionNames(names)
    }

    /// The word for `field`.
    pub fn of<'a>(&'a self, field: &'a str) -> &'a str {
        self.0.get(field).map_or(field, String::as_str)
    }
}

/// A requested model name: 1 to [`MAX_NAME_CHARS`] characters, no control characters.
fn check_name(name: &Option<String>) -> Result<(), String> {
    match name {
        Some(n)
            if n.trim().is_empty()
                || n.chars().count() > MAX_NAME_CHARS
                || n.chars().any(char::is_control) =>
        {
            Err(format!(
                "name: {} must be 1 to {MAX_NAME_CHARS} characters without control characters",
                quote(n)
            ))
        }
        _ => Ok(()),
    }
}

// The values flight-stack files do not hold: one set of stated defaults for every importer
// (each used default is announced and written into the model's description).
/// The mass when the request gives none (kg): PX4's Gazebo Iris, a typical 450 mm quadrotor.
pub const DEFAULT_MASS: &str = "1.5";
/// The inertia when the request gives none (kg·m²): the same Iris model.
pub const DEFAULT_INERTIA: [&str; 3] = ["0.029125", "0.029125", "0.055225"];
/// Translational and rotational drag (Table 6.1 of the dissertation, as the shipped models).
pub const DEFAULT_DRAG: [&str; 2] = ["0.25", "0.001"];
/// Standard gravity (m/s²).
pub const DEFAULT_G: &str = "9.81";
/// The longest model name a request may give (characters).
pub const MAX_NAME_CHARS: usize = 100;

/// The operating envelope an importer writes into the model: flight-stack files hold none,
/// and `verify`'s design conditions and `generate` need at least the hover `generate`
/// designs at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ImportEnvelope {
    /// Hover at ψ = 0, the one condition `generate` designs for.
    #[default]
    Hover,
    /// The built-in families' envelope ([`Envelope::standard`]): hover, hover at ψ = 30°,
    /// climb at 1 m/s, cruise along x_E at 4 and 12 m/s, along y_E at 4 m/s, one fixed
    /// attitude — the conditions of the shipped models.
    Standard,
    /// No envelope: only the failure analysis applies.
    None,
}

/// Every envelope an importer can write, in the order help lists them.
pub const IMPORT_ENVELOPES: [ImportEnvelope; 3] = [
    ImportEnvelope::Hover,
    ImportEnvelope::Standard,
    ImportEnvelope::None,
];

impl ImportEnvelope {
    pub fn name(self) -> &'static str {
        match self {
            ImportEnvelope::Hover => "hover",
            ImportEnvelope::Standard => "standard",
            ImportEnvelope::None => "none",
        }
    }

    pub fn parse(s: &str) -> Result<ImportEnvelope, String> {
        IMPORT_ENVELOPES
            .into_iter()
            .find(|e| e.name() == s)
            .ok_or_else(|| {
                let names: Vec<&str> = IMPORT_ENVELOPES.iter().map(|e| e.name()).collect();
                format!(
                    "envelope: {} is not an envelope ({})",
                    quote(s),
                    names.join(", ")
                )
            })
    }

    /// The conditions written, `None` for no envelope.
    pub fn envelope(self) -> Option<Envelope> {
        let mut standard = Envelope::standard();
        match self {
            ImportEnvelope::Hover => {
                standard.conditions.truncate(1);
                Some(standard)
            }
            ImportEnvelope::Standard => Some(standard),
            ImportEnvelope::None => None,
        }
    }
}

/// The envelope of a request (`None`: the default, hover), its model-file object and the
/// note that says what was written and whether it was the default.
fn envelope_of(chosen: Option<ImportEnvelope>) -> (Option<EnvelopeFile>, String) {
    let e = chosen.unwrap_or_default();
    let origin = if chosen.is_some() {
        "as requested"
    } else {
        "default"
    };
    let written = e.envelope();
    let note = match &written {
        Some(env) => {
            let names: Vec<&str> = env.conditions.iter().map(|c| c.name.as_str()).collect();
            format!(
                "envelope {} ({origin}): operating conditions {}",
                e.name(),
                names.join(", ")
            )
        }
        None => format!(
            "envelope none ({origin}): no operating conditions (verify analyses failures only;              generate needs hover)"
        ),
    };
    (written.as_ref().map(EnvelopeFile::of), note)
}

/// What an importer produced: the model file's text, what it assumed (each default it used,
/// each convention it applied), and how many input lines set nothing it reads.
#[derive(Debug, Clone, serde::Serialize, schemars::JsonSchema)]
pub struct ImportReport {
    /// The model-file JSON (validated by the model reader before it is returned).
    pub model: String,
    /// One line each: defaults used, conventions applied, limits of the flight stack.
    pub notes: Vec<String>,
    /// Input lines ignored (parameters and commands that set nothing of the airframe).
    pub ignored: usize,
}

/// The inputs of a model's thrust-to-weight n·max f_max/(m·g) that an importer took from its
/// stated defaults rather than from the flight stack's file or the user: `"mass"`, `"f_max"`.
/// Read from the description the importers write (a clause naming the value, then
/// "(default"), so a hand-written model has none.
pub fn defaulted_inputs(description: &str) -> Vec<&'static str> {
    let clauses: Vec<&str> = description
        .split("; ")
        .flat_map(|c| c.split(". "))
        .map(str::trim)
        .collect();
    // `import ardupilot` lists its defaults in one sentence instead.
    let listed: Vec<&str> = description
        .split("Defaults (not in ArduPilot's data): ")
        .nth(1)
        .map_or_else(Vec::new, |rest| {
            rest.split(". ").next().unwrap_or("").split("; ").collect()
        });
    let defaulted = |key: &str| {
        clauses
            .iter()
            .any(|c| c.starts_with(key) && c.contains("(default"))
            || listed.iter().any(|c| c.starts_with(key))
    };
    ["mass", "f_max"]
        .into_iter()
        .filter(|k| defaulted(&format!("{k} ")))
        .collect()
}

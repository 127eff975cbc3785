//! Importing and exporting flight-stack airframes: the policy around rotorproof-flightstack's
//! converters — the request checked, then the files read (with their size limits), then
//! converted; the converters' errors become [`EngineError`]s.

pub use rotorproof_field::Q;
pub use rotorproof_flightstack::ardupilot::{
    ArdupilotExportReport, ArdupilotImportRequest, ArdupilotSource,
};
pub use rotorproof_flightstack::px4::{ImportPx4Request, Px4Input};
pub use rotorproof_flightstack::{
    DEFAULT_DRAG, DEFAULT_G, DEFAULT_INERTIA, DEFAULT_MASS, IMPORT_ENVELOPES, ImportEnvelope,
    ImportReport, MAX_NAME_CHARS, NAMED_OPTIONS, OptionNames, defaulted_inputs,
};

use crate::EngineError;
use crate::input::{Format, read_bytes, read_text};
use rotorproof_airframe::Airframe;
use rotorproof_flightstack::{ardupilot, px4};
use std::path::{Path, PathBuf};

/// What `export ardupilot` is asked.
#[derive(Debug, Clone, PartialEq)]
pub struct ArdupilotExportRequest {
    pub model: PathBuf,
    /// The model's x_B is this many degrees clockwise of the nose (an OCTA/X import: 22.5);
    /// the factors are then turned into ArduPilot's axes. `None`: the rotation the model's
    /// description states (written by `import ardupilot`), else 0.
    pub rotate_deg: Option<Q>,
    /// How the notes name the options.
    pub names: OptionNames,
}

/// The name the description cites and the bytes of a PX4 input.
fn read_px4(input: &Px4Input) -> Result<(String, Vec<u8>), EngineError> {
    match input {
        Px4Input::Text { name, bytes } => Ok((name.clone(), bytes.clone())),
        Px4Input::File(path) => {
            let name = path.file_name().map_or_else(
                || path.display().to_string(),
                |n| n.to_string_lossy().into_owned(),
            );
            Ok((name, read_bytes(path, Format::Px4)?))
        }
    }
}

/// Reads a PX4 airframe script or QGroundControl `.params` file into a model file
/// (rotorproof-flightstack's `px4::import`).
pub fn import_px4(req: &ImportPx4Request) -> Result<ImportReport, EngineError> {
    px4::check(req)?;
    let (source, bytes) = read_px4(&req.input)?;
    Ok(px4::import(req, &source, &bytes)?)
}

/// The PX4 airframe script of an airframe (rotorproof-flightstack's `px4::export`).
pub fn export_px4(airframe: &Airframe) -> Result<String, EngineError> {
    Ok(px4::export(airframe)?)
}

/// [`export_px4`] of a model file.
pub fn export_px4_file(path: &Path) -> Result<String, EngineError> {
    export_px4(&crate::input::load_file(path)?)
}

/// Runs `import ardupilot`: a table frame, or the script the request names.
pub fn import_ardupilot(req: &ArdupilotImportRequest) -> Result<ImportReport, EngineError> {
    ardupilot::check(req)?;
    let script = match &req.source {
        ArdupilotSource::Table(_) => None,
        ArdupilotSource::Script(path) => Some(read_text(path, Format::LuaScript)?),
    };
    Ok(ardupilot::import(req, script.as_deref())?)
}

/// Runs `export ardupilot`.
pub fn export_ardupilot(
    req: &ArdupilotExportRequest,
) -> Result<ArdupilotExportReport, EngineError> {
    let airframe = crate::input::load_file(&req.model)?;
    let options = ardupilot::ExportOptions {
        rotate_deg: req.rotate_deg.clone(),
        names: req.names.clone(),
    };
    Ok(ardupilot::export(
        &airframe,
        &req.model.display().to_string(),
        &options,
    )?)
}

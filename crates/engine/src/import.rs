//! Importing and exporting flight-stack airframes: each stack's entry points live in their own
//! module; the report type is shared.

mod ardupilot;
mod px4;

pub use ardupilot::{
    ArdupilotExportReport, ArdupilotExportRequest, ArdupilotImportRequest, ArdupilotSource,
    export_ardupilot, import_ardupilot,
};
pub use px4::{
    DEFAULT_DRAG, DEFAULT_G, DEFAULT_INERTIA, DEFAULT_MASS, ImportPx4Request, MAX_NAME_CHARS,
    Px4Input, export_px4, export_px4_file, import_px4,
};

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

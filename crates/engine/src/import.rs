//! Flight-stack airframes in and out: importers write a model file (JSON text) from a
//! flight stack's description of a frame, exporters write the flight stack's text from a
//! model file. One module per flight stack.

mod ardupilot;
pub use ardupilot::{
    ArdupilotExportReport, ArdupilotExportRequest, ArdupilotImportRequest, ArdupilotSource,
    export_ardupilot, import_ardupilot,
};

/// What an importer produced: the model file's text, what it decided (one note each, for
/// stderr) and how many input lines or statements it ignored.
#[derive(Debug, Clone, serde::Serialize, schemars::JsonSchema)]
pub struct ImportReport {
    /// The model file (JSON text, ending in a newline).
    pub model: String,
    pub notes: Vec<String>,
    pub ignored: usize,
}

//! Importing and exporting flight-stack airframes: each stack's entry points live in their own
//! module; the report type is shared.

mod ardupilot;
mod px4;

pub use ardupilot::{
    ArdupilotExportReport, ArdupilotExportRequest, ArdupilotImportRequest, ArdupilotSource,
    export_ardupilot, import_ardupilot,
};
pub use px4::{ImportPx4Request, Px4Input, export_px4, export_px4_file, import_px4};

// The values flight-stack files do not hold: one set of stated defaults for every importer
// (each used default is announced and written into the model's description).
/// The mass when `--mass` is not given (kg): PX4's Gazebo Iris, a typical 450 mm quadrotor.
pub const DEFAULT_MASS: &str = "1.5";
/// The inertia when `--inertia` is not given (kg·m²): the same Iris model.
pub const DEFAULT_INERTIA: [&str; 3] = ["0.029125", "0.029125", "0.055225"];
/// Translational and rotational drag (Table 6.1 of the dissertation, as the shipped models).
pub const DEFAULT_DRAG: [&str; 2] = ["0.25", "0.001"];
/// Standard gravity (m/s²).
pub const DEFAULT_G: &str = "9.81";
/// The longest `--name` (characters).
pub const MAX_NAME_CHARS: usize = 100;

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

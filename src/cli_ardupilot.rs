//! `import ardupilot` and `export ardupilot` on the command line: their clap definitions
//! and the request they build.

use crate::cli_import::{ImportCommon, path, text};
use clap::Args;
use rotorproof_engine::import::{ArdupilotImportRequest, ArdupilotSource, OptionNames, Q};
use rotorproof_engine::values::{exact, positive_exact};
use std::path::PathBuf;

/// `import ardupilot` as parsed.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportArgs {
    pub request: ArdupilotImportRequest,
    pub out: Option<PathBuf>,
    pub force: bool,
}

/// `export ardupilot` as parsed.
#[derive(Debug, Clone, PartialEq)]
pub struct ExportArgs {
    pub model: PathBuf,
    pub rotate_deg: Option<Q>,
    pub out: Option<PathBuf>,
    pub force: bool,
}

#[derive(Args, Debug)]
#[command(
    args_override_self = true,
    after_help = "Conversion: ArduPilot's angle a clockwise from the nose becomes deg = -a \
                  counter-clockwise from x_B (x forward, y left); yaw factor +1 (CCW) is spin P, \
                  -1 (CW) is N; rotor j is motor j; the testing order is kept. OCTA's 22.5 deg \
                  arms are rotated by motor 1's angle (stated in the notes and the model); \
                  DECA needs sqrt 5 and is refused. Defaults for what ArduPilot does not store \
                  (mass, inertia, c_m, drag, the envelope) are announced on stderr and written \
                  into the model's description."
)]
pub struct ImportCli {
    /// CLASS/TYPE by name or number, as FRAME_CLASS/FRAME_TYPE (OCTAQUAD/X, 4/1)
    #[arg(value_name = "CLASS/TYPE", value_parser = text, required_unless_present = "script")]
    frame: Option<String>,
    /// Read a FRAME_CLASS 15 script (MotorsMatrix:add_motor_raw calls) instead of the table
    #[arg(long, value_name = "FILE.lua", value_parser = path, conflicts_with = "frame")]
    script: Option<PathBuf>,
    /// Arm length in m (required for CLASS/TYPE; for --script the length of a factor 1
    /// [default: the script's rotorproof-scale line])
    #[arg(long, value_name = "M", value_parser = positive_exact, allow_hyphen_values = true)]
    arm_length: Option<Q>,
    #[command(flatten)]
    common: ImportCommon,
    /// Per-rotor thrust limit in N [default: none, thrusts in [0, inf)]
    #[arg(long, value_name = "N", value_parser = positive_exact, allow_hyphen_values = true)]
    f_max: Option<Q>,
    /// Drag-to-thrust ratio of every rotor [default: 0.0025]
    #[arg(long, value_name = "C", value_parser = positive_exact, allow_hyphen_values = true)]
    c_m: Option<Q>,
    /// The model's name [default: "ArduPilot CLASS/TYPE"]
    #[arg(long, value_name = "S", value_parser = text)]
    name: Option<String>,
}

#[derive(Args, Debug)]
#[command(args_override_self = true)]
pub struct ExportCli {
    /// The model file
    #[arg(value_name = "MODEL.json", value_parser = path)]
    model: PathBuf,
    /// The model's x_B is A degrees clockwise of the nose: turn the factors into ArduPilot's
    /// axes [default: the rotation the model's description states (OCTA/X: 22.5), else 0]
    #[arg(long, value_name = "A", value_parser = exact, allow_hyphen_values = true)]
    rotate_deg: Option<Q>,
    /// Write the script here (refuses an existing file unless --force) [default: stdout]
    #[arg(long, value_name = "FILE.lua", value_parser = path)]
    out: Option<PathBuf>,
    /// Overwrite --out if it exists
    #[arg(long)]
    force: bool,
}

impl ImportCli {
    /// The parsed arguments; `names` spells the request fields as the user typed them.
    pub fn into_args(self, names: OptionNames) -> ImportArgs {
        let c = self;
        let source = match (c.script, c.frame) {
            (Some(p), _) => ArdupilotSource::Script(p),
            (None, f) => ArdupilotSource::Table(f.unwrap_or_default()),
        };
        ImportArgs {
            request: ArdupilotImportRequest {
                source,
                arm_length: c.arm_length,
                mass: c.common.mass,
                inertia: c.common.inertia.map(|i| i.0),
                f_max: c.f_max,
                c_m: c.c_m,
                name: c.name,
                envelope: c.common.envelope,
                names,
            },
            out: c.common.out,
            force: c.common.force,
        }
    }
}

impl From<ExportCli> for ExportArgs {
    fn from(c: ExportCli) -> ExportArgs {
        ExportArgs {
            model: c.model,
            rotate_deg: c.rotate_deg,
            out: c.out,
            force: c.force,
        }
    }
}

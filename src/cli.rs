//! Command-line arguments → a [`Command`], through clap (derive). The options, their help
//! and their defaults come from one set of definitions (the `*Cli` structs below), so
//! `--help` cannot drift from the parser; the subcommand table of docs/commands.md is tied to
//! `--help` by tests/cli_help.rs. Every mistake is a one-line [`UsageError`] (exit 2), a non-UTF-8
//! argument included. Help, `--version` and `completions` print here and end the run.

use crate::cli_import::{ImportCommon, path, text};
use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use clap::error::{ContextKind, ContextValue, ErrorKind};
use clap::{Args, CommandFactory, Parser, Subcommand, ValueEnum};
use clap_complete::Shell;
use rotorproof_engine::PolicyRequest;
use rotorproof_engine::import::OptionNames;
use rotorproof_engine::values::positive_exact;
use rotorproof_engine::values::{
    Law, Q, SCHEMES, Scheme, deg_range, gain, pair, pole, policy, positive_real, quote, theta,
    unit_fraction,
};
use std::ffi::OsString;
use std::fmt;
use std::path::PathBuf;
use std::sync::OnceLock;

/// A bad command line: printed as one line, exit code 2.
#[derive(Debug)]
pub struct UsageError(pub String);

impl fmt::Display for UsageError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.0)
    }
}

impl UsageError {
    /// `error: …` on stderr, "error:" in bold red only on a terminal without NO_COLOR.
    pub fn print(&self) {
        let style = anstyle::AnsiColor::Red.on_default().bold();
        anstream::eprintln!("{style}error:{style:#} {self}");
    }
}

/// Options every subcommand takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Globals {
    /// `--quiet`: no notes or progress on stderr (results on stdout and errors still print).
    pub quiet: bool,
    /// `--jobs N`: worker threads; `None`: one per core.
    pub jobs: Option<usize>,
}

static GLOBALS: OnceLock<Globals> = OnceLock::new();

/// The subcommand of the run, for [`flag_of`].
static SUBCOMMAND: OnceLock<String> = OnceLock::new();

/// The flag of the run's subcommand (or of one nested in it) that sets the request field
/// `field`: `sample_time` is `--sample-time` where the subcommand has that option.
pub fn flag_of(field: &str) -> Option<String> {
    fn has_long(cmd: &clap::Command, long: &str) -> bool {
        cmd.get_arguments().any(|a| a.get_long() == Some(long))
            || cmd.get_subcommands().any(|s| has_long(s, long))
    }
    let long = field.replace('_', "-");
    let cli = Cli::command();
    let sub = cli.find_subcommand(SUBCOMMAND.get()?)?;
    has_long(sub, &long).then(|| format!("--{long}"))
}

/// How campaign.json spells the command that replays a run: the program, `simulate` and
/// simulate's flags for the request fields `out` and `allow_noncompensable`.
pub fn replay_words() -> rotorproof_engine::ReplayWords {
    let cli = Cli::command();
    let simulate = cli
        .find_subcommand("simulate")
        .expect("simulate is a subcommand");
    let flag = |field: &str| {
        let arg = simulate.get_arguments().find(|a| a.get_id() == field);
        let long = arg
            .and_then(clap::Arg::get_long)
            .expect("simulate has the flag");
        format!("--{long}")
    };
    rotorproof_engine::ReplayWords {
        simulate: format!("{} {}", cli.get_name(), simulate.get_name()),
        out: flag("out"),
        allow_noncompensable: flag("allow_noncompensable"),
    }
}

/// How the report page names the command that writes its verify JSON.
fn verify_json_command() -> String {
    let cli = Cli::command();
    let verify = cli
        .find_subcommand("verify")
        .expect("verify is a subcommand");
    let json = verify
        .get_arguments()
        .find(|a| a.get_id() == "json")
        .and_then(clap::Arg::get_long)
        .expect("verify has --json");
    format!("{} {} --{json}", cli.get_name(), verify.get_name())
}

/// Records the run's [`Globals`] (once, from `main`).
pub fn set_globals(g: Globals) {
    let _ = GLOBALS.set(g);
}

/// The run's [`Globals`]; the defaults before [`set_globals`].
pub fn globals() -> Globals {
    GLOBALS.get().copied().unwrap_or_default()
}

// The engine's requests are what the command line builds: one definition each.
pub use rotorproof_engine::{
    CampaignRequest as CampaignArgs, DegRange, GenerateRequest as GenerateArgs,
    MergeRequest as CampaignMergeArgs, ProveRequest as ProveArgs, ReportRequest as ReportArgs,
    ShardRequest as CampaignShardArgs, SimulateRequest as SimulateArgs, Source,
};

/// `import px4`: the engine's request and where the model goes.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportPx4Args {
    pub request: rotorproof_engine::import::ImportPx4Request,
    /// The model file to write [default: stdout].
    pub out: Option<PathBuf>,
    /// Overwrite `out` when it exists.
    pub force: bool,
}

#[derive(Debug, Clone, PartialEq)]
pub struct VerifyArgs {
    pub source: Source,
    pub max_failures: Option<usize>,
    pub f_max: Option<Q>,
    pub reversible: Option<Q>,
    pub json: bool,
    /// `--exact`: tables show long exact values (K_p, trims) exactly, not as decimals.
    pub exact: bool,
    pub dot: Option<PathBuf>,
    pub allocations: bool,
    pub lock_in_place: bool,
    pub policy: Option<PolicyRequest>,
    pub kf_convention: KfConvention,
}

/// Which offset k_f* of (6.18) rejects (docs/verify-output.md, "Definitions used").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum KfConvention {
    /// f(x_o, u_o) − (ξ̇_o, 0, …, 0): deviations from the nominal motion (0 at a trim)
    #[default]
    Moving,
    /// The text's f_o = f(x_o, u_o): deviations from the fixed point x_o (position rows =
    /// velocity)
    Text,
}

/// The clap definition of the whole command line (docs/cli.md is rendered from it).
#[cfg(test)]
pub(crate) fn definition() -> clap::Command {
    Cli::command()
}

// Parsed once per run: the size of the largest variant does not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq)]
pub enum Command {
    Generate(GenerateArgs),
    Simulate(SimulateArgs),
    Campaign(CampaignArgs),
    /// `campaign --shard I/K`: one shard's runs into a shard file.
    CampaignShard(CampaignShardArgs),
    CampaignMerge(CampaignMergeArgs),
    Verify(VerifyArgs),
    Report(ReportArgs),
    Prove(ProveArgs),
    /// The certificate and the model to bind it to (`--model`).
    CheckCert(PathBuf, Option<PathBuf>),
    Check(CheckArgs),
    Audit,
    ImportArdupilot(crate::cli_ardupilot::ImportArgs),
    ExportArdupilot(crate::cli_ardupilot::ExportArgs),
    Survey(SurveyArgs),
    Search(SearchArgs),
    ImportPx4(ImportPx4Args),
    /// The model file to export.
    ExportPx4(PathBuf),
}

/// What the command line asks for.
// Parsed once per run: the size of the largest variant does not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Debug)]
pub enum Parsed {
    /// Do the work.
    Run(Globals, Command),
    /// Help, the version or a completion script was printed (or, without any argument, the
    /// usage on stderr): end with this exit code.
    Printed(u8),
}

// ---------------------------------------------------------------------------------------
// The definitions: parser, help and defaults in one place.

/// Exact design verification and code generation for adaptive multirotor control
/// (after Yu Sheng, 2019).
#[derive(Parser, Debug)]
#[command(
    name = "rotorproof",
    version,
    propagate_version = true,
    help_expected = true,
    after_help = "Exit codes: 0 verified (proved, valid, written, accepted); 1 a stated \
                  expectation, a proof or an acceptance failed; 2 bad input or usage.\n\
                  'rotorproof help COMMAND' or 'rotorproof COMMAND --help': that command's \
                  options and defaults. Colour only on a terminal and never with NO_COLOR."
)]
struct Cli {
    /// No notes or progress on stderr (results on stdout and errors still print)
    #[arg(short, long, global = true, display_order = 900)]
    quiet: bool,
    /// Worker threads for the parallel loops (failure patterns, facets, spin classes), 1 to
    /// 256; results do not depend on it [default: one per core]
    #[arg(short, long, global = true, value_name = "N", display_order = 901, value_parser = jobs,
          allow_hyphen_values = true)]
    jobs: Option<usize>,
    #[command(subcommand)]
    command: Sub,
}

// Parsed once per run: the size of the largest variant does not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Subcommand, Debug)]
enum Sub {
    /// Which rotor failures the aircraft compensates, and the MRAC conditions (A1)–(A4) at
    /// every operating condition of the envelope
    Verify(VerifyCli),
    /// One HTML page per frame: the frame drawn to scale, survival by failures, fatal
    /// single failures, yaw given up, PX4's failure policies, the failure lattice; with the
    /// JSON it is drawn from
    Report(ReportCli),
    /// Several frames side by side: compensable patterns by failures and the thrust-to-weight
    /// that survives any k failures
    Survey(SurveyCli),
    /// Every spin arrangement of a frame up to its symmetries, decided to K failures: the
    /// Pareto front of compensable counts and survival thresholds
    Search(SearchCli),
    /// Prove the K_p minor signs over condition families (Sturm, Bernstein); write a
    /// certificate
    Prove(ProveCli),
    /// Re-verify a certificate independently; with --model also rebuild its minors from the
    /// model and compare
    CheckCert(CheckCertCli),
    /// Re-prove a repository's models for CI: verify each, prove its K_p sign pattern,
    /// compare its stored certificate with a fresh proof; JUnit XML, GitHub annotations
    Check(CheckCli),
    /// Write a no_std controller crate: mrac (Ch. 6–7), failure (Ch. 8), distributed (Ch. 9)
    Generate(GenerateCli),
    /// Fly a scenario on the nonlinear plant with a generated controller and its baseline
    Simulate(SimulateCli),
    /// Many randomised failure scenarios on the nonlinear plant, adaptive against the baseline:
    /// bounded and accepted fractions, error ratios, the worst runs with replay files
    Campaign(CampaignCli),
    /// Put a campaign's shard files (campaign --shard I/K) together: campaign.json as one
    /// machine writes it, the replays and the figures
    CampaignMerge(CampaignMergeCli),
    /// Where the dissertation's matrices differ from the derivation
    Audit,
    /// Read a flight stack's airframe into a model file: px4 (airframe script or .params), ardupilot (frame table or FRAME_CLASS 15 script)
    Import(ImportArgs),
    /// Write a model file's airframe for a flight stack: px4 (airframe script), ardupilot (FRAME_CLASS 15 Lua script)
    Export(ExportArgs),
    /// Print a shell completion script to stdout, e.g. `rotorproof completions bash >
    /// ~/.local/share/bash-completion/completions/rotorproof`
    Completions {
        /// The shell
        #[arg(value_enum)]
        shell: Shell,
    },
}

/// `survey`'s arguments: the engine's request and how to render it.
#[derive(Debug, Clone, PartialEq)]
pub struct SurveyArgs {
    pub request: rotorproof_engine::SurveyRequest,
    pub json: bool,
}

#[derive(Args, Debug)]
#[command(args_override_self = true)]
struct SurveyCli {
    /// Model files, in the order of the table's rows
    #[arg(value_name = "MODEL.json", required = true, value_parser = path)]
    models: Vec<PathBuf>,
    /// Patterns of up to K failed rotors, the same for every frame
    #[arg(long, value_name = "K", value_parser = whole, default_value_t = 2)]
    max_failures: usize,
    /// Print one JSON object instead of the Markdown table
    #[arg(long)]
    json: bool,
}

/// `search`'s arguments: the engine's request and how to render it.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchArgs {
    pub request: rotorproof_engine::SearchRequest,
    pub json: bool,
}

#[derive(Args, Debug)]
#[command(args_override_self = true)]
struct SearchCli {
    /// A built-in frame (quad, hexa, octo, dodeca: regular, Table 6.1, symmetries D_n and
    /// the spin flip) or a model file (its geometry and motors; symmetries found exactly
    /// when untilted: the spin flip, rotations, reflections, swaps of coincident rotors)
    #[arg(value_name = "FRAME|MODEL.json", value_parser = text)]
    frame: String,
    /// The frame's rotor count (checked against the frame)
    #[arg(long, value_name = "N", value_parser = whole)]
    rotors: Option<usize>,
    /// Decide the patterns of up to K failed rotors
    #[arg(long, value_name = "K", value_parser = whole, default_value_t = 2)]
    max_failures: usize,
    /// Every rotor's thrust limit in N, exact decimal or fraction [default: the model's;
    /// unlimited for a built-in frame]
    #[arg(long, value_name = "F", value_parser = positive_exact, allow_hyphen_values = true,
          conflicts_with = "thrust_to_weight")]
    f_max: Option<Q>,
    /// Thrust-to-weight R: every rotor's f_max = R*m*g/n
    #[arg(long, value_name = "R", value_parser = positive_exact, allow_hyphen_values = true)]
    thrust_to_weight: Option<Q>,
    /// What the ranking optimises: front (the Pareto front of every count and threshold),
    /// survive (the most failures survived, then the thresholds from the deepest k),
    /// threshold:K (the least T/W for any K failures), count:K (the most compensable
    /// patterns of K failures), yaw-free:K (the least T/W for any K failures with yaw
    /// given up, then the least spin); ties all shown
    #[arg(long, value_name = "OBJECTIVE", default_value = "front",
          value_parser = rotorproof_engine::Objective::parse)]
    objective: rotorproof_engine::Objective,
    /// List every symmetry class, not only the best ones
    #[arg(long)]
    all: bool,
    /// Print one JSON object instead of the Markdown table
    #[arg(long)]
    json: bool,
}

/// What `verify` and `report` analyse: the frame and the analysis' options.
#[derive(Args, Debug)]
struct VerifyCommon {
    /// A model file (see models/), or a built-in frame: quad, hexa, octo, dodeca
    #[arg(value_name = "MODEL.json|FRAME", value_parser = text)]
    source: String,
    /// With a built-in frame: the spins N/P from rotor 1 (e.g. NNPPNNPP; quad also X or +)
    #[arg(value_parser = text)]
    arrangement: Option<String>,
    /// Analyse the patterns of up to K failed rotors [default: n - 4]
    #[arg(long, value_name = "K", value_parser = whole)]
    max_failures: Option<usize>,
    /// Per-rotor thrust limit in N, exact decimal or fraction [default: the model's]
    #[arg(long, value_name = "F", value_parser = positive_exact, allow_hyphen_values = true)]
    f_max: Option<Q>,
    /// Reversible motors: f_min = -FRAC*f_max on every rotor, FRAC in [0, 1]
    /// (PX4's CA_REV_THR_FRAC) [default: the model's f_min]
    #[arg(long, value_name = "FRAC", value_parser = unit_fraction, allow_hyphen_values = true)]
    reversible: Option<Q>,
}

#[derive(Args, Debug)]
#[command(args_override_self = true)]
struct VerifyCli {
    #[command(flatten)]
    common: VerifyCommon,
    /// Print one JSON object instead of tables
    #[arg(long)]
    json: bool,
    /// Tables show long exact values (K_p, trims, thresholds) exactly instead of as decimals
    #[arg(long)]
    exact: bool,
    /// Write the failure lattice as Graphviz DOT to FILE
    #[arg(long, value_name = "FILE", value_parser = path)]
    dot: Option<PathBuf>,
    /// Also print the allocation matrix of every compensable pattern
    #[arg(long)]
    allocations: bool,
    /// Also decide failed rotors locked at a thrust instead of stopped: each rotor's exact
    /// interval of lock thrusts, and each compensable set locked anywhere in its ranges
    #[arg(long)]
    lock_in_place: bool,
    /// Also decide every single failure under a flight-stack policy: px4-stop-opposite
    /// (CA_FAILURE_MODE 1), px4-reverse-opposite or px4-reverse-opposite:FRAC (2; FRAC default 0.4)
    #[arg(long, value_name = "POLICY", value_parser = policy)]
    policy: Option<PolicyRequest>,
    /// The offset k_f* of (6.18)
    #[arg(long, value_name = "C", value_enum, default_value_t)]
    kf_convention: KfConvention,
}

#[derive(Args, Debug)]
#[command(
    args_override_self = true,
    after_help = "Writes DIR/index.html (one self-contained page: inline CSS and SVG, no \
                  script, no network), DIR/verify.json (verify --json) and DIR/policies.json \
                  (verify's policy section for PX4's two failure modes), which the page links \
                  and is drawn from; DIR is created if absent, the three files replaced."
)]
struct ReportCli {
    #[command(flatten)]
    common: VerifyCommon,
    /// The directory to write the page and the verify JSON into
    #[arg(long, value_name = "DIR", value_parser = path)]
    out: PathBuf,
}

#[derive(Args, Debug)]
#[command(
    args_override_self = true,
    after_help = "Families: hover with psi in (-90, 90) deg, cruise along x_E with theta in \
                  (-90, 90) deg, and those the options add. Every range: the option, else the \
                  model's \"proof\" object, else the default shown. R: LO,HI closed or \
                  (LO,HI) open, degrees, -180 < LO <= HI < 180. An open \"attitude_deg\" \
                  ({\"open\": [-90, 90]}) is proved by factors."
)]
struct ProveCli {
    /// A model file (see models/), or a built-in frame: quad, hexa, octo, dodeca
    #[arg(value_name = "MODEL.json|FRAME", value_parser = text)]
    source: String,
    /// With a built-in frame: the spins N/P from rotor 1
    #[arg(value_parser = text)]
    arrangement: Option<String>,
    /// Write the certificate to FILE (only when every family is proved)
    #[arg(long, value_name = "FILE", value_parser = path)]
    out: Option<PathBuf>,
    /// Cruise x over theta in the closed [LO, HI] degrees [default: (-90, 90)]
    #[arg(long, value_name = "LO,HI", value_parser = theta, allow_hyphen_values = true)]
    theta_deg: Option<(Q, Q)>,
    /// Also the fixed attitude phi, theta, psi in [-60, 60] deg, m in [1.5, 3], J_x, J_y in
    /// [0.004, 0.008], J_z in [0.007, 0.012] (Bernstein)
    #[arg(long)]
    attitude_box: bool,
    /// Also K_p*C_a(I-sigma)*C_d for every compensable failure pattern, at hover (psi = 0) and
    /// cruise x over theta in [-30, 30] deg (or --theta-deg); sqrt 2, sqrt 3 in enclosing
    /// intervals (Bernstein)
    #[arg(long)]
    failures: bool,
    /// Failure patterns of up to K failed rotors; implies --failures [default: n - 4]
    #[arg(long, value_name = "K", value_parser = whole)]
    max_failures: Option<usize>,
    /// The failure families at hover with psi symbolic over R; implies --failures [default:
    /// psi = 0]
    #[arg(long, value_name = "R", value_parser = deg_range, allow_hyphen_values = true)]
    failures_psi: Option<DegRange>,
    /// Also cruise along y_E over phi in (-90, 90) deg (Sturm)
    #[arg(long)]
    cruise_y: bool,
    /// Cruise y over R; implies --cruise-y [default: (-90, 90)]
    #[arg(long, value_name = "R", value_parser = deg_range, allow_hyphen_values = true)]
    phi_deg: Option<DegRange>,
    /// Also vertical climb over zdot in [LO, HI] m/s; rates where the trim thrust would be <= 0
    /// or above n*f_max are reported and excluded (Sturm)
    #[arg(long, value_name = "LO,HI", value_parser = pair, allow_hyphen_values = true)]
    climb: Option<(Q, Q)>,
    /// Also K_pc of G*W_c, W_c = diag(1/(s+2)^2, 1, 1, 1) (7.11), at hover and cruise x (Sturm)
    #[arg(long)]
    compensated: bool,
}

#[derive(Args, Debug)]
#[command(args_override_self = true)]
struct CheckCertCli {
    /// The certificate (written by `prove --out`)
    #[arg(value_name = "CERT.json", value_parser = path)]
    cert: PathBuf,
    /// Also rebuild every family's minors from this model and compare them exactly
    #[arg(long, value_name = "MODEL.json", value_parser = path)]
    model: Option<PathBuf>,
}

/// `check`'s arguments: the engine's request and how to render it.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckArgs {
    pub request: rotorproof_engine::CheckRequest,
    pub junit: Option<PathBuf>,
    pub github: bool,
    pub json: bool,
}

#[derive(Args, Debug)]
#[command(
    args_override_self = true,
    after_help = "Checks per model: verify (the model's own expectations, as verify does), \
                  prove (the K_p sign pattern over the prove options: rotorproof.toml's, else \
                  the model's \"proof\" object, else prove's defaults) and certificate (X.json's \
                  is X.cert.json beside it, or rotorproof.toml's: re-checked independently with \
                  the model, as check-cert --model does, and equal to the certificate a fresh \
                  proof writes with the options it was made with). Exit codes: 0 every check \
                  holds (certificates written by --update included); 1 a check failed \
                  (a minor changed sign, a certificate missing, invalid or stale); 2 bad input \
                  (one line: a path that does not exist, a model or certificate that cannot be \
                  read, a malformed rotorproof.toml). See docs/ci.md."
)]
struct CheckCli {
    /// Model files, or directories: the models their rotorproof.toml lists, else their
    /// *.json files in name order but *.cert.json [default: .]
    #[arg(value_name = "PATH", value_parser = path)]
    paths: Vec<PathBuf>,
    /// Also write JUnit XML to FILE: one testsuite per model, one testcase per check
    #[arg(long, value_name = "FILE", value_parser = path)]
    junit: Option<PathBuf>,
    /// Also print a GitHub workflow annotation (::error file=...,line=...) per failed check
    #[arg(long, conflicts_with = "json")]
    github: bool,
    /// Write the certificate of each model that proves but whose stored certificate is
    /// missing, invalid or stale (one line each: which, and why)
    #[arg(long)]
    update: bool,
    /// Print one JSON object instead of the text
    #[arg(long)]
    json: bool,
}

#[derive(Args, Debug)]
struct ImportArgs {
    #[command(subcommand)]
    cmd: ImportCmd,
}

#[derive(Subcommand, Debug)]
enum ImportCmd {
    /// A PX4 airframe script (init.d/airframes/NNNN_name) or QGroundControl .params file
    Px4(ImportPx4Cli),
    /// An ArduPilot frame: CLASS/TYPE of AP_MotorsMatrix's table or a FRAME_CLASS 15 script
    Ardupilot(crate::cli_ardupilot::ImportCli),
}

#[derive(Args, Debug)]
struct ExportArgs {
    #[command(subcommand)]
    cmd: ExportCmd,
}

#[derive(Subcommand, Debug)]
enum ExportCmd {
    /// A PX4 airframe script (param set-default CA_ROTOR... lines) on stdout
    Px4(ExportPx4Cli),
    /// A Lua script for ArduPilot's FRAME_CLASS 15 (MotorsMatrix:add_motor_raw per rotor)
    Ardupilot(crate::cli_ardupilot::ExportCli),
}

#[derive(Args, Debug)]
#[command(
    args_override_self = true,
    after_help = "PX4's FRD positions become FLU (x = PX, y = -PY, z = -PZ); KM > 0 is \
                  counter-clockwise (P), KM < 0 clockwise (N), c_m = |KM|. Mass, inertia, drag \
                  and g are not in PX4 files, nor is an operating envelope: the options or the \
                  defaults shown, each announced on stderr and written into the model's \
                  description."
)]
struct ImportPx4Cli {
    /// The PX4 file (at most 1 MiB, lines of at most 4096 bytes, 4 to 16 rotors)
    #[arg(value_name = "FILE", value_parser = path)]
    file: PathBuf,
    #[command(flatten)]
    common: ImportCommon,
    /// Every rotor's thrust limit in N, exact [default: each rotor's CA_ROTORi_CT, else 6.5]
    #[arg(long, value_name = "N", value_parser = positive_exact, allow_hyphen_values = true)]
    f_max: Option<Q>,
    /// The model's name, at most 100 characters [default: the file's # @name, else its file name]
    #[arg(long, value_name = "S", value_parser = text)]
    name: Option<String>,
}

#[derive(Args, Debug)]
#[command(args_override_self = true)]
struct ExportPx4Cli {
    /// The model file
    #[arg(value_name = "MODEL.json", value_parser = path)]
    model: PathBuf,
}

/// `--patterns`: a list of rotor sets (a newtype, so clap takes it as one value).
#[derive(Debug, Clone)]
struct Patterns(Vec<Vec<usize>>);

/// `--basis`: a list of frequencies (one value).
#[derive(Debug, Clone)]
struct Basis(Vec<f64>);

#[derive(Args, Debug)]
#[command(args_override_self = true)]
struct GenerateCli {
    /// The model file
    #[arg(value_name = "MODEL.json", value_parser = path)]
    model: PathBuf,
    /// The adaptive scheme
    #[arg(long, value_name = "SCHEME", value_parser = scheme_parser())]
    scheme: Scheme,
    /// The crate directory to write; its last component is the crate name
    #[arg(long, value_name = "DIR", value_parser = path)]
    out: PathBuf,
    /// The envelope condition to design at
    #[arg(long, value_name = "NAME", value_parser = text, default_value = "hover")]
    condition: String,
    /// Sample time in seconds, in [1e-6, 1]; the filters are discretised exactly by ZOH at T
    #[arg(
        long,
        value_name = "T",
        value_parser = positive_real,
        allow_hyphen_values = true,
        default_value = "0.001"
    )]
    sample_time: f64,
    /// failure: the patterns to compensate, e.g. "{},{1},{1,4}"; a non-compensable one is
    /// refused [default: every compensable one]
    #[arg(long, value_name = "P", value_parser = patterns)]
    patterns: Option<Patterns>,
    /// Failure-signal basis sin(W t), cos(W t) in the regressor, at most 8, each in [1e-3, 1e4]
    /// rad/s [default: 1 for failure and distributed, none for mrac]
    #[arg(long, value_name = "W1,W2", value_parser = basis, allow_hyphen_values = true)]
    basis: Option<Basis>,
    /// Reference model W_m = diag(1/(s + A)^k), exact in [1/1000, 1000]
    #[arg(
        long,
        value_name = "A",
        value_parser = pole,
        allow_hyphen_values = true,
        default_value = "1"
    )]
    pole: Q,
    /// mrac, distributed: design for G(s) W_c(s), W_c = diag(1/(s + 2)^2, 1, 1, 1) (7.11)
    #[arg(long)]
    compensator: bool,
    /// The default adaptation gains, in [0, 1e6]
    #[arg(
        long,
        value_name = "G",
        value_parser = gain,
        allow_hyphen_values = true,
        default_value = "1"
    )]
    gamma: f64,
    /// mrac, distributed: the adaptive law's defaults: robust (dead zone, switching sigma,
    /// projection keeping the signs of D_s, balanced channels, saturation-aware estimation
    /// error) or dissertation ((7.55)-(7.57) unmodified)
    #[arg(long, value_name = "LAW", value_enum, default_value = "robust")]
    law: LawArg,
    /// d_0 of the dead zone on |epsilon|/m, in [0, 1] [default: 0.001 robust, 0 dissertation]
    #[arg(long, value_name = "D", value_parser = gain, allow_hyphen_values = true)]
    dead_zone: Option<f64>,
    /// sigma_0 of the switching sigma-modification, in [0, 100] [default: 0.1 robust, 0
    /// dissertation]
    #[arg(long, value_name = "S", value_parser = gain, allow_hyphen_values = true)]
    sigma: Option<f64>,
    /// Projection radius relative to the nominal estimates, in [0, 1e6], 0 none [default: 4
    /// robust, 0 dissertation]
    #[arg(long, value_name = "R", value_parser = gain, allow_hyphen_values = true)]
    radius: Option<f64>,
    /// Also DIR/c-api/: the controller as a static library for C and C++ (extern "C" init,
    /// step, reset, fault over repr(C) structs) and its header, generated by cbindgen
    #[arg(long)]
    c_api: bool,
}

/// `generate --law`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum LawArg {
    /// Dead zone, switching sigma, projection, balanced channels, saturation-aware error
    Robust,
    /// The dissertation's gradient laws (7.55)-(7.57), unmodified
    Dissertation,
}

#[derive(Args, Debug)]
#[command(args_override_self = true)]
struct SimulateCli {
    /// The model file
    #[arg(value_name = "MODEL.json", value_parser = path)]
    model: PathBuf,
    /// The scenario (see models/scenarios/)
    #[arg(value_name = "SCENARIO.json", value_parser = path)]
    scenario: PathBuf,
    /// The directory for plot.svg, plot.png, adaptive.csv, baseline.csv, summary.json
    #[arg(long, value_name = "DIR", value_parser = path)]
    out: PathBuf,
    /// Seconds, in (0, 1000]: shortens (or lengthens) the run [default: the scenario's]
    #[arg(long, value_name = "T", value_parser = positive_real, allow_hyphen_values = true)]
    horizon: Option<f64>,
    /// Simulate even when a failed set is not compensable
    #[arg(long)]
    allow_noncompensable: bool,
    /// The controller: a linked crate's package name or a generated crate's directory
    /// [default: the scenario's `controller`]
    #[arg(long, value_name = "CRATE", value_parser = text)]
    controller: Option<String>,
    /// Fly the engine's reference law rebuilt from the crate's recorded options, even when
    /// the crate is linked
    #[arg(long)]
    reference_law: bool,
}

#[derive(Args, Debug)]
#[command(
    args_override_self = true,
    after_help = "Run i's seed is output i of SplitMix64 seeded with S; every run is drawn from its \
                  own seed, so the output is the same for every --jobs. Every 10th run (i mod 10 \
                  = 9) flies a pattern not compensable as stopped rotors as a control. Each run \
                  flies three arms: adaptive, the frozen baseline, and the baseline re-allocated \
                  as PX4 does after a detected motor failure; runs are grouped by the exact \
                  verdict for the plant each flew. docs/simulation.md, \
                  \"Campaigns\", states every sampled range."
)]
struct CampaignCli {
    /// The model file
    #[arg(value_name = "MODEL.json", value_parser = path)]
    model: PathBuf,
    /// The controller: a linked generated crate by package name
    #[arg(long, value_name = "CRATE", value_parser = text)]
    controller: String,
    /// Number of runs, 1 to 100000
    #[arg(long, value_name = "N", value_parser = runs, allow_hyphen_values = true)]
    runs: usize,
    /// The campaign seed, a whole number in [0, 2^64)
    #[arg(long, value_name = "S", value_parser = seed, allow_hyphen_values = true)]
    seed: u64,
    /// The directory for campaign.json, histogram.svg/png, worst/plot.svg/png and replay/
    /// [default: target/campaign/CRATE-seed-S]
    #[arg(long, value_name = "DIR", value_parser = path)]
    out: Option<PathBuf>,
    /// Seconds per run, in [0.01, 1000]
    #[arg(
        long,
        value_name = "T",
        value_parser = positive_real,
        allow_hyphen_values = true,
        default_value = "30"
    )]
    horizon: f64,
    /// The flight-stack arm learns of a failure this many seconds after it, in [0, 10]
    #[arg(
        long,
        value_name = "S",
        value_parser = gain,
        allow_hyphen_values = true,
        default_value_t = rotorproof_engine::DEFAULT_DETECTION_DELAY
    )]
    detection_delay: f64,
    /// Fly only shard I of K: the runs ⌊(I−1)·N/K⌋ to ⌊I·N/K⌋ − 1, written to
    /// DIR/shard-I-of-K.json for campaign-merge (docs/campaigns-at-scale.md)
    #[arg(long, value_name = "I/K", value_parser = shard)]
    shard: Option<(usize, usize)>,
}

#[derive(Args, Debug)]
#[command(
    args_override_self = true,
    after_help = "The shards must be those of one campaign (same model, controller, runs, seed, \
                  horizon, detection delay and rotorproof version), each of 1..=K once. \
                  campaign.json is byte for byte the one 'campaign' writes with the same --out; \
                  the model is read from the path the shards record."
)]
struct CampaignMergeCli {
    /// Shard files, or directories whose shard-I-of-K.json files are read
    #[arg(value_name = "SHARD", value_parser = path, required = true)]
    inputs: Vec<PathBuf>,
    /// The directory for campaign.json, histogram.svg/png, worst/plot.svg/png and replay/
    #[arg(long, value_name = "DIR", value_parser = path)]
    out: PathBuf,
}

// ---------------------------------------------------------------------------------------
// Value parsers: each message names the problem; the one-line renderer puts the option first.

/// A count within `1..=max`, decimal: "expected a whole number of {what} in 1..=max".
fn count(s: &str, what: &str, max: usize) -> Result<usize, String> {
    let wanted = || format!("expected a whole number of {what} in 1..={max}");
    if s.trim().is_empty() {
        return Err(format!("{}, got nothing", wanted()));
    }
    match s.trim().parse::<u128>() {
        Ok(n) if (1..=max as u128).contains(&n) => Ok(n as usize),
        Ok(n) => Err(format!("{}, got {n}", wanted())),
        Err(_) => Err(format!("{}, got {}", wanted(), quote(s))),
    }
}

/// `--jobs`: worker threads.
fn jobs(s: &str) -> Result<usize, String> {
    count(s, "threads", rotorproof_engine::MAX_JOBS)
}

/// `--runs`: campaign runs.
fn runs(s: &str) -> Result<usize, String> {
    count(s, "runs", rotorproof_engine::MAX_RUNS)
}

/// A campaign seed: a whole number in [0, 2^64), decimal.
fn seed(s: &str) -> Result<u64, String> {
    s.parse::<u64>()
        .map_err(|_| format!("expected a whole number in [0, 2^64), got {}", quote(s)))
}

/// A shard "I/K": shard I (from 1) of K.
fn shard(s: &str) -> Result<(usize, usize), String> {
    let bad = || format!("expected I/K with 1 <= I <= K (e.g. 2/8), got {}", quote(s));
    let (i, k) = s.split_once('/').ok_or_else(bad)?;
    let whole = |t: &str| {
        t.bytes()
            .all(|b| b.is_ascii_digit())
            .then(|| t.parse::<usize>().ok())
            .flatten()
    };
    match (whole(i), whole(k)) {
        (Some(i), Some(k)) if 1 <= i && i <= k => Ok((i, k)),
        _ => Err(bad()),
    }
}

/// A whole number (`--max-failures`).
fn whole(s: &str) -> Result<usize, String> {
    s.trim()
        .parse()
        .map_err(|_| format!("{} is not a whole number", quote(s)))
}

fn patterns(s: &str) -> Result<Patterns, String> {
    rotorproof_engine::values::patterns(s).map(Patterns)
}

/// "1,2.5" → [1.0, 2.5] rad/s (empty: no basis).
fn basis(s: &str) -> Result<Basis, String> {
    rotorproof_engine::values::basis(s).map(Basis)
}

/// What each scheme is, for `--help`.
fn scheme_help(s: Scheme) -> &'static str {
    match s {
        Scheme::Mrac => "the MRAC (6.20), (7.48)-(7.58), Ch. 6-7",
        Scheme::Failure => "failure compensation with Lambda_i per pattern, Ch. 8",
        Scheme::Distributed => "the MRAC behind the distributor C_d with the basis, Ch. 9",
    }
}

/// The schemes codegen knows, as possible values (so `--help` lists them).
fn scheme_parser() -> impl TypedValueParser<Value = Scheme> {
    let values = SCHEMES.map(|s| PossibleValue::new(s.name()).help(scheme_help(s)));
    PossibleValuesParser::new(values).try_map(|s| Scheme::parse(&s).map_err(|e| e.to_string()))
}

// ---------------------------------------------------------------------------------------
// Parsed definitions → the public types.

fn source(first: String, arrangement: Option<String>) -> Source {
    match arrangement {
        None => Source::File(PathBuf::from(first)),
        Some(arrangement) => Source::Builtin {
            frame: first,
            arrangement,
        },
    }
}

/// The work a subcommand asks for; `completions` asks for its shell's script instead.
fn into_command(sub: Sub) -> Result<Command, Shell> {
    Ok(match sub {
        Sub::Verify(v) => Command::Verify(verify_args(v)),
        Sub::Report(r) => Command::Report(report_args(r)),
        Sub::Prove(p) => Command::Prove(prove_args(p)),
        Sub::CheckCert(c) => Command::CheckCert(c.cert, c.model),
        Sub::Check(c) => Command::Check(check_args(c)),
        Sub::Survey(v) => Command::Survey(survey_args(v)),
        Sub::Search(v) => Command::Search(search_args(v)),
        Sub::Generate(g) => Command::Generate(generate_args(g)),
        Sub::Simulate(s) => Command::Simulate(simulate_args(s)),
        Sub::CampaignMerge(m) => Command::CampaignMerge(campaign_merge_args(m)),
        Sub::Campaign(c) => campaign_command(c),
        Sub::Audit => Command::Audit,
        Sub::Import(i) => import_command(i.cmd),
        Sub::Export(e) => export_command(e.cmd),
        Sub::Completions { shell } => return Err(shell),
    })
}

fn verify_args(v: VerifyCli) -> VerifyArgs {
    VerifyArgs {
        source: source(v.common.source, v.common.arrangement),
        max_failures: v.common.max_failures,
        f_max: v.common.f_max,
        reversible: v.common.reversible,
        json: v.json,
        exact: v.exact,
        dot: v.dot,
        allocations: v.allocations,
        lock_in_place: v.lock_in_place,
        policy: v.policy,
        kf_convention: v.kf_convention,
    }
}

fn report_args(r: ReportCli) -> ReportArgs {
    ReportArgs {
        verify: rotorproof_engine::VerifyRequest {
            max_failures: r.common.max_failures,
            f_max: r.common.f_max,
            reversible: r.common.reversible,
            ..rotorproof_engine::VerifyRequest::new(source(r.common.source, r.common.arrangement))
        },
        out: r.out,
        json_command: verify_json_command(),
    }
}

fn prove_args(p: ProveCli) -> ProveArgs {
    ProveArgs {
        source: source(p.source, p.arrangement),
        out: p.out,
        theta_deg: p.theta_deg,
        attitude_box: p.attitude_box,
        failures: p.failures || p.max_failures.is_some() || p.failures_psi.is_some(),
        max_failures: p.max_failures,
        failures_psi: p.failures_psi,
        cruise_y: p.cruise_y || p.phi_deg.is_some(),
        phi_deg: p.phi_deg,
        climb: p.climb,
        compensated: p.compensated,
    }
}

fn check_args(c: CheckCli) -> CheckArgs {
    CheckArgs {
        request: rotorproof_engine::CheckRequest {
            paths: c.paths,
            update: c.update,
        },
        junit: c.junit,
        github: c.github,
        json: c.json,
    }
}

fn survey_args(v: SurveyCli) -> SurveyArgs {
    SurveyArgs {
        request: rotorproof_engine::SurveyRequest {
            models: v.models,
            max_failures: v.max_failures,
        },
        json: v.json,
    }
}

fn search_args(v: SearchCli) -> SearchArgs {
    SearchArgs {
        request: rotorproof_engine::SearchRequest {
            frame: rotorproof_engine::SearchFrame::parse(v.frame),
            rotors: v.rotors,
            max_failures: v.max_failures,
            f_max: v.f_max,
            thrust_to_weight: v.thrust_to_weight,
            all: v.all,
            objective: v.objective,
        },
        json: v.json,
    }
}

fn generate_args(g: GenerateCli) -> GenerateArgs {
    GenerateArgs {
        model: g.model,
        scheme: g.scheme,
        out: g.out,
        condition: Some(g.condition),
        sample_time: Some(g.sample_time),
        patterns: g.patterns.map(|p| p.0),
        basis: g.basis.map(|b| b.0),
        pole: Some(g.pole),
        compensator: g.compensator,
        gamma: Some(g.gamma),
        law: match g.law {
            LawArg::Robust => Law::Robust,
            LawArg::Dissertation => Law::Dissertation,
        },
        dead_zone: g.dead_zone,
        sigma: g.sigma,
        radius: g.radius,
        c_api: g.c_api,
    }
}

fn simulate_args(s: SimulateCli) -> SimulateArgs {
    SimulateArgs {
        model: s.model,
        scenario: s.scenario,
        out: s.out,
        horizon: s.horizon,
        allow_noncompensable: s.allow_noncompensable,
        controller: s.controller,
        reference_law: s.reference_law,
    }
}

fn campaign_merge_args(m: CampaignMergeCli) -> CampaignMergeArgs {
    CampaignMergeArgs {
        inputs: m.inputs,
        out: m.out,
        replay: replay_words(),
    }
}

fn import_px4_args(i: ImportPx4Cli) -> ImportPx4Args {
    ImportPx4Args {
        request: rotorproof_engine::import::ImportPx4Request {
            input: rotorproof_engine::import::Px4Input::File(i.file),
            mass: i.common.mass,
            inertia: i.common.inertia.map(|j| j.0),
            f_max: i.f_max,
            name: i.name,
            envelope: i.common.envelope,
            names: OptionNames::new(flag_of),
        },
        out: i.common.out,
        force: i.common.force,
    }
}

/// `campaign`: the whole campaign, or one shard of it (`--shard`).
fn campaign_command(c: CampaignCli) -> Command {
    let args = CampaignArgs {
        out: c
            .out
            .unwrap_or_else(|| default_campaign_dir(&c.controller, c.seed)),
        model: c.model,
        controller: c.controller,
        runs: c.runs,
        seed: c.seed,
        horizon: c.horizon,
        detection_delay: c.detection_delay,
        replay: replay_words(),
    };
    match c.shard {
        None => Command::Campaign(args),
        Some((index, count)) => Command::CampaignShard(CampaignShardArgs {
            campaign: args,
            index,
            count,
        }),
    }
}

/// Where a campaign goes without `--out`: named by its controller and seed.
fn default_campaign_dir(controller: &str, seed: u64) -> PathBuf {
    // Only the name's plain characters: a controller is never a path here.
    let name: String = controller
        .chars()
        .map(|ch| {
            if ch.is_ascii_alphanumeric() || ch == '-' || ch == '_' {
                ch
            } else {
                '_'
            }
        })
        .collect();
    PathBuf::from(format!("target/campaign/{name}-seed-{seed}"))
}

fn import_command(cmd: ImportCmd) -> Command {
    match cmd {
        ImportCmd::Px4(i) => Command::ImportPx4(import_px4_args(i)),
        ImportCmd::Ardupilot(a) => Command::ImportArdupilot(a.into_args(OptionNames::new(flag_of))),
    }
}

fn export_command(cmd: ExportCmd) -> Command {
    match cmd {
        ExportCmd::Px4(e) => Command::ExportPx4(e.model),
        ExportCmd::Ardupilot(a) => Command::ExportArdupilot(a.into()),
    }
}

/// What a run without arguments prints: the usage and where the commands are described.
const USAGE: &str =
    "Usage: rotorproof [OPTIONS] <COMMAND> (see 'rotorproof --help' for the commands)";

/// The whole command line, program name first (`std::env::args_os()`).
///
/// Help (`-h`, `--help`, `help [COMMAND]`), `--version` and `completions SHELL` print to
/// stdout and give [`Parsed::Printed`]`(0)`; no argument at all prints the one-line usage on
/// stderr and gives `Printed(2)`.
pub fn parse(args: impl IntoIterator<Item = OsString>) -> Result<Parsed, UsageError> {
    let args: Vec<OsString> = args.into_iter().collect();
    if args.len() <= 1 {
        eprintln!("{USAGE}");
        return Ok(Parsed::Printed(2));
    }
    if let Some(sub) = subcommand_of(&args) {
        let _ = SUBCOMMAND.set(sub);
    }
    match Cli::try_parse_from(&args) {
        Ok(cli) => match into_command(cli.command) {
            Ok(command) => Ok(Parsed::Run(
                Globals {
                    quiet: cli.quiet,
                    jobs: cli.jobs,
                },
                command,
            )),
            Err(shell) => {
                let mut out = Vec::new();
                clap_complete::generate(shell, &mut Cli::command(), "rotorproof", &mut out);
                crate::print::print_out(&String::from_utf8_lossy(&out));
                Ok(Parsed::Printed(0))
            }
        },
        Err(e) => match e.kind() {
            ErrorKind::DisplayHelp
            | ErrorKind::DisplayVersion
            | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                let _ = e.print();
                Ok(Parsed::Printed(if e.use_stderr() { 2 } else { 0 }))
            }
            _ => Err(one_line(&e, &args)),
        },
    }
}

/// The subcommand a command line names (its first word that is one), if any.
fn subcommand_of(args: &[OsString]) -> Option<String> {
    let cmd = Cli::command();
    args.iter()
        .skip(1)
        .filter_map(|a| a.to_str())
        .find(|a| !a.starts_with('-'))
        .filter(|a| cmd.find_subcommand(a).is_some())
        .map(str::to_string)
}

fn context(e: &clap::Error, kind: ContextKind) -> Vec<String> {
    match e.get(kind) {
        Some(ContextValue::String(s)) => vec![s.clone()],
        Some(ContextValue::Strings(v)) => v.clone(),
        Some(ContextValue::StyledStr(s)) => vec![s.to_string()],
        Some(ContextValue::StyledStrs(v)) => v.iter().map(ToString::to_string).collect(),
        _ => Vec::new(),
    }
}

/// "'a'", "'a' or 'b'", "'a', 'b' or 'c'".
fn alternatives(values: &[String]) -> String {
    let quoted: Vec<String> = values.iter().map(|v| quote(v)).collect();
    match quoted.split_last() {
        None => String::new(),
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
    }
}

/// What to give a subcommand whose positional arguments are missing.
fn missing_hint(sub: &str) -> Option<&'static str> {
    Some(match sub {
        "verify" => "give a frame and an arrangement (e.g. octo NNPPNNPP) or a model file",
        "prove" => "give a model file or a frame and an arrangement",
        "check-cert" => "give one certificate file, optionally with --model MODEL.json",
        "generate" => "give a model file",
        "simulate" => "give a model file and a scenario file",
        "campaign" => "give a model file",
        "campaign-merge" => "give the shard files or the directories that hold them",
        "completions" => "give a shell: bash, zsh, fish, elvish or powershell",
        "import" => {
            "give the flight stack and its file, e.g. 'import px4 FILE' or 'import ardupilot OCTA/X'"
        }
        "export" => "give the flight stack and a model file, e.g. 'export px4 MODEL.json'",
        _ => return None,
    })
}

/// A clap error as one line, with a pointer to the help that explains it.
fn one_line(e: &clap::Error, args: &[OsString]) -> UsageError {
    let sub = subcommand_of(args);
    let message = usage_line(e, args, sub.as_deref());
    let help = match &sub {
        Some(s) => format!("rotorproof {s} --help"),
        None => "rotorproof --help".to_string(),
    };
    UsageError(format!("{message} (see '{help}')"))
}

/// The error's line without the pointer to `--help`; `sub` is the run's subcommand.
fn usage_line(e: &clap::Error, args: &[OsString], sub: Option<&str>) -> String {
    let prefix = sub.map(|s| format!("{s}: ")).unwrap_or_default();
    let arg = context(e, ContextKind::InvalidArg);
    let first_arg = arg.first().cloned().unwrap_or_default();
    // "--f-max <F>" → "--f-max"
    let flag = first_arg.split(' ').next().unwrap_or_default().to_string();
    match e.kind() {
        ErrorKind::InvalidUtf8 => invalid_utf8(args, &prefix),
        ErrorKind::InvalidSubcommand => invalid_subcommand(e, sub, &prefix),
        ErrorKind::UnknownArgument if first_arg.starts_with('-') => {
            format!(
                "{prefix}unknown option {}{}",
                quote(&first_arg),
                suggestion(e)
            )
        }
        ErrorKind::UnknownArgument => {
            format!("{prefix}unexpected argument {}", quote(&first_arg))
        }
        ErrorKind::MissingSubcommand => {
            format!("{prefix}give a command ({})", subcommands(sub).join(", "))
        }
        ErrorKind::MissingRequiredArgument => missing_argument(&arg, sub, &prefix),
        ErrorKind::InvalidValue => invalid_value(e, flag, &prefix),
        ErrorKind::ValueValidation => {
            let why = std::error::Error::source(e)
                .map(ToString::to_string)
                .unwrap_or_else(|| "invalid value".to_string());
            if flag.starts_with('-') {
                format!("{flag}: {why}")
            } else {
                format!("{prefix}{flag}: {why}")
            }
        }
        _ => {
            let text = e.render().to_string();
            let line = text.lines().next().unwrap_or_default();
            format!("{prefix}{}", line.strip_prefix("error: ").unwrap_or(line))
        }
    }
}

/// " (did you mean 'x'?)" when clap suggests an option or a subcommand, else nothing.
fn suggestion(e: &clap::Error) -> String {
    let s = context(e, ContextKind::SuggestedArg);
    let s = if s.is_empty() {
        context(e, ContextKind::SuggestedSubcommand)
    } else {
        s
    };
    match s.first() {
        Some(s) => format!(" (did you mean {}?)", quote(s.trim_matches('\''))),
        None => String::new(),
    }
}

/// The subcommands of `sub` (`import` / `export`: their flight stacks), else the top level's.
fn subcommands(sub: Option<&str>) -> Vec<String> {
    let cmd = Cli::command();
    let within = sub.and_then(|s| cmd.find_subcommand(s));
    within
        .unwrap_or(&cmd)
        .get_subcommands()
        .map(|c| c.get_name().to_string())
        .collect()
}

fn invalid_utf8(args: &[OsString], prefix: &str) -> String {
    let bad = args
        .iter()
        .find(|a| a.to_str().is_none())
        .map(|a| a.to_string_lossy().into_owned())
        .unwrap_or_default();
    format!("{prefix}argument {} is not valid UTF-8", quote(&bad))
}

/// An unknown subcommand, with the ones there are. (`help` is left out: the line ends
/// pointing to it.)
fn invalid_subcommand(e: &clap::Error, sub: Option<&str>, prefix: &str) -> String {
    let got = context(e, ContextKind::InvalidSubcommand);
    format!(
        "{prefix}unknown command {} (commands: {}){}",
        quote(got.first().map_or("", String::as_str)),
        subcommands(sub).join(", "),
        suggestion(e)
    )
}

/// A missing positional argument gets the subcommand's hint; a missing option is named.
fn missing_argument(arg: &[String], sub: Option<&str>, prefix: &str) -> String {
    let positional = arg.iter().any(|a| a.starts_with('<'));
    match sub.and_then(missing_hint) {
        Some(hint) if positional => format!("{prefix}{hint}"),
        // "--out <DIR>" → "--out DIR"
        _ => format!(
            "{prefix}{} is required",
            arg.join(", ").replace(['<', '>'], "")
        ),
    }
}

/// A value that is not one of the possible values (or is missing).
fn invalid_value(e: &clap::Error, flag: String, prefix: &str) -> String {
    let value = context(e, ContextKind::InvalidValue);
    let value = value.first().map_or("", String::as_str);
    let valid = context(e, ContextKind::ValidValue);
    let flag = if flag.starts_with('-') {
        flag
    } else {
        format!("{prefix}{flag}")
    };
    if value.is_empty() {
        format!("{flag} needs a value")
    } else if valid.is_empty() {
        format!("{flag}: {} is not a valid value", quote(value))
    } else {
        format!(
            "{flag}: {} is not {}{}",
            quote(value),
            alternatives(&valid),
            suggestion(e)
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(line: &str) -> Result<Parsed, UsageError> {
        parse(
            std::iter::once("rotorproof")
                .chain(line.split_whitespace())
                .map(OsString::from),
        )
    }

    fn command(line: &str) -> Command {
        match run(line) {
            Ok(Parsed::Run(_, c)) => c,
            other => panic!("{line}: {other:?}"),
        }
    }

    fn error(line: &str) -> String {
        match run(line) {
            Err(e) => e.0,
            other => panic!("{line}: {other:?}"),
        }
    }

    #[test]
    fn the_definitions_are_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn equals_and_space_forms_agree() {
        assert_eq!(
            command("verify hexa NNPPNP --max-failures=1 --f-max=5/2"),
            command("verify hexa NNPPNP --max-failures 1 --f-max 5/2")
        );
        // A value may start with '-': it is refused by its validation, not taken as a flag.
        assert!(error("verify q.json --f-max=-1").contains("--f-max: must be positive"));
    }

    #[test]
    fn prove_implications_hold() {
        let Command::Prove(p) = command("prove quad X --max-failures 1 --phi-deg (-10,10)") else {
            panic!("not prove")
        };
        assert!(p.failures && p.cruise_y);
        assert_eq!(
            p.source,
            Source::Builtin {
                frame: "quad".into(),
                arrangement: "X".into()
            }
        );
        assert_eq!(p.phi_deg.map(|r| (r.1, r.3)), Some((true, true)));
    }

    #[test]
    fn import_px4_builds_the_engine_request_exactly() {
        let Command::ImportPx4(i) = command(
            "import px4 f --inertia 0.011,0.015,0.021 --mass=2.02 --f-max 19.234305 --force",
        ) else {
            panic!("not import px4")
        };
        let q = |s: &str| Q::parse(s).unwrap();
        assert_eq!(i.request.mass, Some(q("101/50")));
        assert_eq!(
            i.request.inertia,
            Some([q("0.011"), q("0.015"), q("0.021")])
        );
        assert_eq!(i.request.f_max, Some(q("19.234305")));
        assert!(i.force && i.out.is_none() && i.request.name.is_none());
        assert_eq!(
            command("export px4 m.json"),
            Command::ExportPx4("m.json".into())
        );
        for (line, wanted) in [
            (
                "import px4 f --inertia 1,2",
                "--inertia: '1,2' is not JX,JY,JZ",
            ),
            (
                "import px4 f --inertia 1,-2,3",
                "--inertia: J_y must be positive (got -2)",
            ),
            ("import px4 f --mass 0", "--mass: must be positive (got 0)"),
            ("import px4", "import: give the flight stack and its file"),
            (
                "import dji f",
                "import: unknown command 'dji' (commands: px4, ardupilot)",
            ),
        ] {
            let e = error(line);
            assert!(e.contains(wanted), "{line}: {e}");
        }
    }

    #[test]
    fn usage_errors_are_one_line_and_point_to_help() {
        for (line, wanted) in [
            (
                "verify hexa NPNPNP --fast",
                "verify: unknown option '--fast'",
            ),
            (
                "verify hexa NPNPNP --max-failures",
                "--max-failures needs a value",
            ),
            (
                "verify hexa NPNPNP --f-max -3",
                "--f-max: must be positive (got -3)",
            ),
            (
                "verify q.json --kf-convention fixed",
                "--kf-convention: 'fixed' is not 'moving' or 'text'",
            ),
            ("fly", "unknown command 'fly'"),
            ("verify", "verify: give a frame and an arrangement"),
            ("verify a b c", "verify: unexpected argument 'c'"),
            (
                "generate m.json --out x",
                "generate: --scheme SCHEME is required",
            ),
            (
                "generate m.json --out x --scheme fast",
                "--scheme: 'fast' is not 'mrac', 'failure' or 'distributed'",
            ),
            (
                "prove m.json --theta-deg -190,10",
                "--theta-deg: need -180 < LO",
            ),
            ("audit x", "audit: unexpected argument 'x'"),
            ("verify q.json --json=yes", "verify: "),
        ] {
            let e = error(line);
            assert!(e.contains(wanted), "{line}: {e}");
            assert!(!e.contains('\n'), "{line}: {e}");
            assert!(e.ends_with("--help')"), "{line}: {e}");
        }
        assert!(error("verify q.json --max-failures two").ends_with(
            "--max-failures: 'two' is not a whole number (see 'rotorproof verify --help')"
        ));
    }

    #[test]
    fn quiet_is_global() {
        for line in ["--quiet audit", "audit --quiet", "audit -q"] {
            match run(line) {
                Ok(Parsed::Run(g, Command::Audit)) => assert!(g.quiet, "{line}"),
                other => panic!("{line}: {other:?}"),
            }
        }
        match run("audit") {
            Ok(Parsed::Run(g, _)) => assert!(!g.quiet),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn campaign_defaults_and_a_safe_default_directory() {
        let Command::Campaign(c) =
            command("campaign m.json --controller hexa-nnppnp-distributed --runs 3 --seed 1")
        else {
            panic!("not campaign")
        };
        assert_eq!(c.horizon, rotorproof_engine::DEFAULT_HORIZON);
        assert_eq!((c.runs, c.seed), (3, 1));
        assert_eq!(
            c.out,
            PathBuf::from("target/campaign/hexa-nnppnp-distributed-seed-1")
        );
        let Command::Campaign(c) =
            command("campaign m.json --controller ../x/y --runs 3 --seed 18446744073709551615")
        else {
            panic!("not campaign")
        };
        assert_eq!(
            c.out,
            PathBuf::from("target/campaign/___x_y-seed-18446744073709551615")
        );
        assert!(
            error("campaign m.json --controller c --runs 3 --seed 1.5")
                .contains("--seed: expected a whole number in [0, 2^64), got '1.5'")
        );
    }

    #[test]
    fn generate_defaults_come_from_the_definitions() {
        let Command::Generate(g) = command("generate m.json --scheme mrac --out x") else {
            panic!("not generate")
        };
        assert_eq!(g.condition.as_deref(), Some("hover"));
        assert_eq!(g.sample_time, Some(0.001));
        assert_eq!(g.pole, Some(Q::from(1)));
        assert_eq!(g.gamma, Some(1.0));
        assert_eq!((g.patterns, g.basis), (None, None));
    }
}

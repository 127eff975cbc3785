//! The rotorproof engine: the library facade over the analysis crates. Each
//! subcommand of the binary is one function from a typed request to a typed
//! report — [`verify()`], [`survey()`], [`search()`], [`prove()`], [`check_cert()`], [`check()`], [`generate()`],
//! [`simulate()`], [`campaign()`], [`audit()`], [`report()`], the flight-stack [`import`]s and exports — and this crate owns the policy between the
//! crates below it: which analyses `verify` runs, its expectation checks and
//! its proof of a stated K_p sign pattern over the `prove` families, the prove
//! range policy (a request field, else the model's `proof` object, else the
//! default), binding a certificate to a model, which controller flies
//! ([`ControllerSource`]: a crate the caller's [`Registry`] links, or the reference
//! law rebuilt from any generated crate's recorded options), and the JSON documents: [`VerifyReport`] and
//! [`SimulateSummary`] serialize (serde derive) to exactly the JSON of
//! `verify --json` and of simulate's `summary.json`, and their JSON Schemas
//! ([`schemas()`], schemars) are the shipped `docs/schema/*.json` (kept fresh by a test; run
//! `ROTORPROOF_BLESS=1 cargo test --release -p rotorproof-engine --test schema`
//! to regenerate them).
//!
//! Invariants: every report carries its verdict as an [`Outcome`] (the binary
//! maps it to an exit code: 0, 1, 2); every error is an [`EngineError`], one
//! line naming the file and field; every decision is exact, as in the crates
//! below. Files: the engine reads the model, scenario and certificate files a
//! request names and writes the outputs whose contents it owns — the
//! certificate of `prove` (and those [`check()`] writes on `update`), the crate of `generate`, the CSV files and
//! `summary.json` of `simulate`, `campaign.json` and the replay files of
//! `campaign` (and of [`campaign_merge()`]), the shard files of [`campaign_shard()`], the page and
//! `verify.json` of [`report()`]; the binary writes the DOT file and the plots.
//!
//! This crate deliberately knows nothing of command lines, terminals or text
//! layout: it never prints (the binary renders reports), and long work reports
//! only through the [`Progress`] observer it is handed. Parallel work runs on
//! the rayon pool the caller installs with [`in_pool`] (`--jobs`); reports do
//! not depend on its size.
//!
//! ```
//! use rotorproof_engine::{NoProgress, Outcome, Source, VerifyRequest, verify};
//!
//! let model = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/hexa-nnppnp.json");
//! let report = verify(&VerifyRequest::new(Source::File(model.into())), &NoProgress).unwrap();
//! assert_eq!(report.outcome, Outcome::Ok);
//! // Rotor 1 of the hexarotor of Fig. 3.2 may fail: {1} is a compensable pattern.
//! let p = report
//!     .document
//!     .failures
//!     .patterns
//!     .iter()
//!     .find(|p| p.failed == [1])
//!     .unwrap();
//! assert!(p.compensable && p.rank == 4);
//! ```

mod audit;
mod c_header;
mod campaign;
mod campaign_merge;
mod campaign_shard;
mod check;
mod check_manifest;
mod error;
mod exact;
mod generate;
pub mod import;
mod input;
mod jobs;
mod lattice_dot;
mod lock_in_place;
mod non_finite;
mod patterns;
mod policy;
mod progress;
mod prove;
mod prove_doc;
mod rebind;
mod report;
mod schema;
mod search;
mod simulate;
mod stored_cert;
mod survey;
pub mod values;
mod verdict;
mod verify;
mod yaw_free;

pub use audit::{AuditClaim, AuditReport, AuditVerdict, audit};
pub use c_header::crate_files;
pub use campaign::{
    CampaignDocument, CampaignReport, CampaignRequest, CampaignRun, CampaignSettings,
    DEFAULT_DETECTION_DELAY, DEFAULT_HORIZON, FailureDoc, MAX_RUNS, MIN_HORIZON, ManoeuvreDoc,
    NoiseDoc, OverridesDoc, ReplayWords, SignalDoc, WorstFlight, WorstRun, campaign,
};
pub use campaign_merge::{MergeRequest, campaign_merge};
pub use campaign_shard::{
    MAX_SHARD_BYTES, SHARD_FORMAT, SHARD_VERSION, ShardDoc, ShardFile, ShardReport, ShardRequest,
    campaign_shard, shard_block, shard_file_name,
};
pub use check::{
    CheckCase, CheckDocument, CheckRequest, CheckStatus, MAX_CHECK_MODELS, ModelChecks, check,
};
pub use check_manifest::MANIFEST_NAME;
pub use error::EngineError;
pub use exact::{ExactList, ExactValue, LazyExact};
pub use generate::{GenerateReport, GenerateRequest, generate};
pub use input::load;
pub use input::{
    CERTIFICATE_MAX_BYTES, CHECK_MANIFEST_MAX_BYTES, LUA_SCRIPT_MAX_BYTES, MANIFEST_MAX_BYTES,
    MODEL_MAX_BYTES, PX4_MAX_BYTES, SCENARIO_MAX_BYTES,
};
pub use jobs::{MAX_JOBS, PoolError, WORKER_STACK_BYTES, in_pool, pool_address_space};
pub use lattice_dot::lattice_dot;
pub use lock_in_place::{EndDoc, LockBoxCounts, LockBoxDoc, LockInPlaceDoc, LockRotorDoc};
pub use patterns::{PatternDoc, SurvivalDoc, SurvivalRow, TallyDoc, model_thrust_to_weight, sets};
pub use policy::{
    POLICIES, PolicyCaseDoc, PolicyDoc, PolicyRequest, PolicyVerdictDoc, default_reverse_fraction,
};
pub use progress::{NoProgress, Progress};
pub use prove::{
    CertVerdict, CheckCertReport, CheckCertRequest, DegRange, ProveReport, ProveRequest, Written,
    check_cert, prove,
};
pub use prove_doc::{
    BoundDoc, ClimbNote, CoordDoc, CounterexampleDoc, DegreesDoc, ExcludedDoc, FamilyResult,
    IntervalDoc, MinorDoc, OutcomeDoc, RootDoc, ValueDoc, VarDoc, WitnessDoc,
};
pub use report::{PAGE_FILE, POLICIES_FILE, ReportReport, ReportRequest, VERIFY_FILE, report};
pub use rotorproof_campaign::{
    Bin, Distribution, Errors, Group, MarginBin, Ranges, Statistics, WorstReason,
};
pub use rotorproof_failures::Policy;
pub use rotorproof_field::quote;
pub use rotorproof_sim::{Metrics, NoneLinked, OUTPUT_NAMES, Registry, Run, Sample};
pub use schema::schemas;
pub use search::{
    MAX_SEARCH_WORK, Objective, SearchFrame, SearchReport, SearchRequest, SearchRow, search,
};
pub use simulate::{
    Acceptance, ControllerSource, PerOutput, RunMetrics, SimulateReport, SimulateRequest,
    SimulateSummary, simulate,
};
pub use survey::{MAX_SURVEY_MODELS, SurveyReport, SurveyRequest, SurveyRow, survey};
pub use verdict::{VerdictDoc, label};
pub use verify::{
    AirframeDoc, AngleDoc, AssumptionsDoc, CompensatedDoc, CompensationDoc,
    ConditionDistributorDoc, ConditionDoc, DistributorDoc, DistributorRowDoc, EffectivenessDoc,
    ExpectationsDoc, FailuresDoc, KpDoc, KpcDoc, NominalDoc, OperatingPointDoc, RotorThrustDoc,
    ThrustRangeDoc, TrimDoc, VerifyDocument, VerifyReport, VerifyRequest, verify,
};
pub use yaw_free::{YawDoc, YawFreeDoc, YawFreePatternDoc};

use std::path::PathBuf;

/// Where the airframe comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    /// A regular frame of the family (`quad`, `hexa`, `octo`, `dodeca`, `quad X`, …)
    /// with the spins from rotor 1 (`NNPPNNPP`).
    Builtin { frame: String, arrangement: String },
    /// A model file (JSON; models/ holds the shipped ones).
    File(PathBuf),
}

/// Which offset k_f* of (6.18) rejects (docs/verify-output.md, "Definitions used").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum KfConvention {
    /// f(x_o, u_o) − (ξ̇_o, 0, …, 0): deviations from the nominal motion.
    #[default]
    Moving,
    /// The text's f_o = f(x_o, u_o): deviations from the fixed point x_o.
    Text,
}

impl KfConvention {
    /// `moving` or `text`, as the JSON's `kf_convention` says.
    pub fn name(self) -> &'static str {
        match self {
            KfConvention::Moving => "moving",
            KfConvention::Text => "text",
        }
    }
}

/// A report's verdict; the binary's exit code is `outcome as u8`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Verified, proved, valid, written, accepted.
    Ok = 0,
    /// A stated expectation, proof, certificate or acceptance failed.
    Failed = 1,
    /// Bad input (reported as an [`EngineError`] where nothing was done).
    BadInput = 2,
}

impl Outcome {
    /// `Ok` when `ok`, else `Failed`.
    pub fn of(ok: bool) -> Outcome {
        if ok { Outcome::Ok } else { Outcome::Failed }
    }
}

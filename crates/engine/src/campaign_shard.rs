//! One shard of a campaign: runs are pure functions of their seeds, so shard I of K
//! flies the contiguous block of run indices [⌊(I−1)·N/K⌋, ⌊I·N/K⌋) on any machine and
//! writes `shard-I-of-K.json` ([`ShardFile`]): the whole campaign's settings and the
//! model's hash (what the merge checks the shards against each other with), and every
//! run's document exactly as campaign.json holds it. `campaign_merge` puts the shards
//! together into the campaign.json one machine writes.
//!
//! The shard file is this module's one format, written and read here only: serde with
//! unknown fields refused, duplicate keys refused and the size bounded by the strict reader
//! (`rotorproof_json`), every number read back from its exact text.

use crate::campaign::{
    CampaignRequest, CampaignRun, CampaignSettings, fly_all, settings, setup, write,
};
use crate::{EngineError, Outcome, Progress};
use serde::{Deserialize, Serialize};
use std::ops::Range;
use std::path::{Path, PathBuf};

/// The `format` of a shard file.
pub const SHARD_FORMAT: &str = "rotorproof campaign shard";
/// The shard file version this build writes and reads.
pub const SHARD_VERSION: u32 = 1;
/// The largest shard file read, bytes (a run's record is about 2 kB).
pub const MAX_SHARD_BYTES: usize = 512 << 20;

/// What a shard is asked: the campaign, and which of `count` shards (`index` from 1).
#[derive(Debug, Clone, PartialEq)]
pub struct ShardRequest {
    pub campaign: CampaignRequest,
    /// 1..=`count`.
    pub index: usize,
    /// 1..=the campaign's runs.
    pub count: usize,
}

/// Which shard a file holds.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ShardDoc {
    /// From 1.
    pub index: usize,
    pub count: usize,
    /// The run indices of the shard: first ≤ i < end.
    pub first: usize,
    pub end: usize,
}

/// `shard-I-of-K.json`: one shard's runs and the campaign they belong to.
#[derive(Debug, Clone, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ShardFile {
    /// "rotorproof campaign shard".
    pub format: String,
    /// The format version (1).
    pub version: u32,
    /// The rotorproof version that flew the runs: shards merge only with their own.
    pub rotorproof: String,
    pub shard: ShardDoc,
    /// FNV-1a (64 bits) of the model file's text, hexadecimal.
    pub model_fnv1a64: String,
    /// The whole campaign's settings (`runs` is the campaign's, not the shard's).
    pub settings: CampaignSettings,
    /// The shard's runs in run order, each exactly as campaign.json holds it.
    pub runs: Vec<CampaignRun>,
}

/// What `campaign_shard` wrote.
#[derive(Debug, Clone)]
pub struct ShardReport {
    pub file: PathBuf,
    pub shard: ShardDoc,
    /// The campaign's runs.
    pub runs: usize,
    pub outcome: Outcome,
}

/// The run indices of shard `index` (from 1) of `count` over `runs` runs.
pub fn shard_block(index: usize, count: usize, runs: usize) -> Range<usize> {
    let at = |k: usize| ((k as u128 * runs as u128) / count as u128) as usize;
    at(index - 1)..at(index)
}

/// The file name of shard `index` of `count`.
pub fn shard_file_name(index: usize, count: usize) -> String {
    format!("shard-{index}-of-{count}.json")
}

/// The model's hash as the shard file records it.
pub(crate) fn model_hash(text: &str) -> String {
    format!("{:016x}", rotorproof_codegen::fnv1a64(text))
}

fn check(req: &ShardRequest) -> Result<(), EngineError> {
    let runs = req.campaign.runs;
    if req.count == 0 || req.count > runs {
        return Err(EngineError::Input(format!(
            "shard.count: {} shards for {runs} runs: at least 1 and at most one shard per run",
            req.count
        )));
    }
    if !(1..=req.count).contains(&req.index) {
        return Err(EngineError::Input(format!(
            "shard.index: must lie in 1..={} (got {})",
            req.count, req.index
        )));
    }
    Ok(())
}

/// The shard file's text; it must read back to the same text, or the merge could not
/// reproduce campaign.json byte for byte.
fn shard_text(file: &ShardFile, name: &str) -> Result<String, EngineError> {
    let text = serde_json::to_string(file).map_err(EngineError::input)? + "\n";
    let back = parse_shard(&text, name)?;
    if serde_json::to_string(&back).map_err(EngineError::input)? + "\n" != text {
        return Err(EngineError::Input(format!(
            "{name}: the shard does not read back to the same text"
        )));
    }
    Ok(text)
}

/// Flies shard `index` of `count` and writes `out/shard-I-of-K.json`.
pub fn campaign_shard(
    req: &ShardRequest,
    registry: &dyn rotorproof_sim::Registry,
    progress: &dyn Progress,
) -> Result<ShardReport, EngineError> {
    check(req)?;
    let c = &req.campaign;
    let s = setup(c, registry)?;
    let model = std::fs::read_to_string(&c.model).map_err(|e| EngineError::read(&c.model, e))?;
    let block = shard_block(req.index, req.count, c.runs);
    let shard = ShardDoc {
        index: req.index,
        count: req.count,
        first: block.start,
        end: block.end,
    };
    let file = ShardFile {
        format: SHARD_FORMAT.into(),
        version: SHARD_VERSION,
        rotorproof: env!("CARGO_PKG_VERSION").into(),
        shard: shard.clone(),
        model_fnv1a64: model_hash(&model),
        settings: settings(c, &s),
        runs: fly_all(&s, block, progress)?,
    };
    let path = c.out.join(shard_file_name(req.index, req.count));
    let text = shard_text(&file, &path.display().to_string())?;
    std::fs::create_dir_all(&c.out).map_err(|e| EngineError::io(&c.out, e))?;
    write(&path, &text)?;
    Ok(ShardReport {
        file: path,
        shard,
        runs: c.runs,
        outcome: Outcome::Ok,
    })
}

/// A shard file's text read strictly; `name` prefixes every error.
fn parse_shard(text: &str, name: &str) -> Result<ShardFile, EngineError> {
    let limits = rotorproof_json::Limits {
        max_bytes: MAX_SHARD_BYTES,
        max_depth: 16,
    };
    let value = rotorproof_json::parse(text, &limits)
        .map_err(|e| EngineError::Input(format!("{name}: {e}")))?;
    let file: ShardFile = serde_json::from_value(value)
        .map_err(|e| EngineError::Input(format!("{name}: not a shard file: {e}")))?;
    if file.format != SHARD_FORMAT || file.version != SHARD_VERSION {
        return Err(EngineError::Input(format!(
            "{name}: format: expected \"{SHARD_FORMAT}\" version {SHARD_VERSION}, got {:?} version {}",
            file.format, file.version
        )));
    }
    Ok(file)
}

/// Reads the shard file at `path`, at most [`MAX_SHARD_BYTES`] of it.
pub(crate) fn read_shard(path: &Path) -> Result<ShardFile, EngineError> {
    use std::io::Read;
    let name = path.display().to_string();
    let f = std::fs::File::open(path).map_err(|e| EngineError::read(path, e))?;
    let mut bytes = Vec::new();
    f.take(MAX_SHARD_BYTES as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| EngineError::read(path, e))?;
    if bytes.len() > MAX_SHARD_BYTES {
        return Err(EngineError::Input(format!(
            "{name}: larger than the limit of {MAX_SHARD_BYTES} bytes for a shard file"
        )));
    }
    let text = String::from_utf8(bytes)
        .map_err(|_| EngineError::Input(format!("{name}: not UTF-8 text")))?;
    parse_shard(&text, &name)
}

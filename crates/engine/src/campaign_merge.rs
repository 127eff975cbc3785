//! Merging a campaign's shards: every shard file must belong to one campaign (the same
//! rotorproof version, model hash and settings, named by the first setting that differs),
//! and shards 1..=K must each be there exactly once with exactly their block of runs
//! (index and run seed). The runs then go through the same summary as one machine's
//! (statistics, the worst runs' replays drawn again from their seeds, the worst
//! compensable run flown again), so campaign.json is byte for byte the one a single
//! `campaign` with the same `out` writes. The model is read from the settings'
//! `model_file` and must still hash to what the shards recorded.

use crate::campaign::{
    CampaignReport, CampaignRequest, CampaignRun, ReplayWords, settings, setup, summarise,
};
use crate::campaign_shard::{ShardFile, model_hash, read_shard, shard_block};
use crate::{EngineError, Progress};
use rotorproof_campaign::run_seed;
use serde_json::Value;
use std::path::{Path, PathBuf};

/// What `campaign_merge` is asked.
#[derive(Debug, Clone, PartialEq)]
pub struct MergeRequest {
    /// Shard files, or directories whose `shard-*-of-*.json` files are read.
    pub inputs: Vec<PathBuf>,
    /// The directory for campaign.json and replay/ (created).
    pub out: PathBuf,
    /// How campaign.json spells the command that replays a worst run.
    pub replay: ReplayWords,
}

fn input(text: String) -> EngineError {
    EngineError::Input(text)
}

fn is_shard_name(name: &str) -> bool {
    name.strip_prefix("shard-")
        .and_then(|n| n.strip_suffix(".json"))
        .and_then(|n| n.split_once("-of-"))
        .is_some_and(|(i, k)| {
            let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
            digits(i) && digits(k)
        })
}

/// The shard files the inputs name, a directory's in name order.
fn shard_paths(inputs: &[PathBuf]) -> Result<Vec<PathBuf>, EngineError> {
    if inputs.is_empty() {
        return Err(input("inputs: no shard file or directory given".into()));
    }
    let mut out = Vec::new();
    for p in inputs {
        if !p.is_dir() {
            out.push(p.clone());
            continue;
        }
        let mut found: Vec<PathBuf> = std::fs::read_dir(p)
            .map_err(|e| EngineError::read(p, e))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|f| {
                f.file_name()
                    .and_then(|n| n.to_str())
                    .is_some_and(is_shard_name)
            })
            .collect();
        if found.is_empty() {
            return Err(input(format!(
                "{}: no shard files (shard-I-of-K.json) in the directory",
                p.display()
            )));
        }
        found.sort();
        out.extend(found);
    }
    Ok(out)
}

/// The first key (as a JSON path) where `a` and `b` differ.
fn first_difference(a: &Value, b: &Value, at: &str) -> Option<(String, String, String)> {
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            let keys = x.keys().chain(y.keys().filter(|k| !x.contains_key(*k)));
            keys.into_iter().find_map(|k| {
                let at = format!("{at}.{k}");
                match (x.get(k), y.get(k)) {
                    (Some(u), Some(v)) => first_difference(u, v, &at),
                    (u, v) => {
                        let text = |w: Option<&Value>| w.map_or("absent".into(), Value::to_string);
                        Some((at, text(u), text(v)))
                    }
                }
            })
        }
        _ if a == b => None,
        _ => Some((at.to_string(), a.to_string(), b.to_string())),
    }
}

fn shorten(v: &str) -> String {
    rotorproof_field::shorten(v)
}

/// Whether two shards belong to one campaign; the error names what differs.
fn same_campaign(a: &(PathBuf, ShardFile), b: &(PathBuf, ShardFile)) -> Result<(), EngineError> {
    let (pa, pb) = (a.0.display(), b.0.display());
    let differs = |what: &str, x: &str, y: &str| {
        input(format!(
            "{what} differs: {} in {pa}, {} in {pb} (not shards of one campaign)",
            shorten(x),
            shorten(y)
        ))
    };
    if a.1.rotorproof != b.1.rotorproof {
        return Err(differs("rotorproof", &a.1.rotorproof, &b.1.rotorproof));
    }
    if a.1.model_fnv1a64 != b.1.model_fnv1a64 {
        return Err(differs(
            "model_fnv1a64",
            &a.1.model_fnv1a64,
            &b.1.model_fnv1a64,
        ));
    }
    let value = |f: &ShardFile| serde_json::to_value(&f.settings).map_err(EngineError::input);
    if let Some((key, x, y)) = first_difference(&value(&a.1)?, &value(&b.1)?, "settings") {
        return Err(differs(&key, &x, &y));
    }
    if a.1.shard.count != b.1.shard.count {
        let (x, y) = (a.1.shard.count.to_string(), b.1.shard.count.to_string());
        return Err(differs("shard.count", &x, &y));
    }
    Ok(())
}

/// Shards 1..=K each once, in index order.
fn in_order(shards: Vec<(PathBuf, ShardFile)>) -> Result<Vec<(PathBuf, ShardFile)>, EngineError> {
    let count = shards[0].1.shard.count;
    let mut slots: Vec<Option<(PathBuf, ShardFile)>> = (0..count).map(|_| None).collect();
    for (path, f) in shards {
        let i = f.shard.index;
        if !(1..=count).contains(&i) {
            return Err(input(format!(
                "{}: shard.index {i} is not in 1..={count}",
                path.display()
            )));
        }
        if let Some((other, _)) = &slots[i - 1] {
            return Err(input(format!(
                "shard {i} of {count} given twice: {} and {}",
                other.display(),
                path.display()
            )));
        }
        slots[i - 1] = Some((path, f));
    }
    let missing: Vec<String> = (1..=count)
        .filter(|i| slots[i - 1].is_none())
        .map(|i| i.to_string())
        .collect();
    if !missing.is_empty() {
        return Err(input(format!(
            "shards missing: {} of {count} (every shard 1..={count} is needed once)",
            missing.join(", ")
        )));
    }
    Ok(slots.into_iter().flatten().collect())
}

/// The shard holds exactly its block of runs, each with its run seed.
fn check_runs(path: &Path, f: &ShardFile) -> Result<(), EngineError> {
    let s = &f.shard;
    let block = shard_block(s.index, s.count, f.settings.runs);
    if (s.first, s.end) != (block.start, block.end) {
        return Err(input(format!(
            "{}: shard {} of {} holds runs {}..{}, expected {}..{} for {} runs",
            path.display(),
            s.index,
            s.count,
            s.first,
            s.end,
            block.start,
            block.end,
            f.settings.runs
        )));
    }
    let indices = f.runs.iter().map(|r| r.index);
    if f.runs.len() != block.len() || !indices.eq(block.clone()) {
        return Err(input(format!(
            "{}: runs: expected runs {}..{} once each in order",
            path.display(),
            block.start,
            block.end
        )));
    }
    if let Some(r) = f
        .runs
        .iter()
        .find(|r| r.seed != run_seed(f.settings.seed, r.index))
    {
        return Err(input(format!(
            "{}: runs[{}]: seed {} is not run {}'s seed of campaign seed {}",
            path.display(),
            r.index - block.start,
            r.seed,
            r.index,
            f.settings.seed
        )));
    }
    Ok(())
}

/// The campaign the shards' settings describe, written to `out`.
fn request(f: &ShardFile, out: &Path, replay: &ReplayWords) -> CampaignRequest {
    let s = &f.settings;
    CampaignRequest {
        model: PathBuf::from(&s.model_file),
        controller: s.controller.clone(),
        runs: s.runs,
        seed: s.seed,
        out: out.to_path_buf(),
        horizon: s.horizon,
        detection_delay: s.detection_delay,
        replay: replay.clone(),
    }
}

/// Merges the shards into campaign.json (and the replays) under `req.out`.
pub fn campaign_merge(
    req: &MergeRequest,
    registry: &dyn rotorproof_sim::Registry,
    _progress: &dyn Progress,
) -> Result<CampaignReport, EngineError> {
    let mut shards = Vec::new();
    for path in shard_paths(&req.inputs)? {
        let f = read_shard(&path)?;
        shards.push((path, f));
    }
    for other in &shards[1..] {
        same_campaign(&shards[0], other)?;
    }
    let shards = in_order(shards)?;
    for (path, f) in &shards {
        check_runs(path, f)?;
    }
    let first = &shards[0].1;
    let campaign = request(first, &req.out, &req.replay);
    let model = std::fs::read_to_string(&campaign.model).map_err(|e| {
        input(format!(
            "settings.model_file {}: cannot read: {e} (the model is read where the shards name it)",
            campaign.model.display()
        ))
    })?;
    if model_hash(&model) != first.model_fnv1a64 {
        return Err(input(format!(
            "settings.model_file {}: its fnv1a64 is {}, the shards were flown on {}: the model changed",
            campaign.model.display(),
            model_hash(&model),
            first.model_fnv1a64
        )));
    }
    let s = setup(&campaign, registry)?;
    let here = serde_json::to_value(settings(&campaign, &s)).map_err(EngineError::input)?;
    let recorded = serde_json::to_value(&first.settings).map_err(EngineError::input)?;
    if let Some((key, was, now)) = first_difference(&recorded, &here, "settings") {
        return Err(input(format!(
            "{key}: the shards record {}, this rotorproof derives {}",
            shorten(&was),
            shorten(&now)
        )));
    }
    let runs: Vec<CampaignRun> = shards.into_iter().flat_map(|(_, f)| f.runs).collect();
    summarise(&campaign, &s, runs)
}

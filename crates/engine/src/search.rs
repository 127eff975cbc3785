//! `search`: every spin arrangement of a frame up to its symmetries, decided
//! exactly to K failures, ranked, with the Pareto front (rotorproof-arrangements).

use crate::exact::ExactValue;
use crate::input::load_file;
use crate::{EngineError, Outcome, Progress};
use rotorproof_airframe::{Airframe, FAMILIES, builtin, family_rotor_count};
pub use rotorproof_arrangements::Objective;
use rotorproof_arrangements::{Class, Group, MAX_SEARCH_ROTORS, classes, decide, symmetry_group};
use rotorproof_field::{OrderedField, Q, quote};
use serde::Serialize;
use std::path::PathBuf;

/// Which frame's arrangements.
#[derive(Debug, Clone, PartialEq)]
pub enum SearchFrame {
    /// A built-in regular family (`quad`, `hexa`, `octo`, `dodeca`): Table 6.1
    /// parameters, group D_n × spin flip.
    Family(String),
    /// A model file: its geometry and motors with every spin assignment; group:
    /// the symmetries found exactly in its geometry and motors
    /// ([`rotorproof_arrangements::symmetry_group`]: the spin flip, rotations,
    /// reflections, swaps of coincident rotors) when untilted, else none.
    File(PathBuf),
}

impl SearchFrame {
    /// A family's name as the family, any other text as a model file.
    pub fn parse(frame: String) -> SearchFrame {
        if family_rotor_count(&frame).is_some() {
            SearchFrame::Family(frame)
        } else {
            SearchFrame::File(PathBuf::from(frame))
        }
    }
}

/// What to search.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchRequest {
    pub frame: SearchFrame,
    /// `--rotors`: must equal the frame's rotor count when given.
    pub rotors: Option<usize>,
    /// Patterns of up to K failed rotors (at most n).
    pub max_failures: usize,
    /// Every rotor's f_max (N), replacing the model's.
    pub f_max: Option<Q>,
    /// Sets f_max = R·m·g/n (exclusive with `f_max`).
    pub thrust_to_weight: Option<Q>,
    /// Report every class, not only the best ones.
    pub all: bool,
    /// What the ranking optimises (default: the Pareto front).
    pub objective: Objective,
}

/// One symmetry class.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct SearchRow {
    /// The least spin string of the class, rotor 1 first.
    pub spins: String,
    /// How many of the 2^n strings the class holds.
    pub orbit: usize,
    /// On the Pareto front (no class has every c_k ≥ and every t_k ≤, one strictly).
    pub front: bool,
    /// Best under the objective (every tie is); for `front` the same as `front`.
    pub best: bool,
    /// Entry k (0..=K): [compensable, total] patterns of k failed rotors at the
    /// motors (unlimited thrust without a limit).
    pub counts: Vec<[usize; 2]>,
    /// Entry k: the least thrust-to-weight n·max f_max/(m·g) above which every
    /// pattern of at most k failed rotors is compensable; null: never.
    pub survive_any: Vec<Option<ExactValue>>,
    /// The most k survived at the motors (every pattern of at most k); null: cannot hover.
    pub survives: Option<usize>,
    /// The least ACAI over single failures (display only); null when K = 0.
    pub min_acai_single: Option<f64>,
    /// `survive_any` with yaw given up (with the objective yaw-free:K only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub yaw_free_survive_any: Option<Vec<Option<ExactValue>>>,
    /// The largest least |T_z| (N·m) at hover over the patterns that hover yaw
    /// free (with yaw-free:K only; null inside: none does).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub yaw_free_worst_torque: Option<Option<ExactValue>>,
}

/// The document of `search --json` (docs/schema/search.json).
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct SearchReport {
    #[serde(skip)]
    pub outcome: Outcome,
    /// The frame: the family name or the model file as given.
    pub frame: String,
    /// n.
    pub rotors: usize,
    /// K: patterns of up to K failed rotors were decided.
    pub max_failures: usize,
    /// Every rotor's f_max when one was set or the model has a uniform one; null: unlimited or per-rotor.
    pub f_max: Option<ExactValue>,
    /// What generates the symmetry group: "spin flip", "rotation", "reversal"
    /// (a built-in frame), or "rotation by A°", "reflection across A°", "swap
    /// of coincident rotors" (found in a model file's geometry).
    pub symmetries: Vec<String>,
    /// The number of elements of the symmetry group.
    pub group_order: u64,
    /// 2^n.
    pub strings: u64,
    /// The classes decided (every one, always).
    pub classes: usize,
    /// How many classes are on the front.
    pub front_size: usize,
    /// What the ranking optimises: "front", "survive", "threshold:K", "count:K" or "yaw-free:K".
    pub objective: String,
    /// How many classes are best under the objective (they tie).
    pub best_size: usize,
    /// The best classes, ranked by the objective and then in rank order (best
    /// survival depth, then thresholds from the deepest k, then counts, then
    /// the string); with `all`, every class so ranked.
    pub rows: Vec<SearchRow>,
}

/// Runs the search; `Failed` when no arrangement hovers.
pub fn search(req: &SearchRequest, progress: &dyn Progress) -> Result<SearchReport, EngineError> {
    check_thrust(req)?;
    let (mut template, shown, regular) = frame(&req.frame)?;
    let n = template.rotor_count();
    check_size(req, n, &shown)?;
    let weight = template.mass.clone() * template.g.clone();
    let f_max = req.f_max.clone().or_else(|| {
        req.thrust_to_weight
            .as_ref()
            .map(|r| r.clone() * weight.clone() / Q::from(n as i64))
    });
    if let Some(f) = &f_max {
        template
            .set_thrust_range(Some(f), None)
            .map_err(|e| EngineError::Input(format!("f_max: {}", e.0)))?;
    }
    let group = if regular {
        Group::regular(n)
    } else {
        symmetry_group(&template)
    };
    let orbits = classes(&group);
    check_work(orbits.len(), n, req.max_failures)?;
    // The number of classes is known (and shown) before any is decided.
    progress.begin(
        &format!("deciding {} classes ({} strings)", orbits.len(), 1u64 << n),
        orbits.len() as u64,
    );
    let ranked = decide(
        &template,
        &orbits,
        req.max_failures,
        req.objective,
        &mut |m| progress.advance(m as u64),
    )
    .map_err(|e| EngineError::Input(format!("search: {e}")))?;
    progress.finish();
    Ok(report(req, &template, shown, &group, &ranked))
}

/// At most one of `f_max` and `thrust_to_weight`, and positive.
fn check_thrust(req: &SearchRequest) -> Result<(), EngineError> {
    if req.f_max.is_some() && req.thrust_to_weight.is_some() {
        return Err("thrust_to_weight: not with f_max (give one)".into());
    }
    for (field, v) in [
        ("f_max", &req.f_max),
        ("thrust_to_weight", &req.thrust_to_weight),
    ] {
        if let Some(v) = v
            && !v.is_positive()
        {
            return Err(EngineError::Input(format!(
                "{field}: must be positive (got {v})"
            )));
        }
    }
    Ok(())
}

/// The frame searched, as it is shown, and whether it is a regular family (whose
/// symmetry group is known without computing it).
fn frame(frame: &SearchFrame) -> Result<(Airframe, String, bool), EngineError> {
    match frame {
        SearchFrame::Family(f) => {
            let Some(n) = family_rotor_count(f) else {
                let known: Vec<&str> = FAMILIES.iter().map(|(f, _)| *f).collect();
                return Err(EngineError::Input(format!(
                    "search: unknown frame {} (known: {})",
                    quote(f),
                    known.join(", ")
                )));
            };
            let a = builtin(f, &"N".repeat(n)).map_err(EngineError::input)?;
            Ok((a, f.clone(), true))
        }
        SearchFrame::File(p) if !p.exists() => {
            let known: Vec<&str> = FAMILIES.iter().map(|(f, _)| *f).collect();
            Err(EngineError::Input(format!(
                "search: {} is neither a frame ({}) nor an existing model file",
                quote(&p.display().to_string()),
                known.join(", ")
            )))
        }
        SearchFrame::File(p) => Ok((load_file(p)?, p.display().to_string(), false)),
    }
}

/// `rotors`, `max_failures` and the objective's depth agree with the frame's `n` rotors.
fn check_size(req: &SearchRequest, n: usize, shown: &str) -> Result<(), EngineError> {
    if let Some(r) = req.rotors
        && r != n
    {
        return Err(EngineError::Input(format!(
            "rotors {r} disagrees with {shown}, which has {n} rotors"
        )));
    }
    if n > MAX_SEARCH_ROTORS {
        return Err(EngineError::Input(format!(
            "search: {shown} has {n} rotors; at most {MAX_SEARCH_ROTORS} are searched"
        )));
    }
    if req.max_failures > n {
        return Err(EngineError::Input(format!(
            "max_failures {} exceeds the {n} rotors of {shown}",
            req.max_failures
        )));
    }
    if let Some(k) = req.objective.depth()
        && k > req.max_failures
    {
        return Err(EngineError::Input(format!(
            "objective {} reads {k} failures; max_failures is {} (raise it to {k})",
            req.objective, req.max_failures
        )));
    }
    Ok(())
}

/// The search's pattern decisions are within [`MAX_SEARCH_WORK`].
fn check_work(classes: usize, n: usize, max_failures: usize) -> Result<(), EngineError> {
    let work = classes as u64 * patterns_up_to(n, max_failures);
    if work > MAX_SEARCH_WORK {
        return Err(EngineError::Input(format!(
            "search: {} classes × {} patterns = {work} pattern decisions exceed the limit of \
             {MAX_SEARCH_WORK}; max_failures: lower it, or search a frame with more symmetry \
             (fewer classes)",
            classes,
            patterns_up_to(n, max_failures)
        )));
    }
    Ok(())
}

/// The report of the ranked classes.
fn report(
    req: &SearchRequest,
    template: &Airframe,
    shown: String,
    group: &Group,
    ranked: &[Class],
) -> SearchReport {
    let hovers = ranked.iter().any(|c| c.metrics.survives.is_some());
    let front_size = ranked.iter().filter(|c| c.front).count();
    let best_size = ranked.iter().filter(|c| c.best).count();
    let rows = ranked
        .iter()
        .filter(|c| req.all || c.best)
        .map(row)
        .collect();
    SearchReport {
        outcome: Outcome::of(hovers),
        frame: shown,
        rotors: template.rotor_count(),
        max_failures: req.max_failures,
        f_max: template
            .uniform_f_max()
            .map(|f| ExactValue::of(&f.clone().into())),
        symmetries: group.names.clone(),
        group_order: group.order(),
        strings: 1u64 << template.rotor_count(),
        classes: ranked.len(),
        front_size,
        objective: req.objective.to_string(),
        best_size,
        rows,
    }
}

/// The most pattern decisions (classes × patterns of up to K failures) one search
/// makes: about 2–3 minutes at the 1.6 ms a 12-rotor pattern took on 2 cores
/// before the filtered signs and the parallel classes.
pub const MAX_SEARCH_WORK: u64 = 100_000;

/// Σ_{k ≤ K} C(n, k): the patterns each class is decided on.
fn patterns_up_to(n: usize, k: usize) -> u64 {
    let mut c = 1u64;
    let mut sum = 1u64;
    for i in 1..=k as u64 {
        c = c * (n as u64 + 1 - i) / i;
        sum += c;
    }
    sum
}

fn row(c: &Class) -> SearchRow {
    SearchRow {
        spins: c.spins.clone(),
        orbit: c.orbit.size,
        front: c.front,
        best: c.best,
        counts: c.metrics.counts.clone(),
        survive_any: c
            .metrics
            .thresholds
            .iter()
            .map(|t| t.as_ref().map(ExactValue::of))
            .collect(),
        survives: c.metrics.survives,
        min_acai_single: c.metrics.min_acai_single,
        yaw_free_survive_any: c
            .metrics
            .yaw_free_thresholds
            .as_ref()
            .map(|t| t.iter().map(|t| t.as_ref().map(ExactValue::of)).collect()),
        yaw_free_worst_torque: c
            .metrics
            .yaw_free_worst_torque
            .as_ref()
            .map(|t| t.as_ref().map(ExactValue::of)),
    }
}

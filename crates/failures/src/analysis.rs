//! Failure patterns σ and their exact compensability.

use crate::filter::{self, FilterStats, Threshold};
use crate::wrench_set::{FacetTable, Ranges, cone_interior};
use rayon::prelude::*;
use rotorproof_airframe::Airframe;
use rotorproof_field::{Field, Q23, Sign};
use rotorproof_matrix::Matrix;
use std::cmp::Ordering;
use std::fmt;

/// A failure pattern as the set of failed rotors; bit j is rotor j + 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Pattern(pub u32);

impl Pattern {
    pub fn failed(self) -> Vec<usize> {
        (0..32)
            .filter(|j| self.0 >> j & 1 == 1)
            .map(|j| j + 1)
            .collect()
    }

    pub fn len(self) -> usize {
        self.0.count_ones() as usize
    }

    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    pub fn from_failed(rotors: &[usize]) -> Pattern {
        Pattern(rotors.iter().fold(0, |m, r| m | 1 << (r - 1)))
    }

    fn working(self, n: usize) -> Vec<bool> {
        (0..n).map(|j| self.0 >> j & 1 == 0).collect()
    }
}

/// `{1,4}` as the dissertation writes patterns.
impl fmt::Display for Pattern {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let r: Vec<String> = self.failed().iter().map(usize::to_string).collect();
        write!(f, "{{{}}}", r.join(","))
    }
}

/// What the analysis decided about one pattern.
#[derive(Clone, Debug)]
pub struct PatternVerdict {
    pub pattern: Pattern,
    /// rank of C_a(I − σ).
    pub rank: usize,
    /// Hover wrench strictly inside the working rotors' attainable set, with the
    /// model's thrust ranges (or [0, ∞)).
    pub compensable: bool,
    /// The same with the ranges scaled up without bound (for f_min = 0: thrusts in [0, ∞)).
    pub compensable_unlimited: bool,
    /// Signed distance to the boundary of the attainable set (N and N·m mixed, as
    /// in Du et al.); exactly 0.0 when the exact distance is zero.
    pub acai: f64,
    /// Infimum of n·max_j f_max_j/(m·g) above which the pattern is compensable,
    /// the motors' ranges scaled together (see [`thrust_ranges`]); exact, its
    /// canonical value computed on demand ([`Threshold::value`]).
    pub min_thrust_to_weight: Option<Threshold>,
    /// Set when the pattern was decided "not compensable at any motor size"
    /// by monotonicity: this one-smaller pattern already is not, and removing
    /// a rotor only shrinks the attainable set.
    pub by_subset: Option<Pattern>,
}

/// Which outputs a pattern must still hold at hover.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outputs {
    /// F_z, T_x, T_y and T_z: full compensation.
    All,
    /// F_z, T_x and T_y, with T_z free: the vehicle gives up yaw and spins.
    YawFree,
}

impl Outputs {
    /// The number of wrench rows held: the rank a compensable pattern needs.
    pub fn dim(self) -> usize {
        match self {
            Outputs::All => 4,
            Outputs::YawFree => 3,
        }
    }

    /// The rows of C_a that must be held.
    fn rows(self, ca: &Matrix<Q23>) -> Matrix<Q23> {
        match self {
            Outputs::All => ca.clone(),
            Outputs::YawFree => ca.select_rows(&[0, 1, 2]),
        }
    }

    /// The facet directions of the set those rows span.
    fn table(self, ca: &Matrix<Q23>, w: &[Q23; 4]) -> FacetTable {
        match self {
            Outputs::All => FacetTable::new(ca, w),
            Outputs::YawFree => FacetTable::yaw_free(ca, w),
        }
    }
}

/// Every pattern with up to `max_failures` failed rotors.
#[derive(Clone, Debug)]
pub struct FailureAnalysis {
    /// What "compensable" holds in this analysis.
    pub outputs: Outputs,
    pub rotors: usize,
    pub max_failures: usize,
    pub verdicts: Vec<PatternVerdict>,
    /// How the interval filter fared over all patterns.
    pub stats: FilterStats,
    /// The facet directions the patterns were decided with (of C_a, or of its
    /// first three rows), shared with what else needs them.
    pub table: std::sync::Arc<FacetTable>,
}

/// Bad analysis parameters (the model itself was validated when it was read).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AnalysisError(pub String);

impl fmt::Display for AnalysisError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.0)
    }
}

impl std::error::Error for AnalysisError {}

/// The default of `--max-failures`: n − 4, the most rotors that can fail while
/// four could still span the four wrench directions.
pub fn default_max_failures(a: &Airframe) -> usize {
    a.rotor_count().saturating_sub(4)
}

/// All patterns of `k` failed rotors out of `n`, in lexicographic order of the failed sets.
pub fn patterns_of_size(n: usize, k: usize) -> Vec<Pattern> {
    let mut out = Vec::new();
    let mut set: Vec<usize> = (0..k).collect();
    loop {
        out.push(Pattern(set.iter().fold(0, |m, j| m | 1 << j)));
        let Some(i) = (0..k).rev().find(|&i| set[i] < n - k + i) else {
            return out;
        };
        set[i] += 1;
        for t in i + 1..k {
            set[t] = set[t - 1] + 1;
        }
    }
}

/// Decides every pattern with at most `max_failures` failed rotors.
pub fn analyze(a: &Airframe, max_failures: usize) -> Result<FailureAnalysis, AnalysisError> {
    analyze_outputs(a, max_failures, Outputs::All)
}

/// The same decisions for the outputs given: with [`Outputs::YawFree`], a
/// pattern is "compensable" when (m·g, 0, 0) is strictly inside the
/// projection of the attainable set onto (F_z, T_x, T_y).
pub fn analyze_outputs(
    a: &Airframe,
    max_failures: usize,
    outputs: Outputs,
) -> Result<FailureAnalysis, AnalysisError> {
    let n = a.rotor_count();
    if max_failures > n {
        return Err(AnalysisError(format!(
            "max_failures {max_failures} exceeds the {n} rotors of {}",
            a.name
        )));
    }
    let (ca, table) = space(a, outputs);
    let ranges = thrust_ranges(a);
    let unit = Ranges::unit(n);
    let limits = Limits::new(a, ranges.as_ref(), &unit);
    let mut verdicts = Vec::new();
    let mut stats = FilterStats::default();
    // hopeless[σ]: σ is not compensable at any motor size (n ≤ 16, so 2^n flags).
    let mut hopeless = vec![false; 1 << n];
    for k in 0..=max_failures {
        let level: Vec<(PatternVerdict, FilterStats)> = patterns_of_size(n, k)
            .into_par_iter()
            .map(|p| {
                let by_subset = p
                    .failed()
                    .into_iter()
                    .map(|r| Pattern(p.0 & !(1 << (r - 1))))
                    .find(|sub| hopeless[sub.0 as usize]);
                verdict(&ca, &table, &limits, p, by_subset)
            })
            .collect();
        for (v, s) in level {
            hopeless[v.pattern.0 as usize] = !v.compensable_unlimited;
            stats += s;
            verdicts.push(v);
        }
    }
    Ok(FailureAnalysis {
        outputs,
        rotors: n,
        max_failures,
        verdicts,
        stats,
        table: std::sync::Arc::new(table),
    })
}

/// The rows held and the facet directions of the set they span.
fn space(a: &Airframe, outputs: Outputs) -> (Space, FacetTable) {
    let full = a.effectiveness();
    let table = outputs.table(&full, &a.hover_wrench());
    let space = Space {
        rows: outputs.rows(&full),
        dim: outputs.dim(),
    };
    (space, table)
}

/// The verdict of one pattern alone (no subset is consulted), for the
/// outputs given.
pub fn decide_pattern(a: &Airframe, p: Pattern, outputs: Outputs) -> PatternVerdict {
    let (ca, table) = space(a, outputs);
    let ranges = thrust_ranges(a);
    let unit = Ranges::unit(a.rotor_count());
    let limits = Limits::new(a, ranges.as_ref(), &unit);
    verdict(&ca, &table, &limits, p, None).0
}

/// The rotors' thrust ranges [f_min_j, f_max_j]; `None` when thrust is
/// unlimited ([0, ∞) for every rotor).
///
/// Thresholds scale these ranges together: the minimal thrust-to-weight of a
/// pattern is s*·n·max_j f_max_j/(m·g) for the least scale s* that makes it
/// compensable, so for identical motors it is n·T*/(m·g) with T* the least
/// common f_max, and for reversible motors the reverse fraction is kept.
pub fn thrust_ranges(a: &Airframe) -> Option<Ranges> {
    let hi: Option<Vec<Q23>> = a
        .rotors
        .iter()
        .map(|r| r.f_max.clone().map(Q23::from))
        .collect();
    let lo = a
        .rotors
        .iter()
        .map(|r| Q23::from(r.f_min.clone()))
        .collect();
    Some(Ranges::new(lo, hi?))
}

/// The rows held (C_a, or its first three rows) and their number.
pub(crate) struct Space {
    pub rows: Matrix<Q23>,
    pub dim: usize,
}

/// Full rank (`dim`) iff some facet spanned by working rotors is not
/// orthogonal to every working column; otherwise the rank is computed by
/// elimination.
pub(crate) fn rank(ca: &Space, table: &FacetTable, p: Pattern, working: &[bool]) -> usize {
    let full = table.spanned_by(working).any(|f| {
        f.dot_signs
            .iter()
            .zip(working)
            .any(|(s, w)| *w && *s != Sign::Zero)
    });
    if full {
        return ca.dim;
    }
    let cols: Vec<usize> = (0..ca.rows.cols()).filter(|&j| p.0 >> j & 1 == 0).collect();
    if cols.is_empty() {
        0
    } else {
        ca.rows.select_columns(&cols).rank()
    }
}

/// What every pattern's verdict shares: the ranges (or none), the shape the
/// thresholds scale (the ranges, or the unit range of the cone), and the factor
/// n·max_j hi_j/(m·g) that turns a scale into a thrust-to-weight.
struct Limits<'a> {
    ranges: Option<&'a Ranges>,
    shape: &'a Ranges,
    per_scale: Q23,
}

impl<'a> Limits<'a> {
    fn new(a: &Airframe, ranges: Option<&'a Ranges>, unit: &'a Ranges) -> Limits<'a> {
        let shape = ranges.unwrap_or(unit);
        let size = shape
            .hi()
            .iter()
            .fold(Q23::zero(), |m, h| if *h > m { h.clone() } else { m });
        let weight = Q23::from(a.mass.clone() * a.g.clone());
        Limits {
            ranges,
            shape,
            per_scale: size * Q23::from(a.rotor_count() as i64) / weight,
        }
    }
}

fn verdict(
    ca: &Space,
    table: &FacetTable,
    limits: &Limits,
    p: Pattern,
    by_subset: Option<Pattern>,
) -> (PatternVerdict, FilterStats) {
    let mut stats = FilterStats::default();
    let working = p.working(ca.rows.cols());
    let rank = rank(ca, table, p, &working);
    let full = rank == ca.dim;
    stats.by_subset = u64::from(by_subset.is_some() && full);
    let unlimited = full && by_subset.is_none() && cone_interior(table, &working, limits.shape);
    let scale = unlimited.then(|| filter::min_scale(table, &working, limits.shape, &mut stats));
    let compensable = match (&scale, limits.ranges) {
        (Some(s), Some(_)) => s.cmp_value(&Q23::one()) == Ordering::Less,
        (Some(_), None) => true,
        (None, _) => false,
    };
    let acai = if full {
        filter::acai(table, &working, limits.ranges, limits.shape, &mut stats)
    } else {
        0.0
    };
    let v = PatternVerdict {
        pattern: p,
        rank,
        compensable,
        compensable_unlimited: unlimited,
        acai,
        min_thrust_to_weight: scale.map(|s| s.times(&limits.per_scale)),
        by_subset: by_subset.filter(|_| full),
    };
    (v, stats)
}

impl FailureAnalysis {
    pub fn compensable(&self) -> impl Iterator<Item = &PatternVerdict> {
        self.verdicts.iter().filter(|v| v.compensable)
    }

    /// Number of failed rotors → number of compensable patterns.
    pub fn counts(&self) -> Vec<(usize, usize)> {
        self.tallies()
            .into_iter()
            .enumerate()
            .map(|(k, [c, _])| (k, c))
            .collect()
    }

    /// Entry k: [compensable, analysed] patterns of k failed rotors.
    pub fn tallies(&self) -> Vec<[usize; 2]> {
        let mut t = vec![[0, 0]; self.max_failures + 1];
        for v in &self.verdicts {
            t[v.pattern.len()][0] += usize::from(v.compensable);
            t[v.pattern.len()][1] += 1;
        }
        t
    }

    pub fn get(&self, p: Pattern) -> Option<&PatternVerdict> {
        self.verdicts.iter().find(|v| v.pattern == p)
    }
}

/// The designer's question "what thrust-to-weight survives k motor losses?",
/// answered exactly from the verdicts.
#[derive(Clone, Debug, PartialEq)]
pub struct Survival {
    /// Entry k (0..=max_failures): the least n·max f_max/(m·g) above which
    /// every pattern of at most k failed rotors is compensable; `None`: no
    /// thrust-to-weight does (some pattern is not compensable at any size).
    pub thresholds: Vec<Option<Q23>>,
    /// The most failures k such that every pattern of at most k failed rotors
    /// is compensable with the model's own motors; `None`: it cannot hover.
    pub survives: Option<usize>,
}

impl FailureAnalysis {
    /// The survival thresholds and the depth survived at the model's motors.
    /// Monotone in k: a superset of a non-compensable pattern is non-compensable,
    /// and every threshold is a maximum over more patterns.
    pub fn survival(&self) -> Survival {
        let mut thresholds: Vec<Option<Q23>> = Vec::new();
        let mut worst: Option<Option<&Threshold>> = Some(None);
        let mut survives = None;
        let mut all_so_far = true;
        for k in 0..=self.max_failures {
            let of_k = || self.verdicts.iter().filter(move |v| v.pattern.len() == k);
            // Outer None: some pattern never; inner None: no constraint yet (0).
            worst = of_k().fold(worst, |acc, v| match (acc, &v.min_thrust_to_weight) {
                (Some(a), Some(t)) if v.compensable_unlimited => Some(match a {
                    Some(a) if a.cmp_exact(t) != Ordering::Less => Some(a),
                    _ => Some(t),
                }),
                _ => None,
            });
            thresholds.push(worst.map(|t| t.map_or_else(Q23::zero, Threshold::value)));
            all_so_far &= of_k().all(|v| v.compensable);
            if all_so_far {
                survives = Some(k);
            }
        }
        Survival {
            thresholds,
            survives,
        }
    }
}

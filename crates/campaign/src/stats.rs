//! The statistics of a campaign's flown runs, grouped by the exact verdict for
//! the plant each run flew (not by how the sampler drew it), and binned by that
//! verdict's margin s*.
//!
//! The scalar error of a run is the largest output error, as in summary.json:
//! final = max_i max |e_i| over the acceptance window, RMS = max_i RMS(e_i),
//! e = y − y_m; an unbounded run has no final error (null, read as ∞).

use rotorproof_sim::Metrics;
use schemars::JsonSchema;
use serde::Serialize;

/// At most this many runs are listed as worst by final-error ratio, per group.
pub const WORST_BY_RATIO: usize = 3;
/// At most this many runs whose adaptive run was unbounded are listed, per group.
pub const MAX_UNBOUNDED_LISTED: usize = 100;

/// The scalar errors of one flown run (null where not finite).
#[derive(Clone, Debug, PartialEq, Serialize, serde::Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Errors {
    pub bounded: bool,
    /// max over outputs of the final |e_i| (m or rad); null when unbounded.
    pub final_error: Option<f64>,
    /// max over outputs of RMS(e_i) over the run.
    pub rms_error: Option<f64>,
}

fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

impl Errors {
    pub fn of(m: &Metrics) -> Errors {
        let max = |v: &[f64; 4]| v.iter().copied().fold(0.0, f64::max);
        let final_error = if m.bounded {
            finite(max(&m.final_error))
        } else {
            None
        };
        Errors {
            bounded: m.bounded,
            final_error,
            rms_error: finite(max(&m.rms_error)),
        }
    }
}

/// One flown run as the statistics see it.
#[derive(Clone, Debug, PartialEq)]
pub struct RunResult {
    pub index: usize,
    pub seed: u64,
    /// The sampler drew it as a control (a non-compensable failed set).
    pub control: bool,
    /// The exact verdict for the plant the adaptive run flew.
    pub compensable: bool,
    /// That verdict's s*, the least scale of the working rotors' ranges at
    /// which it is compensable (compensable iff s* < 1); `None`: no scale suffices.
    pub min_scale: Option<f64>,
    /// Some rotor failed during the run.
    pub failed: bool,
    /// The adaptive run met the acceptance (bounded, final |e_i| within the bounds).
    pub accepted: bool,
    pub adaptive: Errors,
    pub baseline: Errors,
    /// The frozen baseline re-allocated after a detected failure (PX4's way).
    pub flight_stack: Errors,
}

/// a/b for finite a, b with b > 0; 1 when both are 0; else none (undefined).
pub fn ratio(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (Some(a), Some(b)) if b > 0.0 => Some(a / b),
        (Some(a), Some(b)) if a == 0.0 && b == 0.0 => Some(1.0),
        _ => None,
    }
}

impl RunResult {
    pub fn final_ratio(&self) -> Option<f64> {
        ratio(self.adaptive.final_error, self.baseline.final_error)
    }

    pub fn rms_ratio(&self) -> Option<f64> {
        ratio(self.adaptive.rms_error, self.baseline.rms_error)
    }

    /// The adaptive final error is below the baseline's (an unbounded run's counts as ∞).
    pub fn adaptive_better(&self) -> bool {
        let inf = |e: Option<f64>| e.unwrap_or(f64::INFINITY);
        inf(self.adaptive.final_error) < inf(self.baseline.final_error)
    }
}

/// The histogram's inner edges; the bins are [0, e_0), [e_0, e_1), …, [e_last, ∞).
pub fn histogram_edges() -> &'static [f64] {
    &[
        0.01, 0.03, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 1.0, 1.1, 1.5, 2.0, 3.0, 10.0,
    ]
}

/// One histogram bin [lo, hi) (lo null: 0; hi null: ∞).
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct Bin {
    pub lo: Option<f64>,
    pub hi: Option<f64>,
    pub count: usize,
}

/// A ratio's distribution over the runs where it is defined.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct Distribution {
    /// Runs with a defined ratio.
    pub count: usize,
    /// Runs without one (a run unbounded, or a zero baseline error under a nonzero one).
    pub excluded: usize,
    pub min: Option<f64>,
    pub p10: Option<f64>,
    pub median: Option<f64>,
    pub p90: Option<f64>,
    pub max: Option<f64>,
    pub histogram: Vec<Bin>,
}

/// The nearest-rank q-quantile of sorted values: the ⌈q·n⌉-th smallest (the smallest for q = 0).
pub fn quantile(sorted: &[f64], q: f64) -> Option<f64> {
    let n = sorted.len();
    if n == 0 {
        return None;
    }
    let rank = (q * n as f64).ceil() as usize;
    Some(sorted[rank.clamp(1, n) - 1])
}

impl Distribution {
    fn of(values: impl Iterator<Item = Option<f64>>) -> Distribution {
        let mut excluded = 0;
        let mut v: Vec<f64> = values
            .filter_map(|x| {
                excluded += usize::from(x.is_none());
                x
            })
            .collect();
        v.sort_by(f64::total_cmp);
        let edges = histogram_edges();
        let mut histogram: Vec<Bin> = (0..=edges.len())
            .map(|i| Bin {
                lo: i.checked_sub(1).map(|j| edges[j]),
                hi: edges.get(i).copied(),
                count: 0,
            })
            .collect();
        for x in &v {
            histogram[edges.partition_point(|e| e <= x)].count += 1;
        }
        Distribution {
            count: v.len(),
            excluded,
            min: v.first().copied(),
            p10: quantile(&v, 0.1),
            median: quantile(&v, 0.5),
            p90: quantile(&v, 0.9),
            max: v.last().copied(),
            histogram,
        }
    }
}

/// Why a run is listed among the worst.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum WorstReason {
    /// Its adaptive run left the state bound.
    Unbounded,
    /// One of the largest adaptive/baseline final-error ratios.
    Ratio,
}

/// A worst run, with what it takes to fly it again.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct Worst {
    pub index: usize,
    pub seed: u64,
    pub reason: WorstReason,
    pub final_ratio: Option<f64>,
    pub adaptive_final_error: Option<f64>,
    pub baseline_final_error: Option<f64>,
}

/// The statistics of one group of runs (fractions null when the group is empty).
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct Group {
    pub runs: usize,
    /// Runs whose adaptive run stayed bounded, and their fraction.
    pub bounded: usize,
    pub bounded_fraction: Option<f64>,
    /// Runs whose baseline run stayed bounded.
    pub baseline_bounded: usize,
    /// Runs whose flight-stack run stayed bounded, and their fraction.
    pub flight_stack_bounded: usize,
    pub flight_stack_bounded_fraction: Option<f64>,
    /// Runs whose adaptive run met the acceptance, and their fraction.
    pub accepted: usize,
    pub accepted_fraction: Option<f64>,
    /// Runs where the adaptive final error is below the baseline's, and their fraction.
    pub adaptive_better: usize,
    pub adaptive_better_fraction: Option<f64>,
    /// Runs in which a rotor failed, and among them those where the adaptive
    /// final error is below the baseline's.
    pub with_failure: usize,
    pub adaptive_better_with_failure: usize,
    pub adaptive_better_with_failure_fraction: Option<f64>,
    /// Runs the sampler drew as controls (its label from the failed set alone).
    pub sampled_as_control: usize,
    /// adaptive/baseline of the final and of the RMS scalar error.
    pub final_ratio: Distribution,
    pub rms_ratio: Distribution,
    /// The unbounded runs (by index, at most `MAX_UNBOUNDED_LISTED`), then the
    /// largest final ratios (at most `WORST_BY_RATIO`, largest first).
    pub worst: Vec<Worst>,
}

fn fraction(k: usize, n: usize) -> Option<f64> {
    (n > 0).then(|| k as f64 / n as f64)
}

fn worst(runs: &[&RunResult]) -> Vec<Worst> {
    let entry = |r: &RunResult, reason| Worst {
        index: r.index,
        seed: r.seed,
        reason,
        final_ratio: r.final_ratio(),
        adaptive_final_error: r.adaptive.final_error,
        baseline_final_error: r.baseline.final_error,
    };
    let mut out: Vec<Worst> = runs
        .iter()
        .filter(|r| !r.adaptive.bounded)
        .take(MAX_UNBOUNDED_LISTED)
        .map(|r| entry(r, WorstReason::Unbounded))
        .collect();
    let mut by_ratio: Vec<(f64, &RunResult)> = runs
        .iter()
        .filter_map(|r| r.final_ratio().map(|x| (x, *r)))
        .collect();
    // Largest first; equal ratios by index, so the list does not depend on anything else.
    by_ratio.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.index.cmp(&b.1.index)));
    out.extend(
        by_ratio
            .iter()
            .take(WORST_BY_RATIO)
            .map(|(_, r)| entry(r, WorstReason::Ratio)),
    );
    out
}

fn group(runs: &[&RunResult]) -> Group {
    let n = runs.len();
    let count = |f: &dyn Fn(&RunResult) -> bool| runs.iter().filter(|r| f(r)).count();
    let bounded = count(&|r| r.adaptive.bounded);
    let accepted = count(&|r| r.accepted);
    let better = count(&|r| r.adaptive_better());
    let with_failure = count(&|r| r.failed);
    let better_failed = count(&|r| r.failed && r.adaptive_better());
    Group {
        runs: n,
        bounded,
        bounded_fraction: fraction(bounded, n),
        baseline_bounded: count(&|r| r.baseline.bounded),
        flight_stack_bounded: count(&|r| r.flight_stack.bounded),
        flight_stack_bounded_fraction: fraction(count(&|r| r.flight_stack.bounded), n),
        accepted,
        accepted_fraction: fraction(accepted, n),
        adaptive_better: better,
        adaptive_better_fraction: fraction(better, n),
        with_failure,
        adaptive_better_with_failure: better_failed,
        adaptive_better_with_failure_fraction: fraction(better_failed, with_failure),
        sampled_as_control: count(&|r| r.control),
        final_ratio: Distribution::of(runs.iter().map(|r| r.final_ratio())),
        rms_ratio: Distribution::of(runs.iter().map(|r| r.rms_ratio())),
        worst: worst(runs),
    }
}

/// The inner edges of the margin bins on s*: [0, e_0), …, [e_last, ∞), then
/// the runs with no s* at all.
pub fn margin_edges() -> &'static [f64] {
    &[0.5, 0.7, 0.8, 0.9, 0.95, 1.0, 1.05, 1.2]
}

/// The runs whose verdict has s* in [lo, hi) (both null: no s*, no scale suffices).
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct MarginBin {
    pub lo: Option<f64>,
    pub hi: Option<f64>,
    pub runs: usize,
    pub bounded: usize,
    pub bounded_fraction: Option<f64>,
    pub baseline_bounded: usize,
    pub flight_stack_bounded: usize,
    pub accepted: usize,
    pub accepted_fraction: Option<f64>,
}

fn margin_bins(runs: &[RunResult]) -> Vec<MarginBin> {
    let edges = margin_edges();
    let bin_of = |r: &RunResult| r.min_scale.map(|s| edges.partition_point(|e| *e <= s));
    let mut bins: Vec<(Option<usize>, Vec<&RunResult>)> =
        (0..=edges.len()).map(|i| (Some(i), Vec::new())).collect();
    bins.push((None, Vec::new()));
    for r in runs {
        let k = bin_of(r).unwrap_or(edges.len() + 1);
        bins[k].1.push(r);
    }
    bins.into_iter()
        .map(|(i, rs)| {
            let n = rs.len();
            let count = |f: &dyn Fn(&RunResult) -> bool| rs.iter().filter(|r| f(r)).count();
            let (bounded, accepted) = (count(&|r| r.adaptive.bounded), count(&|r| r.accepted));
            MarginBin {
                lo: i
                    .and_then(|i| i.checked_sub(1).map(|j| edges[j]))
                    .or(i.map(|_| 0.0)),
                hi: i.and_then(|i| edges.get(i).copied()),
                runs: n,
                bounded,
                bounded_fraction: fraction(bounded, n),
                baseline_bounded: count(&|r| r.baseline.bounded),
                flight_stack_bounded: count(&|r| r.flight_stack.bounded),
                accepted,
                accepted_fraction: fraction(accepted, n),
            }
        })
        .collect()
}

/// The statistics of the runs the exact per-run verdict calls compensable and
/// of the others, and every run binned by its margin.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct Statistics {
    pub compensable: Group,
    pub not_compensable: Group,
    pub by_margin: Vec<MarginBin>,
}

/// The statistics of `runs` (in run order).
pub fn statistics(runs: &[RunResult]) -> Statistics {
    let of = |compensable: bool| -> Vec<&RunResult> {
        runs.iter()
            .filter(|r| r.compensable == compensable)
            .collect()
    };
    Statistics {
        compensable: group(&of(true)),
        not_compensable: group(&of(false)),
        by_margin: margin_bins(runs),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(index: usize, a: Option<f64>, b: Option<f64>) -> RunResult {
        let e = |x: Option<f64>| Errors {
            bounded: x.is_some(),
            final_error: x,
            rms_error: Some(x.unwrap_or(5.0)),
        };
        RunResult {
            index,
            seed: index as u64 * 7,
            control: false,
            compensable: true,
            min_scale: Some(0.1 * index as f64),
            failed: index % 2 == 1,
            accepted: a.is_some_and(|a| a < 0.2),
            adaptive: e(a),
            baseline: e(b),
            flight_stack: e(b),
        }
    }

    #[test]
    fn quantiles_are_nearest_rank() {
        let v: Vec<f64> = (1..=10).map(f64::from).collect();
        assert_eq!(quantile(&v, 0.0), Some(1.0));
        assert_eq!(quantile(&v, 0.1), Some(1.0));
        assert_eq!(quantile(&v, 0.5), Some(5.0));
        assert_eq!(quantile(&v, 0.9), Some(9.0));
        assert_eq!(quantile(&v, 1.0), Some(10.0));
        assert_eq!(quantile(&[3.0], 0.9), Some(3.0));
        assert_eq!(quantile(&[], 0.5), None);
    }

    #[test]
    fn ratios_fractions_histogram_and_worst_runs() {
        let runs = [
            run(0, Some(0.1), Some(0.2)),
            run(1, Some(0.4), Some(0.2)),
            run(2, None, Some(0.1)),
            run(3, Some(0.0), Some(0.0)),
            run(4, Some(0.05), None),
            run(5, Some(0.2), Some(0.0)),
        ];
        let s = statistics(&runs);
        let g = &s.compensable;
        assert_eq!((g.runs, g.bounded, g.baseline_bounded), (6, 5, 5));
        assert_eq!((g.accepted, g.adaptive_better), (3, 2));
        assert_eq!(g.bounded_fraction, Some(5.0 / 6.0));
        assert_eq!(s.not_compensable.runs, 0);
        assert_eq!(s.not_compensable.bounded_fraction, None);
        // Runs 1, 3, 5 failed a rotor; of them run 1 (0.4 > 0.2) and run 3 (0 = 0) are not better.
        assert_eq!((g.with_failure, g.adaptive_better_with_failure), (3, 0));
        // s* = 0, 0.1, …, 0.5: five runs below 0.5, run 5 in [0.5, 0.7).
        let m = &s.by_margin;
        assert_eq!(m.len(), margin_edges().len() + 2);
        assert_eq!(
            (m[0].lo, m[0].hi, m[0].runs, m[0].bounded),
            (Some(0.0), Some(0.5), 5, 4)
        );
        assert_eq!((m[1].lo, m[1].hi, m[1].runs), (Some(0.5), Some(0.7), 1));
        assert_eq!(m.iter().map(|b| b.runs).sum::<usize>(), 6);
        let f = &g.final_ratio;
        // Defined: 0.5 (run 0), 2 (run 1), 1 (run 3); undefined: runs 2, 4, 5.
        assert_eq!((f.count, f.excluded), (3, 3));
        assert_eq!((f.min, f.median, f.max), (Some(0.5), Some(1.0), Some(2.0)));
        let counts: Vec<usize> = f.histogram.iter().map(|b| b.count).collect();
        assert_eq!(counts.iter().sum::<usize>(), 3);
        let bin = |x: f64| {
            f.histogram
                .iter()
                .position(|b| b.lo.is_none_or(|lo| lo <= x) && b.hi.is_none_or(|hi| x < hi))
                .unwrap()
        };
        for x in [0.5, 1.0, 2.0] {
            assert!(f.histogram[bin(x)].count >= 1, "{x}");
        }
        let w: Vec<(usize, WorstReason)> = g.worst.iter().map(|w| (w.index, w.reason)).collect();
        assert_eq!(
            w,
            vec![
                (2, WorstReason::Unbounded),
                (1, WorstReason::Ratio),
                (3, WorstReason::Ratio),
                (0, WorstReason::Ratio)
            ]
        );
    }
}

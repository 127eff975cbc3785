//! Spin arrangements: every assignment of spins P/N to a frame's rotors, reduced
//! by the frame's symmetry group, each representative decided exactly with
//! [`rotorproof_failures::analyze`] and ranked — "of all the ways to assign
//! spins to my arms, which survives the most failures at the smallest
//! thrust-to-weight?" ([`search`]).
//!
//! A spin string is a key `u32`: bit n−1−i is rotor i+1, 1 for P, so the
//! numeric order of keys is the lexicographic order of the strings (N < P).
//! A [`Group`] acts on strings; a class's representative is the least string
//! of its orbit. The group is made only of maps that carry every failure
//! pattern σ of one string to a pattern of the image string with the same
//! verdict and the same threshold, by these one-line arguments (the hover
//! wrench is w = (m·g, 0, 0, 0) in the rows (F_z, T_x, T_y, T_z); a linear map
//! L of wrench space with L(w) = w carries the attainable set of the working
//! rotors onto that of the image, so "w strictly inside" and the least scale
//! s* are the same on both sides; L is block-orthogonal, so the ACAI too):
//! - global spin flip (every untilted frame, any geometry and motors): P ↔ N
//!   negates every rotor's yaw entry c_m·(∓1) and nothing else, so L = diag(1,
//!   1, 1, −1) (T_z → −T_z), which fixes w. A tilted rotor's T_z entry also
//!   holds (r × n)_z, which the flip keeps, so a tilted frame gets no flip.
//! - cyclic relabelling (a regular n-gon frame numbered around the circle with
//!   identical motors, the built-in families): the string shifted by r is the
//!   frame rotated by −r·360°/n with rotor i+r renamed i; a rotation about z_B
//!   keeps F_z and T_z and acts orthogonally on (T_x, T_y), fixing w.
//! - reversal of the numbering (same frames): rotor i ↔ rotor 2−i (mod n) is
//!   the reflection of the positions in the vertical plane through rotor 1;
//!   it acts on (T_x, T_y) by an orthogonal map of determinant −1 (T_x or T_y
//!   changes sign) and keeps the spins' yaw entries, fixing w. Composed with
//!   the flip it is the physical mirror image of the aircraft.
//!
//! So a regular frame has the group D_n × {1, flip} of order 4n; a model file
//! with explicit geometry gets only the flip (untilted) or nothing (tilted):
//! no symmetry of explicit positions is detected. Metrics per class at depth K:
//! compensable counts c_0..c_K at the frame's motors (unlimited thrust when it
//! has none), the survival thresholds t_0..t_K of
//! [`FailureAnalysis::survival`](rotorproof_failures::FailureAnalysis::survival)
//! (`None` = ∞, never), the depth survived, and the least ACAI over single
//! failures (display only). The Pareto front maximises every c_k and minimises
//! every t_k, compared exactly in Q(√2,√3).
//!
//! Invariants: every verdict, count and threshold is the exact analysis of the
//! representative's own airframe; the order of the ranked classes is
//! deterministic ([`rank`]). This crate deliberately knows nothing of model
//! files, the command line or printing, and it does not detect symmetries of
//! explicit geometry.

use rotorproof_airframe::{Airframe, Spin};
use rotorproof_failures::{AnalysisError, analyze};
use rotorproof_field::Q23;
use std::cmp::Ordering;

/// The most rotors a search enumerates (2^16 strings).
pub const MAX_SEARCH_ROTORS: usize = 16;

/// The letters of key `key` for `n` rotors, rotor 1 first.
pub fn spins_text(n: usize, key: u32) -> String {
    (0..n)
        .map(|i| {
            if key >> (n - 1 - i) & 1 == 1 {
                'P'
            } else {
                'N'
            }
        })
        .collect()
}

/// The key of a string of N/P letters (`None` for any other letter or more
/// than 32 letters).
pub fn spins_key(letters: &str) -> Option<u32> {
    if letters.len() > 32 {
        return None;
    }
    letters.chars().try_fold(0u32, |k, c| match c {
        'N' => Some(k << 1),
        'P' => Some(k << 1 | 1),
        _ => None,
    })
}

/// One element: rotor i of the image has the spin of rotor σ(i) of the
/// original, σ(i) = (±i + shift) mod n (− when `reverse`), then every spin
/// flipped when `flip`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Element {
    pub shift: usize,
    pub reverse: bool,
    pub flip: bool,
}

/// A group of maps on the spin strings of `n` rotors.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Group {
    pub n: usize,
    pub elements: Vec<Element>,
    /// What generates it, for the report ("spin flip", "rotation", "reversal").
    pub generators: Vec<&'static str>,
}

impl Group {
    fn build(n: usize, rotations: bool, reversal: bool, flip: bool) -> Group {
        let mut elements = Vec::new();
        for shift in 0..if rotations { n } else { 1 } {
            for reverse in [false, true] {
                for f in [false, true] {
                    if (reverse && !reversal) || (f && !flip) {
                        continue;
                    }
                    elements.push(Element {
                        shift,
                        reverse,
                        flip: f,
                    });
                }
            }
        }
        let generators = [
            (flip, "spin flip"),
            (rotations, "rotation"),
            (reversal, "reversal"),
        ]
        .into_iter()
        .filter_map(|(on, name)| on.then_some(name))
        .collect();
        Group {
            n,
            elements,
            generators,
        }
    }

    /// Only the identity.
    pub fn trivial(n: usize) -> Group {
        Group::build(n, false, false, false)
    }

    /// The global spin flip (any untilted frame).
    pub fn flip_only(n: usize) -> Group {
        Group::build(n, false, false, true)
    }

    /// D_n × {1, flip}: a regular n-gon numbered around the circle.
    pub fn regular(n: usize) -> Group {
        Group::build(n, true, true, true)
    }

    /// The group's order (its elements act faithfully for n ≥ 3).
    pub fn order(&self) -> usize {
        self.elements.len()
    }

    /// The image of `key` under `g`.
    pub fn apply(&self, g: Element, key: u32) -> u32 {
        let n = self.n;
        let bit = |i: usize| key >> (n - 1 - i) & 1;
        let mut out = 0u32;
        for i in 0..n {
            let from = if g.reverse { (n - i) % n } else { i };
            let b = bit((from + g.shift) % n) ^ u32::from(g.flip);
            out |= b << (n - 1 - i);
        }
        out
    }

    /// The distinct images of `key`, sorted (the least is the representative).
    pub fn orbit(&self, key: u32) -> Vec<u32> {
        let mut o: Vec<u32> = self.elements.iter().map(|&g| self.apply(g, key)).collect();
        o.sort_unstable();
        o.dedup();
        o
    }
}

/// A class: its representative (least string of the orbit) and the orbit's size.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Orbit {
    pub representative: u32,
    pub size: usize,
}

/// Every class of the 2^n strings, in increasing order of representatives.
pub fn classes(group: &Group) -> Vec<Orbit> {
    let n = group.n;
    assert!(n <= MAX_SEARCH_ROTORS, "search over at most 16 rotors");
    (0..1u32 << n)
        .filter_map(|key| {
            let orbit = group.orbit(key);
            (orbit[0] == key).then_some(Orbit {
                representative: key,
                size: orbit.len(),
            })
        })
        .collect()
}

/// `template` with the spins of `key` (rotor 1 first); everything else kept.
pub fn with_spins(template: &Airframe, key: u32) -> Airframe {
    let n = template.rotor_count();
    let mut a = template.clone();
    for (i, r) in a.rotors.iter_mut().enumerate() {
        r.spin = if key >> (n - 1 - i) & 1 == 1 {
            Spin::P
        } else {
            Spin::N
        };
    }
    a.resolved_from = None;
    a
}

/// What a designer compares, for one arrangement at depth K.
#[derive(Clone, Debug, PartialEq)]
pub struct Metrics {
    /// Entry k (0..=K): [compensable, total] patterns of k failed rotors at the
    /// frame's motors (unlimited thrust when it has none).
    pub counts: Vec<[usize; 2]>,
    /// Entry k: the least n·max f_max/(m·g) above which every pattern of at
    /// most k failed rotors is compensable; `None`: never (∞).
    pub thresholds: Vec<Option<Q23>>,
    /// The most k survived at the frame's motors; `None`: cannot hover.
    pub survives: Option<usize>,
    /// The least ACAI over single failures (display only); `None` when K = 0.
    pub min_acai_single: Option<f64>,
}

/// The exact metrics of one airframe at depth `max_failures`.
pub fn evaluate(a: &Airframe, max_failures: usize) -> Result<Metrics, AnalysisError> {
    let analysis = analyze(a, max_failures)?;
    let survival = analysis.survival();
    let counts = analysis.tallies();
    let min_acai_single = analysis
        .verdicts
        .iter()
        .filter(|v| v.pattern.len() == 1)
        .map(|v| v.acai)
        .reduce(f64::min);
    Ok(Metrics {
        counts,
        thresholds: survival.thresholds,
        survives: survival.survives,
        min_acai_single,
    })
}

/// Threshold order: a smaller threshold is better, `None` (∞) worst.
fn cmp_threshold(a: &Option<Q23>, b: &Option<Q23>) -> Ordering {
    match (a, b) {
        (Some(x), Some(y)) => x.cmp(y),
        (Some(_), None) => Ordering::Less,
        (None, Some(_)) => Ordering::Greater,
        (None, None) => Ordering::Equal,
    }
}

/// Whether `a` Pareto-dominates `b`: every c_k at least b's, every t_k at
/// most b's, and one of them strictly.
pub fn dominates(a: &Metrics, b: &Metrics) -> bool {
    let counts = a.counts.iter().zip(&b.counts).map(|(x, y)| y[0].cmp(&x[0]));
    let thresholds = a
        .thresholds
        .iter()
        .zip(&b.thresholds)
        .map(|(x, y)| cmp_threshold(x, y));
    // Each entry: Less = a better, Greater = a worse.
    let mut strictly = false;
    for o in counts.chain(thresholds) {
        match o {
            Ordering::Greater => return false,
            Ordering::Less => strictly = true,
            Ordering::Equal => {}
        }
    }
    strictly
}

/// A decided class.
#[derive(Clone, Debug, PartialEq)]
pub struct Class {
    pub spins: String,
    pub orbit: Orbit,
    pub metrics: Metrics,
    /// No other class dominates it.
    pub front: bool,
}

/// The ranking: deeper survival first (`None` last); then the thresholds from
/// the deepest k down, smaller first (∞ last); then the counts from the
/// deepest k down, larger first; then the string. A class that dominates
/// another ranks before it.
pub fn rank(a: &Class, b: &Class) -> Ordering {
    let depth = |c: &Class| c.metrics.survives.map_or(0, |k| k + 1);
    depth(b)
        .cmp(&depth(a))
        .then_with(|| {
            a.metrics
                .thresholds
                .iter()
                .rev()
                .zip(b.metrics.thresholds.iter().rev())
                .map(|(x, y)| cmp_threshold(x, y))
                .find(|o| o.is_ne())
                .unwrap_or(Ordering::Equal)
        })
        .then_with(|| {
            let rev =
                |c: &Class| -> Vec<usize> { c.metrics.counts.iter().rev().map(|x| x[0]).collect() };
            rev(b).cmp(&rev(a))
        })
        .then_with(|| a.spins.cmp(&b.spins))
}

/// Decides every class (calling `tick` after each), marks the front, and
/// returns the classes ranked by [`rank`].
pub fn decide(
    template: &Airframe,
    orbits: &[Orbit],
    max_failures: usize,
    tick: &mut dyn FnMut(),
) -> Result<Vec<Class>, AnalysisError> {
    let n = template.rotor_count();
    let mut out = Vec::with_capacity(orbits.len());
    for &orbit in orbits {
        let a = with_spins(template, orbit.representative);
        out.push(Class {
            spins: spins_text(n, orbit.representative),
            orbit,
            metrics: evaluate(&a, max_failures)?,
            front: false,
        });
        tick();
    }
    let front: Vec<bool> = out
        .iter()
        .map(|c| !out.iter().any(|d| dominates(&d.metrics, &c.metrics)))
        .collect();
    for (c, f) in out.iter_mut().zip(front) {
        c.front = f;
    }
    out.sort_by(rank);
    Ok(out)
}

/// A finished search.
#[derive(Clone, Debug, PartialEq)]
pub struct Search {
    pub group: Group,
    /// 2^n.
    pub strings: u64,
    /// Every class, ranked.
    pub classes: Vec<Class>,
}

impl Search {
    /// The Pareto front, in rank order.
    pub fn front(&self) -> impl Iterator<Item = &Class> {
        self.classes.iter().filter(|c| c.front)
    }
}

/// Every spin arrangement of `template`'s geometry and motors up to `group`,
/// decided to depth `max_failures` and ranked.
pub fn search(
    template: &Airframe,
    group: &Group,
    max_failures: usize,
) -> Result<Search, AnalysisError> {
    let n = template.rotor_count();
    if n > MAX_SEARCH_ROTORS || group.n != n {
        return Err(AnalysisError(format!(
            "search: {n} rotors (at most {MAX_SEARCH_ROTORS}, group of {} rotors)",
            group.n
        )));
    }
    let orbits = classes(group);
    Ok(Search {
        group: group.clone(),
        strings: 1u64 << n,
        classes: decide(template, &orbits, max_failures, &mut || {})?,
    })
}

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
//! - a map of the plane (explicit untilted geometry, [`symmetry_group`]): let M
//!   be a rotation by k·15° or a reflection across a line at angle α with 2α a
//!   multiple of 15° (matrix entries in Q(√2,√3)), and π a permutation of the
//!   rotors with p_π(i) = M·p_i exactly and rotor π(i) having rotor i's c_m,
//!   f_max, f_min and thrust direction. The image string gives rotor i the
//!   spin of rotor π(i). An untilted rotor's column is (1, y, −x, κ·c_m):
//!   (y, −x) = J·p with J the rotation by −90°, so the column of rotor π(i) in
//!   the original is L = diag(1, J·M·J⁻¹, 1) applied to the column of rotor i
//!   in the image; J·M·J⁻¹ is orthogonal, L fixes w, and a pattern σ of the
//!   image corresponds to π(σ) of the original with the same motors. The
//!   height z does not enter an untilted column, so M = 1 with π swapping
//!   rotors at one (x, y) with equal motors (coaxial pairs) is one too.
//!
//! So a regular frame has the group D_n × {1, flip} of order 4n; a model file
//! with explicit geometry gets the group [`symmetry_group`] finds exactly: the
//! flip, the maps of the plane above that carry the rotor set onto itself
//! with equal motors, and the swaps of coincident rotors (a tilted frame:
//! nothing). A group is given by generators and acts on strings; orbits are
//! found by walking along the generators, so an order of thousands (a coaxial
//! octo: 2·16·2^8 = 8192) costs no more than its generators. Metrics per class at depth K:
//! compensable counts c_0..c_K at the frame's motors (unlimited thrust when it
//! has none), the survival thresholds t_0..t_K of
//! [`FailureAnalysis::survival`](rotorproof_failures::FailureAnalysis::survival)
//! (`None` = ∞, never), the depth survived, and the least ACAI over single
//! failures (display only). The Pareto front maximises every c_k and minimises
//! every t_k, compared exactly in Q(√2,√3); an [`Objective`] picks what the
//! ranking optimises (the front, the depth survived, one t_K or one c_K), ties
//! all kept.
//!
//! Invariants: every verdict, count and threshold is the exact analysis of the
//! representative's own airframe; the order of the ranked classes is
//! deterministic ([`rank`]), whatever the number of threads deciding them
//! (rayon, over the classes). This crate deliberately knows nothing of model
//! files, the command line or printing. Symmetries outside D_24 (a pentagon's
//! 72°, whose cosine is not in Q(√2,√3)) are not detected: the group found is
//! then smaller than the frame's, never wrong.

use rotorproof_airframe::{Airframe, Spin};
use rotorproof_failures::{
    AnalysisError, FailureAnalysis, Outputs, analyze, analyze_outputs, thrust_ranges, yaw_torque,
};
use rotorproof_field::{OrderedField, Q, Q23, trig};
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

/// One element: rotor i of the image has the spin of rotor `perm[i]` of the
/// original, then every spin flipped when `flip`.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Element {
    pub perm: Vec<usize>,
    pub flip: bool,
}

impl Element {
    /// The identity of `n` rotors.
    pub fn identity(n: usize) -> Element {
        Element {
            perm: (0..n).collect(),
            flip: false,
        }
    }

    /// `self` after `other`: the image under `other` of the image under `self`.
    pub fn then(&self, other: &Element) -> Element {
        Element {
            perm: other.perm.iter().map(|&j| self.perm[j]).collect(),
            flip: self.flip ^ other.flip,
        }
    }

    /// The image of `key` (`n` = the permutation's length).
    pub fn apply(&self, key: u32) -> u32 {
        let n = self.perm.len();
        let mut out = 0u32;
        for (i, &from) in self.perm.iter().enumerate() {
            let b = (key >> (n - 1 - from) & 1) ^ u32::from(self.flip);
            out |= b << (n - 1 - i);
        }
        out
    }
}

/// A group of maps on the spin strings of `n` rotors, given by generators.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Group {
    pub n: usize,
    /// The group is what these generate.
    pub generators: Vec<Element>,
    /// What generates it, for the report ("spin flip", "rotation", "reversal";
    /// for detected geometry "rotation by 90°", "reflection across 45°",
    /// "swap of coincident rotors").
    pub names: Vec<String>,
    /// The number of elements (each acts differently on the strings).
    pub order: u64,
}

impl Group {
    /// Only the identity.
    pub fn trivial(n: usize) -> Group {
        Group {
            n,
            generators: Vec::new(),
            names: Vec::new(),
            order: 1,
        }
    }

    fn flip(n: usize) -> Element {
        Element {
            perm: (0..n).collect(),
            flip: true,
        }
    }

    /// The global spin flip (any untilted frame).
    pub fn flip_only(n: usize) -> Group {
        Group {
            n,
            generators: vec![Group::flip(n)],
            names: vec!["spin flip".into()],
            order: 2,
        }
    }

    /// D_n × {1, flip}: a regular n-gon (n ≥ 3) numbered around the circle.
    /// Generators: the flip, the shift by one rotor (σ(i) = i + 1 mod n) and
    /// the reversal of the numbering (σ(i) = −i mod n).
    pub fn regular(n: usize) -> Group {
        let shift = Element {
            perm: (0..n).map(|i| (i + 1) % n).collect(),
            flip: false,
        };
        let reverse = Element {
            perm: (0..n).map(|i| (n - i) % n).collect(),
            flip: false,
        };
        Group {
            n,
            generators: vec![Group::flip(n), shift, reverse],
            names: vec!["spin flip".into(), "rotation".into(), "reversal".into()],
            order: 4 * n as u64,
        }
    }

    /// The group's order.
    pub fn order(&self) -> u64 {
        self.order
    }

    /// Every element (closure of the generators), sorted; `None` when the
    /// order exceeds `limit`.
    pub fn elements(&self, limit: u64) -> Option<Vec<Element>> {
        if self.order > limit {
            return None;
        }
        let mut seen = std::collections::BTreeSet::new();
        let mut todo = vec![Element::identity(self.n)];
        seen.insert(Element::identity(self.n));
        while let Some(e) = todo.pop() {
            for g in &self.generators {
                let h = e.then(g);
                if seen.insert(h.clone()) {
                    todo.push(h);
                }
            }
        }
        Some(seen.into_iter().collect())
    }

    /// The distinct images of `key`, sorted (the least is the representative).
    pub fn orbit(&self, key: u32) -> Vec<u32> {
        let mut seen = std::collections::BTreeSet::from([key]);
        let mut todo = vec![key];
        while let Some(k) = todo.pop() {
            for g in &self.generators {
                let h = g.apply(k);
                if seen.insert(h) {
                    todo.push(h);
                }
            }
        }
        seen.into_iter().collect()
    }
}

/// A rotor's motor and thrust direction, which a symmetry must keep.
fn motor_key(r: &rotorproof_airframe::Rotor) -> (Q, Option<Q>, Q, [Q23; 3]) {
    (
        r.c_m.clone(),
        r.f_max.clone(),
        r.f_min.clone(),
        r.thrust_dir.clone(),
    )
}

/// The symmetry group of an explicit frame, found exactly.
///
/// A tilted frame (some thrust direction off z_B) gets the trivial group.
/// Otherwise the group holds the global spin flip and every permutation π of
/// the rotors for which some map M of the plane — a rotation by k·15° or a
/// reflection across a line at angle α with 2α a multiple of 15°, matrices in
/// Q(√2,√3) — carries rotor i's position (x, y) exactly onto rotor π(i)'s,
/// with the same c_m, f_max, f_min and thrust direction (heights z do not
/// enter an untilted rotor's column (1, y, −x, ±c_m), so coincident rotors
/// with equal motors may be swapped). Generators: the flip, the smallest
/// rotation and one reflection that map the frame onto itself (each as one
/// compatible permutation), and the transpositions of coincident rotors.
pub fn symmetry_group(a: &Airframe) -> Group {
    let n = a.rotor_count();
    if a.is_tilted() {
        return Group::trivial(n);
    }
    let clusters = Clusters::of(a);
    let mut generators = vec![Group::flip(n)];
    let mut names = vec!["spin flip".to_string()];
    let mut images = std::collections::BTreeSet::new();
    let rotation = clusters.first_map(1..24, &mut images, |k| {
        let (c, s) = (trig::cos_15(k), trig::sin_15(k));
        [[c.clone(), -s.clone()], [s, c]]
    });
    images.insert((0..clusters.members.len()).collect());
    // Across the line at angle α = j·7.5°: [[cos 2α, sin 2α], [sin 2α, −cos 2α]].
    let reflection = clusters.first_map(0..24, &mut images, |j| {
        let (c, s) = (trig::cos_15(j), trig::sin_15(j));
        [[c.clone(), s.clone()], [s, -c]]
    });
    let mut add = |to: &[usize], name: String| {
        let e = clusters.element(to);
        if e != Element::identity(n) {
            generators.push(e);
            names.push(name);
        }
    };
    if let Some((k, to)) = &rotation {
        add(to, format!("rotation by {}", degrees(2 * k)));
    }
    if let Some((j, to)) = &reflection {
        add(to, format!("reflection across {}", degrees(*j)));
    }
    let (swaps, kernel) = clusters.swaps();
    if !swaps.is_empty() {
        names.push("swap of coincident rotors".into());
    }
    generators.extend(swaps);
    Group {
        n,
        generators,
        names,
        order: 2u64
            .saturating_mul(images.len() as u64)
            .saturating_mul(kernel),
    }
}

/// An angle of `half_steps` × 7.5° in degrees, one decimal when needed.
fn degrees(half_steps: i64) -> String {
    let tenths = half_steps * 75;
    if tenths % 10 == 0 {
        format!("{}°", tenths / 10)
    } else {
        format!("{}.{}°", tenths / 10, tenths % 10)
    }
}

/// The rotors of an untilted frame grouped by (x, y) and motor, members in
/// numbering order: what a map of the plane permutes.
struct Clusters<'a> {
    a: &'a Airframe,
    members: Vec<Vec<usize>>,
}

impl<'a> Clusters<'a> {
    fn of(a: &'a Airframe) -> Clusters<'a> {
        let mut members: Vec<Vec<usize>> = Vec::new();
        for (i, r) in a.rotors.iter().enumerate() {
            let same = members.iter().position(|c| {
                let s = &a.rotors[c[0]];
                s.x == r.x && s.y == r.y && motor_key(s) == motor_key(r)
            });
            match same {
                Some(c) => members[c].push(i),
                None => members.push(vec![i]),
            }
        }
        Clusters { a, members }
    }

    /// The cluster permutation a map induces, when it maps the frame onto itself.
    fn induced(&self, m: [[Q23; 2]; 2]) -> Option<Vec<usize>> {
        let rotors = &self.a.rotors;
        self.members
            .iter()
            .map(|c| {
                let r = &rotors[c[0]];
                let x = m[0][0].clone() * r.x.clone() + m[0][1].clone() * r.y.clone();
                let y = m[1][0].clone() * r.x.clone() + m[1][1].clone() * r.y.clone();
                self.members.iter().position(|d| {
                    let s = &rotors[d[0]];
                    d.len() == c.len() && s.x == x && s.y == y && motor_key(s) == motor_key(r)
                })
            })
            .collect()
    }

    /// Every cluster permutation the maps of `steps` induce goes into `images`;
    /// the first step that induces one, with it.
    fn first_map(
        &self,
        steps: std::ops::Range<i64>,
        images: &mut std::collections::BTreeSet<Vec<usize>>,
        map: impl Fn(i64) -> [[Q23; 2]; 2],
    ) -> Option<(i64, Vec<usize>)> {
        let mut first = None;
        for k in steps {
            if let Some(to) = self.induced(map(k)) {
                images.insert(to.clone());
                if first.is_none() {
                    first = Some((k, to));
                }
            }
        }
        first
    }

    /// The rotor permutation of a cluster permutation (members in order).
    fn element(&self, to: &[usize]) -> Element {
        let mut perm = vec![0; self.a.rotor_count()];
        for (c, members) in self.members.iter().enumerate() {
            for (k, &i) in members.iter().enumerate() {
                perm[i] = self.members[to[c]][k];
            }
        }
        Element { perm, flip: false }
    }

    /// The transpositions of neighbouring coincident rotors, and the order of
    /// the group they generate (Π |cluster|!).
    fn swaps(&self) -> (Vec<Element>, u64) {
        let n = self.a.rotor_count();
        let mut swaps = Vec::new();
        let mut kernel = 1u64;
        for c in &self.members {
            for w in c.windows(2) {
                let mut perm: Vec<usize> = (0..n).collect();
                perm.swap(w[0], w[1]);
                swaps.push(Element { perm, flip: false });
            }
            kernel = (1..=c.len() as u64).fold(kernel, |f, k| f.saturating_mul(k));
        }
        (swaps, kernel)
    }
}

/// A class: its representative (least string of the orbit) and the orbit's size.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Orbit {
    pub representative: u32,
    pub size: usize,
}

/// Every class of the 2^n strings, in increasing order of representatives
/// (each orbit found once, by a walk along the generators).
pub fn classes(group: &Group) -> Vec<Orbit> {
    let n = group.n;
    assert!(n <= MAX_SEARCH_ROTORS, "search over at most 16 rotors");
    let mut seen = vec![false; 1 << n];
    let mut out = Vec::new();
    let mut todo = Vec::new();
    for key in 0..1u32 << n {
        if seen[key as usize] {
            continue;
        }
        // Every smaller string is in an orbit already found: key is the least.
        seen[key as usize] = true;
        todo.push(key);
        let mut size = 0;
        while let Some(k) = todo.pop() {
            size += 1;
            for g in &group.generators {
                let h = g.apply(k);
                if !seen[h as usize] {
                    seen[h as usize] = true;
                    todo.push(h);
                }
            }
        }
        out.push(Orbit {
            representative: key,
            size,
        });
    }
    out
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
    /// `thresholds` with yaw given up, when asked for ([`evaluate_yaw_free`]).
    pub yaw_free_thresholds: Option<Vec<Option<Q23>>>,
    /// The largest least |T_z| at hover over the patterns of at most K failed
    /// rotors that hover yaw free at the frame's motors (0 when each holds
    /// T_z = 0), when asked for; `None` inside: no pattern hovers so.
    pub yaw_free_worst_torque: Option<Option<Q23>>,
}

/// The exact metrics of one airframe at depth `max_failures`, and with yaw
/// given up too. Untilted, the rows (F_z, T_x, T_y) do not depend on the
/// spins, so neither do those thresholds; the yaw torques held do.
pub fn evaluate_yaw_free(a: &Airframe, max_failures: usize) -> Result<Metrics, AnalysisError> {
    let analysis = analyze(a, max_failures)?;
    let mut m = metrics(&analysis);
    let free = analyze_outputs(a, max_failures, Outputs::YawFree)?;
    let ca = a.effectiveness();
    let w = a.hover_wrench();
    let ranges = thrust_ranges(a);
    let worst = free
        .verdicts
        .iter()
        .filter(|v| v.compensable)
        .filter_map(|v| yaw_torque(&ca, &analysis.table, &w, ranges.as_ref(), v.pattern))
        .map(|t| {
            let l = t.least();
            if l.is_negative() { -l } else { l }
        })
        .max();
    m.yaw_free_thresholds = Some(free.survival().thresholds);
    m.yaw_free_worst_torque = Some(worst);
    Ok(m)
}

/// The exact metrics of one airframe at depth `max_failures`.
pub fn evaluate(a: &Airframe, max_failures: usize) -> Result<Metrics, AnalysisError> {
    Ok(metrics(&analyze(a, max_failures)?))
}

/// The metrics of a four-output analysis.
fn metrics(analysis: &FailureAnalysis) -> Metrics {
    let survival = analysis.survival();
    let min_acai_single = analysis
        .verdicts
        .iter()
        .filter(|v| v.pattern.len() == 1)
        .map(|v| v.acai)
        .reduce(f64::min);
    Metrics {
        counts: analysis.tallies(),
        thresholds: survival.thresholds,
        survives: survival.survives,
        min_acai_single,
        yaw_free_thresholds: None,
        yaw_free_worst_torque: None,
    }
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

/// What the ranking optimises (`search --objective`); every comparison exact.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Objective {
    /// The Pareto front of every c_k and t_k (the default): the best classes
    /// are the undominated ones, in [`rank`] order.
    #[default]
    Front,
    /// The most failures survived at the motors, then the thresholds from the
    /// deepest k down (smaller first, ∞ last).
    Survive,
    /// The least thrust-to-weight t_K for any K failures.
    Threshold(usize),
    /// The most compensable patterns of exactly K failed rotors, c_K.
    Count(usize),
    /// The least thrust-to-weight for any K failures with yaw given up
    /// ((F_z, T_x, T_y) held, T_z free; the group's maps fix those rows and
    /// |T_z|), then the least spin: the smallest worst least |T_z| at hover.
    YawFree(usize),
}

impl Objective {
    /// The accepted spellings, for messages.
    pub const SYNTAX: &'static str = "front, survive, threshold:K, count:K or yaw-free:K";

    /// `front`, `survive`, `threshold:K`, `count:K` (K a whole number).
    pub fn parse(text: &str) -> Result<Objective, String> {
        let whole = |k: &str| {
            k.parse::<usize>()
                .ok()
                .filter(|_| k.bytes().all(|b| b.is_ascii_digit()))
        };
        match text.split_once(':') {
            None if text == "front" => Ok(Objective::Front),
            None if text == "survive" => Ok(Objective::Survive),
            Some(("threshold", k)) if whole(k).is_some() => {
                Ok(Objective::Threshold(whole(k).unwrap_or(0)))
            }
            Some(("count", k)) if whole(k).is_some() => Ok(Objective::Count(whole(k).unwrap_or(0))),
            Some(("yaw-free", k)) if whole(k).is_some() => {
                Ok(Objective::YawFree(whole(k).unwrap_or(0)))
            }
            _ => Err(format!(
                "{} is not one of {}",
                rotorproof_field::quote(text),
                Objective::SYNTAX
            )),
        }
    }

    /// The depth K the objective reads (`threshold:K`, `count:K`).
    pub fn depth(&self) -> Option<usize> {
        match self {
            Objective::Threshold(k) | Objective::Count(k) | Objective::YawFree(k) => Some(*k),
            _ => None,
        }
    }

    /// What it optimises, in words.
    pub fn describe(&self) -> String {
        match self {
            Objective::Front => "the Pareto front of the counts and thresholds".into(),
            Objective::Survive => {
                "the most failures survived, then the thresholds from the deepest k".into()
            }
            Objective::Threshold(k) => format!("the least T/W for any {k} failures"),
            Objective::Count(k) => format!("the most compensable patterns of {k} failures"),
            Objective::YawFree(k) => {
                format!("the least T/W for any {k} failures with yaw given up, then the least spin")
            }
        }
    }

    /// `a` against `b`: `Less` when `a` is better, `Equal` when they tie (for
    /// [`Objective::Front`] the order of [`rank`] without the string).
    pub fn compare(&self, a: &Metrics, b: &Metrics) -> Ordering {
        match self {
            Objective::Front => rank_metrics(a, b),
            Objective::Survive => {
                let depth = |m: &Metrics| m.survives.map_or(0, |k| k + 1);
                depth(b).cmp(&depth(a)).then_with(|| deepest_first(a, b))
            }
            Objective::Threshold(k) => cmp_threshold(&a.thresholds[*k], &b.thresholds[*k]),
            Objective::Count(k) => b.counts[*k][0].cmp(&a.counts[*k][0]),
            Objective::YawFree(k) => {
                let t = |m: &Metrics| m.yaw_free_thresholds.as_ref().and_then(|t| t[*k].clone());
                let spin = |m: &Metrics| m.yaw_free_worst_torque.clone().flatten();
                cmp_threshold(&t(a), &t(b)).then_with(|| cmp_threshold(&spin(a), &spin(b)))
            }
        }
    }
}

impl std::fmt::Display for Objective {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Objective::Front => write!(f, "front"),
            Objective::Survive => write!(f, "survive"),
            Objective::Threshold(k) => write!(f, "threshold:{k}"),
            Objective::Count(k) => write!(f, "count:{k}"),
            Objective::YawFree(k) => write!(f, "yaw-free:{k}"),
        }
    }
}

/// A decided class.
#[derive(Clone, Debug, PartialEq)]
pub struct Class {
    pub spins: String,
    pub orbit: Orbit,
    pub metrics: Metrics,
    /// No other class dominates it.
    pub front: bool,
    /// Best under the search's objective (ties all best); for
    /// [`Objective::Front`] the same as `front`.
    pub best: bool,
}

/// Thresholds from the deepest k down, smaller first (∞ last).
fn deepest_first(a: &Metrics, b: &Metrics) -> Ordering {
    a.thresholds
        .iter()
        .rev()
        .zip(b.thresholds.iter().rev())
        .map(|(x, y)| cmp_threshold(x, y))
        .find(|o| o.is_ne())
        .unwrap_or(Ordering::Equal)
}

/// [`rank`] without the string.
fn rank_metrics(a: &Metrics, b: &Metrics) -> Ordering {
    let depth = |m: &Metrics| m.survives.map_or(0, |k| k + 1);
    depth(b)
        .cmp(&depth(a))
        .then_with(|| deepest_first(a, b))
        .then_with(|| {
            let rev = |m: &Metrics| -> Vec<usize> { m.counts.iter().rev().map(|x| x[0]).collect() };
            rev(b).cmp(&rev(a))
        })
}

/// The ranking: deeper survival first (`None` last); then the thresholds from
/// the deepest k down, smaller first (∞ last); then the counts from the
/// deepest k down, larger first; then the string. A class that dominates
/// another ranks before it.
pub fn rank(a: &Class, b: &Class) -> Ordering {
    rank_metrics(&a.metrics, &b.metrics).then_with(|| a.spins.cmp(&b.spins))
}

/// Marks the Pareto front of classes sorted by [`rank`]: a dominated class has
/// an undominated dominator (dominance is a strict order), which ranks before
/// it, so each class is compared with the front found so far only.
fn mark_front(ranked: &mut [Class]) {
    let mut front: Vec<usize> = Vec::new();
    for i in 0..ranked.len() {
        let dominated = front
            .iter()
            .any(|&j| dominates(&ranked[j].metrics, &ranked[i].metrics));
        ranked[i].front = !dominated;
        if !dominated {
            front.push(i);
        }
    }
}

/// How many classes one parallel step decides between two calls of `tick`.
const CHUNK: usize = 16;

/// Decides every class (in parallel over the classes with rayon, in the
/// current pool; `tick(m)` after every m more are done), marks the front and
/// the best classes under `objective`, and returns the classes ranked: by
/// `objective` (ties by [`rank`]). The order does not depend on the threads.
pub fn decide(
    template: &Airframe,
    orbits: &[Orbit],
    max_failures: usize,
    objective: Objective,
    tick: &mut dyn FnMut(usize),
) -> Result<Vec<Class>, AnalysisError> {
    use rayon::prelude::*;
    if let Some(k) = objective.depth()
        && k > max_failures
    {
        return Err(AnalysisError(format!(
            "objective {objective} reads {k} failures, beyond the {max_failures} decided"
        )));
    }
    let n = template.rotor_count();
    let mut out = Vec::with_capacity(orbits.len());
    for chunk in orbits.chunks(CHUNK) {
        let decided: Vec<Class> = chunk
            .par_iter()
            .map(|&orbit| {
                let a = with_spins(template, orbit.representative);
                Ok(Class {
                    spins: spins_text(n, orbit.representative),
                    orbit,
                    metrics: if matches!(objective, Objective::YawFree(_)) {
                        evaluate_yaw_free(&a, max_failures)?
                    } else {
                        evaluate(&a, max_failures)?
                    },
                    front: false,
                    best: false,
                })
            })
            .collect::<Result<_, AnalysisError>>()?;
        out.extend(decided);
        tick(chunk.len());
    }
    out.sort_by(rank);
    mark_front(&mut out);
    if objective == Objective::Front {
        for c in &mut out {
            c.best = c.front;
        }
    } else {
        out.sort_by(|a, b| {
            objective
                .compare(&a.metrics, &b.metrics)
                .then_with(|| rank(a, b))
        });
        if let Some(first) = out.first().map(|c| c.metrics.clone()) {
            for c in &mut out {
                c.best = objective.compare(&c.metrics, &first).is_eq();
            }
        }
    }
    Ok(out)
}

/// A finished search.
#[derive(Clone, Debug, PartialEq)]
pub struct Search {
    pub group: Group,
    pub objective: Objective,
    /// 2^n.
    pub strings: u64,
    /// Every class, ranked by the objective.
    pub classes: Vec<Class>,
}

impl Search {
    /// The Pareto front, in rank order.
    pub fn front(&self) -> impl Iterator<Item = &Class> {
        self.classes.iter().filter(|c| c.front)
    }

    /// The best classes under the objective (every tie).
    pub fn best(&self) -> impl Iterator<Item = &Class> {
        self.classes.iter().filter(|c| c.best)
    }
}

/// Every spin arrangement of `template`'s geometry and motors up to `group`,
/// decided to depth `max_failures` and ranked by `objective`.
pub fn search(
    template: &Airframe,
    group: &Group,
    max_failures: usize,
    objective: Objective,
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
        objective,
        strings: 1u64 << n,
        classes: decide(template, &orbits, max_failures, objective, &mut |_| {})?,
    })
}

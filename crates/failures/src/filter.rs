//! The filtered versions of the two per-pattern computations that dominate the
//! analysis: the threshold s* (a maximum of ratios, printed exactly) and the
//! ACAI (a minimum of distances, printed as a double with an exact sign).
//!
//! Both first evaluate every facet in interval arithmetic
//! ([`rotorproof_field::Interval`], outward rounding). An interval that excludes
//! the competition (a ratio whose lower end exceeds every other upper end; a
//! distance whose sign is certain) settles the decision as exactly as the exact
//! code would; otherwise the facets still in contention are evaluated exactly in
//! Q(√2,√3). So which facet attains s* and the sign of the ACAI are exact, and
//! s* itself is always the exact ratio of the facet that attains it.

use crate::wrench_set::{Facet, FacetTable, Ranges, Ratio, exact_ratio, extents, signed_f64};
use rotorproof_field::{Field, Interval, Q, Q23, Sign};
use std::cmp::Ordering;
use std::ops::AddAssign;
use std::sync::Arc;

/// How the interval filter fared: decisions it settled, decisions it left to
/// exact arithmetic, and patterns decided by monotonicity. Summed over patterns.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FilterStats {
    /// Decisions (which facet attains the threshold; the sign of the ACAI)
    /// settled from intervals alone.
    pub filtered: u64,
    /// Decisions the intervals could not settle, made in exact arithmetic:
    /// one per facet beyond the first still in contention for the threshold
    /// (ties of symmetric frames are the usual cause), and one per ACAI whose
    /// interval contains 0 (the exactly-on-the-boundary cases among them).
    pub exact_fallbacks: u64,
    /// Patterns decided "not compensable at any motor size" because a subset
    /// of their failed rotors already is (the attainable set only shrinks when
    /// a rotor stops), without a cone or threshold computation.
    pub by_subset: u64,
}

impl AddAssign for FilterStats {
    fn add_assign(&mut self, o: FilterStats) {
        self.filtered += o.filtered;
        self.exact_fallbacks += o.exact_fallbacks;
        self.by_subset += o.by_subset;
    }
}

/// What [`Threshold::value_if_short`] divides out: ≈ 40 decimal digits.
const SHORT_BITS: u64 = 160;

/// A positive number kept as the fraction num/den (both parts positive) with
/// an enclosure: deciding and comparing it needs no division, and its
/// canonical value in Q(√2,√3) — one inverse, costly when the parts are long
/// — is computed only when asked for, to print it. A pattern's threshold.
/// Shared, so that reports holding a pattern's threshold twice (the verdict
/// and its document) hold one copy.
#[derive(Clone, Debug)]
pub struct Threshold(Arc<Fraction>);

#[derive(Debug)]
struct Fraction {
    num: Q23,
    den: Q23,
    iv: Interval,
}

impl Threshold {
    fn new(num: Q23, den: Q23) -> Threshold {
        let iv = num.to_interval().div_positive(den.to_interval());
        Threshold(Arc::new(Fraction { num, den, iv }))
    }

    /// The exact value.
    pub fn value(&self) -> Q23 {
        self.0.num.clone() / self.0.den.clone()
    }

    /// The exact value when it can be short, for tables: the quotient's
    /// coordinates have about as many bits as the fraction's parts together
    /// (an irrational denominator is inverted through its norm, four times
    /// its size), so only parts of a few dozen bits are divided out.
    pub fn value_if_short(&self) -> Option<Q23> {
        let bits = |x: &Q23| x.coords().iter().map(Q::size_bits).sum::<u64>();
        let den_factor = if self.0.den.to_q().is_some() { 1 } else { 4 };
        (bits(&self.0.num) + den_factor * bits(&self.0.den) <= SHORT_BITS).then(|| self.value())
    }

    /// A double within a few ulps of the value (display only).
    pub fn to_f64(&self) -> f64 {
        self.0.iv.mid()
    }

    /// An enclosure of the value.
    pub fn enclosure(&self) -> Interval {
        self.0.iv
    }

    /// Exact order: the enclosures when they are apart, else num·den' against num'·den.
    pub fn cmp_exact(&self, other: &Threshold) -> Ordering {
        if self.0.iv.certainly_above(other.0.iv) {
            return Ordering::Greater;
        }
        if other.0.iv.certainly_above(self.0.iv) {
            return Ordering::Less;
        }
        self.0
            .num
            .mul_ref(&other.0.den)
            .cmp(&other.0.num.mul_ref(&self.0.den))
    }

    /// Exact order against a value.
    pub fn cmp_value(&self, x: &Q23) -> Ordering {
        let xi = x.to_interval();
        if self.0.iv.certainly_above(xi) {
            return Ordering::Greater;
        }
        if xi.certainly_above(self.0.iv) {
            return Ordering::Less;
        }
        self.0.num.cmp(&x.mul_ref(&self.0.den))
    }

    /// This number times a positive factor.
    pub(crate) fn times(&self, k: &Q23) -> Threshold {
        Threshold(Arc::new(Fraction {
            num: self.0.num.mul_ref(k),
            den: self.0.den.clone(),
            iv: self.0.iv * k.to_interval(),
        }))
    }
}

impl PartialEq for Threshold {
    fn eq(&self, other: &Threshold) -> bool {
        self.cmp_exact(other) == Ordering::Equal
    }
}

/// An enclosure of the same ratio.
fn ratio_iv(f: &Facet, working: &[bool], shape: &Ranges) -> Option<Interval> {
    let (up, down) = shape.extents_iv(&f.dots_iv, &f.dot_signs, working);
    match f.at_hover_sign {
        Sign::Zero => None,
        Sign::Positive => Some(f.at_hover_iv.div_positive(up)),
        Sign::Negative => Some((-f.at_hover_iv).div_positive(down)),
    }
}

/// The infimum s* of scales s for which the hover wrench is interior to
/// s·Z(`shape`), exactly: the same value as [`crate::wrench_set::min_scale`].
/// Requires `cone_interior`, which makes every denominator positive.
pub(crate) fn min_scale(
    table: &FacetTable,
    working: &[bool],
    shape: &Ranges,
    stats: &mut FilterStats,
) -> Threshold {
    let mut contenders: Vec<(&Facet, Interval)> = table
        .spanned_by(working)
        .filter_map(|f| ratio_iv(f, working, shape).map(|r| (f, r)))
        .collect();
    let best_lo = contenders
        .iter()
        .map(|(_, r)| r.lo())
        .fold(f64::NEG_INFINITY, f64::max);
    // A facet whose ratio is certainly below another's cannot attain the maximum.
    contenders.retain(|(_, r)| r.hi() >= best_lo);
    match contenders.len() {
        0 => return Threshold::new(Q23::zero(), Q23::one()),
        1 => stats.filtered += 1,
        k => stats.exact_fallbacks += k as u64 - 1,
    }
    let mut best: Option<Ratio> = None;
    for (f, _) in contenders {
        let r = exact_ratio(f, working, shape).expect("contenders constrain the scale");
        if best.as_ref().is_none_or(|cur| r.exceeds(cur)) {
            best = Some(r);
        }
    }
    best.map_or_else(
        || Threshold::new(Q23::zero(), Q23::one()),
        |r| Threshold::new(r.num, r.den),
    )
}

/// Which margin of a facet counts for the ACAI, and how to get it.
#[derive(Clone, Copy)]
enum Side {
    /// U − ξ·w (thrust-limited).
    Upper,
    /// ξ·w + L (thrust-limited).
    Lower,
    /// ±ξ·w for a supporting facet of the cone (no limit).
    Cone(bool),
}

/// The margins a facet contributes, in interval arithmetic.
fn margins_iv(
    f: &Facet,
    working: &[bool],
    ranges: Option<&Ranges>,
    shape: &Ranges,
) -> [(Side, Interval, bool); 2] {
    let b = f.at_hover_iv;
    match ranges {
        Some(r) => {
            let (up, down) = r.extents_iv(&f.dots_iv, &f.dot_signs, working);
            [(Side::Upper, up - b, true), (Side::Lower, b + down, true)]
        }
        None => {
            let (pos, neg) = shape.sides(&f.dot_signs, working);
            [
                (Side::Cone(true), b, !neg && pos),
                (Side::Cone(false), -b, !pos && neg),
            ]
        }
    }
}

/// The same margin exactly.
fn margin_exact(f: &Facet, working: &[bool], ranges: Option<&Ranges>, side: Side) -> Q23 {
    let b = f.at_hover.clone();
    match (side, ranges) {
        (Side::Upper, Some(r)) => extents(f, working, r).0 - b,
        (Side::Lower, Some(r)) => b + extents(f, working, r).1,
        (Side::Cone(true), _) => b,
        _ => -b,
    }
}

/// The ACAI (see [`crate::wrench_set::acai`]) with its sign exact: from the
/// intervals when the least distance is certainly positive or negative (its
/// magnitude then the interval's midpoint, within an ulp-scale error of the
/// exact distance), otherwise from exact margins of the facets in contention.
pub(crate) fn acai(
    table: &FacetTable,
    working: &[bool],
    ranges: Option<&Ranges>,
    shape: &Ranges,
    stats: &mut FilterStats,
) -> f64 {
    let mut contenders: Vec<(&Facet, Side, Interval)> = Vec::new();
    for f in table.spanned_by(working) {
        let norm = Interval::point(f.norm_f64);
        for (side, m, valid) in margins_iv(f, working, ranges, shape) {
            if valid {
                contenders.push((f, side, m.div_positive(norm)));
            }
        }
    }
    let best_hi = contenders
        .iter()
        .map(|c| c.2.hi())
        .fold(f64::INFINITY, f64::min);
    contenders.retain(|c| c.2.lo() <= best_hi);
    if contenders.is_empty() {
        return 0.0;
    }
    let least_lo = contenders
        .iter()
        .map(|c| c.2.lo())
        .fold(f64::INFINITY, f64::min);
    if least_lo > 0.0 || best_hi < 0.0 {
        stats.filtered += 1;
        return contenders
            .iter()
            .map(|c| c.2.mid())
            .fold(f64::INFINITY, f64::min);
    }
    stats.exact_fallbacks += 1;
    contenders
        .iter()
        .map(|(f, side, _)| signed_f64(&margin_exact(f, working, ranges, *side)) / f.norm_f64)
        .fold(f64::INFINITY, f64::min)
}

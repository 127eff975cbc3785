//! Whether an arbitrary wrench (a trim, not only the hover wrench) lies
//! strictly inside the set the working rotors can produce, and if not, why.
//!
//! The decision is the one compensability uses (module [`crate::wrench_set`]):
//! with rank 4, w is interior to the zonotope Z iff −L < ξ·w < U along every
//! facet normal ξ spanned by three working columns, and interior to the cone
//! iff no such ξ separates w from the working columns. Strictly inside,
//! because a point on the boundary leaves the controller no authority in some
//! direction: at F_z = 0 every rotor is off and none can pull.

use crate::analysis::{FailureAnalysis, Pattern, Space, rank, thrust_ranges};
use crate::wrench_set::{FacetTable, Ranges, cone_side_ok, extents};
use rotorproof_airframe::Airframe;
use rotorproof_field::{Field, OrderedField, Q23, Sign};
use rotorproof_matrix::Matrix;
use std::fmt;

/// Why a wrench is not strictly inside the attainable set. Rotors from 1.
#[derive(Clone, Debug, PartialEq)]
pub enum Unreachable {
    /// The working rotors span only `rank` < 4 wrench directions; `in_span`
    /// says whether the wrench is among them at all.
    RankDeficient { rank: usize, in_span: bool },
    /// F_z at or below `least`, the least F_z the working rotors give: 0 when
    /// none can push downwards (no reversible motor, no downward component).
    CannotPull { thrust: Q23, least: Q23 },
    /// F_z at or above Σ max(a_Fz,j·f_min,j, a_Fz,j·f_max,j), the most the rotors give along F_z.
    ThrustExceeds { thrust: Q23, most: Q23 },
    /// The facet normal spanned by these rotors separates the wrench from
    /// the set (`boundary`: the wrench lies on that facet's plane).
    Facet {
        spanned_by: Vec<usize>,
        boundary: bool,
    },
    /// For the hover wrench with a thrust limit: n·f_max/(m·g) = `have` (f_max
    /// the largest rotor's when they differ) does
    /// not exceed the least ratio `need` for the pattern.
    ThrustToWeight { have: Q23, need: Q23 },
}

/// Exact value with a decimal approximation when it is not a short decimal.
fn shown(x: &Q23) -> String {
    let s = x
        .to_q()
        .map_or_else(|| x.to_string(), |q| q.to_decimal_string());
    if s.contains(['/', '√']) {
        format!("{s} (≈ {:.4})", x.to_f64())
    } else {
        s
    }
}

impl fmt::Display for Unreachable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Unreachable::RankDeficient {
                rank,
                in_span: false,
            } => write!(
                f,
                "the rotors span only {rank} of the 4 wrench directions (rank of C_a {rank} < 4) and the required wrench is not among them"
            ),
            Unreachable::RankDeficient { rank, .. } => write!(
                f,
                "the rotors span only {rank} of the 4 wrench directions (rank of C_a {rank} < 4): no control authority in the others"
            ),
            Unreachable::CannotPull { thrust, least } if !least.is_zero() => write!(
                f,
                "trim thrust F_z = {} N {} the {} N the rotors give at full reverse",
                shown(thrust),
                if thrust == least {
                    "equals"
                } else {
                    "is below"
                },
                shown(least)
            ),
            Unreachable::CannotPull { thrust, .. } if thrust.is_zero() => {
                write!(
                    f,
                    "trim thrust F_z = 0 N: every rotor off, none can pull to control it"
                )
            }
            Unreachable::CannotPull { thrust, .. } => write!(
                f,
                "trim thrust F_z = {} N < 0: rotors cannot pull",
                shown(thrust)
            ),
            Unreachable::ThrustExceeds { thrust, most } => write!(
                f,
                "trim thrust F_z = {} N {} the {} N the rotors can give at f_max",
                shown(thrust),
                if thrust == most { "equals" } else { "exceeds" },
                shown(most)
            ),
            Unreachable::Facet {
                spanned_by,
                boundary,
            } => {
                let r: Vec<String> = spanned_by.iter().map(|j| (j + 1).to_string()).collect();
                write!(
                    f,
                    "the wrench lies {} the set the rotors can produce (the face parallel to rotors {}'s wrenches)",
                    if *boundary {
                        "on the boundary of"
                    } else {
                        "outside"
                    },
                    r.join(", ")
                )
            }
            Unreachable::ThrustToWeight { have, need } => write!(
                f,
                "thrust-to-weight n·f_max/(m·g) = {} does not exceed {}, the least that can hover",
                shown(have),
                shown(need)
            ),
        }
    }
}

/// `None` when `w` is strictly inside the wrenches the rotors working in `p`
/// produce with thrusts in their `ranges` (or [0, ∞)); otherwise the reason.
pub fn unreachable(
    ca: &Matrix<Q23>,
    p: Pattern,
    w: &[Q23; 4],
    ranges: Option<&Ranges>,
) -> Option<Unreachable> {
    let working: Vec<bool> = (0..ca.cols()).map(|j| p.0 >> j & 1 == 0).collect();
    // The table's `at_hover` is ξ·w for this w.
    let table = FacetTable::new(ca, w);
    let space = Space {
        rows: ca.clone(),
        dim: 4,
    };
    let r = rank(&space, &table, p, &working);
    if r < 4 {
        let cols: Vec<usize> = (0..ca.cols()).filter(|&j| working[j]).collect();
        let with_w = ca
            .select_columns(&cols)
            .hstack(&Matrix::column(w.to_vec()))
            .map_or(r + 1, |m| m.rank());
        return Some(Unreachable::RankDeficient {
            rank: r,
            in_span: with_w == r,
        });
    }
    if let Some(reason) = thrust_reason(ca, &working, &w[0], ranges) {
        return Some(reason);
    }
    let unit = Ranges::unit(ca.cols());
    let separating = table.spanned_by(&working).find(|facet| match ranges {
        Some(r) => {
            let (up, down) = extents(facet, &working, r);
            facet.at_hover >= up || facet.at_hover <= -down
        }
        None => !cone_side_ok(facet, &working, &unit),
    })?;
    let boundary = match ranges {
        Some(r) => {
            let (up, down) = extents(separating, &working, r);
            separating.at_hover == up || separating.at_hover == -down
        }
        None => separating.at_hover.is_zero(),
    };
    Some(Unreachable::Facet {
        spanned_by: separating
            .spanning(&working)
            .expect("a facet of the pattern has a working spanning triple"),
        boundary,
    })
}

/// The two F_z reasons a pilot recognises, checked before the facets.
fn thrust_reason(
    ca: &Matrix<Q23>,
    working: &[bool],
    fz: &Q23,
    ranges: Option<&Ranges>,
) -> Option<Unreachable> {
    let lifts: Vec<Q23> = (0..ca.cols()).map(|j| ca[(0, j)].clone()).collect();
    let signs: Vec<Sign> = lifts.iter().map(Q23::sign).collect();
    let Some(r) = ranges else {
        let none_push = (0..lifts.len()).all(|j| !working[j] || signs[j] != Sign::Negative);
        return (fz.sign() != Sign::Positive && none_push).then(|| Unreachable::CannotPull {
            thrust: fz.clone(),
            least: Q23::zero(),
        });
    };
    let (most, down) = r.extents(&lifts, &signs, working);
    let least = -down;
    if *fz <= least {
        return Some(Unreachable::CannotPull {
            thrust: fz.clone(),
            least,
        });
    }
    (*fz >= most).then(|| Unreachable::ThrustExceeds {
        thrust: fz.clone(),
        most,
    })
}

/// Why the aircraft cannot hover with every rotor working (the empty pattern
/// is not compensable), so that no failure analysis is claimed for it; `None`
/// when it hovers. The same exact decision as the pattern's verdict.
pub fn hover_failure(a: &Airframe, analysis: &FailureAnalysis) -> Option<Unreachable> {
    let v = analysis.get(Pattern(0))?;
    if v.compensable {
        return None;
    }
    if let (true, Some(need), Some(t)) = (
        v.compensable_unlimited,
        &v.min_thrust_to_weight,
        a.largest_f_max(),
    ) {
        let have = Q23::from(
            t * rotorproof_field::Q::from(a.rotor_count() as i64) / (a.mass.clone() * a.g.clone()),
        );
        return Some(Unreachable::ThrustToWeight {
            have,
            need: need.value(),
        });
    }
    // Not compensable even with the motors scaled up: the cone (or the rank)
    // says why; reversible motors keep their ranges, which then say it.
    let ranges = thrust_ranges(a).filter(|_| a.rotors.iter().any(|r| r.f_min.is_negative()));
    unreachable(
        &a.effectiveness(),
        Pattern(0),
        &a.hover_wrench(),
        ranges.as_ref(),
    )
}

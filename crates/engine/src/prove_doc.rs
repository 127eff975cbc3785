//! The plain data of `prove`'s report: each family's box and range, each minor's outcome
//! with its counterexample, the climb family's trim thrust. Exact values are their texts;
//! half-angle tangents carry their angles in degrees (as doubles, for display).

use rotorproof_families::Family;
use rotorproof_families::climb::ClimbRange;
use rotorproof_field::{OrderedField, Q, Sign};
use rotorproof_poly::{Bound, Interval, RootInterval};
use rotorproof_proof::{
    Counterexample, MinorOutcome, PatternProof, SignOutcome, degrees_of_half_tan,
};
use serde::Serialize;

/// One family and its proof.
#[derive(Debug, Serialize, schemars::JsonSchema)]
pub struct FamilyResult {
    pub name: String,
    /// The failed rotors of a failure family (from 1).
    pub failed: Option<Vec<usize>>,
    /// The proved pattern ("+---"), or null when a minor is not proved.
    pub pattern: Option<String>,
    /// The angle the family ranges over ("theta"; "phi, theta, psi" for the attitude box).
    pub angle: String,
    /// Its range in degrees.
    pub degrees: DegreesDoc,
    /// The box: every variable and its interval.
    pub vars: Vec<VarDoc>,
    /// The variables standing for √2, √3 (r2, r3): they range over rational
    /// enclosures, so a witness there is a point of the box, not necessarily a
    /// counterexample at the true roots. Empty for most families.
    pub radicals: Vec<String>,
    /// Δ1, Δ2, … in order.
    pub minors: Vec<MinorDoc>,
}

/// A degree range; `point` when it is the single angle `lo` = `hi` (closed).
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct DegreesDoc {
    pub lo: String,
    pub lo_open: bool,
    pub hi: String,
    pub hi_open: bool,
    pub point: bool,
}

/// A variable of the box.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct VarDoc {
    pub name: String,
    pub interval: IntervalDoc,
}

/// An interval with rational ends; a null end is infinite.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct IntervalDoc {
    pub lo: Option<BoundDoc>,
    pub hi: Option<BoundDoc>,
}

/// A finite end of an interval.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct BoundDoc {
    pub exact: String,
    pub open: bool,
}

/// One leading minor of K_p and its outcome.
#[derive(Debug, Serialize, schemars::JsonSchema)]
pub struct MinorDoc {
    /// The minor, a rational function of the box's variables.
    pub minor: String,
    pub outcome: OutcomeDoc,
    /// A family with radicals, the minor not proved on the enclosure: its sign
    /// decided at √2, √3 exactly (null where not decided or not attempted).
    pub exact: Option<OutcomeDoc>,
}

/// A sign proved constant, a counterexample, or neither within the limits.
#[derive(Debug, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case", tag = "result")]
pub enum OutcomeDoc {
    Proved { sign: char },
    Counterexample(CounterexampleDoc),
    Undecided { subdivisions: usize },
}

/// Where a minor's sign is not constant.
#[derive(Debug, Serialize, schemars::JsonSchema)]
pub struct CounterexampleDoc {
    /// Where the sign was first taken, and that sign.
    pub reference: Vec<CoordDoc>,
    pub reference_sign: char,
    /// A rational point with another sign (null when the only other sign is a
    /// zero at an irrational point, isolated in `zeros`).
    pub witness: Option<WitnessDoc>,
    /// The variable the locations below lie in (empty when none are located).
    pub var: String,
    /// Every location where the sign changes, isolated.
    pub sign_changes: Vec<RootDoc>,
    /// Every other zero or pole in the box (no sign change there).
    pub zeros: Vec<RootDoc>,
}

/// A point of another sign.
#[derive(Debug, Serialize, schemars::JsonSchema)]
pub struct WitnessDoc {
    pub point: Vec<CoordDoc>,
    pub sign: char,
}

/// A coordinate of a point.
#[derive(Debug, Serialize, schemars::JsonSchema)]
pub struct CoordDoc {
    pub var: String,
    #[serde(flatten)]
    pub value: ValueDoc,
}

/// A rational value: exact text, nearest double and, for a half-angle tangent
/// t = tan(α/2), the angle α in degrees.
#[derive(Debug, Serialize, schemars::JsonSchema)]
pub struct ValueDoc {
    pub exact: String,
    pub value: f64,
    pub degrees: Option<f64>,
}

/// A zero or sign change: exactly at a point, or isolated in an open interval.
#[derive(Debug, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum RootDoc {
    Exact { at: ValueDoc },
    Open { lo: ValueDoc, hi: ValueDoc },
}

/// The climb family's trim thrust F_z = slope·ż + offset and the rates it excludes.
#[derive(Debug, Serialize, schemars::JsonSchema)]
pub struct ClimbNote {
    /// α and β of F_z = α·ż + β (N).
    pub thrust_slope: String,
    pub thrust_offset: String,
    /// n·f_max (N) when the model states f_max.
    pub thrust_limit: Option<String>,
    /// The parts of the requested range with no physical trim, and why.
    pub excluded: Vec<ExcludedDoc>,
    /// The requested [LO, HI] m/s.
    pub requested: [String; 2],
    /// Whether some rate is feasible (else the family is not proved).
    pub feasible: bool,
}

/// A range of climb rates excluded from the family.
#[derive(Debug, Serialize, schemars::JsonSchema)]
pub struct ExcludedDoc {
    pub interval: IntervalDoc,
    pub why: String,
}

fn value(x: &Q, angle: bool) -> ValueDoc {
    ValueDoc {
        exact: x.to_string(),
        value: x.to_f64(),
        degrees: angle.then(|| degrees_of_half_tan(x)),
    }
}

/// Whether values of `var` are half-angle tangents (no variable: the angle's own).
fn is_angle(var: &str) -> bool {
    var.is_empty() || var.starts_with("t_")
}

fn coords(point: &[(String, Q)]) -> Vec<CoordDoc> {
    point
        .iter()
        .map(|(v, x)| CoordDoc {
            var: v.clone(),
            value: value(x, v.starts_with("t_")),
        })
        .collect()
}

fn root(r: &RootInterval, angle: bool) -> RootDoc {
    match r {
        RootInterval::Exact(x) => RootDoc::Exact {
            at: value(x, angle),
        },
        RootInterval::Open { lo, hi } => RootDoc::Open {
            lo: value(lo, angle),
            hi: value(hi, angle),
        },
    }
}

fn counterexample(c: &Counterexample) -> CounterexampleDoc {
    let angle = is_angle(&c.var);
    CounterexampleDoc {
        reference: coords(&c.reference),
        reference_sign: c.reference_sign.symbol(),
        witness: c.witness.as_ref().map(|(p, sign)| WitnessDoc {
            point: coords(p),
            sign: sign.symbol(),
        }),
        var: c.var.clone(),
        sign_changes: c.sign_changes.iter().map(|r| root(r, angle)).collect(),
        zeros: c
            .zeros
            .iter()
            .filter(|r| !c.sign_changes.contains(r))
            .map(|r| root(r, angle))
            .collect(),
    }
}

fn minor_outcome(o: &MinorOutcome) -> OutcomeDoc {
    match o {
        MinorOutcome::Proved { sign, .. } => proved(*sign),
        MinorOutcome::Counterexample(c) => OutcomeDoc::Counterexample(counterexample(c)),
        MinorOutcome::Undecided { subdivisions } => OutcomeDoc::Undecided {
            subdivisions: *subdivisions,
        },
    }
}

fn sign_outcome(o: &SignOutcome) -> OutcomeDoc {
    match o {
        SignOutcome::Proved { sign, .. } => proved(*sign),
        SignOutcome::Counterexample(c) => OutcomeDoc::Counterexample(counterexample(c)),
        SignOutcome::Undecided { subdivisions } => OutcomeDoc::Undecided {
            subdivisions: *subdivisions,
        },
    }
}

fn proved(sign: Sign) -> OutcomeDoc {
    OutcomeDoc::Proved {
        sign: sign.symbol(),
    }
}

fn bound(b: &Bound) -> Option<BoundDoc> {
    match b {
        Bound::Open(x) => Some(BoundDoc {
            exact: x.to_string(),
            open: true,
        }),
        Bound::Closed(x) => Some(BoundDoc {
            exact: x.to_string(),
            open: false,
        }),
        Bound::NegInf | Bound::PosInf => None,
    }
}

pub(crate) fn interval(iv: &Interval) -> IntervalDoc {
    IntervalDoc {
        lo: bound(&iv.lo),
        hi: bound(&iv.hi),
    }
}

/// The document of a family proved: `exact` as [`MinorDoc::exact`], by minor.
pub(crate) fn family_result(
    f: &Family,
    p: &PatternProof,
    exact: &[Option<SignOutcome>],
) -> FamilyResult {
    let (lo, lo_open, hi, hi_open) = &f.degrees;
    FamilyResult {
        name: f.name.clone(),
        failed: f.failed.clone(),
        pattern: p.pattern(),
        angle: f.angle.clone(),
        degrees: DegreesDoc {
            lo: lo.to_string(),
            lo_open: *lo_open,
            hi: hi.to_string(),
            hi_open: *hi_open,
            point: lo == hi && !lo_open && !hi_open,
        },
        vars: f
            .vars
            .iter()
            .map(|v| VarDoc {
                name: v.name.clone(),
                interval: interval(&v.interval),
            })
            .collect(),
        radicals: f.radicals.iter().map(|(r, _)| r.clone()).collect(),
        minors: p
            .minors
            .iter()
            .zip(&p.outcomes)
            .enumerate()
            .map(|(k, (m, o))| MinorDoc {
                minor: m.to_string(),
                outcome: minor_outcome(o),
                exact: exact.get(k).and_then(Option::as_ref).map(sign_outcome),
            })
            .collect(),
    }
}

/// The climb family's note: its trim thrust over the requested rates.
pub(crate) fn climb_note(r: &ClimbRange, (lo, hi): &(Q, Q), feasible: bool) -> ClimbNote {
    let (alpha, beta) = &r.thrust;
    ClimbNote {
        thrust_slope: alpha.to_string(),
        thrust_offset: beta.to_string(),
        thrust_limit: r.thrust_limit.as_ref().map(Q::to_string),
        excluded: r
            .excluded
            .iter()
            .map(|(iv, why)| ExcludedDoc {
                interval: interval(iv),
                why: (*why).to_string(),
            })
            .collect(),
        requested: [lo.to_string(), hi.to_string()],
        feasible,
    }
}

#[cfg(test)]
mod tests {
    use crate::{NoProgress, ProveRequest, Source, prove};
    use rotorproof_field::Q;

    /// Cruise over ±170°: the serialized document carries the counterexamples the text
    /// shows, the sign changes at t = ±1 with their angles, ±90°.
    #[test]
    fn a_counterexample_serializes_with_its_locations_in_degrees() {
        let model = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/quad-x.json");
        let mut req = ProveRequest::new(Source::File(model.into()));
        req.theta_deg = Some((Q::from(-170), Q::from(170)));
        let r = prove(&req, &NoProgress).unwrap();
        let doc = serde_json::to_value(&r).unwrap();
        let cruise = doc["families"]
            .as_array()
            .unwrap()
            .iter()
            .find(|f| f["name"] == "cruise_x")
            .unwrap();
        assert!(cruise["pattern"].is_null());
        assert_eq!(cruise["degrees"]["lo"], "-170");
        let changes: Vec<(String, f64)> = cruise["minors"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|m| m["outcome"]["result"] == "counterexample")
            .flat_map(|m| m["outcome"]["sign_changes"].as_array().unwrap().clone())
            .map(|c| {
                (
                    c["at"]["exact"].as_str().unwrap().to_string(),
                    c["at"]["degrees"].as_f64().unwrap(),
                )
            })
            .collect();
        assert_eq!(changes.len(), 4, "{changes:?}");
        // t = tan(α/2) = ±1 is α = ±90°.
        for (t, d) in &changes {
            let (want_t, want_d) = if *d < 0.0 { ("-1", -90.0) } else { ("1", 90.0) };
            assert!(t == want_t && (d - want_d).abs() < 1e-9, "{t} {d}");
        }
    }
}

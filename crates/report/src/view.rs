//! The part of a verify document (`verify --json`, the engine's `VerifyDocument`)
//! the page is drawn from, read back from its JSON text, and the frame's geometry,
//! which the document does not carry. Fields the page does not show are ignored, so
//! the document may grow without this view changing.

use serde::Deserialize;
use std::collections::BTreeMap;

/// What the page is drawn from: the verify document and the frame.
#[derive(Debug, Clone)]
pub struct Page<'a> {
    pub doc: &'a VerifyView,
    pub frame: &'a Frame,
    /// Where the page links the verify JSON (relative to the page).
    pub json_href: &'a str,
    /// The command line that writes that JSON, as the page names it.
    pub json_command: &'a str,
    /// The flight stacks' failure policies, each a verify policy section.
    pub policies: &'a [PolicyView],
    /// Where the page links them (relative to the page).
    pub policies_href: &'a str,
}

/// The verify document, as much of it as the page shows.
#[derive(Debug, Clone, Deserialize)]
pub struct VerifyView {
    pub airframe: AirframeView,
    pub expectations: ExpectationsView,
    pub failures: FailuresView,
    pub hover_failure: Option<String>,
    pub hovers: bool,
    pub notes: Vec<String>,
    pub survival: SurvivalView,
    pub yaw_free: YawFreeView,
}

/// verify's yaw-free section.
#[derive(Debug, Clone, Deserialize)]
pub struct YawFreeView {
    pub definition: String,
    pub patterns: Vec<YawPatternView>,
    pub survival: SurvivalView,
}

/// A pattern with yaw given up (the fields of [`PatternView`] the page shows;
/// not flattened: serde_json's exact numbers do not pass through `flatten`).
#[derive(Debug, Clone, Deserialize)]
pub struct YawPatternView {
    pub failed: Vec<usize>,
    pub compensable: bool,
    pub min_thrust_to_weight: Option<ExactView>,
    pub yaw: Option<YawView>,
}

/// The yaw torques a pattern holds at hover with yaw given up.
#[derive(Debug, Clone, Deserialize)]
pub struct YawView {
    pub torque_min: Option<ExactView>,
    pub torque_max: Option<ExactView>,
    pub least_torque: ExactView,
    pub steady_yaw_rate: Option<ExactView>,
}

/// verify's policy section.
#[derive(Debug, Clone, Deserialize)]
pub struct PolicyView {
    pub name: String,
    pub action: String,
    pub scope: String,
    pub cases: Vec<PolicyCaseView>,
    pub recovered: usize,
    pub recovered_yaw_free: usize,
}

#[derive(Debug, Clone, Deserialize)]
pub struct PolicyCaseView {
    pub failed: usize,
    pub opposite: Option<usize>,
    pub reason: Option<String>,
    pub full: Option<PolicyVerdictView>,
    pub yaw_free: Option<PolicyVerdictView>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct PolicyVerdictView {
    pub compensable: bool,
    pub min_thrust_to_weight: Option<ExactView>,
    pub acai: f64,
}

impl VerifyView {
    /// The document of a verify JSON text.
    pub fn from_json(text: &str) -> Result<VerifyView, serde_json::Error> {
        serde_json::from_str(text)
    }

    /// The patterns of `k` failed rotors, in the document's order.
    pub fn patterns_of(&self, k: usize) -> impl Iterator<Item = &PatternView> {
        self.failures
            .patterns
            .iter()
            .filter(move |p| p.failed.len() == k)
    }
}

#[derive(Debug, Clone, Deserialize)]
pub struct AirframeView {
    pub arrangement: String,
    pub f_max: Option<String>,
    pub g: String,
    pub mass: String,
    pub name: String,
    pub resolution_note: Option<String>,
    pub resolved_from: Option<String>,
    pub rotors: usize,
    pub source: String,
    pub thrust_ranges: Option<Vec<ThrustRangeView>>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct ThrustRangeView {
    pub f_max: String,
    pub f_min: String,
}

#[derive(Debug, Clone, Deserialize)]
pub struct ExpectationsView {
    pub broken: Vec<String>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct FailuresView {
    pub closed_under_subsets: Option<bool>,
    /// Compensable patterns by number of failed rotors (keys "0", "1", …).
    pub counts: BTreeMap<String, usize>,
    pub longest_safe_sequence: Option<Vec<usize>>,
    pub max_failures: usize,
    pub minimal_uncompensable: Vec<Vec<usize>>,
    pub patterns: Vec<PatternView>,
    pub tolerates_any: Option<usize>,
}

impl FailuresView {
    /// The compensable patterns of `k` failed rotors (0 when the document has no count).
    pub fn count(&self, k: usize) -> usize {
        self.counts.get(&k.to_string()).copied().unwrap_or(0)
    }
}

#[derive(Debug, Clone, Deserialize)]
pub struct PatternView {
    pub acai: f64,
    pub compensable: bool,
    pub compensable_unlimited: bool,
    pub failed: Vec<usize>,
    pub min_thrust_to_weight: Option<ExactView>,
    pub rank: usize,
    pub by_subset: Option<Vec<usize>>,
}

/// An exact value's text and the nearest double.
#[derive(Debug, Clone, Deserialize)]
pub struct ExactView {
    pub exact: String,
    pub value: f64,
}

#[derive(Debug, Clone, Deserialize)]
pub struct SurvivalView {
    pub any: Vec<SurvivalRowView>,
    pub model_thrust_to_weight: Option<ExactView>,
    pub survives: Option<usize>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct SurvivalRowView {
    pub failures: usize,
    pub min_thrust_to_weight: Option<ExactView>,
}

/// The frame's rotors as drawn: positions in m (body frame, x_B forward, y_B left,
/// z_B up), doubles for display only.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    pub rotors: Vec<RotorMark>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct RotorMark {
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub spin: Spin,
    /// The thrust axis is not z_B (said in the rotor's tooltip; drawn at its hub).
    pub tilted: bool,
}

/// Spin seen from above: P counter-clockwise, N clockwise.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spin {
    P,
    N,
}

impl Spin {
    pub fn letter(self) -> char {
        match self {
            Spin::P => 'P',
            Spin::N => 'N',
        }
    }

    pub fn words(self) -> &'static str {
        match self {
            Spin::P => "counter-clockwise",
            Spin::N => "clockwise",
        }
    }
}

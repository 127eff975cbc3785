//! Exact values in documents: the canonical text of an element of Q(√2,√3)
//! (or of rationals) beside the nearest double, and a pattern's threshold whose
//! text is computed only when asked for.

use rotorproof_failures::Threshold;
use rotorproof_field::{OrderedField, Q, Q23};
use serde::Serialize;

/// An element of Q(√2, √3): exact text and the nearest double.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct ExactValue {
    pub exact: String,
    pub value: f64,
}

impl ExactValue {
    pub fn of(x: &Q23) -> ExactValue {
        ExactValue {
            exact: x.to_string(),
            value: x.to_f64(),
        }
    }
}

/// A pattern's threshold in the document: serialized as an [`ExactValue`],
/// whose canonical text (one inverse in Q(√2,√3), long for irregular frames)
/// is computed when first asked for, so that a report rendered as tables does
/// not pay for 65,000 of them. `VerifyReport::resolve_exact` computes
/// them all in parallel before serializing.
#[derive(Debug, Clone)]
pub struct LazyExact {
    threshold: Threshold,
    value: std::sync::OnceLock<ExactValue>,
}

impl LazyExact {
    pub(crate) fn new(threshold: &Threshold) -> LazyExact {
        LazyExact {
            threshold: threshold.clone(),
            value: std::sync::OnceLock::new(),
        }
    }

    /// The exact text and the nearest double.
    pub fn get(&self) -> &ExactValue {
        self.value
            .get_or_init(|| ExactValue::of(&self.threshold.value()))
    }

    /// The exact value only when its fraction's parts are short enough that it can be
    /// (about 40 digits): what a table shows without computing every long quotient.
    pub fn if_short(&self) -> Option<&ExactValue> {
        let short = self.threshold.value_if_short()?;
        Some(self.value.get_or_init(|| ExactValue::of(&short)))
    }

    /// A double within a few ulps of the value, known without the exact text.
    pub fn approx(&self) -> f64 {
        self.threshold.to_f64()
    }
}

impl Serialize for LazyExact {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.get().serialize(s)
    }
}

/// Rationals: exact texts, decimal texts and the nearest doubles.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct ExactList {
    /// The exact decimal expansions ("19.6") where they terminate, else the
    /// fractions as in `exact`.
    pub decimal: Vec<String>,
    pub exact: Vec<String>,
    pub value: Vec<f64>,
}

impl ExactList {
    pub(crate) fn of(xs: &[Q]) -> ExactList {
        ExactList {
            decimal: xs.iter().map(Q::to_decimal_string).collect(),
            exact: xs.iter().map(Q::to_string).collect(),
            value: xs.iter().map(Q::to_f64).collect(),
        }
    }
}

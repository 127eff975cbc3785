//! Doubles in documents read back: serde_json writes a non-finite double as null.

use serde::{Deserialize, Deserializer};

/// A double written as null when it was not finite (serde_json writes ±∞ and NaN so);
/// read back as NaN, it is written as null again.
pub(crate) fn f64_or_null<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

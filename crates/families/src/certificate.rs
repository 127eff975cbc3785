//! The airframe half of the certificate: the generic document of proved
//! patterns over boxes is `rotorproof_proof::certificate` (its format is
//! described there); this module fills its two extension points with the
//! fields that name airframe concepts:
//!
//! ```text
//! "failure_geometry"?: { "columns": [[q23; 4]] (C_a, one column per rotor),
//!                        "weight": q (m·g), "f_max": q | null }
//!                      (present exactly when some family has "failed")
//! family."failed"?:    [int] (failure families: the failed rotors, from 1; [] for none)
//! q23:                 [q, q, q, q] (a + b√2 + c√3 + d√6)
//! ```
//!
//! Fields in alphabetical order, as in the generic document, so direct
//! serialization gives the sorted-key text of the shipped certificates.

use crate::Family;
use rotorproof_airframe::Airframe;
use rotorproof_field::Q23;
use rotorproof_proof::PatternProof;
use rotorproof_proof::certificate::{self as doc, FamilyCert, Rational};
use schemars::JsonSchema;
use serde::Serialize;

pub use rotorproof_proof::certificate::FORMAT;

/// The airframe's failure geometry, from which the checker decides each
/// pattern's compensability itself.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct FailureGeometry {
    /// C_a, one column per rotor; each column's rows thrust, roll, pitch,
    /// yaw, each entry [a, b, c, d] = a + b√2 + c√3 + d√6.
    pub columns: Vec<[[Rational; 4]; 4]>,
    /// The thrust limit per rotor (null: none).
    pub f_max: Option<Rational>,
    /// m·g.
    pub weight: Rational,
}

impl FailureGeometry {
    pub fn of(a: &Airframe) -> FailureGeometry {
        let ca = a.effectiveness();
        let q23 = |x: &Q23| x.coords().clone().map(|c| Rational::from(&c));
        FailureGeometry {
            columns: (0..ca.cols())
                .map(|j| std::array::from_fn(|i| q23(&ca[(i, j)])))
                .collect(),
            // Models with per-rotor ranges are refused before a certificate is written.
            f_max: a.uniform_f_max().map(Rational::from),
            weight: Rational::from(&(a.mass.clone() * a.g.clone())),
        }
    }
}

/// The top-level extension: "failure_geometry" when some family has failed rotors.
#[derive(Clone, Debug, Default, PartialEq, Serialize, JsonSchema)]
pub struct FailureHeader {
    /// Present exactly when some family has "failed".
    #[serde(skip_serializing_if = "Option::is_none", default)]
    #[schemars(with = "FailureGeometry")]
    pub failure_geometry: Option<FailureGeometry>,
}

/// A family's extension: "failed", the failed rotors (from 1) of a failure family.
#[derive(Clone, Debug, Default, PartialEq, Serialize, JsonSchema)]
pub struct FailureClaim {
    /// Failure families: the failed rotors, from 1 ([] for none).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    #[schemars(with = "Vec<usize>")]
    pub failed: Option<Vec<usize>>,
}

/// The certificate `prove` writes.
pub type Certificate = doc::Certificate<FailureHeader, FailureClaim>;

/// One proved family as it goes into the certificate.
#[derive(Clone, Copy)]
pub struct FamilyEntry<'a> {
    pub family: &'a Family,
    pub proof: &'a PatternProof,
}

impl<'a> FamilyEntry<'a> {
    /// The certificate entry of a family and its proof.
    pub fn of(family: &'a Family, proof: &'a PatternProof) -> FamilyEntry<'a> {
        FamilyEntry { family, proof }
    }

    fn cert(&self) -> Option<FamilyCert<FailureClaim>> {
        let f = self.family;
        let entry = doc::FamilyEntry {
            name: &f.name,
            condition: &f.condition,
            angle: &f.angle,
            degrees: &f.degrees,
            proof: self.proof,
            radicals: &f.radicals,
        };
        let claim = FailureClaim {
            failed: f.failed.clone(),
        };
        FamilyCert::new(&entry, claim)
    }
}

/// The certificate for `families` of the airframe `a` (named `model`), or
/// `None` if any of them is not fully proved (only proofs are certified).
/// "failure_geometry" is present exactly when some family has failed rotors.
pub fn certificate(model: &str, a: &Airframe, families: &[FamilyEntry]) -> Option<Certificate> {
    let fams: Vec<FamilyCert<FailureClaim>> = families
        .iter()
        .map(FamilyEntry::cert)
        .collect::<Option<_>>()?;
    let header = FailureHeader {
        failure_geometry: families
            .iter()
            .any(|f| f.family.failed.is_some())
            .then(|| FailureGeometry::of(a)),
    };
    Some(doc::Certificate::new(model, header, fams))
}

/// The certificate as a JSON value, without "failure_geometry" (the caller
/// adds [`failure_geometry`] when it needs it); `None` as [`certificate`].
/// Kept for the binary's `prove`, which assembles the two; new code uses
/// [`certificate`].
pub fn to_json(model: &str, families: &[FamilyEntry]) -> Option<serde_json::Value> {
    let fams: Vec<FamilyCert<FailureClaim>> = families
        .iter()
        .map(FamilyEntry::cert)
        .collect::<Option<_>>()?;
    let cert: Certificate = doc::Certificate::new(model, FailureHeader::default(), fams);
    serde_json::to_value(cert).ok()
}

/// "failure_geometry" of `a` as a JSON value (see [`FailureGeometry`]).
pub fn failure_geometry(a: &Airframe) -> serde_json::Value {
    serde_json::to_value(FailureGeometry::of(a)).unwrap_or_default()
}

/// The JSON Schema of the certificate `prove` writes (docs/schema/certificate.json).
pub fn certificate_schema() -> schemars::Schema {
    doc::schema_of::<FailureHeader, FailureClaim>()
}

/// Pretty JSON text of the certificate, newline-terminated, as `prove --out` writes it.
pub fn to_text(cert: &Certificate) -> Result<String, serde_json::Error> {
    doc::to_text(cert)
}

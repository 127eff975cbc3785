//! The independent certificate checker (issues #5, #11): reads a
//! `rotorproof-certificate/1` JSON value and re-verifies every claim from
//! the stored data alone, recomputing with the exact arithmetic crates
//! (field, poly, multipoly) and nothing else of rotorproof (but the input
//! error type, rotorproof-json's [`PathError`]).
//!
//! What `Ok` means (see [`VERIFIED`] and [`NOT_VERIFIED`]):
//! - proofs: each Sturm proof's minor is the stored numerator/denominator,
//!   its square-free parts and Sturm sequences are recomputed, its roots in
//!   the interval recounted (0) and its signs re-evaluated at the sample
//!   (inside the interval); each Bernstein proof names distinct variables of
//!   the family, its leaves' coefficients are recomputed from the definition
//!   and the leaves cover the box; the signs spell the pattern; each proof's
//!   `minor` index is its position;
//! - the claim: the family kind (name, "failed") fixes the angle, the
//!   variables and the condition text, rebuilt and compared; the stated
//!   degree range maps into the angle variables' bounds by the checker's own
//!   exact angle map (module `angle`); r2/r3 stand for √2/√3 with boxes that
//!   contain them; a failure family's pattern is compensable by the
//!   checker's own exact test on the certificate's failure geometry
//!   ([`geometry`]); no family is listed twice; no key outside the format;
//! - bounded work: sizes beyond [`Limits`] are "too large", never a crash.
//!
//! It does not know how the minors were derived (dynamics, interactor):
//! binding the minors and the geometry to a model is `check-cert --model`
//! (the binary), which rebuilds them from the model.
//!
//! Invariants: `Ok` only when every claim re-verifies; any malformed or
//! inconsistent field is a one-line reason naming where it is, a
//! [`rotorproof_json::PathError`] like every input error of rotorproof (the
//! certificate's text is read by rotorproof-json's strict reader; that crate
//! knows no prover). It never panics on input.

mod angle;
mod bernstein;
mod claim;
mod factored;
pub mod geometry;
mod minor;
mod read;
mod strict;
mod sturm;

pub use angle::Degrees;
pub use claim::Variable;
pub use geometry::Geometry;
pub use minor::Minor;
pub use strict::Limits;

use read::{bound, sign_of, str_at};
use rotorproof_field::{OrderedField, Sign};
use rotorproof_json::PathError;
use rotorproof_multipoly::MPoly;
use rotorproof_poly::{Bound, Interval};
use serde_json::Value;
use std::cell::Cell;
use strict::{Check, array, boolean, field, object, rational, string};

/// The only format this checker knows.
pub const FORMAT: &str = "rotorproof-certificate/1";

/// What a valid certificate establishes, for the report.
pub const VERIFIED: &str = "every sign proof re-verified; the signs spell each pattern; the condition text, angle, \
variables and degree range of each family are consistent (t-bounds contain tan(α/2) of the stated degrees); \
r2, r3 boxes contain √2, √3; every failed pattern is compensable for the certificate's failure geometry";

/// What no check establishes: each listed family is a claim on its own.
pub const NOT_CLAIMED: &str = "that the certificate lists every family or failure pattern a model would call for \
(each listed family is checked on its own)";

/// What it does not establish without a model to bind the certificate to.
pub const NOT_VERIFIED: &str =
    "minors, model name and failure geometry are taken as given; bind them to a model";

/// One family that re-verified.
#[derive(Debug, Clone)]
pub struct Family {
    pub name: String,
    pub condition: String,
    pub failed: Option<Vec<usize>>,
    pub degrees: Degrees,
    pub variables: Vec<Variable>,
    /// The stated minors Δ_1 … Δ_k, read as numerator / denominator.
    pub minors: Vec<Minor>,
    pub pattern: String,
}

impl Family {
    /// "hover", "hover [no failure]", "cruise_x [failed 1,4]".
    pub fn label(&self) -> String {
        match &self.failed {
            Some(r) if r.is_empty() => format!("{} [no failure]", self.name),
            Some(r) => format!(
                "{} [failed {}]",
                self.name,
                r.iter().map(usize::to_string).collect::<Vec<_>>().join(",")
            ),
            None => self.name.clone(),
        }
    }
}

/// The families that re-verified, the model name and the failure geometry.
#[derive(Debug, Clone)]
pub struct Summary {
    pub model: String,
    pub families: Vec<Family>,
    pub geometry: Option<Geometry>,
}

/// Re-verifies `cert`; `Err` carries the first reason it is invalid, at
/// the JSON path it concerns: the key of the document (`format`,
/// `failure_geometry`, `families`) or the family (`families[3]`), whose
/// problem names the place inside it (`minor 2: numerator: …`).
pub fn check(cert: &Value) -> Result<Summary, PathError> {
    fn at(path: &str) -> impl FnOnce(String) -> PathError + '_ {
        move |problem| PathError::new(path, problem)
    }
    let top = object(
        cert,
        "certificate",
        &["format", "model", "families", "failure_geometry"],
    )
    .map_err(at(""))?;
    let format = string(top, "format", "certificate").map_err(at(""))?;
    if format != FORMAT {
        return Err(PathError::new(
            "format",
            format!("'{}' is not {FORMAT}", strict::clip(format)),
        ));
    }
    let model = string(top, "model", "certificate").map_err(at(""))?;
    if model.len() > 200 {
        return Err(PathError::new("model", "name too long"));
    }
    let geometry = top
        .get("failure_geometry")
        .map(geometry::parse)
        .transpose()
        .map_err(at(""))?;
    let fams = array(top, "families", "certificate").map_err(at(""))?;
    if fams.is_empty() {
        return Err(PathError::new(
            "families",
            "nothing is certified (the list is empty)",
        ));
    }
    if fams.len() > Limits::FAMILIES {
        return Err(PathError::new(
            "families",
            format!("too many ({}, limit {})", fams.len(), Limits::FAMILIES),
        ));
    }
    let budget = Cell::new(Limits::WORK);
    let mut families: Vec<Family> = Vec::new();
    for (i, f) in fams.iter().enumerate() {
        let path = format!("families[{i}]");
        let fam = check_family(f, geometry.as_ref(), &budget).map_err(at(&path))?;
        if let Some(j) = families
            .iter()
            .position(|g| g.name == fam.name && g.failed == fam.failed)
        {
            return Err(PathError::new(
                path,
                format!("'{}' is listed twice (also families[{j}])", fam.label()),
            ));
        }
        families.push(fam);
    }
    if geometry.is_some() && families.iter().all(|f| f.failed.is_none()) {
        return Err(PathError::new(
            "failure_geometry",
            "present but no family has 'failed'",
        ));
    }
    Ok(Summary {
        model: model.to_string(),
        families,
        geometry,
    })
}

fn variables(raw: &[Value]) -> Check<Vec<Variable>> {
    if raw.len() > Limits::VARS {
        return Err(format!(
            "variables: too many ({}, limit {})",
            raw.len(),
            Limits::VARS
        ));
    }
    let mut out = Vec::new();
    for (i, v) in raw.iter().enumerate() {
        let what = format!("variables[{i}]");
        let m = object(v, &what, &["name", "lo", "hi"])?;
        let name = string(m, "name", &what)?.to_string();
        let (lo, hi) = (
            bound(m.get("lo"), &format!("{what}.lo"))?,
            bound(m.get("hi"), &format!("{what}.hi"))?,
        );
        let nonempty = match (&lo, &hi) {
            (Bound::PosInf, _) | (_, Bound::NegInf) => false,
            (Bound::Open(a) | Bound::Closed(a), Bound::Open(b) | Bound::Closed(b)) => a < b,
            _ => true,
        };
        if !nonempty {
            return Err(format!("{what}: '{}' needs lo < hi", strict::clip(&name)));
        }
        out.push(Variable {
            name,
            interval: Interval::new(lo, hi),
        });
    }
    Ok(out)
}

fn degrees(v: &Value) -> Check<Degrees> {
    let m = object(v, "degrees", &["lo", "lo_open", "hi", "hi_open"])?;
    Ok(Degrees {
        lo: rational(field(m, "lo", "degrees")?, "degrees.lo")?,
        lo_open: boolean(m, "lo_open", "degrees")?,
        hi: rational(field(m, "hi", "degrees")?, "degrees.hi")?,
        hi_open: boolean(m, "hi_open", "degrees")?,
    })
}

/// "failed" (optional): the failed rotors, from 1, increasing.
fn failed_rotors(
    f: &serde_json::Map<String, Value>,
    geometry: Option<&Geometry>,
) -> Check<Option<Vec<usize>>> {
    let Some(v) = f.get("failed") else {
        return Ok(None);
    };
    let g = geometry.ok_or("'failed' needs the certificate's 'failure_geometry'")?;
    let n = g.columns.len();
    let arr = v.as_array().ok_or("'failed' is not an array")?;
    let r: Option<Vec<usize>> = arr
        .iter()
        .map(|x| {
            x.as_u64()
                .filter(|&j| j >= 1 && j as usize <= n)
                .map(|j| j as usize)
        })
        .collect();
    let r = r.ok_or_else(|| format!("'failed' must hold rotor numbers from 1 to {n}"))?;
    if r.windows(2).any(|w| w[0] >= w[1]) {
        return Err("'failed' must be increasing without repeats".into());
    }
    if !g.compensable(&r) {
        return Err(format!(
            "failed {r:?} is not compensable for the failure geometry (hover wrench not strictly inside)"
        ));
    }
    Ok(Some(r))
}

/// The "radicals" entries are exactly the family's r2/r3 variables, each
/// with its square and a box that contains the root.
fn check_radicals(f: &serde_json::Map<String, Value>, vars: &[Variable]) -> Check<()> {
    let needed: Vec<&str> = vars
        .iter()
        .map(|v| v.name.as_str())
        .filter(|n| claim::radical_square(n).is_some())
        .collect();
    let rs = match f.get("radicals") {
        None => &Vec::new(),
        Some(v) => v.as_array().ok_or("'radicals' is not an array")?,
    };
    let mut seen: Vec<String> = Vec::new();
    for (i, r) in rs.iter().enumerate() {
        let what = format!("radicals[{i}]");
        let m = object(r, &what, &["var", "square"])?;
        let name = string(m, "var", &what)?;
        let sq = rational(field(m, "square", &what)?, &format!("{what}.square"))?;
        if seen.iter().any(|s| s == name) {
            return Err(format!("{what}: '{name}' is listed twice"));
        }
        claim::check_radical(name, &sq, vars).map_err(|e| format!("{what}: {e}"))?;
        seen.push(name.to_string());
    }
    if let Some(missing) = needed.iter().find(|n| !seen.iter().any(|s| s == *n)) {
        return Err(format!(
            "variable '{missing}' stands for a root but has no 'radicals' entry"
        ));
    }
    Ok(())
}

/// Re-verifies one family and returns it.
fn check_family(f: &Value, geometry: Option<&Geometry>, budget: &Cell<u64>) -> Check<Family> {
    let keys = [
        "name",
        "condition",
        "angle",
        "degrees",
        "variables",
        "minors",
        "pattern",
        "proofs",
        "failed",
        "radicals",
    ];
    let m = object(f, "family", &keys)?;
    let name = string(m, "name", "family")?;
    let failed = failed_rotors(m, geometry)?;
    let kinds = claim::kinds(name, failed.is_some())?;
    // Every kind of one name has the same angle.
    let angle = string(m, "angle", "family")?;
    if angle != kinds[0].angle {
        return Err(format!(
            "angle '{}' is not '{}' for this family",
            strict::clip(angle),
            kinds[0].angle
        ));
    }
    let raw_vars = array(m, "variables", "family")?;
    let vars = variables(raw_vars)?;
    let kind = claim::pick(kinds, &vars)?;
    let deg = degrees(field(m, "degrees", "family")?)?;
    claim::check_degrees(&kind, &deg, &vars)?;
    let condition = string(m, "condition", "family")?;
    let want = claim::condition(name, &vars, failed.as_deref());
    if condition != want {
        let (condition, want) = rotorproof_field::quote_difference(condition, &want);
        return Err(format!("condition {condition} is not {want}"));
    }
    check_radicals(m, &vars)?;
    let minors = array(m, "minors", "family")?;
    let proofs = array(m, "proofs", "family")?;
    let pattern = string(m, "pattern", "family")?;
    if minors.is_empty() || proofs.len() != minors.len() || pattern.chars().count() != minors.len()
    {
        return Err(format!(
            "{} minors, {} proofs, pattern '{}'",
            minors.len(),
            proofs.len(),
            strict::clip(pattern)
        ));
    }
    let mut proved = String::new();
    let mut read = Vec::new();
    for (k, (mi, p)) in minors.iter().zip(proofs).enumerate() {
        let mi = mi.as_str().ok_or("a minor is not a string")?;
        let at = |e: String| format!("minor {}: {e}", k + 1);
        let index = p
            .get("minor")
            .ok_or_else(|| at("proof lacks 'minor'".into()))?;
        if index.as_u64() != Some(k as u64 + 1) {
            return Err(at(format!(
                "proof says minor {index}, it is at position {}",
                k + 1
            )));
        }
        let s = check_proof(mi, p, raw_vars, budget).map_err(at)?;
        read.push(minor::parse(mi).map_err(at)?);
        proved.push(s.symbol());
    }
    if proved != pattern {
        return Err(format!(
            "the proofs give '{proved}', the certificate states '{}'",
            strict::clip(pattern)
        ));
    }
    Ok(Family {
        name: name.to_string(),
        condition: condition.to_string(),
        failed,
        degrees: deg,
        variables: vars,
        minors: read,
        pattern: pattern.to_string(),
    })
}

fn check_proof(minor: &str, p: &Value, vars: &[Value], budget: &Cell<u64>) -> Check<Sign> {
    let claimed = sign_of(&str_at(p, "sign")?)?;
    let got = match str_at(p, "method")?.as_str() {
        "constant" => check_constant(minor, p)?,
        "sturm" => sturm::check_sturm(minor, p, vars, budget)?,
        "bernstein" => bernstein::check_bernstein(minor, p, vars, budget)?,
        "factored" => factored::check_factored(minor, p, vars, budget)?,
        other => return Err(format!("unknown method '{}'", strict::clip(other))),
    };
    if got != claimed {
        return Err(format!(
            "claimed sign {} but the data give {}",
            claimed.symbol(),
            got.symbol()
        ));
    }
    Ok(got)
}

fn check_constant(minor: &str, p: &Value) -> Check<Sign> {
    object(p, "proof", &["minor", "sign", "method", "value"])?;
    let c = rational(p.get("value").ok_or("missing 'value'")?, "value")?;
    if !minor::parse(minor)?.equals(&MPoly::constant(c.clone()), &MPoly::one()) {
        return Err(format!(
            "value {c} is not the minor '{}'",
            strict::clip(minor)
        ));
    }
    Ok(c.sign())
}

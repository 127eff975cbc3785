//! What a generated crate was generated from: the `[package.metadata.rotorproof]`
//! table its Cargo.toml carries, read back into [`Options`]. The freshness test
//! and the reference-law tests regenerate and rebuild from exactly this.

use crate::{CodegenError, Options, Scheme};
use rotorproof_field::Q;

/// The generator options of one crate, owned (an [`Options`] borrows them).
#[derive(Clone, Debug, PartialEq)]
pub struct Recorded {
    pub model: String,
    pub scheme: Scheme,
    pub condition: String,
    pub sample_time: f64,
    pub basis: Vec<f64>,
    pub patterns: Option<Vec<Vec<usize>>>,
    pub shift: Q,
    pub compensator: bool,
    pub gamma: f64,
}

/// `key = "value"` or `key = value` in the metadata table.
fn field(cargo_toml: &str, key: &str) -> Option<String> {
    let section = cargo_toml.split("[package.metadata.rotorproof]").nth(1)?;
    let line = section
        .lines()
        .find(|l| l.split('=').next().map(str::trim) == Some(key))?;
    Some(line.split_once('=')?.1.trim().trim_matches('"').to_string())
}

/// "{},{1},{1,4}" → [[], [1], [1, 4]]: rotor numbers from 1, as `verify` prints them.
pub fn parse_patterns(s: &str) -> Result<Vec<Vec<usize>>, String> {
    let bad = |why: String| format!("{why} (expected e.g. \"{{}},{{1}},{{1,4}}\")");
    let mut out = Vec::new();
    let mut rest = s.trim();
    while !rest.is_empty() {
        let body = rest.strip_prefix('{').ok_or_else(|| {
            bad(format!(
                "{} does not start with '{{'",
                rotorproof_field::quote(rest)
            ))
        })?;
        let (inner, after) = body
            .split_once('}')
            .ok_or_else(|| bad("a '{' is not closed".into()))?;
        let rotors = inner.split(',').map(str::trim).filter(|t| !t.is_empty());
        let pattern = rotors
            .map(|t| {
                t.parse::<usize>().ok().filter(|&r| r >= 1).ok_or_else(|| {
                    bad(format!(
                        "{} is not a rotor number (from 1)",
                        rotorproof_field::quote(t)
                    ))
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        out.push(pattern);
        rest = after
            .trim_start()
            .strip_prefix(',')
            .unwrap_or(after)
            .trim_start();
    }
    if out.is_empty() {
        return Err(bad("no pattern given".into()));
    }
    Ok(out)
}

impl Recorded {
    /// Reads the table; keys added after a crate was generated take their defaults.
    pub fn parse(cargo_toml: &str) -> Result<Recorded, CodegenError> {
        let need = |k: &str| {
            field(cargo_toml, k).ok_or_else(|| CodegenError(format!("metadata: no '{k}'")))
        };
        let number = |k: &str, v: String| {
            v.parse::<f64>()
                .map_err(|_| CodegenError(format!("metadata: '{k}' is not a number")))
        };
        let basis = field(cargo_toml, "basis").unwrap_or_else(|| "[]".into());
        let basis = basis
            .trim_matches(|c| c == '[' || c == ']')
            .split(',')
            .map(str::trim)
            .filter(|t| !t.is_empty());
        Ok(Recorded {
            model: need("model")?,
            scheme: Scheme::parse(&need("scheme")?)?,
            condition: need("condition")?,
            sample_time: number("sample_time", need("sample_time")?)?,
            basis: basis
                .map(|t| number("basis", t.to_string()))
                .collect::<Result<_, _>>()?,
            patterns: field(cargo_toml, "patterns")
                .map(|p| parse_patterns(&p))
                .transpose()
                .map_err(|e| CodegenError(format!("metadata: patterns: {e}")))?,
            shift: field(cargo_toml, "pole")
                .map_or(Ok(Q::from(1)), |p| Q::parse(&p))
                .map_err(|_| CodegenError("metadata: 'pole' is not exact".into()))?,
            compensator: field(cargo_toml, "compensator").as_deref() == Some("true"),
            gamma: field(cargo_toml, "gamma").map_or(Ok(1.0), |g| number("gamma", g))?,
        })
    }

    /// The options that regenerate the crate `crate_name` from `model_text`.
    pub fn options<'a>(&'a self, model_text: &'a str, crate_name: &'a str) -> Options<'a> {
        let mut o = Options::new(&self.model, model_text, self.scheme, crate_name);
        o.condition = &self.condition;
        o.sample_time = self.sample_time;
        o.basis_frequencies = &self.basis;
        o.patterns = self.patterns.as_deref();
        o.shift = self.shift.clone();
        o.compensator = self.compensator;
        o.gamma = self.gamma;
        o
    }
}

//! What a generated crate was generated from: the `[package.metadata.rotorproof]`
//! table its Cargo.toml carries, read back into [`Options`]. The freshness test
//! and the reference-law tests regenerate and rebuild from exactly this. The
//! manifest is read with the `toml` crate; this module only maps the table's keys.

use crate::robust::Robust;
use crate::{CodegenError, Options, Scheme};
use rotorproof_field::Q;

/// The generator options of one crate, owned (an [`Options`] borrows them).
#[derive(Clone, Debug, PartialEq)]
pub struct Recorded {
    pub model: String,
    /// FNV-1a of the model text ([`crate::fnv1a64`]); `None` in crates generated
    /// before the key was written.
    pub model_hash: Option<u64>,
    pub scheme: Scheme,
    pub condition: String,
    pub sample_time: f64,
    pub basis: Vec<f64>,
    pub patterns: Option<Vec<Vec<usize>>>,
    pub shift: Q,
    pub compensator: bool,
    pub gamma: f64,
    /// The robust modifications; a crate without the key predates them: the dissertation's law.
    pub robust: Robust,
    /// The crate carries the C API package (`c-api/`).
    pub c_api: bool,
}

/// `"{},{1},{1,4}"` → `[[], [1], [1, 4]]`: rotor numbers from 1, as `verify` prints them.
pub fn parse_patterns(s: &str) -> Result<Vec<Vec<usize>>, String> {
    let mut out = Vec::new();
    let mut rest = s.trim();
    while !rest.is_empty() {
        let (pattern, after) = first_pattern(rest)?;
        out.push(pattern);
        rest = after
            .trim_start()
            .strip_prefix(',')
            .unwrap_or(after)
            .trim_start();
    }
    if out.is_empty() {
        return Err(bad_patterns("no pattern given".into()));
    }
    Ok(out)
}

/// A problem of a patterns text, with an example of the expected form.
fn bad_patterns(why: String) -> String {
    format!("{why} (expected e.g. \"{{}},{{1}},{{1,4}}\")")
}

/// The pattern `{…}` that `rest` starts with, and the text after it.
fn first_pattern(rest: &str) -> Result<(Vec<usize>, &str), String> {
    let body = rest.strip_prefix('{').ok_or_else(|| {
        bad_patterns(format!(
            "{} does not start with '{{'",
            rotorproof_field::quote(rest)
        ))
    })?;
    let (inner, after) = body
        .split_once('}')
        .ok_or_else(|| bad_patterns("a '{' is not closed".into()))?;
    let pattern = inner
        .split(',')
        .map(str::trim)
        .filter(|t| !t.is_empty())
        .map(rotor_number)
        .collect::<Result<Vec<_>, _>>()?;
    Ok((pattern, after))
}

/// One rotor number of a pattern, from 1.
fn rotor_number(t: &str) -> Result<usize, String> {
    t.parse::<usize>().ok().filter(|&r| r >= 1).ok_or_else(|| {
        bad_patterns(format!(
            "{} is not a rotor number (from 1)",
            rotorproof_field::quote(t)
        ))
    })
}

/// The `robust` table: every key required (a generated crate writes them all).
fn robust(v: &toml::Value) -> Result<Robust, CodegenError> {
    let bad = |k: &str, why: &str| CodegenError(format!("metadata: robust.{k} {why}"));
    let t = v.as_table().ok_or_else(|| bad("", "is not a table"))?;
    let num = |k: &str| match t.get(k) {
        Some(toml::Value::Float(x)) => Ok(*x),
        Some(toml::Value::Integer(i)) => Ok(*i as f64),
        Some(_) => Err(bad(k, "is not a number")),
        None => Err(bad(k, "is missing")),
    };
    let flag = |k: &str| match t.get(k) {
        Some(toml::Value::Boolean(b)) => Ok(*b),
        Some(_) => Err(bad(k, "is not a boolean")),
        None => Err(bad(k, "is missing")),
    };
    let (dz_max, sigma_max, radius_max) = crate::ROBUST_MAX;
    let within = |k: &str, hi: f64| {
        let v = num(k)?;
        if (0.0..=hi).contains(&v) {
            Ok(v)
        } else {
            Err(bad(k, &format!("must lie in [0, {hi}]")))
        }
    };
    Ok(Robust {
        dead_zone: within("dead_zone", dz_max)?,
        sigma: within("sigma", sigma_max)?,
        radius: within("radius", radius_max)?,
        balance: flag("balance")?,
        saturation_aware: flag("saturation_aware")?,
    })
}

impl Recorded {
    /// Reads the table; keys added after a crate was generated take their defaults.
    pub fn parse(cargo_toml: &str) -> Result<Recorded, CodegenError> {
        let doc: toml::Table = cargo_toml
            .parse()
            .map_err(|e: toml::de::Error| CodegenError(format!("metadata: {}", e.message())))?;
        let empty = toml::Table::new();
        let table = doc
            .get("package")
            .and_then(|p| p.get("metadata"))
            .and_then(|m| m.get("rotorproof"))
            .and_then(toml::Value::as_table)
            .unwrap_or(&empty);
        let field = |k: &str| table.get(k);
        let need = |k: &str| field(k).ok_or_else(|| CodegenError(format!("metadata: no '{k}'")));
        let text = |k: &str| {
            need(k)?
                .as_str()
                .map(str::to_string)
                .ok_or_else(|| CodegenError(format!("metadata: '{k}' is not a string")))
        };
        let basis = basis(field("basis"))?;
        let shift = pole(field("pole"))?;
        let model_hash = model_hash(field("model_hash"))?;
        Ok(Recorded {
            model: text("model")?,
            model_hash,
            scheme: Scheme::parse(&text("scheme")?)?,
            condition: text("condition")?,
            sample_time: number("sample_time", need("sample_time")?)?,
            basis,
            patterns: patterns(field("patterns"))?,
            shift,
            compensator: match field("compensator") {
                Some(toml::Value::Boolean(b)) => *b,
                Some(toml::Value::String(s)) => s == "true",
                _ => false,
            },
            gamma: field("gamma").map_or(Ok(1.0), |g| number("gamma", g))?,
            robust: match field("robust") {
                None => Robust::DISSERTATION,
                Some(v) => robust(v)?,
            },
            c_api: match field("c_api") {
                None => false,
                Some(toml::Value::Boolean(b)) => *b,
                Some(_) => return Err(CodegenError("metadata: 'c_api' is not a boolean".into())),
            },
        })
    }

    /// The crate's `Gains::DEFAULT` for the reference law (MRAC family): the recorded γ
    /// and modifications; saturation-aware only where the crate commands rotors without W_c.
    pub fn default_gains(&self) -> crate::ReferenceGains {
        let aware =
            self.robust.saturation_aware && self.scheme == Scheme::Distributed && !self.compensator;
        crate::ReferenceGains::defaults(self.gamma, &self.robust, aware)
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
        o.robust = self.robust;
        o.c_api = self.c_api;
        o
    }
}

/// A number key: a float, an integer or a numeric string.
fn number(k: &str, v: &toml::Value) -> Result<f64, CodegenError> {
    match v {
        toml::Value::Float(x) => Some(*x),
        toml::Value::Integer(i) => Some(*i as f64),
        toml::Value::String(s) => s.trim().parse().ok(),
        _ => None,
    }
    .ok_or_else(|| CodegenError(format!("metadata: '{k}' is not a number")))
}

/// `basis`: an array of numbers, none when absent.
fn basis(v: Option<&toml::Value>) -> Result<Vec<f64>, CodegenError> {
    match v {
        None => Ok(Vec::new()),
        Some(v) => v
            .as_array()
            .ok_or_else(|| CodegenError("metadata: 'basis' is not an array".into()))?
            .iter()
            .map(|t| number("basis", t))
            .collect(),
    }
}

/// `pole`: an exact rational (text or integer), 1 when absent.
fn pole(v: Option<&toml::Value>) -> Result<Q, CodegenError> {
    match v {
        None => Some(Q::from(1)),
        Some(toml::Value::String(s)) => Q::parse(s).ok(),
        Some(toml::Value::Integer(i)) => Some(Q::from(*i)),
        Some(_) => None,
    }
    .ok_or_else(|| CodegenError("metadata: 'pole' is not exact".into()))
}

/// `model_hash`: hexadecimal text, `None` when absent.
fn model_hash(v: Option<&toml::Value>) -> Result<Option<u64>, CodegenError> {
    v.map(|v| {
        v.as_str()
            .and_then(|h| u64::from_str_radix(h, 16).ok())
            .ok_or_else(|| CodegenError("metadata: 'model_hash' is not hexadecimal".into()))
    })
    .transpose()
}

/// `patterns`: the text [`parse_patterns`] reads, `None` when absent.
fn patterns(v: Option<&toml::Value>) -> Result<Option<Vec<Vec<usize>>>, CodegenError> {
    v.map(|p| {
        p.as_str()
            .ok_or_else(|| "is not a string".to_string())
            .and_then(parse_patterns)
            .map_err(|e| CodegenError(format!("metadata: patterns: {e}")))
    })
    .transpose()
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEAD: &str = "[package]\nname = \"x\"\n\n[package.metadata.rotorproof]\n";

    fn parse(table: &str) -> Result<Recorded, String> {
        Recorded::parse(&format!("{HEAD}{table}")).map_err(|e| e.0)
    }

    #[test]
    fn reads_every_key_and_defaults_the_later_ones() {
        let r = parse(
            "model = \"m.json\"\nscheme = \"mrac\"\ncondition = \"hover\"\nsample_time = 0.001\n",
        )
        .unwrap();
        assert_eq!(r.model, "m.json");
        assert_eq!(r.scheme, Scheme::Mrac);
        assert_eq!(r.condition, "hover");
        assert_eq!(r.sample_time, 0.001);
        assert!(r.basis.is_empty() && r.patterns.is_none() && !r.compensator);
        assert_eq!(r.model_hash, None);
        assert_eq!((r.shift, r.gamma), (Q::from(1), 1.0));
        let r = parse(
            "model = \"m.json\"\nscheme = \"failure\"\ncondition = \"hover\"\nsample_time = 1\n\
             model_hash = \"38f2f7ff4bf5fab4\"\npatterns = \"{},{1},{1,4}\"\nbasis = [1.0, 2]\npole = \"5/2\"\ncompensator = true\ngamma = 0.5\n",
        )
        .unwrap();
        assert_eq!(r.sample_time, 1.0);
        assert_eq!(r.patterns, Some(vec![vec![], vec![1], vec![1, 4]]));
        assert_eq!(r.basis, vec![1.0, 2.0]);
        assert_eq!(r.shift, Q::new(5, 2));
        assert!(r.compensator);
        assert_eq!(r.gamma, 0.5);
        assert_eq!(r.model_hash, Some(0x38f2_f7ff_4bf5_fab4));
    }

    #[test]
    fn names_the_key_that_is_missing_or_wrong() {
        let ok = "model = \"m\"\nscheme = \"mrac\"\ncondition = \"hover\"\n";
        assert_eq!(parse(ok).unwrap_err(), "metadata: no 'sample_time'");
        assert_eq!(
            Recorded::parse("[package]\nname = \"x\"\n").unwrap_err().0,
            "metadata: no 'model'"
        );
        let with = |extra: &str| parse(&format!("{ok}sample_time = 0.001\n{extra}")).unwrap_err();
        assert_eq!(
            parse(&format!("{ok}sample_time = \"fast\"\n")).unwrap_err(),
            "metadata: 'sample_time' is not a number"
        );
        assert_eq!(with("gamma = true"), "metadata: 'gamma' is not a number");
        assert_eq!(
            with("basis = [1.0, \"x\"]"),
            "metadata: 'basis' is not a number"
        );
        assert_eq!(with("pole = \"1.5.2\""), "metadata: 'pole' is not exact");
        assert_eq!(
            with("model_hash = \"0xfg\""),
            "metadata: 'model_hash' is not hexadecimal"
        );
        assert!(
            with("patterns = \"{0}\"").starts_with("metadata: patterns: '0' is not a rotor number")
        );
        let robust = |t: &str| with(&format!("robust = {{ {t} }}"));
        let all = "sigma = 0.1, radius = 4.0, balance = true, saturation_aware = true";
        assert_eq!(
            robust(&format!("dead_zone = nan, {all}")),
            "metadata: robust.dead_zone must lie in [0, 1]"
        );
        assert_eq!(
            robust(&format!("dead_zone = -1.0, {all}")),
            "metadata: robust.dead_zone must lie in [0, 1]"
        );
        assert_eq!(
            robust(
                "dead_zone = 0.001, sigma = 0.1, radius = inf, balance = true, saturation_aware = true"
            ),
            "metadata: robust.radius must lie in [0, 1000000]"
        );
        assert_eq!(
            robust(
                "dead_zone = 0.001, sigma = \"x\", radius = 4.0, balance = true, saturation_aware = true"
            ),
            "metadata: robust.sigma is not a number"
        );
        assert_eq!(
            robust("dead_zone = 0.001, sigma = 0.1, radius = 4.0, saturation_aware = true"),
            "metadata: robust.balance is missing"
        );
        assert!(
            Recorded::parse("[package\n")
                .unwrap_err()
                .0
                .starts_with("metadata: "),
            "a TOML syntax error is a metadata error"
        );
    }
}

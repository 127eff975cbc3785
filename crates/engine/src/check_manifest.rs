//! `rotorproof.toml`: the models a repository checks, their stored certificates and
//! the prove options of each (named after [`ProveRequest`]'s fields). Every mistake —
//! syntax, an unknown or duplicate key, a wrong type, a bad range — is one line naming
//! the file and its line.

use crate::input::{Format, read_text};
use crate::{DegRange, EngineError, ProveRequest};
use rotorproof_field::{NumberLimits, Q, quote};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// The file a directory is read through.
pub const MANIFEST_NAME: &str = "rotorproof.toml";

/// The whole file: `[[model]]` tables.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Manifest {
    #[serde(default)]
    model: Vec<ModelEntry>,
}

/// One `[[model]]`: its files and the prove options (each optional, as `prove`'s).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ModelEntry {
    path: String,
    certificate: Option<String>,
    #[serde(default, deserialize_with = "closed_degrees")]
    theta_deg: Option<(Q, Q)>,
    #[serde(default)]
    attitude_box: bool,
    #[serde(default)]
    failures: bool,
    max_failures: Option<usize>,
    #[serde(default, deserialize_with = "degree_range")]
    failures_psi: Option<DegRange>,
    #[serde(default)]
    cruise_y: bool,
    #[serde(default, deserialize_with = "degree_range")]
    phi_deg: Option<DegRange>,
    #[serde(default, deserialize_with = "rates")]
    climb: Option<(Q, Q)>,
    #[serde(default)]
    compensated: bool,
}

/// A model to check: its file, its certificate, and the prove options the manifest
/// states (`None` without a manifest).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Entry {
    pub model: PathBuf,
    pub certificate: PathBuf,
    pub options: Option<ProveRequest>,
}

/// The entries of `DIR/rotorproof.toml`, paths relative to DIR.
pub(crate) fn read_manifest(path: &Path) -> Result<Vec<Entry>, EngineError> {
    let text = read_text(path, Format::CheckManifest)?;
    let manifest: Manifest =
        toml::from_str(&text).map_err(|e| EngineError::Input(one_line(path, &text, &e)))?;
    // A manifest that lists nothing would pass every CI run while checking nothing.
    if manifest.model.is_empty() {
        return Err(EngineError::Input(format!(
            "{}: lists no [[model]]",
            path.display()
        )));
    }
    let dir = path.parent().unwrap_or(Path::new(""));
    Ok(manifest.model.into_iter().map(|m| entry(dir, m)).collect())
}

fn entry(dir: &Path, m: ModelEntry) -> Entry {
    let model = dir.join(&m.path);
    let certificate = m
        .certificate
        .as_ref()
        .map_or_else(|| certificate_beside(&model), |c| dir.join(c));
    let mut options = ProveRequest::new(crate::Source::File(model.clone()));
    options.theta_deg = m.theta_deg;
    options.attitude_box = m.attitude_box;
    options.failures = m.failures || m.max_failures.is_some() || m.failures_psi.is_some();
    options.max_failures = m.max_failures;
    options.failures_psi = m.failures_psi;
    options.cruise_y = m.cruise_y || m.phi_deg.is_some();
    options.phi_deg = m.phi_deg;
    options.climb = m.climb;
    options.compensated = m.compensated;
    Entry {
        model,
        certificate,
        options: Some(options),
    }
}

/// `X.json`'s certificate: `X.cert.json` beside it.
pub(crate) fn certificate_beside(model: &Path) -> PathBuf {
    let stem = model.file_stem().map_or_else(Default::default, |s| {
        let mut s = s.to_os_string();
        s.push(".cert.json");
        s
    });
    model.with_file_name(stem)
}

/// `FILE: line N: problem`, toml's multi-line message condensed to its first line.
fn one_line(path: &Path, text: &str, e: &toml::de::Error) -> String {
    let line = e.span().map(|s| {
        1 + text.as_bytes()[..s.start.min(text.len())]
            .iter()
            .filter(|&&b| b == b'\n')
            .count()
    });
    let problem: Vec<&str> = e
        .message()
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    let at = line.map_or(String::new(), |l| format!("line {l}: "));
    let problem = problem.join("; ");
    // toml lists every key of the table; the line stays short and points at the list.
    let problem = match problem.split_once(", expected one of ") {
        Some((head, _)) => format!("{head} (the keys are in docs/ci.md)"),
        None => problem,
    };
    format!("{}: {at}{problem}", path.display())
}

fn exact(s: &str) -> Result<Q, String> {
    Q::parse_within(s.trim(), &NumberLimits::INPUT).map_err(|e| e.to_string())
}

/// "LO,HI" with LO ≤ HI.
fn pair(s: &str) -> Result<(Q, Q), String> {
    let (lo, hi) = s
        .split_once(',')
        .ok_or_else(|| format!("{} is not \"LO,HI\"", quote(s)))?;
    let (lo, hi) = (exact(lo)?, exact(hi)?);
    if lo > hi {
        return Err(format!("need LO <= HI (got {})", quote(s)));
    }
    Ok((lo, hi))
}

fn in_half_turn(lo: &Q, hi: &Q) -> bool {
    *lo > Q::from(-180) && *hi < Q::from(180)
}

/// A string field parsed by `parse`, its problem reported at the value.
fn parsed<'de, D, T>(d: D, parse: fn(&str) -> Result<T, String>) -> Result<Option<T>, D::Error>
where
    D: serde::Deserializer<'de>,
{
    let s = String::deserialize(d)?;
    parse(&s).map(Some).map_err(serde::de::Error::custom)
}

/// "LO,HI" closed degrees, −180 < LO ≤ HI < 180 (`theta_deg`).
fn closed_degrees<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<(Q, Q)>, D::Error> {
    parsed(d, |s| {
        let (lo, hi) = pair(s)?;
        if !in_half_turn(&lo, &hi) {
            return Err(format!("need -180 < LO <= HI < 180 (got {})", quote(s)));
        }
        Ok((lo, hi))
    })
}

/// "LO,HI" closed or "(LO,HI)" open degrees (`failures_psi`, `phi_deg`).
fn degree_range<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<DegRange>, D::Error> {
    parsed(d, |s| {
        let t = s.trim();
        let inner = t.strip_prefix('(').and_then(|x| x.strip_suffix(')'));
        let (lo, hi) = pair(inner.unwrap_or(t))?;
        let open = inner.is_some();
        if !in_half_turn(&lo, &hi) || (open && lo == hi) {
            return Err(format!(
                "need -180 < LO <= HI < 180, LO < HI when open (got {})",
                quote(s)
            ));
        }
        Ok((lo, open, hi, open))
    })
}

/// "LO,HI" m/s (`climb`).
fn rates<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<(Q, Q)>, D::Error> {
    parsed(d, pair)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reads `text` from a directory of its own (the tests run in parallel threads).
    fn read(text: &str) -> Result<Vec<Entry>, String> {
        static CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let call = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let dir =
            std::env::temp_dir().join(format!("rotorproof-manifest-{}-{call}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(MANIFEST_NAME);
        std::fs::write(&path, text).unwrap();
        read_manifest(&path).map_err(|e| {
            let e = e.to_string();
            e[e.find(MANIFEST_NAME).unwrap()..].to_string()
        })
    }

    #[test]
    fn entries_take_their_options_and_certificates() {
        let e = read(
            "[[model]]\npath = \"a/hexa.json\"\nmax_failures = 2\nphi_deg = \"(-60,60)\"\n\
             [[model]]\npath = \"quad.json\"\ncertificate = \"c/q.json\"\n",
        )
        .unwrap();
        assert_eq!(e.len(), 2);
        assert!(e[0].certificate.ends_with("a/hexa.cert.json"));
        let o = e[0].options.as_ref().unwrap();
        assert!(o.failures && o.cruise_y && o.max_failures == Some(2));
        assert_eq!(o.phi_deg, Some((Q::from(-60), true, Q::from(60), true)));
        assert!(e[1].certificate.ends_with("c/q.json"));
        assert_eq!(e[1].options.as_ref().unwrap().theta_deg, None);
    }

    #[test]
    fn a_manifest_that_lists_no_model_is_refused() {
        for text in ["", "# nothing\n"] {
            let e = read(text).unwrap_err();
            assert!(e.ends_with("lists no [[model]]"), "{e}");
        }
    }

    #[test]
    fn every_mistake_is_one_line_with_its_line_number() {
        for (text, line, says) in [
            (
                "[[model]]\npath = \"a.json\"\nfailure = true\n",
                3,
                "unknown field `failure`",
            ),
            (
                "[[model]]\npath = \"a.json\"\npath = \"b.json\"\n",
                3,
                "duplicate key",
            ),
            (
                "[[model]]\npath = \"a.json\"\nfailures = 1\n",
                3,
                "expected a boolean",
            ),
            (
                "[[model]]\npath = \"a.json\"\n\nclimb = \"3,1\"\n",
                4,
                "need LO <= HI",
            ),
            (
                "[[model]]\npath = \"a.json\"\ntheta_deg = \"-190,3\"\n",
                3,
                "-180 < LO",
            ),
            ("[[model]\npath = \"a.json\"\n", 1, ""),
            (
                "[[model]]\ncertificate = \"a.json\"\n",
                1,
                "missing field `path`",
            ),
        ] {
            let e = read(text).unwrap_err();
            assert!(
                e.starts_with(&format!("{MANIFEST_NAME}: line {line}: ")),
                "{e}"
            );
            assert!(e.contains(says) && !e.contains('\n'), "{e}");
            assert!(
                e.chars().count() <= 92,
                "{e}: longer than an error line may be"
            );
        }
    }
}

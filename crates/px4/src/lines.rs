//! Bytes → parameters: the two file formats, their detection, comments and annotations.

use crate::{MAX_FILE_BYTES, MAX_LINE_BYTES, Px4Error};
use rotorproof_field::{NumberLimits, Q23, quote};
use std::collections::BTreeMap;

/// Which kind of PX4 file was read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// An airframe script: `param set-default NAME VALUE` lines.
    AirframeScript,
    /// A QGroundControl parameter file: `VEHICLE<TAB>COMPONENT<TAB>NAME<TAB>VALUE<TAB>TYPE`.
    QgcParams,
}

impl Format {
    pub fn describe(self) -> &'static str {
        match self {
            Format::AirframeScript => "a PX4 airframe script (param set-default lines)",
            Format::QgcParams => "a QGroundControl parameter file (.params)",
        }
    }
}

/// One parameter as written.
#[derive(Clone, Debug)]
pub(crate) struct Param {
    pub value: String,
    pub line: usize,
}

/// A `# rotorproof-exact NAME = VALUE` annotation.
#[derive(Clone, Debug)]
pub(crate) struct Exact {
    pub value: Q23,
    pub line: usize,
}

/// A file's parameters, by name.
#[derive(Debug)]
pub(crate) struct Lines {
    pub format: Format,
    pub name: Option<String>,
    pub params: BTreeMap<String, Param>,
    pub exact: BTreeMap<String, Exact>,
    /// Parameters set more than once, with the first line that set them (`params` holds the
    /// last, as the shell leaves it).
    pub duplicates: BTreeMap<String, usize>,
    /// Non-blank lines that are neither comments nor parameter assignments.
    pub other: usize,
}

/// The option flags of PX4's `param set`/`param set-default` this reader accepts.
const FLAGS: [&str; 2] = ["-s", "-c"];

enum Kind {
    BadFlag(String),
    Blank,
    Comment,
    Script(String, String),
    Qgc(String, String),
    Other,
}

/// PX4's parameter names: at most 16 characters of A–Z, a–z, 0–9 and '_'.
fn valid_name(s: &str) -> bool {
    (1..=16).contains(&s.len()) && s.bytes().all(|b| b.is_ascii_alphanumeric() || b == b'_')
}

fn classify(line: &str) -> Kind {
    let t = line.trim();
    if t.is_empty() {
        return Kind::Blank;
    }
    if t.starts_with('#') {
        return Kind::Comment;
    }
    let tabs: Vec<&str> = t.split('\t').collect();
    if tabs.len() == 5 && tabs[..2].iter().all(|f| f.trim().parse::<u32>().is_ok()) {
        return Kind::Qgc(tabs[2].trim().to_string(), tabs[3].trim().to_string());
    }
    let words: Vec<&str> = t.split_whitespace().collect();
    if words.len() >= 2 && words[0] == "param" && matches!(words[1], "set-default" | "set") {
        // PX4's `param` takes option flags before the name (`-s`: no error when the
        // parameter does not exist); they change nothing of the value.
        let flags = words[2..].iter().take_while(|w| w.starts_with('-')).count();
        if let Some(bad) = words[2..2 + flags].iter().find(|w| !FLAGS.contains(w)) {
            return Kind::BadFlag(bad.to_string());
        }
        let words = &words[2 + flags..];
        // After NAME VALUE: PX4's optional `fail`, or a shell comment; anything else is an
        // error for the caller.
        let value = match words.get(2) {
            Some(w) if !w.starts_with('#') && *w != "fail" => String::new(),
            _ => words.get(1).map_or_else(String::new, |v| v.to_string()),
        };
        return Kind::Script(words.first().unwrap_or(&"").to_string(), value);
    }
    Kind::Other
}

pub(crate) fn split(bytes: &[u8], source: &str) -> Result<Lines, Px4Error> {
    let err = |line: Option<usize>, param: Option<&str>, problem: String| Px4Error {
        source: source.to_string(),
        line,
        param: param.map(str::to_string),
        problem,
    };
    let kinds: Vec<(usize, &str, Kind)> = text_lines(bytes, &err)?
        .into_iter()
        .map(|(n, l)| (n, l, classify(l)))
        .collect();
    let mut out = Lines {
        format: format_of(&kinds, &err)?,
        name: None,
        params: BTreeMap::new(),
        exact: BTreeMap::new(),
        duplicates: BTreeMap::new(),
        other: 0,
    };
    for (n, line, kind) in kinds {
        take(n, line, kind, &mut out, &err)?;
    }
    Ok(out)
}

/// The numbered lines of the file (`\r\n` or `\n`), within the size limits, NUL-free UTF-8.
fn text_lines<'a>(
    bytes: &'a [u8],
    err: &impl Fn(Option<usize>, Option<&str>, String) -> Px4Error,
) -> Result<Vec<(usize, &'a str)>, Px4Error> {
    if bytes.len() > MAX_FILE_BYTES {
        return Err(err(
            None,
            None,
            format!(
                "{} bytes: a PX4 file is at most {MAX_FILE_BYTES} bytes (1 MiB)",
                bytes.len()
            ),
        ));
    }
    let mut text_lines = Vec::new();
    for (i, raw) in bytes.split(|&b| b == b'\n').enumerate() {
        let n = i + 1;
        let raw = raw.strip_suffix(b"\r").unwrap_or(raw);
        if raw.len() > MAX_LINE_BYTES {
            return Err(err(
                Some(n),
                None,
                format!(
                    "line of {} bytes: at most {MAX_LINE_BYTES} bytes a line",
                    raw.len()
                ),
            ));
        }
        if raw.contains(&0) {
            return Err(err(
                Some(n),
                None,
                "binary data (a NUL byte): not a PX4 text file".into(),
            ));
        }
        let line =
            std::str::from_utf8(raw).map_err(|_| err(Some(n), None, "not UTF-8 text".into()))?;
        text_lines.push((n, line));
    }
    Ok(text_lines)
}

/// The file's format: airframe-script lines or QGroundControl lines, never both, never neither.
fn format_of(
    kinds: &[(usize, &str, Kind)],
    err: &impl Fn(Option<usize>, Option<&str>, String) -> Px4Error,
) -> Result<Format, Px4Error> {
    let first_script = kinds
        .iter()
        .find(|k| matches!(k.2, Kind::Script(..) | Kind::BadFlag(_)))
        .map(|k| k.0);
    let first_qgc = kinds
        .iter()
        .find(|k| matches!(k.2, Kind::Qgc(..)))
        .map(|k| k.0);
    match (first_script, first_qgc) {
        (Some(a), Some(b)) => Err(err(
            Some(a.max(b)),
            None,
            format!(
                "mixes airframe-script lines (first at line {a}) and QGroundControl lines \
                 (first at line {b})"
            ),
        )),
        (Some(_), None) => Ok(Format::AirframeScript),
        (None, Some(_)) => Ok(Format::QgcParams),
        (None, None) => Err(err(
            None,
            None,
            "no PX4 parameters: expected 'param set-default NAME VALUE' lines (an airframe \
             script) or tab-separated 'VEHICLE COMPONENT NAME VALUE TYPE' lines (a \
             QGroundControl .params file)"
                .into(),
        )),
    }
}

/// Line `n` (of kind `kind`) into `out`, or why it cannot be read.
fn take(
    n: usize,
    line: &str,
    kind: Kind,
    out: &mut Lines,
    err: &impl Fn(Option<usize>, Option<&str>, String) -> Px4Error,
) -> Result<(), Px4Error> {
    match kind {
        Kind::Blank => Ok(()),
        Kind::BadFlag(flag) => Err(err(
            Some(n),
            None,
            format!(
                "{} is not an option of PX4's param command this reader knows ({})",
                quote(&flag),
                FLAGS.join(", ")
            ),
        )),
        Kind::Comment => comment(line.trim(), n, out, err),
        Kind::Other if out.format == Format::QgcParams => Err(err(
            Some(n),
            None,
            format!(
                "{} is not a QGroundControl parameter line \
                 (VEHICLE<TAB>COMPONENT<TAB>NAME<TAB>VALUE<TAB>TYPE)",
                quote(line.trim())
            ),
        )),
        Kind::Other => {
            out.other += 1;
            Ok(())
        }
        Kind::Script(name, value) | Kind::Qgc(name, value) => param(n, name, value, out, err),
    }
}

/// A parameter set on line `n`: a valid name with a value.
fn param(
    n: usize,
    name: String,
    value: String,
    out: &mut Lines,
    err: &impl Fn(Option<usize>, Option<&str>, String) -> Px4Error,
) -> Result<(), Px4Error> {
    if !valid_name(&name) {
        return Err(err(
            Some(n),
            None,
            format!(
                "{} is not a PX4 parameter name (1 to 16 of A-Z, 0-9, _)",
                quote(&name)
            ),
        ));
    }
    if value.is_empty() {
        return Err(err(
            Some(n),
            Some(&name),
            "expected 'param set-default NAME VALUE' (one value)".into(),
        ));
    }
    // The shell runs every line: a parameter set again takes the later value.
    if let Some(first) = out.params.get(&name) {
        out.duplicates.entry(name.clone()).or_insert(first.line);
    }
    out.params.insert(name, Param { value, line: n });
    Ok(())
}

/// `# @name …` (the first one names the airframe) and `# rotorproof-exact NAME = VALUE`.
fn comment(
    t: &str,
    n: usize,
    out: &mut Lines,
    err: &impl Fn(Option<usize>, Option<&str>, String) -> Px4Error,
) -> Result<(), Px4Error> {
    let body = t.trim_start_matches('#').trim();
    if let Some(name) = body.strip_prefix("@name")
        && (name.is_empty() || name.starts_with(char::is_whitespace))
    {
        if out.name.is_none() && !name.trim().is_empty() {
            out.name = Some(name.trim().to_string());
        }
        return Ok(());
    }
    let Some(rest) = body.strip_prefix("rotorproof-exact") else {
        return Ok(());
    };
    let Some((name, value)) = rest.split_once('=') else {
        return Err(err(
            Some(n),
            None,
            "expected '# rotorproof-exact NAME = VALUE'".into(),
        ));
    };
    let name = name.trim();
    if !valid_name(name) {
        return Err(err(
            Some(n),
            None,
            format!(
                "rotorproof-exact: {} is not a PX4 parameter name",
                quote(name)
            ),
        ));
    }
    let value = Q23::parse_within(value.trim(), &NumberLimits::INPUT)
        .map_err(|e| err(Some(n), Some(name), format!("rotorproof-exact: {e}")))?;
    if let Some(first) = out.exact.get(name) {
        return Err(err(
            Some(n),
            Some(name),
            format!(
                "rotorproof-exact given twice, on lines {} and {n}",
                first.line
            ),
        ));
    }
    out.exact.insert(name.to_string(), Exact { value, line: n });
    Ok(())
}

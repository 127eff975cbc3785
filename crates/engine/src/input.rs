//! Reading the files a request names. Every reader stops at its format's limit
//! while it reads (`Read::take(limit + 1)`), so a device (`/dev/zero`), a FIFO or
//! an endless stream costs at most the limit in memory and time, and text is
//! checked for UTF-8 as it arrives, so binary input is refused after its first
//! chunk. docs/limits.md lists these limits with the others.

use crate::EngineError;
use rotorproof_airframe::{Airframe, builtin, parse_model};
use std::io::{ErrorKind, Read};
use std::path::Path;

/// A model file (JSON): the strict reader's input limit.
pub const MODEL_MAX_BYTES: usize = rotorproof_json::Limits::INPUT.max_bytes;
/// A scenario file (JSON).
pub const SCENARIO_MAX_BYTES: usize = rotorproof_json::Limits::INPUT.max_bytes;
/// A certificate (JSON): the octocopter ones are about 1 MB.
pub const CERTIFICATE_MAX_BYTES: usize = rotorproof_json::Limits::CERTIFICATE.max_bytes;
/// A PX4 airframe script or QGroundControl `.params` file.
pub const PX4_MAX_BYTES: usize = rotorproof_flightstack::PX4_MAX_BYTES;
/// An ArduPilot FRAME_CLASS 15 Lua script.
pub const LUA_SCRIPT_MAX_BYTES: usize = rotorproof_flightstack::LUA_SCRIPT_MAX_BYTES;
/// The Cargo.toml of a previous `generate` output (a generated one is about 1 kB).
pub const MANIFEST_MAX_BYTES: usize = 1 << 16;
/// A `rotorproof.toml` of `check` (a few lines per model).
pub const CHECK_MANIFEST_MAX_BYTES: usize = 1 << 20;

/// The formats read from files, each with its size limit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Format {
    Model,
    Scenario,
    Certificate,
    Px4,
    LuaScript,
    Manifest,
    CheckManifest,
}

impl Format {
    fn max_bytes(self) -> usize {
        match self {
            Format::Model => MODEL_MAX_BYTES,
            Format::Scenario => SCENARIO_MAX_BYTES,
            Format::Certificate => CERTIFICATE_MAX_BYTES,
            Format::Px4 => PX4_MAX_BYTES,
            Format::LuaScript => LUA_SCRIPT_MAX_BYTES,
            Format::Manifest => MANIFEST_MAX_BYTES,
            Format::CheckManifest => CHECK_MANIFEST_MAX_BYTES,
        }
    }

    fn name(self) -> &'static str {
        match self {
            Format::Model => "a model file",
            Format::Scenario => "a scenario",
            Format::Certificate => "a certificate",
            Format::Px4 => "a PX4 file",
            Format::LuaScript => "an ArduPilot script",
            Format::Manifest => "a generated Cargo.toml",
            Format::CheckManifest => "a rotorproof.toml",
        }
    }

    fn too_large(self, path: &Path) -> EngineError {
        let max = self.max_bytes();
        EngineError::Input(format!(
            "{}: exceeds {max} bytes, the limit of {} ({})",
            path.display(),
            self.name(),
            binary_size(max)
        ))
    }
}

/// "4 MiB", "64 KiB".
fn binary_size(bytes: usize) -> String {
    match bytes {
        b if b >= 1 << 20 => format!("{} MiB", b >> 20),
        b => format!("{} KiB", b >> 10),
    }
}

/// Reads at most the format's limit of bytes (an error beyond it).
pub(crate) fn read_bytes(path: &Path, format: Format) -> Result<Vec<u8>, EngineError> {
    let mut bytes = Vec::new();
    read_chunks(path, format, |_| Ok(()), &mut bytes)?;
    Ok(bytes)
}

/// Reads UTF-8 text within the format's limit; invalid UTF-8 is refused as soon as
/// it is read.
pub(crate) fn read_text(path: &Path, format: Format) -> Result<String, EngineError> {
    let mut bytes = Vec::new();
    let mut valid = 0;
    let not_utf8 = || EngineError::Input(format!("{}: not UTF-8 text", path.display()));
    read_chunks(
        path,
        format,
        |buf| {
            // A code point split across two reads is checked with the next one.
            match std::str::from_utf8(&buf[valid..]) {
                Ok(_) => valid = buf.len(),
                Err(e) if e.error_len().is_none() => valid += e.valid_up_to(),
                Err(_) => return Err(not_utf8()),
            }
            Ok(())
        },
        &mut bytes,
    )?;
    String::from_utf8(bytes).map_err(|_| not_utf8())
}

/// Reads `path` chunk by chunk into `out`, calling `check` on what is read so far
/// after each chunk, and stops one byte past the limit.
fn read_chunks(
    path: &Path,
    format: Format,
    mut check: impl FnMut(&[u8]) -> Result<(), EngineError>,
    out: &mut Vec<u8>,
) -> Result<(), EngineError> {
    let max = format.max_bytes();
    let file = std::fs::File::open(path).map_err(|e| EngineError::read(path, e))?;
    // A regular file's length sizes the buffer once; a stream grows it.
    let hint = file.metadata().map_or(0, |m| m.len());
    out.reserve(usize::try_from(hint).unwrap_or(max).min(max + 1));
    let mut reader = file.take(max as u64 + 1);
    let mut chunk = vec![0u8; 64 << 10];
    loop {
        let n = match reader.read(&mut chunk) {
            Ok(0) => return Ok(()),
            Ok(n) => n,
            Err(e) if e.kind() == ErrorKind::Interrupted => continue,
            Err(e) => return Err(EngineError::read(path, e)),
        };
        out.extend_from_slice(&chunk[..n]);
        if out.len() > max {
            return Err(format.too_large(path));
        }
        check(out)?;
    }
}

/// The airframe and where it came from ("built-in", or the file as given).
pub fn load(source: &crate::Source) -> Result<(Airframe, String), EngineError> {
    match source {
        crate::Source::Builtin { frame, arrangement } => builtin(frame, arrangement)
            .map(|a| (a, "built-in".to_string()))
            .map_err(EngineError::input),
        crate::Source::File(path) => {
            let shown = path.display().to_string();
            let text = read_text(path, Format::Model)?;
            parse_model(&text)
                .map(|a| (a, shown.clone()))
                .map_err(|e| EngineError::Input(format!("{shown}: {e}")))
        }
    }
}

/// A model file's airframe.
pub(crate) fn load_file(path: &Path) -> Result<Airframe, EngineError> {
    load(&crate::Source::File(path.to_path_buf())).map(|(a, _)| a)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(name: &str, bytes: &[u8]) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("rotorproof-input-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        path
    }

    #[test]
    fn a_code_point_split_between_reads_is_text() {
        // 'é' is two bytes; the first chunk ends between them.
        let text = format!("{}é{}", "a".repeat((64 << 10) - 1), "b".repeat(10));
        let path = file("split.txt", text.as_bytes());
        assert_eq!(read_text(&path, Format::Model).unwrap(), text);
    }

    #[test]
    fn the_limit_is_inclusive_and_one_byte_more_is_refused() {
        let at = file("at.toml", &vec![b'#'; MANIFEST_MAX_BYTES]);
        assert_eq!(
            read_bytes(&at, Format::Manifest).unwrap().len(),
            MANIFEST_MAX_BYTES
        );
        let over = file("over.toml", &vec![b'#'; MANIFEST_MAX_BYTES + 1]);
        let e = read_text(&over, Format::Manifest).unwrap_err().to_string();
        assert!(
            e.ends_with(": exceeds 65536 bytes, the limit of a generated Cargo.toml (64 KiB)"),
            "{e}"
        );
    }

    #[test]
    fn invalid_or_truncated_utf8_is_refused() {
        for (name, bytes) in [
            ("bad.txt", &b"ok \xff ok"[..]),
            ("cut.txt", &b"ok \xc3"[..]),
        ] {
            let e = read_text(&file(name, bytes), Format::Model)
                .unwrap_err()
                .to_string();
            assert!(e.ends_with(&format!("{name}: not UTF-8 text")), "{e}");
        }
    }
}

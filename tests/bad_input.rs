//! Every bad input of tests/data/bad_input.json: exit code 2, one line naming
//! the field and the problem, never a panic, never a hang.

use crate::common;

use serde_json::Value;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// Longest acceptable error line (the value it quotes is at most ~80 characters; an
/// unknown command's line lists the 15 commands, about 210).
const MAX_LINE: usize = 240;
/// Every case must finish within this (generous: a hang guard, not a speed target).
const MAX_SECONDS: f64 = 5.0;

/// A line's length without the temporary directory it names (not part of the message).
fn line_length(line: &str, dir: &std::path::Path) -> usize {
    line.replace(&dir.display().to_string(), "").chars().count()
}

/// `[before, unit, times, after]` → before + unit×times + after (long values are built, not committed).
fn long_text(spec: &Value) -> String {
    let part = |i: usize| spec[i].as_str().unwrap_or_default();
    format!(
        "{}{}{}",
        part(0),
        part(1).repeat(spec[2].as_u64().unwrap() as usize),
        part(3)
    )
}

/// Runs the binary, killing it after 60 s so that a hang fails the test instead of stalling it.
fn run_guarded(args: &[&str]) -> (Output, f64) {
    let start = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_rotorproof"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the rotorproof binary runs");
    while child.try_wait().unwrap().is_none() && start.elapsed() < Duration::from_secs(60) {
        std::thread::sleep(Duration::from_millis(5));
    }
    let _ = child.kill();
    let out = child.wait_with_output().unwrap();
    (out, start.elapsed().as_secs_f64())
}

fn patch(base: &mut Value, case: &Value) {
    for path in case["remove"].as_array().into_iter().flatten() {
        let keys: Vec<&str> = path.as_str().unwrap().split('.').collect();
        let (last, parents) = keys.split_last().unwrap();
        let obj = parents.iter().fold(&mut *base, |v, k| &mut v[*k]);
        obj.as_object_mut().unwrap().remove(*last);
    }
    for (path, value) in case["set"].as_object().into_iter().flatten() {
        let target = path.split('.').fold(&mut *base, |v, k| &mut v[k]);
        *target = value.clone();
    }
    // [before, unit, times, after(, "number")]: a long string, or a JSON number when marked so.
    for (path, spec) in case["set_long"].as_object().into_iter().flatten() {
        let target = path.split('.').fold(&mut *base, |v, k| &mut v[k]);
        let text = long_text(spec);
        *target = if spec[4] == "number" {
            Value::Number(text.parse().unwrap())
        } else {
            Value::String(text)
        };
    }
}

fn args_for(case: &Value, dir: &std::path::Path, i: usize) -> Vec<String> {
    if let Some(args) = case["args"].as_array() {
        return args
            .iter()
            .map(|a| a.as_str().unwrap().to_string())
            .collect();
    }
    let mut text = match (case["text"].as_str(), case.get("text_long")) {
        (Some(t), _) => t.to_string(),
        (None, Some(spec)) => long_text(spec),
        (None, None) => {
            let base = std::fs::read_to_string(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/models/hexa-nnppnp.json"
            ))
            .unwrap();
            let mut model: Value = serde_json::from_str(&base).unwrap();
            patch(&mut model, case);
            serde_json::to_string_pretty(&model).unwrap()
        }
    };
    // Text edits a Value cannot express (a key given twice).
    for pair in case["replace"].as_array().into_iter().flatten() {
        let (from, to) = (pair[0].as_str().unwrap(), pair[1].as_str().unwrap());
        assert!(
            text.contains(from),
            "replace: {from:?} not in the model text"
        );
        text = text.replacen(from, to, 1);
    }
    let file = dir.join(format!("case{i}.json"));
    std::fs::write(&file, text).unwrap();
    // 'command' runs another subcommand on the file (["import", "px4"]); default verify.
    let mut args: Vec<String> = match case["command"].as_array() {
        Some(c) => c.iter().map(|a| a.as_str().unwrap().to_string()).collect(),
        None => vec!["verify".into()],
    };
    args.push(file.display().to_string());
    args
}

#[test]
fn bad_input_is_a_one_line_error_with_exit_code_2() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/bad_input.json"
    ))
    .unwrap();
    let table: Value = serde_json::from_str(&text).unwrap();
    let dir = std::env::temp_dir().join(format!("rotorproof-bad-input-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut failures = Vec::new();
    for (i, case) in table["cases"].as_array().unwrap().iter().enumerate() {
        let name = case["name"].as_str().unwrap();
        let args = args_for(case, &dir, i);
        let argv: Vec<&str> = args.iter().map(String::as_str).collect();
        let (out, seconds) = run_guarded(&argv);
        let err = common::stderr(&out);
        let lines: Vec<&str> = err.lines().collect();
        let wanted: Vec<&str> = case["error"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s.as_str().unwrap())
            .collect();
        let ok = out.status.code() == Some(2)
            && lines.len() == 1
            && line_length(lines[0], &dir) <= MAX_LINE
            && seconds < MAX_SECONDS
            && !err.contains("panicked")
            && wanted.iter().all(|w| err.contains(w));
        if !ok {
            let shown: String = err.chars().take(400).collect();
            failures.push(format!(
                "{name}: exit {:?} after {seconds:.2} s, stderr {shown:?}, wanted {wanted:?}",
                out.status.code()
            ));
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        failures.is_empty(),
        "{} case(s) failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// A 10 MB number is refused by the file-size bound, a 3 MB one by the number
/// bound; either way the error is one short line, at once.
#[test]
fn huge_numbers_are_refused_quickly_in_one_short_line() {
    let dir = std::env::temp_dir().join(format!("rotorproof-huge-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let base = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/models/hexa-nnppnp.json"
    ))
    .unwrap();
    for (digits, wanted) in [
        (10_000_000, "exceeds 4194304 bytes"),
        (3_000_000, "mass: '99999999"),
    ] {
        let file = dir.join(format!("huge{digits}.json"));
        std::fs::write(
            &file,
            base.replacen(
                "\"mass\": \"2\"",
                &format!("\"mass\": {}", "9".repeat(digits)),
                1,
            ),
        )
        .unwrap();
        let (out, seconds) = run_guarded(&["verify", file.to_str().unwrap()]);
        let err = common::stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{digits}: {err:.300}");
        assert!(
            err.lines().count() == 1 && line_length(&err, &dir) <= MAX_LINE && err.contains(wanted),
            "{digits}: {err:.300}"
        );
        assert!(seconds < MAX_SECONDS, "{digits} digits took {seconds:.1} s");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Longest acceptable line for an endless input (its path is short).
const MAX_ENDLESS_LINE: usize = 100;
/// A reader stops at its limit in well under a second; slack for a loaded machine.
const MAX_ENDLESS_SECONDS: f64 = 3.0;

/// The engine's documented limit a case of tests/data/endless_input.json names.
fn limit_named(name: &str) -> usize {
    match name {
        "MODEL_MAX_BYTES" => rotorproof_engine::MODEL_MAX_BYTES,
        "SCENARIO_MAX_BYTES" => rotorproof_engine::SCENARIO_MAX_BYTES,
        "CERTIFICATE_MAX_BYTES" => rotorproof_engine::CERTIFICATE_MAX_BYTES,
        "PX4_MAX_BYTES" => rotorproof_engine::PX4_MAX_BYTES,
        "LUA_SCRIPT_MAX_BYTES" => rotorproof_engine::LUA_SCRIPT_MAX_BYTES,
        other => panic!("endless_input.json: unknown limit {other}"),
    }
}

/// A FIFO and a thread that fills it with spaces (valid text, valid JSON
/// whitespace) until its reader closes it.
struct EndlessFifo {
    path: std::path::PathBuf,
    opened: std::sync::Arc<std::sync::atomic::AtomicBool>,
    writer: Option<std::thread::JoinHandle<()>>,
}

impl EndlessFifo {
    fn new(path: std::path::PathBuf) -> EndlessFifo {
        use std::io::Write;
        use std::sync::atomic::Ordering;
        let _ = std::fs::remove_file(&path);
        let made = Command::new("mkfifo")
            .arg(&path)
            .status()
            .expect("mkfifo runs");
        assert!(made.success(), "mkfifo {}", path.display());
        let opened = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
        let (p, flag) = (path.clone(), opened.clone());
        let writer = std::thread::spawn(move || {
            // Blocks until a reader opens the FIFO.
            let Ok(mut f) = std::fs::OpenOptions::new().write(true).open(&p) else {
                return;
            };
            flag.store(true, Ordering::SeqCst);
            let chunk = vec![b' '; 64 << 10];
            // Ends with EPIPE once the reader is gone (the test harness ignores SIGPIPE).
            while f.write_all(&chunk).is_ok() {}
        });
        EndlessFifo {
            path,
            opened,
            writer: Some(writer),
        }
    }

    /// Ends the writer: if no reader ever opened the FIFO, this test opens and closes it.
    fn finish(mut self) {
        if !self.opened.load(std::sync::atomic::Ordering::SeqCst) {
            drop(std::fs::File::open(&self.path));
        }
        self.writer.take().unwrap().join().unwrap();
        let _ = std::fs::remove_file(&self.path);
    }
}

/// Every file reader, fed /dev/zero, /dev/urandom and an endless FIFO, stops at its
/// documented limit while reading: exit 2, one short line, within seconds.
#[cfg(unix)]
#[test]
fn endless_inputs_stop_at_the_documented_limit() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/endless_input.json"
    ))
    .unwrap();
    let table: Value = serde_json::from_str(&text).unwrap();
    let limits_doc =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/limits.md")).unwrap();
    let dir = std::env::temp_dir().join(format!("rotorproof-endless-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let fifo_path = dir.join("endless-fifo");
    let (mut failures, mut slowest) = (Vec::new(), (0.0, String::new()));
    for (i, case) in table["cases"].as_array().unwrap().iter().enumerate() {
        let name = case["name"].as_str().unwrap();
        let limit_name = case["limit"].as_str().unwrap();
        let limit = limit_named(limit_name);
        let documented = format!("rotorproof_engine::{limit_name}");
        assert!(
            limits_doc.contains(&documented),
            "docs/limits.md: {documented}"
        );
        let exceeds = format!("exceeds {limit} bytes");
        let bytes = case["bytes"].as_bool().unwrap_or(false);
        for source in ["/dev/zero", "/dev/urandom", "fifo"] {
            let fifo = (source == "fifo").then(|| EndlessFifo::new(fifo_path.clone()));
            let input = fifo
                .as_ref()
                .map_or(source.to_string(), |f| f.path.display().to_string());
            let out_dir = dir.join(format!("out{i}"));
            let args: Vec<String> = case["args"]
                .as_array()
                .unwrap()
                .iter()
                .map(|a| match a.as_str().unwrap() {
                    "INPUT" => input.clone(),
                    "OUT" => out_dir.display().to_string(),
                    a => a.to_string(),
                })
                .collect();
            let argv: Vec<&str> = args.iter().map(String::as_str).collect();
            let (out, seconds) = run_guarded(&argv);
            if let Some(f) = fifo {
                f.finish();
            }
            let err = common::stderr(&out);
            let lines: Vec<&str> = err.lines().collect();
            let wanted = if source == "/dev/urandom" && !bytes {
                "not UTF-8 text"
            } else {
                exceeds.as_str()
            };
            let ok = out.status.code() == Some(2)
                && lines.len() == 1
                && line_length(lines[0], &dir) <= MAX_ENDLESS_LINE
                && seconds < MAX_ENDLESS_SECONDS
                && lines[0].contains(&input)
                && lines[0].contains(wanted);
            if !ok {
                let shown: String = err.chars().take(300).collect();
                failures.push(format!(
                    "{name} on {source}: exit {:?} after {seconds:.2} s, stderr {shown:?}, wanted {wanted:?}",
                    out.status.code()
                ));
            }
            if seconds > slowest.0 {
                slowest = (seconds, format!("{name} on {source}"));
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    eprintln!("slowest endless input: {} in {:.3} s", slowest.1, slowest.0);
    assert!(
        failures.is_empty(),
        "{} case(s) failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// `-j 256` under address-space limits from far below to just above what the pool
/// asks for: the run succeeds or refuses in one line naming --jobs, never aborts
/// (a thread without memory for its signal stack aborts the process).
#[cfg(unix)]
#[test]
fn many_jobs_under_an_address_space_limit_exit_0_or_2_never_abort() {
    let need_kib = rotorproof_engine::pool_address_space(256) >> 10;
    let mib = 1024;
    assert!(need_kib > 64 * mib, "the pool's need: {need_kib} KiB");
    // Below the need, where threads start until memory runs out, and just above it.
    let mut limits: Vec<usize> = (1..=16).map(|k| need_kib * k / 16).collect();
    limits.extend((1..=8).map(|k| need_kib + 16 * k * mib));
    limits.extend([need_kib + 256 * mib, need_kib + 1024 * mib]);
    let (mut refused, mut ran) = (0, 0);
    for kib in limits {
        for _ in 0..2 {
            let out = Command::new("sh")
                .arg("-c")
                .arg("ulimit -v \"$1\" && exec \"$0\" -j 256 verify models/hexa-nnppnp.json")
                .arg(env!("CARGO_BIN_EXE_rotorproof"))
                .arg(kib.to_string())
                .current_dir(env!("CARGO_MANIFEST_DIR"))
                .output()
                .expect("sh runs");
            let err = common::stderr(&out);
            match out.status.code() {
                Some(0) => ran += 1,
                Some(2) => {
                    refused += 1;
                    assert_eq!(err.lines().count(), 1, "{kib} KiB: {err:.400}");
                    assert!(err.contains("--jobs"), "{kib} KiB: {err:.400}");
                    assert!(err.trim_end().chars().count() <= 100, "{kib} KiB: {err}");
                }
                code => panic!("{kib} KiB: exit {code:?}, stderr {err:.600}"),
            }
        }
    }
    // The smallest limits are below what 256 threads need.
    assert!(refused >= 2, "ran {ran}, refused {refused}");
    eprintln!("-j 256 under ulimit -v: ran {ran}, refused {refused}");
}

//! The C API of the generated crates (`generate --c-api`): every crate under generated/
//! that carries `c-api/` is built as a static library with its panic handler an undefined
//! symbol and linked with `--gc-sections` (so a panic reachable from the API fails the
//! link), called from tests/data/c_api/replay.c compiled as C11 and as C++17, and its
//! outputs compared bit for bit with the Rust crate's on the same inputs.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

enum Op {
    Init,
    Reset,
    Step(Vec<f64>, Vec<f64>),
}

/// init, smooth inputs, a NaN state and an infinite reference (rejected steps), a
/// reset and a second init, each followed by steps.
fn ops(n: usize, m: usize) -> Vec<Op> {
    let x = |k: usize| -> Vec<f64> {
        (0..n)
            .map(|i| 0.02 * (0.003 * (k * (i + 1)) as f64 + i as f64).sin())
            .collect()
    };
    let r = |k: usize| -> Vec<f64> {
        (0..m)
            .map(|j| if k > 100 { 0.1 } else { 0.0 } + 0.05 * (0.002 * k as f64 + j as f64).sin())
            .collect()
    };
    let mut v = vec![Op::Init];
    let steps = |v: &mut Vec<Op>, from: usize, count: usize| {
        v.extend((from..from + count).map(|k| Op::Step(x(k), r(k))));
    };
    steps(&mut v, 0, 1500);
    let mut bad_x = x(1500);
    bad_x[0] = f64::NAN;
    v.push(Op::Step(bad_x, r(1500)));
    let mut bad_r = r(1501);
    bad_r[m - 1] = f64::INFINITY;
    v.push(Op::Step(x(1501), bad_r));
    steps(&mut v, 1502, 500);
    v.push(Op::Reset);
    steps(&mut v, 2002, 300);
    v.push(Op::Init);
    steps(&mut v, 2302, 200);
    v
}

fn hex(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{:016x}", x.to_bits()))
        .collect::<Vec<_>>()
        .join(" ")
}

/// The replay's input text.
fn ops_text(ops: &[Op]) -> String {
    ops.iter()
        .map(|op| match op {
            Op::Init => "init\n".to_string(),
            Op::Reset => "reset\n".to_string(),
            Op::Step(x, r) => format!("step {} {}\n", hex(x), hex(r)),
        })
        .collect()
}

/// What replay.c prints for [`ops`], computed with the Rust crate `$k`; and its N, M.
macro_rules! rust_replay {
    ($k:ident) => {{
        let (n, m) = ($k::constants::N, $k::constants::M);
        let mut c = $k::Controller::new();
        let mut lines = Vec::new();
        for op in ops(n, m) {
            match op {
                Op::Init => c = $k::Controller::new(),
                Op::Reset => c.reset(),
                Op::Step(x, r) => {
                    let x: [f64; $k::constants::N] = x.as_slice().try_into().expect("N");
                    let r: [f64; $k::constants::M] = r.as_slice().try_into().expect("M");
                    let u = c.step(&x, &r);
                    let (fault, count) = (c.fault(), c.fault_count());
                    let ok = u8::from(!fault);
                    lines.push(format!("{ok} {} {} {count}", hex(&u), u8::from(fault)));
                }
            }
        }
        lines.push(GUARDS.to_string());
        (lines, n, m)
    }};
}

/// The API's contract for null pointers and a state never initialised: step refused
/// three times, fault raised, no fault counted.
const GUARDS: &str = "guards 0 0 0 1 0";

/// The Rust lines for a crate with a C API, and its N and M; `None` for a crate this
/// table does not know (which fails the test: add it here).
fn rust_lines(name: &str) -> Option<(Vec<String>, usize, usize)> {
    Some(match name {
        "quad-x-mrac" => rust_replay!(quad_x_mrac),
        "hexa-nnppnp-failure" => rust_replay!(hexa_nnppnp_failure),
        "octo-nnppnnpp-distributed" => rust_replay!(octo_nnppnnpp_distributed),
        _ => return None,
    })
}

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn crates_with_c_api() -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(root().join("generated"))
        .expect("generated/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("c-api/Cargo.toml").is_file())
        .filter_map(|p| p.file_name()?.to_str().map(String::from))
        .collect();
    v.sort();
    v
}

/// Copies the crate's sources (no build products) so that building writes nothing
/// into generated/.
fn copy_sources(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).expect("temp dir");
    for entry in std::fs::read_dir(from).expect("readable").flatten() {
        let (p, name) = (entry.path(), entry.file_name());
        if name == "target" || name == "Cargo.lock" {
            continue;
        }
        if p.is_dir() {
            copy_sources(&p, &to.join(&name));
        } else {
            std::fs::copy(&p, to.join(&name)).expect("copy");
        }
    }
}

fn run(cmd: &mut Command, what: &str) {
    let o = cmd
        .output()
        .unwrap_or_else(|e| panic!("{what}: cannot run: {e}"));
    assert!(
        o.status.success(),
        "{what} failed:\n{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}

/// `lib<lib>_c.a`, built in release with the panic handler an undefined symbol.
fn static_library(name: &str, tmp: &Path) -> PathBuf {
    let src = tmp.join("src").join(name);
    copy_sources(&root().join("generated").join(name), &src);
    let target = tmp.join("target");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    run(
        Command::new(cargo)
            .args(["build", "--release", "--offline", "--quiet"])
            .args(["--features", "panic-is-link-error", "--manifest-path"])
            .arg(src.join("c-api/Cargo.toml"))
            .arg("--target-dir")
            .arg(&target),
        &format!("cargo build of {name}/c-api"),
    );
    target.join(format!("release/lib{}_c.a", name.replace('-', "_")))
}

/// replay.c compiled by `compiler` (as `lang`) against the crate's header and library.
fn replay_binary(name: &str, lib: &Path, tmp: &Path, compiler: &str, lang: &str) -> PathBuf {
    let c = name.replace('-', "_");
    let exe = tmp.join(format!("replay-{name}-{lang}"));
    let std = if lang == "c" {
        "-std=c11"
    } else {
        "-std=c++17"
    };
    run(
        Command::new(compiler)
            .args([
                "-x",
                lang,
                std,
                "-O1",
                "-Wall",
                "-Wextra",
                "-pedantic",
                "-Werror",
            ])
            .arg(format!("-DCTRL={c}"))
            .arg(format!("-DCTRL_UP={}", c.to_uppercase()))
            .arg(format!("-DHEADER=\"{c}.h\""))
            .arg("-I")
            .arg(root().join("generated").join(name).join("c-api/include"))
            .arg(root().join("tests/data/c_api/replay.c"))
            .args(["-x", "none"])
            .arg(lib)
            .arg("-Wl,--gc-sections")
            .arg("-o")
            .arg(&exe),
        &format!("{compiler} ({lang}) of replay.c for {name}: a reachable panic fails this link"),
    );
    exe
}

fn replay(exe: &Path, input: &str) -> Vec<String> {
    use std::io::Write;
    let mut child = Command::new(exe)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("replay runs");
    let mut stdin = child.stdin.take().expect("stdin");
    let text = input.to_string();
    let writer = std::thread::spawn(move || stdin.write_all(text.as_bytes()));
    let out = child.wait_with_output().expect("replay finishes");
    writer.join().expect("writer").expect("stdin written");
    assert!(
        out.status.success(),
        "{} exited {:?}",
        exe.display(),
        out.status
    );
    String::from_utf8(out.stdout)
        .expect("ASCII")
        .lines()
        .map(String::from)
        .collect()
}

#[test]
fn c_and_cpp_callers_get_the_rust_crates_outputs_bit_for_bit() {
    let names = crates_with_c_api();
    assert!(!names.is_empty(), "no generated crate has a c-api/");
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR")).join("c-api");
    for name in &names {
        let (expected, n, m) =
            rust_lines(name).unwrap_or_else(|| panic!("{name} has a C API: add it to rust_lines"));
        let input = ops_text(&ops(n, m));
        let lib = static_library(name, &tmp);
        for (compiler, lang) in [("cc", "c"), ("c++", "c++")] {
            let got = replay(&replay_binary(name, &lib, &tmp, compiler, lang), &input);
            assert_eq!(got.len(), expected.len(), "{name} ({lang}): line count");
            if let Some((i, (g, e))) = got
                .iter()
                .zip(&expected)
                .enumerate()
                .find(|(_, (g, e))| g != e)
            {
                panic!(
                    "{name} ({lang}): line {} differs:\n  C:    {g}\n  Rust: {e}",
                    i + 1
                );
            }
        }
        // The rejected steps are in the comparison, and were rejected.
        assert!(
            expected.iter().any(|l| l.starts_with("0 ")),
            "{name}: no rejected step"
        );
    }
}

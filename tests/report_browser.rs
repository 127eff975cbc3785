//! `report` in a real browser: for every shipped real frame (models/real/*.json) the page
//! is written with its verify JSON, loads in headless Chromium with no console message,
//! and its screenshot is not blank: several colours, among them the fill of every
//! verdict its single failures have. A deliberately broken page first shows that the
//! console check sees errors. Without Chromium the test fails under CI and is skipped
//! (with a message) elsewhere.

use crate::common;

use std::collections::HashMap;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const CHROMIUM: &str = "/usr/bin/chromium";
/// A page that has not rendered by then is a failure.
const BROWSER_TIMEOUT: Duration = Duration::from_secs(120);

/// The rotor fills of the page's stylesheet, by the verdict class the document gives.
const FILLS: [(&str, [u8; 3]); 3] = [
    ("ok", [0x9f, 0xdc, 0xb4]),
    ("needs", [0xf3, 0xcf, 0x7a]),
    ("never", [0xee, 0x9a, 0xa5]),
];

struct Loaded {
    dom: String,
    log: String,
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rotorproof-report-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Loads `page` headless into a fresh profile, screenshots it to `png`, returns the DOM
/// after load and the browser's log.
fn load(page: &Path, png: &Path, profile: &Path) -> Loaded {
    let url = format!("file://{}", page.canonicalize().unwrap().display());
    let mut child = Command::new(CHROMIUM)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--hide-scrollbars",
            "--enable-logging=stderr",
            "--v=0",
            "--dump-dom",
            "--window-size=1200,1600",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg(format!("--screenshot={}", png.display()))
        .arg(&url)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("chromium starts");
    // Drain both pipes while waiting, so a full pipe cannot stall the browser.
    let mut out = child.stdout.take().unwrap();
    let mut err = child.stderr.take().unwrap();
    let dom = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = out.read_to_string(&mut s);
        s
    });
    let log = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = err.read_to_string(&mut s);
        s
    });
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > BROWSER_TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            panic!("chromium did not finish {url} within {BROWSER_TIMEOUT:?}");
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    let loaded = Loaded {
        dom: dom.join().unwrap(),
        log: log.join().unwrap(),
    };
    assert!(
        status.success(),
        "chromium on {url}: {status}\n{}",
        loaded.log
    );
    loaded
}

/// The console's messages in Chromium's log (`INFO:CONSOLE:1] "Uncaught …"`).
fn console_lines(log: &str) -> Vec<&str> {
    log.lines()
        .filter(|l| l.contains(":CONSOLE") || l.contains("Uncaught"))
        .collect()
}

/// (width, height, RGB pixels) of an 8-bit RGB or RGBA PNG.
fn pixels(png: &Path) -> (u32, u32, Vec<[u8; 3]>) {
    let decoder = png::Decoder::new(std::fs::File::open(png).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.bit_depth, png::BitDepth::Eight, "{}", png.display());
    let step = match info.color_type {
        png::ColorType::Rgb => 3,
        png::ColorType::Rgba => 4,
        other => panic!("{}: colour type {other:?}", png.display()),
    };
    let px = buf[..info.buffer_size()]
        .chunks(step)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    (info.width, info.height, px)
}

fn chromium_present() -> bool {
    if Path::new(CHROMIUM).exists() {
        return true;
    }
    assert!(
        std::env::var_os("CI").is_none(),
        "{CHROMIUM} is missing under CI (.ci/run installs the distribution's chromium)"
    );
    println!("skipped: {CHROMIUM} is missing (apt-get install chromium); under CI this fails");
    false
}

#[test]
fn the_console_check_sees_an_error() {
    if !chromium_present() {
        return;
    }
    let dir = scratch("control");
    let page = dir.join("broken.html");
    std::fs::write(
        &page,
        "<!DOCTYPE html><html><body><p>x</p><script>throw new Error(\"deliberate\");</script></body></html>",
    )
    .unwrap();
    let loaded = load(&page, &dir.join("broken.png"), &dir.join("profile"));
    assert!(
        console_lines(&loaded.log)
            .iter()
            .any(|l| l.contains("Uncaught Error: deliberate")),
        "the deliberate error is not in chromium's log:\n{}",
        loaded.log
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn every_real_frame_has_a_page_that_renders() {
    if !chromium_present() {
        return;
    }
    let dir = scratch("frames");
    let models = common::model_files("models/real");
    assert!(models.len() >= 5, "{models:?}");
    for model in &models {
        let stem = Path::new(model).file_stem().unwrap().to_string_lossy();
        let out = dir.join(stem.as_ref());
        let run = common::rotorproof(&["-q", "report", model, "--out", out.to_str().unwrap()]);
        assert_eq!(
            run.status.code(),
            Some(0),
            "{model}: {}",
            common::stderr(&run)
        );
        let page = out.join("index.html");
        let json = out.join("verify.json");
        let policies = out.join("policies.json");
        assert_eq!(
            common::stdout(&run),
            format!(
                "wrote {}\nwrote {}\nwrote {}\n",
                page.display(),
                json.display(),
                policies.display()
            ),
            "{model}"
        );
        let html = std::fs::read_to_string(&page).unwrap();
        self_contained(model, &html);
        let doc: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
        let verify = common::verify_json(&[model.as_str()]);
        assert_eq!(doc, verify, "{model}: verify.json is verify --json");

        let png = dir.join(format!("{stem}.png"));
        let loaded = load(&page, &png, &dir.join(format!("profile-{stem}")));
        let console = console_lines(&loaded.log);
        assert!(console.is_empty(), "{model}: console: {console:?}");
        for id in [
            "summary", "frame", "survival", "single", "yaw", "policies", "lattice", "files",
        ] {
            assert!(
                loaded.dom.contains(&format!("<section id=\"{id}\">")),
                "{model}: the loaded page has no section {id}"
            );
        }
        not_blank(model, &png, &doc);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// No script, and nothing fetched: the only URL is the SVG namespace.
fn self_contained(model: &str, html: &str) {
    assert!(!html.contains("<script"), "{model}: a script");
    let without_ns = html.replace("xmlns=\"http://www.w3.org/2000/svg\"", "");
    for remote in ["http:", "https:", "src=", "@import", "url("] {
        assert!(
            !without_ns.contains(remote),
            "{model}: '{remote}' in the page"
        );
    }
}

/// Several colours in substantial amounts, and the rotor fill of every verdict the
/// document gives a single failure.
fn not_blank(model: &str, png: &Path, doc: &serde_json::Value) {
    let (w, h, px) = pixels(png);
    assert_eq!((w, h), (1200, 1600), "{model}");
    let mut counts: HashMap<[u8; 3], usize> = HashMap::new();
    for p in &px {
        *counts.entry(*p).or_default() += 1;
    }
    let total = px.len();
    let most = counts.values().max().copied().unwrap_or(0);
    assert!(
        most * 100 < total * 95,
        "{model}: one colour covers {most} of {total} pixels"
    );
    let substantial = counts.values().filter(|&&c| c * 500 >= total).count();
    assert!(
        substantial >= 4,
        "{model}: only {substantial} colours cover 0.2% each"
    );
    let patterns = doc["failures"]["patterns"].as_array().unwrap();
    for p in patterns
        .iter()
        .filter(|p| p["failed"].as_array().unwrap().len() == 1)
    {
        let class = match (
            p["compensable"].as_bool(),
            p["compensable_unlimited"].as_bool(),
        ) {
            (Some(true), _) => "ok",
            (_, Some(true)) => "needs",
            _ => "never",
        };
        let (_, rgb) = FILLS.iter().find(|(c, _)| *c == class).unwrap();
        let seen = counts.get(rgb).copied().unwrap_or(0);
        assert!(
            seen >= 300,
            "{model}: failure {} is '{class}' but its fill {rgb:?} covers {seen} pixels",
            p["failed"]
        );
    }
}

/// Bad input: one line naming the problem, exit 2, and no directory left behind for a
/// source that does not load.
#[test]
fn bad_input_is_one_line_and_exit_2() {
    let dir = scratch("bad");
    let file = dir.join("a-file");
    std::fs::write(&file, "").unwrap();
    let fresh = dir.join("fresh");
    let cases: [(Vec<String>, &str); 4] = [
        (
            vec![
                "models/no-such-model.json".into(),
                "--out".into(),
                fresh.display().to_string(),
            ],
            "models/no-such-model.json: cannot read",
        ),
        (
            vec![
                "octo".into(),
                "NNPPXX".into(),
                "--out".into(),
                fresh.display().to_string(),
            ],
            "arrangement:",
        ),
        (
            vec![
                "quad".into(),
                "X".into(),
                "--out".into(),
                file.join("sub").display().to_string(),
            ],
            "cannot create",
        ),
        (
            vec![
                "quad".into(),
                "X".into(),
                "--out".into(),
                file.display().to_string(),
            ],
            "cannot create",
        ),
    ];
    for (args, want) in &cases {
        let mut all = vec!["report"];
        all.extend(args.iter().map(String::as_str));
        let run = common::rotorproof(&all);
        let err = common::stderr(&run);
        assert_eq!(run.status.code(), Some(2), "{all:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{all:?}: {err}");
        assert!(
            err.starts_with("error: ") && err.contains(want),
            "{all:?}: {err}"
        );
        assert_eq!(common::stdout(&run), "", "{all:?}");
        assert!(!fresh.exists(), "{all:?} left {}", fresh.display());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

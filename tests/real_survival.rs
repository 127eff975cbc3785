//! models/real/SURVIVAL.md is generated from each shipped real model's verify document: this
//! test regenerates it in memory and fails when the checked-in file differs
//! (`ROTORPROOF_BLESS=1 cargo test --release --test main real_survival` rewrites it).
//!
//! The table is a list of [`Column`]s, each a header and a function of one model's
//! [`Row`]: a new column (yaw-free, per policy) is one more entry in [`COLUMNS`].

use crate::common;

use rotorproof_engine::import::defaulted_inputs;
use rotorproof_engine::{
    ExactValue, NoProgress, Policy, PolicyDoc, PolicyRequest, Source, SurvivalDoc, VerifyDocument,
    VerifyRequest, default_reverse_fraction, verify,
};
use std::path::{Path, PathBuf};

/// Patterns of up to this many failed rotors are analysed.
const MAX_FAILURES: usize = 2;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// What a column may show of one model.
struct Row {
    /// The model file, relative to models/real/.
    file: String,
    /// What an importer took from its defaults for the thrust-to-weight ("mass", "f_max").
    defaults: Vec<&'static str>,
    doc: VerifyDocument,
    /// PX4's CA_FAILURE_MODE 1 and 2 (reverse fraction 0.4).
    stop: PolicyDoc,
    reverse: PolicyDoc,
}

struct Column {
    header: &'static str,
    cell: fn(&Row) -> String,
}

const COLUMNS: &[Column] = &[
    Column {
        header: "model",
        cell: |r| format!("[{}]({})", r.doc.airframe.name, r.file),
    },
    Column {
        header: "rotors",
        cell: |r| format!("{} {}", r.doc.airframe.rotors, r.doc.airframe.arrangement),
    },
    Column {
        header: "thrust-to-weight",
        cell: thrust_to_weight,
    },
    Column {
        header: "single failures compensable",
        cell: |r| {
            let n = r.doc.airframe.rotors;
            r.doc
                .failures
                .counts
                .get("1")
                .map_or_else(|| "—".into(), |c| format!("{c} of {n}"))
        },
    },
    Column {
        header: "T/W for any 1 failure",
        cell: |r| threshold(r, 1),
    },
    Column {
        header: "T/W for any 2 failures",
        cell: |r| threshold(r, 2),
    },
    Column {
        header: "survives",
        cell: |r| {
            r.doc
                .survival
                .survives
                .map_or_else(|| "cannot hover".into(), |k| format!("any {k}"))
        },
    },
    Column {
        header: "single failures, yaw given up",
        cell: |r| {
            let singles = r
                .doc
                .yaw_free
                .patterns
                .iter()
                .filter(|p| p.verdict.failed.len() == 1);
            let hover = singles.clone().filter(|p| p.verdict.compensable).count();
            format!("{hover} of {}", singles.count())
        },
    },
    Column {
        header: "T/W for any 1, yaw given up",
        cell: |r| threshold_in(&r.doc.yaw_free.survival, 1),
    },
    Column {
        header: "PX4 mode 1 (stop opposite): full, yaw free",
        cell: |r| recovered(&r.stop),
    },
    Column {
        header: "PX4 mode 2 (reverse opposite, 0.4): full, yaw free",
        cell: |r| recovered(&r.reverse),
    },
];

/// Single failures a policy's configuration compensates with the model's motors.
fn recovered(p: &PolicyDoc) -> String {
    let n = p.cases.len();
    if p.cases.iter().all(|c| c.full.is_none()) {
        // No opposite anywhere, or a reversal without the f_max it is a fraction of.
        let opposite = p.cases.iter().any(|c| c.opposite.is_some());
        return if opposite {
            "no thrust limit"
        } else {
            "no opposite"
        }
        .into();
    }
    format!("{} / {} of {n}", p.recovered, p.recovered_yaw_free)
}

fn exact(v: &ExactValue) -> String {
    if v.exact.chars().count() <= 12 {
        format!("{:.3} ({})", v.value, v.exact)
    } else {
        format!("{:.3}", v.value)
    }
}

fn thrust_to_weight(r: &Row) -> String {
    let Some(tw) = &r.doc.survival.model_thrust_to_weight else {
        return "unlimited".into();
    };
    if r.defaults.is_empty() {
        exact(tw)
    } else {
        format!("{} (default {})", exact(tw), r.defaults.join(", "))
    }
}

/// The least thrust-to-weight above which every pattern of at most k failures is compensable.
fn threshold(r: &Row, k: usize) -> String {
    threshold_in(&r.doc.survival, k)
}

fn threshold_in(survival: &SurvivalDoc, k: usize) -> String {
    match survival.any.iter().find(|row| row.failures == k) {
        None => "—".into(),
        Some(row) => row
            .min_thrust_to_weight
            .as_ref()
            .map_or_else(|| "never".into(), |t| format!("> {}", exact(t))),
    }
}

fn models() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(root().join("models/real"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    v.sort();
    v
}

/// The verify document with `policy`.
fn document(path: &Path, policy: Option<Policy>) -> VerifyDocument {
    let mut req = VerifyRequest::new(Source::File(path.to_path_buf()));
    req.max_failures = Some(MAX_FAILURES);
    req.policy = policy.map(|policy| PolicyRequest {
        policy,
        default_fraction: false,
    });
    verify(&req, &NoProgress)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .document
}

fn row(path: &Path) -> Row {
    let policy = |p| document(path, Some(p)).policy.expect("asked for");
    let stop = policy(Policy::StopOpposite);
    let reverse = policy(Policy::ReverseOpposite {
        fraction: default_reverse_fraction(),
    });
    let text = std::fs::read_to_string(path).unwrap();
    let description = rotorproof_airframe::parse_model(&text).unwrap().description;
    Row {
        file: path.file_name().unwrap().to_string_lossy().into_owned(),
        defaults: defaulted_inputs(&description),
        doc: document(path, None),
        stop,
        reverse,
    }
}

fn table(rows: &[Row]) -> String {
    let mut s = String::from(
        "<!-- @generated by tests/real_survival.rs from each model's verify document; do not \
         edit: ROTORPROOF_BLESS=1 cargo test --release --test main real_survival -->\n\n\
         # Survival of the shipped real frames\n\n",
    );
    s += &format!(
        "`rotorproof verify MODEL --max-failures {MAX_FAILURES}` of every model in this \
         directory. Thrust-to-weight is n·max f_max/(m·g) with the model's own motors; \
         \"(default …)\" marks a value that rests on an importer's default (mass 1.5 kg, \
         PX4's CT 6.5 N) rather than on the flight stack's file or a given value. \"T/W for \
         any k\" is the least thrust-to-weight above which every pattern of at most k failed \
         rotors is compensable (never: at no motor size); \"yaw given up\": (F_z, T_x, T_y) held with T_z \
         free (docs/yaw-free.md); PX4's failure modes: single failures whose configuration is \
         compensable with the model's motors, in full / with yaw given up (\"no opposite\": \
         the policy applies to no rotor of this frame; \"no thrust limit\": a reversal to \
         −0.4·f_max needs an f_max).\n\n"
    );
    let headers: Vec<&str> = COLUMNS.iter().map(|c| c.header).collect();
    s += &format!("| {} |\n", headers.join(" | "));
    s += &format!("|{}\n", " --- |".repeat(COLUMNS.len()));
    for r in rows {
        let cells: Vec<String> = COLUMNS.iter().map(|c| (c.cell)(r)).collect();
        s += &format!("| {} |\n", cells.join(" | "));
    }
    s
}

#[test]
fn survival_md_is_fresh() {
    let models = models();
    assert!(models.len() >= 17, "{models:?}");
    let rows: Vec<Row> = models.iter().map(|p| row(p)).collect();
    let fresh = table(&rows);
    let path = root().join("models/real/SURVIVAL.md");
    if std::env::var_os("ROTORPROOF_BLESS").is_some_and(|v| v == "1") {
        assert!(
            std::env::var_os("CI").is_none(),
            "ROTORPROOF_BLESS is refused under CI"
        );
        std::fs::write(&path, &fresh).unwrap();
    }
    let shipped = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        shipped == fresh,
        "models/real/SURVIVAL.md is stale: run ROTORPROOF_BLESS=1 cargo test --release --test main \
         real_survival"
    );
}

#[test]
fn the_table_flags_defaults_and_only_them() {
    let imported = row(&root().join("models/real/px4-quad-x.json"));
    assert_eq!(imported.defaults, ["mass", "f_max"]);
    assert!(thrust_to_weight(&imported).ends_with(" (default mass, f_max)"));
    // The Typhoon's mass and f_max were given on the command line.
    let given = row(&root().join("models/real/px4-typhoon-h480.json"));
    assert!(given.defaults.is_empty(), "{:?}", given.defaults);
    assert!(!thrust_to_weight(&given).contains("default"));
}

#[test]
fn survey_flags_a_thrust_to_weight_from_defaults() {
    let out = common::rotorproof(&[
        "survey",
        "models/real/px4-quad-x.json",
        "models/real/px4-typhoon-h480.json",
    ]);
    let table = common::stdout(&out);
    let rows: Vec<&str> = table.lines().skip(2).collect();
    assert_eq!(rows.len(), 2, "{table}");
    assert!(
        rows[0].contains(" | 1.767 (default mass, f_max) | "),
        "{table}"
    );
    assert!(rows[1].contains(" | 5.824 | "), "{table}");
}

//! The JSON Schemas in docs/schema/ are generated from the report types
//! (schemars) and must be fresh: this test fails when they are stale and
//! rewrites them with `ROTORPROOF_BLESS=1`:
//!
//! ```sh
//! ROTORPROOF_BLESS=1 cargo test --release -p rotorproof-engine --test schema
//! ```
//!
//! Every shipped model's `verify --json` document (the report's serde
//! serialization, which the binary prints as it is) and a simulate
//! summary.json validate against them.

use rotorproof_engine::{
    CampaignRequest, CheckRequest, CheckStatus, NoProgress, NoneLinked, Objective, SearchFrame,
    SearchRequest, SimulateRequest, Source, SurveyRequest, VerifyRequest, campaign, check, search,
    simulate, survey, verify,
};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn shipped(name: &str) -> Value {
    let path = root().join("docs/schema").join(name);
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (run with ROTORPROOF_BLESS=1)", path.display()));
    serde_json::from_str(&text).expect("schema JSON")
}

#[test]
fn shipped_schemas_are_generated_from_the_types() {
    let bless = std::env::var_os("ROTORPROOF_BLESS").is_some_and(|v| v == "1");
    let mut stale = Vec::new();
    for (name, schema) in rotorproof_engine::schemas() {
        let path = root().join("docs/schema").join(name);
        let text = serde_json::to_string_pretty(&schema).expect("serializes") + "\n";
        if std::fs::read_to_string(&path).ok().as_deref() == Some(text.as_str()) {
            continue;
        }
        if bless {
            std::fs::write(&path, text).expect("writable docs/schema");
        } else {
            stale.push(name);
        }
    }
    assert!(
        stale.is_empty(),
        "docs/schema/{{{}}} stale: run ROTORPROOF_BLESS=1 cargo test --release -p rotorproof-engine --test schema",
        stale.join(",")
    );
}

fn validate(schema: &Value, doc: &Value, what: &str) {
    let validator = jsonschema::validator_for(schema).expect("a valid schema");
    let errors: Vec<String> = validator
        .iter_errors(doc)
        .map(|e| format!("{}: {e}", e.instance_path()))
        .collect();
    assert!(errors.is_empty(), "{what}: {}", errors.join("; "));
}

#[test]
fn every_shipped_models_verify_json_validates() {
    let schema = shipped("verify.json");
    let mut models: Vec<PathBuf> = std::fs::read_dir(root().join("models"))
        .expect("models/")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    models.sort();
    assert!(models.len() >= 6, "{models:?}");
    for m in &models {
        for allocations in [false, true] {
            let mut req = VerifyRequest::new(Source::File(m.clone()));
            req.allocations = allocations;
            let report = verify(&req, &NoProgress).expect("a shipped model verifies");
            let doc = serde_json::to_value(&report).expect("serializes");
            validate(&schema, &doc, &m.display().to_string());
        }
    }
    // A document with nulls where the shipped ones have values, and the reverse:
    // an aircraft that cannot hover (no distributor rows, no lattice facts).
    let weak = VerifyRequest {
        f_max: Some(rotorproof_field::Q::from(1)),
        ..VerifyRequest::new(Source::Builtin {
            frame: "quad".into(),
            arrangement: "PNPN".into(),
        })
    };
    let report = verify(&weak, &NoProgress).expect("verifies");
    let doc = serde_json::to_value(&report).expect("serializes");
    assert!(doc["hover_failure"].is_string() && doc["failures"]["tolerates_any"].is_null());
    validate(&schema, &doc, "quad PNPN, f_max 1");
}

#[test]
fn the_schema_rejects_what_is_not_a_verify_document() {
    let schema = shipped("verify.json");
    let validator = jsonschema::validator_for(&schema).expect("a valid schema");
    let req = VerifyRequest::new(Source::File(root().join("models/quad-x.json")));
    let mut doc = serde_json::to_value(verify(&req, &NoProgress).expect("verifies")).expect("JSON");
    assert!(validator.is_valid(&doc));
    doc["failures"]["patterns"][0]["rank"] = Value::from("four");
    assert!(
        !validator.is_valid(&doc),
        "a string rank is not a verify document"
    );
    doc["failures"]["patterns"][0]["rank"] = Value::from(4);
    assert!(validator.is_valid(&doc));
    // Every key is required, the ones written as null too.
    doc["airframe"]
        .as_object_mut()
        .expect("object")
        .remove("f_max");
    assert!(
        !validator.is_valid(&doc),
        "a document without airframe.f_max is not one"
    );
    doc.as_object_mut().expect("object").remove("failures");
    assert!(!validator.is_valid(&doc), "nor is one without failures");
}

#[test]
fn a_simulate_summary_validates() {
    let schema = shipped("simulate-summary.json");
    let out = std::env::temp_dir().join(format!("rotorproof-engine-schema-{}", std::process::id()));
    let req = SimulateRequest {
        model: root().join("models/quad-x.json"),
        scenario: root().join("models/scenarios/quad-x-case1.json"),
        out: out.clone(),
        horizon: Some(0.5),
        allow_noncompensable: false,
        // The engine links no controller: the crate's directory flies its reference law.
        controller: Some(root().join("generated/quad-x-mrac").display().to_string()),
        reference_law: false,
    };
    let report = simulate(&req, &NoneLinked, &NoProgress).expect("flies");
    let written: Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("summary.json")).expect("summary.json written"),
    )
    .expect("JSON");
    assert_eq!(
        written,
        serde_json::to_value(&report.summary).expect("JSON")
    );
    validate(&schema, &written, "summary.json");
    let _ = std::fs::remove_dir_all(&out);
}

/// campaign.json, as written, is the report's serialization and validates; a
/// 10-run campaign of 1 s runs has a control run (run 9) and nulls and values both.
#[test]
fn a_campaign_document_validates() {
    let schema = shipped("campaign.json");
    let out =
        std::env::temp_dir().join(format!("rotorproof-engine-campaign-{}", std::process::id()));
    let req = CampaignRequest {
        model: root().join("models/flight/hexa-nnppnp-tw25.json"),
        controller: root()
            .join("generated/hexa-nnppnp-distributed")
            .display()
            .to_string(),
        runs: 10,
        seed: 3,
        out: out.clone(),
        horizon: 1.0,
        detection_delay: 0.1,
        replay: Default::default(),
    };
    let report = campaign(&req, &NoneLinked, &NoProgress).expect("flies");
    let written: Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("campaign.json")).expect("campaign.json written"),
    )
    .expect("JSON");
    assert_eq!(
        written,
        serde_json::to_value(&report.document).expect("JSON")
    );
    assert_eq!(written["runs"].as_array().map(Vec::len), Some(10));
    let st = &written["statistics"];
    let drawn = |g: &str| st[g]["sampled_as_control"].as_u64().expect("a count");
    assert_eq!(drawn("compensable") + drawn("not_compensable"), 1);
    validate(&schema, &written, "campaign.json");
    let mut broken = written.clone();
    broken["runs"][0]["seed"] = Value::from("one");
    assert!(
        !jsonschema::validator_for(&schema)
            .expect("valid")
            .is_valid(&broken)
    );
    let _ = std::fs::remove_dir_all(&out);
}

/// `search --json` and `survey --json` documents (the reports' serde
/// serialization, as the binary prints them) validate; nulls (a class that
/// cannot hover, a frame without a thrust limit) and values both occur.
#[test]
fn search_and_survey_documents_validate() {
    let schema = shipped("search.json");
    for (frame, objective) in [
        (SearchFrame::Family("hexa".into()), Objective::Front),
        (
            SearchFrame::File(root().join("models/coaxial-y6.json")),
            Objective::Threshold(1),
        ),
    ] {
        let req = SearchRequest {
            frame,
            rotors: None,
            max_failures: 1,
            f_max: None,
            thrust_to_weight: None,
            all: true,
            objective,
        };
        let report = search(&req, &NoProgress).expect("searches");
        let mut doc = serde_json::to_value(&report).expect("serializes");
        assert!(
            doc["rows"]
                .as_array()
                .is_some_and(|r| r.iter().any(|r| r["survives"].is_null()))
        );
        validate(&schema, &doc, "search");
        doc["rows"][0]["orbit"] = Value::from("six");
        assert!(
            !jsonschema::validator_for(&schema)
                .expect("valid")
                .is_valid(&doc)
        );
    }
    let schema = shipped("survey.json");
    let req = SurveyRequest {
        models: vec![
            root().join("models/quad-x.json"),
            root().join("models/real/px4-hexa-x.json"),
        ],
        max_failures: 1,
    };
    let doc = serde_json::to_value(survey(&req, &NoProgress).expect("surveys")).expect("JSON");
    validate(&schema, &doc, "survey");
    let mut broken = doc.clone();
    broken["rows"][0]
        .as_object_mut()
        .expect("row")
        .remove("survives");
    assert!(
        !jsonschema::validator_for(&schema)
            .expect("valid")
            .is_valid(&broken)
    );
}

#[test]
fn a_check_document_with_passed_and_failed_checks_validates() {
    let schema = shipped("check.json");
    let dir = std::env::temp_dir().join(format!("rotorproof-schema-check-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary directory");
    let model = dir.join("quad-x.json");
    std::fs::copy(root().join("models/quad-x.json"), &model).expect("copied");
    let _ = std::fs::remove_file(dir.join("quad-x.cert.json"));
    let req = CheckRequest {
        paths: vec![model],
        update: false,
    };
    let report = check(&req, &NoProgress).expect("checks");
    let statuses: Vec<CheckStatus> = report.models[0].checks.iter().map(|c| c.status).collect();
    // verify and prove hold; the certificate is missing.
    assert_eq!(
        statuses,
        [
            CheckStatus::Passed,
            CheckStatus::Passed,
            CheckStatus::Failed
        ]
    );
    let mut doc = serde_json::to_value(&report).expect("serializes");
    validate(&schema, &doc, "check");
    doc["models"][0]["checks"][0]["status"] = Value::from("fine");
    assert!(
        !jsonschema::validator_for(&schema)
            .expect("valid")
            .is_valid(&doc)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

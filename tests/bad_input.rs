//! Every bad input of tests/data/bad_input.json: exit code 2, one line naming
//! the field and the problem, never a panic.

mod common;

use serde_json::Value;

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
}

fn args_for(case: &Value, dir: &std::path::Path, i: usize) -> Vec<String> {
    if let Some(args) = case["args"].as_array() {
        return args.iter().map(|a| a.as_str().unwrap().to_string()).collect();
    }
    let text = match case["text"].as_str() {
        Some(t) => t.to_string(),
        None => {
            let base = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/models/hexa-nnppnp.json")).unwrap();
            let mut model: Value = serde_json::from_str(&base).unwrap();
            patch(&mut model, case);
            serde_json::to_string_pretty(&model).unwrap()
        }
    };
    let file = dir.join(format!("case{i}.json"));
    std::fs::write(&file, text).unwrap();
    vec!["verify".into(), file.display().to_string()]
}

#[test]
fn bad_input_is_a_one_line_error_with_exit_code_2() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/bad_input.json")).unwrap();
    let table: Value = serde_json::from_str(&text).unwrap();
    let dir = std::env::temp_dir().join(format!("rotorproof-bad-input-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut failures = Vec::new();
    for (i, case) in table["cases"].as_array().unwrap().iter().enumerate() {
        let name = case["name"].as_str().unwrap();
        let args = args_for(case, &dir, i);
        let argv: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = common::rotorproof(&argv);
        let err = common::stderr(&out);
        let lines: Vec<&str> = err.lines().collect();
        let wanted: Vec<&str> = case["error"].as_array().unwrap().iter().map(|s| s.as_str().unwrap()).collect();
        let ok = out.status.code() == Some(2)
            && lines.len() == 1
            && !err.contains("panicked")
            && wanted.iter().all(|w| err.contains(w));
        if !ok {
            failures.push(format!("{name}: exit {:?}, stderr {err:?}, wanted {wanted:?}", out.status.code()));
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    assert!(failures.is_empty(), "{} case(s) failed:\n{}", failures.len(), failures.join("\n"));
}

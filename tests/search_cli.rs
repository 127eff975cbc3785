//! `rotorproof search`: the front of the hexa and octo searches (the Ch. 5
//! comparison's frames), `--json`, `--all`, thrust limits, and hostile flags
//! (one line, exit 2).

mod common;

fn json(args: &[&str]) -> serde_json::Value {
    let mut all = vec!["search"];
    all.extend_from_slice(args);
    all.push("--json");
    let o = common::rotorproof(&all);
    assert_eq!(o.status.code(), Some(0), "{args:?}: {}", common::stderr(&o));
    serde_json::from_str(&common::stdout(&o)).unwrap()
}

fn spins(report: &serde_json::Value) -> Vec<String> {
    report["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["spins"].as_str().unwrap().to_string())
        .collect()
}

#[test]
fn hexa_and_octo_fronts() {
    let hexa = json(&["hexa", "--rotors", "6"]);
    assert_eq!(hexa["classes"], 8);
    assert_eq!(hexa["group_order"], 24);
    // NNPNPP is the class of the dissertation's NNPPNP (PNPNNP from rotor 1).
    assert_eq!(spins(&hexa), ["NNPNPP", "NNPNNP"]);
    let octo = json(&["octo", "--max-failures", "4"]);
    assert_eq!(octo["classes"], 18);
    assert_eq!(spins(&octo), ["NPNPNPNP", "NNNNPPPP", "NNPNPPNP"]);
    assert_eq!(octo["rows"][0]["survive_any"][2]["exact"], "2√2");
    assert_eq!(octo["rows"][1]["survive_any"][1]["exact"], "4/3");
    // --all lists every class, the front first here, NNPPNNPP off the front
    let all = json(&["octo", "--max-failures", "4", "--all"]);
    let rows = all["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 18);
    let orbits: u64 = rows.iter().map(|r| r["orbit"].as_u64().unwrap()).sum();
    assert_eq!(orbits, 256);
    let paired = rows.iter().find(|r| r["spins"] == "NNPPNNPP").unwrap();
    assert_eq!(paired["front"], false);
}

#[test]
fn a_thrust_limit_changes_the_counts_not_the_classes() {
    // T/W 2 on the hexa: every threshold above 2 makes its patterns uncompensable.
    let limited = json(&["hexa", "--thrust-to-weight", "2", "--all"]);
    let unlimited = json(&["hexa", "--all"]);
    assert_eq!(limited["classes"], unlimited["classes"]);
    // f_max = R·m·g/n = 2·2·9.8/6
    assert_eq!(limited["f_max"]["exact"], "98/15");
    let same = json(&["hexa", "--f-max", "98/15", "--all"]);
    assert_eq!(same["rows"], limited["rows"]);
}

#[test]
fn markdown_table_names_the_group_and_the_classes() {
    let o = common::rotorproof(&["search", "hexa"]);
    assert_eq!(o.status.code(), Some(0));
    let out = common::stdout(&o);
    assert!(
        out.starts_with("hexa: 64 spin strings, group of order 24"),
        "{out}"
    );
    assert!(out.contains("| NNPNPP | 12 | 1/1, 4/6, 3/15 |"), "{out}");
}

#[test]
fn a_model_file_uses_the_spin_flip_only() {
    let model = concat!(env!("CARGO_MANIFEST_DIR"), "/models/hexa-nnppnp.json");
    let r = json(&[model, "--all"]);
    assert_eq!(r["group_order"], 2);
    assert_eq!(r["classes"], 32);
    assert_eq!(r["symmetries"][0], "spin flip");
}

#[test]
fn hostile_flags_are_one_line_exit_2() {
    let cases: [(&[&str], &str); 9] = [
        (
            &["hexa", "--rotors", "8"],
            "--rotors 8 disagrees with hexa, which has 6 rotors",
        ),
        (
            &["quad", "--max-failures", "5"],
            "--max-failures 5 exceeds the 4 rotors",
        ),
        (
            &["hexa", "--f-max", "3", "--thrust-to-weight", "2"],
            "--thrust-to-weight",
        ),
        (&["hexa", "--f-max", "0"], "must be positive"),
        (&["hexa", "--f-max", "-1"], "must be positive"),
        (&["hexa", "--thrust-to-weight", "-2"], "must be positive"),
        (&["hexa", "--max-failures", "-1"], "'-1'"),
        (&["hex"], "neither a frame (quad, hexa, octo, dodeca)"),
        // 12 rotors of explicit geometry: 2048 classes under the flip alone.
        (
            &["models/real/ardupilot-dodecahexa-x.json"],
            "2048 classes × 79 patterns = 161792 pattern decisions exceed the limit of 100000",
        ),
    ];
    for (args, wanted) in cases {
        let mut all = vec!["search"];
        all.extend_from_slice(args);
        let o = common::rotorproof(&all);
        let err = common::stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(wanted), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert_eq!(common::stdout(&o), "", "{args:?}");
    }
}

#[test]
fn a_tilted_model_gets_no_symmetry() {
    // The spin flip keeps a tilted rotor's (r × n)_z in T_z, so it is not a symmetry.
    let model = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/ardupilot/tilted.json"
    );
    let r = json(&[model, "--all"]);
    assert_eq!(r["group_order"], 1);
    assert_eq!(r["classes"], 16);
    assert_eq!(r["symmetries"].as_array().unwrap().len(), 0);
    assert!(
        r["rows"]
            .as_array()
            .unwrap()
            .iter()
            .all(|c| c["orbit"] == 1)
    );
}

#[test]
fn no_arrangement_hovering_exits_1() {
    let o = common::rotorproof(&["search", "quad", "--thrust-to-weight", "1/2"]);
    assert_eq!(o.status.code(), Some(1), "{}", common::stderr(&o));
    assert!(common::stdout(&o).contains("cannot hover"));
}

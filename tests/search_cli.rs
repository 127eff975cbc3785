//! `rotorproof search`: the front of the hexa and octo searches (the Ch. 5
//! comparison's frames), `--json`, `--all`, thrust limits, and hostile flags
//! (one line, exit 2).

use crate::common;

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

/// A model file gets the symmetries of its geometry and motors, found exactly:
/// the regular hexa of hexa-nnppnp.json has the built-in hexa's D_6 × flip and
/// the same front; the coaxial X8 adds the swaps of its four coaxial pairs.
#[test]
fn a_model_file_gets_the_symmetries_of_its_geometry() {
    let model = concat!(env!("CARGO_MANIFEST_DIR"), "/models/hexa-nnppnp.json");
    let r = json(&[model, "--all"]);
    assert_eq!(r["group_order"], 24);
    assert_eq!(r["classes"], 8);
    assert_eq!(
        r["symmetries"],
        serde_json::json!(["spin flip", "rotation by 60°", "reflection across 0°"])
    );
    let x8 = json(&["models/coaxial-x8.json"]);
    assert_eq!(x8["group_order"], 256);
    assert_eq!(x8["classes"], 13);
    assert_eq!(x8["symmetries"][3], "swap of coincident rotors");
    // the alternating tops (NPNP… with each pair opposite) and the paired tops
    assert_eq!(spins(&x8), ["NPNPNPNP", "NNPPNNPP"]);
    let orbits: u64 = json(&["models/coaxial-x8.json", "--all"])["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["orbit"].as_u64().unwrap())
        .sum();
    assert_eq!(orbits, 256);
}

/// `--objective`: the best classes under it, every tie, listed first.
#[test]
fn objectives_pick_the_best_classes_with_their_ties() {
    // threshold:2 on the octo to K = 4: only NPNPNPNP survives any 2 failures (above 2√2)
    let t = json(&["octo", "--max-failures", "4", "--objective", "threshold:2"]);
    assert_eq!(t["objective"], "threshold:2");
    assert_eq!(spins(&t), ["NPNPNPNP"]);
    assert_eq!(t["best_size"], 1);
    assert_eq!(t["front_size"], 3);
    // count:1 on the octo: every class compensating all 8 single failures ties
    let c = json(&["octo", "--objective", "count:1"]);
    let rows = c["rows"].as_array().unwrap();
    assert!(
        rows.len() >= 3
            && rows
                .iter()
                .all(|r| r["counts"][1][0] == 8 && r["best"] == true)
    );
    // survive on the hexa: depth 0 at best, then the least T/W to hover (1), which three
    // classes share (the counts do not enter), ranked as the front ranks them
    let s = json(&["hexa", "--objective", "survive", "--all"]);
    let rows = s["rows"].as_array().unwrap();
    let best: Vec<&str> = rows
        .iter()
        .filter(|r| r["best"] == true)
        .map(|r| r["spins"].as_str().unwrap())
        .collect();
    assert_eq!(best, ["NNPNPP", "NNNPPP", "NPNPNP"]);
    assert_eq!(s["best_size"], 3);
    assert_eq!(rows[3]["spins"], "NNPNNP");
    // the Markdown says which objective and adds a best column
    let o = common::rotorproof(&[
        "search",
        "octo",
        "--max-failures",
        "4",
        "--objective",
        "threshold:2",
    ]);
    let out = common::stdout(&o);
    assert!(
        out.contains("Objective threshold:2: 1 best (tied), listed first."),
        "{out}"
    );
    assert!(out.contains("| front | best |"), "{out}");
}

#[test]
fn hostile_flags_are_one_line_exit_2() {
    let cases: [(&[&str], &str); 12] = [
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
        // 16 rotors with no symmetry but the flip: 2^15 classes.
        (
            &["models/bench/irregular-16.json"],
            "32768 classes × 137 patterns = 4489216 pattern decisions exceed the limit of 100000",
        ),
        (
            &["hexa", "--objective", "acai"],
            "'acai' is not one of front, survive",
        ),
        (&["hexa", "--objective", "count:x"], "--objective"),
        (
            &["hexa", "--objective", "threshold:3"],
            "--objective threshold:3 reads 3 failures; --max-failures is 2",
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

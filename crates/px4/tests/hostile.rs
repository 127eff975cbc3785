//! Hostile and broken input: one line naming the file, line and parameter; never a panic.

use rotorproof_px4::read;

const QUAD: &str = "param set-default CA_ROTOR_COUNT 4\n\
    param set-default CA_ROTOR0_PX 0.15\nparam set-default CA_ROTOR0_PY 0.15\n\
    param set-default CA_ROTOR1_PX -0.15\nparam set-default CA_ROTOR1_PY -0.15\n\
    param set-default CA_ROTOR2_PX 0.15\nparam set-default CA_ROTOR2_PY -0.15\n\
    param set-default CA_ROTOR3_PX -0.15\nparam set-default CA_ROTOR3_PY 0.15\n";

fn with(extra: &str) -> Vec<u8> {
    format!("{QUAD}{extra}").into_bytes()
}

fn replaced(from: &str, to: &str) -> Vec<u8> {
    assert!(QUAD.contains(from));
    QUAD.replacen(from, to, 1).into_bytes()
}

#[test]
fn every_bad_input_is_one_line_naming_what_is_wrong() {
    let long_number = format!("0.{}", "1".repeat(59));
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        (
            "duplicate",
            with("param set CA_ROTOR2_PX 0.2\n"),
            "f:10: CA_ROTOR2_PX: set twice, on lines 6 and 10",
        ),
        (
            "missing count",
            replaced("param set-default CA_ROTOR_COUNT 4\n", ""),
            "f: CA_ROTOR_COUNT: missing",
        ),
        (
            "count 40",
            replaced("COUNT 4", "COUNT 40"),
            "f:1: CA_ROTOR_COUNT: 40 rotors: rotorproof handles 4 to 16",
        ),
        (
            "count 3",
            replaced("COUNT 4", "COUNT 3"),
            "f:1: CA_ROTOR_COUNT: 3 rotors",
        ),
        (
            "count not whole",
            replaced("COUNT 4", "COUNT 4.5"),
            "f:1: CA_ROTOR_COUNT: 9/2 is not a whole number",
        ),
        (
            "10^400",
            replaced("PX 0.15", "PX 1e400"),
            "f:2: CA_ROTOR0_PX: '1e400' is not an exact number: exponent beyond ±30",
        ),
        (
            "61 characters",
            replaced("PX 0.15", &format!("PX {long_number}")),
            "f:2: CA_ROTOR0_PX: ",
        ),
        (
            "not a number",
            replaced("PX 0.15", "PX abc"),
            "f:2: CA_ROTOR0_PX: 'abc' is not an exact number",
        ),
        (
            "nan",
            replaced("PX 0.15", "PX nan"),
            "f:2: CA_ROTOR0_PX: 'nan' is not an exact number",
        ),
        (
            "fraction",
            replaced("PX 0.15", "PX 3/20"),
            "f:2: CA_ROTOR0_PX: '3/20' is not a decimal number",
        ),
        (
            "KM = 0",
            with("param set-default CA_ROTOR1_KM 0\n"),
            "f:10: CA_ROTOR1_KM: 0 gives no spin direction",
        ),
        (
            "tilted AX",
            with("param set-default CA_ROTOR2_AX 0.1\n"),
            "f:10: CA_ROTOR2_AX: axis (1/10, 0, -1) (FRD) is not straight up",
        ),
        (
            "tilted AY",
            with("param set-default CA_ROTOR2_AY -1\n"),
            "f:10: CA_ROTOR2_AY: axis (0, -1, -1) (FRD) is not straight up",
        ),
        (
            "downward AZ",
            with("param set-default CA_ROTOR0_AZ 1\n"),
            "f:10: CA_ROTOR0_AZ: axis (0, 0, 1) (FRD) is not straight up",
        ),
        (
            "CA_AIRFRAME 1",
            with("param set-default CA_AIRFRAME 1\n"),
            "f:10: CA_AIRFRAME: 1 (Fixed-wing) has no multicopter rotor set",
        ),
        (
            "CA_AIRFRAME 99",
            with("param set-default CA_AIRFRAME 99\n"),
            "f:10: CA_AIRFRAME: 99 (not a value PX4 defines) has no multicopter rotor set",
        ),
        (
            "unknown param flag",
            with("param set-default -x MAV_TYPE 13\n"),
            "f:10: '-x' is not an option of PX4's param command this reader knows (-s, -c)",
        ),
        (
            "negative CA_R_REV",
            with("param set-default CA_R_REV -1\n"),
            "f:10: CA_R_REV: -1: a bitmask of rotors is not negative",
        ),
        (
            "VTOL with three lift rotors",
            with("param set-default CA_AIRFRAME 2\nparam set-default CA_ROTOR3_AX 1\n"),
            "f:1: CA_ROTOR_COUNT: 3 lift rotors: rotorproof analyses 4 to 16",
        ),
        (
            "tilted rotor of a multirotor with tilt",
            with("param set-default CA_AIRFRAME 8\nparam set-default CA_ROTOR1_AY 0.5\n"),
            "f:11: CA_ROTOR1_AY: axis (0, 1/2, -1) (FRD) is not straight up: a model file \
             tilts a rotor only about its arm by a multiple of 15°, which PX4's axes do not state",
        ),
        (
            "rotor beyond count",
            with("param set-default CA_ROTOR4_PX 1\n"),
            "f:10: CA_ROTOR4_PX: rotor 4 is beyond CA_ROTOR_COUNT 4",
        ),
        (
            "missing rotor",
            replaced(
                "param set-default CA_ROTOR3_PX -0.15\nparam set-default CA_ROTOR3_PY 0.15\n",
                "",
            ),
            "f: CA_ROTOR3: missing: neither CA_ROTOR3_PX nor CA_ROTOR3_PY",
        ),
        (
            "negative CT",
            with("param set-default CA_ROTOR0_CT -1\n"),
            "f:10: CA_ROTOR0_CT: -1: the thrust coefficient must be positive",
        ),
        (
            "two values",
            with("param set-default MAV_TYPE 13 14\n"),
            "f:10: MAV_TYPE: expected 'param set-default NAME VALUE'",
        ),
        (
            "bad name",
            with("param set-default CA-ROTOR 1\n"),
            "f:10: 'CA-ROTOR' is not a PX4 parameter name",
        ),
        (
            "binary",
            b"\x7fELF\x02\x01\x01\0\0\0param".to_vec(),
            "f:1: binary data (a NUL byte)",
        ),
        (
            "non-UTF-8",
            with("").into_iter().chain(*b"# caf\xe9\n").collect(),
            "f:10: not UTF-8 text",
        ),
        (
            "overlong line",
            with(&format!("# {}\n", "x".repeat(5000))),
            "f:10: line of 5002 bytes: at most 4096 bytes a line",
        ),
        ("empty", Vec::new(), "f: no PX4 parameters"),
        (
            "plain text",
            b"hello world\n".to_vec(),
            "f: no PX4 parameters",
        ),
        (
            "mixed formats",
            with("1\t1\tCA_ROTOR0_PZ\t0\t9\n"),
            "f:10: mixes airframe-script lines (first at line 1) and QGroundControl lines (first at line 10)",
        ),
        (
            "bad qgc line",
            b"1\t1\tCA_ROTOR_COUNT\t4\t6\nCA_ROTOR0_PX 1\n".to_vec(),
            "f:2: 'CA_ROTOR0_PX 1' is not a QGroundControl parameter line",
        ),
        (
            "exact not set",
            with("# rotorproof-exact CA_ROTOR1_PZ = √2\n"),
            "f:10: CA_ROTOR1_PZ: rotorproof-exact annotates a parameter the file does not set",
        ),
        (
            "exact twice",
            with(
                "# rotorproof-exact CA_ROTOR1_PX = -3/20\n# rotorproof-exact CA_ROTOR1_PX = -3/20\n",
            ),
            "f:11: CA_ROTOR1_PX: rotorproof-exact given twice, on lines 10 and 11",
        ),
        (
            "exact far",
            with("# rotorproof-exact CA_ROTOR1_PX = -√2/10\n"),
            "f:4: CA_ROTOR1_PX: '-0.15' is not within its printed precision of the rotorproof-exact value -√2/10 (line 10)",
        ),
        (
            "exact unreadable",
            with("# rotorproof-exact CA_ROTOR1_PX = x\n"),
            "f:10: CA_ROTOR1_PX: rotorproof-exact: 'x' is not an exact number",
        ),
        (
            "exact irrational KM",
            with(
                "param set-default CA_ROTOR1_KM 0.07071\n# rotorproof-exact CA_ROTOR1_KM = √2/20\n",
            ),
            "f:10: CA_ROTOR1_KM: √2/20 is not rational",
        ),
    ];
    for (what, input, want) in cases {
        let e = read(&input, "f")
            .err()
            .unwrap_or_else(|| panic!("{what}: accepted"));
        let text = e.to_string();
        assert!(
            text.starts_with(want),
            "{what}: got {text:?}, want {want:?}"
        );
        assert!(!text.contains('\n'), "{what}: not one line: {text:?}");
        assert!(text.len() < 300, "{what}: too long: {text:?}");
    }
}

#[test]
fn a_file_over_1_mib_is_refused_before_it_is_read() {
    let big = vec![b'#'; (1 << 20) + 1];
    let e = read(&big, "big").unwrap_err().to_string();
    assert_eq!(
        e,
        "big: 1048577 bytes: a PX4 file is at most 1048576 bytes (1 MiB)"
    );
}

#[test]
fn arbitrary_bytes_never_panic() {
    // A deterministic mix of the file's own pieces, cut and spliced.
    let pieces: [&[u8]; 8] = [
        b"param set-default ",
        b"CA_ROTOR_COUNT ",
        b"CA_ROTOR1_PX ",
        b"1e30\n",
        b"\t",
        b"# rotorproof-exact CA_ROTOR1_PX = 5\xe2\x88\x9a3\n",
        b"\xff",
        b"-0.\n",
    ];
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    for _ in 0..2000 {
        let mut input = Vec::new();
        for _ in 0..(seed % 12) {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            input.extend_from_slice(pieces[(seed % 8) as usize]);
        }
        let _ = read(&input, "fuzz").map(|f| f.rotors.len());
    }
}

#[test]
fn long_values_are_quoted_short() {
    let huge = format!("{}e30", "9".repeat(40));
    let cases = [
        (
            "COUNT 4",
            format!("COUNT {huge}"),
            "f:1: CA_ROTOR_COUNT: 9999",
        ),
        (
            "PX 0.15",
            format!("PX 0.15\nparam set-default CA_ROTOR0_CT -{huge}"),
            "f:3: CA_ROTOR0_CT: -9999",
        ),
        (
            "PX 0.15",
            format!("PX 0.15\n# rotorproof-exact CA_ROTOR0_PX = {huge} + {huge}√2"),
            "f:3: CA_ROTOR0_PX: ",
        ),
    ];
    for (from, to, want) in cases {
        let e = read(&replaced(from, &to), "f").unwrap_err().to_string();
        assert!(e.len() < 200 && e.starts_with(want), "{e}");
    }
    let e = read(&replaced("COUNT 4", &format!("COUNT {huge}")), "f").unwrap_err();
    assert!(e.problem.ends_with("is out of range"), "{e}");
}

//! `read(export(rotors))` gives the rotors back exactly, irrational positions included.

use rotorproof_px4::{Px4Rotor, Q, Q23, Rotation, export, read};

fn rotor(x: &str, y: &str, z: &str, rotation: Rotation, c_m: &str, ct: Option<&str>) -> Px4Rotor {
    Px4Rotor {
        x: Q23::parse(x).unwrap(),
        y: Q23::parse(y).unwrap(),
        z: Q23::parse(z).unwrap(),
        rotation,
        c_m: Q::parse(c_m).unwrap(),
        ct: ct.map(|c| Q::parse(c).unwrap()),
        reversible: false,
    }
}

fn reversible(r: Px4Rotor) -> Px4Rotor {
    Px4Rotor {
        reversible: true,
        ..r
    }
}

fn frames() -> Vec<(&'static str, Vec<Px4Rotor>)> {
    use Rotation::{Clockwise as N, CounterClockwise as P};
    vec![
        (
            "hexa on √3",
            vec![
                rotor("0", "1/5", "0", P, "0.0025", None),
                rotor("√3/10", "1/10", "0", N, "0.0025", None),
                rotor("√3/10", "-1/10", "0", P, "0.0025", None),
                rotor("0", "-1/5", "0", N, "0.0025", None),
                rotor("-√3/10", "-1/10", "0", P, "0.0025", None),
                rotor("-√3/10", "1/10", "0", N, "0.0025", None),
            ],
        ),
        (
            "coaxial quad, per-rotor motors",
            vec![
                rotor("√2/10", "√2/10", "1/20", P, "1/3", Some("8")),
                reversible(rotor("√2/10", "√2/10", "-1/20", N, "0.05", Some("10.25"))),
                rotor("-√2/10", "√2/10", "0.05", P, "0.05", Some("1/7")),
                rotor("-√2/10", "√2/10", "-0.05", N, "0.05", Some("8")),
                reversible(rotor("1/4 + √3/8", "-5√2/8", "0", P, "0.05", Some("8"))),
                rotor(
                    "-12345.678",
                    "0.000000001",
                    "1/1000000000000",
                    N,
                    "0.05",
                    Some("8"),
                ),
            ],
        ),
    ]
}

#[test]
fn export_then_read_is_the_identity() {
    for (name, rotors) in frames() {
        let script = export(name, &rotors);
        let back =
            read(script.as_bytes(), "exported").unwrap_or_else(|e| panic!("{name}: {e}\n{script}"));
        assert_eq!(back.rotors, rotors, "{name}\n{script}");
        assert_eq!(back.name.as_deref(), Some(name));
        assert_eq!(back.ignored, 1, "{name}: the rc.mc_defaults line");
    }
}

#[test]
fn a_value_that_is_not_a_short_decimal_is_a_rounded_float_with_its_exact_annotation() {
    let (_, rotors) = &frames()[0];
    let script = export("hexa", rotors);
    assert!(
        script.contains(
            "# rotorproof-exact CA_ROTOR1_PX = √3/10\nparam set-default CA_ROTOR1_PX 0.173205081\n"
        ),
        "{script}"
    );
    assert!(
        script.contains("param set-default CA_ROTOR0_PY -0.2\n"),
        "{script}"
    );
    assert!(
        script.contains("param set-default CA_ROTOR1_KM -0.0025\n"),
        "{script}"
    );
    assert!(!script.contains("_PZ"), "z = 0 is PX4's default: {script}");
    assert!(!script.contains("_CT"), "no f_max, no CT: {script}");
    assert!(
        script.contains("param set-default CA_AIRFRAME 0\nparam set-default CA_ROTOR_COUNT 6\n")
    );
    // Rounding is exact (half away from zero), negative values included.
    let (_, rotors) = &frames()[1];
    let script = export("x", rotors);
    assert!(
        script.contains(
            "# rotorproof-exact CA_ROTOR0_KM = 1/3\nparam set-default CA_ROTOR0_KM 0.333333333\n"
        ),
        "{script}"
    );
    assert!(
        script.contains("param set-default CA_ROTOR4_PY 0.883883476\n"),
        "5√2/8 = 0.88388347648…: {script}"
    );
    assert!(
        script.contains("param set-default CA_ROTOR2_CT 0.142857143\n"),
        "{script}"
    );
    assert!(
        script.contains("param set-default CA_ROTOR5_PZ 0.000000000\n"),
        "{script}"
    );
}

#[test]
fn an_edited_float_invalidates_its_annotation() {
    let (_, rotors) = &frames()[0];
    let script =
        export("hexa", rotors).replace("CA_ROTOR1_PX 0.173205081", "CA_ROTOR1_PX 0.173205083");
    let e = read(script.as_bytes(), "edited").unwrap_err().to_string();
    assert!(
        e.contains("CA_ROTOR1_PX: '0.173205083' is not within its printed precision"),
        "{e}"
    );
    // One unit less in the last place is still within half a unit: no.
    let script =
        export("hexa", rotors).replace("CA_ROTOR1_PX 0.173205081", "CA_ROTOR1_PX 0.17320508");
    assert!(
        read(script.as_bytes(), "shorter").is_ok(),
        "0.17320508 ± 5e-9 holds √3/10"
    );
}

#[test]
fn a_name_with_control_characters_stays_one_metadata_line() {
    let (_, rotors) = &frames()[0];
    let script = export("two\nlines", rotors);
    assert!(script.contains("# @name two lines\n"));
    assert_eq!(
        read(script.as_bytes(), "n").unwrap().name.as_deref(),
        Some("two lines")
    );
}

//! The shipped PX4 files, both formats, detection and the conversion to FLU.

use rotorproof_px4::{Format, Px4Frame, Q, Q23, Rotation, read};

fn shipped(name: &str) -> Px4Frame {
    let path = format!(
        "{}/../../models/real/px4/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    read(&bytes, name).unwrap_or_else(|e| panic!("{e}"))
}

fn q(s: &str) -> Q23 {
    Q23::parse(s).unwrap()
}

fn spins(f: &Px4Frame) -> String {
    f.rotors
        .iter()
        .map(|r| match r.rotation {
            Rotation::CounterClockwise => 'P',
            Rotation::Clockwise => 'N',
        })
        .collect()
}

#[test]
fn the_shipped_files_give_their_geometry_spins_and_ignored_lines() {
    // (file, @name, spins, ignored lines, rotor 1's (x, y, z) in FLU)
    let table = [
        (
            "4001_quad_x",
            "Generic Quadcopter",
            "PPNN",
            1,
            ("0.15", "-0.15", "0"),
        ),
        (
            "6001_hexa_x",
            "Generic Hexarotor x geometry",
            "NPNPPN",
            2,
            ("0", "-0.5", "0"),
        ),
        (
            "11001_hexa_cox",
            "Generic Hexarotor coaxial geometry",
            "NPNPNP",
            2,
            ("0.25", "-0.433", "0.05"),
        ),
        (
            "12001_octo_cox",
            "Generic 10\" Octo coaxial geometry",
            "PNPNPNPN",
            2,
            ("0.35", "-0.35", "0.05"),
        ),
        (
            "6011_gazebo-classic_typhoon_h480",
            "Typhoon H480 SITL",
            "NPNPPN",
            29,
            ("0", "-1", "0"),
        ),
    ];
    for (file, name, want_spins, ignored, (x, y, z)) in table {
        let f = shipped(file);
        assert_eq!(f.format, Format::AirframeScript, "{file}");
        assert_eq!(f.name.as_deref(), Some(name), "{file}");
        assert_eq!(spins(&f), want_spins, "{file}");
        assert_eq!(f.ignored, ignored, "{file}");
        let r = &f.rotors[0];
        assert_eq!((&r.x, &r.y, &r.z), (&q(x), &q(y), &q(z)), "{file}");
        assert!(
            f.rotors
                .iter()
                .all(|r| r.c_m == Q::parse("0.05").unwrap() && r.ct.is_none())
        );
    }
}

#[test]
fn coaxial_pairs_share_a_position_and_differ_in_height_and_spin() {
    let f = shipped("11001_hexa_cox");
    for pair in f.rotors.chunks(2) {
        assert_eq!((&pair[0].x, &pair[0].y), (&pair[1].x, &pair[1].y));
        assert_eq!(pair[0].z, -pair[1].z.clone());
        assert_ne!(pair[0].rotation, pair[1].rotation);
    }
    let notes = f.notes.join("\n");
    assert!(
        notes.contains("KM absent for PX4 rotor(s) 1, 3, 5"),
        "{notes}"
    );
    assert!(notes.contains("CT absent"), "{notes}");
}

#[test]
fn a_qgroundcontrol_file_reads_as_the_script_does() {
    let text = "# Onboard parameters for Vehicle 1\n#\n# Vehicle-Id Component-Id Name Value Type\n\
        1\t1\tCA_AIRFRAME\t0\t6\n1\t1\tCA_ROTOR_COUNT\t4\t6\n\
        1\t1\tCA_ROTOR0_PX\t0.15\t9\n1\t1\tCA_ROTOR0_PY\t0.15\t9\n\
        1\t1\tCA_ROTOR1_PX\t-0.15\t9\n1\t1\tCA_ROTOR1_PY\t-0.15\t9\n\
        1\t1\tCA_ROTOR2_PX\t0.15\t9\n1\t1\tCA_ROTOR2_PY\t-0.15\t9\n1\t1\tCA_ROTOR2_KM\t-0.05\t9\n\
        1\t1\tCA_ROTOR3_PX\t-0.15\t9\n1\t1\tCA_ROTOR3_PY\t0.15\t9\n1\t1\tCA_ROTOR3_KM\t-0.05\t9\n\
        1\t1\tCA_ROTOR3_CT\t12.5\t9\n1\t1\tMPC_THR_HOVER\t0.5\t9\r\n";
    let f = read(text.as_bytes(), "quad.params").unwrap();
    let script = shipped("4001_quad_x");
    assert_eq!(f.format, Format::QgcParams);
    assert_eq!(f.name, None);
    assert_eq!(f.ignored, 1);
    for (a, b) in f.rotors.iter().zip(&script.rotors) {
        assert_eq!(
            (&a.x, &a.y, &a.z, a.rotation, &a.c_m),
            (&b.x, &b.y, &b.z, b.rotation, &b.c_m)
        );
    }
    assert_eq!(f.rotors[3].ct, Some(Q::parse("12.5").unwrap()));
}

#[test]
fn decimals_are_read_exactly_and_defaults_are_module_yaml_s() {
    let text = "param set CA_ROTOR_COUNT 4\n\
        param set-default CA_ROTOR0_PX 0.1\nparam set-default CA_ROTOR0_AZ -2\n\
        param set-default CA_ROTOR1_PY 1e-1\nparam set-default CA_ROTOR1_AX 0\n\
        param set-default CA_ROTOR2_PX -0.1 # a trailing comment\n\
        param set-default CA_ROTOR3_PY -.1\nparam set-default CA_ROTOR3_KM -0.0025\n";
    let f = read(text.as_bytes(), "t").unwrap();
    let tenth = q("1/10");
    assert_eq!(f.rotors[0].x, tenth);
    assert_eq!(f.rotors[1].y, -tenth.clone());
    assert_eq!(f.rotors[3].y, tenth);
    assert_eq!(f.rotors[3].c_m, Q::parse("1/400").unwrap());
    assert_eq!(f.rotors[0].rotation, Rotation::CounterClockwise);
    assert_eq!(f.rotors[3].rotation, Rotation::Clockwise);
    assert_eq!(f.ignored, 0);
}

#[test]
fn more_rotors_than_px4_allocates_is_said_in_a_note() {
    let mut text = String::from("param set-default CA_ROTOR_COUNT 14\n");
    for i in 0..14 {
        text += &format!("param set-default CA_ROTOR{i}_PX {i}\n");
    }
    let f = read(text.as_bytes(), "t").unwrap();
    assert_eq!(f.rotors.len(), 14);
    assert!(
        f.notes.iter().any(|n| n.contains("at most 12")),
        "{:?}",
        f.notes
    );
}

#[test]
fn float32_expansions_are_read_as_their_shortest_decimal_with_a_note() {
    // QGroundControl prints PX4's float32 0.15 with float64 digits; 0.1234567891 is no
    // float32's expansion and stays as written.
    let text = "1\t1\tCA_ROTOR_COUNT\t4\t6\n\
        1\t1\tCA_ROTOR0_PX\t0.15000000596046448\t9\n1\t1\tCA_ROTOR1_PX\t-0.15\t9\n\
        1\t1\tCA_ROTOR2_PY\t0.05000000074505806\t9\n1\t1\tCA_ROTOR3_PY\t0.1234567891\t9\n";
    let f = read(text.as_bytes(), "qgc.params").unwrap();
    assert_eq!(f.rotors[0].x, q("3/20"));
    assert_eq!(f.rotors[2].y, q("-1/20"));
    assert_eq!(f.rotors[3].y, q("-0.1234567891"));
    let notes = f.notes.join("\n");
    assert!(
        notes.contains(
            "2 value(s) (CA_ROTOR0_PX 0.15000000596046448, …) are float32 values printed with \
             float64 digits and are read as the shortest decimal giving the same float32 \
             (0.15000000596046448 → 0.15)"
        ),
        "{notes}"
    );
    assert!(
        notes.contains("1 value(s) (CA_ROTOR3_PY, …) have more significant digits"),
        "{notes}"
    );
}

const QUAD: &str = "param set-default CA_ROTOR_COUNT 4\n\
    param set-default CA_ROTOR0_PX 0.15\nparam set-default CA_ROTOR0_PY 0.15\n\
    param set-default CA_ROTOR1_PX -0.15\nparam set-default CA_ROTOR1_PY -0.15\n\
    param set-default CA_ROTOR2_PX 0.15\nparam set-default CA_ROTOR2_PY -0.15\n\
    param set-default CA_ROTOR2_KM -0.05\n\
    param set-default CA_ROTOR3_PX -0.15\nparam set-default CA_ROTOR3_PY 0.15\n\
    param set-default CA_ROTOR3_KM -0.05\n";

fn geometry(f: &Px4Frame) -> Vec<(Q23, Q23, Q23, Rotation)> {
    f.rotors
        .iter()
        .map(|r| (r.x.clone(), r.y.clone(), r.z.clone(), r.rotation))
        .collect()
}

#[test]
fn param_flags_before_the_name_and_a_trailing_fail_are_accepted() {
    let plain = read(QUAD.as_bytes(), "t").unwrap();
    let flagged = QUAD
        .replace("set-default CA_ROTOR0_PX", "set-default -s CA_ROTOR0_PX")
        .replace("set-default CA_ROTOR1_PY", "set-default -c CA_ROTOR1_PY")
        .replace("CA_ROTOR3_KM -0.05", "CA_ROTOR3_KM -0.05 fail");
    assert_ne!(flagged, QUAD);
    let f = read(flagged.as_bytes(), "t").unwrap();
    assert_eq!(geometry(&f), geometry(&plain));
    assert_eq!(f.ignored, 0);
}

#[test]
fn ca_r_rev_marks_reversible_rotors_with_notes_on_the_range() {
    let f = read(
        format!("{QUAD}param set-default CA_R_REV 5\n").as_bytes(),
        "t",
    )
    .unwrap();
    let rev: Vec<bool> = f.rotors.iter().map(|r| r.reversible).collect();
    assert_eq!(rev, [true, false, true, false]);
    let notes = f.notes.join("\n");
    assert!(
        notes.contains("CA_R_REV 5: PX4 rotor(s) 0, 2 reversible"),
        "{notes}"
    );
    assert!(notes.contains("CA_REV_THR_FRAC 0.4 (default)"), "{notes}");
    let g = read(
        format!("{QUAD}param set-default CA_REV_THR_FRAC 0.3\n").as_bytes(),
        "t",
    )
    .unwrap();
    assert!(g.rotors.iter().all(|r| !r.reversible));
    assert!(
        g.notes
            .iter()
            .any(|n| n.starts_with("CA_REV_THR_FRAC 3/10: ")),
        "{:?}",
        g.notes
    );
    assert_eq!(g.ignored, 0, "CA_REV_THR_FRAC is read");
}

#[test]
fn a_qgroundcontrol_dump_s_unused_rotor_slots_are_ignored_with_a_note() {
    let mut text = String::from("1\t1\tCA_ROTOR_COUNT\t4\t6\n");
    for i in 0..12 {
        let x = if i % 2 == 0 { "0.15" } else { "-0.15" };
        let y = if i % 4 < 2 { "0.15" } else { "-0.15" };
        text += &format!("1\t1\tCA_ROTOR{i}_PX\t{x}\t9\n1\t1\tCA_ROTOR{i}_PY\t{y}\t9\n");
    }
    let f = read(text.as_bytes(), "dump.params").unwrap();
    assert_eq!(f.rotors.len(), 4);
    assert_eq!(f.ignored, 0);
    let notes = f.notes.join("\n");
    assert!(
        notes.contains(
            "rotor slot(s) CA_ROTOR4, CA_ROTOR5, CA_ROTOR6, CA_ROTOR7, CA_ROTOR8, CA_ROTOR9, \
             CA_ROTOR10, CA_ROTOR11 beyond CA_ROTOR_COUNT 4 ignored"
        ),
        "{notes}"
    );
}

#[test]
fn a_vtol_s_lift_rotors_are_read_and_its_pusher_left_out() {
    // PX4's 1103 standard VTOL: rotor 4 is a pusher (AX 1, AZ 0); here it is moved to slot 1.
    let text = "param set-default CA_AIRFRAME 2\nparam set-default CA_ROTOR_COUNT 5\n\
        param set-default CA_ROTOR0_PX 0.2\nparam set-default CA_ROTOR0_PY 0.2\n\
        param set-default CA_ROTOR1_PX -0.3\nparam set-default CA_ROTOR1_AX 1\n\
        param set-default CA_ROTOR1_AZ 0\n\
        param set-default CA_ROTOR2_PX -0.2\nparam set-default CA_ROTOR2_PY -0.2\n\
        param set-default CA_ROTOR3_PX 0.2\nparam set-default CA_ROTOR3_PY -0.2\n\
        param set-default CA_ROTOR3_KM -0.05\n\
        param set-default CA_ROTOR4_PX -0.2\nparam set-default CA_ROTOR4_PY 0.2\n\
        param set-default CA_ROTOR4_KM -0.05\nparam set-default CA_R_REV 16\n";
    let f = read(text.as_bytes(), "vtol").unwrap();
    assert_eq!(f.rotors.len(), 4);
    assert_eq!(f.rotors[1].x, q("-1/5"));
    assert_eq!(f.rotors[3].y, q("-1/5"));
    assert!(
        f.rotors[3].reversible,
        "CA_R_REV bit 4 is PX4 rotor 4, here rotor 4"
    );
    assert_eq!(f.ignored, 0);
    let notes = f.notes.join("\n");
    assert!(
        notes.contains("CA_AIRFRAME 2 (Standard VTOL): the multicopter lift rotors"),
        "{notes}"
    );
    assert!(
        notes.contains("PX4 rotors are numbered here 0 → 1, 2 → 2, 3 → 3, 4 → 4"),
        "{notes}"
    );
    assert!(
        notes.contains("PX4 rotor(s) 1 (axis (1, 0, 0) (FRD)) left out"),
        "{notes}"
    );
}

#[test]
fn a_multirotor_with_tilt_is_read_at_its_static_axes() {
    let text =
        format!("{QUAD}param set-default CA_AIRFRAME 8\nparam set-default CA_ROTOR0_TILT 1\n");
    let f = read(text.as_bytes(), "t").unwrap();
    assert_eq!(geometry(&f), geometry(&read(QUAD.as_bytes(), "t").unwrap()));
    assert!(
        f.notes.iter().any(|n| n.starts_with(
            "CA_AIRFRAME 8 (Multirotor with Tilt): the rotors are analysed at their static axes"
        )),
        "{:?}",
        f.notes
    );
}

#[test]
fn a_parameter_set_twice_that_sets_no_geometry_keeps_its_later_value_with_a_note() {
    let text = format!(
        "{QUAD}param set-default MPC_TILTMAX_LND 35\nparam set-default MPC_TILTMAX_LND 25\n"
    );
    let f = read(text.as_bytes(), "t").unwrap();
    assert_eq!(f.ignored, 1);
    assert!(
        f.notes
            .iter()
            .any(|n| n.contains("MPC_TILTMAX_LND (lines 12 and 13)")),
        "{:?}",
        f.notes
    );
    let twice = format!("{QUAD}param set-default CA_ROTOR1_PX 0.2\n");
    let e = read(twice.as_bytes(), "t").unwrap_err().to_string();
    assert_eq!(e, "t:12: CA_ROTOR1_PX: set twice, on lines 4 and 12");
}

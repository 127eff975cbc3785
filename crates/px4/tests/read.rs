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
fn float32_expansions_are_read_as_written_with_a_note() {
    let text = "1\t1\tCA_ROTOR_COUNT\t4\t6\n\
        1\t1\tCA_ROTOR0_PX\t0.15000000596046448\t9\n1\t1\tCA_ROTOR1_PX\t-0.15\t9\n\
        1\t1\tCA_ROTOR2_PY\t0.15\t9\n1\t1\tCA_ROTOR3_PY\t-0.15\t9\n";
    let f = read(text.as_bytes(), "qgc.params").unwrap();
    assert_eq!(f.rotors[0].x, q("0.15000000596046448"));
    assert!(
        f.notes
            .iter()
            .any(|n| n.starts_with("1 value(s) (CA_ROTOR0_PX, …) have more")),
        "{:?}",
        f.notes
    );
}

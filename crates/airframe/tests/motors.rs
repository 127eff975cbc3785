//! Rotor heights, coaxial pairs and per-rotor motors in model files: what the
//! geometry gives C_a, what the parser refuses, and the model writer's round trip.

use rotorproof_airframe::{ModelFile, parse_model};
use rotorproof_field::{Q, Q23};

fn q(s: &str) -> Q {
    Q::parse(s).unwrap()
}

const BODY: &str = r#""mass": "2", "inertia": {"J_x": "0.005", "J_y": "0.005", "J_z": "0.009"},
  "drag": {"c_t": "0.25", "c_r": "0.001"}, "g": "9.8""#;

/// A coaxial quad-X (four corners, two rotors each) with the given motor fields.
fn x8(motors: &str) -> String {
    let corners = [
        ("0.2", "0.2"),
        ("-0.2", "0.2"),
        ("-0.2", "-0.2"),
        ("0.2", "-0.2"),
    ];
    let pos: Vec<String> = corners
        .iter()
        .flat_map(|(x, y)| {
            [
                format!(r#"{{"x": "{x}", "y": "{y}", "z": "0.05"}}"#),
                format!(r#"{{"x": "{x}", "y": "{y}", "z": "-0.05"}}"#),
            ]
        })
        .collect();
    format!(
        r#"{{"name": "x8", "frame": {{"explicit": [{}]}}, "spins": "PNNPPNNP", {motors}, {BODY}}}"#,
        pos.join(", ")
    )
}

#[test]
fn a_coaxial_pair_differs_only_in_the_yaw_entry() {
    let a = parse_model(&x8(
        r#""c_m": ["0.01", "0.02", "0.01", "0.02", "0.01", "0.02", "0.01", "0.02"]"#,
    ))
    .unwrap();
    assert_eq!(a.rotors[0].z, Q23::from(q("0.05")));
    assert_eq!(a.rotors[1].z, Q23::from(q("-0.05")));
    let ca = a.effectiveness();
    for pair in 0..4 {
        let (top, bottom) = (2 * pair, 2 * pair + 1);
        for row in 0..3 {
            assert_eq!(ca[(row, top)], ca[(row, bottom)], "pair {pair} row {row}");
        }
        // Top P with c_m 0.01: −0.01; bottom N with c_m 0.02: +0.02 (each rotor's own c_m).
        let yaw = |j: usize| ca[(3, j)].clone();
        let want = |j: usize| {
            let sign = if a.rotors[j].spin.yaw_sign() < 0 {
                "-"
            } else {
                ""
            };
            Q23::from(q(&format!("{sign}{}", a.rotors[j].c_m)))
        };
        assert_eq!((yaw(top), yaw(bottom)), (want(top), want(bottom)));
    }
    assert_eq!(a.uniform_c_m(), None);
}

#[test]
fn height_enters_only_through_a_tilted_thrust() {
    // An untilted rotor's torque p × e_z does not depend on z; the 6-DOF matrix
    // of a tilted frame does (tilts need polar positions, as here).
    let frame = |z: &str| {
        format!(
            r#"{{"name": "t", "frame": {{"explicit": [{{"r": "0.2", "deg": 0, "z": "{z}"}}, {{"r": "0.2", "deg": 90, "z": "{z}"}}, {{"r": "0.2", "deg": 180, "z": "{z}"}}, {{"r": "0.2", "deg": 270, "z": "{z}"}}]}},
            "spins": "PNPN", "c_m": "0.01", "tilt_deg": [15, -15, 15, -15], {BODY}}}"#
        )
    };
    let (low, high) = (
        parse_model(&frame("0")).unwrap(),
        parse_model(&frame("0.1")).unwrap(),
    );
    assert_ne!(low.effectiveness_6dof(), high.effectiveness_6dof());
    let flat = |a: &rotorproof_airframe::Airframe| {
        let mut a = a.clone();
        for r in &mut a.rotors {
            r.thrust_dir = [Q23::from(0), Q23::from(0), Q23::from(1)];
        }
        a.effectiveness()
    };
    assert_eq!(flat(&low), flat(&high));
}

#[test]
fn motor_fields_take_one_value_or_one_per_rotor() {
    let a = parse_model(&x8(
        r#""c_m": "0.01", "f_max": ["5", "6", "5", "6", "5", "6", "5", "6"], "f_min": "-1""#,
    ))
    .unwrap();
    assert_eq!(a.rotors[1].f_max, Some(q("6")));
    assert!(
        a.rotors
            .iter()
            .all(|r| r.f_min == q("-1") && r.c_m == q("0.01"))
    );
    assert!(a.has_per_rotor_limits() && a.uniform_f_max().is_none());
    assert_eq!(a.largest_f_max(), Some(q("6")));
    let uniform = parse_model(&x8(r#""c_m": "0.01", "f_max": "5""#)).unwrap();
    assert_eq!(uniform.uniform_f_max(), Some(&q("5")));
    assert!(!uniform.has_per_rotor_limits());
}

#[test]
fn bad_motor_fields_name_the_field() {
    let cases = [
        (
            r#""c_m": ["0.01", "0.01"]"#,
            "c_m: 2 values but 'spins' has 8 letters",
        ),
        (
            r#""c_m": "0.01", "f_max": "5", "f_min": "0.5""#,
            "f_min: 0.5 > 0",
        ),
        (
            r#""c_m": "0.01", "f_min": "-1""#,
            "f_min: rotor 1 reverses (f_min < 0) but the model has no f_max",
        ),
        (
            r#""c_m": ["0.01", "0.01", "0.01", "0", "0.01", "0.01", "0.01", "0.01"]"#,
            "c_m[3]: must be positive",
        ),
        (
            r#""c_m": "0.01", "testing_order": [1, 2, 3, 4, 5, 6, 7, 7]"#,
            "testing_order[7]: 7 appears twice",
        ),
    ];
    for (motors, want) in cases {
        let e = parse_model(&x8(motors)).expect_err(motors).to_string();
        assert!(e.starts_with(want), "{motors}: {e}");
    }
}

#[test]
fn set_thrust_range_applies_a_reverse_fraction_of_each_f_max() {
    let mut a = parse_model(&x8(
        r#""c_m": "0.01", "f_max": ["5", "6", "5", "6", "5", "6", "5", "6"]"#,
    ))
    .unwrap();
    a.set_thrust_range(None, Some(&q("2/5"))).unwrap();
    assert_eq!(
        (a.rotors[0].f_min.clone(), a.rotors[1].f_min.clone()),
        (q("-2"), q("-12/5"))
    );
    let mut unlimited = parse_model(&x8(r#""c_m": "0.01""#)).unwrap();
    let e = unlimited
        .set_thrust_range(None, Some(&q("1/2")))
        .unwrap_err();
    assert!(e.0.contains("rotor 1 has no f_max"), "{}", e.0);
    assert!(unlimited.set_thrust_range(None, Some(&q("3/2"))).is_err());
}

#[test]
fn the_model_writer_reads_back_exactly() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models");
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    files.sort();
    let mut texts: Vec<String> = files
        .iter()
        .map(|f| std::fs::read_to_string(f).unwrap())
        .collect();
    texts.push(x8(r#""c_m": "0.01""#).replace(
        r#""c_r": "0.001"}"#,
        r#""c_r": "0.001", "law": "per_mass"}"#,
    ));
    texts.push(x8(r#""c_m": ["0.01", "0.02", "0.01", "0.02", "0.01", "0.02", "0.01", "0.02"], "f_max": ["5", "6", "5", "6", "5", "6", "5", "6"], "f_min": "-1", "testing_order": [8, 7, 6, 5, 4, 3, 2, 1]"#));
    assert!(texts.len() >= 8);
    for text in texts {
        let a = parse_model(&text).unwrap();
        let back = parse_model(&ModelFile::of(&a).unwrap().to_json()).unwrap();
        assert_eq!(back.rotors, a.rotors, "{}", a.name);
        assert_eq!(
            (&back.mass, &back.inertia, &back.g, &back.c_t, &back.c_r),
            (&a.mass, &a.inertia, &a.g, &a.c_t, &a.c_r)
        );
        assert_eq!(back.testing_order, a.testing_order, "{}", a.name);
        assert_eq!(back.effectiveness(), a.effectiveness(), "{}", a.name);
    }
}

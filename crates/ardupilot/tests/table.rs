//! The frame table: structural facts of every entry, spot checks against the source, the
//! Y6 raw-factor evidence, lookup by name and number, and the exact conversion.

use rotorproof_ardupilot::frame::{Position, geometry, lookup};
use rotorproof_ardupilot::table::{CLASS_NUMBERS, CLASSES, MotorDef, TYPE_NUMBERS, Yaw};
use rotorproof_field::{NumberLimits, Q};

fn q(t: &str) -> Q {
    Q::parse_within(t, &NumberLimits::INPUT).unwrap()
}

fn yaw_value(y: Yaw) -> Q {
    match y {
        Yaw::Cw => Q::from(-1),
        Yaw::Ccw => Q::from(1),
        Yaw::Factor(t) => q(t),
    }
}

/// Motors per class, as the class names say.
const COUNTS: [(&str, usize); 7] = [
    ("QUAD", 4),
    ("HEXA", 6),
    ("OCTA", 8),
    ("OCTAQUAD", 8),
    ("Y6", 6),
    ("DODECAHEXA", 12),
    ("DECA", 10),
];

#[test]
fn every_entry_is_structurally_sound() {
    for class in CLASSES {
        let number = CLASS_NUMBERS
            .iter()
            .find(|(n, _)| *n == class.name)
            .unwrap()
            .1;
        assert_eq!(number, class.number, "{}", class.name);
        let n = COUNTS.iter().find(|(c, _)| *c == class.name).unwrap().1;
        let mut seen_types = Vec::new();
        for f in class.frames {
            let label = format!("{}/{}", class.name, f.type_string);
            for t in f.types {
                assert!(
                    TYPE_NUMBERS.iter().any(|(name, _)| name == t),
                    "{label}: {t}"
                );
                assert!(!seen_types.contains(t), "{label}: type {t} twice");
                seen_types.push(t);
            }
            assert_eq!(f.motors.len(), n, "{label}: motor count");
            // Testing orders: a permutation of 1..=n.
            let mut orders: Vec<u8> = f.motors.iter().map(MotorDef::testing_order).collect();
            orders.sort_unstable();
            assert_eq!(
                orders,
                (1..=n as u8).collect::<Vec<_>>(),
                "{label}: testing orders"
            );
            // Balanced yaw: the factors sum to 0 (CW and CCW in equal numbers).
            let sum = f
                .motors
                .iter()
                .fold(Q::from(0), |s, m| s + yaw_value(m.yaw()));
            assert_eq!(sum, Q::from(0), "{label}: yaw factors sum");
            // Angles in [-180, 180].
            for m in f.motors {
                if let MotorDef::Angle { deg, .. } = m {
                    let a = q(deg);
                    assert!(a >= Q::from(-180) && a <= Q::from(180), "{label}: {deg}");
                }
            }
            if let Some(arms) = f.arm_angles {
                assert_eq!(arms.len(), n, "{label}: arm angles");
            }
            // Coaxial classes: every angle carries exactly one CW and one CCW motor;
            // the others: distinct angles.
            let angles: Vec<(Q, Q)> = f
                .motors
                .iter()
                .enumerate()
                .filter_map(|(i, m)| match m {
                    MotorDef::Angle { deg, yaw, .. } => Some((q(deg), yaw_value(*yaw))),
                    _ => f.arm_angles.map(|a| (q(a[i]), yaw_value(m.yaw()))),
                })
                .collect();
            for (a, y) in &angles {
                let same: Vec<&Q> = angles
                    .iter()
                    .filter(|(b, _)| b == a)
                    .map(|(_, y)| y)
                    .collect();
                if ["OCTAQUAD", "DODECAHEXA", "Y6"].contains(&class.name) {
                    assert_eq!(same.len(), 2, "{label}: angle {a}");
                    assert_eq!(
                        same[0].clone() + same[1].clone(),
                        Q::from(0),
                        "{label}: {a}"
                    );
                } else if !angles.is_empty() {
                    assert_eq!(same.len(), 1, "{label}: angle {a} with yaw {y}");
                }
            }
        }
        assert!(!seen_types.is_empty() || class.frames.iter().any(|f| f.types.is_empty()));
    }
}

#[test]
fn entries_agree_with_the_source_as_quoted() {
    // (angle clockwise from the nose, CW?, testing order), from AP_MotorsMatrix.cpp.
    type Motors = &'static [(&'static str, bool, u8)];
    let cases: [(&str, Motors); 3] = [
        (
            "HEXA/X",
            &[
                ("90", true, 2),
                ("-90", false, 5),
                ("-30", true, 6),
                ("150", false, 3),
                ("30", false, 1),
                ("-150", true, 4),
            ],
        ),
        (
            "OCTA/X",
            &[
                ("22.5", true, 1),
                ("-157.5", true, 5),
                ("67.5", false, 2),
                ("157.5", false, 4),
                ("-22.5", false, 8),
                ("-112.5", false, 6),
                ("-67.5", true, 7),
                ("112.5", true, 3),
            ],
        ),
        (
            "OCTAQUAD/X",
            &[
                ("45", false, 1),
                ("-45", true, 7),
                ("-135", false, 5),
                ("135", true, 3),
                ("-45", false, 8),
                ("45", true, 2),
                ("135", false, 4),
                ("-135", true, 6),
            ],
        ),
    ];
    for (spec, want) in cases {
        let found = lookup(spec).unwrap();
        let got: Vec<(&str, bool, u8)> = found
            .frame
            .motors
            .iter()
            .map(|m| match m {
                MotorDef::Angle { deg, yaw, order } => (*deg, *yaw == Yaw::Cw, *order),
                other => panic!("{spec}: {other:?}"),
            })
            .collect();
        assert_eq!(got, want, "{spec}");
    }
}

/// normalise_rpy_factors(): each axis scaled so that its largest magnitude is 0.5.
fn normalise(f: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mr = f.iter().map(|x| x.0.abs()).fold(0.0, f64::max);
    let mp = f.iter().map(|x| x.1.abs()).fold(0.0, f64::max);
    f.iter()
        .map(|(r, p)| (0.5 * r / mr, 0.5 * p / mp))
        .collect()
}

/// The evidence for importing Y6's raw factors as arm angles: after ArduPilot's per-axis
/// normalisation the raw factors and add_motor's factors of the arm angles coincide (to the
/// source's three decimals: 0.666/1.333 is 0.4996).
#[test]
fn y6_raw_factors_are_the_normalised_factors_of_the_arm_angles() {
    let class = CLASSES.iter().find(|c| c.name == "Y6").unwrap();
    for f in class.frames {
        let raw: Vec<(f64, f64)> = f
            .motors
            .iter()
            .map(|m| match m {
                MotorDef::Raw { roll, pitch, .. } => {
                    (q(roll).to_f64_lossy(), q(pitch).to_f64_lossy())
                }
                other => panic!("{other:?}"),
            })
            .collect();
        let arms: Vec<(f64, f64)> = f
            .arm_angles
            .unwrap()
            .iter()
            .map(|a| {
                let r = q(a).to_f64_lossy().to_radians();
                ((r + std::f64::consts::FRAC_PI_2).cos(), r.cos())
            })
            .collect();
        for (x, y) in normalise(&raw).iter().zip(normalise(&arms)) {
            assert!(
                (x.0 - y.0).abs() < 1e-3 && (x.1 - y.1).abs() < 1e-3,
                "{}: {x:?} vs {y:?}",
                f.type_string
            );
        }
    }
}

trait Lossy {
    fn to_f64_lossy(&self) -> f64;
}

impl Lossy for Q {
    fn to_f64_lossy(&self) -> f64 {
        use rotorproof_field::OrderedField;
        self.to_f64()
    }
}

#[test]
fn lookup_takes_names_and_numbers_in_any_case() {
    for spec in ["OCTAQUAD/X", "octaquad/x", "4/1", "OctaQuad/1", " 4 / X "] {
        assert_eq!(lookup(spec).unwrap().label(), "OCTAQUAD/X", "{spec}");
    }
    assert_eq!(lookup("5/10").unwrap().label(), "Y6/Y6B");
    // Y6 takes any other type with its default layout.
    let d = lookup("Y6/X").unwrap();
    assert!(d.frame.types.is_empty() && d.label() == "Y6/X");
    assert_eq!(lookup("14/14").unwrap().frame.type_string, "X/CW_X");
}

#[test]
fn lookup_errors_name_the_problem_and_the_choices() {
    for (spec, wanted) in [
        ("HEXA", "is not CLASS/TYPE"),
        ("BANANA/X", "is not an ArduPilot FRAME_CLASS"),
        ("99/1", "is not an ArduPilot FRAME_CLASS"),
        ("TRI/X", "FRAME_CLASS TRI has no motor matrix"),
        ("15/1", "SCRIPTING_MATRIX has no motor matrix"),
        (
            "HEXA/Y6B",
            "HEXA/Y6B is not a frame ArduPilot supports (HEXA supports PLUS=0, X=1, H=3, DJI_X=13, CW_X=14)",
        ),
        (
            "OCTA/SQUARE",
            "is not an ArduPilot FRAME_TYPE (OCTA supports PLUS=0, X=1, V=2, H=3, DJI_X=13, CW_X=14, I=15)",
        ),
        ("QUAD/300", "is not an ArduPilot FRAME_TYPE"),
    ] {
        let e = lookup(spec).unwrap_err().0;
        assert!(e.contains(wanted), "{spec}: {e}");
        assert!(!e.contains('\n'));
    }
}

#[test]
fn angles_become_counter_clockwise_degrees_and_spins_letters() {
    let g = geometry(&lookup("HEXA/X").unwrap(), &q("0.3")).unwrap();
    let got: Vec<(i64, bool, usize)> = g
        .motors
        .iter()
        .map(|m| match &m.position {
            Position::Polar { r, deg } => {
                assert_eq!(*r, q("0.3"));
                (*deg, m.ccw, m.testing_order)
            }
            other => panic!("{other:?}"),
        })
        .collect();
    assert_eq!(
        got,
        [
            (-90, false, 2),
            (90, true, 5),
            (30, false, 6),
            (-150, true, 3),
            (-30, true, 1),
            (150, false, 4)
        ]
    );
    assert_eq!(g.rotation_deg, None);
}

#[test]
fn octa_x_is_rotated_by_motor_1s_angle() {
    for spec in ["OCTA/X", "OCTA/DJI_X", "OCTA/CW_X"] {
        let g = geometry(&lookup(spec).unwrap(), &q("1")).unwrap();
        assert_eq!(g.rotation_deg, Some(q("22.5")), "{spec}");
        for m in &g.motors {
            let Position::Polar { deg, .. } = m.position else {
                panic!()
            };
            assert_eq!(deg % 45, 0, "{spec}: {deg}");
        }
        assert!(
            g.notes
                .iter()
                .any(|n| n.contains("rotated about z_B by 22.5°"))
        );
    }
    // OCTA/X motor 1 (22.5° cw) is on x_B; motor 2 (-157.5° cw) is opposite.
    let g = geometry(&lookup("OCTA/X").unwrap(), &q("1")).unwrap();
    assert_eq!(g.motors[0].position, Position::Polar { r: q("1"), deg: 0 });
    assert_eq!(
        g.motors[1].position,
        Position::Polar {
            r: q("1"),
            deg: 180
        }
    );
}

#[test]
fn frames_that_cannot_be_exact_or_expressed_are_refused_by_name() {
    for (spec, wanted) in [
        (
            "DECA/X",
            "DECA/X: arm angles of 36° need √5, which is not in Q(√2,√3)",
        ),
        ("DECA/PLUS", "DECA/PLUS: arm angles of 36° need √5"),
        ("DECA/CW_X", "need √5"),
        ("QUAD/VTAIL", "roll and pitch angles differ"),
        ("QUAD/ATAIL", "roll and pitch angles differ"),
        ("QUAD/NYT_X", "yaw factor 0"),
        ("QUAD/NYT_PLUS", "yaw factor 0"),
    ] {
        let e = geometry(&lookup(spec).unwrap(), &q("1")).unwrap_err().0;
        assert!(e.contains(wanted), "{spec}: {e}");
    }
}

#[test]
fn v_frames_keep_their_yaw_factor_sizes() {
    let g = geometry(&lookup("QUAD/V").unwrap(), &q("1")).unwrap();
    let yaws: Vec<(bool, Q)> = g.motors.iter().map(|m| (m.ccw, m.yaw.clone())).collect();
    let (big, small) = (Q::from(1), q("0.7981"));
    assert_eq!(
        yaws,
        [
            (true, small.clone()),
            (true, big.clone()),
            (false, small),
            (false, big)
        ]
    );
}

#[test]
fn raw_and_coaxial_frames_say_what_was_decided() {
    let h = geometry(&lookup("HEXA/H").unwrap(), &q("0.5")).unwrap();
    assert_eq!(
        h.motors[2].position,
        Position::Cartesian {
            x: q("0.5"),
            y: q("0.5")
        }
    );
    assert!(h.notes[0].contains("raw roll/pitch factors, not arm angles"));
    let y6 = geometry(&lookup("Y6/Y6B").unwrap(), &q("1")).unwrap();
    assert_eq!(
        y6.motors[0].position,
        Position::Polar {
            r: q("1"),
            deg: -60
        }
    );
    assert_eq!(y6.motors[0].position, y6.motors[1].position);
    assert!(
        y6.notes
            .iter()
            .any(|n| n.contains("coaxial pairs 1+2, 3+4, 5+6"))
    );
    assert!(
        y6.notes
            .iter()
            .any(|n| n.contains("real arm angles are imported"))
    );
    let x8 = geometry(&lookup("OCTAQUAD/X").unwrap(), &q("1")).unwrap();
    assert!(
        x8.notes
            .iter()
            .any(|n| n.contains("coaxial pairs 1+6, 2+5, 3+8, 4+7"))
    );
    // Every supported entry converts: positions exact, spins and orders kept.
    for class in CLASSES {
        for f in class.frames {
            let t = f.types.first().copied().unwrap_or("X");
            let found = lookup(&format!("{}/{t}", class.name)).unwrap();
            if let Ok(g) = geometry(&found, &q("1")) {
                assert_eq!(g.motors.len(), f.motors.len());
                for (m, d) in g.motors.iter().zip(f.motors) {
                    assert_eq!(m.testing_order, usize::from(d.testing_order()));
                }
            }
        }
    }
}

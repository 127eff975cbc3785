//! Envelope conditions of a model → exact operating points, and the reports
//! of every shipped model.

use rotorproof_airframe::{
    Airframe, AngleSpec, ConditionKind, CruiseSpec, Envelope, OperatingCondition, parse_model,
};
use rotorproof_design::{analyze_envelope, resolve, tan_of_half};
use rotorproof_field::{OrderedField, Q};

fn model(name: &str) -> Airframe {
    let path = format!("{}/../../models/{name}.json", env!("CARGO_MANIFEST_DIR"));
    parse_model(&std::fs::read_to_string(path).expect("shipped")).expect("valid")
}

fn with(kind: ConditionKind, bound: u64) -> Airframe {
    let mut a = model("quad-x");
    a.envelope = Envelope {
        conditions: vec![OperatingCondition {
            name: "c".into(),
            kind,
        }],
        max_denominator: bound,
        ..Envelope::default()
    };
    a
}

fn deg(s: &str) -> AngleSpec {
    AngleSpec::Degrees(Q::parse(s).unwrap())
}

#[test]
fn degrees_are_exact_only_at_0_and_90() {
    for (d, t) in [("0", "0"), ("90", "1"), ("-90", "-1")] {
        let r = resolve(&with(ConditionKind::Hover { psi: deg(d) }, 100), 0).unwrap();
        assert_eq!(r.attitude[2].half_tan, Q::parse(t).unwrap());
        assert!(r.attitude[2].exact && r.notes.is_empty());
    }
    let r = resolve(&with(ConditionKind::Hover { psi: deg("30") }, 100), 0).unwrap();
    let psi = &r.attitude[2];
    assert!(!psi.exact);
    assert_eq!(psi.half_tan, Q::new(26, 97));
    assert!((psi.degrees() - 30.0).abs() < 0.01);
    assert_eq!(
        r.notes,
        [
            "psi = 30° taken as 2·atan(26/97) = 30.0098° (no rational half-angle tangent; denominator ≤ 100)"
        ]
    );
    // A larger bound gives a closer tangent.
    let r = resolve(&with(ConditionKind::Hover { psi: deg("30") }, 1000), 0).unwrap();
    assert_eq!(r.attitude[2].half_tan, Q::new(209, 780));
}

#[test]
fn cruise_speed_maps_through_the_trim_relation() {
    // tan θ = c_t·v/g = 0.25·29.4/9.8 = 3/4 = tan(2·atan(1/3)): exact.
    let r = resolve(
        &with(
            ConditionKind::CruiseX(CruiseSpec::Speed(Q::parse("29.4").unwrap())),
            100,
        ),
        0,
    )
    .unwrap();
    assert_eq!(r.attitude[1].half_tan, Q::new(1, 3));
    assert!(r.attitude[1].exact && r.notes.is_empty());
    assert_eq!(tan_of_half(&Q::new(1, 3)), Some(Q::new(3, 4)));
    // Along y_E a positive speed needs a negative roll (ẏ = −g·tanφ/c_t).
    let r = resolve(
        &with(
            ConditionKind::CruiseY(CruiseSpec::Speed(Q::parse("29.4").unwrap())),
            100,
        ),
        0,
    )
    .unwrap();
    assert_eq!(r.attitude[0].half_tan, Q::new(-1, 3));
    // 4 m/s: tan θ = 5/49 has no rational t; the analysed speed is reported.
    let r = resolve(
        &with(ConditionKind::CruiseX(CruiseSpec::Speed(Q::from(4))), 100),
        0,
    )
    .unwrap();
    assert!(!r.attitude[1].exact);
    assert!(
        r.notes[0].contains("cruising at 1239/310 = 3.99677 m/s"),
        "{:?}",
        r.notes
    );
    // Far too fast for the bound: the tangent would round to 1 (θ = 90°).
    let e = resolve(
        &with(
            ConditionKind::CruiseX(CruiseSpec::Speed(Q::from(1_000_000_000))),
            100,
        ),
        0,
    )
    .unwrap_err();
    assert_eq!(e.path, "envelope.conditions[0].speed");
}

/// Every shipped airframe: the envelope of the issue, all of (A1)–(A4), the
/// signs (4.12) and, through C_a and its distributor, the same plant.
#[test]
fn shipped_models_meet_the_design_conditions() {
    for name in [
        "quad-x",
        "quad-plus",
        "hexa-npnpnp",
        "hexa-nnppnp",
        "octo-npnpnpnp",
        "octo-nnppnnpp",
    ] {
        let reports = analyze_envelope(&model(name)).expect("analyses");
        assert_eq!(reports.len(), 7, "{name}");
        for r in &reports {
            assert!(
                r.assumptions.all_hold(),
                "{name} {}: {:?}",
                r.name,
                r.assumptions
            );
            assert_eq!(r.minor_signs, "+---", "{name} {}", r.name);
            let d = r.distributor.as_ref().expect("C_a has a right inverse");
            assert!(d.right_inverse && d.same_interactor, "{name} {}", r.name);
            assert_eq!(
                r.diagonal(),
                matches!(r.kind, "hover" | "vertical_climb"),
                "{name} {}",
                r.name
            );
            assert!(r.kp_value.iter().flatten().all(|x| x.is_finite()));
            assert!(r.velocity.iter().all(|v| v.to_f64().abs() < 20.0));
        }
    }
}

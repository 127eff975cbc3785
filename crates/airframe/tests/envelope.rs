//! The optional `envelope` of a model file: every condition kind, defaults,
//! generated names, exact numbers, and errors that name the JSON path; and a
//! distributor written as `verify` prints Q(√2, √3) reads back exactly; an
//! envelope written by `EnvelopeFile` reads back as the same conditions.

use rotorproof_airframe::{
    AngleSpec, ConditionKind, CruiseSpec, DEFAULT_MAX_DENOMINATOR, Envelope, EnvelopeFile,
    ModelFile, builtin, parse_model,
};
use rotorproof_field::{Q, Q23};

const BASE: &str = r#""name": "t", "frame": {"regular": {"rotors": 4, "arm_length": "0.2"}}, "spins": "PNPN",
  "c_m": "0.0025", "mass": "2", "inertia": {"J_x": "0.005", "J_y": "0.005", "J_z": "0.009"},
  "drag": {"c_t": "0.25", "c_r": "0.001"}, "g": "9.8""#;

fn with_envelope(envelope: &str) -> Result<Envelope, rotorproof_json::PathError> {
    parse_model(&format!("{{{BASE}, \"envelope\": {envelope}}}")).map(|a| a.envelope)
}

fn err(envelope: &str) -> String {
    with_envelope(envelope)
        .expect_err("must be rejected")
        .to_string()
}

fn q(s: &str) -> Q {
    Q::parse(s).unwrap()
}

#[test]
fn absent_envelope_is_empty() {
    let a = parse_model(&format!("{{{BASE}}}")).unwrap();
    assert!(a.envelope.conditions.is_empty());
    assert_eq!(a.envelope.max_denominator, DEFAULT_MAX_DENOMINATOR);
}

#[test]
fn every_kind_parses_exactly() {
    let e = with_envelope(
        r#"{"max_denominator": 1000, "conditions": [
            {"kind": "hover"},
            {"kind": "hover", "psi_deg": "30", "name": "yawed"},
            {"kind": "vertical_climb", "zdot": "-0.5"},
            {"kind": "cruise_x", "speed": 4},
            {"kind": "cruise_x", "theta_half_tan": "1/3"},
            {"kind": "cruise_y", "phi_deg": -10},
            {"kind": "fixed_attitude", "theta_deg": "2.5", "psi_half_tan": "-7/2"}]}"#,
    )
    .unwrap();
    assert_eq!(e.max_denominator, 1000);
    let names: Vec<&str> = e.conditions.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "hover",
            "yawed",
            "vertical_climb zdot=-0.5",
            "cruise_x speed=4",
            "cruise_x tan(theta/2)=1/3",
            "cruise_y phi=-10°",
            "fixed_attitude theta=2.5° tan(psi/2)=-7/2"
        ]
    );
    let kinds: Vec<&ConditionKind> = e.conditions.iter().map(|c| &c.kind).collect();
    assert_eq!(
        *kinds[1],
        ConditionKind::Hover {
            psi: AngleSpec::Degrees(q("30"))
        }
    );
    assert_eq!(*kinds[2], ConditionKind::VerticalClimb { zdot: q("-1/2") });
    assert_eq!(*kinds[3], ConditionKind::CruiseX(CruiseSpec::Speed(q("4"))));
    assert_eq!(
        *kinds[4],
        ConditionKind::CruiseX(CruiseSpec::Angle(AngleSpec::HalfTan(q("1/3"))))
    );
    assert_eq!(
        *kinds[5],
        ConditionKind::CruiseY(CruiseSpec::Angle(AngleSpec::Degrees(q("-10"))))
    );
    assert_eq!(
        *kinds[6],
        ConditionKind::FixedAttitude {
            phi: AngleSpec::zero(),
            theta: AngleSpec::Degrees(q("5/2")),
            psi: AngleSpec::HalfTan(q("-7/2"))
        }
    );
}

#[test]
fn bad_envelopes_name_the_path() {
    let cases = [
        (
            r#"{"conditions": [{"kind": "spin"}]}"#,
            "envelope.conditions[0].kind: 'spin' is not a condition kind",
        ),
        (
            r#"{"conditions": [{"kind": "hover", "speed": 3}]}"#,
            "envelope.conditions[0].speed: unknown field",
        ),
        (
            r#"{"conditions": [{"kind": "cruise_y"}]}"#,
            "envelope.conditions[0]: a cruise needs speed, phi_deg or phi_half_tan",
        ),
        (
            r#"{"conditions": [{"kind": "cruise_x", "theta_deg": "-90"}]}"#,
            "envelope.conditions[0].theta_deg: -90° is not in the open interval",
        ),
        (
            r#"{"conditions": [{"kind": "cruise_x", "theta_half_tan": "-1"}]}"#,
            "envelope.conditions[0].theta_half_tan: tan(angle/2) = -1 is not in (-1, 1)",
        ),
        (
            r#"{"conditions": [{"kind": "hover"}, {"kind": "hover"}]}"#,
            "envelope.conditions[1].name: duplicate condition name 'hover' (also envelope.conditions[0])",
        ),
        (
            r#"{"conditions": [], "max_denominator": 2000000}"#,
            "envelope.max_denominator: must be in 1..=1000000",
        ),
        (
            r#"{"conditions": {}}"#,
            "envelope.conditions: expected an array",
        ),
        (r#"[]"#, "envelope: expected an object"),
    ];
    for (envelope, want) in cases {
        let got = err(envelope);
        assert!(
            got.starts_with(want),
            "{envelope}: got '{got}', wanted '{want}'"
        );
    }
}

#[test]
fn envelope_expectations_parse() {
    let e = with_envelope(
        r#"{"conditions": [], "expect": {"kp_minor_signs": "+---", "assumptions_hold": true}}"#,
    )
    .unwrap();
    assert_eq!(e.expect.kp_minor_signs.as_deref(), Some("+---"));
    assert_eq!(e.expect.assumptions_hold, Some(true));
    assert!(
        err(r#"{"conditions": [], "expect": {"kp_minor_signs": "+-x-"}}"#)
            .starts_with("envelope.expect.kp_minor_signs: '+-x-' is not a sign pattern")
    );
}

#[test]
fn moving_conditions_need_drag() {
    let text = format!(
        "{{{}, \"envelope\": {{\"conditions\": [{{\"kind\": \"hover\"}}, {{\"kind\": \"cruise_x\", \"speed\": 1}}]}}}}",
        BASE.replace("\"c_t\": \"0.25\"", "\"c_t\": \"0\"")
    );
    let e = parse_model(&text).unwrap_err();
    assert_eq!(e.path, "envelope.conditions[1]");
    assert!(e.problem.contains("drag.c_t > 0"), "{e}");
}

#[test]
fn built_in_frames_carry_the_standard_envelope() {
    let a = builtin("octo", "NNPPNNPP").unwrap();
    assert_eq!(a.envelope, Envelope::standard());
    let kinds: Vec<&str> = a
        .envelope
        .conditions
        .iter()
        .map(|c| c.kind.name())
        .collect();
    assert_eq!(
        kinds,
        [
            "hover",
            "hover",
            "vertical_climb",
            "cruise_x",
            "cruise_x",
            "cruise_y",
            "fixed_attitude"
        ]
    );
}

/// Every entry printed as `verify` prints it ("5√2/8", "3/16 + √2/32",
/// "-√6/12") and pasted into `distributor` reads back to the same matrix.
#[test]
fn a_printed_distributor_reads_back_exactly() {
    let entry = |i: i64, j: i64| {
        Q23::new(
            Q::new(i - 2, 7),
            Q::new(if i % 2 == 0 { j + 1 } else { -j - 1 }, 8),
            Q::new(j * i, 3),
            Q::new(-j, 5 + i),
        )
    };
    let rows: Vec<Vec<Q23>> = (0..4)
        .map(|i| (0..4).map(|j| entry(i, j)).collect())
        .collect();
    let printed: Vec<Vec<String>> = rows
        .iter()
        .map(|r| r.iter().map(|x| format!("\"{x}\"")).collect())
        .collect();
    let text: Vec<String> = printed
        .iter()
        .map(|r| format!("[{}]", r.join(", ")))
        .collect();
    assert!(
        text.iter()
            .any(|r| r.contains("√2/8 + ") || r.contains("√2/8 - "))
    );
    let model = format!("{{{BASE}, \"distributor\": [{}]}}", text.join(", "));
    let read = parse_model(&model).unwrap_or_else(|e| panic!("{e}\n{model}"));
    let c_d = read.distributor.expect("a distributor");
    for (i, row) in rows.iter().enumerate() {
        assert_eq!(c_d.row(i), row.as_slice(), "row {i}: {:?}", printed[i]);
    }
    assert_eq!(c_d.row(3)[3].to_string(), "1/7 - √2/2 + 3√3 - 3√6/8");
    // Still bounded and still naming the entry.
    let bad = BASE.to_string()
        + r#", "distributor": [[1, 0, 0, 0], [1, 0, 0, 0], [1, 0, 0, 0], [1, 0, "5√5", 0]]"#;
    let e = parse_model(&format!("{{{bad}}}")).unwrap_err();
    assert_eq!(e.path, "distributor[3][2]", "{e}");
    assert!(e.problem.contains("'5√5' is not an exact number"), "{e}");
}

/// The model file of a built-in quadrotor with `e` written by [`EnvelopeFile`], read back.
fn written_and_read(e: &Envelope) -> Envelope {
    let mut file = ModelFile::of(&builtin("quad", "PNPN").unwrap()).unwrap();
    file.envelope = Some(EnvelopeFile::of(e));
    parse_model(&file.to_json()).unwrap().envelope
}

#[test]
fn a_written_envelope_reads_back_as_the_same_conditions() {
    let standard = Envelope::standard();
    assert_eq!(written_and_read(&standard), standard);
    // Every spelling: half-angle tangents, a cruise at angle zero, a chosen name, a bound.
    let odd = with_envelope(
        r#"{"max_denominator": 1000, "conditions": [
            {"kind": "hover", "psi_half_tan": "1/3", "name": "yawed"},
            {"kind": "hover", "psi_deg": "0"},
            {"kind": "cruise_x", "theta_deg": "0"},
            {"kind": "cruise_y", "phi_half_tan": "-1/7"},
            {"kind": "vertical_climb", "zdot": "-0.5"},
            {"kind": "fixed_attitude", "theta_half_tan": "1/10"}
        ]}"#,
    )
    .unwrap();
    assert_eq!(odd.conditions.len(), 6);
    assert_eq!(written_and_read(&odd), odd);
}

#[test]
fn a_written_condition_names_itself_only_when_the_reader_would_not() {
    let json = |e: &Envelope| serde_json::to_string(&EnvelopeFile::of(e)).unwrap();
    let hover = with_envelope(r#"{"conditions": [{"kind": "hover"}]}"#).unwrap();
    assert_eq!(json(&hover), r#"{"conditions":[{"kind":"hover"}]}"#);
    let named = with_envelope(
        r#"{"conditions": [{"kind": "fixed_attitude", "name": "bank", "phi_deg": "5", "psi_deg": "30"}]}"#,
    )
    .unwrap();
    assert_eq!(
        json(&named),
        r#"{"conditions":[{"kind":"fixed_attitude","name":"bank","phi_deg":"5","psi_deg":"30"}]}"#
    );
}

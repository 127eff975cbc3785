//! The Done-when families on the shipped quadrotor, against the mathematics.

use rotorproof_airframe::parse_model;
use rotorproof_families::{cruise_x, done_when_params, fixed_attitude_box, hover, open_quarter};
use rotorproof_proof::{Limits, MinorOutcome, Q, RootInterval, degrees_of_half_tan, prove_pattern};

fn quad() -> rotorproof_airframe::Airframe {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/quad-x.json"
    ))
    .expect("model");
    parse_model(&text).expect("valid model")
}

#[test]
fn hover_pattern_is_proved_on_the_open_quarter() {
    let f = hover(&quad(), open_quarter()).expect("family");
    let p = prove_pattern(&f.minors, &f.vars, &Limits::default()).expect("proof");
    assert_eq!(p.pattern().as_deref(), Some("+---"));
}

#[test]
fn cruise_x_changes_sign_exactly_at_plus_minus_90() {
    let deg = (Q::from(-170), false, Q::from(170), false);
    let f = cruise_x(&quad(), deg).expect("family");
    let p = prove_pattern(&f.minors, &f.vars, &Limits::default()).expect("proof");
    assert_eq!(p.pattern(), None);
    let pm = vec![
        RootInterval::Exact(Q::from(-1)),
        RootInterval::Exact(Q::from(1)),
    ];
    // Δ1 = cos θ/m and Δ4 change sign at ±90° and nowhere else; Δ2 = −g/(m·J_x)
    // is constant; Δ3 keeps its sign but has double poles at ±90° (K_p undefined).
    assert!(matches!(p.outcomes[1], MinorOutcome::Proved { .. }));
    for k in [0, 3] {
        let MinorOutcome::Counterexample(c) = &p.outcomes[k] else {
            panic!("minor {} must fail", k + 1)
        };
        assert_eq!(c.sign_changes, pm, "minor {}", k + 1);
        let (pt, s) = c.witness.clone().expect("witness");
        assert_ne!(s, c.reference_sign);
        assert!(degrees_of_half_tan(&pt[0].1).abs() > 90.0);
    }
    let MinorOutcome::Counterexample(c) = &p.outcomes[2] else {
        panic!("minor 3 has poles")
    };
    assert!(c.sign_changes.is_empty() && c.witness.is_none());
    assert_eq!(c.zeros, pm);
}

#[test]
fn general_fixed_attitude_box_is_proved_by_bernstein() {
    let deg = (Q::from(-60), false, Q::from(60), false);
    let f = fixed_attitude_box(&quad(), deg, &done_when_params()).expect("family");
    assert_eq!(f.vars.len(), 7);
    let p = prove_pattern(&f.minors, &f.vars, &Limits::default()).expect("proof");
    assert_eq!(p.pattern().as_deref(), Some("+---"));
}

#[test]
fn attitude_box_past_90_degrees_is_caught_with_a_witness() {
    // φ, θ ∈ [−120°, 120°] takes in cos φ·cos θ < 0: Δ1 = cos φ·cos θ/m crosses zero.
    let deg = (Q::from(-120), false, Q::from(120), false);
    let f = fixed_attitude_box(&quad(), deg, &done_when_params()).expect("family");
    let p = prove_pattern(&f.minors[..1], &f.vars, &Limits::default()).expect("proof");
    let MinorOutcome::Counterexample(c) = &p.outcomes[0] else {
        panic!("Δ1 must fail: {:?}", p.outcomes[0])
    };
    let (pt, s) = c.witness.clone().expect("witness");
    assert_ne!(s, c.reference_sign);
    // Located along one angle through the box's centre, exactly at ±90°.
    assert!(c.var == "t_phi" || c.var == "t_theta", "{}", c.var);
    assert_eq!(
        c.sign_changes,
        vec![
            RootInterval::Exact(Q::from(-1)),
            RootInterval::Exact(Q::from(1))
        ]
    );
    let point = pt
        .iter()
        .map(|(n, x)| (rotorproof_multipoly::Var::new(n), x.clone()))
        .collect();
    let v = f.minors[0].eval(&point).expect("defined");
    assert_eq!(rotorproof_field::OrderedField::sign(&v), s);
}

fn model(name: &str) -> rotorproof_airframe::Airframe {
    let path = format!("{}/../../models/{name}.json", env!("CARGO_MANIFEST_DIR"));
    parse_model(&std::fs::read_to_string(path).expect("model")).expect("valid model")
}

#[test]
fn radical_boxes_enclose_the_roots() {
    for (b, sq) in rotorproof_families::failure::radical_box() {
        let (rotorproof_proof::Bound::Closed(lo), rotorproof_proof::Bound::Closed(hi)) =
            (&b.interval.lo, &b.interval.hi)
        else {
            panic!("closed bounds")
        };
        assert!(lo * lo < sq && sq < hi * hi, "{}", b.name);
    }
}

#[test]
fn hexa_failure_families_are_proved_plus_minus_minus_minus() {
    let deg = (Q::from(-30), false, Q::from(30), false);
    let fams = rotorproof_families::failure::failure_families(&model("hexa-nnppnp"), 2, deg)
        .expect("families");
    // 1 + 4 + 3 compensable patterns, at hover and in cruise.
    assert_eq!(fams.len(), 16);
    for f in &fams {
        let p = prove_pattern(&f.minors, &f.vars, &Limits::default()).expect("proof");
        assert_eq!(
            p.pattern().as_deref(),
            Some("+---"),
            "{} {:?}",
            f.name,
            f.failed
        );
    }
}

#[test]
fn failure_signs_at_hover_match_the_exact_q23_minors() {
    // Hover, ψ = 0: the signs proved on the radical box must be the signs of
    // the exact Q(√2, √3) minors the failures crate computes (its own K_p).
    use rotorproof_failures::{analyze, check_distributor};
    let a = model("octo-npnpnpnp");
    let rows = check_distributor(&a, &analyze(&a, 2).expect("analysis"))
        .expect("distributor")
        .rows;
    let deg = (Q::from(-30), false, Q::from(30), false);
    let fams = rotorproof_families::failure::failure_families(&a, 2, deg).expect("families");
    let hover: Vec<_> = fams.iter().filter(|f| f.name == "hover").collect();
    assert_eq!(hover.len(), rows.len());
    for (f, r) in hover.iter().zip(&rows) {
        assert_eq!(f.failed.as_deref(), Some(r.pattern.failed().as_slice()));
        let p = prove_pattern(&f.minors, &f.vars, &Limits::default()).expect("proof");
        let signs: Vec<_> = p
            .outcomes
            .iter()
            .map(|o| match o {
                MinorOutcome::Proved { sign, .. } => *sign,
                _ => panic!("proved"),
            })
            .collect();
        assert_eq!(signs, r.minor_signs, "{:?}", f.failed);
    }
}

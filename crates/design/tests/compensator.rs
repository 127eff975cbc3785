//! Done-when 4: W_c(s) = diag(1/(s+2)², 1, 1, 1) (7.11) gives one diagonal
//! ξ_m = diag((s+1)⁴, (s+1)⁴, (s+1)⁴, (s+1)²) at hover and at cruise along
//! x_E at about 4 and 12 m/s, with K_pc signs "+---"; symbolically for every
//! pitch in (−90°, 90°) too.

use crate::common;

use common::*;
use rotorproof_airframe::{ConditionKind, CruiseSpec, Envelope, OperatingCondition, parse_model};
use rotorproof_design::{
    analyze_envelope, certified_pattern, compensate_envelope, default_shift, symbolic_plant,
    thrust_lag_compensator,
};
use rotorproof_dynamics::{Angle, Condition, RatFunc};
use rotorproof_field::{Field, Q};
use rotorproof_interactor::{compensate, lag};
use rotorproof_poly::RatFn;

fn quad_x() -> rotorproof_airframe::Airframe {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/quad-x.json"
    ))
    .expect("shipped model");
    parse_model(&text).expect("valid model")
}

fn cruise(name: &str, v: i64) -> OperatingCondition {
    OperatingCondition {
        name: name.into(),
        kind: ConditionKind::CruiseX(CruiseSpec::Speed(Q::from(v))),
    }
}

#[test]
fn one_diagonal_interactor_at_hover_and_both_cruise_speeds() {
    let mut a = quad_x();
    let hover = OperatingCondition {
        name: "hover".into(),
        kind: ConditionKind::Hover {
            psi: rotorproof_airframe::AngleSpec::zero(),
        },
    };
    a.envelope = Envelope {
        conditions: vec![hover, cruise("4 m/s", 4), cruise("12 m/s", 12)],
        ..Envelope::default()
    };
    let reports = analyze_envelope(&a).expect("analyses");
    // Without W_c the cruises need the non-diagonal interactor (4.38).
    assert_eq!(
        reports.iter().map(|r| r.diagonal()).collect::<Vec<_>>(),
        [true, false, false]
    );
    let speeds: Vec<f64> = reports
        .iter()
        .map(|r| rotorproof_field::OrderedField::to_f64(&r.velocity[0]))
        .collect();
    assert!(
        (speeds[1] - 4.0).abs() < 0.01 && (speeds[2] - 12.0).abs() < 0.02,
        "{speeds:?}"
    );
    let c = compensate_envelope(&reports, &thrust_lag_compensator()).expect("compensates");
    assert!(c.uniform_diagonal);
    assert_eq!(c.compensator, ["1/(s^2 + 4s + 4)", "1", "1", "1"]);
    for k in &c.conditions {
        assert!(k.diagonal, "{}", k.name);
        let diag: Vec<&str> = (0..4)
            .map(|i| k.interactor_strings[i][i].as_str())
            .collect();
        assert_eq!(
            diag,
            ["(s+1)^4", "(s+1)^4", "(s+1)^4", "(s+1)^2"],
            "{}",
            k.name
        );
        assert_eq!(k.kpc_minor_signs, "+---", "{}", k.name);
    }
}

#[test]
fn compensated_cruise_for_every_pitch() {
    let sys = symbolic_plant(
        &under(),
        &Condition::cruise_x(Angle::symbol("t").expect("free")),
    )
    .expect("linearizes");
    let hover = symbolic_plant(&under(), &Condition::hover(Angle::zero())).expect("linearizes");
    let w: Vec<RatFn<RatFunc>> = vec![
        lag(&RatFunc::from(2), 2),
        RatFn::one(),
        RatFn::one(),
        RatFn::one(),
    ];
    let c = compensate(&[hover, sys], &w, &default_shift()).expect("compensates");
    assert!(c.uniform_diagonal);
    let x = c.interactors[1].as_ref().expect("full rank");
    assert!(same_poly_matrix(&x.xi, &diag_xi(&[4, 4, 4, 2])));
    assert_eq!(certified_pattern(&x.minors(), &POSITIVE, &["t"]), "+---");
    // K_pc: row x keeps the F_z coupling sinθ/m, now at relative degree 4.
    let (s, _, _) = trig(&v("t"));
    let kpc = c.kpc(1).expect("interactor");
    assert!(same(&kpc[(2, 0)], &(s / v("m"))), "K_pc = {kpc}");
}

//! Operating conditions the rotors cannot hold, and the two conventions for
//! the nominal offset rejection k_f* of (6.18).

use rotorproof_airframe::{
    Airframe, ConditionKind, CruiseSpec, Envelope, OperatingCondition, parse_model,
};
use rotorproof_design::{ConditionReport, analyze_envelope};
use rotorproof_failures::Unreachable;
use rotorproof_field::{Field, OrderedField, Q, Q23};
use rotorproof_interactor::nominal_matching;
use rotorproof_matrix::Matrix;

fn quad_x(kinds: Vec<ConditionKind>, f_max: Option<&str>) -> Airframe {
    let path = format!("{}/../../models/quad-x.json", env!("CARGO_MANIFEST_DIR"));
    let mut a = parse_model(&std::fs::read_to_string(path).unwrap()).unwrap();
    let conditions = kinds
        .into_iter()
        .enumerate()
        .map(|(i, kind)| OperatingCondition {
            name: format!("c{i}"),
            kind,
        })
        .collect();
    a.envelope = Envelope {
        conditions,
        ..Envelope::default()
    };
    if let Some(f) = f_max {
        a.set_thrust_range(Some(&Q::parse(f).unwrap()), None)
            .unwrap();
    }
    a
}

fn climb(zdot: &str) -> ConditionKind {
    ConditionKind::VerticalClimb {
        zdot: Q::parse(zdot).unwrap(),
    }
}

/// The trim thrust of a steady climb balances weight and drag: F_z = m(g + c_t·ż).
fn climb_thrust(a: &Airframe, zdot: &str) -> Q {
    a.mass.clone() * (a.g.clone() + a.c_t.clone() * Q::parse(zdot).unwrap())
}

#[test]
fn a_descent_faster_than_g_over_c_t_needs_negative_thrust_and_is_infeasible() {
    // g/c_t = 39.2 m/s for quad-x: beyond it drag exceeds weight.
    let zdots = ["-2", "-39", "-39.2", "-40", "-100"];
    let a = quad_x(zdots.iter().map(|z| climb(z)).collect(), None);
    for (r, z) in analyze_envelope(&a).unwrap().iter().zip(zdots) {
        let fz = climb_thrust(&a, z);
        assert_eq!(r.trim_inputs[0], fz, "ż = {z}");
        assert_eq!(
            r.feasible(),
            fz.is_positive(),
            "ż = {z}: {:?}",
            r.infeasible
        );
        assert_eq!(r.assumptions.all_hold(), r.feasible(), "ż = {z}");
        if !r.feasible() {
            assert_eq!(
                r.infeasible,
                Some(Unreachable::CannotPull {
                    thrust: Q23::from(fz.clone()),
                    least: Q23::from(0),
                })
            );
            let text = r.infeasible.as_ref().unwrap().to_string();
            assert!(
                text.starts_with("trim thrust F_z = ") && text.contains("pull"),
                "{text}"
            );
        }
    }
}

/// With f_max the rotors give at most 4·f_max along z_B; a cruise needs more
/// thrust than a hover (the thrust tilts), so a limit between the two makes
/// the hover feasible and the cruise not.
#[test]
fn a_thrust_limit_makes_the_faster_condition_infeasible() {
    let kinds = vec![
        ConditionKind::Hover {
            psi: rotorproof_airframe::AngleSpec::HalfTan(Q::zero()),
        },
        ConditionKind::CruiseX(CruiseSpec::Speed(Q::from(12))),
    ];
    let free = analyze_envelope(&quad_x(kinds.clone(), None)).unwrap();
    let (hover, cruise) = (
        free[0].trim_inputs[0].clone(),
        free[1].trim_inputs[0].clone(),
    );
    assert!(hover < cruise);
    let between = (hover.clone() + cruise.clone()) / Q::from(8); // per rotor, 4 rotors
    let limited = analyze_envelope(&quad_x(kinds, Some(&between.to_string()))).unwrap();
    assert!(limited[0].feasible());
    let most = Q23::from(between * Q::from(4));
    assert_eq!(
        limited[1].infeasible,
        Some(Unreachable::ThrustExceeds {
            thrust: Q23::from(cruise),
            most
        })
    );
    assert!(
        !limited[1].assumptions.all_hold()
            && limited[1].assumptions.named().iter().all(|(_, v)| *v)
    );
    // The distributor spreads the trim evenly on this symmetric frame.
    let thrusts = limited[0].rotor_thrusts.clone().unwrap();
    assert!(
        thrusts
            .iter()
            .all(|f| *f == Q23::from(hover.clone() / Q::from(4))),
        "{thrusts:?}"
    );
}

fn column(strings: &[String]) -> Matrix<Q> {
    Matrix::column(strings.iter().map(|s| Q::parse(s).unwrap()).collect())
}

/// ν = f(x_o, u_o) − (its moving-nominal part): the velocity in the position rows.
fn velocity_offset(r: &ConditionReport) -> Matrix<Q> {
    let mut v = vec![Q::zero(); r.plant.states()];
    for (i, name) in ["x_E", "y_E", "z_E"].iter().enumerate() {
        let row = rotorproof_dynamics::STATE_NAMES
            .iter()
            .position(|s| s == name)
            .unwrap();
        v[row] = r.velocity[i].clone();
    }
    Matrix::column(v)
}

/// The two k_f* differ by exactly D⁻¹·C·A_cl⁻¹·ν (D = −C·A_cl⁻¹·B), and the
/// text's k_f* is the constant input that holds the closed loop
/// ẋ = A_cl·x + B·k + f_o at an equilibrium with zero output.
#[test]
fn kf_conventions_differ_by_the_velocity_term() {
    let kinds = vec![
        ConditionKind::Hover {
            psi: rotorproof_airframe::AngleSpec::HalfTan(Q::new(1, 2)),
        },
        climb("3"),
        ConditionKind::CruiseX(CruiseSpec::Speed(Q::parse("29.4").unwrap())),
        ConditionKind::CruiseY(CruiseSpec::Speed(Q::from(4))),
    ];
    for r in analyze_envelope(&quad_x(kinds, None)).unwrap() {
        let n = r.nominal.as_ref().unwrap();
        let (moving, text) = (
            column(n.kf_exact.as_ref().unwrap()),
            column(n.kf_text_exact.as_ref().unwrap()),
        );
        assert!(
            moving.as_slice().iter().all(Field::is_zero),
            "{}: at a trim the moving offset is zero",
            r.name
        );
        let (a, b, c) = (r.plant.a(), r.plant.b(), r.plant.c());
        let kx = nominal_matching(
            &r.plant,
            r.interactor.as_ref().unwrap(),
            &Matrix::zeros(a.rows(), 1),
        )
        .unwrap()
        .kx_t;
        let a_cl_inv = (a + &(b * &kx)).inverse().unwrap();
        let nu = velocity_offset(&r);
        let d = -(&(c * &a_cl_inv) * b);
        let term = &d.inverse().unwrap() * &(&(c * &a_cl_inv) * &nu);
        assert_eq!(&text - &moving, term, "{}", r.name);
        let x_ss = -(&a_cl_inv * &(&(b * &text) + &nu));
        assert!(
            (c * &x_ss).as_slice().iter().all(Field::is_zero),
            "{}: zero output at the equilibrium",
            r.name
        );
        let moves = r.velocity.iter().any(|v| !v.is_zero());
        assert_eq!(
            text.as_slice().iter().any(|k| !k.is_zero()),
            moves,
            "{}: {text:?}",
            r.name
        );
    }
}

//! Linearization through an effectiveness matrix: B·C_a and the trim thrusts.

use crate::common;

use common::*;
use rotorproof_dynamics::{
    Angle, Condition, Drag, DynamicsError, Model, linearize, with_effectiveness,
};
use rotorproof_field::Field;
use rotorproof_matrix::Matrix;
use rotorproof_multipoly::RatFunc;

/// The quadrotor map (3.34), [F_z, T_x, T_y, T_z] = C_a·[f_1..f_4], with symbolic d and c_m.
fn quad_ca() -> Matrix<RatFunc> {
    let (o, z, d, c) = (RatFunc::one(), RatFunc::zero(), var("d"), var("c_m"));
    Matrix::from_rows(vec![
        vec![o.clone(), o.clone(), o.clone(), o],
        vec![z.clone(), d.clone(), z.clone(), -d.clone()],
        vec![-d.clone(), z.clone(), d, z],
        vec![-c.clone(), c.clone(), -c.clone(), c],
    ])
    .expect("rectangular")
}

#[test]
fn quad_hover_through_effectiveness() {
    let lin = linearize(
        &Model::under_actuated(Drag::Absolute),
        &Condition::hover(Angle::symbol("t_psi").expect("free")),
    )
    .expect("ok");
    let ca = quad_ca();
    let act = with_effectiveness(&lin, &ca).expect("shapes agree");
    assert_eq!(act.input_names, ["f_1", "f_2", "f_3", "f_4"]);
    let expected = &lin.b * &ca;
    for (x, y) in act.b.as_slice().iter().zip(expected.as_slice()) {
        assert!(same(x, y));
    }
    // Equal thrusts m·g/4 carry the hover, and they map back to u_o.
    let quarter = var("m") * var("g") / RatFunc::from(4);
    assert_same(
        &act.u_o,
        &[quarter.clone(), quarter.clone(), quarter.clone(), quarter],
    );
    assert_same(&(&ca * &Matrix::column(act.u_o.clone())).col(0), &lin.u_o);
    assert_eq!(act.b.rank(), 4);
}

#[test]
fn six_rotor_map_uses_the_minimum_norm_thrusts() {
    let lin = linearize(
        &Model::under_actuated(Drag::Absolute),
        &Condition::hover(Angle::zero()),
    )
    .expect("ok");
    let (o, z, d, c) = (RatFunc::one(), RatFunc::zero(), var("d"), var("c_m"));
    let ca = Matrix::from_rows(vec![
        vec![o.clone(); 6],
        vec![
            d.clone(),
            d.clone(),
            z.clone(),
            -d.clone(),
            -d.clone(),
            z.clone(),
        ],
        vec![
            z.clone(),
            d.clone(),
            d.clone(),
            z.clone(),
            -d.clone(),
            -d.clone(),
        ],
        vec![-c.clone(), c.clone(), -c.clone(), c.clone(), -c.clone(), c],
    ])
    .expect("rectangular");
    let act = with_effectiveness(&lin, &ca).expect("ok");
    assert_same(&(&ca * &Matrix::column(act.u_o.clone())).col(0), &lin.u_o);
    let sixth = var("m") * var("g") / RatFunc::from(6);
    assert_same(&act.u_o, &vec![sixth; 6]);
}

#[test]
fn wrong_shape_is_an_error() {
    let lin = linearize(
        &Model::under_actuated(Drag::Absolute),
        &Condition::hover(Angle::zero()),
    )
    .expect("ok");
    let ca: Matrix<RatFunc> = Matrix::identity(6);
    assert!(matches!(
        with_effectiveness(&lin, &ca),
        Err(DynamicsError::Shape { .. })
    ));
    // A rank-deficient map that cannot produce the hover thrust.
    let mut dead = Matrix::identity(4);
    dead[(0, 0)] = RatFunc::zero();
    assert!(matches!(
        with_effectiveness(&lin, &dead),
        Err(DynamicsError::TrimUnreachable)
    ));
}

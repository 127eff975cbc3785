//! Markov parameters, relative degrees and the two transfer-matrix routes.

use crate::common;

use common::*;
use proptest::prelude::*;
use rotorproof_field::{Field, Q};
use rotorproof_interactor::{
    StateSpace, SystemError, markov_parameters, relative_degrees, transfer_matrix,
    transfer_matrix_by_elimination,
};
use rotorproof_matrix::Matrix;
use rotorproof_poly::RatFn;

/// Integrator chain x1' = 2·x2, x2' = 3·u, y = x1: G = 6/s², so CB = 0 and CAB = 6.
#[test]
fn markov_parameters_of_a_chain() {
    let a = mat::<Q>(&[&[0, 2], &[0, 0]]);
    let b = mat::<Q>(&[&[0], &[3]]);
    let c = mat::<Q>(&[&[1, 0]]);
    let mk = markov_parameters(&a, &b, &c, 3).unwrap();
    let vals: Vec<Q> = mk.iter().map(|m| m[(0, 0)].clone()).collect();
    assert_eq!(vals, vec![qi(0), qi(6), qi(0), qi(0)]);
    let rd = relative_degrees(&a, &b, &c).unwrap();
    assert_eq!(rd.entries, vec![vec![Some(2)]]);
    assert_eq!(rd.rows, vec![Some(2)]);
    let g = transfer_matrix(&a, &b, &c).unwrap();
    assert_eq!(g[(0, 0)], ratfn(&[6], &[0, 0, 1]));
}

#[test]
fn shapes_are_checked() {
    let a = mat::<Q>(&[&[0, 1], &[0, 0]]);
    let b = mat::<Q>(&[&[1]]);
    let c = mat::<Q>(&[&[1, 0]]);
    assert_eq!(
        markov_parameters(&a, &b, &c, 2),
        Err(SystemError::InputMatrixRows {
            states: 2,
            found: 1
        })
    );
    let a3 = mat::<Q>(&[&[0, 1]]);
    assert!(matches!(
        transfer_matrix(&a3, &b, &c),
        Err(SystemError::NonSquareA { .. })
    ));
    let b2 = mat::<Q>(&[&[1], &[0]]);
    let c3 = mat::<Q>(&[&[1, 0, 0]]);
    assert!(matches!(
        StateSpace::new(a, b2, c3),
        Err(SystemError::OutputMatrixCols {
            states: 2,
            found: 3
        })
    ));
}

/// A zero entry stays None (identically zero), a nonzero one gets its degree.
#[test]
fn relative_degrees_of_realised_entries() {
    let g = vec![
        vec![ratfn(&[1], &[1, 1]), RatFn::zero()],
        vec![ratfn(&[1, 1], &[2, 3, 1]), ratfn(&[5], &[1, 3, 3, 1])],
    ];
    let sys = realize_entries(&g);
    let rd = sys.relative_degrees();
    assert_eq!(
        rd.entries,
        vec![vec![Some(1), None], vec![Some(1), Some(3)]]
    );
    assert_eq!(rd.rows, vec![Some(1), Some(1)]);
    let tm = sys.transfer_matrix();
    for i in 0..2 {
        for j in 0..2 {
            assert_eq!(tm[(i, j)], g[i][j], "entry ({i},{j})");
        }
    }
}

/// The zero-state system has G = 0.
#[test]
fn empty_state_space() {
    let a = Matrix::<Q>::zeros(0, 0);
    let b = Matrix::<Q>::zeros(0, 2);
    let c = Matrix::<Q>::zeros(2, 0);
    let g = transfer_matrix(&a, &b, &c).unwrap();
    assert!(g.as_slice().iter().all(Field::is_zero));
    assert_eq!(relative_degrees(&a, &b, &c).unwrap().rows, vec![None, None]);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Faddeev–LeVerrier/Markov and elimination over Q(s) agree exactly, and
    /// the leading behaviour of every entry matches the Markov parameters.
    #[test]
    fn transfer_routes_agree(sys in common::random_system(4, 2, 2)) {
        let g = sys.transfer_matrix();
        let g2 = transfer_matrix_by_elimination(sys.a(), sys.b(), sys.c()).unwrap();
        prop_assert_eq!(&g, &g2);
        let mk = sys.markov_parameters(4);
        let rd = sys.relative_degrees();
        for i in 0..2 {
            for j in 0..2 {
                match rd.entries[i][j] {
                    None => prop_assert!(g[(i, j)].is_zero()),
                    Some(k) => {
                        prop_assert_eq!(g[(i, j)].relative_degree(), Some(k as i64));
                        prop_assert_eq!(g[(i, j)].leading_ratio(), Some(mk[k - 1][(i, j)].clone()));
                    }
                }
            }
        }
    }
}

//! The modified left interactor on systems whose structure is known by hand.

use crate::common;

use common::*;
use proptest::prelude::*;
use rotorproof_field::testing::small_nonzero_q;
use rotorproof_field::{Field, OrderedField, Q};
use rotorproof_interactor::{
    InteractorError, StateSpace, left_interactor, left_interactor_with_shift, limit_at_infinity,
    transfer_matrix_by_elimination,
};
use rotorproof_matrix::Matrix;
use rotorproof_poly::{Poly, RatFn};

/// Channel 1: y1 = x1, x1' = g1·x2, x2' = g2·u1 (G11 = g1g2/s²);
/// channel 2: a chain of four integrators with gains g3..g6 (G22 = g3g4g5g6/s⁴).
fn chains(g: &[Q; 6]) -> StateSpace<Q> {
    let mut a = Matrix::zeros(6, 6);
    let mut b = Matrix::zeros(6, 2);
    a[(0, 1)] = g[0].clone();
    b[(1, 0)] = g[1].clone();
    a[(2, 3)] = g[2].clone();
    a[(3, 4)] = g[3].clone();
    a[(4, 5)] = g[4].clone();
    b[(5, 1)] = g[5].clone();
    let mut c = Matrix::zeros(2, 6);
    c[(0, 0)] = qi(1);
    c[(1, 2)] = qi(1);
    StateSpace::new(a, b, c).unwrap()
}

fn audit(sys: &StateSpace<Q>, shift: &Q) -> rotorproof_interactor::Interactor<Q> {
    let x =
        left_interactor_with_shift(sys.a(), sys.b(), sys.c(), shift).expect("interactor exists");
    let g = transfer_matrix_by_elimination(sys.a(), sys.b(), sys.c()).unwrap();
    let check = x.check(&g);
    assert!(check.is_valid(), "{check:?}");
    x
}

/// (i) Diagonal ξ_m = diag((s+a)², (s+a)⁴) and K_p = diag(g1g2, g3g4g5g6):
/// lim (s+a)^k·c/s^k = c.
#[test]
fn integrator_chains_give_a_diagonal_interactor() {
    let g = [qi(2), qi(3), q(1, 2), qi(-1), qi(5), q(2, 3)];
    for shift in [qi(1), q(7, 2)] {
        let x = audit(&chains(&g), &shift);
        assert!(x.diagonal);
        assert_eq!(x.row_degrees, vec![2, 4]);
        let l = lin(&shift);
        assert_eq!(x.xi[(0, 0)], l.pow(2));
        assert_eq!(x.xi[(1, 1)], l.pow(4));
        assert_eq!(x.kp, Matrix::diag(vec![qi(6), q(-5, 3)]));
    }
}

/// (ii) y1 = 1/(s+1)·u1, y2 = 1/(s+2)·u1 + 1/(s+1)²·u2. Row 2 first has limit
/// (1, 0) = row 1 of K_p; subtracting (s+a)·e1 leaves
/// (s+a)·(−1/((s+1)(s+2)), 1/(s+1)²) of relative degree 1, so
/// ξ_2 = (s+a)²·(e2 − e1) with limit (−1, 1).
#[test]
fn coupled_row_forces_a_lower_triangular_interactor() {
    let g = vec![
        vec![ratfn(&[1], &[1, 1]), RatFn::zero()],
        vec![ratfn(&[1], &[2, 1]), ratfn(&[1], &[1, 2, 1])],
    ];
    let sys = realize_entries(&g);
    for shift in [qi(1), qi(3)] {
        let x = audit(&sys, &shift);
        let l = lin(&shift);
        assert!(!x.diagonal);
        assert_eq!(x.row_degrees, vec![1, 2]);
        let expected = Matrix::from_rows(vec![
            vec![l.clone(), Poly::zero()],
            vec![-l.pow(2), l.pow(2)],
        ])
        .unwrap();
        assert_eq!(x.xi, expected);
        assert_eq!(x.kp, mat(&[&[1, 0], &[-1, 1]]));
        // The independent limit agrees with the one stored.
        assert_eq!(
            limit_at_infinity(&x.xi, &sys.transfer_matrix()).unwrap(),
            x.kp
        );
    }
}

/// Row 3 needs two cancellations: its first limit is η_1, the second −η_1 + η_2.
/// G is lower triangular with diagonal 1/(s+1), 1/(s+1), 1/(s+1)³, so
/// det G = 1/(s+1)⁵ and the degrees must sum to 5: (1, 1, 3).
#[test]
fn repeated_cancellation() {
    let g = vec![
        vec![ratfn(&[1], &[1, 1]), RatFn::zero(), RatFn::zero()],
        vec![RatFn::zero(), ratfn(&[1], &[1, 1]), RatFn::zero()],
        vec![
            ratfn(&[1], &[2, 1]),
            ratfn(&[1], &[1, 2, 1]),
            ratfn(&[1], &[1, 3, 3, 1]),
        ],
    ];
    let sys = realize_entries(&g);
    let x = audit(&sys, &qi(1));
    assert_eq!(x.row_degrees, vec![1, 1, 3]);
    assert!(!x.diagonal);
    assert!(!x.xi[(2, 0)].is_zero() && !x.xi[(2, 1)].is_zero());
}

/// Row 2 = 2·row 1 identically: the remainder vanishes, no interactor.
#[test]
fn rank_deficient_transfer_matrix_is_reported_with_its_row() {
    let g = vec![
        vec![ratfn(&[1], &[1, 1]), ratfn(&[1], &[2, 1])],
        vec![ratfn(&[2], &[1, 1]), ratfn(&[2], &[2, 1])],
    ];
    let sys = realize_entries(&g);
    assert_eq!(
        left_interactor(sys.a(), sys.b(), sys.c()),
        Err(InteractorError::NotFullRank { row: 1 })
    );
    // A zero row is rank deficient too.
    let g = vec![
        vec![ratfn(&[1], &[1, 1]), RatFn::zero()],
        vec![RatFn::zero(), RatFn::zero()],
    ];
    let sys = realize_entries(&g);
    assert_eq!(
        left_interactor(sys.a(), sys.b(), sys.c()),
        Err(InteractorError::NotFullRank { row: 1 })
    );
}

/// Row 2 = row 1 · 1/(s+3): a rational (not constant) dependence whose
/// expansion in 1/(s+a) never terminates; the degree bound stops it.
#[test]
fn rational_dependence_is_caught_by_the_degree_bound() {
    let g = vec![
        vec![ratfn(&[1], &[1, 1]), ratfn(&[1], &[2, 1])],
        vec![ratfn(&[1], &[3, 4, 1]), ratfn(&[1], &[6, 5, 1])],
    ];
    let sys = realize_entries(&g);
    assert_eq!(
        left_interactor(sys.a(), sys.b(), sys.c()),
        Err(InteractorError::NotFullRank { row: 1 })
    );
}

#[test]
fn invalid_requests() {
    let sys = chains(&[qi(1), qi(1), qi(1), qi(1), qi(1), qi(1)]);
    assert_eq!(
        left_interactor_with_shift(sys.a(), sys.b(), sys.c(), &qi(0)),
        Err(InteractorError::ShiftNotPositive)
    );
    assert_eq!(
        left_interactor_with_shift(sys.a(), sys.b(), sys.c(), &q(-1, 2)),
        Err(InteractorError::ShiftNotPositive)
    );
    let c1 = sys.c().select_rows(&[0]);
    assert_eq!(
        left_interactor(sys.a(), sys.b(), &c1),
        Err(InteractorError::NotSquare {
            outputs: 1,
            inputs: 2
        })
    );
}

fn system(n: usize, m: usize) -> impl Strategy<Value = StateSpace<Q>> {
    (
        proptest::collection::vec(common::small_int(), n * n),
        proptest::collection::vec(common::small_int(), n * m),
        proptest::collection::vec(common::small_int(), m * n),
        // Sometimes make C·B rank one so that coupling rows appear.
        any::<bool>(),
    )
        .prop_map(move |(a, b, mut c, couple)| {
            if couple {
                // Row 2 of C := row 1 of C + e_n: C·B's rows become dependent more often.
                for j in 0..n {
                    c[n + j] = c[j];
                }
                c[2 * n - 1] += 1;
            }
            common::system_from(n, m, m, a, b, c)
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// Either the interactor passes the independent RatFn audit, with
    /// Σ k_i = reldeg det G, or G is singular (det G ≡ 0).
    #[test]
    fn interactor_matches_rational_limit(sys in system(4, 2), shift in small_nonzero_q()) {
        let shift = shift.abs();
        let g = sys.transfer_matrix();
        let det = g.determinant();
        match left_interactor_with_shift(sys.a(), sys.b(), sys.c(), &shift) {
            Ok(x) => {
                let check = x.check(&g);
                prop_assert!(check.is_valid(), "{:?}", check);
                let total: usize = x.row_degrees.iter().sum();
                prop_assert_eq!(det.relative_degree(), Some(total as i64));
                // det(ξ G) → det K_p and det ξ = Π (s+a)^{k_i}, so the
                // leading ratio of det G is det K_p.
                prop_assert_eq!(det.leading_ratio(), Some(x.kp.determinant()));
            }
            Err(InteractorError::NotFullRank { .. }) => prop_assert!(det.is_zero()),
            Err(e) => prop_assert!(false, "unexpected {:?}", e),
        }
    }

    /// (i) with random nonzero chain gains.
    #[test]
    fn chains_with_random_gains(g in proptest::array::uniform6(small_nonzero_q())) {
        let x = left_interactor(chains(&g).a(), chains(&g).b(), chains(&g).c()).unwrap();
        prop_assert!(x.diagonal);
        prop_assert_eq!(x.row_degrees, vec![2, 4]);
        let k1 = g[0].clone() * g[1].clone();
        let k2 = g[2].clone() * g[3].clone() * g[4].clone() * g[5].clone();
        prop_assert_eq!(x.kp, Matrix::diag(vec![k1, k2]));
    }
}

/// The rank error names the output (not a 0-based row) and the outputs it depends on.
#[test]
fn rank_error_names_the_output() {
    let g = vec![
        vec![ratfn(&[1], &[1, 1]), ratfn(&[1], &[2, 1])],
        vec![ratfn(&[2], &[1, 1]), ratfn(&[2], &[2, 1])],
    ];
    let sys = realize_entries(&g);
    let e = left_interactor(sys.a(), sys.b(), sys.c()).unwrap_err();
    assert_eq!(
        e.describe(&["z_E", "ψ"]),
        "G(s) is not full rank: output ψ depends on z_E (or is identically zero), no interactor exists"
    );
    assert!(
        e.to_string()
            .contains("output 2 depends on the outputs above it"),
        "{e}"
    );
    // Without a name for the row the message counts outputs from 1.
    assert_eq!(e.describe(&["z_E"]), e.to_string());
}

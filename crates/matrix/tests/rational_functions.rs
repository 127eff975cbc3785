//! The matrix algorithms over rational-function fields: Q(s) and Q(m)(s).

use proptest::prelude::*;
use rotorproof_field::testing::small_q;
use rotorproof_field::{Field, Q};
use rotorproof_matrix::Matrix;
use rotorproof_multipoly::RatFunc;
use rotorproof_poly::{Poly, RatFn};

type Qs = RatFn<Q>;

/// (a·s + b)/(s + c) with small rationals, or a constant.
fn entry() -> impl Strategy<Value = Qs> {
    (small_q(), small_q(), small_q(), any::<bool>()).prop_map(|(a, b, c, constant)| {
        let num = Poly::from_coeffs(vec![b, a]);
        if constant {
            RatFn::from_poly(num)
        } else {
            RatFn::new(num, Poly::from_coeffs(vec![c, Q::from(1)])).expect("monic denominator")
        }
    })
}

fn matrix(n: usize) -> impl Strategy<Value = Matrix<Qs>> {
    proptest::collection::vec(entry(), n * n)
        .prop_map(move |v| Matrix::from_row_major(n, n, v).unwrap())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    #[test]
    fn inverse_over_q_s(a in matrix(3)) {
        match a.inverse() {
            Some(inv) => prop_assert_eq!(&a * &inv, Matrix::identity(3)),
            None => prop_assert!(a.determinant().is_zero()),
        }
    }

    #[test]
    fn determinant_is_multiplicative_over_q_s(a in matrix(3), b in matrix(3)) {
        prop_assert_eq!((&a * &b).determinant(), a.determinant() * b.determinant());
    }
}

/// det(sI − A) over Q(m)(s) specialises to the numeric determinant at m = 3.
#[test]
fn symbolic_determinant_specialises() {
    let m = RatFunc::var("m");
    let s = RatFn::<RatFunc>::from_poly(Poly::x());
    let c = |x: RatFunc| RatFn::constant(x);
    let entries = [
        [m.clone(), RatFunc::one(), RatFunc::zero()],
        [RatFunc::zero(), -m.inv().unwrap(), RatFunc::one()],
        [
            m.clone() * m.clone(),
            RatFunc::zero(),
            RatFunc::from_i64(-2),
        ],
    ];
    let sym = Matrix::from_fn(3, 3, |i, j| {
        if i == j {
            s.clone() - c(entries[i][j].clone())
        } else {
            -c(entries[i][j].clone())
        }
    });
    let det = sym.determinant();
    let at3 = |r: &RatFunc| {
        r.substitute(&"m".into(), &Q::from(3))
            .and_then(|x| x.as_constant())
            .unwrap()
    };
    let num: Vec<Q> = det.numer().coeffs().iter().map(at3).collect();
    let den: Vec<Q> = det.denom().coeffs().iter().map(at3).collect();
    let specialised = RatFn::new(Poly::from_coeffs(num), Poly::from_coeffs(den)).unwrap();
    let numeric = Matrix::from_fn(3, 3, |i, j| {
        let e = RatFn::constant(at3(&entries[i][j]));
        if i == j {
            RatFn::from_poly(Poly::x()) - e
        } else {
            -e
        }
    });
    assert_eq!(specialised, numeric.determinant());
    assert_eq!(
        det.denom().degree(),
        Some(0),
        "det(sI − A) is a polynomial in s"
    );
    assert_eq!(det.numer().degree(), Some(3));
}

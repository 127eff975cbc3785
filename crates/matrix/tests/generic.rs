//! The algorithms need only `Field`: run them over a field with no order and
//! no hash, the Gaussian rationals Q(i), where the algebraic transpose also
//! shows its limits (A·Aᵀ can vanish for a full-rank A).

use crate::common;

use common::leibniz_det;
use proptest::prelude::*;
use rotorproof_field::testing::small_q;
use rotorproof_field::{Field, Q};
use rotorproof_matrix::Matrix;
use std::fmt;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// a + b·i with i² = −1: a field, but not an ordered one.
#[derive(Clone, PartialEq, Debug)]
struct Qi(Q, Q);

impl fmt::Display for Qi {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}+{}i", self.0, self.1)
    }
}
impl Add for Qi {
    type Output = Qi;
    fn add(self, o: Qi) -> Qi {
        Qi(self.0 + o.0, self.1 + o.1)
    }
}
impl Sub for Qi {
    type Output = Qi;
    fn sub(self, o: Qi) -> Qi {
        Qi(self.0 - o.0, self.1 - o.1)
    }
}
impl Mul for Qi {
    type Output = Qi;
    fn mul(self, o: Qi) -> Qi {
        Qi(
            &self.0 * &o.0 - &self.1 * &o.1,
            &self.0 * &o.1 + &self.1 * &o.0,
        )
    }
}
impl Div for Qi {
    type Output = Qi;
    fn div(self, o: Qi) -> Qi {
        let n = &o.0 * &o.0 + &o.1 * &o.1;
        assert!(!n.is_zero(), "Qi: division by zero");
        Qi(
            (&self.0 * &o.0 + &self.1 * &o.1) / n.clone(),
            (&self.1 * &o.0 - &self.0 * &o.1) / n,
        )
    }
}
impl Neg for Qi {
    type Output = Qi;
    fn neg(self) -> Qi {
        Qi(-self.0, -self.1)
    }
}
impl Field for Qi {
    fn zero() -> Qi {
        Qi(Q::zero(), Q::zero())
    }
    fn one() -> Qi {
        Qi(Q::one(), Q::zero())
    }
    fn is_zero(&self) -> bool {
        self.0.is_zero() && self.1.is_zero()
    }
    fn from_q(q: &Q) -> Qi {
        Qi(q.clone(), Q::zero())
    }
    fn inv(&self) -> Option<Qi> {
        let n = &self.0 * &self.0 + &self.1 * &self.1;
        (!n.is_zero()).then(|| Qi(&self.0 / &n, -(&self.1 / &n)))
    }
}

fn qi() -> impl Strategy<Value = Qi> {
    (small_q(), prop_oneof![Just(Q::zero()), small_q()]).prop_map(|(a, b)| Qi(a, b))
}

fn mat_qi(n: usize) -> impl Strategy<Value = Matrix<Qi>> {
    proptest::collection::vec(qi(), n * n)
        .prop_map(move |v| Matrix::from_row_major(n, n, v).unwrap())
}

#[test]
fn algebraic_transpose_over_a_non_real_field() {
    let i = Qi(Q::zero(), Q::one());
    let a = Matrix::from_rows(vec![vec![Qi::one(), i]]).unwrap();
    assert_eq!(a.rank(), 1);
    // A·Aᵀ = 1 + i² = 0: no minimum-norm right inverse in the algebraic sense.
    assert!((&a * &a.transpose()).is_zero());
    assert!(a.right_inverse_min_norm().is_none());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn algorithms_work_over_gaussian_rationals((a, b) in (1..=4usize).prop_flat_map(|n| (mat_qi(n), mat_qi(n)))) {
        let n = a.rows();
        prop_assert_eq!(a.determinant(), leibniz_det(&a));
        prop_assert_eq!((&a * &b).determinant(), a.determinant() * b.determinant());
        match a.inverse() {
            Some(inv) => prop_assert_eq!(&a * &inv, Matrix::identity(n)),
            None => prop_assert!(a.determinant().is_zero()),
        }
        let p = a.characteristic_polynomial_coeffs();
        prop_assert!(a.eval_poly(&p).is_zero());
        if let Some(f) = a.ldu() {
            prop_assert_eq!(f.reconstruct(), a.clone());
        }
        let ns = a.nullspace();
        prop_assert!((&a * &ns).is_zero());
        prop_assert_eq!(a.rank() + ns.cols(), n);
    }
}

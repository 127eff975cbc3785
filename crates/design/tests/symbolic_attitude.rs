//! The general fixed attitude (4.54) with φ, θ, ψ and every parameter
//! symbolic: ξ_m has the first-column entries of (4.66) and the minors have
//! the signs of (4.12) for all angles in (−90°, 90°), certified.

use crate::common;

use common::*;
use rotorproof_design::certified_pattern;
use rotorproof_dynamics::{Angle, Condition, RatFunc};

#[test]
fn fixed_attitude_fully_symbolic() {
    let a = |n: &str| Angle::symbol(n).expect("free name");
    let x = interactor(
        &under(),
        &Condition::fixed_attitude(a("tf"), a("tt"), a("tp")),
    );
    assert!(!x.diagonal);
    assert_eq!(x.row_degrees, vec![2, 4, 4, 2]);
    let (_, cf, tf) = trig(&v("tf"));
    let (st, ct, _) = trig(&v("tt"));
    let (sp, cp, _) = trig(&v("tp"));
    let mut xi = diag_xi(&[2, 4, 4, 2]);
    let e21 = (tf.clone() * cp.clone() - st.clone() * sp.clone()) / ct.clone();
    let e31 = -((tf * sp + st * cp) / ct.clone());
    xi[(1, 0)] = lin_pow::<RatFunc>(4).scale(&e21);
    xi[(2, 0)] = lin_pow::<RatFunc>(4).scale(&e31);
    assert!(same_poly_matrix(&x.xi, &xi), "ξ_m = {}", x.xi);
    let m = v("m");
    assert!(same(&x.kp[(0, 0)], &(cf * ct / m)));
    assert_eq!(
        certified_pattern(&x.minors(), &POSITIVE, &["tf", "tt", "tp"]),
        "+---"
    );
}

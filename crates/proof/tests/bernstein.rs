//! Bernstein subdivision on polynomials with known signs.

use rotorproof_multipoly::{MPoly, RatFunc};
use rotorproof_proof::{Bound, Interval, Limits, Q, Sign, SignOutcome, VarBound, prove_sign};

fn v(n: &str) -> RatFunc {
    RatFunc::var(n)
}

fn c(n: i64, d: i64) -> RatFunc {
    RatFunc::constant(Q::new(n, d))
}

fn unit_box(names: &[&str], lo: i64, hi: i64) -> Vec<VarBound> {
    names
        .iter()
        .map(|n| VarBound {
            name: n.to_string(),
            interval: Interval::closed(Q::from(lo), Q::from(hi)),
        })
        .collect()
}

#[test]
fn positive_quadratic_needs_subdivision_and_is_proved() {
    // x² + y² − x·y + 1/10 > 0 everywhere; mixed coefficients on [−1, 1]².
    let f = v("x") * v("x") + v("y") * v("y") - v("x") * v("y") + c(1, 10);
    match prove_sign(&f, &unit_box(&["x", "y"], -1, 1), &Limits::default()).expect("box") {
        SignOutcome::Proved { sign, .. } => assert_eq!(sign, Sign::Positive),
        other => panic!("{other:?}"),
    }
}

#[test]
fn rational_function_sign_is_the_product() {
    let f = (v("x") * v("y") - c(2, 1)) / (v("x") + v("y") + c(3, 1));
    match prove_sign(&f, &unit_box(&["x", "y"], -1, 1), &Limits::default()).expect("box") {
        SignOutcome::Proved { sign, .. } => assert_eq!(sign, Sign::Negative),
        other => panic!("{other:?}"),
    }
}

#[test]
fn crossing_zero_gives_a_witness_with_the_other_sign() {
    // x·y − 1/4 is −1/4 at the centre and ≥ 0 near (1, 1) (0 at (1/2, 1/2)).
    let f = v("x") * v("y") - c(1, 4);
    let SignOutcome::Counterexample(cx) =
        prove_sign(&f, &unit_box(&["x", "y"], -1, 1), &Limits::default()).expect("box")
    else {
        panic!("must fail")
    };
    let (pt, s) = cx.witness.expect("witness");
    assert_eq!(cx.reference_sign, Sign::Negative);
    assert_ne!(s, Sign::Negative);
    let point = pt
        .into_iter()
        .map(|(n, x)| (rotorproof_multipoly::Var::new(&n), x))
        .collect();
    assert!(f.eval(&point).expect("defined") >= Q::from(0));
}

#[test]
fn a_touching_zero_ends_undecided_not_wrong() {
    // (x − y)² + x² > 0 except at the corner-free interior point 0: a zero
    // inside (0 at the origin, which is the centre) is caught at once; shift
    // the box so the zero sits off-centre on an irrational-free grid point.
    let f = (v("x") - v("y")) * (v("x") - v("y"));
    let bx = vec![
        VarBound {
            name: "x".into(),
            interval: Interval::new(Bound::Closed(Q::new(-1, 3)), Bound::Closed(Q::from(1))),
        },
        VarBound {
            name: "y".into(),
            interval: Interval::closed(Q::from(-1), Q::from(1)),
        },
    ];
    let limits = Limits {
        max_subdivisions: 50,
        ..Limits::default()
    };
    match prove_sign(&f, &bx, &limits).expect("box") {
        SignOutcome::Proved { .. } => panic!("(x − y)² vanishes on the diagonal"),
        SignOutcome::Undecided { .. } | SignOutcome::Counterexample(_) => {}
    }
    let _ = MPoly::zero();
}

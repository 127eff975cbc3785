//! Degree bounds → half-angle-tangent bounds: exact where they can be,
//! sound outer bounds elsewhere.

use rotorproof_field::OrderedField;
use rotorproof_proof::angle::{half_tan_bounds, half_tan_interval};
use rotorproof_proof::{Bound, Interval, Q};

#[test]
fn quarter_turn_is_exact_and_keeps_openness() {
    let iv = half_tan_interval(&Q::from(-90), true, &Q::from(90), true).expect("valid");
    assert_eq!(iv, Interval::open(Q::from(-1), Q::from(1)));
    assert_eq!(
        half_tan_bounds(&Q::from(0)).expect("valid"),
        (Q::from(0), Q::from(0))
    );
}

#[test]
fn other_angles_get_tight_outer_bounds() {
    for deg in [-170i64, -120, -60, -30, 1, 15, 45, 60, 85, 120, 170, 179] {
        let (lo, hi) = half_tan_bounds(&Q::from(deg)).expect("valid");
        let t = (deg as f64 / 2.0).to_radians().tan();
        assert!(
            lo.to_f64() <= t && t <= hi.to_f64(),
            "{deg}°: {lo} ≤ {t} ≤ {hi}"
        );
        assert!((hi - lo).to_f64() <= 3e-6, "{deg}°");
    }
    let iv = half_tan_interval(&Q::from(-60), true, &Q::from(60), true).expect("valid");
    assert!(
        matches!((&iv.lo, &iv.hi), (Bound::Closed(_), Bound::Closed(_))),
        "outer bounds are closed"
    );
}

#[test]
fn out_of_range_is_an_error() {
    assert!(half_tan_bounds(&Q::from(180)).is_err());
    assert!(half_tan_interval(&Q::from(10), false, &Q::from(-10), false).is_err());
}

//! `unreachable` for an arbitrary wrench against the pattern verdicts, and
//! the frames that cannot hover: every decision the same as compensability,
//! the reasons the ones the geometry forces.

use rotorproof_airframe::{Airframe, builtin};
use rotorproof_failures::{
    Lattice, Pattern, Ranges, Unreachable, analyze, hover_failure, thrust_ranges, unreachable,
};
use rotorproof_field::{Field, OrderedField, Q, Q23};

const AIRFRAMES: [(&str, &str, usize); 5] = [
    ("quad", "X", 1),
    ("quad", "+", 1),
    ("hexa", "NNPPNP", 2),
    ("hexa", "NPNPNP", 3),
    ("octo", "NNPPNNPP", 3),
];

fn with_limit(a: &Airframe, f_max: Option<Q>) -> Airframe {
    let mut a = a.clone();
    for r in &mut a.rotors {
        r.f_max = f_max.clone();
    }
    a
}

/// Per-rotor limits around the weight share m·g/n: below, at and above it.
fn limits(a: &Airframe) -> Vec<Option<Q>> {
    let share = a.mass.clone() * a.g.clone() / Q::from(a.rotor_count() as i64);
    let mut v = vec![None];
    v.extend(
        [(1, 2), (1, 1), (3, 2), (2, 1), (3, 1)].map(|(p, q)| Some(share.clone() * Q::new(p, q))),
    );
    v
}

#[test]
fn the_hover_wrench_is_reachable_exactly_when_the_pattern_is_compensable() {
    for (frame, arr, k) in AIRFRAMES {
        let base = builtin(frame, arr).unwrap();
        for f_max in limits(&base) {
            let a = with_limit(&base, f_max.clone());
            let limit = thrust_ranges(&a);
            let analysis = analyze(&a, k).unwrap();
            for v in &analysis.verdicts {
                let why = unreachable(
                    &a.effectiveness(),
                    v.pattern,
                    &a.hover_wrench(),
                    limit.as_ref(),
                );
                assert_eq!(
                    why.is_none(),
                    v.compensable,
                    "{frame} {arr} {} f_max {f_max:?}: {why:?}",
                    v.pattern
                );
            }
        }
    }
}

/// A level wrench (F_z, 0, 0, 0) = λ·(m·g, 0, 0, 0): the cone is scale
/// invariant, the zonotope scales with f_max, so F_z is reachable iff
/// 0 < λ and (with a limit) λ·T* < f_max for the hover threshold T*.
#[test]
fn level_wrenches_scale_with_the_hover_threshold() {
    let a = builtin("hexa", "NNPPNP").unwrap();
    let ca = a.effectiveness();
    let weight = a.mass.clone() * a.g.clone();
    let n = Q::from(a.rotor_count() as i64);
    for f_max in limits(&a) {
        let limit = f_max
            .clone()
            .map(|f| Ranges::uniform(a.rotor_count(), &Q23::from(f)));
        for lambda in [
            Q::new(-1, 5),
            Q::zero(),
            Q::new(1, 3),
            Q::one(),
            Q::new(3, 2),
            Q::from(2),
            Q::from(4),
        ] {
            let fz = lambda.clone() * weight.clone();
            let w = [Q23::from(fz.clone()), Q23::zero(), Q23::zero(), Q23::zero()];
            let why = unreachable(&ca, Pattern(0), &w, limit.as_ref());
            // n·f_max/(m·g) = 1 is the hover threshold of this symmetric, balanced frame.
            let want = lambda.is_positive()
                && f_max
                    .as_ref()
                    .is_none_or(|t| n.clone() * t.clone() > fz.clone());
            assert_eq!(
                why.is_none(),
                want,
                "λ = {lambda}, f_max {f_max:?}: {why:?}"
            );
            if !lambda.is_positive() {
                assert_eq!(
                    why,
                    Some(Unreachable::CannotPull {
                        thrust: Q23::from(fz.clone()),
                        least: Q23::zero(),
                    })
                );
            } else if !want {
                let most = Q23::from(n.clone() * f_max.clone().unwrap());
                assert_eq!(
                    why,
                    Some(Unreachable::ThrustExceeds {
                        thrust: Q23::from(fz.clone()),
                        most
                    })
                );
            }
        }
    }
}

#[test]
fn one_spin_direction_cannot_hover_and_claims_nothing() {
    for (frame, arr) in [("quad", "PPPP"), ("hexa", "PPPPPP"), ("hexa", "NNNNNN")] {
        let a = builtin(frame, arr).unwrap();
        let analysis = analyze(&a, a.rotor_count() - 4).unwrap();
        // The yaw row is ±c_m times the thrust row: rank 3, and T_z = 0 needs F_z = 0.
        assert_eq!(a.effectiveness().rank(), 3);
        assert_eq!(
            hover_failure(&a, &analysis),
            Some(Unreachable::RankDeficient {
                rank: 3,
                in_span: false
            }),
            "{arr}"
        );
        let l = Lattice::new(&analysis);
        assert!(!l.hovers);
        assert_eq!(
            (
                l.tolerates_any,
                l.longest_safe_sequence,
                l.closed_under_subsets
            ),
            (None, None, None)
        );
        assert_eq!(
            l.minimal_uncompensable,
            vec![Pattern(0)],
            "the empty set is the minimal non-compensable set"
        );
    }
}

#[test]
fn too_weak_motors_cannot_hover_and_say_by_how_much() {
    for (frame, arr, k) in AIRFRAMES {
        let base = builtin(frame, arr).unwrap();
        for f_max in limits(&base).into_iter().flatten() {
            let a = with_limit(&base, Some(f_max.clone()));
            let analysis = analyze(&a, k).unwrap();
            let need = analysis
                .get(Pattern(0))
                .unwrap()
                .min_thrust_to_weight
                .as_ref()
                .unwrap()
                .value();
            let have =
                Q23::from(f_max * Q::from(a.rotor_count() as i64) / (a.mass.clone() * a.g.clone()));
            let l = Lattice::new(&analysis);
            assert_eq!(l.hovers, have > need, "{frame} {arr}");
            match hover_failure(&a, &analysis) {
                None => assert!(
                    l.hovers && l.tolerates_any.is_some() && l.longest_safe_sequence.is_some()
                ),
                Some(why) => {
                    assert_eq!(why, Unreachable::ThrustToWeight { have, need });
                    assert!(
                        why.to_string()
                            .starts_with("thrust-to-weight n·f_max/(m·g) = "),
                        "{why}"
                    );
                    assert_eq!(l.tolerates_any, None);
                }
            }
        }
    }
}

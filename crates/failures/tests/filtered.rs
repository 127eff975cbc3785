//! The filtered analysis against the purely exact one (every facet evaluated
//! in Q(√2,√3), no intervals, no monotonicity) on random frames, including
//! frames built to sit exactly on a boundary: the thrust limit set to a
//! pattern's own threshold, so that its ACAI is exactly 0 and it is not
//! compensable (the hover wrench on the facet, not strictly inside).

use proptest::prelude::*;
use rotorproof_airframe::{Airframe, Spin, builtin};
use rotorproof_failures::wrench_set::{FacetTable, Ranges, acai, cone_interior, min_scale};
use rotorproof_failures::{FailureAnalysis, Pattern, PatternVerdict, analyze, thrust_ranges};
use rotorproof_field::{Field, Q, Q23, trig};

/// The exact reference for one pattern: (rank ≥ 4, unlimited, scale s*, ACAI).
fn reference(a: &Airframe, table: &FacetTable, p: Pattern) -> (bool, Option<Q23>, f64) {
    let ca = a.effectiveness();
    let n = a.rotor_count();
    let working: Vec<bool> = (0..n).map(|j| p.0 >> j & 1 == 0).collect();
    let cols: Vec<usize> = (0..n).filter(|&j| working[j]).collect();
    if cols.is_empty() || ca.select_columns(&cols).rank() < 4 {
        return (false, None, 0.0);
    }
    let ranges = thrust_ranges(a);
    let unit = Ranges::unit(n);
    let shape = ranges.as_ref().unwrap_or(&unit);
    let unlimited = cone_interior(table, &working, shape);
    let scale = unlimited.then(|| min_scale(table, &working, shape));
    (true, scale, acai(table, &working, ranges.as_ref(), shape))
}

fn table(a: &Airframe) -> FacetTable {
    FacetTable::new(&a.effectiveness(), &a.hover_wrench())
}

/// Every verdict of the filtered analysis equals the exact reference's.
fn all_agree(a: &Airframe, analysis: &FailureAnalysis) -> Result<(), TestCaseError> {
    let t = table(a);
    for v in &analysis.verdicts {
        agrees(a, &t, v)?;
    }
    Ok(())
}

fn agrees(a: &Airframe, t: &FacetTable, v: &PatternVerdict) -> Result<(), TestCaseError> {
    let (full, scale, exact_acai) = reference(a, t, v.pattern);
    prop_assert_eq!(v.rank == 4, full, "rank of {}", v.pattern);
    prop_assert_eq!(
        v.compensable_unlimited,
        scale.is_some(),
        "cone of {}",
        v.pattern
    );
    let limited = thrust_ranges(a).is_some();
    let compensable = scale.as_ref().is_some_and(|s| !limited || *s < Q23::one());
    prop_assert_eq!(v.compensable, compensable, "verdict of {}", v.pattern);
    prop_assert_eq!(v.min_thrust_to_weight.is_some(), scale.is_some());
    // The ACAI's sign is exact, so exactly 0.0 on the boundary; its magnitude a double.
    prop_assert_eq!(
        v.acai.signum() * f64::from(u8::from(v.acai != 0.0)),
        exact_acai.signum() * f64::from(u8::from(exact_acai != 0.0)),
        "ACAI sign of {}",
        v.pattern
    );
    prop_assert!((v.acai - exact_acai).abs() <= 1e-9 * (1.0 + exact_acai.abs()));
    Ok(())
}

/// An untilted frame of n rotors at the given 15° steps and radii.
pub(crate) fn frame(
    n: usize,
    steps: &[i64],
    radii: &[Q],
    spins: &[bool],
    f_max: Option<Q>,
) -> Airframe {
    let family = match n {
        4 => "quad",
        6 => "hexa",
        _ => "octo",
    };
    let mut a = builtin(family, &"P".repeat(n)).expect("built-in");
    for (j, r) in a.rotors.iter_mut().enumerate() {
        r.x = trig::cos_15(steps[j]).scale(&radii[j]);
        r.y = trig::sin_15(steps[j]).scale(&radii[j]);
        r.spin = if spins[j] { Spin::P } else { Spin::N };
        r.f_max = f_max.clone();
    }
    a
}

/// Random frames; with `step` 6 every arm is on an axis and all values are
/// rational, so thresholds are rational and can be made a thrust limit.
fn frames(step: i64) -> impl Strategy<Value = Airframe> {
    prop_oneof![Just(4usize), Just(6), Just(8)].prop_flat_map(move |n| {
        (
            proptest::collection::vec((0i64..24 / step).prop_map(move |k| k * step), n),
            proptest::collection::vec((1i64..=9, 1i64..=4), n),
            proptest::collection::vec(any::<bool>(), n),
            proptest::option::of(1i64..=40),
        )
            .prop_map(move |(steps, radii, spins, f)| {
                let radii: Vec<Q> = radii.iter().map(|&(p, d)| Q::new(p, 10 * d)).collect();
                frame(n, &steps, &radii, &spins, f.map(|f| Q::new(f, 4)))
            })
    })
}

fn max_failures(a: &Airframe) -> usize {
    a.rotor_count().saturating_sub(4).min(3)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn filtered_equals_exact(a in frames(1)) {
        all_agree(&a, &analyze(&a, max_failures(&a)).unwrap())?;
    }

    /// The limit set to one pattern's own threshold puts that pattern exactly
    /// on the boundary; every verdict still agrees with the exact reference.
    #[test]
    fn on_the_boundary(a in frames(6), pick in any::<prop::sample::Index>()) {
        let mut a = a;
        for r in &mut a.rotors {
            r.f_max = Some(Q::from(1));
        }
        let analysis = analyze(&a, max_failures(&a)).unwrap();
        let scaled: Vec<&PatternVerdict> = analysis.verdicts.iter()
            .filter(|v| v.compensable_unlimited)
            .collect();
        prop_assume!(!scaled.is_empty());
        let v = scaled[pick.index(scaled.len())];
        let (_, Some(s), _) = reference(&a, &table(&a), v.pattern) else { unreachable!() };
        let s = s.to_q().expect("rational geometry, rational threshold");
        for r in &mut a.rotors {
            r.f_max = Some(s.clone());
        }
        let analysis = analyze(&a, max_failures(&a)).unwrap();
        let on = analysis.get(v.pattern).unwrap();
        prop_assert!(!on.compensable && on.compensable_unlimited);
        prop_assert_eq!(on.acai, 0.0);
        all_agree(&a, &analysis)?;
    }
}

/// The shipped regular frames, where exact ties between facets are the rule.
#[test]
fn regular_frames_agree() {
    for (family, spins) in [
        ("hexa", "NNPPNP"),
        ("hexa", "NPNPNP"),
        ("octo", "NNPPNNPP"),
        ("octo", "NPNPNPNP"),
    ] {
        let mut a = builtin(family, spins).unwrap();
        for f_max in [None, Some(Q::new(13, 2))] {
            for r in &mut a.rotors {
                r.f_max = f_max.clone();
            }
            let analysis = analyze(&a, a.rotor_count() - 4).unwrap();
            all_agree(&a, &analysis).unwrap();
            assert!(analysis.stats.filtered > 0);
        }
    }
}

/// Monotonicity: what was decided by a subset is what the exact cone says.
#[test]
fn by_subset_patterns_are_hopeless() {
    let a = builtin("octo", "NNPPNNPP").unwrap();
    let analysis = analyze(&a, 4).unwrap();
    let decided: Vec<&PatternVerdict> = analysis
        .verdicts
        .iter()
        .filter(|v| v.by_subset.is_some())
        .collect();
    assert!(!decided.is_empty());
    assert_eq!(decided.len() as u64, analysis.stats.by_subset);
    for v in decided {
        let sub = v.by_subset.unwrap();
        assert_eq!(sub.0 & !v.pattern.0, 0, "{sub} ⊂ {}", v.pattern);
        assert!(!analysis.get(sub).unwrap().compensable_unlimited);
        assert_eq!(reference(&a, &table(&a), v.pattern).1, None);
    }
}

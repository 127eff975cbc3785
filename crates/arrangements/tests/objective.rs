//! `Objective`: its spellings, and the best classes of each objective against
//! the optimum computed directly from every class's metrics (ties all kept).

use rotorproof_airframe::builtin;
use rotorproof_arrangements::{Group, Objective, search};
use rotorproof_field::Q;

#[test]
fn spellings() {
    let ok = [
        ("front", Objective::Front),
        ("survive", Objective::Survive),
        ("threshold:2", Objective::Threshold(2)),
        ("count:0", Objective::Count(0)),
    ];
    for (text, o) in ok {
        assert_eq!(Objective::parse(text), Ok(o));
        assert_eq!(o.to_string(), text);
    }
    for bad in [
        "",
        "Front",
        "threshold",
        "threshold:",
        "threshold:-1",
        "count:x",
        "acai:1",
    ] {
        assert!(Objective::parse(bad).is_err(), "{bad}");
    }
}

/// Octo to K = 3 with a thrust limit (T/W 3), and the hexa: for every
/// objective the best classes are exactly those at the optimum, listed first.
#[test]
fn the_best_classes_are_the_optimum_and_every_tie() {
    let mut octo = builtin("octo", "NNNNNNNN").unwrap();
    let w = octo.mass.clone() * octo.g.clone();
    octo.set_thrust_range(Some(&(Q::from(3) * w / Q::from(8))), None)
        .unwrap();
    let frames = [(octo, 8, 3), (builtin("hexa", "NNNNNN").unwrap(), 6, 2)];
    for (template, n, k) in frames {
        let front = search(&template, &Group::regular(n), k, Objective::Front).unwrap();
        for objective in [
            Objective::Survive,
            Objective::Threshold(1),
            Objective::Threshold(k),
            Objective::Count(2),
            Objective::Count(k),
        ] {
            let s = search(&template, &Group::regular(n), k, objective).unwrap();
            let best: Vec<&str> = s.best().map(|c| c.spins.as_str()).collect();
            let first = s
                .classes
                .iter()
                .position(|c| !c.best)
                .unwrap_or(s.classes.len());
            assert_eq!(first, best.len(), "{objective}: the best come first");
            match objective {
                Objective::Threshold(j) => {
                    // None (∞) is worst; else the least exact value
                    let least = s
                        .classes
                        .iter()
                        .filter_map(|c| c.metrics.thresholds[j].clone())
                        .min();
                    for c in &s.classes {
                        assert_eq!(c.best, c.metrics.thresholds[j] == least, "{objective}");
                    }
                }
                Objective::Count(j) => {
                    let most = s.classes.iter().map(|c| c.metrics.counts[j][0]).max();
                    for c in &s.classes {
                        assert_eq!(c.best, Some(c.metrics.counts[j][0]) == most);
                    }
                }
                _ => {
                    let deepest = s.classes.iter().map(|c| c.metrics.survives).max().unwrap();
                    for c in s.best() {
                        assert_eq!(c.metrics.survives, deepest);
                        assert_eq!(c.metrics.thresholds, s.classes[0].metrics.thresholds);
                    }
                    for c in s.classes.iter().filter(|c| !c.best) {
                        assert!(
                            c.metrics.survives < deepest
                                || c.metrics.thresholds != s.classes[0].metrics.thresholds
                        );
                    }
                }
            }
            // the front flags do not depend on the objective
            let mut a: Vec<(&str, bool)> = s
                .classes
                .iter()
                .map(|c| (c.spins.as_str(), c.front))
                .collect();
            let mut b: Vec<(&str, bool)> = front
                .classes
                .iter()
                .map(|c| (c.spins.as_str(), c.front))
                .collect();
            a.sort();
            b.sort();
            assert_eq!(a, b, "{objective}");
        }
    }
}

/// An objective reading deeper than the search decides is refused.
#[test]
fn an_objective_beyond_the_depth_is_refused() {
    let hexa = builtin("hexa", "NNNNNN").unwrap();
    let e = search(&hexa, &Group::regular(6), 1, Objective::Count(2)).unwrap_err();
    assert!(e.0.contains("count:2 reads 2 failures"), "{}", e.0);
}

/// The classes are decided in parallel; the ranked result is the same with 1
/// thread and with 3 (a pool of each).
#[test]
fn the_order_does_not_depend_on_the_threads() {
    let octo = builtin("octo", "NNNNNNNN").unwrap();
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| search(&octo, &Group::regular(8), 2, Objective::Survive).unwrap())
    };
    assert_eq!(run(1), run(3));
}

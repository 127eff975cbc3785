//! The dissertation's Ch. 5 comparisons, as the mathematics gives them.

use rotorproof_airframe::{builtin, resolve_arrangement};
use rotorproof_arrangements::{
    Group, Metrics, Objective, dominates, evaluate, search, spins_key, with_spins,
};

fn metrics(family: &str, written: &str, k: usize) -> Metrics {
    let (spins, _) = resolve_arrangement(family, written).unwrap();
    let letters: String = spins.iter().map(|s| s.letter()).collect();
    let template = builtin(family, &"N".repeat(spins.len())).unwrap();
    evaluate(&with_spins(&template, spins_key(&letters).unwrap()), k).unwrap()
}

#[test]
fn hexa_nnppnp_beats_npnpnp() {
    let (spins, alias) = resolve_arrangement("hexa", "NNPPNP").unwrap();
    let letters: String = spins.iter().map(|s| s.letter()).collect();
    assert_eq!(letters, "PNPNNP");
    assert!(alias.is_some());
    let good = metrics("hexa", "NNPPNP", 2);
    let alternating = metrics("hexa", "NPNPNP", 2);
    println!(
        "hexa NNPPNP {:?}\nhexa NPNPNP {:?}",
        good.counts, alternating.counts
    );
    assert!(good.counts[1][0] > alternating.counts[1][0]);
    assert!(good.counts[2][0] > alternating.counts[2][0]);
    assert!(dominates(&good, &alternating));
    // and the search puts the class of PNPNNP on the front, NPNPNP off it
    let s = search(
        &builtin("hexa", "NNNNNN").unwrap(),
        &Group::regular(6),
        2,
        Objective::Front,
    )
    .unwrap();
    let class_of = |text: &str| {
        let key = spins_key(text).unwrap();
        let least = Group::regular(6).orbit(key)[0];
        s.classes
            .iter()
            .find(|c| c.orbit.representative == least)
            .unwrap()
            .clone()
    };
    assert!(class_of("PNPNNP").front);
    assert!(!class_of("NPNPNP").front);
}

/// §5.2 prefers NNPPNNPP; exactly, at unlimited thrust to 4 failures, the
/// alternating octorotor compensates more patterns at every depth (28 vs 24
/// doubles, 40 vs 32 triples, 20 vs 16 quadruples), survives any 2 failures
/// where NNPPNNPP survives any 1, and needs less thrust-to-weight for any single
/// failure (√2 < 8/7 + 2√2/7): NPNPNPNP dominates.
#[test]
fn octo_nnppnnpp_against_npnpnpnp() {
    let paired = metrics("octo", "NNPPNNPP", 4);
    let alternating = metrics("octo", "NPNPNPNP", 4);
    let show = |m: &Metrics| {
        let t: Vec<String> = m
            .thresholds
            .iter()
            .map(|t| t.as_ref().map_or("never".into(), |t| t.to_string()))
            .collect();
        format!(
            "counts {:?}, thresholds [{}], survives {:?}",
            m.counts,
            t.join(", "),
            m.survives
        )
    };
    println!(
        "octo NNPPNNPP: {}\nocto NPNPNPNP: {}",
        show(&paired),
        show(&alternating)
    );
    println!(
        "NNPPNNPP dominates: {}, NPNPNPNP dominates: {}",
        dominates(&paired, &alternating),
        dominates(&alternating, &paired)
    );
    assert!(dominates(&alternating, &paired));
    assert!(!dominates(&paired, &alternating));
    let c = |m: &Metrics| m.counts.iter().map(|x| x[0]).collect::<Vec<_>>();
    assert_eq!(c(&paired), [1, 8, 24, 32, 16]);
    assert_eq!(c(&alternating), [1, 8, 28, 40, 20]);
    assert_eq!((paired.survives, alternating.survives), (Some(1), Some(2)));
    let t = |m: &Metrics, k: usize| m.thresholds[k].as_ref().map(|t| t.to_string());
    assert_eq!(t(&paired, 1).as_deref(), Some("8/7 + 2√2/7"));
    assert_eq!(t(&alternating, 1).as_deref(), Some("√2"));
    assert_eq!(t(&paired, 2), None);
    assert_eq!(t(&alternating, 2).as_deref(), Some("2√2"));
}

/// The ranking puts a dominating class first, the front is exactly the
/// undominated classes, and the orbits cover the 2^n strings.
#[test]
fn ranking_respects_dominance() {
    for (family, n, k) in [("hexa", 6, 2), ("octo", 8, 2), ("quad", 4, 2)] {
        let s = search(
            &builtin(family, &"N".repeat(n)).unwrap(),
            &Group::regular(n),
            k,
            Objective::Front,
        )
        .unwrap();
        let total: usize = s.classes.iter().map(|c| c.orbit.size).sum();
        assert_eq!(total as u64, s.strings);
        for (i, a) in s.classes.iter().enumerate() {
            let dominated = s.classes.iter().any(|b| dominates(&b.metrics, &a.metrics));
            assert_eq!(a.front, !dominated, "{family} {}", a.spins);
            for (j, b) in s.classes.iter().enumerate() {
                if dominates(&a.metrics, &b.metrics) {
                    assert!(
                        i < j,
                        "{family}: {} dominates {} but ranks after",
                        a.spins,
                        b.spins
                    );
                }
            }
        }
        assert!(s.front().count() >= 1);
    }
}

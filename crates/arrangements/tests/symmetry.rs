//! The symmetry reduction against brute force: orbits partition the strings,
//! every string of an orbit has its representative's exact metrics, and the
//! number of classes is Burnside's count.

use rotorproof_airframe::builtin;
use rotorproof_arrangements::{
    Element, Group, classes, evaluate, spins_key, spins_text, with_spins,
};

/// The cycles of the rotor permutation of `g`, or `None` when `g` flips and
/// some cycle is odd (then no string is fixed).
fn fixed_strings(n: usize, g: Element) -> u64 {
    let sigma = |i: usize| (if g.reverse { (n - i) % n } else { i } + g.shift) % n;
    let mut seen = vec![false; n];
    let mut cycles = 0;
    for start in 0..n {
        if seen[start] {
            continue;
        }
        let (mut i, mut len) = (start, 0);
        while !seen[i] {
            seen[i] = true;
            i = sigma(i);
            len += 1;
        }
        if g.flip && len % 2 == 1 {
            return 0;
        }
        cycles += 1;
    }
    1 << cycles
}

/// Burnside: the number of orbits is the mean number of fixed strings.
fn burnside(group: &Group) -> u64 {
    let total: u64 = group
        .elements
        .iter()
        .map(|&g| fixed_strings(group.n, g))
        .sum();
    assert_eq!(total % group.order() as u64, 0);
    total / group.order() as u64
}

#[test]
fn keys_are_strings_in_lexicographic_order() {
    for (n, text) in [
        (4, "NNPP"),
        (6, "PNPNNP"),
        (8, "NPNPNPNP"),
        (16, "PPPPPPPPPPPPPPPP"),
    ] {
        let key = spins_key(text).unwrap();
        assert_eq!(spins_text(n, key), text);
    }
    let mut all: Vec<String> = (0..64).map(|k| spins_text(6, k)).collect();
    let sorted = {
        let mut s = all.clone();
        s.sort();
        s
    };
    assert_eq!(all, sorted);
    all.dedup();
    assert_eq!(all.len(), 64);
    assert_eq!(spins_key("NPX"), None);
}

#[test]
fn class_counts_are_burnsides_and_orbits_partition_the_strings() {
    // (n, bracelets up to complement: OEIS A000011)
    let known = [(4, 4), (5, 4), (6, 8), (8, 18), (12, 122)];
    for n in 4..=16 {
        let group = Group::regular(n);
        assert_eq!(group.order(), 4 * n);
        let cls = classes(&group);
        assert_eq!(cls.len() as u64, burnside(&group), "n = {n}");
        if let Some(&(_, count)) = known.iter().find(|(m, _)| *m == n) {
            assert_eq!(cls.len(), count, "n = {n}");
        }
        if n <= 12 {
            let mut members: Vec<u32> = Vec::new();
            for c in &cls {
                let orbit = group.orbit(c.representative);
                assert_eq!(orbit[0], c.representative, "representative is the least");
                assert_eq!(orbit.len(), c.size);
                assert_eq!(group.order() % c.size, 0, "orbit size divides the order");
                members.extend(orbit);
            }
            members.sort_unstable();
            assert_eq!(members, (0..1u32 << n).collect::<Vec<_>>(), "n = {n}");
        }
        let flip = Group::flip_only(n);
        assert_eq!(classes(&flip).len(), 1 << (n - 1));
        assert_eq!(classes(&Group::trivial(n)).len(), 1 << n);
    }
}

/// Every string of every orbit, decided on its own, has the representative's
/// compensable counts, survival thresholds and depth.
fn brute_force(family: &str, n: usize, k: usize) {
    let template = builtin(family, &"N".repeat(n)).unwrap();
    let group = Group::regular(n);
    let mut decided = 0;
    for c in classes(&group) {
        let rep = evaluate(&with_spins(&template, c.representative), k).unwrap();
        for key in group.orbit(c.representative) {
            let m = evaluate(&with_spins(&template, key), k).unwrap();
            let s = spins_text(n, key);
            assert_eq!(m.counts, rep.counts, "{s}");
            assert_eq!(m.thresholds, rep.thresholds, "{s}");
            assert_eq!(m.survives, rep.survives, "{s}");
            let (a, b) = (m.min_acai_single.unwrap(), rep.min_acai_single.unwrap());
            assert!(
                (a - b).abs() <= 1e-9 * (1.0 + b.abs()),
                "{s}: ACAI {a} vs {b}"
            );
            decided += 1;
        }
    }
    assert_eq!(decided, 1 << n);
}

#[test]
fn quad_orbits_share_exact_metrics() {
    brute_force("quad", 4, 2);
}

#[test]
fn hexa_orbits_share_exact_metrics() {
    brute_force("hexa", 6, 2);
}

#[test]
fn octo_orbits_share_exact_metrics() {
    brute_force("octo", 8, 2);
}

/// With a thrust limit the thresholds and the counts at the motors both matter.
#[test]
fn hexa_orbits_share_exact_metrics_with_a_thrust_limit() {
    let mut template = builtin("hexa", "NNNNNN").unwrap();
    let f = rotorproof_field::Q::parse("6").unwrap();
    template.set_thrust_range(Some(&f), None).unwrap();
    let group = Group::regular(6);
    for c in classes(&group) {
        let rep = evaluate(&with_spins(&template, c.representative), 2).unwrap();
        for key in group.orbit(c.representative) {
            let m = evaluate(&with_spins(&template, key), 2).unwrap();
            assert_eq!((&m.counts, &m.thresholds), (&rep.counts, &rep.thresholds));
        }
    }
}

/// On explicit geometry with the model's own motors (PX4's hexa X and coaxial
/// hexa: thrust limits, coaxial hubs at different heights) the spin flip keeps
/// every count and threshold.
#[test]
fn the_spin_flip_keeps_the_metrics_of_explicit_geometry() {
    for file in ["px4-hexa-x.json", "px4-hexa-cox.json"] {
        let path = format!("{}/../../models/real/{file}", env!("CARGO_MANIFEST_DIR"));
        let a = rotorproof_airframe::parse_model(&std::fs::read_to_string(path).unwrap()).unwrap();
        assert!(!a.is_tilted() && a.thrust_limited(), "{file}");
        let group = Group::flip_only(6);
        for c in classes(&group) {
            let orbit = group.orbit(c.representative);
            assert_eq!(orbit.len(), 2);
            let m: Vec<_> = orbit
                .iter()
                .map(|&k| evaluate(&with_spins(&a, k), 2).unwrap())
                .collect();
            assert_eq!(
                (&m[0].counts, &m[0].thresholds),
                (&m[1].counts, &m[1].thresholds)
            );
        }
    }
}

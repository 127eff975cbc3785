//! The symmetry reduction against brute force: orbits partition the strings,
//! every string of an orbit has its representative's exact metrics, the number
//! of classes is Burnside's, and the groups found in explicit geometry
//! (coaxial X8 and Y6, real frames) are exactly the frames' symmetries.

use rotorproof_airframe::{Airframe, builtin, parse_model};
use rotorproof_arrangements::{
    Element, Group, classes, evaluate, evaluate_yaw_free, spins_key, spins_text, symmetry_group,
    with_spins,
};
use rotorproof_field::Q23;

/// The strings `g` fixes: 2^(cycles of its permutation), or 0 when `g` flips
/// and some cycle is odd.
fn fixed_strings(g: &Element) -> u64 {
    let n = g.perm.len();
    let mut seen = vec![false; n];
    let mut cycles = 0;
    for start in 0..n {
        if seen[start] {
            continue;
        }
        let (mut i, mut len) = (start, 0);
        while !seen[i] {
            seen[i] = true;
            i = g.perm[i];
            len += 1;
        }
        if g.flip && len % 2 == 1 {
            return 0;
        }
        cycles += 1;
    }
    1 << cycles
}

/// Burnside: the number of orbits is the mean number of fixed strings (the
/// elements by closure of the generators, their number the stated order).
fn burnside(group: &Group) -> u64 {
    let elements = group.elements(1 << 20).expect("a small group");
    assert_eq!(elements.len() as u64, group.order(), "stated order");
    let total: u64 = elements.iter().map(fixed_strings).sum();
    assert_eq!(total % group.order(), 0);
    total / group.order()
}

/// Orbits partition the strings, each headed by its least string, each of a
/// size dividing the order, as many as Burnside counts.
fn check_orbits(group: &Group) -> usize {
    let cls = classes(group);
    assert_eq!(cls.len() as u64, burnside(group));
    let mut members: Vec<u32> = Vec::new();
    for c in &cls {
        let orbit = group.orbit(c.representative);
        assert_eq!(orbit[0], c.representative, "representative is the least");
        assert_eq!(orbit.len(), c.size);
        assert_eq!(
            group.order() % c.size as u64,
            0,
            "orbit size divides the order"
        );
        members.extend(orbit);
    }
    members.sort_unstable();
    assert_eq!(members, (0..1u32 << group.n).collect::<Vec<_>>());
    cls.len()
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
    // rotor i of the image has rotor perm[i]'s spin: the shift by one of NNNP
    let shift = Element {
        perm: vec![1, 2, 3, 0],
        flip: false,
    };
    assert_eq!(
        spins_text(4, shift.apply(spins_key("NNNP").unwrap())),
        "NNPN"
    );
}

#[test]
fn class_counts_are_burnsides_and_orbits_partition_the_strings() {
    // (n, bracelets up to complement: OEIS A000011)
    let known = [(4, 4), (5, 4), (6, 8), (8, 18), (12, 122)];
    for n in 4..=16 {
        let group = Group::regular(n);
        assert_eq!(group.order(), 4 * n as u64);
        let count = if n <= 12 {
            check_orbits(&group)
        } else {
            let cls = classes(&group);
            assert_eq!(cls.len() as u64, burnside(&group), "n = {n}");
            cls.len()
        };
        if let Some(&(_, c)) = known.iter().find(|(m, _)| *m == n) {
            assert_eq!(count, c, "n = {n}");
        }
        let flip = Group::flip_only(n);
        assert_eq!(classes(&flip).len(), 1 << (n - 1));
        assert_eq!(classes(&Group::trivial(n)).len(), 1 << n);
    }
}

/// Every string of every orbit, decided on its own, has the representative's
/// compensable counts, survival thresholds and depth (and its ACAI to
/// rounding). Returns the number of classes.
fn brute_force(template: &Airframe, group: &Group, k: usize) -> usize {
    let n = template.rotor_count();
    let mut decided = 0;
    let cls = classes(group);
    for c in &cls {
        let rep = evaluate(&with_spins(template, c.representative), k).unwrap();
        for key in group.orbit(c.representative) {
            let m = evaluate(&with_spins(template, key), k).unwrap();
            let s = spins_text(n, key);
            assert_eq!(m.counts, rep.counts, "{s}");
            assert_eq!(m.thresholds, rep.thresholds, "{s}");
            assert_eq!(m.survives, rep.survives, "{s}");
            if let (Some(a), Some(b)) = (m.min_acai_single, rep.min_acai_single) {
                assert!(
                    (a - b).abs() <= 1e-9 * (1.0 + b.abs()),
                    "{s}: ACAI {a} vs {b}"
                );
            }
            decided += 1;
        }
    }
    assert_eq!(decided, 1 << n);
    cls.len()
}

fn family(name: &str, n: usize) -> Airframe {
    builtin(name, &"N".repeat(n)).unwrap()
}

#[test]
fn quad_orbits_share_exact_metrics() {
    brute_force(&family("quad", 4), &Group::regular(4), 2);
}

#[test]
fn hexa_orbits_share_exact_metrics() {
    brute_force(&family("hexa", 6), &Group::regular(6), 2);
}

#[test]
fn octo_orbits_share_exact_metrics() {
    brute_force(&family("octo", 8), &Group::regular(8), 2);
}

/// The yaw-free metrics (thresholds, worst least |T_z|) are the same on
/// every string of an orbit, with and without a thrust limit.
#[test]
fn yaw_free_metrics_are_shared_by_orbits() {
    let mut limited = family("hexa", 6);
    let f = rotorproof_field::Q::parse("6").unwrap();
    limited.set_thrust_range(Some(&f), None).unwrap();
    for template in [family("hexa", 6), limited] {
        let group = Group::regular(6);
        for c in classes(&group) {
            let rep = evaluate_yaw_free(&with_spins(&template, c.representative), 2).unwrap();
            assert!(rep.yaw_free_worst_torque.is_some());
            for key in group.orbit(c.representative) {
                let m = evaluate_yaw_free(&with_spins(&template, key), 2).unwrap();
                let s = spins_text(6, key);
                assert_eq!(m.yaw_free_thresholds, rep.yaw_free_thresholds, "{s}");
                assert_eq!(m.yaw_free_worst_torque, rep.yaw_free_worst_torque, "{s}");
            }
        }
    }
}

/// With a thrust limit the thresholds and the counts at the motors both matter.
#[test]
fn hexa_orbits_share_exact_metrics_with_a_thrust_limit() {
    let mut template = family("hexa", 6);
    let f = rotorproof_field::Q::parse("6").unwrap();
    template.set_thrust_range(Some(&f), None).unwrap();
    brute_force(&template, &Group::regular(6), 2);
}

fn model(path: &str) -> Airframe {
    let path = format!("{}/../../models/{path}", env!("CARGO_MANIFEST_DIR"));
    parse_model(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// The groups found in explicit geometry: (model, order, generator names,
/// classes). Orders: 2 (flip) · |maps of the plane| · Π (coincident rotors)!.
#[test]
fn groups_found_in_explicit_geometry() {
    let table: [(&str, u64, &[&str], usize); 7] = [
        (
            "coaxial-x8.json",
            2 * 8 * 16,
            &[
                "spin flip",
                "rotation by 90°",
                "reflection across 0°",
                "swap of coincident rotors",
            ],
            13,
        ),
        (
            "coaxial-y6.json",
            2 * 6 * 8,
            &[
                "spin flip",
                "rotation by 120°",
                "reflection across 0°",
                "swap of coincident rotors",
            ],
            6,
        ),
        // the regular hexa of a model file: D_6, as the built-in family
        (
            "hexa-nnppnp.json",
            24,
            &["spin flip", "rotation by 60°", "reflection across 0°"],
            8,
        ),
        // PX4's coaxial octo: four coaxial pairs on a square
        (
            "real/px4-octo-cox.json",
            2 * 8 * 16,
            &[
                "spin flip",
                "rotation by 90°",
                "reflection across 0°",
                "swap of coincident rotors",
            ],
            13,
        ),
        // the Typhoon H480's hexa is stretched along one axis: D_2 only
        (
            "real/px4-typhoon-h480.json",
            2 * 4,
            &["spin flip", "rotation by 180°", "reflection across 0°"],
            14,
        ),
        // ArduPilot's dodecahexa: six coaxial pairs on a hexagon
        (
            "real/ardupilot-dodecahexa-x.json",
            2 * 12 * 64,
            &[
                "spin flip",
                "rotation by 60°",
                "reflection across 0°",
                "swap of coincident rotors",
            ],
            52,
        ),
        // ArduPilot's 16-motor example: eight coaxial pairs at 45° steps
        (
            "search/ardupilot-hexadeca-octa.json",
            2 * 16 * 256,
            &[
                "spin flip",
                "rotation by 45°",
                "reflection across 0°",
                "swap of coincident rotors",
            ],
            266,
        ),
    ];
    for (file, order, names, count) in table {
        let g = symmetry_group(&model(file));
        assert_eq!(g.order(), order, "{file}");
        assert_eq!(g.names, names, "{file}");
        assert_eq!(check_orbits(&g), count, "{file}");
    }
}

/// Brute force on the groups found: coaxial X8 (256 strings) and Y6 (64), and
/// the real Typhoon H480 (its own motors: a thrust limit).
#[test]
fn orbits_found_in_explicit_geometry_share_exact_metrics() {
    for (file, classes) in [
        ("coaxial-x8.json", 13),
        ("coaxial-y6.json", 6),
        ("real/px4-typhoon-h480.json", 14),
    ] {
        let a = model(file);
        assert_eq!(brute_force(&a, &symmetry_group(&a), 2), classes, "{file}");
    }
}

/// A frame with no symmetry but the flip: the regular hexa with rotor 1 moved
/// out and sideways. The group found is the flip alone, its orbits share the exact
/// metrics, and the hexa's D_6 would not be a symmetry here (some string and
/// its rotation differ), so the detection is what makes the reduction sound.
#[test]
fn a_frame_without_symmetry_gets_the_flip_only() {
    let mut a = family("hexa", 6);
    let stretch = Q23::from(rotorproof_field::Q::parse("11/10").unwrap());
    a.rotors[0].x = a.rotors[0].x.clone() * stretch.clone() + Q23::from(1) / Q23::from(10);
    a.rotors[0].y = a.rotors[0].y.clone() * stretch;
    let g = symmetry_group(&a);
    assert_eq!(
        (g.order(), g.names.clone()),
        (2, vec!["spin flip".to_string()])
    );
    assert_eq!(brute_force(&a, &g, 2), 32);
    let regular = Group::regular(6);
    let differs = classes(&regular).iter().any(|c| {
        let orbit = regular.orbit(c.representative);
        let m: Vec<_> = orbit
            .iter()
            .map(|&k| evaluate(&with_spins(&a, k), 2).unwrap().thresholds)
            .collect();
        m.iter().any(|t| *t != m[0])
    });
    assert!(differs, "D_6 is no symmetry of the stretched hexa");
}

/// A motor that differs breaks the symmetry that would move it: coaxial X8
/// with rotor 1's c_m changed keeps only the maps fixing rotor 1's position
/// (the reflection across 45°) and the swaps of the other three pairs.
#[test]
fn a_different_motor_breaks_the_symmetry() {
    let mut a = model("coaxial-x8.json");
    a.rotors[0].c_m = rotorproof_field::Q::parse("0.003").unwrap();
    let g = symmetry_group(&a);
    assert_eq!(
        g.names,
        [
            "spin flip",
            "reflection across 45°",
            "swap of coincident rotors"
        ]
    );
    assert_eq!(g.order(), 2 * 2 * 8);
    check_orbits(&g);
    brute_force(&a, &g, 1);
}

/// A tilted frame gets nothing (the flip keeps a tilted rotor's (r × n)_z).
#[test]
fn a_tilted_frame_gets_the_trivial_group() {
    let path = format!(
        "{}/../../tests/data/ardupilot/tilted.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let a = parse_model(&std::fs::read_to_string(path).unwrap()).unwrap();
    assert!(a.is_tilted());
    let g = symmetry_group(&a);
    assert_eq!((g.order(), g.generators.len()), (1, 0));
}

/// Sixteen rotors: a string of ArduPilot's hexadeca octa and its image under
/// each generator found (the flip, the 45° rotation, the reflection, the eight
/// pair swaps), each decided to one failure at the model's motors, have the
/// same exact metrics (the whole 32-string orbit would take seconds in CI).
#[test]
fn sixteen_rotor_generators_keep_the_exact_metrics() {
    let a = model("search/ardupilot-hexadeca-octa.json");
    let g = symmetry_group(&a);
    let rep = spins_key("NNNPPPNNPPNPNNPP").unwrap();
    assert_eq!(g.orbit(rep).len(), 32);
    assert_eq!(g.generators.len(), 11);
    let first = evaluate(&with_spins(&a, rep), 1).unwrap();
    for e in &g.generators {
        let key = e.apply(rep);
        let m = evaluate(&with_spins(&a, key), 1).unwrap();
        assert_eq!(
            (&m.counts, &m.thresholds, m.survives),
            (&first.counts, &first.thresholds, first.survives),
            "{}",
            spins_text(16, key)
        );
    }
}

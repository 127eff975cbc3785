//! Allocation matrices, the distributor table and the lattice, on a table of
//! airframes: every compensable pattern's Λ_σ is an exact right inverse with
//! zero rows for the failed rotors, and the lattice facts agree with a
//! brute-force reading of the verdicts.

use rotorproof_airframe::builtin;
use rotorproof_failures::{
    Lattice, Pattern, allocation, analyze, check_distributor, masked_effectiveness,
    patterns_of_size,
};
use rotorproof_field::{Field, Q23};
use rotorproof_matrix::Matrix;

const AIRFRAMES: [(&str, &str, usize); 6] = [
    ("quad", "X", 0),
    ("quad", "+", 0),
    ("hexa", "NNPPNP", 2),
    ("hexa", "NPNPNP", 2),
    ("octo", "NNPPNNPP", 3),
    ("octo", "NPNPNPNP", 3),
];

fn binomial(n: usize, k: usize) -> usize {
    (0..k).fold(1, |acc, i| acc * (n - i) / (i + 1))
}

#[test]
fn patterns_are_all_subsets_of_each_size() {
    for n in [4, 6, 8] {
        for k in 0..=n {
            let ps = patterns_of_size(n, k);
            assert_eq!(ps.len(), binomial(n, k), "n = {n}, k = {k}");
            assert!(ps.iter().all(|p| p.len() == k && p.0 >> n == 0));
            assert!(
                ps.windows(2).all(|w| w[0].failed() < w[1].failed()),
                "lexicographic order"
            );
        }
    }
}

#[test]
fn allocations_are_exact_right_inverses_with_zero_rows() {
    for (frame, arr, k) in AIRFRAMES {
        let a = builtin(frame, arr).unwrap();
        let ca = a.effectiveness();
        let analysis = analyze(&a, k).unwrap();
        for v in &analysis.verdicts {
            let l = allocation(&ca, v.pattern);
            assert_eq!(l.is_some(), v.rank == 4, "{frame} {arr} {}", v.pattern);
            let Some(l) = l else { continue };
            assert_eq!(
                &masked_effectiveness(&ca, v.pattern) * &l,
                Matrix::identity(4),
                "{frame} {arr} {}",
                v.pattern
            );
            for r in v.pattern.failed() {
                assert!(
                    (0..4).all(|j| l[(r - 1, j)].is_zero()),
                    "row of failed rotor {r}"
                );
            }
        }
    }
}

#[test]
fn distributor_table_matches_its_definition() {
    for (frame, arr, k) in AIRFRAMES {
        let a = builtin(frame, arr).unwrap();
        let analysis = analyze(&a, k).unwrap();
        let d = check_distributor(&a, &analysis).unwrap();
        assert!(
            d.right_inverse,
            "the default distributor is a right inverse of C_a"
        );
        assert_eq!(d.rows.len(), analysis.compensable().count());
        let ca = a.effectiveness();
        for row in &d.rows {
            let m = &masked_effectiveness(&ca, row.pattern) * &d.distributor;
            assert_eq!(row.det, m.determinant());
            if row.pattern == Pattern(0) {
                assert_eq!(row.det, Q23::one(), "C_a·C_d = I without failures");
            }
        }
    }
}

#[test]
fn lattice_facts_agree_with_the_verdicts() {
    for (frame, arr, k) in AIRFRAMES {
        let a = builtin(frame, arr).unwrap();
        let analysis = analyze(&a, k).unwrap();
        let lattice = Lattice::new(&analysis);
        let ok = |p: Pattern| analysis.get(p).is_some_and(|v| v.compensable);
        let subsets = |p: Pattern| {
            p.failed()
                .into_iter()
                .map(move |r| Pattern(p.0 & !(1 << (r - 1))))
        };
        for v in &analysis.verdicts {
            let minimal = !v.compensable && subsets(v.pattern).all(ok);
            assert_eq!(
                lattice.minimal_uncompensable.contains(&v.pattern),
                minimal,
                "{frame} {arr} {}",
                v.pattern
            );
        }
        let closed = analysis.compensable().all(|v| subsets(v.pattern).all(ok));
        assert!(lattice.hovers);
        assert_eq!(lattice.closed_under_subsets, Some(closed));
        let safe = lattice.longest_safe_sequence.unwrap();
        let all_subsets_ok = (0..1u32 << a.rotor_count())
            .filter(|m| m & !safe.0 == 0)
            .all(|m| ok(Pattern(m)));
        assert!(
            all_subsets_ok,
            "{frame} {arr}: every subset of {safe} is compensable"
        );
        let any_k = (0..=k)
            .take_while(|&i| {
                analysis
                    .verdicts
                    .iter()
                    .filter(|v| v.pattern.len() == i)
                    .all(|v| v.compensable)
            })
            .last();
        assert_eq!(lattice.tolerates_any, any_k);
        assert_eq!(lattice.graph.node_count(), analysis.verdicts.len());
    }
}

//! The generic sign proofs depend on the exact algebra only: no airframe,
//! design, dynamics, failure or checker crate among the dependencies.

#[test]
fn the_crate_depends_only_on_field_poly_multipoly_and_serialization() {
    let toml = include_str!("../Cargo.toml");
    let deps: Vec<&str> = toml
        .split("\n[")
        .find(|s| s.starts_with("dependencies]"))
        .expect("a [dependencies] table")
        .lines()
        .skip(1)
        .filter_map(|l| l.split(['.', ' ', '=']).next())
        .filter(|n| !n.is_empty() && !n.starts_with('#'))
        .collect();
    assert!(!deps.is_empty());
    for d in &deps {
        assert!(
            [
                "rotorproof-field",
                "rotorproof-poly",
                "rotorproof-multipoly",
                "serde",
                "serde_json",
                "schemars"
            ]
            .contains(d),
            "rotorproof-proof depends on {d}"
        );
    }
    assert!(
        !toml.contains("rotorproof-certcheck"),
        "the checker stays separate"
    );
}

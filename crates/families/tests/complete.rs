//! The families issue 11 adds, each proved and its certificate re-checked by
//! the independent checker, and each false range caught with its witness
//! and its exact sign-change locations.

use rotorproof_airframe::{Airframe, parse_model};
use rotorproof_families::certificate::{FamilyEntry, failure_geometry, to_json};
use rotorproof_families::climb::{climb_range, vertical_climb};
use rotorproof_families::compensated::compensated;
use rotorproof_families::failure::failure_families_with_psi;
use rotorproof_families::{
    Family, cruise_y, done_when_params, fixed_attitude, fixed_attitude_box, open_quarter,
};
use rotorproof_proof::{
    Bound, Interval, Limits, MinorOutcome, PatternProof, Q, RootInterval, SignProof, prove_pattern,
};

fn model(name: &str) -> Airframe {
    let path = format!("{}/../../models/{name}.json", env!("CARGO_MANIFEST_DIR"));
    parse_model(&std::fs::read_to_string(path).expect("model")).expect("valid model")
}

fn prove(f: &Family) -> PatternProof {
    prove_pattern(&f.minors, &f.vars, &Limits::default()).expect("proof")
}

/// The certificate of proved families, re-checked by rotorproof-certcheck.
fn certificate(fams: &[Family], proofs: &[PatternProof]) -> serde_json::Value {
    certificate_of(None, fams, proofs)
}

/// The same with the failure geometry of `a`, which failure families need.
fn certificate_of(
    a: Option<&Airframe>,
    fams: &[Family],
    proofs: &[PatternProof],
) -> serde_json::Value {
    let entries: Vec<FamilyEntry> = fams
        .iter()
        .zip(proofs)
        .map(|(f, p)| FamilyEntry::of(f, p))
        .collect();
    let mut cert = to_json("test", &entries).expect("every family proved");
    if let Some(a) = a {
        cert["failure_geometry"] = failure_geometry(a);
    }
    let summary = rotorproof_certcheck::check(&cert).unwrap_or_else(|e| panic!("checker: {e}"));
    assert_eq!(summary.families.len(), fams.len());
    cert
}

fn proved_by(p: &PatternProof, method: fn(&SignProof) -> bool) -> bool {
    p.outcomes
        .iter()
        .all(|o| matches!(o, MinorOutcome::Proved { proof, .. } if method(proof)))
}

/// Exactly two sign changes, at t = −1 and t = 1 (±90°), found exactly.
fn at_plus_minus_one(r: &[RootInterval]) -> bool {
    r == [
        RootInterval::Exact(Q::from(-1)),
        RootInterval::Exact(Q::from(1)),
    ]
}

fn open(lo: i64, hi: i64) -> (Q, bool, Q, bool) {
    (Q::from(lo), true, Q::from(hi), true)
}

#[test]
fn fixed_attitude_on_the_open_cube_is_proved_by_factors() {
    let f =
        fixed_attitude_box(&model("quad-x"), open_quarter(), &done_when_params()).expect("family");
    let p = prove(&f);
    assert_eq!(p.pattern().as_deref(), Some("+---"));
    assert!(proved_by(&p, |s| matches!(s, SignProof::Factored(_))));
    let cert = certificate(&[f], &[p]);
    // Tampering with a factor's unit breaks unit · Π factors = the stored side.
    let mut bad = cert.clone();
    bad["families"][0]["proofs"][0]["numerator"]["unit"] = serde_json::json!("2");
    assert!(
        rotorproof_certcheck::check(&bad)
            .unwrap_err()
            .to_string()
            .contains("is not the stored polynomial")
    );
    // A Sturm factor claimed on an interval where it has a root is refused.
    let mut wide = cert.clone();
    wide["families"][0]["variables"][0]["hi"] = serde_json::json!({ "open": "2" });
    assert!(
        rotorproof_certcheck::check(&wide)
            .unwrap_err()
            .to_string()
            .contains("real roots in the interval")
    );
    let side = |c: &mut serde_json::Value| c["families"][0]["proofs"][3]["denominator"].clone();
    // Dropping a factor, flipping the side's sign, or an unknown key: each refused.
    let mut fewer = cert.clone();
    let mut d = side(&mut fewer);
    d["factors"].as_array_mut().expect("factors").pop();
    fewer["families"][0]["proofs"][3]["denominator"] = d;
    assert!(
        rotorproof_certcheck::check(&fewer)
            .unwrap_err()
            .to_string()
            .contains("is not the stored polynomial")
    );
    let mut flipped = cert.clone();
    let mut d = side(&mut flipped);
    d["sign"] = serde_json::json!(if d["sign"] == "+" { "-" } else { "+" });
    flipped["families"][0]["proofs"][3]["denominator"] = d;
    assert!(
        rotorproof_certcheck::check(&flipped)
            .unwrap_err()
            .to_string()
            .contains("stored sign differs")
    );
    let mut extra = cert.clone();
    extra["families"][0]["proofs"][3]["denominator"]["factors"][0]["trust_me"] =
        serde_json::json!(true);
    assert!(
        rotorproof_certcheck::check(&extra)
            .unwrap_err()
            .to_string()
            .contains("unknown key 'trust_me'")
    );
}

#[test]
fn fixed_attitude_holds_for_every_positive_mass_inertia_and_gravity() {
    let positive = || Interval::new(Bound::Open(Q::from(0)), Bound::PosInf);
    let params: Vec<(&str, Interval)> = ["m", "J_x", "J_y", "J_z", "g"]
        .iter()
        .map(|n| (*n, positive()))
        .collect();
    let f = fixed_attitude(&model("quad-x"), open_quarter(), &params).expect("family");
    assert_eq!(f.vars.len(), 8);
    let p = prove(&f);
    assert_eq!(p.pattern().as_deref(), Some("+---"));
    certificate(&[f], &[p]);
}

#[test]
fn cube_past_90_degrees_fails_at_exactly_90() {
    // Δ1 = cos φ·cos θ/m changes sign where cos does: t = ±1, on the line through the box's centre.
    let positive = Interval::new(Bound::Open(Q::from(0)), Bound::PosInf);
    let f = fixed_attitude(&model("quad-x"), open(-120, 120), &[("m", positive)]).expect("family");
    let p = prove_pattern(&f.minors[..1], &f.vars, &Limits::default()).expect("proof");
    let MinorOutcome::Counterexample(c) = &p.outcomes[0] else {
        panic!("Δ1 must fail: {:?}", p.outcomes[0])
    };
    assert!(c.var == "t_phi" || c.var == "t_theta", "{}", c.var);
    assert!(at_plus_minus_one(&c.sign_changes), "{:?}", c.sign_changes);
    let (pt, s) = c.witness.clone().expect("witness");
    assert_ne!(s, c.reference_sign);
    let point = pt
        .iter()
        .map(|(n, x)| (rotorproof_multipoly::Var::new(n), x.clone()))
        .collect();
    assert_eq!(
        rotorproof_field::OrderedField::sign(&f.minors[0].eval(&point).expect("defined")),
        s
    );
}

/// ż where the trim thrust vanishes: z̈ = F/m − g − k·ż = 0 at F = 0 (k the drag per unit mass).
fn zero_thrust_rate(a: &Airframe) -> Q {
    -a.g.clone() / rotorproof_design::drag_coefficient(a)
}

#[test]
fn climb_excludes_the_infeasible_rates_and_proves_the_rest() {
    let mut a = model("quad-x");
    let z0 = zero_thrust_rate(&a);
    let requested = Interval::closed(z0.clone() - Q::from(10), Q::from(10));
    let r = climb_range(&a, &requested).expect("range");
    assert_eq!(
        r.excluded,
        vec![(
            Interval::closed(z0.clone() - Q::from(10), z0.clone()),
            "trim thrust ≤ 0"
        )]
    );
    let feasible = r.feasible.clone().expect("feasible part");
    assert_eq!(
        feasible,
        Interval::new(Bound::Open(z0.clone()), Bound::Closed(Q::from(10)))
    );
    let f = vertical_climb(&a, feasible).expect("family");
    let p = prove(&f);
    assert_eq!(p.pattern().as_deref(), Some("+---"));
    certificate(&[f], &[p]);
    // With a thrust limit, rates above (n·f_max − m·g)/c_t are excluded too.
    a.set_thrust_range(Some(&Q::from(10)), None).unwrap();
    // m·(g + k·ż) ≤ 4·10.
    let top =
        (Q::from(40) / a.mass.clone() - a.g.clone()) / rotorproof_design::drag_coefficient(&a);
    let r =
        climb_range(&a, &Interval::closed(Q::from(0), top.clone() + Q::from(1))).expect("range");
    assert_eq!(
        r.excluded,
        vec![(
            Interval::new(
                Bound::Open(top.clone()),
                Bound::Closed(top.clone() + Q::from(1))
            ),
            "trim thrust > n·f_max"
        )]
    );
    assert_eq!(r.feasible, Some(Interval::closed(Q::from(0), top)));
}

#[test]
fn climb_into_negative_thrust_is_a_counterexample_at_zero_thrust() {
    let a = model("hexa-nnppnp");
    let z0 = zero_thrust_rate(&a);
    let f =
        vertical_climb(&a, Interval::closed(z0.clone() - Q::from(5), Q::from(5))).expect("family");
    let p = prove(&f);
    assert_eq!(p.pattern(), None);
    let (k, MinorOutcome::Counterexample(c)) = p.failing().expect("a failing minor") else {
        panic!("counterexample")
    };
    assert_eq!(k, 2);
    assert_eq!(c.var, "zdot");
    assert_eq!(c.sign_changes, vec![RootInterval::Exact(z0.clone())]);
    let (pt, s) = c.witness.clone().expect("witness");
    assert!(pt[0].1 < z0 && s != c.reference_sign);
}

#[test]
fn cruise_y_compensated_and_failures_over_psi_are_proved_on_open_ranges() {
    let a = model("octo-npnpnpnp");
    let mut fams = vec![cruise_y(&a, open_quarter()).expect("cruise y")];
    for base in ["hover", "cruise_x"] {
        fams.push(compensated(&a, base, open_quarter()).expect("compensated"));
    }
    // Hover with ψ ∈ (−60°, 60°): inside the first sign change of any single failure (below).
    fams.extend(
        failure_families_with_psi(
            &a,
            1,
            Some(open(-60, 60)),
            (Q::from(-30), false, Q::from(30), false),
        )
        .expect("failures"),
    );
    let proofs: Vec<PatternProof> = fams.iter().map(prove).collect();
    for (f, p) in fams.iter().zip(&proofs) {
        assert_eq!(
            p.pattern().as_deref(),
            Some("+---"),
            "{} {:?}",
            f.name,
            f.failed
        );
    }
    certificate_of(Some(&a), &fams, &proofs);
}

#[test]
fn cruise_y_past_90_degrees_changes_sign_at_90() {
    let f = cruise_y(
        &model("hexa-nnppnp"),
        (Q::from(-120), false, Q::from(120), false),
    )
    .expect("cruise y");
    let MinorOutcome::Counterexample(c) = &prove(&f).outcomes[0] else {
        panic!("Δ1 = cos φ/m must fail")
    };
    assert!(at_plus_minus_one(&c.sign_changes), "{:?}", c.sign_changes);
}

/// A failure minor at t with r2 = √2, r3 = √3, in Q(√2, √3) (independent of the prover).
fn at_roots(f: &rotorproof_multipoly::RatFunc, t: &Q) -> rotorproof_field::Q23 {
    use rotorproof_field::{Field, Q23};
    let eval = |p: &rotorproof_multipoly::MPoly| {
        p.terms().fold(Q23::zero(), |acc, (m, c)| {
            let mut x = Q23::from(c.clone());
            for (v, e) in m.factors() {
                let base = match v.name() {
                    "r2" => Q23::sqrt2(),
                    "r3" => Q23::sqrt3(),
                    _ => Q23::from(t.clone()),
                };
                (0..*e).for_each(|_| x = x.clone() * base.clone());
            }
            acc + x
        })
    };
    eval(f.numer()) / eval(f.denom())
}

#[test]
fn failures_over_psi_change_sign_before_90_degrees() {
    use rotorproof_families::failure::exact_outcome;
    use rotorproof_field::OrderedField;
    // Octo NPNPNPNP, rotor 2 failed: Δ2 of K_p(ψ)·C_a(I−σ)·C_d changes sign inside (−90°, 90°).
    let a = model("octo-npnpnpnp");
    let fams = failure_families_with_psi(
        &a,
        1,
        Some(open_quarter()),
        (Q::from(-10), false, Q::from(10), false),
    )
    .expect("failures");
    let f = fams
        .iter()
        .find(|f| f.name == "hover" && f.failed.as_deref() == Some(&[2][..]))
        .expect("pattern {2}");
    let p = prove(f);
    assert!(
        matches!(p.failing(), Some((2, MinorOutcome::Counterexample(_)))),
        "{:?}",
        p.failing()
    );
    let Some(rotorproof_proof::SignOutcome::Counterexample(c)) =
        exact_outcome(f, 1, &Limits::default())
    else {
        panic!("exact")
    };
    assert_eq!(c.var, "t_psi");
    let [RootInterval::Open { lo, hi }] = c.sign_changes.as_slice() else {
        panic!("one isolated change: {:?}", c.sign_changes)
    };
    // The true minor has opposite signs at the ends of the isolating interval, inside (−1, 1).
    assert!(Q::from(-1) < *lo && *hi < Q::from(1));
    assert_ne!(
        at_roots(&f.minors[1], lo).sign(),
        at_roots(&f.minors[1], hi).sign()
    );
    let (pt, s) = c.witness.clone().expect("witness");
    assert_eq!(at_roots(&f.minors[1], &pt[0].1).sign(), s);
    assert_eq!(
        at_roots(&f.minors[1], &c.reference[0].1).sign(),
        c.reference_sign
    );
}

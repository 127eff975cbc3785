//! The audit detects what it must: a claim built from the derivation agrees, a
//! perturbed one differs at exactly the perturbed entry, and the errors the
//! brief names in the seed are found.

use rotorproof_airframe::builtin;
use rotorproof_audit::{audit, audit_claims};
use serde_json::json;

fn derived_strings(frame: &str, arr: &str) -> Vec<Vec<String>> {
    let m = builtin(frame, arr)
        .unwrap()
        .normalized_effectiveness()
        .unwrap();
    (0..m.rows())
        .map(|i| {
            (0..m.cols())
                .map(|j| m[(i, j)].to_string().replace('√', "sqrt"))
                .collect()
        })
        .collect()
}

#[test]
fn derived_claim_agrees_and_perturbed_claim_differs_there() {
    let good = derived_strings("hexa", "NPNPNP");
    let mut bad = good.clone();
    bad[3][2] = format!("-({})", bad[3][2]);
    let claims = json!({ "effectiveness": [
        { "equation": "(A)", "what": "good", "frame": "hexa", "arrangement": "NPNPNP", "matrix": good },
        { "equation": "(B)", "what": "bad", "frame": "hexa", "arrangement": "NPNPNP", "matrix": bad },
    ]});
    let f = audit_claims(&claims.to_string()).unwrap();
    assert!(f[0].agrees(), "{:?}", f[0]);
    assert!(!f[1].agrees());
    let rows: Vec<&String> = f[1]
        .details
        .iter()
        .filter(|d| d.starts_with("row "))
        .collect();
    assert_eq!(rows.len(), 1, "{:?}", f[1].details);
    assert!(rows[0].starts_with("row T_z, rotor 3:"), "{}", rows[0]);
    // (A) and (B) are the same airframe printed twice: the contradiction is reported.
    assert!(f.iter().any(|x| {
        x.details
            .iter()
            .any(|d| d == "(B) contradicts (A) in row(s) T_z")
    }));
}

#[test]
fn the_seed_errors_named_in_the_brief_are_found() {
    let f = audit().unwrap();
    let find = |eq: &str, what: &str| {
        f.iter()
            .find(|x| x.equation == eq && x.what.contains(what))
            .unwrap()
    };
    assert!(find("(3.34)", "C_a of the quadrotor").agrees());
    let hexa = find("(3.39)", "C_a of the hexarotor");
    assert!(!hexa.agrees());
    assert!(
        hexa.details
            .iter()
            .any(|d| d.starts_with("row T_x, rotor 2: text √3/2, derived 1/2"))
    );
    assert!(
        find("(9.3)", "printed twice")
            .details
            .iter()
            .any(|d| d == "(9.3) contradicts (3.39) in row(s) T_z")
    );
}

/// Interactor claims: a claim typed as the derivation gives agrees, one
/// perturbed entry is reported at that entry, and a typo is an error.
#[test]
fn interactor_claims_are_compared_entry_by_entry() {
    let kp_hover = |k22: &str| {
        json!([
            ["1/m", "0", "0", "0"],
            ["0", k22, "g*S_psi/J_y", "0"],
            ["0", "g*S_psi/J_x", "g*C_psi/J_y", "0"],
            ["0", "0", "0", "1/J_z"]
        ])
    };
    let claims = json!({ "interactors": [
        { "equation": "(A)", "what": "good", "model": "under", "condition": "hover", "claim": "kp", "matrix": kp_hover("-g*C_psi/J_x") },
        { "equation": "(B)", "what": "bad", "model": "under", "condition": "hover", "claim": "kp", "matrix": kp_hover("-g/J_x") },
        { "equation": "(C)", "what": "signs", "model": "under", "condition": "cruise_x", "claim": "signs", "signs": "+---", "angles_in_range": true },
        { "equation": "(D)", "what": "signs, no range", "model": "under", "condition": "hover", "claim": "signs", "signs": "+---", "angles_in_range": false },
    ]});
    let f = audit_claims(&claims.to_string()).unwrap();
    assert!(f[0].agrees(), "{:?}", f[0]);
    assert!(!f[1].agrees());
    assert_eq!(
        f[1].details,
        ["entry (2, 2): text -g/J_x, derived (-g/J_x)·C_psi"]
    );
    assert!(f[2].agrees(), "{:?}", f[2]);
    // cos ψ changes sign without the range: Δ_2 is not decided, so no agreement.
    assert!(
        !f[3].agrees() && f[3].details.len() == 1 && f[3].details[0].starts_with("Δ_2 = "),
        "{:?}",
        f[3]
    );
    let typo = json!({ "interactors": [
        { "equation": "(E)", "what": "typo", "model": "under", "condition": "hover", "claim": "kp", "matrix": kp_hover("-g*C_theta/J_x") },
    ]});
    assert!(
        audit_claims(&typo.to_string())
            .unwrap_err()
            .contains("unknown symbol 'C_theta'")
    );
}

#[test]
fn the_chapter_4_and_7_findings() {
    let f = audit().unwrap();
    let find = |eq: &str| {
        f.iter()
            .find(|x| x.equation == eq)
            .unwrap_or_else(|| panic!("{eq} audited"))
    };
    for eq in [
        "(4.10)", "(4.11)", "(4.12)", "(4.22)", "(4.38)", "(4.52)", "(4.66)", "(4.84)", "(4.105)",
        "(4.106)", "(7.16)", "(7.18)",
    ] {
        assert!(find(eq).agrees(), "{eq}: {:?}", find(eq).details);
    }
    let pit = find("(4.39)");
    assert!(!pit.agrees());
    assert_eq!(
        pit.details,
        [
            "entry (2, 2): text -g/J_x, derived (-g/J_x)/C_theta",
            "entry (2, 4): text g*(T_theta-S_theta)/(C_theta*J_z), derived 0",
            "entry (3, 3): text (g*T_theta^2+C_theta)/(J_y*C_theta), derived (g/J_y)/C_theta²",
        ]
    );
    assert!(
        !find("(4.23)").agrees()
            && !find("(4.53)").agrees()
            && !find("(4.128)").agrees()
            && !find("(7.15)").agrees()
    );
}

// ---- sign ranges (§6.1.1), propositions, numeric K_pc, Ch. 8 ----

use rotorproof_audit::Verdict;
use rotorproof_design::{airframe_model, symbolic_interactor};
use rotorproof_dynamics::{Angle, Condition};
use rotorproof_field::OrderedField;
use rotorproof_interactor::leading_minors;
use serde_json::Value;

fn builtin_claims() -> Value {
    serde_json::from_str(rotorproof_audit::CLAIMS).unwrap()
}

/// The minor signs of the quadrotor's K_p at one exact angle near `deg`.
fn signs_at(cond: &str, deg: f64) -> String {
    let a = builtin("quad", "X").unwrap();
    let model = airframe_model(&a).unwrap();
    let deg = if deg > 180.0 { deg - 360.0 } else { deg };
    let t = Angle::from_degrees_approx(deg, 1000).unwrap();
    let c = match cond {
        "hover" => Condition::hover(t),
        "cruise_x" => Condition::cruise_x(t),
        other => panic!("{other}"),
    };
    let kp = symbolic_interactor(&model, &c).unwrap().kp;
    leading_minors(&kp)
        .unwrap()
        .iter()
        .map(|m| m.as_constant().unwrap().sign().symbol())
        .collect()
}

/// Every §6.1.1 sign-range claim gets a verdict consistent with the signs
/// computed independently at a sample point of each of its ranges.
#[test]
fn each_section_6_1_1_claim_has_the_verdict_of_a_sample_point() {
    let claims = builtin_claims();
    let ranges = claims["sign_ranges"].as_array().unwrap();
    let f = audit().unwrap();
    let mut seen = 0;
    for c in ranges
        .iter()
        .filter(|c| c["equation"].as_str().unwrap().starts_with("§6.1.1"))
    {
        let what = c["what"].as_str().unwrap();
        let finding = f.iter().find(|x| x.what == what).expect("audited");
        let stated = c["signs"].as_str().unwrap();
        let mut all_match = true;
        for r in c["ranges_pi"].as_array().unwrap() {
            let q = |i: usize| -> f64 {
                let s = r[i].as_str().unwrap();
                match s.split_once('/') {
                    Some((n, d)) => n.parse::<f64>().unwrap() / d.parse::<f64>().unwrap(),
                    None => s.parse().unwrap(),
                }
            };
            let deg = 180.0 * (q(0) + (q(1) - q(0)) / 3.0);
            all_match &= signs_at(c["condition"].as_str().unwrap(), deg) == stated;
        }
        // A range whose sample point has other signs cannot agree; one that agrees matches it.
        if !all_match {
            assert_eq!(
                finding.verdict,
                Verdict::Differs,
                "{what}: {:?}",
                finding.details
            );
        }
        if finding.agrees() {
            assert!(all_match, "{what}");
        }
        assert_ne!(
            finding.verdict,
            Verdict::NotCheckable,
            "{what}: {:?}",
            finding.details
        );
        seen += 1;
    }
    assert_eq!(seen, 5, "the five sign-range statements of §6.1.1");
}

/// A mistranscribed sign flips the verdict, at the minor that was changed.
#[test]
fn a_mistranscribed_sign_flips_a_sign_range_verdict() {
    let sample = signs_at("hover", 150.0);
    let mut flipped: Vec<char> = sample.chars().collect();
    flipped[1] = if flipped[1] == '+' { '-' } else { '+' };
    let flipped: String = flipped.into_iter().collect();
    let claim = |signs: &str| json!({ "equation": "(R)", "what": signs, "condition": "hover", "angle": "psi", "ranges_pi": [["1/2", "3/2"]], "signs": signs });
    let f = audit_claims(&json!({ "sign_ranges": [claim(&sample), claim(&flipped)] }).to_string())
        .unwrap();
    assert!(f[0].agrees(), "{:?}", f[0]);
    assert_eq!(f[1].verdict, Verdict::Differs);
    assert!(
        f[1].details
            .iter()
            .any(|d| d.trim_start().starts_with("Δ_2: text")),
        "{:?}",
        f[1].details
    );
    assert!(
        !f[1]
            .details
            .iter()
            .any(|d| d.trim_start().starts_with("Δ_1: text")),
        "{:?}",
        f[1].details
    );
}

/// Vertical motion: the minors vanish where the trim thrust does, at
/// ż_o = −g/c_t of the airframe; a range claim over a bad interval is refused.
#[test]
fn propositions_decide_structure_and_signs() {
    let a = builtin("quad", "X").unwrap();
    let zero_thrust = -(a.g.clone() / a.c_t.clone()).to_f64();
    let q = ["-1/2", "1/2"];
    let prop = |cond: Value, xi: &str| json!({ "equation": "(P)", "what": xi, "conditions": [cond], "xi": xi, "signs": "+---" });
    let climb = json!({ "condition": "vertical_climb" });
    let cruise =
        json!({ "condition": "cruise_x", "angle": "theta", "range_pi": q, "angle_nonzero": true });
    let claims = json!({ "propositions": [prop(climb.clone(), "diagonal"), prop(cruise.clone(), "non_diagonal"), prop(cruise, "diagonal")] });
    let f = audit_claims(&claims.to_string()).unwrap();
    assert_eq!(f[0].verdict, Verdict::Differs);
    let at = format!("{zero_thrust:.3}");
    assert!(
        f[0].details
            .iter()
            .any(|d| d.contains("Δ_2") && d.contains("changes sign") && d.ends_with(&at)),
        "{:?}",
        f[0].details
    );
    assert!(f[1].agrees(), "{:?}", f[1]);
    assert!(
        f[1].details
            .iter()
            .any(|d| d.contains("non-diagonal for θ ≠ 0")),
        "{:?}",
        f[1].details
    );
    assert_eq!(f[2].verdict, Verdict::Differs);
    let bad = json!({ "sign_ranges": [{ "equation": "(B)", "what": "b", "condition": "hover", "angle": "psi", "ranges_pi": [["1", "1/2"]], "signs": "+---" }] });
    assert!(
        audit_claims(&bad.to_string())
            .unwrap_err()
            .contains("empty")
    );
}

/// A numeric K_pc typed from the derivation (to 4 decimals) agrees; one
/// changed sign is reported at its entry; the printed matrix's own minors
/// are computed from the printed numbers.
#[test]
fn numeric_gain_claims_compare_to_the_printed_digits() {
    let a = builtin("quad", "X").unwrap();
    let kp = symbolic_interactor(
        &airframe_model(&a).unwrap(),
        &Condition::hover(Angle::zero()),
    )
    .unwrap()
    .kp;
    let cells: Vec<Vec<String>> = (0..4)
        .map(|i| {
            (0..4)
                .map(|j| format!("{:.4}", kp[(i, j)].as_constant().unwrap().to_f64()))
                .collect()
        })
        .collect();
    let signs: String = leading_minors(&kp)
        .unwrap()
        .iter()
        .map(|m| m.as_constant().unwrap().sign().symbol())
        .collect();
    let mut bad = cells.clone();
    bad[1][1] = bad[1][1].trim_start_matches('-').to_string();
    let claim = |m: &Vec<Vec<String>>| json!({ "equation": "(N)", "what": "n", "condition": "hover", "angle": "psi", "radians": "0", "compensator": "thrust_lag", "matrix": m, "signs": signs });
    let f = audit_claims(&json!({ "numeric_gains": [claim(&cells), claim(&bad)] }).to_string())
        .unwrap();
    assert!(f[0].agrees(), "{:?}", f[0]);
    assert_eq!(f[1].verdict, Verdict::Differs);
    assert!(
        f[1].details[0].starts_with("entry (2, 2): printed "),
        "{:?}",
        f[1].details
    );
    assert_eq!(
        f[1].details.len(),
        2,
        "one entry and the signs line: {:?}",
        f[1].details
    );
}

/// Ch. 8: the verdicts follow the exact facts computed here from the
/// failure crate (C_aΛ_i, compensability).
#[test]
fn chapter_8_claims_follow_the_failure_analysis() {
    use rotorproof_failures::{Pattern, allocation, analyze};
    let a = builtin("hexa", "NNPPNP").unwrap();
    let ca = a.normalized_effectiveness().unwrap();
    let analysis = analyze(&a, 2).unwrap();
    let id = rotorproof_matrix::Matrix::identity(4);
    let all_identity = analysis
        .compensable()
        .all(|v| &ca * &allocation(&ca, v.pattern).unwrap() == id);
    let f = audit().unwrap();
    let find = |eq: &str| {
        f.iter()
            .find(|x| x.equation == eq)
            .unwrap_or_else(|| panic!("{eq}"))
    };
    assert_eq!(
        find("(8.49) with (8.13)").verdict == Verdict::Differs,
        all_identity
    );
    // V̇ = −εᵀε/m² needs C_a[(c − 1)I + σ] = 0: never for σ ≠ 0, and for σ = 0 only with c = 1.
    let lyap = find("(8.52)–(8.54)");
    for v in analysis.compensable() {
        let line = format!("{}, c = 1:", v.pattern);
        assert_eq!(
            lyap.details.iter().any(|d| d.starts_with(&line)),
            v.pattern.0 != 0,
            "{line} {:?}",
            lyap.details
        );
    }
    let used = |sets: Value| {
        let c = json!({ "failure_compensation": [{ "equation": "(S)", "what": "s", "frame": "hexa", "arrangement": "NNPPNP", "claim": "patterns", "patterns": sets }] });
        audit_claims(&c.to_string()).unwrap()[0].verdict
    };
    let compensable = |s: &[usize]| {
        analysis
            .verdicts
            .iter()
            .any(|v| v.pattern == Pattern::from_failed(s) && v.compensable)
    };
    assert_eq!(used(json!([[1]])) == Verdict::Agrees, compensable(&[1]));
    assert_eq!(
        used(json!([[1], [1, 3]])) == Verdict::Agrees,
        compensable(&[1]) && compensable(&[1, 3])
    );
    assert_eq!(
        find("§8.4").verdict == Verdict::Agrees,
        compensable(&[1]) && compensable(&[1, 3])
    );
}

/// Linearization claims: the built-in (4.3) agrees; the same claim with one
/// entry negated differs at exactly that entry; the vertical-motion trim
/// carries the drag term the text drops.
#[test]
fn linearization_claims_are_compared_entry_by_entry() {
    let claims = builtin_claims();
    let lin = claims["linearizations"].as_array().unwrap();
    let a_t = lin
        .iter()
        .find(|c| c["equation"] == "(4.3)")
        .unwrap()
        .clone();
    let mut bad = a_t.clone();
    let cell = bad["matrix"][1][0].as_str().unwrap().to_string();
    bad["matrix"][1][0] = Value::String(format!("-({cell})"));
    let f = audit_claims(&json!({ "linearizations": [a_t, bad] }).to_string()).unwrap();
    assert!(f[0].agrees(), "{:?}", f[0]);
    assert_eq!(f[1].details.len(), 1, "{:?}", f[1].details);
    assert!(
        f[1].details[0].starts_with("entry (2, 1): text -("),
        "{:?}",
        f[1].details
    );
    let all = audit().unwrap();
    let trim = all.iter().find(|x| x.equation == "(4.14)").unwrap();
    assert!(
        !trim.agrees() && trim.details.iter().any(|d| d.contains("c_t*m*zdot_o")),
        "{:?}",
        trim.details
    );
}

/// Allocation claims: the derived minimum-norm Λ of a pattern agrees with the
/// derived C_a, exactly and rounded to the declared places; rounded more
/// coarsely than declared it does not.
#[test]
fn allocation_claims_allow_exactly_the_printed_rounding() {
    use rotorproof_failures::{Pattern, allocation};
    let a = builtin("hexa", "NNPPNP").unwrap();
    let ca = a.normalized_effectiveness().unwrap();
    let l = allocation(&ca, Pattern::from_failed(&[1])).unwrap();
    let cells = |f: &dyn Fn(f64) -> String| -> Vec<Vec<String>> {
        (0..l.rows())
            .map(|i| (0..l.cols()).map(|j| f(l[(i, j)].to_f64())).collect())
            .collect()
    };
    let exact: Vec<Vec<String>> = (0..l.rows())
        .map(|i| {
            (0..l.cols())
                .map(|j| l[(i, j)].to_string().replace('√', "sqrt"))
                .collect()
        })
        .collect();
    let claim = |m: Vec<Vec<String>>, places: Option<u64>| {
        let mut c = json!({ "equation": "(L)", "what": "l", "frame": "hexa", "arrangement": "NNPPNP",
            "text_effectiveness": "(E)", "failed": [1], "matrix": m });
        if let Some(k) = places {
            c["decimal_places"] = json!(k);
        }
        c
    };
    let text_ca = derived_strings("hexa", "NNPPNP");
    let claims = json!({
        "effectiveness": [{ "equation": "(E)", "what": "e", "frame": "hexa", "arrangement": "NNPPNP", "matrix": text_ca }],
        "allocations": [claim(exact, None), claim(cells(&|x| format!("{x:.4}")), Some(4)), claim(cells(&|x| format!("{x:.2}")), Some(4))],
    });
    let f = audit_claims(&claims.to_string()).unwrap();
    let alloc: Vec<_> = f.iter().filter(|x| x.equation == "(L)").collect();
    assert!(
        alloc[0].agrees() && alloc[0].details[0].ends_with("it is the minimum-norm one"),
        "{:?}",
        alloc[0]
    );
    assert!(alloc[1].agrees(), "{:?}", alloc[1]);
    assert_eq!(alloc[2].verdict, Verdict::Differs, "{:?}", alloc[2]);
}

/// (9.16) transcribed with the hover interactor instead is caught at the
/// coupling entry (3, 1); the built-in (9.15), (9.16) and the §9 sign claim
/// are decided (not left open).
#[test]
fn chapter_9_interactor_claims_are_checked() {
    let claims = builtin_claims();
    let fc = claims["failure_compensation"].as_array().unwrap();
    let hover = fc.iter().find(|c| c["equation"] == "(9.15)").unwrap();
    let mut wrong = fc
        .iter()
        .find(|c| c["equation"] == "(9.16)")
        .unwrap()
        .clone();
    wrong["matrix"] = hover["matrix"].clone();
    let f = audit_claims(&json!({ "failure_compensation": [wrong] }).to_string()).unwrap();
    assert_eq!(f[0].verdict, Verdict::Differs);
    assert!(
        f[0].details
            .iter()
            .any(|d| d.starts_with("entry (3, 1): text 0, derived")),
        "{:?}",
        f[0].details
    );
    let all = audit().unwrap();
    for eq in ["(9.15)", "(9.16)", "§9 (contributions), §9.2.2 (A4)"] {
        let x = all.iter().find(|x| x.equation == eq).unwrap();
        assert_ne!(x.verdict, Verdict::NotCheckable, "{eq}: {:?}", x.details);
    }
}

/// §7.4.1: the built-in printed B agrees; one changed entry is reported there;
/// a printed A with a surplus column is reported by its shape.
#[test]
fn numeric_state_claims_are_checked_entry_by_entry() {
    let claims = builtin_claims();
    let ns = claims["numeric_states"].as_array().unwrap();
    let b = ns
        .iter()
        .find(|c| c["matrix_name"] == "B" && c["radians"] == "0")
        .unwrap()
        .clone();
    let mut bad = b.clone();
    bad["matrix"][13][0] = json!("2");
    let f = audit_claims(&json!({ "numeric_states": [b, bad] }).to_string()).unwrap();
    assert!(f[0].agrees(), "{:?}", f[0]);
    assert_eq!(f[1].details, ["entry (14, 1): printed 2, derived 1.0000"]);
    let all = audit().unwrap();
    let a = all
        .iter()
        .find(|x| x.equation == "§7.4.1 before (7.64)")
        .unwrap();
    let cols = ns
        .iter()
        .find(|c| c["equation"] == "§7.4.1 before (7.64)")
        .unwrap()["matrix"][0]
        .as_array()
        .unwrap()
        .len();
    assert_eq!(a.verdict == Verdict::Differs, cols != 14);
}

/// (7.26) with B_t moved to the Δu̇_1 column is caught; a pending claim is
/// reported as not checkable with its reason.
#[test]
fn layout_claims_can_fail_and_pending_claims_stay_open() {
    let claims = builtin_claims();
    let good = claims["layouts"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["matrix_name"] == "A")
        .unwrap()
        .clone();
    let mut bad = good.clone();
    bad["blocks"][1][4] = json!("0");
    bad["blocks"][1][5] = json!("B_t");
    let pending = json!({ "equation": "(X)", "what": "x", "reason": "needs a kind" });
    let f =
        audit_claims(&json!({ "layouts": [good, bad], "pending": [pending] }).to_string()).unwrap();
    assert!(f[0].agrees(), "{:?}", f[0]);
    assert_eq!(f[1].verdict, Verdict::Differs);
    assert!(
        f[1].details
            .iter()
            .all(|d| d.starts_with("entry (") && (d.contains(", 13):") || d.contains(", 14):"))),
        "{:?}",
        f[1].details
    );
    assert_eq!(f[2].verdict, Verdict::NotCheckable);
    assert_eq!(f[2].details, ["not checkable yet: needs a kind"]);
}

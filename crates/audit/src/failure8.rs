//! The Ch. 8 claims about the adaptive failure compensation of the hexarotor,
//! decided exactly in Q(√2, √3) on the derived C_a (d = c_m = 1) with the
//! minimum-norm Λ_i of every compensable pattern:
//!
//! - `chi_regressors`: (8.49) with (8.13) is meant to single out the failed
//!   pattern; its regressor is C_aΛ_i, which is I for every i.
//! - `lyapunov`: (8.52)–(8.54) claim V̇ = −εᵀε/m² ≤ 0 along (8.48)–(8.50) for
//!   every state. V̇·m² is evaluated from the laws at an explicit state
//!   (γ's = 1; the χ weight c as printed, c = tr(I − σ), and c = 1): with
//!   g = Θ*ᵀη free (K_r* is invertible), a = Λ_0·g, Υ̃ζ = −a (ζ = 1),
//!   ξ = 1 and λ̃ = v, ε = C_a·v with v = −½·Λ_0·C_a[(c − 1)I + σ]·a.
//! - `error_model`: (8.46) printed with Λ_iλ̃_i, i = 0…N, and (8.49) with
//!   λ̇_i: λ has one entry per rotor, fewer than the patterns; ε computed from
//!   its definitions (8.40), (8.41), (8.43) at an explicit state equals (8.46)
//!   with χ̃_i in place of λ̃_i and λ* = I − σ.
//! - `patterns`: patterns the chapter uses (its simulation) must be compensable.

use crate::finding::{Finding, Verdict, str_of};
use rotorproof_airframe::{Airframe, builtin};
use rotorproof_failures::{Pattern, allocation, analyze};
use rotorproof_field::{Field, OrderedField, Q, Q23};
use rotorproof_matrix::Matrix;
use serde_json::Value;

type M = Matrix<Q23>;

struct Hexa {
    ca: M,
    patterns: Vec<Pattern>,
    lambdas: Vec<M>,
}

fn hexa(c: &Value) -> Result<(Airframe, Hexa), String> {
    let a = builtin(&str_of(c, "frame")?, &str_of(c, "arrangement")?).map_err(|e| e.to_string())?;
    let ca = a
        .normalized_effectiveness()
        .ok_or("claims: regular airframe")?;
    let k = c["max_failures"].as_u64().unwrap_or(2) as usize;
    let analysis = analyze(&a, k).map_err(|e| e.to_string())?;
    let patterns: Vec<Pattern> = analysis.compensable().map(|v| v.pattern).collect();
    let lambdas = patterns
        .iter()
        .map(|p| allocation(&ca, *p).ok_or("compensable pattern without Λ"))
        .collect::<Result<_, _>>()?;
    Ok((
        a,
        Hexa {
            ca,
            patterns,
            lambdas,
        },
    ))
}

fn mul(a: &M, b: &M) -> M {
    a * b
}

fn sigma(n: usize, p: Pattern) -> M {
    M::diag(
        (0..n)
            .map(|j| {
                if p.0 >> j & 1 == 1 {
                    Q23::one()
                } else {
                    Q23::zero()
                }
            })
            .collect(),
    )
}

fn col(v: Vec<Q23>) -> M {
    M::column(v)
}

fn dot(a: &M, b: &M) -> Q23 {
    (0..a.rows())
        .map(|i| a[(i, 0)].clone() * b[(i, 0)].clone())
        .fold(Q23::zero(), |s, x| s + x)
}

fn elementwise(a: &M, b: &M) -> M {
    col((0..a.rows())
        .map(|i| a[(i, 0)].clone() * b[(i, 0)].clone())
        .collect())
}

/// (8.49)'s regressors C_aΛ_i: all equal means the law cannot tell the patterns apart.
fn chi_regressors(h: &Hexa) -> Vec<String> {
    let id = M::identity(h.ca.rows());
    let all_identity = h.lambdas.iter().all(|l| mul(&h.ca, l) == id);
    if all_identity {
        vec![format!(
            "C_aΛ_i = I for all {} compensable patterns (Λ_i vanishes on its failed rotors): every χ_i gets the same update",
            h.patterns.len()
        )]
    } else {
        vec![]
    }
}

/// V̇·m² along (8.48)–(8.50) at the state of the module doc, for pattern σ and χ weight c.
fn v_dot(h: &Hexa, p: Pattern, c: &Q23, g: &M) -> (Q23, Q23) {
    let nr = h.ca.cols();
    let s = sigma(nr, p);
    let keep = M::identity(nr) - s.clone();
    let l0 = &h.lambdas[h.patterns.iter().position(|p| p.0 == 0).unwrap_or(0)];
    let a = mul(l0, g);
    let k = mul(
        &h.ca,
        &(M::identity(nr).scale(&(c.clone() - Q23::one())) + s),
    );
    let v = mul(l0, &mul(&k, &a)).scale(&Q23::from(Q::new(-1, 2)));
    let xi = col(vec![Q23::one(); nr]);
    let lt = v.clone();
    let ups = a.scale(&-Q23::one()); // Υ̃ (NR × 1), ζ = 1
    let zeta = Q23::one();
    // ε of (8.46) with λ* = I − σ: C_a λ̃ ξ + C_a (I − σ)[a + Υ̃ζ]
    let eps = mul(&h.ca, &elementwise(&lt, &xi))
        + mul(&h.ca, &mul(&keep, &(a.clone() + ups.scale(&zeta))));
    let cte = mul(&h.ca.transpose(), &eps);
    // (8.48): λ̇_j = −(C_ajᵀε)ξ_j; (8.49): χ̇_i = −(Λ_i g)ᵀC_aᵀε (only χ̃_0 = 1 ≠ 0);
    // (8.50): Υ̇ = −C_aᵀεζᵀ, d/dt ½tr(Υ̃ᵀ(I − σ)Υ̃) = tr(Υ̃ᵀ(I − σ)Υ̇).
    let lam = -dot(&lt, &elementwise(&cte, &xi));
    let chi = -(c.clone() * dot(&a, &cte));
    let up = -(dot(&ups, &mul(&keep, &cte)) * zeta);
    (lam + chi + up, -dot(&eps, &eps))
}

fn lyapunov(h: &Hexa) -> Vec<String> {
    let nr = h.ca.cols();
    let mut d = Vec::new();
    for p in &h.patterns {
        let printed_c = Q23::from((nr - p.len()) as i64);
        for (name, c) in [
            ("c = tr(I − σ) as printed", printed_c),
            ("c = 1", Q23::one()),
        ] {
            // g: the first unit vector for which the witness is nonzero.
            let best = (0..h.ca.rows())
                .map(|j| {
                    col((0..h.ca.rows())
                        .map(|i| if i == j { Q23::one() } else { Q23::zero() })
                        .collect())
                })
                .map(|g| v_dot(h, *p, &c, &g))
                .find(|(vd, _)| vd.is_positive());
            if let Some((vd, ee)) = best {
                d.push(format!(
                    "{p}, {name}: V̇·m² = {:.4} > 0 at an explicit state, where (8.54) says {:.4}",
                    vd.to_f64(),
                    ee.to_f64()
                ));
            }
        }
    }
    d
}

/// ε from the definitions vs (8.46) with χ̃_i, for every pattern (one state each).
fn error_model(h: &Hexa) -> Vec<String> {
    let (nr, m) = (h.ca.cols(), h.ca.rows());
    let n_pat = h.patterns.len();
    let mut d = Vec::new();
    if n_pat > nr {
        d.push(format!(
            "(8.46) sums Λ_iλ̃_i over i = 0…{} and (8.49) is written λ̇_i, but λ = diag(λ_1…λ_{nr}): they are χ̃_i, χ̇_i",
            n_pat - 1
        ));
    }
    let typo = d.len();
    let q = |n: i64, k: i64| Q23::from(Q::new(n, k));
    for (pi, p) in h.patterns.iter().enumerate() {
        let keep = M::identity(nr) - sigma(nr, *p);
        let g = col((0..m).map(|i| q(i as i64 + 1, 3)).collect());
        let chi_t: Vec<Q23> = (0..n_pat).map(|i| q((i as i64 % 3) - 1, 2)).collect();
        let chi: Vec<Q23> = chi_t
            .iter()
            .enumerate()
            .map(|(i, x)| x.clone() + if i == pi { Q23::one() } else { Q23::zero() })
            .collect();
        let sum = |w: &[Q23]| {
            w.iter()
                .zip(&h.lambdas)
                .fold(M::zeros(nr, 1), |s, (x, l)| s + mul(l, &g).scale(x))
        };
        let ups_star = col((0..nr).map(|j| q(j as i64 - 2, 5)).collect());
        let ups_t = col((0..nr).map(|j| q(3 - j as i64, 7)).collect());
        let hv = col((0..nr).map(|j| q(2 * j as i64 + 1, 4)).collect());
        let lambda_t = col((0..nr).map(|j| q(j as i64 % 2 + 1, 9)).collect());
        let chi_star: Vec<Q23> = (0..n_pat)
            .map(|i| if i == pi { Q23::one() } else { Q23::zero() })
            .collect();
        // ē = C_a(I − σ)(h[v] − h[v*]); ξ = Σχ_iΛ_ig + Υζ − h[v] (ζ = 1); ε = ē + C_aλξ
        let e_bar = mul(
            &h.ca,
            &mul(&keep, &(hv.clone() - (sum(&chi_star) + ups_star.clone()))),
        );
        let xi = sum(&chi) + ups_star.clone() + ups_t.clone() - hv;
        let lambda = mul(&keep, &col(vec![Q23::one(); nr])) + lambda_t.clone();
        let eps_def = e_bar + mul(&h.ca, &elementwise(&lambda, &xi));
        let eps_846 = mul(&h.ca, &elementwise(&lambda_t, &xi))
            + mul(&h.ca, &mul(&keep, &(sum(&chi_t) + ups_t)));
        if eps_def != eps_846 {
            d.push(format!(
                "{p}: ε from (8.40), (8.41), (8.43) is not (8.46) with χ̃_i, λ* = I − σ"
            ));
        }
    }
    if d.len() == typo && typo > 0 {
        d.push(format!("with χ̃_i and λ* = I − σ, (8.46) follows exactly from (8.40), (8.41), (8.43) ({n_pat} patterns)"));
    }
    d
}

fn patterns(c: &Value, a: &Airframe) -> Result<Vec<String>, String> {
    let analysis = analyze(a, 3).map_err(|e| e.to_string())?;
    let mut d = Vec::new();
    for s in c["patterns"].as_array().into_iter().flatten() {
        let set = crate::finding::rotors(s);
        let p = Pattern::from_failed(&set);
        let ok = analysis
            .verdicts
            .iter()
            .any(|v| v.pattern == p && v.compensable);
        if !ok {
            d.push(format!(
                "{p} is used as a compensable failure; it is not compensable for {}",
                a.name
            ));
        }
    }
    Ok(d)
}

/// §9's signs: the minors of K_p·C_a(I − σ)·C_d, proved over the prover's
/// failure families (hover, and θ_o over the claim's closed degree range
/// along x_E: the box needs bounds away from the pole at ±90°), one pattern for
/// every compensable σ. A minor the box (√2, √3 enclosed) does not decide is
/// "not checkable", never a disagreement.
fn signs_with_distributor(
    a: &Airframe,
    k: usize,
    deg: (Q, Q),
) -> Result<(Vec<String>, bool), String> {
    use rotorproof_families::failure::failure_families;
    use rotorproof_proof::{Limits, prove_pattern};
    let fams = failure_families(a, k, (deg.0, false, deg.1, false)).map_err(|e| e.to_string())?;
    let (mut seen, mut open) = (
        std::collections::BTreeMap::<String, Vec<String>>::new(),
        false,
    );
    for f in &fams {
        let proof =
            prove_pattern(&f.minors, &f.vars, &Limits::default()).map_err(|e| e.to_string())?;
        let failed = Pattern::from_failed(f.failed.as_deref().unwrap_or(&[])).to_string();
        match proof.pattern() {
            Some(p) => seen
                .entry(p)
                .or_default()
                .push(format!("{} {failed}", f.name)),
            None => open = true,
        }
    }
    let lines = seen
        .iter()
        .map(|(p, at)| {
            format!(
                "{p} at {} of {} families: {}",
                at.len(),
                fams.len(),
                at.join(", ")
            )
        })
        .collect();
    Ok((
        if seen.len() > 1 { lines } else { vec![] },
        open || seen.is_empty(),
    ))
}

/// (9.15)–(9.16): the printed ξ_m is that of G_0 (symbolic derivation), and it
/// is also that of G_0·M_σ, M_σ = C_a(I − σ)C_d, for every compensable σ: each
/// M_σ is nonsingular (exact determinant), which makes lim ξ_m·G_0·M_σ =
/// K_p·M_σ nonsingular, so ξ_m is G_0·M_σ's interactor (it is unique);
/// confirmed by computing that interactor over Q(√2, √3) for the airframe at
/// one exact angle (t = 1/7).
fn xi_with_distributor(c: &Value, a: &Airframe, h: &Hexa) -> Result<Vec<String>, String> {
    use crate::interactors::{Setup, compare_matrix, derive, model_of, sym, text_matrix, xi_in_s};
    use rotorproof_design::{airframe_model, default_shift, symbolic_plant};
    use rotorproof_dynamics::Angle;
    use rotorproof_interactor::left_interactor_with_shift;
    let name = str_of(c, "condition")?;
    let (cond, angles) = crate::interactors::condition(&name, &|x| sym(x))?;
    let x = derive(&Setup {
        model: model_of("under")?,
        cond,
        angles: angles.clone(),
        compensated: false,
    })?;
    let mut d = compare_matrix(&text_matrix(c, "matrix", &angles)?, &xi_in_s(&x), &angles);
    let cd = allocation(&h.ca, Pattern(0)).ok_or("C_a has full rank")?;
    let at = Angle::from_half_tan(Q::new(1, 7));
    let (cond, _) = crate::interactors::condition(&name, &|_| Ok(at.clone()))?;
    let plant = symbolic_plant(&airframe_model(a).map_err(|e| e.to_string())?, &cond)
        .map_err(|e| e.to_string())?;
    let lift = |m: &Matrix<rotorproof_dynamics::RatFunc>| -> Result<M, String> {
        let v: Option<Vec<Q23>> = m
            .as_slice()
            .iter()
            .map(|r| r.as_constant().map(Q23::from))
            .collect();
        M::from_row_major(m.rows(), m.cols(), v.ok_or("a numeric plant")?)
            .map_err(|e| e.to_string())
    };
    let (pa, pb, pc) = (lift(plant.a())?, lift(plant.b())?, lift(plant.c())?);
    let own =
        left_interactor_with_shift(&pa, &pb, &pc, &default_shift()).map_err(|e| e.to_string())?;
    for p in &h.patterns {
        let m = mul(&rotorproof_failures::masked_effectiveness(&h.ca, *p), &cd);
        if m.determinant().is_zero() {
            d.push(format!("{p}: C_a(I − σ)C_d is singular"));
            continue;
        }
        let through = left_interactor_with_shift(&pa, &mul(&pb, &m), &pc, &default_shift())
            .map_err(|e| e.to_string())?;
        if through.xi != own.xi {
            d.push(format!(
                "{p}: the interactor of G_0·C_a(I − σ)C_d differs at t = 1/7"
            ));
        }
    }
    Ok(d)
}

/// One claim of the `failure_compensation` list.
pub(crate) fn failure_claim(c: &Value) -> Result<Finding, String> {
    let (a, h) = hexa(c)?;
    let (d, ok) = match str_of(c, "claim")?.as_str() {
        "chi_regressors" => (
            chi_regressors(&h),
            "the regressors C_aΛ_i differ between patterns",
        ),
        "lyapunov" => (lyapunov(&h), "V̇ ≤ 0 at every exhibited state"),
        "error_model" => (
            error_model(&h),
            "(8.46) is well formed and follows from its definitions",
        ),
        "patterns" => (patterns(c, &a)?, "every pattern used is compensable"),
        "xi_with_distributor" => (
            xi_with_distributor(c, &a, &h)?,
            "ξ_m of G_0 (symbolic), and of G_0·C_a(I − σ)C_d for every compensable σ (det ≠ 0; confirmed at t = 1/7)",
        ),
        "signs_with_distributor" => {
            let k = c["max_failures"].as_u64().unwrap_or(2) as usize;
            let r: Vec<Q> = c["theta_deg"]
                .as_array()
                .into_iter()
                .flatten()
                .filter_map(Value::as_str)
                .filter_map(|x| Q::parse(x).ok())
                .collect();
            let [lo, hi] = &r[..] else {
                return Err("claims: 'theta_deg' is [lo, hi] in degrees".into());
            };
            let (d, open) = signs_with_distributor(&a, k, (lo.clone(), hi.clone()))?;
            if open && d.is_empty() {
                let details = vec![
                    "not checkable yet: the prover left a minor undecided on the √2, √3 box"
                        .to_string(),
                ];
                return Finding::of(c, Verdict::NotCheckable, details);
            }
            (
                d,
                "one sign pattern for every compensable pattern, hover and θ_o ∈ theta_deg along x_E (prover)",
            )
        }
        other => return Err(format!("claims: unknown failure claim '{other}'")),
    };
    let verdict = if d.is_empty() {
        Verdict::Agrees
    } else {
        Verdict::Differs
    };
    let details = if d.is_empty() {
        vec![format!("agrees: {ok}")]
    } else {
        d
    };
    Finding::of(c, verdict, details)
}

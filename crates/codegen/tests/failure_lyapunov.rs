//! Audit of the stability proof of Ch. 8 (Lemma 9), on the hexa NNPPNP design at
//! hover: C_a, the Λ_i of every compensable pattern and Θ* = [K_x*ᵀ, K_r*]ᵀ from the
//! exact design, rounded; every other quantity random.
//!
//! Derived here (and checked in `error_model_is_8_46_with_lambda_star_i_minus_sigma`):
//! with the definitions (8.40)–(8.45) and constant true parameters, the estimation
//! error is (8.46) with λ* = I − σ (the text's "Λ_i λ̃_i" in (8.46) is Λ_i χ̃_i):
//!
//! ```text
//! ε = C_a λ̃ ξ + C_a (I − σ) [Σ_i χ̃_i Λ_i Θ*ᵀ η + Υ̃ ζ],   λ̃ = λ − (I − σ).
//! ```
//!
//! Along the laws (8.48)–(8.50), the function (8.52) with weight c on its χ term,
//! and a = Σ_i χ̃_i Λ_i Θ*ᵀ η ∈ R^NR, has
//!
//! ```text
//! V  = ½ (Σ_j λ̃_j²/γ_λj + c Σ_i χ̃_i²/γ_χi + tr[Υ̃ᵀ (I − σ) Υ̃])
//! V̇ = −εᵀ C_a λ̃ ξ/m² − c εᵀ C_a a/m² − εᵀ C_a (I − σ) Υ̃ ζ/m²
//!    = −εᵀε/m² − εᵀ C_a [(c − 1) I + σ] a/m²,
//! ```
//!
//! because (8.49) has the regressor C_a Λ_i where (8.46) has C_a (I − σ) Λ_i.
//! (8.52) as printed has c = tr(I − σ) (the scalar χ̃_i² times the matrix I − σ inside
//! the trace). So V̇ = −εᵀε/m² (8.54) holds for all states iff C_a[(c − 1)I + σ] = 0,
//! i.e. iff σ = 0 and c = 1: with weight 1/γ_χi, and only without failure. For
//! σ ≠ 0 no scalar c works (C_a σ ≠ (1 − c) C_a: rank C_a σ ≤ #failed < 4 = rank C_a
//! unless c = 1, and C_a σ ≠ 0 since no column of C_a is zero). Moreover C_a Λ_i = I
//! for every i (Λ_i vanishes on its failed rotors), so the χ regressor C_a Λ_i Θ*ᵀ η
//! of (8.49) is Θ*ᵀ η for every i: all χ_i receive the same update.

use rotorproof_airframe::parse_model;
use rotorproof_codegen::mrac_design;
use rotorproof_failures::{Pattern, allocation, analyze, default_max_failures};
use rotorproof_field::OrderedField;

const MODEL: &str = "models/hexa-nnppnp.json";

struct Design {
    ca: Vec<Vec<f64>>,           // M × NR
    lambdas: Vec<Vec<Vec<f64>>>, // per pattern, NR × M
    patterns: Vec<Pattern>,
    theta_t: Vec<Vec<f64>>, // M × P
}

fn design() -> Design {
    let text = std::fs::read_to_string(format!("{}/../../{MODEL}", env!("CARGO_MANIFEST_DIR")))
        .expect("model");
    let a = parse_model(&text).expect("model parses");
    let d = mrac_design(&a, "hover").expect("hover design");
    let ca = a.effectiveness();
    let analysis = analyze(&a, default_max_failures(&a)).expect("analysis");
    let patterns: Vec<Pattern> = analysis.compensable().map(|v| v.pattern).collect();
    let lambdas = patterns
        .iter()
        .map(|p| {
            let l = allocation(&ca, *p).expect("compensable");
            (0..l.rows())
                .map(|i| (0..l.cols()).map(|j| l[(i, j)].to_f64()).collect())
                .collect()
        })
        .collect();
    let (n, m) = (d.states(), d.outputs());
    let theta_t = (0..m)
        .map(|i| {
            (0..n + m)
                .map(|j| {
                    if j < n {
                        d.kx_t[(i, j)].to_f64()
                    } else {
                        d.kr[(i, j - n)].to_f64()
                    }
                })
                .collect()
        })
        .collect();
    Design {
        ca: (0..ca.rows())
            .map(|i| (0..ca.cols()).map(|j| ca[(i, j)].to_f64()).collect())
            .collect(),
        lambdas,
        patterns,
        theta_t,
    }
}

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
    fn vec(&mut self, n: usize, scale: f64) -> Vec<f64> {
        (0..n).map(|_| scale * self.unit()).collect()
    }
}

fn mv(a: &[Vec<f64>], v: &[f64]) -> Vec<f64> {
    a.iter()
        .map(|r| r.iter().zip(v).map(|(x, y)| x * y).sum())
        .collect()
}
fn mtv(a: &[Vec<f64>], v: &[f64]) -> Vec<f64> {
    (0..a[0].len())
        .map(|j| a.iter().zip(v).map(|(r, x)| r[j] * x).sum())
        .collect()
}
fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
fn addv(a: &[f64], b: &[f64]) -> Vec<f64> {
    a.iter().zip(b).map(|(x, y)| x + y).collect()
}

/// One state of the error system: parameter errors and filtered signals.
struct State {
    lt: Vec<f64>,      // λ̃ (NR)
    ct: Vec<f64>,      // χ̃ (NPAT)
    ut: Vec<Vec<f64>>, // Υ̃ (NR × Q)
    xi: Vec<f64>,      // ξ (NR)
    eta: Vec<f64>,     // η (P)
    zeta: Vec<f64>,    // ζ (Q)
}

const Q: usize = 3;

fn random_state(d: &Design, rng: &mut Rng, scale: [f64; 3]) -> State {
    let (nr, p) = (d.ca[0].len(), d.theta_t[0].len());
    State {
        lt: rng.vec(nr, scale[0]),
        ct: rng.vec(d.patterns.len(), scale[1]),
        ut: (0..nr).map(|_| rng.vec(Q, scale[2])).collect(),
        xi: rng.vec(nr, 1.0),
        eta: rng.vec(p, 1.0),
        zeta: rng.vec(Q, 1.0),
    }
}

/// a = Σ_i χ̃_i Λ_i Θ*ᵀ η (NR).
fn alloc(d: &Design, ct: &[f64], eta: &[f64]) -> Vec<f64> {
    let te = mv(&d.theta_t, eta);
    let mut a = vec![0.0; d.ca[0].len()];
    for (c, l) in ct.iter().zip(&d.lambdas) {
        for (o, v) in a.iter_mut().zip(mv(l, &te)) {
            *o += c * v;
        }
    }
    a
}

/// ε of (8.46) for failure mask `failed`, and m².
fn epsilon(d: &Design, s: &State, failed: &[bool]) -> (Vec<f64>, f64) {
    let keep = |v: &[f64]| -> Vec<f64> {
        v.iter()
            .zip(failed)
            .map(|(x, f)| if *f { 0.0 } else { *x })
            .collect()
    };
    let lxi: Vec<f64> = s.lt.iter().zip(&s.xi).map(|(l, x)| l * x).collect();
    let inner = addv(&alloc(d, &s.ct, &s.eta), &mv(&s.ut, &s.zeta));
    let eps = addv(&mv(&d.ca, &lxi), &mv(&d.ca, &keep(&inner)));
    let m2 = 1.0 + dot(&s.xi, &s.xi) + dot(&s.eta, &s.eta) + dot(&s.zeta, &s.zeta);
    (eps, m2)
}

/// V̇ of (8.52) with χ weight c (γ's all 1: (8.50) has none) along (8.48)–(8.50).
fn v_dot(d: &Design, s: &State, failed: &[bool], c: f64) -> (f64, f64) {
    let (eps, m2) = epsilon(d, s, failed);
    let cte = mtv(&d.ca, &eps); // C_aᵀ ε
    let te = mv(&d.theta_t, &s.eta);
    // (8.48): λ̇_j = −(C_aᵀε)_j ξ_j / m²
    let lam: f64 =
        s.lt.iter()
            .zip(cte.iter().zip(&s.xi))
            .map(|(l, (c, x))| -l * c * x / m2)
            .sum();
    // (8.49) with χ̇_i: −ηᵀΘ*Λ_iᵀC_aᵀε / m²
    let chi: f64 =
        s.ct.iter()
            .zip(&d.lambdas)
            .map(|(ct, l)| -ct * dot(&mv(l, &te), &cte) / m2)
            .sum();
    // (8.50): Υ̇ = −C_aᵀ ε ζᵀ / m²; d/dt ½ tr(Υ̃ᵀ(I − σ)Υ̃) = tr(Υ̃ᵀ(I − σ)Υ̇)
    let ups: f64 = (0..s.ut.len())
        .filter(|&j| !failed[j])
        .map(|j| {
            (0..Q)
                .map(|k| -s.ut[j][k] * cte[j] * s.zeta[k] / m2)
                .sum::<f64>()
        })
        .sum();
    (lam + c * chi + ups, dot(&eps, &eps) / m2)
}

fn mask(d: &Design, p: Pattern) -> Vec<bool> {
    (0..d.ca[0].len()).map(|j| p.0 >> j & 1 == 1).collect()
}

/// ε from its definition (8.41) with ē of (8.40) and ξ of (8.43), for an arbitrary
/// filtered input h[v] (the filter commutes with constant true parameters), equals
/// (8.46) with λ* = I − σ; with λ* = I it does not (unless σ = 0).
#[test]
fn error_model_is_8_46_with_lambda_star_i_minus_sigma() {
    let d = design();
    let mut rng = Rng(0x8_46);
    let nr = d.ca[0].len();
    for (pi, p) in d.patterns.iter().enumerate() {
        let failed = mask(&d, *p);
        let keep = |v: &[f64]| -> Vec<f64> {
            v.iter()
                .zip(&failed)
                .map(|(x, f)| if *f { 0.0 } else { *x })
                .collect()
        };
        for _ in 0..50 {
            let s = random_state(&d, &mut rng, [1.0, 1.0, 1.0]);
            let mut chi_star = vec![0.0; d.patterns.len()];
            chi_star[pi] = 1.0;
            let chi: Vec<f64> = addv(&chi_star, &s.ct);
            let ups_star: Vec<Vec<f64>> = (0..nr).map(|_| rng.vec(Q, 1.0)).collect();
            let ups: Vec<Vec<f64>> = ups_star
                .iter()
                .zip(&s.ut)
                .map(|(a, b)| addv(a, b))
                .collect();
            let lambda_star: Vec<f64> = failed.iter().map(|f| if *f { 0.0 } else { 1.0 }).collect();
            let lambda = addv(&lambda_star, &s.lt);
            let hv = rng.vec(nr, 5.0);
            // ē = C_a(I − σ)(h[v] − h[v*]), h[v*] = Σ χ*_i Λ_i Θ*ᵀη + Υ*ζ
            let hv_star = addv(&alloc(&d, &chi_star, &s.eta), &mv(&ups_star, &s.zeta));
            let diff: Vec<f64> = hv.iter().zip(&hv_star).map(|(a, b)| a - b).collect();
            let e_bar = mv(&d.ca, &keep(&diff));
            // ξ = Σ χ_i Λ_i Θ*ᵀη + Υζ − h[v]
            let xi: Vec<f64> = addv(&alloc(&d, &chi, &s.eta), &mv(&ups, &s.zeta))
                .iter()
                .zip(&hv)
                .map(|(a, b)| a - b)
                .collect();
            let lxi: Vec<f64> = lambda.iter().zip(&xi).map(|(l, x)| l * x).collect();
            let eps_def = addv(&e_bar, &mv(&d.ca, &lxi));
            let st = State {
                xi: xi.clone(),
                ..s
            };
            let (eps_46, _) = epsilon(&d, &st, &failed);
            let err = eps_def
                .iter()
                .zip(&eps_46)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            let size = eps_def.iter().fold(1.0f64, |a, v| a.max(v.abs()));
            assert!(err < 1e-9 * size, "pattern {p}: (8.46) off by {err}");
            // λ* = I instead: ε_def − (8.46 with λ̃ = λ − I) = C_a σ ξ ≠ 0 when σ ≠ 0
            let wrong: Vec<f64> = lambda.iter().map(|l| l - 1.0).collect();
            let st2 = State { lt: wrong, ..st };
            let (eps_wrong, _) = epsilon(&d, &st2, &failed);
            let off = eps_def
                .iter()
                .zip(&eps_wrong)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            if p.is_empty() {
                assert!(off < 1e-9 * size);
            } else {
                assert!(off > 1e-6, "pattern {p}: lambda* = I would fit too");
            }
        }
    }
}

/// C_a Λ_i = I for every compensable pattern: (8.49)'s regressor does not depend on i.
#[test]
fn every_chi_has_the_same_regressor() {
    let d = design();
    for (l, p) in d.lambdas.iter().zip(&d.patterns) {
        for i in 0..4 {
            for k in 0..4 {
                let s: f64 = (0..l.len()).map(|j| d.ca[i][j] * l[j][k]).sum();
                assert!(
                    (s - if i == k { 1.0 } else { 0.0 }).abs() < 1e-12,
                    "pattern {p}"
                );
            }
        }
    }
}

/// (i) σ = 0 and χ weight 1/γ_χ (c = 1): V̇ = −εᵀε/m² ≤ 0 to 1e-9 for random states.
/// The printed weight tr(I − σ)/γ_χ = 6/γ_χ does not give (8.54) even at σ = 0.
#[test]
fn without_failure_and_unit_weight_v_dot_is_minus_eps_squared() {
    let d = design();
    let none = vec![false; d.ca[0].len()];
    let mut rng = Rng(0x8_54);
    let mut printed_weight_worst: f64 = 0.0;
    for _ in 0..2000 {
        let s = random_state(&d, &mut rng, [1.0, 1.0, 1.0]);
        let (vd, e2) = v_dot(&d, &s, &none, 1.0);
        assert!(
            (vd + e2).abs() <= 1e-9 * (1.0 + e2),
            "V' = {vd}, -eps'eps/m2 = {}",
            -e2
        );
        assert!(vd <= 1e-9 * (1.0 + e2));
        let (vd6, _) = v_dot(&d, &s, &none, 6.0);
        printed_weight_worst = printed_weight_worst.max((vd6 + e2).abs() / (1.0 + e2));
    }
    assert!(
        printed_weight_worst > 1e-3,
        "tr(I) = 6 as weight should break (8.54): {printed_weight_worst}"
    );
}

/// With σ = 0 and the printed weight c = tr(I) = 6, V̇ can even be positive: take
/// Υ̃ = 0 and C_a λ̃ ξ = −(1 + 1/2)·b with b = Σ χ̃_i Θ*ᵀ η, so ε = −b/2 and
/// V̇ = −|ε|²/m² − 5 εᵀb/m² = (−1/4 + 5/2)|b|²/m² > 0.
#[test]
fn printed_weight_fails_even_without_failure() {
    let d = design();
    let none = vec![false; d.ca[0].len()];
    let mut rng = Rng(3);
    let mut s = random_state(&d, &mut rng, [0.0, 1.0, 0.0]);
    let b = wrench_of_allocation(&d, &s);
    // choose ξ and λ̃ with C_a(λ̃ ∘ ξ) = −1.5 b: λ̃ = 1, ξ = −1.5 Λ_0 b (C_a Λ_0 = I)
    s.lt = vec![1.0; s.lt.len()];
    s.xi = mv(&d.lambdas[0], &b).iter().map(|v| -1.5 * v).collect();
    let (vd, e2) = v_dot(&d, &s, &none, 6.0);
    eprintln!("sigma = 0, printed weight 6: V' = {vd:.6e} with eps'eps/m2 = {e2:.6e}");
    assert!(vd > 0.0, "V' = {vd}");
    let (vd1, e21) = v_dot(&d, &s, &none, 1.0);
    assert!((vd1 + e21).abs() < 1e-9 * (1.0 + e21));
}

/// b = C_a a = Σ χ̃_i Θ*ᵀ η (C_a Λ_i = I).
fn wrench_of_allocation(d: &Design, s: &State) -> Vec<f64> {
    mv(&d.ca, &alloc(d, &s.ct, &s.eta))
}

/// (ii) σ ≠ 0: a measured state where V̇ of (8.52) is positive, with the printed weight
/// tr(I − σ) and with the unit weight, for every one- and two-rotor pattern; and the
/// identity V̇ = −εᵀε/m² − εᵀ C_a[(c − 1)I + σ] a/m² holds on every random state.
#[test]
fn with_a_failure_v_dot_can_be_positive() {
    let d = design();
    let mut rng = Rng(0xbad);
    for p in d.patterns.iter().filter(|p| !p.is_empty()) {
        let failed = mask(&d, *p);
        let working = failed.iter().filter(|f| !**f).count() as f64;
        let mut best = [f64::NEG_INFINITY; 2];
        for _ in 0..4000 {
            let s = random_state(&d, &mut rng, [0.0, 1.0, 0.0]);
            for (w, c) in [working, 1.0].into_iter().enumerate() {
                let (vd, e2) = v_dot(&d, &s, &failed, c);
                // the identity
                let (eps, m2) = epsilon(&d, &s, &failed);
                let a = alloc(&d, &s.ct, &s.eta);
                let ga: Vec<f64> = a
                    .iter()
                    .zip(&failed)
                    .map(|(x, f)| (c - 1.0) * x + if *f { *x } else { 0.0 })
                    .collect();
                let pred = -e2 - dot(&eps, &mv(&d.ca, &ga)) / m2;
                assert!(
                    (vd - pred).abs() <= 1e-9 * (1.0 + vd.abs()),
                    "pattern {p}: identity {vd} vs {pred}"
                );
                best[w] = best[w].max(vd / (1.0 + e2));
            }
        }
        eprintln!(
            "pattern {p}: max V'/(1 + eps'eps/m2) over 4000 states: weight tr(I - sigma) = {working}: {:.4e}, weight 1: {:.4e}",
            best[0], best[1]
        );
        assert!(
            best[0] > 0.0 && best[1] > 0.0,
            "pattern {p}: no positive V' found: {best:?}"
        );
    }
}

//! The exact design of the `failure` scheme (Ch. 8): the MRAC matching gains of the
//! wrench plant, the effectiveness C_a, and one allocation Λ_i per compensable
//! pattern with C_a(I − σ_i)Λ_i = I (8.13), all exact before any rounding.

use crate::CodegenError;
use crate::Options;
use crate::design::MracDesign;
use rotorproof_airframe::Airframe;
use rotorproof_failures::{
    Pattern, allocation, analyze, default_max_failures, masked_effectiveness,
};
use rotorproof_field::{Q, Q23};
use rotorproof_matrix::Matrix;

/// Everything the `failure` crate bakes in, exact.
#[derive(Clone, Debug)]
pub struct FailureDesign {
    /// K_x*ᵀ, K_r* = K_p⁻¹, ξ_m, K_p and the plant (8.1) with inputs w = (F_z, T_x, T_y, T_z).
    pub mrac: MracDesign,
    /// C_a (4 × n_r), rows F_z, T_x, T_y, T_z (3.34).
    pub ca: Matrix<Q23>,
    /// The patterns σ_0 = {} (no failure), σ_1, …, σ_N in the order of the analysis.
    pub patterns: Vec<Pattern>,
    /// Λ_i (n_r × 4) with C_a(I − σ_i)Λ_i = I, the minimum-norm choice.
    pub lambdas: Vec<Matrix<Q23>>,
    /// Each rotor's thrust range from the model (`None`: no upper limit).
    pub f_min: Vec<Q>,
    pub f_max: Vec<Option<Q>>,
    /// The reference channels' rate limits ([`crate::shaping`]), with Λ_0 as distributor.
    pub rate_limit: Vec<Q23>,
}

impl FailureDesign {
    pub fn rotors(&self) -> usize {
        self.ca.cols()
    }
    /// Θ*ᵀ = [K_x*ᵀ | K_r*] (M × (N + M)), ω = [x; r] (8.31).
    pub fn theta_star_t(&self) -> Matrix<Q> {
        let (n, m) = (self.mrac.states(), self.mrac.outputs());
        Matrix::from_fn(m, n + m, |i, j| {
            if j < n {
                self.mrac.kx_t[(i, j)].clone()
            } else {
                self.mrac.kr[(i, j - n)].clone()
            }
        })
    }
    /// The rotor thrusts at trim, Λ_0 w_o: C_a Λ_0 w_o = w_o.
    pub fn trim_rotor(&self) -> Vec<Q23> {
        let w = Matrix::from_fn(self.mrac.trim_inputs.len(), 1, |i, _| {
            Q23::from(self.mrac.trim_inputs[i].clone())
        });
        let t = &self.lambdas[0] * &w;
        (0..t.rows()).map(|i| t[(i, 0)].clone()).collect()
    }
}

/// The wrench names C_a's rows stand for: the plant's inputs must be these.
const WRENCH: [&str; 4] = ["F_z", "T_x", "T_y", "T_z"];

fn show(p: &[usize]) -> String {
    format!(
        "{{{}}}",
        p.iter().map(usize::to_string).collect::<Vec<_>>().join(",")
    )
}

/// The design at `condition` for the listed patterns (rotors from 1), or every
/// compensable pattern of up to n − 4 failures when `patterns` is `None`. The
/// no-failure pattern is always σ_0 (χ_0(0) = 1); a listed pattern that is out of
/// range, repeated or not compensable is refused, naming it.
pub fn failure_design(a: &Airframe, o: &Options<'_>) -> Result<FailureDesign, CodegenError> {
    let (condition, patterns) = (o.condition, o.patterns);
    let mrac = o.mrac_design(a)?;
    if mrac.input_names.iter().map(String::as_str).ne(WRENCH) {
        return Err(CodegenError(format!(
            "condition '{condition}': the plant's inputs are ({}), the failure scheme needs the wrench (F_z, T_x, T_y, T_z) of C_a",
            mrac.input_names.join(", ")
        )));
    }
    let n = a.rotor_count();
    let ca = a.effectiveness();
    let wanted: Vec<Pattern> = match patterns {
        None => {
            let analysis = analyze(a, default_max_failures(a))
                .map_err(|e| CodegenError(format!("failures: {}", e.0)))?;
            analysis.compensable().map(|v| v.pattern).collect()
        }
        Some(list) => {
            let mut out = vec![Pattern(0)];
            for p in list {
                if let Some(bad) = p.iter().find(|&&r| r == 0 || r > n) {
                    return Err(CodegenError(format!(
                        "pattern {}: rotor {bad} does not exist ({} has rotors 1 to {n})",
                        show(p),
                        a.name
                    )));
                }
                let mut sorted = p.clone();
                sorted.sort_unstable();
                if sorted.windows(2).any(|w| w[0] == w[1]) {
                    return Err(CodegenError(format!(
                        "pattern {}: a rotor is listed twice",
                        show(p)
                    )));
                }
                let q = Pattern::from_failed(&sorted);
                if !q.is_empty() && out.contains(&q) {
                    return Err(CodegenError(format!(
                        "pattern {} is listed twice",
                        show(&sorted)
                    )));
                }
                if !q.is_empty() {
                    out.push(q);
                }
            }
            let most = out.iter().map(|p| p.len()).max().unwrap_or(0);
            let analysis =
                analyze(a, most).map_err(|e| CodegenError(format!("failures: {}", e.0)))?;
            for q in &out {
                let compensable = analysis.get(*q).is_some_and(|v| v.compensable);
                if !compensable {
                    return Err(CodegenError(format!(
                        "pattern {q} is not compensable for {}: the working rotors cannot hold the hover wrench (see `rotorproof verify`)",
                        a.name
                    )));
                }
            }
            out
        }
    };
    if wanted.first() != Some(&Pattern(0)) {
        return Err(CodegenError(format!(
            "{}: the no-failure pattern is not compensable",
            a.name
        )));
    }
    let eye = Matrix::<Q23>::identity(4);
    let mut lambdas = Vec::with_capacity(wanted.len());
    for p in &wanted {
        let l = allocation(&ca, *p)
            .ok_or_else(|| CodegenError(format!("pattern {p}: C_a(I - sigma) has rank < 4")))?;
        if &masked_effectiveness(&ca, *p) * &l != eye {
            return Err(CodegenError(format!(
                "pattern {p}: C_a(I - sigma) Lambda != I (8.13)"
            )));
        }
        lambdas.push(l);
    }
    let mut d = FailureDesign {
        mrac,
        ca,
        patterns: wanted,
        lambdas,
        f_min: a.rotors.iter().map(|r| r.f_min.clone()).collect(),
        f_max: a.rotors.iter().map(|r| r.f_max.clone()).collect(),
        rate_limit: Vec::new(),
    };
    d.rate_limit =
        crate::shaping::rate_limits(&d.mrac, &d.lambdas[0], &d.trim_rotor(), &d.f_min, &d.f_max)?;
    Ok(d)
}

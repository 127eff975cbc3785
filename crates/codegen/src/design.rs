//! The exact MRAC design at one operating condition: everything the generated
//! controller bakes in, before any rounding.

use crate::CodegenError;
use rotorproof_airframe::Airframe;
use rotorproof_design::default_shift;
use rotorproof_design::{ConditionReport, analyze_envelope};
use rotorproof_field::{Field, OrderedField, Q};
use rotorproof_interactor::{
    Interactor, Realization, StateSpace, closed_loop_matches, lds, left_interactor_with_shift,
    nominal_matching, realize_diagonal, series_with_compensator,
};
use rotorproof_matrix::Matrix;
use rotorproof_poly::RatFn;

/// The design the `mrac` crate is generated from, exact.
#[derive(Clone, Debug)]
pub struct MracDesign {
    /// The condition's name in the envelope ("hover").
    pub condition: String,
    pub input_names: Vec<String>,
    pub output_names: Vec<String>,
    /// Linearized plant (6.9): x' = A x + B u, y = C x (deviations from the trim).
    pub plant: StateSpace<Q>,
    /// The input compensator W_c(s) of (7.11), realised exactly, when the design
    /// is for G(s)·W_c(s): the controller runs it on its own command, so its
    /// states x_c are known and join the regressor, ω = [x; x_c; r; β; 1].
    pub compensator: Option<Realization<Q>>,
    /// ξ_m(s) = diag((s + a)^{k_i}) (diagonal: required), W_m = ξ_m⁻¹ (6.11).
    pub shift: Q,
    pub row_degrees: Vec<usize>,
    pub kp: Matrix<Q>,
    /// c_i of ē = diag(c_i)·ξ_m·h\[e\] (1, or a^(K − k_i) balanced; `ebar_scale`); the
    /// LDS below is of diag(c_i)·K_p, the gain of that error equation.
    pub ebar_scale: Vec<Q>,
    /// K_x*ᵀ (M × N), K_r* = K_p⁻¹, k_f* (6.12)–(6.18).
    pub kx_t: Matrix<Q>,
    pub kr: Matrix<Q>,
    pub kf: Matrix<Q>,
    /// K_p = L_s·D_s·S (7.42), γ_k = 1.
    pub ls: Matrix<Q>,
    pub ds: Vec<Q>,
    pub s: Matrix<Q>,
    /// The trim input u_o (exact) and the trim state x_o (velocity exact,
    /// attitude 2·atan(t) in radians, for the simulator): x, u of the controller
    /// are deviations from them.
    pub trim_inputs: Vec<Q>,
    pub trim_state: Vec<f64>,
}

impl MracDesign {
    pub fn states(&self) -> usize {
        self.plant.states()
    }
    /// States of W_c's realisation (0 without a compensator).
    pub fn compensator_states(&self) -> usize {
        self.compensator.as_ref().map_or(0, |r| r.a.rows())
    }
    /// States in the regressor: the plant's and the compensator's.
    pub fn regressor_states(&self) -> usize {
        self.states() + self.compensator_states()
    }
    pub fn outputs(&self) -> usize {
        self.kp.rows()
    }
    /// max_i k_i: the degree of f_h(s) = (s + a)^{k_max}, h = 1/f_h (7.47).
    pub fn kmax(&self) -> usize {
        self.row_degrees.iter().copied().max().unwrap_or(0)
    }
    /// Θ_0* = L_s⁻¹ − I (7.45): the initial estimate of the θ_i of (7.55).
    pub fn theta0(&self) -> Matrix<Q> {
        let inv = self.ls.inverse().expect("L_s is unit lower triangular");
        &inv - &Matrix::identity(self.outputs())
    }
    /// Ψ* = D_s·S: the initial estimate of Ψ of (7.57).
    pub fn psi0(&self) -> Matrix<Q> {
        &Matrix::diag(self.ds.clone()) * &self.s
    }
    /// Θᵀ(0) = [K_x*ᵀ | K_r* | K_β(0) | k_f*] (M × (N + M + nb + 1)) for
    /// ω = [x; r; β; 1] (6.20), (9.28): K_β(0) = 0, no failure is assumed known.
    pub fn theta_t0(&self, nb: usize) -> Matrix<Q> {
        let (n, m) = (self.regressor_states(), self.outputs());
        Matrix::from_fn(m, n + m + nb + 1, |i, j| match j {
            j if j < n => self.kx_t[(i, j)].clone(),
            j if j < n + m => self.kr[(i, j - n)].clone(),
            j if j < n + m + nb => Q::zero(),
            _ => self.kf[(i, 0)].clone(),
        })
    }
}

/// The design at the envelope condition `condition` (by name).
pub fn mrac_design(a: &Airframe, condition: &str) -> Result<MracDesign, CodegenError> {
    mrac_design_with(a, condition, None, &default_shift(), false)
}

/// The design for G(s)·W_c(s) with W_c = diag(`w`) (7.11), or for G(s) alone,
/// with ξ_m = diag((s + `shift`)^k_i): the reference model's poles are at −shift.
/// `balance`: ē scaled by a^(K − k_i) per row (see [`ebar_scale`]).
pub fn mrac_design_with(
    a: &Airframe,
    condition: &str,
    w: Option<&[RatFn<Q>]>,
    shift: &Q,
    balance: bool,
) -> Result<MracDesign, CodegenError> {
    let reports = analyze_envelope(a).map_err(|e| CodegenError(format!("design: {e}")))?;
    let names: Vec<&str> = reports.iter().map(|r| r.name.as_str()).collect();
    let r = reports
        .iter()
        .find(|r| r.name == condition)
        .ok_or_else(|| {
            CodegenError(format!(
                "no operating condition {} in the envelope (have: {})",
                rotorproof_field::quote(condition),
                names.join(", ")
            ))
        })?;
    if !shift.is_positive() {
        return Err(CodegenError(format!(
            "the reference-model pole -{shift} is not stable (the shift must be positive)"
        )));
    }
    let Some(w) = w else {
        r.interactor.as_ref().ok_or_else(|| {
            CodegenError(format!(
                "condition '{condition}': no interactor ({})",
                r.interactor_error.clone().unwrap_or_default()
            ))
        })?;
        let p = &r.plant;
        let x = left_interactor_with_shift(p.a(), p.b(), p.c(), shift)
            .map_err(|e| CodegenError(format!("condition '{condition}': {e}")))?;
        check_conditions(r, &x, condition)?;
        return design_from(r, &r.plant, &x, None, condition, balance);
    };
    let fail = |what: String| {
        CodegenError(format!(
            "condition '{condition}', compensated plant: {what}"
        ))
    };
    let realization = realize_diagonal(w).map_err(|e| fail(e.to_string()))?;
    let compensated = series_with_compensator(&r.plant, w).map_err(|e| fail(e.to_string()))?;
    let x = left_interactor_with_shift(compensated.a(), compensated.b(), compensated.c(), shift)
        .map_err(|e| fail(e.to_string()))?;
    if !r.assumptions.all_hold() || !x.minors().iter().all(|d| !d.is_zero()) {
        return Err(fail(
            "the MRAC assumptions (A1)-(A4) do not all hold".into(),
        ));
    }
    if !x.diagonal {
        return Err(fail("xi_m of G(s) W_c(s) is not diagonal".into()));
    }
    design_from(r, &compensated, &x, Some(realization), condition, balance)
}

/// The MRAC of Ch. 6 needs (A1)–(A4) and, in this first slice, a diagonal ξ_m.
fn check_conditions(
    r: &ConditionReport,
    x: &Interactor<Q>,
    condition: &str,
) -> Result<(), CodegenError> {
    if !r.assumptions.all_hold() {
        return Err(CodegenError(format!(
            "condition '{condition}': the MRAC assumptions (A1)-(A4) do not all hold"
        )));
    }
    if !x.diagonal {
        return Err(CodegenError(format!(
            "condition '{condition}': xi_m is not diagonal (only diagonal interactors are generated so far)"
        )));
    }
    Ok(())
}

/// `sys` is the plant the controller is matched to: G, or G·W_c.
fn design_from(
    r: &ConditionReport,
    sys: &StateSpace<Q>,
    x: &Interactor<Q>,
    compensator: Option<Realization<Q>>,
    condition: &str,
    balance: bool,
) -> Result<MracDesign, CodegenError> {
    let n = sys.states();
    let fail = |what: &str| CodegenError(format!("condition '{condition}': {what}"));
    let m =
        nominal_matching(sys, x, &Matrix::zeros(n, 1)).ok_or_else(|| fail("K_p is singular"))?;
    if !closed_loop_matches(sys, x, &m) {
        return Err(fail("the nominal closed loop is not xi_m^-1"));
    }
    let kf =
        m.kf.clone()
            .ok_or_else(|| fail("k_f* of (6.18) does not exist"))?;
    let scale = ebar_scale(&x.shift, &x.row_degrees, balance);
    let scaled = Matrix::from_fn(x.kp.rows(), x.kp.cols(), |i, j| {
        scale[i].clone() * x.kp[(i, j)].clone()
    });
    let gammas = if balance {
        equal_rate_gammas(&scaled)
    } else {
        vec![Q::one(); x.kp.rows()]
    };
    let l = lds(&scaled, &gammas).map_err(|e| fail(&format!("LDS decomposition: {e}")))?;
    let monic = (0..x.kp.rows())
        .all(|i| x.xi[(i, i)] == crate::discrete::chain_denominator(&x.shift, x.row_degrees[i]));
    if !monic {
        return Err(fail("a diagonal entry of xi_m is not (s + a)^k"));
    }
    if !x.shift.is_positive() {
        return Err(fail(
            "the interactor's shift is not positive (W_m would be unstable)",
        ));
    }
    Ok(MracDesign {
        condition: condition.to_string(),
        input_names: r.input_names.clone(),
        output_names: r.output_names.clone(),
        plant: r.plant.clone(),
        compensator,
        shift: x.shift.clone(),
        row_degrees: x.row_degrees.clone(),
        kp: x.kp.clone(),
        ebar_scale: scale,
        kx_t: m.kx_t,
        kr: m.kr,
        kf,
        ls: l.ls,
        ds: l.ds,
        s: l.s,
        trim_inputs: r.trim_inputs.clone(),
        trim_state: trim_state(r),
    })
}

/// The scale c_i of each row of the filtered error ē = diag(c_i)·ξ_m(s)h(s)\[e\]: 1, or
/// with `balance` a^(K − k_i). ξ_m,ii·h = (s + a)^(k_i − K) has DC gain a^(k_i − K), so
/// unscaled a row of low relative degree (z, ψ: k_i = 2 < K = 4, a = 8) carries its
/// tracking error 64 times smaller into ε than the lateral rows: it adapts that much
/// slower and a dead zone on |ε|/m lets it keep 64 times the error. Scaling row i by
/// c_i > 0 multiplies (7.44) by diag(c_i) on the left: the same error model with the
/// gain diag(c_i)·K_p, whose leading principal minors have K_p's signs (D_s unchanged);
/// its LDS gives Ψ* and θ_i*. Exact.
pub fn ebar_scale(shift: &Q, row_degrees: &[usize], balance: bool) -> Vec<Q> {
    let k = row_degrees.iter().copied().max().unwrap_or(0);
    row_degrees
        .iter()
        .map(|&ki| {
            let power = if balance { k - ki } else { 0 };
            (0..power).fold(Q::one(), |p, _| p * shift.clone())
        })
        .collect()
}

/// x_o = (position 0, trim velocity, attitude, rates 0) in the state order of (3.10).
fn trim_state(r: &ConditionReport) -> Vec<f64> {
    let mut x = vec![0.0; 12];
    for k in 0..3 {
        x[3 + k] = r.velocity[k].to_f64();
        x[6 + k] = r.attitude[k].radians();
    }
    x
}

/// The γ_i of D_s (7.43), which the text leaves free (γ_i > 0): min_j |d_j| / |d_i| with
/// d_k = Δ_k/Δ_(k−1) the LDU pivots of the (scaled) K_p. Row i of the error model is
/// ε_i ≈ |d_i|·(Θ̃ᵀζ)_i and (7.56) moves row i of Θ with gain γ_i, so its parameter error
/// decays at a rate ∝ γ_i·|d_i|: these γ_i give every row the rate of the slowest one
/// (at hover the lateral rows were 60 and ψ 220 times faster than z, and the lateral
/// rows drove the slow oscillations of the campaign's adaptive failures). Exact.
fn equal_rate_gammas(kp: &Matrix<Q>) -> Vec<Q> {
    let n = kp.rows();
    let minor = |k: usize| Matrix::from_fn(k, k, |i, j| kp[(i, j)].clone()).determinant();
    let mut d = Vec::new();
    let mut prev = Q::one();
    for k in 1..=n {
        let m = minor(k);
        let p = m.clone() / prev.clone();
        d.push(if p.is_negative() { -p } else { p });
        prev = m;
    }
    let min = d
        .iter()
        .cloned()
        .fold(d[0].clone(), |a, b| if b < a { b } else { a });
    d.iter().map(|di| min.clone() / di.clone()).collect()
}

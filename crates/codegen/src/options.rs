//! What to generate ([`Options`]) and the documented ranges of its numeric fields.

use crate::design::MracDesign;
use crate::literal::float;
use crate::robust::Robust;
use crate::{CodegenError, Scheme};
use rotorproof_field::Q;

/// What to generate: the model (its file name as shown in the banner, and its
/// text), the scheme, the operating condition and the sample time.
#[derive(Clone, Debug)]
pub struct Options<'a> {
    /// As written in the banner, e.g. "models/quad-x.json".
    pub model_path: &'a str,
    pub model_text: &'a str,
    pub scheme: Scheme,
    /// The crate's package name, e.g. "quad-x-mrac".
    pub crate_name: &'a str,
    pub condition: &'a str,
    /// Seconds; the default 0.001 (1 kHz) is what generated/ is built with: at
    /// 100 Hz the sampling mismatch feeds the Θ law (7.56) enough to destabilise
    /// the quadrotor loop (its W_m has fourfold poles), at 1 kHz it does not.
    pub sample_time: f64,
    /// Failure patterns (rotor numbers from 1) the `failure` scheme compensates;
    /// `None`: every compensable pattern the analysis finds. A listed pattern the
    /// analysis calls non-compensable is refused.
    pub patterns: Option<&'a [Vec<usize>]>,
    /// Angular frequencies (rad/s) of the known failure-signal basis: each ω adds
    /// sin(ω t) and cos(ω t) to θ(t) of (3.48) / β(t) of (3.51); constants are in
    /// the regressor already. Default: none for `mrac` (Ch. 7's ω = [x; r; 1]),
    /// 1 rad/s for the failure schemes.
    pub basis_frequencies: &'a [f64],
    /// The reference model's poles: ξ_m = diag((s + a)^k_i), W_m = ξ_m⁻¹ (default 1,
    /// the dissertation's (s + 1)^k).
    pub shift: Q,
    /// Design for G(s)·W_c(s) with the thrust-lag compensator W_c of (7.11).
    pub compensator: bool,
    /// The default adaptation gains γ baked into `Gains::DEFAULT` (the text leaves
    /// them free; 1 unless `--gamma`).
    pub gamma: f64,
    /// The robust modifications baked as the defaults (`--law`, `--dead-zone`, …).
    pub robust: Robust,
    /// Also the C API: the `c-api/` package (a static library) and its header.
    pub c_api: bool,
}

impl<'a> Options<'a> {
    /// The MRAC design these options ask for: condition, shift, compensator.
    pub fn mrac_design(
        &self,
        a: &rotorproof_airframe::Airframe,
    ) -> Result<MracDesign, CodegenError> {
        let w = self
            .compensator
            .then(rotorproof_design::thrust_lag_compensator);
        crate::design::mrac_design_with(
            a,
            self.condition,
            w.as_deref(),
            &self.shift,
            self.robust.balance && self.scheme != Scheme::Failure,
        )
    }

    /// The defaults of `rotorproof generate`: condition "hover", 1 kHz.
    pub fn new(
        model_path: &'a str,
        model_text: &'a str,
        scheme: Scheme,
        crate_name: &'a str,
    ) -> Self {
        Options {
            model_path,
            model_text,
            scheme,
            crate_name,
            condition: "hover",
            sample_time: 0.001,
            patterns: None,
            basis_frequencies: if scheme == Scheme::Mrac { &[] } else { &[1.0] },
            shift: Q::from(1),
            compensator: false,
            gamma: 1.0,
            robust: Robust::DEFAULT,
            c_api: false,
        }
    }
}

/// `--sample-time` range, seconds.
pub const SAMPLE_TIME_RANGE: (f64, f64) = (1e-6, 1.0);
/// `--pole` lies in [1/POLE_LIMIT, POLE_LIMIT] (exact): a^k, e^(-aT) and the
/// filter banks stay well inside f64 for every k ≤ 4 and sample time.
pub const POLE_LIMIT: i64 = 1000;
/// `--gamma` lies in [0, GAMMA_MAX].
pub const GAMMA_MAX: f64 = 1e6;
/// `--dead-zone`, `--sigma`, `--radius` lie in [0, these].
pub const ROBUST_MAX: (f64, f64, f64) = (1.0, 100.0, 1e6);
/// Each `--basis` frequency lies in this range, rad/s.
pub const BASIS_RANGE: (f64, f64) = (1e-3, 1e4);
/// At most this many `--basis` frequencies.
pub const BASIS_MAX_LEN: usize = 8;

/// The options within their documented ranges; the error names the request field.
pub(crate) fn check_options(o: &Options<'_>) -> Result<(), CodegenError> {
    let bad = |field: &str, range: String, got: String| {
        Err(CodegenError(format!(
            "{field}: must lie in {range} (got {got})"
        )))
    };
    let (t_lo, t_hi) = SAMPLE_TIME_RANGE;
    if !(t_lo..=t_hi).contains(&o.sample_time) {
        return bad(
            "sample_time",
            format!("[{t_lo:e}, {t_hi}] s"),
            float(o.sample_time),
        );
    }
    let a_hi = Q::from(POLE_LIMIT);
    if o.shift > a_hi || o.shift < Q::from(1) / a_hi.clone() {
        return bad(
            "pole",
            format!("[1/{POLE_LIMIT}, {POLE_LIMIT}]"),
            rotorproof_field::quote(&o.shift.to_string()),
        );
    }
    if !(0.0..=GAMMA_MAX).contains(&o.gamma) {
        return bad("gamma", format!("[0, {GAMMA_MAX:e}]"), float(o.gamma));
    }
    let r = &o.robust;
    for (field, v, hi) in [
        ("dead_zone", r.dead_zone, ROBUST_MAX.0),
        ("sigma", r.sigma, ROBUST_MAX.1),
        ("radius", r.radius, ROBUST_MAX.2),
    ] {
        if !(0.0..=hi).contains(&v) {
            return bad(field, format!("[0, {hi}]"), float(v));
        }
    }
    let (w_lo, w_hi) = BASIS_RANGE;
    if let Some(w) = o
        .basis_frequencies
        .iter()
        .find(|w| !(w_lo..=w_hi).contains(*w))
    {
        return bad("basis", format!("[{w_lo:e}, {w_hi:e}] rad/s"), float(*w));
    }
    if o.basis_frequencies.len() > BASIS_MAX_LEN {
        return Err(CodegenError(format!(
            "basis: at most {BASIS_MAX_LEN} frequencies (got {})",
            o.basis_frequencies.len()
        )));
    }
    Ok(())
}

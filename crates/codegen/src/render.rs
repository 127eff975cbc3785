//! Constants → Rust text, and the askama templates of the generated crate.

use crate::design::MracDesign;
use crate::discrete::{lag_chain, zoh};
use crate::literal::{float, fnv1a64, rust_f64};
use crate::robust::Robust;
use crate::{CodegenError, Scheme};
use askama::Template;
use nalgebra::DMatrix;
use rotorproof_airframe::parse_model;
use rotorproof_field::{OrderedField, Q};
use rotorproof_matrix::Matrix;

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
fn check_options(o: &Options<'_>) -> Result<(), CodegenError> {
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

/// The last line of defence: `inf` or `NaN` in a constant would not compile
/// (and a controller with one would be meaningless), so refuse to write it.
fn check_finite(constants: &[Constant]) -> Result<(), CodegenError> {
    for c in constants.iter().filter(|c| c.ty.contains("f64")) {
        if let Some(l) = c
            .literals()
            .into_iter()
            .find(|l| !l.parse::<f64>().is_ok_and(f64::is_finite))
        {
            return Err(CodegenError(format!(
                "constant {} would be {l}, not a finite f64: the options are beyond what the design can represent",
                c.name
            )));
        }
    }
    Ok(())
}

/// The first line of every generated Rust file (`//`) or TOML/Markdown file (`#`).
pub fn generated_banner(model_path: &str, comment: &str) -> String {
    format!("{comment} @generated by rotorproof from {model_path} — do not edit")
}

/// A nested array of f64 literals.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Leaf(String),
    List(Vec<Value>),
}

/// One baked-in constant: its doc lines, type and value; `exact` holds the
/// exact values (row-major) it rounds, when it is exact (not a ZOH result).
#[derive(Clone, Debug)]
pub struct Constant {
    pub name: String,
    pub doc: Vec<String>,
    pub ty: String,
    pub value: Value,
    pub exact: Option<Vec<Q>>,
}

impl Constant {
    /// `pub const NAME: TY = VALUE;`. Arrays carry `#[rustfmt::skip]` and one
    /// innermost row a line: matrices stay readable as matrices, and rustfmt
    /// (whose array heuristics are not a stable spec) leaves them as written.
    pub fn code(&self) -> String {
        let head = format!("pub const {}: {} = ", self.name, self.ty);
        match &self.value {
            Value::Leaf(s) => format!("{head}{s};"),
            list => format!("#[rustfmt::skip]\n{head}{};", layout(list, 0)),
        }
    }

    /// Every literal, row-major.
    pub fn literals(&self) -> Vec<String> {
        fn walk(v: &Value, out: &mut Vec<String>) {
            match v {
                Value::Leaf(s) => out.push(s.clone()),
                Value::List(items) => items.iter().for_each(|i| walk(i, out)),
            }
        }
        let mut out = Vec::new();
        walk(&self.value, &mut out);
        out
    }
}

fn one_line(v: &Value) -> String {
    match v {
        Value::Leaf(s) => s.clone(),
        Value::List(items) => format!(
            "[{}]",
            items.iter().map(one_line).collect::<Vec<_>>().join(", ")
        ),
    }
}

/// A list of leaves on one line; a list of lists one element a line.
fn layout(v: &Value, indent: usize) -> String {
    let Value::List(items) = v else {
        return one_line(v);
    };
    if items.iter().all(|i| matches!(i, Value::Leaf(_))) {
        return one_line(v);
    }
    let pad = " ".repeat(indent + 4);
    let body: String = items
        .iter()
        .map(|i| format!("{pad}{},\n", layout(i, indent + 4)))
        .collect();
    format!("[\n{body}{}]", " ".repeat(indent))
}

pub(crate) fn leaf_q(q: &Q) -> Value {
    Value::Leaf(rust_f64(q))
}

pub(crate) fn matrix_value(m: &Matrix<Q>) -> Value {
    Value::List(
        (0..m.rows())
            .map(|i| Value::List((0..m.cols()).map(|j| leaf_q(&m[(i, j)])).collect()))
            .collect(),
    )
}

pub(crate) fn row_value(v: &[Q]) -> Value {
    Value::List(v.iter().map(leaf_q).collect())
}

pub(crate) fn f64_matrix_value(m: &DMatrix<f64>) -> Value {
    Value::List(
        (0..m.nrows())
            .map(|i| {
                Value::List(
                    (0..m.ncols())
                        .map(|j| Value::Leaf(float(m[(i, j)])))
                        .collect(),
                )
            })
            .collect(),
    )
}

pub(crate) fn exact_matrix(name: &str, doc: Vec<String>, m: &Matrix<Q>) -> Constant {
    let ty = format!("[[f64; {}]; {}]", m.cols(), m.rows());
    Constant {
        name: name.into(),
        doc,
        ty,
        value: matrix_value(m),
        exact: Some(m.as_slice().to_vec()),
    }
}

/// The generated crate's files, in a fixed order: the scheme's, then the C API's.
pub fn generate(o: &Options<'_>) -> Result<Vec<(String, String)>, CodegenError> {
    let mut files = scheme_files(o)?;
    if o.c_api {
        let c = crate::c_api::files(o, &files)?;
        files.extend(c);
    }
    Ok(files)
}

/// The files of the crate itself.
fn scheme_files(o: &Options<'_>) -> Result<Vec<(String, String)>, CodegenError> {
    let airframe =
        parse_model(o.model_text).map_err(|e| CodegenError(format!("{}: {e}", o.model_path)))?;
    check_options(o)?;
    if o.patterns.is_some() && o.scheme != Scheme::Failure {
        return Err(CodegenError(format!(
            "patterns: only the failure scheme takes patterns (the {} scheme serves every compensable one)",
            o.scheme.name()
        )));
    }
    match o.scheme {
        Scheme::Mrac => {}
        Scheme::Failure => return crate::failure::generate(o, &airframe),
        Scheme::Distributed => return crate::distributed::generate(o, &airframe),
    }
    let design = o.mrac_design(&airframe)?;
    let source = Source {
        path: o.model_path,
        hash: fnv1a64(o.model_text),
        condition: o.condition,
    };
    let constants = mrac_constants(
        &design,
        &source,
        o.sample_time,
        o.basis_frequencies,
        o.gamma,
        &o.robust,
        false,
    );
    let lib = LibRs {
        banner: "",
        model: o.model_path,
        condition: o.condition,
        rotors: false,
        compensator: design.compensator.is_some(),
    };
    render_scheme(o, &constants, &source, lib)
}

/// The `robust` metadata key: an inline TOML table.
fn robust_table(r: &Robust) -> String {
    format!(
        "{{ dead_zone = {}, sigma = {}, radius = {}, balance = {}, saturation_aware = {} }}",
        float(r.dead_zone),
        float(r.sigma),
        float(r.radius),
        r.balance,
        r.saturation_aware
    )
}

/// What every doc comment names.
#[derive(Clone, Copy, Debug)]
pub struct Source<'a> {
    pub path: &'a str,
    pub hash: u64,
    pub condition: &'a str,
}

impl Source<'_> {
    pub(crate) fn line(&self, eq: &str) -> String {
        format!(
            "Source: {} (fnv1a64 {:016x}), condition \"{}\", {eq}.",
            self.path, self.hash, self.condition
        )
    }
}

/// Every constant of the `mrac` crate, computed from the exact design.
pub fn mrac_constants(
    d: &MracDesign,
    src: &Source<'_>,
    t: f64,
    basis: &[f64],
    gamma: f64,
    robust: &Robust,
    aware: bool,
) -> Vec<Constant> {
    let (n, m, k, nb, nc) = (
        d.states(),
        d.outputs(),
        d.kmax(),
        2 * basis.len(),
        d.compensator_states(),
    );
    let mut c = vec![
        usize_const("N", "Plant states (deviations from the trim).", n, src),
        usize_const(
            "NC",
            "States of the input compensator W_c run inside the controller (0: none).",
            nc,
            src,
        ),
        usize_const("M", "Inputs = outputs (square plant, (6.9)).", m, src),
        usize_const(
            "NB",
            "Length of the failure-signal basis beta(t) = (sin w_k t, cos w_k t)_k of (3.51); 0 for Ch. 7.",
            nb,
            src,
        ),
        usize_const(
            "P",
            "Regressor length N + NC + M + NB + 1: omega = [x; x_c; r; beta; 1] of (6.20), (9.28).",
            n + nc + m + nb + 1,
            src,
        ),
        usize_const(
            "K",
            "Filter order: k_max = max_i deg xi_m,ii, the degree of f_h (7.47).",
            k,
            src,
        ),
        scalar(
            "SAMPLE_TIME",
            vec!["Sample time in seconds (generator option `sample_time`; default 1 kHz).".into()],
            float(t),
            None,
        ),
        scalar(
            "SHIFT",
            vec![
                "The a of xi_m,ii(s) = (s + a)^k_i (exact, rounded).".into(),
                src.line("eq. (6.11)"),
            ],
            rust_f64(&d.shift),
            Some(vec![d.shift.clone()]),
        ),
    ];
    c.push(Constant {
        name: "ROW_DEGREES".into(),
        doc: vec![
            "k_i = deg xi_m,ii(s): W_m = xi_m^-1 = diag(1/(s + a)^k_i).".into(),
            src.line("eq. (6.11)"),
        ],
        ty: format!("[usize; {m}]"),
        value: Value::List(
            d.row_degrees
                .iter()
                .map(|k| Value::Leaf(k.to_string()))
                .collect(),
        ),
        exact: None,
    });
    c.push(reference_scale(d, src));
    c.extend(basis_constants(basis, t, src));
    c.extend(trim_constants(d, src));
    c.extend(plant_constants(d, src, t));
    c.extend(compensator_constants(d, src, t));
    c.extend(filter_constants(d, src, t));
    c.extend(estimate_constants(d, src, nb));
    c.extend(gain_constants(src, gamma));
    c.extend(robust_constants(d, src, nb, robust, aware));
    c
}

pub(crate) fn usize_const(name: &str, doc: &str, v: usize, src: &Source<'_>) -> Constant {
    let doc = vec![doc.to_string(), src.line("derived dimension")];
    Constant {
        name: name.into(),
        doc,
        ty: "usize".into(),
        value: Value::Leaf(v.to_string()),
        exact: None,
    }
}

pub(crate) fn scalar(name: &str, doc: Vec<String>, lit: String, exact: Option<Vec<Q>>) -> Constant {
    Constant {
        name: name.into(),
        doc,
        ty: "f64".into(),
        value: Value::Leaf(lit),
        exact,
    }
}

/// R_SCALE_i = a^k_i: W_m = ξ_m⁻¹ = diag(1/(s + a)^k_i) has DC gain a^−k_i, so the
/// controller feeds W_m and K_r with diag(a^k_i)·r and y_m → r at steady state
/// (all ones for the dissertation's a = 1, where nothing changes).
pub(crate) fn reference_scale(d: &MracDesign, src: &Source<'_>) -> Constant {
    let scale: Vec<Q> = d
        .row_degrees
        .iter()
        .map(|&k| (0..k).fold(Q::from(1), |p, _| p * d.shift.clone()))
        .collect();
    Constant {
        name: "R_SCALE".into(),
        doc: vec![
            "a^k_i, exact, rounded: the reference enters as diag(a^k_i) r, so that y_m = W_m[diag(a^k_i) r] -> r".into(),
            "at steady state (W_m = xi_m^-1 has DC gain a^-k_i; all ones for a = 1).".into(),
            src.line("eq. (6.11)"),
        ],
        ty: format!("[f64; {}]", scale.len()),
        value: row_value(&scale),
        exact: Some(scale),
    }
}

/// β(t) without libm: (sin, cos) of ω_k t advance by the rotation through ω_k T
/// each sample, whose cos and sin are baked in.
pub(crate) fn basis_constants(basis: &[f64], t: f64, src: &Source<'_>) -> Vec<Constant> {
    let nf = basis.len();
    let list = |f: &dyn Fn(f64) -> f64| {
        Value::List(basis.iter().map(|w| Value::Leaf(float(f(*w)))).collect())
    };
    let doc = |what: &str| vec![what.to_string(), src.line("eq. (3.51)")];
    vec![
        usize_const(
            "NF",
            "Basis frequencies: beta = (sin w_1 t, cos w_1 t, ..., sin w_NF t, cos w_NF t).",
            nf,
            src,
        ),
        Constant {
            name: "BASIS_FREQ".into(),
            doc: doc("w_k in rad/s (generator option `basis`)."),
            ty: format!("[f64; {nf}]"),
            value: list(&|w| w),
            exact: None,
        },
        Constant {
            name: "BASIS_COS_T".into(),
            doc: doc("cos(w_k T): the basis rotates by w_k T per sample."),
            ty: format!("[f64; {nf}]"),
            value: list(&|w| (w * t).cos()),
            exact: None,
        },
        Constant {
            name: "BASIS_SIN_T".into(),
            doc: doc("sin(w_k T)."),
            ty: format!("[f64; {nf}]"),
            value: list(&|w| (w * t).sin()),
            exact: None,
        },
    ]
}

pub(crate) fn trim_constants(d: &MracDesign, src: &Source<'_>) -> Vec<Constant> {
    let m = d.trim_inputs.len();
    let state_doc = vec![
        "Trim state x_o (3.10): position 0, trim velocity (exact, rounded), attitude 2 atan(t) in"
            .into(),
        "radians (the only inexact entries), rates 0. The controller's x is x_p - x_o.".into(),
        src.line("the trim solve of Ch. 4"),
    ];
    let state = Value::List(
        d.trim_state
            .iter()
            .map(|v| Value::Leaf(float(*v)))
            .collect(),
    );
    vec![
        Constant { name: "TRIM_STATE".into(), doc: state_doc, ty: format!("[f64; {}]", d.trim_state.len()), value: state, exact: None },
        Constant {
            name: "TRIM_INPUT".into(),
            doc: vec!["Trim input u_o (F_z, T_x, T_y, T_z), exact, rounded: the controller's u is a deviation from it.".into(), src.line("the trim solve of Ch. 4")],
            ty: format!("[f64; {m}]"),
            value: row_value(&d.trim_inputs),
            exact: Some(d.trim_inputs.clone()),
        },
    ]
}

pub(crate) fn plant_constants(d: &MracDesign, src: &Source<'_>, t: f64) -> Vec<Constant> {
    let (ad, bd) = zoh(d.plant.a(), d.plant.b(), t);
    let zoh_doc = |what: &str| {
        vec![
            format!("{what} of the plant discretised by zero-order hold at SAMPLE_TIME: exp([A B; 0 0] T),"),
            "computed in f64 by nalgebra (Pade) from the exact A, B; used by the tests' simulation.".into(),
            src.line("eq. (6.9)"),
        ]
    };
    vec![
        exact_matrix(
            "PLANT_A",
            vec![
                "A of the linearized plant (6.9), exact, rounded.".into(),
                src.line("eq. (6.9)"),
            ],
            d.plant.a(),
        ),
        exact_matrix(
            "PLANT_B",
            vec![
                "B of (6.9), inputs (F_z, T_x, T_y, T_z), exact, rounded.".into(),
                src.line("eq. (6.9)"),
            ],
            d.plant.b(),
        ),
        exact_matrix(
            "PLANT_C",
            vec![
                "C of (6.9), outputs (z_E, y_E, x_E, psi), exact, rounded.".into(),
                src.line("eq. (6.10)"),
            ],
            d.plant.c(),
        ),
        Constant {
            name: "PLANT_AD".into(),
            doc: zoh_doc("Ad"),
            ty: format!("[[f64; {n}]; {n}]", n = ad.nrows()),
            value: f64_matrix_value(&ad),
            exact: None,
        },
        Constant {
            name: "PLANT_BD".into(),
            doc: zoh_doc("Bd"),
            ty: format!("[[f64; {}]; {}]", bd.ncols(), bd.nrows()),
            value: f64_matrix_value(&bd),
            exact: None,
        },
    ]
}

/// W_c's realisation: A_c, B_c discretised by zero-order hold (the controller
/// holds its own u_c over the sample, so this is exact), C_c and D_c exact.
pub(crate) fn compensator_constants(d: &MracDesign, src: &Source<'_>, t: f64) -> Vec<Constant> {
    let Some(r) = &d.compensator else {
        return Vec::new();
    };
    let (ad, bd) = zoh(&r.a, &r.b, t);
    let doc = |what: &str| {
        vec![
            format!(
                "{what} of the input compensator W_c(s) = diag(1/(s + 2)^2, 1, 1, 1), u = W_c\\[u_c]."
            ),
            src.line("eq. (7.11)"),
        ]
    };
    let (q, m) = (ad.nrows(), bd.ncols());
    vec![
        Constant {
            name: "COMP_AD".into(),
            doc: doc("Ad (zero-order hold at SAMPLE_TIME, nalgebra f64)"),
            ty: format!("[[f64; {q}]; {q}]"),
            value: f64_matrix_value(&ad),
            exact: None,
        },
        Constant {
            name: "COMP_BD".into(),
            doc: doc("Bd (zero-order hold at SAMPLE_TIME, nalgebra f64)"),
            ty: format!("[[f64; {m}]; {q}]"),
            value: f64_matrix_value(&bd),
            exact: None,
        },
        exact_matrix("COMP_C", doc("C_c (exact)"), &r.c),
        exact_matrix("COMP_D", doc("D_c (exact)"), &r.d),
    ]
}

/// A bank of SISO filters 1/(s + a)^{k_i}, each padded to order K (padding
/// states have zero rows and columns, so they stay at zero).
pub(crate) struct Bank {
    pub(crate) ad: Vec<DMatrix<f64>>,
    pub(crate) bd: Vec<Vec<f64>>,
    pub(crate) cd: Vec<Vec<f64>>,
    pub(crate) dd: Vec<Q>,
}

pub(crate) fn bank(shift: &Q, orders: &[usize], kmax: usize, t: f64) -> Bank {
    let mut b = Bank {
        ad: Vec::new(),
        bd: Vec::new(),
        cd: Vec::new(),
        dd: Vec::new(),
    };
    for &k in orders {
        let r = lag_chain(shift, k);
        let (ad, bd) = zoh(&r.a, &r.b, t);
        let mut pad = DMatrix::zeros(kmax, kmax);
        pad.view_mut((0, 0), (k, k)).copy_from(&ad);
        b.ad.push(pad);
        b.bd.push(
            (0..kmax)
                .map(|i| if i < k { bd[(i, 0)] } else { 0.0 })
                .collect(),
        );
        // C of the chain is exact (0 or 1): rounding is the identity.
        b.cd.push(
            (0..kmax)
                .map(|i| if i < k { r.c[(0, i)].to_f64() } else { 0.0 })
                .collect(),
        );
        b.dd.push(r.d);
    }
    b
}

/// ē's bank: diag(c_i)·ξ_m·h = diag(c_i/(s + a)^(K − k_i)), the output rows scaled by the
/// design's exact c_i.
pub(crate) fn ebar_bank(d: &MracDesign, t: f64) -> Bank {
    let k = d.kmax();
    let orders: Vec<usize> = d.row_degrees.iter().map(|ki| k - ki).collect();
    let mut b = bank(&d.shift, &orders, k, t);
    for (i, c) in d.ebar_scale.iter().enumerate() {
        let f = c.to_f64();
        b.cd[i].iter_mut().for_each(|v| *v *= f);
        b.dd[i] = b.dd[i].clone() * c.clone();
    }
    b
}

pub(crate) fn bank_constants(
    prefix: &str,
    what: &str,
    eq: &str,
    b: &Bank,
    src: &Source<'_>,
) -> Vec<Constant> {
    let (m, k) = (b.ad.len(), b.ad.first().map_or(0, DMatrix::nrows));
    let doc = |part: &str| {
        vec![
            format!("{part} of {what}, one chain of first-order lags per channel, padded to order K,"),
            "discretised by zero-order hold at SAMPLE_TIME (nalgebra's f64 exponential of the exact realisation).".into(),
            src.line(eq),
        ]
    };
    let vecs = |v: &[Vec<f64>]| {
        Value::List(
            v.iter()
                .map(|r| Value::List(r.iter().map(|x| Value::Leaf(float(*x))).collect()))
                .collect(),
        )
    };
    vec![
        Constant {
            name: format!("{prefix}_AD"),
            doc: doc("Ad"),
            ty: format!("[[[f64; {k}]; {k}]; {m}]"),
            value: Value::List(b.ad.iter().map(f64_matrix_value).collect()),
            exact: None,
        },
        Constant {
            name: format!("{prefix}_BD"),
            doc: doc("Bd"),
            ty: format!("[[f64; {k}]; {m}]"),
            value: vecs(&b.bd),
            exact: None,
        },
        Constant {
            name: format!("{prefix}_CD"),
            doc: doc("C (exact)"),
            ty: format!("[[f64; {k}]; {m}]"),
            value: vecs(&b.cd),
            exact: None,
        },
        Constant {
            name: format!("{prefix}_DD"),
            doc: doc("D (exact)"),
            ty: format!("[f64; {m}]"),
            value: row_value(&b.dd),
            exact: Some(b.dd.clone()),
        },
    ]
}

pub(crate) fn filter_constants(d: &MracDesign, src: &Source<'_>, t: f64) -> Vec<Constant> {
    let k = d.kmax();
    let refm = bank(&d.shift, &d.row_degrees, k, t);
    let ebar = ebar_bank(d, t);
    let h = bank(&d.shift, &[k], k, t);
    let mut c = bank_constants(
        "REF",
        "the reference model W_m = xi_m^-1 = diag(1/(s + a)^k_i)",
        "eq. (6.11)",
        &refm,
        src,
    );
    c.extend(bank_constants(
        "EBAR",
        "diag(c_i) xi_m(s) h(s) = diag(c_i/(s + a)^(K - k_i)), f_h = (s + a)^K, c_i = 1 or balanced a^(K - k_i)",
        "eqs. (7.47)-(7.48)",
        &ebar,
        src,
    ));
    c.extend(
        bank_constants(
            "H",
            "the filter h(s) = 1/f_h(s) = 1/(s + a)^K",
            "eqs. (7.52)-(7.53)",
            &h,
            src,
        )
        .into_iter()
        .map(unbank),
    );
    c
}

/// A one-channel bank as the channel itself: `[T; 1]` → `T`.
pub(crate) fn unbank(mut c: Constant) -> Constant {
    if let Value::List(mut items) = c.value {
        c.value = if items.len() == 1 {
            items.remove(0)
        } else {
            Value::List(items)
        };
    }
    if let Some(rest) = c.ty.strip_prefix('[').and_then(|t| t.strip_suffix("; 1]")) {
        c.ty = rest.to_string();
    }
    c
}

pub(crate) fn estimate_constants(d: &MracDesign, src: &Source<'_>, nb: usize) -> Vec<Constant> {
    let ds_doc = vec![
        "D_s of K_p = L_s D_s S: sign(Delta_k / Delta_(k-1)) gamma_k, gamma_k = 1 or, balanced, a^(K - k_i).".into(),
        src.line("eq. (7.43)"),
    ];
    vec![
        exact_matrix("KP", vec!["K_p, the high-frequency gain of xi_m(s) G(s), exact, rounded.".into(), src.line("eq. (6.13)")], &d.kp),
        exact_matrix(
            "THETA_T0",
            vec![
                "Theta^T(0) = [K_x*^T | K_r* | k_f*] (M x P): the nominal matching gains, K_r* = K_p^-1,".into(),
                "K_x*^T = -K_p^-1 sum_k Xi_k C A^k, k_f* of (6.18) (zero at a trim); exact, rounded.".into(),
                src.line("eqs. (6.12)-(6.18)"),
            ],
            &d.theta_t0(nb),
        ),
        exact_matrix("THETA_L0", vec!["theta_i(0): Theta_0* = L_s^-1 - I (strictly lower triangular), exact, rounded.".into(), src.line("eq. (7.45)")], &d.theta0()),
        exact_matrix("PSI0", vec!["Psi(0) = Psi* = D_s S, exact, rounded.".into(), src.line("eqs. (7.51), (7.57)")], &d.psi0()),
        Constant { name: "DS".into(), doc: ds_doc, ty: format!("[f64; {}]", d.ds.len()), value: row_value(&d.ds), exact: Some(d.ds.clone()) },
    ]
}

/// DEAD_ZONE, SIGMA, RADII, S_LDS and SATURATION_AWARE: the robust modifications of the
/// crate doc (crates/codegen/src/robust.rs states the arguments).
pub(crate) fn robust_constants(
    d: &MracDesign,
    src: &Source<'_>,
    nb: usize,
    r: &Robust,
    aware: bool,
) -> Vec<Constant> {
    let dense = crate::reference::dense;
    let s = dense(&d.s);
    let radii = crate::robust::radii(
        r.radius,
        &dense(&d.theta0()),
        &dense(&d.psi0()),
        &dense(&d.theta_t0(nb)),
        &s,
    );
    let line = |what: &str| {
        vec![
            what.to_string(),
            src.line("Ioannou & Sun, Robust Adaptive Control, 8.5"),
        ]
    };
    vec![
        scalar("DEAD_ZONE", line("d_0 of the dead zone on |epsilon|/m (generator option `dead_zone`; 0: none)."), float(r.dead_zone), None),
        scalar("SIGMA", line("sigma_0 of the switching sigma-modification (generator option `sigma`; 0: none)."), float(r.sigma), None),
        Constant {
            name: "RADII".into(),
            doc: vec![
                "Projection radii R of theta_l, Psi (boxes, half-widths) and Theta^T (S-ball): `radius` times".into(),
                "max(1, largest |entry| of theta_l(0), Psi(0) / ||Theta^T(0)||_S); all 0: no projection; M_0 = R/2.".into(),
                src.line("Ioannou & Sun, Robust Adaptive Control, 8.5"),
            ],
            ty: "[f64; 3]".into(),
            value: Value::List(radii.iter().map(|v| Value::Leaf(float(*v))).collect()),
            exact: None,
        },
        exact_matrix("S_LDS", vec!["S of K_p = L_s D_s S (symmetric positive definite): the metric of Theta in V (7.59), exact, rounded.".into(), src.line("eqs. (7.42), (7.59)")], &d.s),
        Constant {
            name: "SATURATION_AWARE".into(),
            doc: vec![
                "The estimation error uses the delivered thrusts clip(TRIM_ROTOR + v, F_MIN, F_MAX) (rotor".into(),
                "commands with a thrust limit and no W_c only): xi = Theta^T zeta - h[C_a v_sat].".into(),
            ],
            ty: "bool".into(),
            value: Value::Leaf(aware.to_string()),
            exact: None,
        },
    ]
}

pub(crate) fn gain_constants(src: &Source<'_>, gamma: f64) -> Vec<Constant> {
    let g = |name: &str, what: &str, eq: &str| {
        let doc = vec![
            format!("{what}: the text leaves it free; generator option `gamma` (default 1)."),
            src.line(eq),
        ];
        scalar(name, doc, float(gamma), None)
    };
    vec![
        g(
            "GAMMA_THETA",
            "Scalar gain multiplying D_s in the Theta law",
            "eq. (7.56)",
        ),
        g(
            "GAMMA_L",
            "Gamma_theta_i = GAMMA_L I, gain of the theta_i laws",
            "eq. (7.55)",
        ),
        g(
            "GAMMA_PSI",
            "Gamma = GAMMA_PSI I, gain of the Psi law",
            "eq. (7.57)",
        ),
    ]
}

/// src/constants.rs of every scheme.
#[derive(Template)]
#[template(path = "common/constants.rs", escape = "none")]
pub(crate) struct ConstantsRs<'a> {
    pub(crate) banner: &'a str,
    pub(crate) crate_name: &'a str,
    pub(crate) codes: Vec<(Vec<String>, String)>,
}

#[derive(Template)]
#[template(path = "mrac/lib.rs", escape = "none")]
pub(crate) struct LibRs<'a> {
    pub(crate) banner: &'a str,
    pub(crate) model: &'a str,
    pub(crate) condition: &'a str,
    /// The distributed scheme: rotor commands through C_d (Ch. 9).
    pub(crate) rotors: bool,
    /// The design includes the input compensator W_c (7.11).
    pub(crate) compensator: bool,
}

#[derive(Template)]
#[template(path = "mrac/closed_loop.rs", escape = "none")]
struct ClosedLoopRs<'a> {
    banner: &'a str,
    lib: &'a str,
    rotors: bool,
    compensator: bool,
    /// The crate's defaults modify the dissertation's law.
    modified: bool,
}

#[derive(Template)]
#[template(path = "mrac/Cargo.toml", escape = "none")]
struct CargoToml<'a> {
    banner: &'a str,
    gamma: String,
    robust: String,
    pole: String,
    compensator: bool,
    scheme: &'a str,
    description: &'a str,
    basis: &'a str,
    crate_name: &'a str,
    model: &'a str,
    model_hash: &'a str,
    condition: &'a str,
    sample_time: &'a str,
    c_api: bool,
}

#[derive(Template)]
#[template(path = "mrac/README.md", escape = "none")]
struct Readme<'a> {
    banner: &'a str,
    what: &'a str,
    crate_name: &'a str,
    model: &'a str,
    condition: &'a str,
    hash: &'a str,
    rotors: bool,
    c_api: bool,
    lib: &'a str,
}

fn description(s: Scheme) -> &'static str {
    match s {
        Scheme::Mrac => {
            "Adaptive (MRAC) controller generated by rotorproof: no_std, no allocation, no dependencies"
        }
        Scheme::Failure => {
            "Adaptive failure-compensation controller generated by rotorproof: no_std, no allocation, no dependencies"
        }
        Scheme::Distributed => {
            "Adaptive controller with a control distributor generated by rotorproof: no_std, no allocation, no dependencies"
        }
    }
}

/// What every scheme's files share: banners, the library name, the model hash,
/// the constants file, the basis as TOML.
pub(crate) struct Common {
    /// `// @generated …` and `# @generated …`.
    pub(crate) rs: String,
    pub(crate) hashline: String,
    pub(crate) lib: String,
    pub(crate) hash: String,
    pub(crate) basis: String,
    pub(crate) constants_rs: String,
}

pub(crate) fn template_error(e: askama::Error) -> CodegenError {
    CodegenError(format!("template: {e}"))
}

impl Common {
    pub(crate) fn new(
        o: &Options<'_>,
        constants: &[Constant],
        src: &Source<'_>,
    ) -> Result<Common, CodegenError> {
        check_finite(constants)?;
        let rs = generated_banner(o.model_path, "//");
        let codes = constants
            .iter()
            .map(|c| (c.doc.clone(), c.code()))
            .collect();
        let constants_rs = ConstantsRs {
            banner: &rs,
            crate_name: o.crate_name,
            codes,
        }
        .render()
        .map_err(template_error)?;
        Ok(Common {
            hashline: generated_banner(o.model_path, "#"),
            lib: o.crate_name.replace('-', "_"),
            hash: format!("{:016x}", src.hash),
            basis: format!(
                "[{}]",
                o.basis_frequencies
                    .iter()
                    .map(|w| float(*w))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            constants_rs,
            rs,
        })
    }
}

/// Every file ends in exactly one newline as written (askama trims the last).
pub(crate) fn finish(files: Vec<(&str, String)>) -> Vec<(String, String)> {
    files
        .into_iter()
        .map(|(p, mut text)| {
            if !text.ends_with('\n') {
                text.push('\n');
            }
            (p.to_string(), text)
        })
        .collect()
}

/// The files of an MRAC-family crate (`mrac`, `distributed`: templates/mrac/).
pub(crate) fn render_scheme(
    o: &Options<'_>,
    constants: &[Constant],
    src: &Source<'_>,
    lib_rs: LibRs<'_>,
) -> Result<Vec<(String, String)>, CodegenError> {
    let c = Common::new(o, constants, src)?;
    let (rs, hashline, lib, hash, basis) = (&c.rs, &c.hashline, &c.lib, &c.hash, &c.basis);
    let err = template_error;
    let files = vec![
        ("Cargo.toml", CargoToml { banner: hashline, gamma: float(o.gamma), robust: robust_table(&o.robust), pole: o.shift.to_string(), compensator: o.compensator, scheme: o.scheme.name(), description: description(o.scheme), basis, crate_name: o.crate_name, model: o.model_path, model_hash: hash, condition: o.condition, sample_time: &float(o.sample_time), c_api: o.c_api }.render().map_err(err)?),
        ("README.md", Readme { banner: hashline, what: if lib_rs.rotors { "The MRAC of Ch. 9 behind the control distributor C_d, with the failure-signal basis in the regressor," } else { "The state-feedback output-tracking MRAC of Ch. 6–7" }, crate_name: o.crate_name, model: o.model_path, condition: o.condition, hash, rotors: lib_rs.rotors, c_api: o.c_api, lib }.render().map_err(err)?),
        ("src/constants.rs", c.constants_rs.clone()),
        ("src/lib.rs", LibRs { banner: rs, ..lib_rs }.render().map_err(err)?),
        ("tests/closed_loop.rs", ClosedLoopRs { banner: rs, lib, rotors: lib_rs.rotors, compensator: lib_rs.compensator, modified: o.robust.dead_zone > 0.0 || o.robust.sigma > 0.0 || o.robust.radius > 0.0 }.render().map_err(err)?),
    ];
    Ok(finish(files))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_non_finite_literal_is_refused_by_constant_name() {
        let ok = scalar("A", vec![], "1e300".into(), None);
        let flags = Constant {
            name: "F".into(),
            doc: vec![],
            ty: "[bool; 1]".into(),
            value: Value::List(vec![Value::Leaf("false".into())]),
            exact: None,
        };
        assert!(check_finite(&[ok.clone(), flags]).is_ok());
        for lit in ["inf", "-inf", "NaN"] {
            let c = Constant {
                name: "B".into(),
                doc: vec![],
                ty: "[f64; 2]".into(),
                value: Value::List(vec![Value::Leaf("1.0".into()), Value::Leaf(lit.into())]),
                exact: None,
            };
            let e = check_finite(&[ok.clone(), c]).expect_err(lit);
            assert!(
                e.0.starts_with(&format!("constant B would be {lit}, not a finite f64")),
                "{e}"
            );
        }
    }
}

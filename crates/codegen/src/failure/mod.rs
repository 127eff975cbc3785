//! The `failure` scheme (Ch. 8): adaptive actuator failure compensation for a known
//! plant, v = Σ χ_i Λ_i Θ*ᵀ ω + Υ θ (8.31) with the laws (8.48)–(8.50).
//! Owns: the exact design (Λ_i per compensable pattern, Θ*), its constants and the
//! crate's files. Does not know: files or the command line.

mod design;
mod reference;

pub use design::{FailureDesign, failure_design};
pub use reference::{FailureGains, FailureReference};

use crate::constant::{Constant, Source, Value, exact_matrix, scalar, usize_const};
use crate::files::{Common, finish, template_error};
use crate::literal::{float, fnv1a64};
use crate::mrac::{basis_constants, filter_constants, plant_constants, trim_constants};
use crate::{CodegenError, Options};
use askama::Template;
use rotorproof_airframe::Airframe;
use rotorproof_field::{Q, Q23};
use rotorproof_matrix::Matrix;

pub(crate) fn generate(
    o: &Options<'_>,
    a: &Airframe,
) -> Result<Vec<(String, String)>, CodegenError> {
    if let Some(w) = o
        .basis_frequencies
        .iter()
        .find(|w| !(w.is_finite() && **w > 0.0))
    {
        return Err(CodegenError(format!(
            "basis frequency {w}: must be positive and finite (rad/s)"
        )));
    }
    if o.compensator {
        return Err(CodegenError(
            "compensator: the failure scheme is designed for the plant without W_c (Ch. 8)".into(),
        ));
    }
    if o.gamma != 1.0 {
        return Err(CodegenError("gamma: the failure scheme bakes its own measured gains (GAMMA_LAMBDA, GAMMA_CHI, GAMMA_UPSILON)".into()));
    }
    let d = failure_design(a, o)?;
    let src = Source {
        path: o.model_path,
        hash: fnv1a64(o.model_text),
        condition: o.condition,
    };
    let constants = failure_constants(&d, &src, o.sample_time, o.basis_frequencies);
    render(o, &d, &constants, &src)
}

fn leaf23(q: &Q23) -> Value {
    Value::Leaf(float(crate::literal::nearest_f64(q)))
}

fn matrix23(m: &Matrix<Q23>) -> Value {
    Value::List(
        (0..m.rows())
            .map(|i| Value::List((0..m.cols()).map(|j| leaf23(&m[(i, j)])).collect()))
            .collect(),
    )
}

/// Every constant of the `failure` crate, computed from the exact design.
pub fn failure_constants(
    d: &FailureDesign,
    src: &Source<'_>,
    t: f64,
    basis: &[f64],
) -> Vec<Constant> {
    let m = &d.mrac;
    let mut c = dimension_constants(d, src, t, basis);
    c.push(crate::mrac::reference_scale(m, src));
    c.extend(basis_constants(basis, t, src));
    c.extend(trim_constants(m, src));
    c.push(trim_rotor_constant(d, src));
    c.extend(crate::distributed::range_constants(&d.f_min, &d.f_max, src));
    c.push(crate::shaping::rate_limit_constant(&d.rate_limit, src));
    c.extend(plant_constants(m, src, t));
    c.push(ca_constant(d, src));
    c.push(patterns_constant(d, src));
    c.push(lambdas_constant(d, src));
    c.extend(matching_constants(d, src));
    c.extend(filter_constants(m, src, t));
    c.extend(gain_constants(src));
    c
}

/// The dimensions, the sample time and the reference model's a.
fn dimension_constants(
    d: &FailureDesign,
    src: &Source<'_>,
    t: f64,
    basis: &[f64],
) -> Vec<Constant> {
    let m = &d.mrac;
    let (n, mo, nr, npat, k) = (
        m.states(),
        m.outputs(),
        d.rotors(),
        d.patterns.len(),
        m.kmax(),
    );
    let q = 1 + 2 * basis.len();
    vec![
        usize_const(
            "N",
            "Plant states (deviations from the trim), x of (8.1).",
            n,
            src,
        ),
        usize_const(
            "M",
            "Wrench inputs w = C_a u = outputs y of (8.1) (F_z, T_x, T_y, T_z).",
            mo,
            src,
        ),
        usize_const(
            "NR",
            "Rotors: u of (8.1) holds the rotor thrust deviations.",
            nr,
            src,
        ),
        usize_const(
            "NPAT",
            "Patterns N + 1 in (8.31): sigma_0 = no failure, then the compensable patterns compensated.",
            npat,
            src,
        ),
        usize_const(
            "P",
            "Regressor length N + M: omega = [x; r] of (8.31).",
            n + mo,
            src,
        ),
        usize_const(
            "Q",
            "Basis length 1 + 2 NF: theta(t) = (1, sin w_1 t, cos w_1 t, ...) of (8.11), (8.31).",
            q,
            src,
        ),
        usize_const(
            "K",
            "Filter order: k_max = max_i deg xi_m,ii, the degree of f_h (8.40).",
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
                src.line("eq. (8.7)"),
            ],
            crate::literal::rust_f64(&m.shift),
            Some(vec![m.shift.clone()]),
        ),
    ]
}

/// TRIM_ROTOR: the rotor thrusts at trim.
fn trim_rotor_constant(d: &FailureDesign, src: &Source<'_>) -> Constant {
    let nr = d.rotors();
    let trim = d.trim_rotor();
    Constant {
        name: "TRIM_ROTOR".into(),
        doc: vec![
            "Rotor thrusts at trim, Lambda_0 w_o (exact in Q(sqrt2, sqrt3), rounded): C_a TRIM_ROTOR = TRIM_INPUT.".into(),
            "The controller's command is a deviation from it.".into(),
            src.line("eqs. (8.1), (8.8)"),
        ],
        ty: format!("[f64; {nr}]"),
        value: Value::List(trim.iter().map(leaf23).collect()),
        exact: trim.iter().map(Q23::to_q).collect(),
    }
}

/// CA: the effectiveness matrix.
fn ca_constant(d: &FailureDesign, src: &Source<'_>) -> Constant {
    let (mo, nr) = (d.mrac.outputs(), d.rotors());
    Constant {
        name: "CA".into(),
        doc: vec![
            "C_a (M x NR): wrench (F_z, T_x, T_y, T_z) per unit rotor thrust, exact, rounded."
                .into(),
            src.line("eqs. (3.34), (8.1)"),
        ],
        ty: format!("[[f64; {nr}]; {mo}]"),
        value: matrix23(&d.ca),
        exact: d.ca.as_slice().iter().map(Q23::to_q).collect(),
    }
}

/// PATTERNS: the failed rotors of each compensated pattern.
fn patterns_constant(d: &FailureDesign, src: &Source<'_>) -> Constant {
    let (nr, npat) = (d.rotors(), d.patterns.len());
    let pat_doc = d
        .patterns
        .iter()
        .enumerate()
        .map(|(i, p)| format!("  pattern {i}: failed rotors {p}"))
        .collect::<Vec<_>>();
    let mut doc = vec![
        "Failed rotors of each pattern sigma_i (true = failed), rotors from 1 in the comments:"
            .to_string(),
    ];
    doc.extend(pat_doc);
    doc.push(src.line("the exact compensability analysis of Ch. 5, eq. (8.10)"));
    Constant {
        name: "PATTERNS".into(),
        doc,
        ty: format!("[[bool; {nr}]; {npat}]"),
        value: Value::List(
            d.patterns
                .iter()
                .map(|p| {
                    Value::List(
                        (0..nr)
                            .map(|j| Value::Leaf((p.0 >> j & 1 == 1).to_string()))
                            .collect(),
                    )
                })
                .collect(),
        ),
        exact: None,
    }
}

/// LAMBDAS: Λ_i per pattern.
fn lambdas_constant(d: &FailureDesign, src: &Source<'_>) -> Constant {
    let (mo, nr, npat) = (d.mrac.outputs(), d.rotors(), d.patterns.len());
    let all: Option<Vec<Q>> = d
        .lambdas
        .iter()
        .flat_map(|l| l.as_slice().iter().map(Q23::to_q))
        .collect();
    Constant {
        name: "LAMBDAS".into(),
        doc: vec![
            "Lambda_i (NR x M) per pattern: the minimum-norm solution of C_a (I - sigma_i) Lambda_i = I, checked".into(),
            "exactly in Q(sqrt2, sqrt3) by the generator; rows of failed rotors are zero. Rounded.".into(),
            src.line("eqs. (8.13), (8.20)-(8.25)"),
        ],
        ty: format!("[[[f64; {mo}]; {nr}]; {npat}]"),
        value: Value::List(d.lambdas.iter().map(matrix23).collect()),
        exact: all,
    }
}

/// KP, KP_INV and THETA_STAR_T: the high-frequency gain and the known matching gains.
fn matching_constants(d: &FailureDesign, src: &Source<'_>) -> Vec<Constant> {
    let m = &d.mrac;
    let kp_inv = m.kr.clone();
    vec![
        exact_matrix(
            "KP",
            vec![
                "K_p, the high-frequency gain of xi_m(s) C (sI - A)^-1 B, exact, rounded.".into(),
                src.line("eq. (8.6)"),
            ],
            &m.kp,
        ),
        exact_matrix(
            "KP_INV",
            vec![
                "K_p^-1 = K_r*: scales the filtered error e_bar.".into(),
                src.line("eqs. (8.5), (8.40)"),
            ],
            &kp_inv,
        ),
        exact_matrix(
            "THETA_STAR_T",
            vec![
                "Theta*^T = [K_x*^T | K_r*] (M x P), known: C (sI - A - B K_x*^T)^-1 B K_r* = W_m, K_r* = K_p^-1,".into(),
                "checked exactly by the generator; rounded.".into(),
                src.line("eqs. (8.4)-(8.5), (8.31)"),
            ],
            &d.theta_star_t(),
        ),
    ]
}

fn gain_constants(src: &Source<'_>) -> Vec<Constant> {
    let g = |name: &str, v: f64, what: &str, eq: &str| {
        let doc = vec![
            format!(
                "{what}: the text leaves it free; chosen by measurement (tests/closed_loop.rs)."
            ),
            src.line(eq),
        ];
        scalar(name, doc, float(v), None)
    };
    vec![
        g(
            "GAMMA_LAMBDA",
            GAMMA_LAMBDA,
            "gamma_lambda_j (equal for every j), gain of the lambda law",
            "eq. (8.48)",
        ),
        g(
            "GAMMA_CHI",
            GAMMA_CHI,
            "gamma_chi_i (equal for every i), gain of the chi law",
            "eq. (8.49)",
        ),
        g(
            "GAMMA_UPSILON",
            GAMMA_UPSILON,
            "gamma_Upsilon, scalar gain of the Upsilon law (the text has 1)",
            "eq. (8.50)",
        ),
    ]
}

// Measured on hexa NNPPNP at hover, 1 kHz (tests/closed_loop.rs of the crate):
// without failure the sampled loop tracks W_m within 2 T for γ_Υ ≤ 2e3 (5e-4 m at
// 1e3, 1.2e-3 m at 2e3, 8.6e-3 m at 3e3, ~10 m at 1e4: the explicit Euler step of the
// normalised gradient loses stability); γ_χ = 1e3 diverged on some failure seeds.
// After a failure m² grows with |η|² ≈ |x|², so larger gains would adapt faster.
/// The gains the crate bakes as `Gains::DEFAULT`.
pub const DEFAULT_GAINS: FailureGains = FailureGains {
    lambda: GAMMA_LAMBDA,
    chi: GAMMA_CHI,
    upsilon: GAMMA_UPSILON,
    allocate: true,
    shape: true,
};

const GAMMA_LAMBDA: f64 = 100.0;
const GAMMA_CHI: f64 = 100.0;
const GAMMA_UPSILON: f64 = 1000.0;

#[derive(Template)]
#[template(path = "failure/lib.rs", escape = "none")]
struct LibRs<'a> {
    banner: &'a str,
    model: &'a str,
    condition: &'a str,
}

#[derive(Template)]
#[template(path = "failure/closed_loop.rs", escape = "none")]
struct ClosedLoopRs<'a> {
    banner: &'a str,
    lib: &'a str,
}

#[derive(Template)]
#[template(path = "failure/Cargo.toml", escape = "none")]
struct CargoToml<'a> {
    banner: &'a str,
    crate_name: &'a str,
    model: &'a str,
    model_hash: &'a str,
    condition: &'a str,
    sample_time: &'a str,
    patterns: &'a str,
    basis: &'a str,
    pole: String,
    c_api: bool,
}

#[derive(Template)]
#[template(path = "failure/README.md", escape = "none")]
struct Readme<'a> {
    banner: &'a str,
    crate_name: &'a str,
    model: &'a str,
    condition: &'a str,
    hash: &'a str,
    patterns: &'a str,
    c_api: bool,
    lib: &'a str,
}

fn render(
    o: &Options<'_>,
    d: &FailureDesign,
    constants: &[Constant],
    src: &Source<'_>,
) -> Result<Vec<(String, String)>, CodegenError> {
    let c = Common::new(o, constants, src)?;
    let (rs, hashline, lib, hash, basis) = (&c.rs, &c.hashline, &c.lib, &c.hash, &c.basis);
    let err = template_error;
    // TOML: `--patterns` as the CLI takes it, only when given (absent: every
    // compensable pattern), and `--basis`.
    let patterns = match o.patterns {
        None => String::new(),
        Some(_) => format!(
            "\npatterns = \"{}\"",
            d.patterns
                .iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>()
                .join(",")
        ),
    };
    let shown = d
        .patterns
        .iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join(" ");
    let st = float(o.sample_time);
    let files = vec![
        (
            "Cargo.toml",
            CargoToml {
                banner: hashline,
                crate_name: o.crate_name,
                model: o.model_path,
                model_hash: hash,
                condition: o.condition,
                sample_time: &st,
                patterns: &patterns,
                basis,
                pole: o.shift.to_string(),
                c_api: o.c_api,
            }
            .render()
            .map_err(err)?,
        ),
        (
            "README.md",
            Readme {
                banner: hashline,
                crate_name: o.crate_name,
                model: o.model_path,
                condition: o.condition,
                hash,
                patterns: &shown,
                c_api: o.c_api,
                lib,
            }
            .render()
            .map_err(err)?,
        ),
        ("src/constants.rs", c.constants_rs.clone()),
        (
            "src/lib.rs",
            LibRs {
                banner: rs,
                model: o.model_path,
                condition: o.condition,
            }
            .render()
            .map_err(err)?,
        ),
        (
            "tests/closed_loop.rs",
            ClosedLoopRs { banner: rs, lib }.render().map_err(err)?,
        ),
    ];
    Ok(finish(files))
}

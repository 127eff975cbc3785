//! The `mrac` scheme (Ch. 6–7): every constant of an MRAC-family crate, computed
//! from the exact design, and the files of templates/mrac/ (also the `distributed`
//! scheme's).

use crate::bank::{Bank, bank, ebar_bank};
use crate::constant::{
    Constant, Source, Value, exact_matrix, f64_matrix_value, row_value, scalar, usize_const,
};
use crate::design::MracDesign;
use crate::discrete::zoh;
use crate::files::{Common, finish, template_error};
use crate::literal::{float, fnv1a64, rust_f64};
use crate::robust::Robust;
use crate::{CodegenError, Options, Scheme};
use askama::Template;
use nalgebra::DMatrix;
use rotorproof_airframe::Airframe;
use rotorproof_field::Q;

/// The files of an `mrac` crate.
pub(crate) fn generate(
    o: &Options<'_>,
    airframe: &Airframe,
) -> Result<Vec<(String, String)>, CodegenError> {
    let design = o.mrac_design(airframe)?;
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
    let dense = crate::literal::dense;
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

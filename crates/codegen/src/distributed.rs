//! The `distributed` scheme (Ch. 9): the MRAC of Ch. 7 behind the fixed control
//! distributor C_d, with the failure-signal basis β(t) in the regressor. The
//! controller never learns which rotor failed: (9.45)–(9.47) adapt Θ, θ_i, Ψ.

use crate::constant::{Constant, Source, Value, usize_const};
use crate::design::MracDesign;
use crate::literal::{float, fnv1a64, nearest_f64};
use crate::mrac::{LibRs, mrac_constants, render_scheme};
use crate::robust::Robust;
use crate::{CodegenError, Options};
use rotorproof_airframe::Airframe;
use rotorproof_failures::{Pattern, analyze, default_max_failures, distributor};
use rotorproof_field::{Field, OrderedField, Q, Q23};
use rotorproof_matrix::Matrix;

/// What the distributed crate bakes in beyond the MRAC design, exact.
#[derive(Clone, Debug)]
pub struct DistributedDesign {
    pub mrac: MracDesign,
    /// C_a (M × NR) and C_d (NR × M) with C_a·C_d = I (9.10).
    pub ca: Matrix<Q23>,
    pub cd: Matrix<Q23>,
    /// Compensable patterns for which C_a(I − σ)C_d is nonsingular (Prop. 4, (9.14)).
    pub covered: Vec<Pattern>,
    /// Compensable patterns for which it is singular: the distributor cannot serve them.
    pub uncovered: Vec<Pattern>,
    /// Each rotor's thrust range from the model (`None`: no upper limit).
    pub f_min: Vec<Q>,
    pub f_max: Vec<Option<Q>>,
    /// The reference channels' rate limits ([`crate::shaping`]).
    pub rate_limit: Vec<Q23>,
}

impl DistributedDesign {
    pub fn rotors(&self) -> usize {
        self.ca.cols()
    }

    /// Whether the crate's estimation error uses the clipped thrusts: asked for, and no
    /// W_c sits between the command and the rotors.
    pub fn saturation_aware(&self, r: &Robust) -> bool {
        r.saturation_aware && self.mrac.compensator.is_none()
    }

    /// TRIM_ROTOR = C_d·u_o: the rotor thrusts that produce the trim wrench.
    pub fn trim_rotor(&self) -> Vec<Q23> {
        let u: Vec<Q23> = self
            .mrac
            .trim_inputs
            .iter()
            .cloned()
            .map(Q23::from)
            .collect();
        (0..self.rotors())
            .map(|j| {
                (0..u.len()).fold(Q23::zero(), |s, i| {
                    s + self.cd[(j, i)].clone() * u[i].clone()
                })
            })
            .collect()
    }
}

/// The design at `condition`: the MRAC design of the wrench plant, which is the
/// plant through C_a·C_d = I, and the distributor checked exactly.
pub fn distributed_design(
    a: &Airframe,
    o: &Options<'_>,
) -> Result<DistributedDesign, CodegenError> {
    let mrac = o.mrac_design(a)?;
    let ca = a.effectiveness();
    let cd = distributor(a).ok_or_else(|| CodegenError("C_a has no right inverse: no distributor C_d exists (fewer than four independent wrench directions)".into()))?;
    let product = &ca * &cd;
    if product != Matrix::identity(ca.rows()) {
        return Err(CodegenError(
            "the model's distributor does not satisfy C_a C_d = I (9.10)".into(),
        ));
    }
    let analysis = analyze(a, default_max_failures(a))
        .map_err(|e| CodegenError(format!("failure analysis: {}", e.0)))?;
    let (mut covered, mut uncovered) = (Vec::new(), Vec::new());
    for v in analysis.compensable() {
        let masked = rotorproof_failures::masked_effectiveness(&ca, v.pattern);
        let det = (&masked * &cd).determinant();
        if det.is_zero() {
            uncovered.push(v.pattern)
        } else {
            covered.push(v.pattern)
        }
    }
    let mut d = DistributedDesign {
        mrac,
        ca,
        cd,
        covered,
        uncovered,
        f_min: a.rotors.iter().map(|r| r.f_min.clone()).collect(),
        f_max: a.rotors.iter().map(|r| r.f_max.clone()).collect(),
        rate_limit: Vec::new(),
    };
    d.rate_limit =
        crate::shaping::rate_limits(&d.mrac, &d.cd, &d.trim_rotor(), &d.f_min, &d.f_max)?;
    Ok(d)
}

fn q23_matrix(name: &str, doc: Vec<String>, m: &Matrix<Q23>) -> Constant {
    let rows = (0..m.rows()).map(|i| {
        Value::List(
            (0..m.cols())
                .map(|j| Value::Leaf(float(nearest_f64(&m[(i, j)]))))
                .collect(),
        )
    });
    Constant {
        name: name.into(),
        doc,
        ty: format!("[[f64; {}]; {}]", m.cols(), m.rows()),
        value: Value::List(rows.collect()),
        exact: None,
    }
}

/// The MRAC constants (with β) and C_a, C_d, TRIM_ROTOR.
pub fn distributed_constants(
    d: &DistributedDesign,
    src: &Source<'_>,
    t: f64,
    basis: &[f64],
    gamma: f64,
    robust: &Robust,
) -> Vec<Constant> {
    let nr = d.rotors();
    let mut c = mrac_constants(
        &d.mrac,
        src,
        t,
        basis,
        gamma,
        robust,
        d.saturation_aware(robust),
    );
    c.push(usize_const(
        "NR",
        "Rotors: the length of the command v = C_d u_c.",
        nr,
        src,
    ));
    c.push(q23_matrix(
        "CA",
        vec![
            "C_a: rotor thrusts -> wrench (F_z, T_x, T_y, T_z), exact in Q(sqrt2, sqrt3), rounded."
                .into(),
            src.line("eq. (3.39), derived from the geometry"),
        ],
        &d.ca,
    ));
    let cd_doc = vec![
        "C_d: the distributor v = C_d u_c with C_a C_d = I, the model's own or the minimum-norm right".into(),
        "inverse of C_a; C_a(I - sigma)C_d is nonsingular for every compensable pattern it covers (Prop. 4).".into(),
        src.line("eqs. (9.8)-(9.10), (9.14)"),
    ];
    c.push(q23_matrix("CD", cd_doc, &d.cd));
    let trim = d.trim_rotor();
    c.push(Constant {
        name: "TRIM_ROTOR".into(),
        doc: vec![
            "Rotor thrusts at the trim, C_d u_o (exact, rounded): thrust_j = TRIM_ROTOR\\[j] + v\\[j]."
                .into(),
            src.line("eq. (9.8)"),
        ],
        ty: format!("[f64; {nr}]"),
        value: Value::List(
            trim.iter()
                .map(|q| Value::Leaf(float(nearest_f64(q))))
                .collect(),
        ),
        exact: None,
    });
    c.push(patterns_constant(d, src));
    c.extend(range_constants(&d.f_min, &d.f_max, src));
    c.push(crate::shaping::rate_limit_constant(&d.rate_limit, src));
    c
}

/// F_MIN, F_MAX: each rotor's thrust range from the model (f64::MAX: no limit).
pub(crate) fn range_constants(f_min: &[Q], f_max: &[Option<Q>], src: &Source<'_>) -> Vec<Constant> {
    let nr = f_min.len();
    let list = |v: Vec<f64>| Value::List(v.into_iter().map(|x| Value::Leaf(float(x))).collect());
    let lo = f_min.iter().map(Q::to_f64).collect();
    let hi = f_max
        .iter()
        .map(|f| f.as_ref().map_or(f64::MAX, Q::to_f64))
        .collect();
    let doc = |what: &str| {
        vec![
            format!("{what} thrust of each rotor in N (exact, rounded; f64::MAX: no limit)."),
            src.line("the model's rotors"),
        ]
    };
    vec![
        Constant {
            name: "F_MIN".into(),
            doc: doc("Least"),
            ty: format!("[f64; {nr}]"),
            value: list(lo),
            exact: None,
        },
        Constant {
            name: "F_MAX".into(),
            doc: doc("Largest"),
            ty: format!("[f64; {nr}]"),
            value: list(hi),
            exact: None,
        },
    ]
}

/// The compensable patterns C_d serves, as rotor masks: what the tests fail.
fn patterns_constant(d: &DistributedDesign, src: &Source<'_>) -> Constant {
    let nr = d.rotors();
    let masks = d.covered.iter().map(|p| {
        Value::List(
            (0..nr)
                .map(|j| Value::Leaf((p.0 >> j & 1 == 1).to_string()))
                .collect(),
        )
    });
    Constant {
        name: "COMPENSABLE".into(),
        doc: vec![
            "Failure patterns (true = failed rotor) the analysis calls compensable and for which"
                .into(),
            "C_a(I - sigma)C_d is nonsingular, decided exactly.".into(),
            src.line("Ch. 5 and eq. (9.14)"),
        ],
        ty: format!("[[bool; {nr}]; {}]", d.covered.len()),
        value: Value::List(masks.collect()),
        exact: None,
    }
}

pub(crate) fn generate(
    o: &Options<'_>,
    a: &Airframe,
) -> Result<Vec<(String, String)>, CodegenError> {
    let d = distributed_design(a, o)?;
    if !d.uncovered.is_empty() {
        let list: Vec<String> = d
            .uncovered
            .iter()
            .map(|p| format!("{:?}", p.failed()))
            .collect();
        return Err(CodegenError(format!(
            "C_a(I - sigma)C_d is singular for the compensable pattern(s) {}: this distributor cannot serve them (9.14)",
            list.join(", ")
        )));
    }
    let source = Source {
        path: o.model_path,
        hash: fnv1a64(o.model_text),
        condition: o.condition,
    };
    let constants = distributed_constants(
        &d,
        &source,
        o.sample_time,
        o.basis_frequencies,
        o.gamma,
        &o.robust,
    );
    let lib = LibRs {
        banner: "",
        model: o.model_path,
        condition: o.condition,
        rotors: true,
        compensator: d.mrac.compensator.is_some(),
    };
    render_scheme(o, &constants, &source, lib)
}

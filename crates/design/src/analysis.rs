//! The design conditions of one airframe at every condition of its envelope.

use crate::display::{matrix_strings, poly_matrix_strings};
use crate::params::airframe_model;
use crate::point::condition_path;
use crate::point::{ResolvedAngle, ResolvedCondition, resolve};
use rotorproof_airframe::{Airframe, WRENCH_ROWS_4};
use rotorproof_dynamics::{Model, RatFunc, linearize, residual};
use rotorproof_failures::{Pattern, Ranges, Unreachable, thrust_ranges, unreachable};
use rotorproof_field::{Field, OrderedField, Q, Q23};
use rotorproof_interactor::{
    DesignReport, Interactor, StateSpace, closed_loop_matches, design_conditions, lds,
    left_interactor_with_shift, nominal_matching, sign_pattern,
};
use rotorproof_json::PathError;
use rotorproof_matrix::Matrix;
use rotorproof_poly::Poly;
use std::collections::BTreeMap;

/// The a of d_i(s) = (s + a)^{k_i}, as the dissertation's (4.10) uses.
pub fn default_shift() -> Q {
    Q::one()
}

/// The verdicts of (A1)–(A4) (dissertation §2.3), each from an exact computation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Assumptions {
    /// (A1): every root of z(s) = det[[sI − A, −B], [C, 0]] in the open left
    /// half plane (Routh–Hurwitz; a nonzero constant z has no finite zeros).
    pub minimum_phase: bool,
    /// (A2): (A, B) stabilizable ...
    pub stabilizable: bool,
    /// ... and (A, C) detectable.
    pub detectable: bool,
    /// (A3): G(s) full rank with a modified left interactor.
    pub full_rank: bool,
    /// (A4): every leading principal minor of K_p nonzero.
    pub minors_nonzero: bool,
    /// The trim wrench lies strictly inside what the rotors can produce
    /// ([`ConditionReport::infeasible`]). (A1)–(A4) are facts about the
    /// linearization at the point; at a point the aircraft cannot be in they
    /// do not hold for it, whatever the linear model says.
    pub trim_feasible: bool,
}

impl Assumptions {
    /// The verdicts of (A1)–(A4) on the linearization, under their report
    /// names (the trim's feasibility is separate: [`Assumptions::all_hold`]).
    pub fn named(&self) -> [(&'static str, bool); 5] {
        [
            ("A1_minimum_phase", self.minimum_phase),
            ("A2_stabilizable", self.stabilizable),
            ("A2_detectable", self.detectable),
            ("A3_full_rank", self.full_rank),
            ("A4_minors_nonzero", self.minors_nonzero),
        ]
    }

    /// The trim is feasible and (A1)–(A4) hold.
    pub fn all_hold(&self) -> bool {
        self.trim_feasible && self.named().iter().all(|(_, v)| *v)
    }

    fn of(r: &DesignReport<Q>, trim_feasible: bool) -> Assumptions {
        Assumptions {
            minimum_phase: r.minimum_phase,
            stabilizable: r.stabilizable,
            detectable: r.detectable,
            full_rank: r.interactor.is_ok(),
            minors_nonzero: r.minors_nonzero,
            trim_feasible,
        }
    }
}

/// The plant driven through the rotors, u = C_a·C_d·v: what the adaptive
/// controller of Ch. 9 sees with the distributor C_d in front of C_a.
#[derive(Clone, Debug, PartialEq)]
pub struct DistributorPlant {
    /// C_a·C_d = I: then B·C_a·C_d = B and nothing changes.
    pub right_inverse: bool,
    /// The interactor of (A, B·C_a·C_d, C) equals the wrench plant's, K_p included.
    pub same_interactor: bool,
    pub diagonal: bool,
    /// Signs of the leading principal minors of its K_p ("" without an interactor).
    pub kp_minor_signs: String,
}

/// Everything derived at one operating condition. Exact values are kept
/// typed and also rendered as strings; doubles are for display.
#[derive(Clone, Debug, PartialEq)]
pub struct ConditionReport {
    pub name: String,
    /// The model file's `kind`.
    pub kind: &'static str,
    /// (φ, θ, ψ) as analysed.
    pub attitude: [ResolvedAngle; 3],
    /// Trim velocity (ẋ_E, ẏ_E, ż_E), m/s.
    pub velocity: [Q; 3],
    /// Input names (F_z, T_x, T_y, T_z) and their trim values.
    pub input_names: Vec<String>,
    pub trim_inputs: Vec<Q>,
    /// Why the trim wrench is not strictly inside the set the rotors can
    /// produce with thrusts in [f_min, f_max] (negative total thrust, more than
    /// the rotors give, …); `None`: the condition is feasible.
    pub infeasible: Option<Unreachable>,
    /// Rotor thrusts C_d·u_o the distributor assigns to the trim (rotor 1
    /// first); `None` without a distributor. A feasible trim may still put a
    /// rotor outside [f_min, f_max] through a fixed C_d.
    pub rotor_thrusts: Option<Vec<Q23>>,
    pub output_names: Vec<String>,
    /// Approximations made to reach an exact point.
    pub notes: Vec<String>,
    /// The linearized plant (A, B, C) over Q, inputs (F_z, T_x, T_y, T_z).
    pub plant: StateSpace<Q>,
    /// ξ_m and K_p; `None` when G(s) is not full rank.
    pub interactor: Option<Interactor<Q>>,
    /// Why there is no interactor.
    pub interactor_error: Option<String>,
    /// ξ_m entries as exact strings ("(s+1)^4", "-177/868*(s+1)^4").
    pub interactor_strings: Vec<Vec<String>>,
    pub kp_exact: Vec<Vec<String>>,
    pub kp_value: Vec<Vec<f64>>,
    /// Δ_1..Δ_M of K_p, exact, and their signs ("+---").
    pub minors: Vec<Q>,
    pub minor_signs: String,
    /// z(s) of (A1), exact.
    pub zero_polynomial: Poly<Q>,
    pub assumptions: Assumptions,
    /// The same plant through C_a and the distributor; `None` when C_a has
    /// no right inverse (fewer than four independent wrench directions).
    pub distributor: Option<DistributorPlant>,
    /// The nominal controller (6.12)–(6.18); `None` without an interactor.
    pub nominal: Option<NominalReport>,
}

/// The nominal matching parameters of (6.13), (6.18) and the LDS signs of (7.43).
#[derive(Clone, Debug, PartialEq)]
pub struct NominalReport {
    /// K_r* = K_p⁻¹, exact.
    pub kr_exact: Vec<Vec<String>>,
    /// k_f* of (6.18) in the moving-nominal convention: the offset is
    /// f(x_o, u_o) − (ξ̇_o, 0, …, 0), the deviation from the nominal motion
    /// x_o + ξ̇_o·t, which is exactly zero at a trim, so k_f* = 0.
    pub kf_exact: Option<Vec<String>>,
    /// k_f* with the text's f_o = f(x_o, u_o) of (3.14), (6.9): the deviation
    /// from the fixed point x_o, whose position rows are ξ̇_o; k_f* then
    /// holds the linear model's output at y_o, against the nominal motion.
    pub kf_text_exact: Option<Vec<String>>,
    /// C(sI − A − B·K_x*ᵀ)⁻¹·B·K_r* = ξ_m(s)⁻¹, checked over Q(s).
    pub closed_loop_is_reference_model: bool,
    /// Signs of D_s in K_p = L_s·D_s·S (γ_k = 1): the signs the adaptive laws use.
    pub ds_signs: String,
}

/// K_x*, K_r*, k_f* (both conventions) at the point, and the exact check
/// that they match W_m = ξ_m⁻¹.
fn nominal(
    plant: &StateSpace<Q>,
    x: &Interactor<Q>,
    offset: &Matrix<Q>,
    text_offset: &Matrix<Q>,
) -> Option<NominalReport> {
    let m = nominal_matching(plant, x, offset)?;
    let kf_text = nominal_matching(plant, x, text_offset).and_then(|t| t.kf);
    let strings = |k: &Matrix<Q>| k.as_slice().iter().map(ToString::to_string).collect();
    let ones = vec![Q::from(1); x.kp.rows()];
    let ds_signs = lds(&x.kp, &ones)
        .map(|l| l.ds_signs().iter().map(|s| s.symbol()).collect())
        .unwrap_or_default();
    Some(NominalReport {
        kr_exact: matrix_strings(&m.kr),
        kf_exact: m.kf.as_ref().map(strings),
        kf_text_exact: kf_text.as_ref().map(strings),
        closed_loop_is_reference_model: closed_loop_matches(plant, x, &m),
        ds_signs,
    })
}

impl ConditionReport {
    pub fn diagonal(&self) -> bool {
        self.interactor.as_ref().is_some_and(|x| x.diagonal)
    }

    pub fn row_degrees(&self) -> Vec<usize> {
        self.interactor
            .as_ref()
            .map(|x| x.row_degrees.clone())
            .unwrap_or_default()
    }

    pub fn kp(&self) -> Option<&Matrix<Q>> {
        self.interactor.as_ref().map(|x| &x.kp)
    }

    /// (φ, θ, ψ) in radians, for display.
    pub fn angles_rad(&self) -> [f64; 3] {
        self.attitude.clone().map(|a| a.radians())
    }

    /// The exact half-angle tangents of (φ, θ, ψ) as strings ("3/59").
    pub fn half_tans(&self) -> [String; 3] {
        self.attitude.clone().map(|a| a.half_tan.to_string())
    }

    /// Assumption name → verdict.
    pub fn assumptions_map(&self) -> BTreeMap<&'static str, bool> {
        self.assumptions.named().into_iter().collect()
    }

    /// The trim wrench is strictly inside what the rotors can produce.
    pub fn feasible(&self) -> bool {
        self.infeasible.is_none()
    }
}

/// Analyses every condition of `a`'s envelope, in order.
pub fn analyze_envelope(a: &Airframe) -> Result<Vec<ConditionReport>, PathError> {
    if a.envelope.conditions.is_empty() {
        return Ok(Vec::new());
    }
    let model =
        airframe_model(a).map_err(|e| PathError::new("", format!("model parameters: {e}")))?;
    let rotors = Rotors::of(a);
    (0..a.envelope.conditions.len())
        .map(|i| analyze_condition(&model, a, i, &rotors))
        .collect()
}

/// What the rotors can do, shared by every condition: C_a, the limit, C_d.
struct Rotors {
    ca: Matrix<Q23>,
    ranges: Option<Ranges>,
    distributor: Option<Matrix<Q23>>,
    /// C_a·C_d.
    through: Option<Matrix<Q23>>,
}

impl Rotors {
    fn of(a: &Airframe) -> Rotors {
        let ca = a.effectiveness();
        let distributor = rotorproof_failures::distributor(a);
        let through = distributor.as_ref().and_then(|cd| ca.checked_mul(cd).ok());
        Rotors {
            ca,
            ranges: thrust_ranges(a),
            distributor,
            through,
        }
    }

    /// The trim inputs as a wrench in C_a's row order (F_z, T_x, T_y, T_z).
    fn wrench(names: &[String], u: &[Q], path: &str) -> Result<[Q23; 4], PathError> {
        let at = |row: &str| {
            names
                .iter()
                .position(|n| n == row)
                .map(|i| Q23::from(u[i].clone()))
                .ok_or_else(|| {
                    PathError::new(
                        path,
                        format!(
                            "internal: trim has no input {row} (has {})",
                            names.join(", ")
                        ),
                    )
                })
        };
        Ok([
            at(WRENCH_ROWS_4[0])?,
            at(WRENCH_ROWS_4[1])?,
            at(WRENCH_ROWS_4[2])?,
            at(WRENCH_ROWS_4[3])?,
        ])
    }

    fn thrusts(&self, w: &[Q23; 4]) -> Option<Vec<Q23>> {
        let cd = self.distributor.as_ref()?;
        let f = cd.checked_mul(&Matrix::column(w.to_vec())).ok()?;
        Some(f.as_slice().to_vec())
    }
}

fn analyze_condition(
    model: &Model,
    a: &Airframe,
    index: usize,
    rotors: &Rotors,
) -> Result<ConditionReport, PathError> {
    let path = condition_path(index);
    let resolved = resolve(a, index)?;
    let trimmed = trimmed_plant(model, &resolved, &path)?;
    let report = design_conditions(&trimmed.plant, &default_shift())
        .map_err(|e| PathError::new(&path, e.to_string()))?;
    let distributor = rotors
        .through
        .as_ref()
        .map(|p| through_distributor(&trimmed.plant, report.interactor.as_ref().ok(), p));
    let w = Rotors::wrench(&trimmed.input_names, &trimmed.trim_inputs, &path)?;
    // The rotors (C_a, [f_min, f_max]) decide whether the aircraft can be at the point at all.
    let reach = Reach {
        infeasible: unreachable(&rotors.ca, Pattern(0), &w, rotors.ranges.as_ref()),
        thrusts: rotors.thrusts(&w),
    };
    Ok(assemble(resolved, trimmed, report, distributor, reach))
}

/// The trim against the rotors.
struct Reach {
    infeasible: Option<Unreachable>,
    thrusts: Option<Vec<Q23>>,
}

/// The trim and the linearized plant over Q at one resolved condition.
struct Trimmed {
    plant: StateSpace<Q>,
    velocity: [Q; 3],
    trim_inputs: Vec<Q>,
    input_names: Vec<String>,
    output_names: Vec<String>,
    /// f(x_o, u_o) − (ξ̇_o, 0, …, 0) as a column (the moving nominal).
    offset: Matrix<Q>,
    /// f(x_o, u_o) itself, the text's f_o.
    text_offset: Matrix<Q>,
}

fn trimmed_plant(
    model: &Model,
    resolved: &ResolvedCondition,
    path: &str,
) -> Result<Trimmed, PathError> {
    let lin =
        linearize(model, &resolved.condition).map_err(|e| PathError::new(path, e.to_string()))?;
    let rational = |m: &Matrix<RatFunc>| to_q(m, path);
    let plant = StateSpace::new(rational(&lin.a)?, rational(&lin.b)?, rational(&lin.c)?)
        .map_err(|e| PathError::new(path, format!("internal: {e}")))?;
    let value = |r: &RatFunc| constant(r, path);
    let text =
        residual(model, &lin.x_o, &lin.u_o).map_err(|e| PathError::new(path, e.to_string()))?;
    let v = &lin.x_o.velocity;
    Ok(Trimmed {
        plant,
        velocity: [value(&v[0])?, value(&v[1])?, value(&v[2])?],
        trim_inputs: lin.u_o.iter().map(value).collect::<Result<Vec<_>, _>>()?,
        input_names: lin.input_names,
        output_names: lin.output_names,
        offset: to_q(&Matrix::column(lin.offset.clone()), path)?,
        text_offset: to_q(&Matrix::column(text), path)?,
    })
}

fn assemble(
    resolved: ResolvedCondition,
    trimmed: Trimmed,
    report: DesignReport<Q>,
    distributor: Option<DistributorPlant>,
    reach: Reach,
) -> ConditionReport {
    let ResolvedCondition {
        name,
        kind,
        attitude,
        notes,
        ..
    } = resolved;
    let x = report.interactor.as_ref();
    let outputs = &trimmed.output_names;
    ConditionReport {
        name,
        kind,
        attitude,
        velocity: trimmed.velocity,
        input_names: trimmed.input_names,
        trim_inputs: trimmed.trim_inputs,
        assumptions: Assumptions::of(&report, reach.infeasible.is_none()),
        infeasible: reach.infeasible,
        rotor_thrusts: reach.thrusts,
        notes,
        interactor_strings: x
            .map(|x| poly_matrix_strings(&x.xi, &x.shift))
            .unwrap_or_default(),
        kp_exact: x.map(|x| matrix_strings(&x.kp)).unwrap_or_default(),
        kp_value: x.map(|x| values(&x.kp)).unwrap_or_default(),
        interactor_error: x.err().map(|e| e.describe(outputs)),
        minor_signs: report.sign_pattern,
        minors: report.minors,
        zero_polynomial: report.zero_polynomial,
        nominal: x
            .ok()
            .and_then(|x| nominal(&trimmed.plant, x, &trimmed.offset, &trimmed.text_offset)),
        output_names: trimmed.output_names,
        interactor: report.interactor.ok(),
        distributor,
        plant: trimmed.plant,
    }
}

fn values(m: &Matrix<Q>) -> Vec<Vec<f64>> {
    (0..m.rows())
        .map(|i| m.row(i).iter().map(OrderedField::to_f64).collect())
        .collect()
}

/// A numeric model evaluates to constants; anything else is a bug upstream.
fn constant(r: &RatFunc, path: &str) -> Result<Q, PathError> {
    r.as_constant()
        .ok_or_else(|| PathError::new(path, format!("internal: '{r}' is not a number")))
}

fn to_q(m: &Matrix<RatFunc>, path: &str) -> Result<Matrix<Q>, PathError> {
    let data = m
        .as_slice()
        .iter()
        .map(|r| constant(r, path))
        .collect::<Result<Vec<_>, _>>()?;
    Matrix::from_row_major(m.rows(), m.cols(), data)
        .map_err(|e| PathError::new(path, format!("internal: {e}")))
}

/// (A, B·P, C) with P = C_a·C_d, over Q(√2, √3), against the wrench plant.
fn through_distributor(
    plant: &StateSpace<Q>,
    own: Option<&Interactor<Q>>,
    p: &Matrix<Q23>,
) -> DistributorPlant {
    let lift = |m: &Matrix<Q>| m.map(|x| Q23::from(x.clone()));
    let right_inverse = *p == Matrix::identity(p.rows());
    let b = lift(plant.b())
        .checked_mul(p)
        .unwrap_or_else(|_| lift(plant.b()));
    let x =
        left_interactor_with_shift(&lift(plant.a()), &b, &lift(plant.c()), &default_shift()).ok();
    let same_interactor = match (own, &x) {
        (Some(own), Some(x)) => {
            x.kp == lift(&own.kp) && x.xi == own.xi.map(|e| e.map(|c| Q23::from(c.clone())))
        }
        _ => false,
    };
    DistributorPlant {
        right_inverse,
        same_interactor,
        diagonal: x.as_ref().is_some_and(|x| x.diagonal),
        kp_minor_signs: x
            .as_ref()
            .map(|x| sign_pattern(&x.minors()))
            .unwrap_or_default(),
    }
}

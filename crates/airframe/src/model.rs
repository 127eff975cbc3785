//! The validated airframe.

use rotorproof_field::{Q, Q23};
use rotorproof_matrix::Matrix;
use std::collections::BTreeMap;

pub const MIN_ROTORS: usize = 4;
pub const MAX_ROTORS: usize = 16;

/// Spin direction seen from above (z_B up).
///
/// The dissertation's letters: P = counter-clockwise (rotors 1 and 3 of the
/// quadrotor in Fig. 3.1), whose drag reaction on the body is −c_m·f about
/// z_B; N = clockwise, +c_m·f. This is the sign convention of (3.34).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Spin {
    P,
    N,
}

impl Spin {
    pub fn letter(self) -> char {
        match self {
            Spin::P => 'P',
            Spin::N => 'N',
        }
    }

    pub fn from_letter(c: char) -> Option<Spin> {
        match c {
            'P' => Some(Spin::P),
            'N' => Some(Spin::N),
            _ => None,
        }
    }

    /// The sign of the yaw reaction torque per unit thrust: −1 for P, +1 for N.
    pub fn yaw_sign(self) -> i64 {
        match self {
            Spin::P => -1,
            Spin::N => 1,
        }
    }
}

/// One rotor and its motor: hub position in the body frame, unit thrust
/// direction, spin, drag-to-thrust ratio and thrust range.
#[derive(Clone, Debug, PartialEq)]
pub struct Rotor {
    pub x: Q23,
    pub y: Q23,
    /// Height of the hub above the body origin (z_B up). It enters the wrench
    /// only through the moment arm of a tilted thrust; coaxial pairs differ in it.
    pub z: Q23,
    /// Unit thrust direction (n_x, n_y, n_z); (0, 0, 1) for an untilted rotor.
    pub thrust_dir: [Q23; 3],
    pub spin: Spin,
    /// Drag-to-thrust ratio c_m of this rotor (> 0).
    pub c_m: Q,
    /// Thrust range [f_min, f_max]: `None` means [0, ∞) (then `f_min` is 0).
    pub f_max: Option<Q>,
    /// The least thrust (≤ 0; negative for a reversible motor).
    pub f_min: Q,
}

impl Rotor {
    /// An untilted rotor at (x, y, 0) with unlimited thrust [0, ∞).
    pub fn untilted(x: Q23, y: Q23, spin: Spin, c_m: Q) -> Rotor {
        Rotor {
            x,
            y,
            z: Q23::from(0),
            thrust_dir: [Q23::from(0), Q23::from(0), Q23::from(1)],
            spin,
            c_m,
            f_max: None,
            f_min: Q::from(0),
        }
    }
}

/// A name the dissertation uses that is not the literal arrangement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Alias {
    /// What the user (or the text) wrote.
    pub written: String,
    /// Why it means the resolved arrangement.
    pub note: String,
}

/// What the model's author states the analysis must find; `verify` exits 1
/// when the mathematics disagrees.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Expectations {
    /// Number of failed rotors → number of compensable patterns.
    pub compensable_counts: BTreeMap<usize, usize>,
    /// The minimal non-compensable failure sets (rotors numbered from 1).
    pub minimal_uncompensable: Option<Vec<Vec<usize>>>,
}

/// A validated multirotor model. Physical units: SI.
#[derive(Clone, Debug, PartialEq)]
pub struct Airframe {
    pub name: String,
    pub description: String,
    pub rotors: Vec<Rotor>,
    /// Arm length of a regular frame (the d of (3.34)); `None` for explicit geometry.
    pub arm_length: Option<Q>,
    pub mass: Q,
    /// (J_x, J_y, J_z).
    pub inertia: [Q; 3],
    /// Translational drag c_t and rotational drag c_r.
    pub c_t: Q,
    pub c_r: Q,
    /// The translational drag law: −c_t·ξ̇ (false, the default: the dissertation's
    /// linear models and numbers) or −(c_t/m)·ξ̇ (true: (3.1) as printed).
    pub drag_per_mass: bool,
    pub g: Q,
    /// A designer-given distributor C_d (n × 4); `None` = minimum-norm right inverse of C_a.
    pub distributor: Option<Matrix<Q23>>,
    pub expect: Expectations,
    /// Set when the arrangement was reached through a dissertation name.
    pub resolved_from: Option<Alias>,
    /// The operating conditions the MRAC design conditions are checked at.
    pub envelope: Envelope,
    /// The flight stack's motor testing order (ArduPilot), rotor numbers from 1;
    /// kept for export, never used by the analysis.
    pub testing_order: Option<Vec<usize>>,
}

/// Why a thrust range cannot be set (see [`Airframe::set_thrust_range`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ThrustRangeError(pub String);

impl Airframe {
    pub fn rotor_count(&self) -> usize {
        self.rotors.len()
    }

    /// The spin letters from rotor 1, e.g. "PNPNNP".
    pub fn arrangement(&self) -> String {
        self.rotors.iter().map(|r| r.spin.letter()).collect()
    }

    /// The hover wrench (m·g, 0, 0, 0) in the rows (F_z, T_x, T_y, T_z).
    pub fn hover_wrench(&self) -> [Q23; 4] {
        let w = Q23::from(self.mass.clone() * self.g.clone());
        [w, Q23::from(0), Q23::from(0), Q23::from(0)]
    }

    /// The common c_m when every rotor has the same one.
    pub fn uniform_c_m(&self) -> Option<&Q> {
        let first = &self.rotors[0].c_m;
        self.rotors.iter().all(|r| r.c_m == *first).then_some(first)
    }

    /// Whether thrusts are bounded above (every rotor has an f_max, or none has).
    pub fn thrust_limited(&self) -> bool {
        self.rotors[0].f_max.is_some()
    }

    /// The common f_max when every rotor has the same one and none reverses:
    /// the case the dissertation, the certificates and the generated crates know.
    pub fn uniform_f_max(&self) -> Option<&Q> {
        let first = self.rotors[0].f_max.as_ref()?;
        self.rotors
            .iter()
            .all(|r| r.f_max.as_ref() == Some(first) && r.f_min == Q::from(0))
            .then_some(first)
    }

    /// Whether the motors differ in thrust range or some motor reverses, so a
    /// consumer that knows only one f_max must refuse the model by name.
    pub fn has_per_rotor_limits(&self) -> bool {
        self.thrust_limited() && self.uniform_f_max().is_none()
    }

    /// max_j f_max_j: the motor size in the thrust-to-weight n·max f_max/(m·g).
    pub fn largest_f_max(&self) -> Option<Q> {
        self.rotors
            .iter()
            .map(|r| r.f_max.clone())
            .collect::<Option<Vec<Q>>>()?
            .into_iter()
            .reduce(|a, b| if b > a { b } else { a })
    }

    /// Sets every rotor's thrust range to [−reverse·f_max_j, f_max_j], with
    /// f_max_j = `f_max` when given (else each rotor keeps its own). `reverse`
    /// is PX4's CA_REV_THR_FRAC: the reverse thrust as a fraction of f_max.
    pub fn set_thrust_range(
        &mut self,
        f_max: Option<&Q>,
        reverse: Option<&Q>,
    ) -> Result<(), ThrustRangeError> {
        let zero = Q::from(0);
        if let Some(f) = f_max
            && *f <= zero
        {
            return Err(ThrustRangeError(format!(
                "f_max must be positive (got {f})"
            )));
        }
        if let Some(r) = reverse
            && (*r < zero || *r > Q::from(1))
        {
            return Err(ThrustRangeError(format!(
                "the reverse fraction must lie in [0, 1] (got {r})"
            )));
        }
        for (j, rotor) in self.rotors.iter_mut().enumerate() {
            if let Some(f) = f_max {
                rotor.f_max = Some(f.clone());
            }
            if let Some(r) = reverse {
                let Some(top) = &rotor.f_max else {
                    return Err(ThrustRangeError(format!(
                        "rotor {} has no f_max, so a reverse fraction of it means nothing",
                        j + 1
                    )));
                };
                rotor.f_min = -(r.clone() * top.clone());
            }
        }
        Ok(())
    }

    /// Whether any rotor is tilted (thrust not along z_B).
    pub fn is_tilted(&self) -> bool {
        self.rotors
            .iter()
            .any(|r| !(r.thrust_dir[0] == Q23::from(0) && r.thrust_dir[1] == Q23::from(0)))
    }
}

/// An operating angle as the model file gives it, exactly as written.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum AngleSpec {
    /// Degrees (`*_deg`). Only 0° and ±90° have a rational half-angle
    /// tangent, so the design stage replaces any other value by a documented
    /// rational t (see `Envelope::max_denominator`).
    Degrees(Q),
    /// The half-angle tangent t = tan(α/2) itself (`*_half_tan`), exact.
    HalfTan(Q),
}

impl AngleSpec {
    pub fn zero() -> AngleSpec {
        AngleSpec::HalfTan(Q::from(0))
    }

    pub fn is_zero(&self) -> bool {
        match self {
            AngleSpec::Degrees(q) | AngleSpec::HalfTan(q) => *q == Q::from(0),
        }
    }
}

/// How a cruise is specified: by its attitude or by its speed (m/s, signed
/// along the axis), from which the design stage finds the attitude through
/// the trim relation.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CruiseSpec {
    Angle(AngleSpec),
    Speed(Q),
}

/// The operating conditions of Ch. 4 (under-actuated model, at rest in the
/// body rates; the trim is computed later, never given).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ConditionKind {
    /// General hover (4.1) at yaw ψ.
    Hover { psi: AngleSpec },
    /// Vertical motion (4.13) at climb rate ż (m/s, z_E up).
    VerticalClimb { zdot: Q },
    /// Uniform motion along x_E (4.25) at pitch θ or speed ẋ.
    CruiseX(CruiseSpec),
    /// Uniform motion along y_E (4.40) at roll φ or speed ẏ.
    CruiseY(CruiseSpec),
    /// General fixed attitude (4.54) with ż = 0.
    FixedAttitude {
        phi: AngleSpec,
        theta: AngleSpec,
        psi: AngleSpec,
    },
}

impl ConditionKind {
    /// The `kind` string of the model file.
    pub fn name(&self) -> &'static str {
        match self {
            ConditionKind::Hover { .. } => "hover",
            ConditionKind::VerticalClimb { .. } => "vertical_climb",
            ConditionKind::CruiseX(_) => "cruise_x",
            ConditionKind::CruiseY(_) => "cruise_y",
            ConditionKind::FixedAttitude { .. } => "fixed_attitude",
        }
    }
}

/// One named operating condition of the envelope.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OperatingCondition {
    /// Unique within the envelope.
    pub name: String,
    pub kind: ConditionKind,
}

/// What the model's author states must hold at every condition of the
/// envelope; `verify` exits 1 when the mathematics disagrees.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct EnvelopeExpectations {
    /// The signs of the leading principal minors of K_p, e.g. "+---".
    pub kp_minor_signs: Option<String>,
    /// Whether (A1)–(A4) all hold.
    pub assumptions_hold: Option<bool>,
}

/// The operating envelope: where the design conditions must hold.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Envelope {
    pub conditions: Vec<OperatingCondition>,
    /// Bound on the denominator of the rational half-angle tangent chosen for
    /// an angle given in degrees (or found from a speed).
    pub max_denominator: u64,
    pub expect: EnvelopeExpectations,
    /// The model file's top-level `proof` object: the ranges `prove` uses.
    pub proof: Option<ProofEnvelope>,
}

/// An angle range in degrees with the openness of each end.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DegreeRange {
    pub lo: Q,
    pub lo_open: bool,
    pub hi: Q,
    pub hi_open: bool,
}

/// The ranges `prove` uses instead of its built-in ones (each `None`: the
/// built-in range; CLI flags override both).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ProofEnvelope {
    /// Hover, ψ symbolic (built-in (−90°, 90°)).
    pub hover_psi_deg: Option<DegreeRange>,
    /// Cruise along x_E, θ symbolic (built-in (−90°, 90°)).
    pub cruise_theta_deg: Option<DegreeRange>,
    /// Cruise θ of the failure families (built-in [−30°, 30°]).
    pub failure_theta_deg: Option<DegreeRange>,
    /// Fixed attitude: φ, θ, ψ each over this range (built-in [−60°, 60°]).
    pub attitude_deg: Option<DegreeRange>,
    /// Fixed attitude: the symbolic parameters (`m`, `J_x`, `J_y`, `J_z`)
    /// and their closed ranges, in that order; the others keep the model's
    /// values. Empty: the built-in box.
    pub param_box: Vec<(String, Q, Q)>,
}

impl ProofEnvelope {
    /// Whether the model asks for the fixed-attitude family.
    pub fn wants_attitude(&self) -> bool {
        self.attitude_deg.is_some() || !self.param_box.is_empty()
    }
}

/// The default bound on the denominators of chosen half-angle tangents.
pub const DEFAULT_MAX_DENOMINATOR: u64 = 100;

/// The largest bound a model file may ask for.
pub const MAX_DENOMINATOR_LIMIT: u64 = 1_000_000;

impl Default for Envelope {
    fn default() -> Envelope {
        Envelope {
            conditions: Vec::new(),
            max_denominator: DEFAULT_MAX_DENOMINATOR,
            expect: EnvelopeExpectations::default(),
            proof: None,
        }
    }
}

impl Envelope {
    /// The envelope of the issue for a vehicle with drag (c_t > 0): hover,
    /// hover at ψ = 30°, climb at 1 m/s, cruise along x_E at about 4 and
    /// 12 m/s, cruise along y_E at about 4 m/s, and one fixed attitude.
    pub fn standard() -> Envelope {
        let deg = |n: i64| AngleSpec::Degrees(Q::from(n));
        let cond = |name: &str, kind| OperatingCondition {
            name: name.to_string(),
            kind,
        };
        let conditions = vec![
            cond(
                "hover",
                ConditionKind::Hover {
                    psi: AngleSpec::zero(),
                },
            ),
            cond("hover psi=30°", ConditionKind::Hover { psi: deg(30) }),
            cond(
                "vertical_climb zdot=1",
                ConditionKind::VerticalClimb { zdot: Q::from(1) },
            ),
            cond(
                "cruise_x speed=4",
                ConditionKind::CruiseX(CruiseSpec::Speed(Q::from(4))),
            ),
            cond(
                "cruise_x speed=12",
                ConditionKind::CruiseX(CruiseSpec::Speed(Q::from(12))),
            ),
            cond(
                "cruise_y speed=4",
                ConditionKind::CruiseY(CruiseSpec::Speed(Q::from(4))),
            ),
            cond(
                "fixed_attitude phi=5° theta=10° psi=30°",
                ConditionKind::FixedAttitude {
                    phi: deg(5),
                    theta: deg(10),
                    psi: deg(30),
                },
            ),
        ];
        Envelope {
            conditions,
            max_denominator: DEFAULT_MAX_DENOMINATOR,
            expect: EnvelopeExpectations::default(),
            proof: None,
        }
    }
}

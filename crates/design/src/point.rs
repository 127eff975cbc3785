//! Operating conditions of the model file → exact operating points.
//!
//! Every angle enters the equations through t = tan(α/2). A rational degree
//! value has a rational t only at 0° and ±90°, so any other angle given in
//! degrees is replaced by the rational t with denominator at most the
//! envelope's `max_denominator` nearest to tan(α/2) (continued fractions,
//! [`Angle::from_degrees_approx`]); the operating point is then exactly
//! 2·atan(t), and the report shows t and its angle. The choice is the only
//! place a double is used, and it only picks which exact point is analysed.
//!
//! A cruise given by speed v has tan θ = c_t·v/g (along x_E; tan φ = −c_t·v/g
//! along y_E) under the drag law −c_t·ξ̇. Then t = (√(1 + k²) − 1)/k for
//! k = tan θ, rational only when 1 + k² is a square; otherwise t is chosen
//! as above, and the trim speed actually analysed, g·tanθ/c_t with
//! tan θ = 2t/(1 − t²), is exact and reported.

use rotorproof_airframe::{Airframe, AngleSpec, ConditionKind, CruiseSpec, OperatingCondition};
use rotorproof_dynamics::{Angle, Condition, RatFunc};
use rotorproof_field::{Field, OrderedField, Q};
use rotorproof_json::PathError;

/// An operating angle as analysed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ResolvedAngle {
    /// t = tan(α/2), exact.
    pub half_tan: Q,
    /// Whether 2·atan(t) is exactly the angle (or speed) the model asked for.
    pub exact: bool,
}

impl ResolvedAngle {
    pub fn zero() -> ResolvedAngle {
        ResolvedAngle {
            half_tan: Q::zero(),
            exact: true,
        }
    }

    /// 2·atan(t), for display.
    pub fn radians(&self) -> f64 {
        2.0 * self.half_tan.to_f64().atan()
    }

    pub fn degrees(&self) -> f64 {
        self.radians().to_degrees()
    }

    pub fn angle(&self) -> Angle {
        Angle::from_half_tan(self.half_tan.clone())
    }

    /// tan α = 2t/(1 − t²); `None` at ±90°.
    pub fn tan(&self) -> Option<Q> {
        tan_of_half(&self.half_tan)
    }
}

/// tan α from t = tan(α/2).
pub fn tan_of_half(t: &Q) -> Option<Q> {
    (Q::from(2) * t.clone()).checked_div(&(Q::one() - t.clone() * t.clone()))
}

/// A model-file condition made exact: the dynamics condition and its angles.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ResolvedCondition {
    pub name: String,
    pub kind: &'static str,
    /// (φ, θ, ψ).
    pub attitude: [ResolvedAngle; 3],
    /// The condition the trim is solved at.
    pub condition: Condition,
    /// One line for every approximation made.
    pub notes: Vec<String>,
}

/// Which attitude angle, for paths and notes.
#[derive(Clone, Copy)]
enum Axis {
    Phi,
    Theta,
    Psi,
}

impl Axis {
    fn name(self) -> &'static str {
        match self {
            Axis::Phi => "phi",
            Axis::Theta => "theta",
            Axis::Psi => "psi",
        }
    }

    /// Roll and pitch must stay inside ±90° (cos > 0), yaw only off ±180°.
    fn tilt(self) -> bool {
        !matches!(self, Axis::Psi)
    }
}

/// Turns condition `index` of `a`'s envelope into an exact operating point.
pub fn resolve(a: &Airframe, index: usize) -> Result<ResolvedCondition, PathError> {
    let spec = a
        .envelope
        .conditions
        .get(index)
        .ok_or_else(|| PathError::new(condition_path(index), "no such condition"))?;
    Resolver {
        a,
        path: condition_path(index),
        bound: a.envelope.max_denominator,
        notes: Vec::new(),
    }
    .run(spec)
}

struct Resolver<'a> {
    a: &'a Airframe,
    path: String,
    bound: u64,
    notes: Vec<String>,
}

impl Resolver<'_> {
    fn run(mut self, spec: &OperatingCondition) -> Result<ResolvedCondition, PathError> {
        let zero = ResolvedAngle::zero;
        let (attitude, condition) = match &spec.kind {
            ConditionKind::Hover { psi } => {
                let psi = self.angle(psi, Axis::Psi)?;
                let c = Condition::hover(psi.angle());
                ([zero(), zero(), psi], c)
            }
            ConditionKind::VerticalClimb { zdot } => (
                [zero(), zero(), zero()],
                Condition::vertical_climb(RatFunc::constant(zdot.clone())),
            ),
            ConditionKind::CruiseX(c) => {
                let theta = self.cruise(c, Axis::Theta)?;
                let cond = Condition::cruise_x(theta.angle());
                ([zero(), theta, zero()], cond)
            }
            ConditionKind::CruiseY(c) => {
                let phi = self.cruise(c, Axis::Phi)?;
                let cond = Condition::cruise_y(phi.angle());
                ([phi, zero(), zero()], cond)
            }
            ConditionKind::FixedAttitude { phi, theta, psi } => {
                let [f, t, p] = [
                    self.angle(phi, Axis::Phi)?,
                    self.angle(theta, Axis::Theta)?,
                    self.angle(psi, Axis::Psi)?,
                ];
                let cond = Condition::fixed_attitude(f.angle(), t.angle(), p.angle());
                ([f, t, p], cond)
            }
        };
        let mut condition = condition;
        condition.name = spec.name.clone();
        Ok(ResolvedCondition {
            name: spec.name.clone(),
            kind: spec.kind.name(),
            attitude,
            condition,
            notes: self.notes,
        })
    }

    fn key_path(&self, key: &str) -> String {
        format!("{}.{key}", self.path)
    }

    fn angle(&mut self, spec: &AngleSpec, axis: Axis) -> Result<ResolvedAngle, PathError> {
        match spec {
            AngleSpec::HalfTan(t) => Ok(ResolvedAngle {
                half_tan: t.clone(),
                exact: true,
            }),
            AngleSpec::Degrees(d) => self.degrees(d, axis),
        }
    }

    /// Exact at 0° and ±90° (t = 0, ±1); elsewhere the nearest bounded t.
    fn degrees(&mut self, d: &Q, axis: Axis) -> Result<ResolvedAngle, PathError> {
        let path = self.key_path(&format!("{}_deg", axis.name()));
        let right = Q::from(90);
        for (deg, t) in [(Q::zero(), 0), (right.clone(), 1), (-right, -1)] {
            if *d == deg {
                return Ok(ResolvedAngle {
                    half_tan: Q::from(t),
                    exact: true,
                });
            }
        }
        let r = self.approximate(d.to_f64(), axis, &path)?;
        self.notes.push(format!(
            "{} = {}° taken as 2·atan({}) = {:.4}° (no rational half-angle tangent; denominator ≤ {})",
            axis.name(),
            d.to_decimal_string(),
            r.half_tan,
            r.degrees(),
            self.bound
        ));
        Ok(r)
    }

    fn approximate(
        &self,
        degrees: f64,
        axis: Axis,
        path: &str,
    ) -> Result<ResolvedAngle, PathError> {
        let angle = Angle::from_degrees_approx(degrees, self.bound)
            .map_err(|e| PathError::new(path, e.to_string()))?;
        let t = angle
            .half_tan()
            .as_constant()
            .ok_or_else(|| PathError::new(path, "internal: symbolic angle"))?;
        if axis.tilt() && t.clone().abs() >= Q::one() {
            return Err(PathError::new(
                path,
                format!(
                    "too close to ±90° for a half-angle tangent with denominator ≤ {}",
                    self.bound
                ),
            ));
        }
        Ok(ResolvedAngle {
            half_tan: t,
            exact: false,
        })
    }

    fn cruise(&mut self, spec: &CruiseSpec, axis: Axis) -> Result<ResolvedAngle, PathError> {
        match spec {
            CruiseSpec::Angle(a) => self.angle(a, axis),
            CruiseSpec::Speed(v) => self.speed(v, axis),
        }
    }

    /// The tilt whose trim speed is `v`: tan = ±c_t·v/g (see module docs).
    fn speed(&mut self, v: &Q, axis: Axis) -> Result<ResolvedAngle, PathError> {
        let path = self.key_path("speed");
        let (c_t, g) = (&crate::params::drag_coefficient(self.a), &self.a.g);
        if !c_t.is_positive() {
            return Err(PathError::new(
                path,
                "a cruise needs translational drag (drag.c_t > 0)",
            ));
        }
        let along_x = matches!(axis, Axis::Theta);
        let k = c_t.clone() * v.clone() / g.clone();
        let k = if along_x { k } else { -k };
        if k.is_zero() {
            return Ok(ResolvedAngle::zero());
        }
        let mut r = self.approximate(k.to_f64().atan().to_degrees(), axis, &path)?;
        r.exact = r.tan().as_ref() == Some(&k);
        if !r.exact {
            let tan = r.tan().unwrap_or_default();
            let actual = tan * g.clone() / c_t.clone();
            let actual = if along_x { actual } else { -actual };
            self.notes.push(format!(
                "speed {} m/s needs tan {} = {k}, which has no rational half-angle tangent: {} = 2·atan({}) = {:.4}° is analysed, cruising at {actual} = {:.5} m/s",
                v.to_decimal_string(),
                axis.name(),
                axis.name(),
                r.half_tan,
                r.degrees(),
                actual.to_f64()
            ));
        }
        Ok(r)
    }
}

/// The JSON path of condition `i` of the envelope.
pub(crate) fn condition_path(i: usize) -> String {
    format!("envelope.conditions[{i}]")
}

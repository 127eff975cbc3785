//! The nonlinear plant: the project's symbolic under-actuated model (3.1)–(3.9)
//! with the airframe's numbers, compiled to f64, driven through the airframe's
//! effectiveness matrix C_a (w = C_a·u, u the rotor thrusts).

use crate::eval::{TABLE, Table, Tape};
use rotorproof_airframe::Airframe;
use rotorproof_design::{airframe_drag, airframe_params};
use rotorproof_dynamics::{Model, Param};
use rotorproof_field::{OrderedField, Q};
use rotorproof_json::PathError;

/// States of x_p (3.10), then inputs, then the sine/cosine variables of the angles.
pub const STATES: usize = 12;
pub const INPUTS: usize = 4;
const TRIG: [&str; 6] = ["S_phi", "C_phi", "S_theta", "C_theta", "S_psi", "C_psi"];
/// The evaluator's slot table: states, inputs, trigonometric variables.
const SLOTS: usize = STATES + INPUTS + TRIG.len();
/// Index of φ in x_p; θ and ψ follow.
const ATTITUDE: usize = 6;

/// Scale factors applied to the airframe's parameters for the simulated plant
/// only (the controller keeps its design values): a parameter mismatch.
#[derive(Clone, Debug, PartialEq)]
pub struct PlantOverrides {
    pub mass_scale: Q,
    pub inertia_scale: Q,
    /// Scales every rotor's drag-to-thrust ratio c_m in the plant's C_a (the yaw
    /// row); the distributor C_d a wrench command goes through keeps the design's.
    pub cm_scale: Q,
}

impl Default for PlantOverrides {
    fn default() -> Self {
        PlantOverrides {
            mass_scale: Q::from(1),
            inertia_scale: Q::from(1),
            cm_scale: Q::from(1),
        }
    }
}

/// ẋ_p = f(x_p, w) compiled, with the rotor-level actuation of the airframe.
#[derive(Clone, Debug)]
pub struct Plant {
    f: Tape,
    h: Tape,
    /// Whether h mentions an angle's sine or cosine (the model's output map does
    /// not: then `output` skips the six calls).
    h_trig: bool,
    /// C_a in f64, 4 rows (F_z, T_x, T_y, T_z) × n rotors.
    pub ca: Vec<Vec<f64>>,
    /// A right inverse of C_a (n × 4): the airframe's distributor or the
    /// minimum-norm one; maps a wrench command to rotor thrusts.
    pub cd: Vec<Vec<f64>>,
    /// Each rotor's thrust range [f_min, f_max] ([0, ∞) when unlimited).
    pub ranges: Vec<crate::failure::Range>,
    pub mass: f64,
    pub g: f64,
}

impl Plant {
    pub fn new(a: &Airframe, o: &PlantOverrides) -> Result<Plant, PathError> {
        let model_err = |e: &dyn std::fmt::Display| PathError::new("", format!("model: {e}"));
        let mass = a.mass.clone() * o.mass_scale.clone();
        let [jx, jy, jz] = a.inertia.clone().map(|j| j * o.inertia_scale.clone());
        let params = airframe_params(a)
            .with(Param::Mass, mass.clone())
            .with(Param::Jx, jx)
            .with(Param::Jy, jy)
            .with(Param::Jz, jz);
        let model = Model::under_actuated(airframe_drag(a))
            .with_params(&params)
            .map_err(|e| model_err(&e))?;
        let slots = slot_names(&model);
        if slots.len() != SLOTS || SLOTS >= TABLE {
            return Err(model_err(&format!(
                "{} variables, the simulator expects {SLOTS}",
                slots.len()
            )));
        }
        let ca = scaled_c_m(a, &o.cm_scale).effectiveness();
        let cd = rotorproof_failures::distributor(a).ok_or_else(|| {
            PathError::new(
                "",
                "C_a has no right inverse: a wrench command cannot be distributed",
            )
        })?;
        let (f, h) = (
            Tape::new(model.f(), &slots, "f")?,
            Tape::new(model.h(), &slots, "h")?,
        );
        if (f.len(), h.len()) != (STATES, INPUTS) {
            return Err(model_err(&format!(
                "{} state equations and {} outputs, the simulator expects {STATES} and {INPUTS}",
                f.len(),
                h.len()
            )));
        }
        Ok(Plant {
            f,
            h_trig: (STATES + INPUTS..SLOTS).any(|s| h.uses(s)),
            h,
            ca: to_rows(&ca),
            cd: to_rows(&cd),
            ranges: a
                .rotors
                .iter()
                .map(|r| {
                    let hi = r.f_max.as_ref().map_or(f64::INFINITY, OrderedField::to_f64);
                    (r.f_min.to_f64(), hi)
                })
                .collect(),
            mass: mass.to_f64(),
            g: a.g.to_f64(),
        })
    }

    pub fn rotors(&self) -> usize {
        self.ca[0].len()
    }

    /// w = C_a·u.
    pub fn wrench(&self, u: &[f64]) -> [f64; INPUTS] {
        let mut w = [0.0; INPUTS];
        for (wi, row) in w.iter_mut().zip(&self.ca) {
            *wi = row.iter().zip(u).map(|(a, b)| a * b).sum();
        }
        w
    }

    /// u = C_d·w: the rotor thrusts a wrench controller asks for.
    pub fn distribute(&self, w: &[f64]) -> Vec<f64> {
        self.cd
            .iter()
            .map(|row| row.iter().zip(w).map(|(a, b)| a * b).sum())
            .collect()
    }

    /// f(x_p, w).
    pub fn derivative(&self, x: &[f64; STATES], w: &[f64; INPUTS]) -> [f64; STATES] {
        let (mut table, mut dx) = ([0.0; TABLE], [0.0; STATES]);
        slot_values(&mut table, x, w, true);
        self.f.eval_in(&mut table, &mut dx);
        dx
    }

    /// y = h(x_p) = (z_E, y_E, x_E, ψ).
    pub fn output(&self, x: &[f64; STATES]) -> [f64; INPUTS] {
        let (mut table, mut y) = ([0.0; TABLE], [0.0; INPUTS]);
        slot_values(&mut table, x, &[0.0; INPUTS], self.h_trig);
        self.h.eval_in(&mut table, &mut y);
        y
    }
}

/// `a` with every rotor's c_m multiplied by `scale`.
pub(crate) fn scaled_c_m(a: &Airframe, scale: &Q) -> Airframe {
    let mut a = a.clone();
    for r in &mut a.rotors {
        r.c_m = r.c_m.clone() * scale.clone();
    }
    a
}

fn slot_names(model: &Model) -> Vec<String> {
    let mut s = model.state_names();
    s.extend(model.input_names());
    s.extend(TRIG.iter().map(|t| t.to_string()));
    s
}

/// Writes the slot values at (x, w) into `v`; the trigonometric slots are
/// left alone unless `trig` (for a function that does not mention them).
#[inline(always)]
fn slot_values(v: &mut Table, x: &[f64; STATES], w: &[f64; INPUTS], trig: bool) {
    v[..STATES].copy_from_slice(x);
    v[STATES..STATES + INPUTS].copy_from_slice(w);
    if trig {
        for (i, a) in x[ATTITUDE..ATTITUDE + 3].iter().enumerate() {
            let j = STATES + INPUTS + 2 * i;
            (v[j], v[j + 1]) = (a.sin(), a.cos());
        }
    }
}

fn to_rows<F: OrderedField>(m: &rotorproof_matrix::Matrix<F>) -> Vec<Vec<f64>> {
    (0..m.rows())
        .map(|i| (0..m.cols()).map(|j| m[(i, j)].to_f64()).collect())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quad() -> Airframe {
        rotorproof_airframe::parse_model(include_str!("../../../models/quad-x.json")).unwrap()
    }

    #[test]
    fn hover_trim_has_zero_derivative() {
        let p = Plant::new(&quad(), &PlantOverrides::default()).unwrap();
        // Trim rotor thrusts through the distributor, so the check goes through C_a too.
        let u = p.distribute(&[p.mass * p.g, 0.0, 0.0, 0.0]);
        let w = p.wrench(&u);
        let mut x = [0.0; STATES];
        x[8] = 0.7; // hover holds at any heading
        let dx = p.derivative(&x, &w);
        assert!(dx.iter().all(|d| d.abs() < 1e-12), "{dx:?}");
        assert!((u[0] - 4.9).abs() < 1e-12, "{u:?}");
    }

    #[test]
    fn free_fall_and_drag() {
        let p = Plant::new(&quad(), &PlantOverrides::default()).unwrap();
        let mut x = [0.0; STATES];
        x[3] = 2.0; // ẋ_E = 2 m/s, no thrust
        let dx = p.derivative(&x, &[0.0; INPUTS]);
        assert!(
            (dx[5] + 9.8).abs() < 1e-12
                && (dx[3] + 0.25 * 2.0).abs() < 1e-12
                && (dx[0] - 2.0).abs() < 1e-12,
            "{dx:?}"
        );
    }

    #[test]
    fn mass_override_changes_the_plant() {
        let o = PlantOverrides {
            mass_scale: Q::parse("1.2").unwrap(),
            ..PlantOverrides::default()
        };
        let p = Plant::new(&quad(), &o).unwrap();
        let dx = p.derivative(&[0.0; STATES], &[19.6, 0.0, 0.0, 0.0]);
        assert!((dx[5] - (19.6 / 2.4 - 9.8)).abs() < 1e-12, "{dx:?}");
    }

    #[test]
    fn cm_override_scales_the_yaw_row_only() {
        let a = quad();
        let o = PlantOverrides {
            cm_scale: Q::parse("1.1").unwrap(),
            ..PlantOverrides::default()
        };
        let (p, nominal) = (
            Plant::new(&a, &o).unwrap(),
            Plant::new(&a, &PlantOverrides::default()).unwrap(),
        );
        for j in 0..4 {
            assert!((p.ca[3][j] - 1.1 * nominal.ca[3][j]).abs() < 1e-12);
            assert!(p.ca[3][j] != 0.0 && (0..3).all(|i| p.ca[i][j] == nominal.ca[i][j]));
        }
        assert_eq!(p.cd, nominal.cd);
    }
}

//! The airframe's physical numbers as the dynamics crate's parameters.

use rotorproof_airframe::Airframe;
use rotorproof_dynamics::{Drag, DynamicsError, Model, Param, Params};

/// The default drag law: −c_t·ξ̇, as the dissertation's linear models and
/// numeric examples use (its (3.1) prints −(c_t/m)·ξ̇; with the model files'
/// c_t = 0.25 the two differ by the factor m). A model file may choose
/// `"drag": {"law": "per_mass"}`.
pub const DRAG: Drag = Drag::Absolute;

/// The model file's drag law.
pub fn airframe_drag(a: &Airframe) -> Drag {
    if a.drag_per_mass { Drag::PerMass } else { DRAG }
}

/// The coefficient k of the translational drag −k·ξ̇: c_t, or c_t/m per mass.
pub fn drag_coefficient(a: &Airframe) -> rotorproof_field::Q {
    if a.drag_per_mass {
        a.c_t.clone() / a.mass.clone()
    } else {
        a.c_t.clone()
    }
}

/// m, J_x, J_y, J_z, c_t, c_r and g of `a`, every one an exact rational.
pub fn airframe_params(a: &Airframe) -> Params {
    let [jx, jy, jz] = a.inertia.clone();
    Params::symbolic()
        .with(Param::Mass, a.mass.clone())
        .with(Param::Jx, jx)
        .with(Param::Jy, jy)
        .with(Param::Jz, jz)
        .with(Param::Ct, a.c_t.clone())
        .with(Param::Cr, a.c_r.clone())
        .with(Param::Gravity, a.g.clone())
}

/// The under-actuated model (3.1)–(3.9) with `a`'s numbers: inputs
/// (F_z, T_x, T_y, T_z), outputs (z_E, y_E, x_E, ψ).
pub fn airframe_model(a: &Airframe) -> Result<Model, DynamicsError> {
    Model::under_actuated(airframe_drag(a)).with_params(&airframe_params(a))
}

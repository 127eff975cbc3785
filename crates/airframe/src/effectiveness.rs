//! The effectiveness matrix C_a, derived from the geometry by Newton's laws.
//!
//! Rotor j at hub p_j with unit thrust direction n_j and thrust f_j exerts the
//! force f_j·n_j and the torque f_j·(p_j × n_j + κ_j·c_m,j·n_j), where κ_j is the
//! yaw sign of its spin (−1 for P) and c_m,j its drag-to-thrust ratio. Untilted, the column is
//! (1, y_j, −x_j, κ_j·c_m) in the rows (F_z, T_x, T_y, T_z), which is (3.34).

use crate::model::{Airframe, Rotor};
use rotorproof_field::{Field, Q23};
use rotorproof_matrix::Matrix;

/// Row names of the 4-DOF wrench (under-actuated models, §3.2.1).
pub const WRENCH_ROWS_4: [&str; 4] = ["F_z", "T_x", "T_y", "T_z"];
/// Row names of the 6-DOF wrench (fully-actuated models, §3.2.2).
pub const WRENCH_ROWS_6: [&str; 6] = ["F_x", "F_y", "F_z", "T_x", "T_y", "T_z"];

/// The full wrench per unit thrust: (F_x, F_y, F_z, T_x, T_y, T_z).
fn unit_wrench(r: &Rotor) -> [Q23; 6] {
    let [nx, ny, nz] = r.thrust_dir.clone();
    let p = [r.x.clone(), r.y.clone(), r.z.clone()];
    let k = Q23::from(r.c_m.clone()) * Q23::from(r.spin.yaw_sign());
    let cross = [
        p[1].clone() * nz.clone() - p[2].clone() * ny.clone(),
        p[2].clone() * nx.clone() - p[0].clone() * nz.clone(),
        p[0].clone() * ny.clone() - p[1].clone() * nx.clone(),
    ];
    [
        nx.clone(),
        ny.clone(),
        nz.clone(),
        cross[0].clone() + k.clone() * nx,
        cross[1].clone() + k.clone() * ny,
        cross[2].clone() + k * nz,
    ]
}

/// Selects wrench rows (indices into (F_x, F_y, F_z, T_x, T_y, T_z)).
pub fn wrench_rows(a: &Airframe, rows: &[usize]) -> Matrix<Q23> {
    let cols: Vec<[Q23; 6]> = a.rotors.iter().map(unit_wrench).collect();
    Matrix::from_fn(rows.len(), cols.len(), |i, j| cols[j][rows[i]].clone())
}

impl Airframe {
    /// C_a: rows (F_z, T_x, T_y, T_z), one column per rotor, exact.
    pub fn effectiveness(&self) -> Matrix<Q23> {
        wrench_rows(self, &[2, 3, 4, 5])
    }

    /// The 6 × n matrix of (F_x, F_y, F_z, T_x, T_y, T_z) for tilted rotors.
    pub fn effectiveness_6dof(&self) -> Matrix<Q23> {
        wrench_rows(self, &[0, 1, 2, 3, 4, 5])
    }

    /// C_a with d = 1 and c_m = 1 (rows scaled by 1, 1/d, 1/d, 1/c_m), the form
    /// the dissertation prints its matrices in; `None` for explicit geometry
    /// or rotors with different c_m.
    pub fn normalized_effectiveness(&self) -> Option<Matrix<Q23>> {
        let d = Q23::from(self.arm_length.clone()?);
        let c_m = Q23::from(self.uniform_c_m()?.clone());
        let scale = [Q23::one(), d.clone(), d, c_m];
        let ca = self.effectiveness();
        Some(Matrix::from_fn(4, ca.cols(), |i, j| {
            ca[(i, j)].clone() / scale[i].clone()
        }))
    }
}

//! Printed blocks of the linearization (3.14) at the Ch. 4 conditions
//! (A_t, A_s, A_w, A_r, B_t, B_r), the trim inputs u_o and the transfer
//! matrices G(s) = C_p(sI − A_p)⁻¹B_p, against the exact linearization of the
//! nonlinear model with every parameter and angle symbolic.

use crate::claims::{Finding, finding, str_of};
use crate::interactors::{compare_matrix, setup, text_matrix};
use rotorproof_dynamics::{Linearization, RatFunc, linearize};
use rotorproof_field::Field;
use rotorproof_interactor::transfer_matrix;
use rotorproof_matrix::Matrix;
use serde_json::Value;

fn sub(
    m: &Matrix<RatFunc>,
    rows: std::ops::Range<usize>,
    cols: std::ops::Range<usize>,
) -> Matrix<RatFunc> {
    m.submatrix(&rows.collect::<Vec<_>>(), &cols.collect::<Vec<_>>())
}

/// The named block of (3.14) (the under-actuated B has one force column, the
/// fully actuated three), u_o, or G(s) in the variable s.
fn block(lin: &Linearization, name: &str) -> Result<Matrix<RatFunc>, String> {
    let forces = if lin.b.cols() == 4 { 1 } else { 3 };
    Ok(match name {
        "A_t" => sub(&lin.a, 3..6, 6..9),
        "A_s" => sub(&lin.a, 6..9, 6..9),
        "A_w" => sub(&lin.a, 6..9, 9..12),
        "A_r" => sub(&lin.a, 9..12, 9..12),
        "B_t" => sub(&lin.b, 3..6, 0..forces),
        "B_r" => sub(&lin.b, 9..12, forces..forces + 3),
        "u_o" => Matrix::column(lin.u_o.clone()),
        "G" => {
            let g = transfer_matrix(&lin.a, &lin.b, &lin.c).map_err(|e| e.to_string())?;
            let s = RatFunc::var("s");
            let mut out = Matrix::zeros(g.rows(), g.cols());
            for i in 0..g.rows() {
                for j in 0..g.cols() {
                    let e = &g[(i, j)];
                    out[(i, j)] = e
                        .numer()
                        .eval(&s)
                        .checked_div(&e.denom().eval(&s))
                        .ok_or("G(s) has a zero denominator")?;
                }
            }
            out
        }
        other => return Err(format!("claims: unknown block '{other}'")),
    })
}

/// One claim of the `linearizations` list.
pub(crate) fn linearization_claim(c: &Value) -> Result<Finding, String> {
    let s = setup(c)?;
    let lin = linearize(&s.model, &s.cond).map_err(|e| e.to_string())?;
    let name = str_of(c, "block")?;
    let derived = block(&lin, &name)?;
    let d = compare_matrix(&text_matrix(c, "matrix", &s.angles)?, &derived, &s.angles);
    finding(
        c,
        d,
        &format!(
            "agrees: {name} derived from the nonlinear model, every parameter and angle symbolic"
        ),
    )
}

//! Printed blocks of the linearization (3.14) at the Ch. 4 conditions
//! (A_t, A_s, A_w, A_r, B_t, B_r), the trim inputs u_o and the transfer
//! matrices G(s) = C_p(sI − A_p)⁻¹B_p, against the exact linearization of the
//! nonlinear model with every parameter and angle symbolic.

use crate::finding::{Finding, finding, str_of};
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

/// The sizes of the state blocks of (7.22): ξ, ξ̇, (φ, θ, ψ), (p, q, r), Δu_1, Δu̇_1.
const STATE_BLOCKS: [usize; 6] = [3, 3, 3, 3, 1, 1];
/// The input blocks of (7.27): v_1 and (v_2, v_3, v_4).
const INPUT_BLOCKS: [usize; 2] = [1, 3];

/// One printed cell of a block layout: a named block of the plant's own
/// linearization, `k*I` / `I`, `0`, or a scalar expression (1 × 1 cells).
fn cell(
    text: &str,
    rows: usize,
    cols: usize,
    lin: &Linearization,
    angles: &[&str],
) -> Result<Matrix<RatFunc>, String> {
    if ["A_t", "A_s", "A_w", "A_r", "B_t", "B_r"].contains(&text) {
        return block(lin, text);
    }
    if text == "0" {
        return Ok(Matrix::zeros(rows, cols));
    }
    let symbol = |n: &str| crate::interactors::symbol(angles, n);
    if let Some(k) = text
        .strip_suffix("*I")
        .or(if text == "I" { Some("1") } else { None })
    {
        let k = crate::expr::parse_expr(k, &symbol).map_err(|e| format!("claims: {e}"))?;
        return Ok(Matrix::identity(rows).scale(&k));
    }
    let v = crate::expr::parse_expr(text, &symbol).map_err(|e| format!("claims: {e}"))?;
    Ok(Matrix::from_fn(rows, cols, |_, _| v.clone()))
}

/// (7.26)–(7.27): the printed block layout of the compensated plant's A or B,
/// each named block taken from the plant's own linearization, against the
/// series connection with W_c = diag(1/(s+b)², 1, 1, 1), b symbolic.
pub(crate) fn layout_claim(c: &Value) -> Result<Finding, String> {
    use rotorproof_interactor::{lag, series_with_compensator};
    use rotorproof_poly::RatFn;
    let s = setup(c)?;
    let lin = linearize(&s.model, &s.cond).map_err(|e| e.to_string())?;
    let plant = rotorproof_design::symbolic_plant(&s.model, &s.cond).map_err(|e| e.to_string())?;
    let w = vec![
        lag(&RatFunc::var("b"), 2),
        RatFn::one(),
        RatFn::one(),
        RatFn::one(),
    ];
    let series = series_with_compensator(&plant, &w).map_err(|e| e.to_string())?;
    let (derived, col_blocks): (&Matrix<RatFunc>, &[usize]) =
        match str_of(c, "matrix_name")?.as_str() {
            "A" => (series.a(), &STATE_BLOCKS),
            "B" => (series.b(), &INPUT_BLOCKS),
            other => return Err(format!("claims: unknown matrix '{other}'")),
        };
    let grid = c["blocks"]
        .as_array()
        .ok_or("claims: 'blocks' must be rows of block names")?;
    let mut printed = Matrix::zeros(derived.rows(), derived.cols());
    let (mut r0, mut d) = (0, Vec::new());
    for (bi, row) in grid.iter().enumerate() {
        let cells = row
            .as_array()
            .ok_or("claims: a block row must be an array")?;
        let rows = *STATE_BLOCKS.get(bi).ok_or("claims: too many block rows")?;
        let mut c0 = 0;
        for (bj, x) in cells.iter().enumerate() {
            let cols = *col_blocks.get(bj).ok_or("claims: too many block columns")?;
            let m = cell(
                x.as_str().ok_or("claims: block names are strings")?,
                rows,
                cols,
                &lin,
                &s.angles,
            )?;
            if m.shape() != (rows, cols) {
                d.push(format!(
                    "block ({}, {}) '{}' is {:?}, its place {rows}×{cols}",
                    bi + 1,
                    bj + 1,
                    x,
                    m.shape()
                ));
            } else {
                for i in 0..rows {
                    for j in 0..cols {
                        printed[(r0 + i, c0 + j)] = m[(i, j)].clone();
                    }
                }
            }
            c0 += cols;
        }
        r0 += rows;
    }
    for i in 0..derived.rows() {
        for j in 0..derived.cols() {
            if printed[(i, j)] != derived[(i, j)] {
                d.push(format!(
                    "entry ({}, {}): layout gives {}, derived {}",
                    i + 1,
                    j + 1,
                    printed[(i, j)],
                    derived[(i, j)]
                ));
            }
        }
    }
    finding(
        c,
        d,
        "agrees: the layout with the plant's own blocks is the series connection's, b symbolic",
    )
}

//! Exact strings for reports: interactor entries in the factored form the
//! dissertation prints, c·(s+a)^k, whenever an entry has that form.

use rotorproof_field::Field;
use rotorproof_matrix::Matrix;
use rotorproof_poly::Poly;

/// `p` as "c·(s+a)^k" when it is a multiple of a power of (s + `shift`)
/// ("(s+1)^4", "-177/868*(s+1)^4", "(s+1)^2"), else expanded ("s^2 + 3s + 1").
pub fn poly_string<F: Field>(p: &Poly<F>, shift: &F) -> String {
    let (Some(k), Some(c)) = (p.degree(), p.leading_coeff()) else {
        return "0".to_string();
    };
    if k == 0 {
        return c.to_string();
    }
    let lin = Poly::from_coeffs(vec![shift.clone(), F::one()]);
    // Compared by difference, so an unreduced coefficient field cannot mislead.
    if !p.sub_ref(&lin.pow(k as u32).scale(c)).is_zero() {
        return p.to_string();
    }
    let power = if k == 1 {
        format!("(s+{shift})")
    } else {
        format!("(s+{shift})^{k}")
    };
    format!("{}{power}", coefficient_prefix(c))
}

/// "" for 1, "-" for −1, "c*" or "(c)*" for anything else.
fn coefficient_prefix<F: Field>(c: &F) -> String {
    if c.is_one() {
        return String::new();
    }
    if (-c.clone()).is_one() {
        return "-".to_string();
    }
    let text = c.to_string();
    if text.contains(' ') {
        format!("({text})*")
    } else {
        format!("{text}*")
    }
}

/// Every entry of a polynomial matrix by [`poly_string`].
pub fn poly_matrix_strings<F: Field>(m: &Matrix<Poly<F>>, shift: &F) -> Vec<Vec<String>> {
    (0..m.rows())
        .map(|i| {
            (0..m.cols())
                .map(|j| poly_string(&m[(i, j)], shift))
                .collect()
        })
        .collect()
}

/// Every entry's `Display`.
pub fn matrix_strings<F: std::fmt::Display>(m: &Matrix<F>) -> Vec<Vec<String>> {
    (0..m.rows())
        .map(|i| m.row(i).iter().map(ToString::to_string).collect())
        .collect()
}

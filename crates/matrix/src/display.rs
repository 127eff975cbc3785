//! Human-readable matrices: one bracketed line per row, columns right-aligned.

use crate::Matrix;
use std::fmt;

impl<F: fmt::Display> fmt::Display for Matrix<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (rows, cols) = self.shape();
        if rows == 0 || cols == 0 {
            return write!(f, "[{rows}x{cols} empty]");
        }
        let cells: Vec<String> = self.as_slice().iter().map(ToString::to_string).collect();
        let widths: Vec<usize> = (0..cols)
            .map(|j| {
                (0..rows)
                    .map(|i| cells[i * cols + j].chars().count())
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        for i in 0..rows {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "[")?;
            for (j, w) in widths.iter().enumerate() {
                write!(f, " {:>w$}", cells[i * cols + j], w = *w)?;
            }
            write!(f, " ]")?;
        }
        Ok(())
    }
}

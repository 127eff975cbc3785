//! The state-space triple (A, B, C), its Markov parameters C·A^k·B and the
//! relative degrees they determine.

use crate::SystemError;
use rotorproof_field::Field;
use rotorproof_matrix::Matrix;

/// A strictly proper linear system ẋ = Ax + Bu, y = Cx with shapes checked
/// once at construction: A is n×n, B is n×m, C is p×n.
#[derive(Clone, Debug, PartialEq)]
pub struct StateSpace<F> {
    a: Matrix<F>,
    b: Matrix<F>,
    c: Matrix<F>,
}

/// The shape check shared by [`StateSpace::new`] and the free functions.
pub(crate) fn check_shapes<F>(
    a: &Matrix<F>,
    b: &Matrix<F>,
    c: &Matrix<F>,
) -> Result<(), SystemError> {
    let (n, cols) = a.shape();
    if n != cols {
        return Err(SystemError::NonSquareA { rows: n, cols });
    }
    if b.rows() != n {
        return Err(SystemError::InputMatrixRows {
            states: n,
            found: b.rows(),
        });
    }
    if c.cols() != n {
        return Err(SystemError::OutputMatrixCols {
            states: n,
            found: c.cols(),
        });
    }
    Ok(())
}

impl<F: Field> StateSpace<F> {
    pub fn new(a: Matrix<F>, b: Matrix<F>, c: Matrix<F>) -> Result<Self, SystemError> {
        check_shapes(&a, &b, &c)?;
        Ok(StateSpace { a, b, c })
    }

    pub fn a(&self) -> &Matrix<F> {
        &self.a
    }

    pub fn b(&self) -> &Matrix<F> {
        &self.b
    }

    pub fn c(&self) -> &Matrix<F> {
        &self.c
    }

    /// n, the dimension of A.
    pub fn states(&self) -> usize {
        self.a.rows()
    }

    /// m, the columns of B.
    pub fn inputs(&self) -> usize {
        self.b.cols()
    }

    /// p, the rows of C.
    pub fn outputs(&self) -> usize {
        self.c.rows()
    }

    /// C·A^k·B for k = 0..=k_max.
    pub fn markov_parameters(&self, k_max: usize) -> Vec<Matrix<F>> {
        let mut seq = MarkovSeq::new(&self.a, &self.b, &self.c);
        (0..=k_max).map(|k| seq.get(k).clone()).collect()
    }

    /// The relative degrees of G(s) = C(sI − A)⁻¹B, entrywise and by row.
    pub fn relative_degrees(&self) -> RelativeDegrees {
        let n = self.states();
        // Cayley–Hamilton: C·A^k·B for k < n determine every later one, so
        // n parameters (at least one, for the 0-state system) decide zero-ness.
        RelativeDegrees::from_markov(&self.markov_parameters(n.max(1) - 1))
    }

    /// The system with inputs and outputs swapped by transposition,
    /// (Aᵀ, Cᵀ, Bᵀ): detectability of (A, C) is stabilizability of (Aᵀ, Cᵀ).
    pub fn dual(&self) -> StateSpace<F> {
        StateSpace {
            a: self.a.transpose(),
            b: self.c.transpose(),
            c: self.b.transpose(),
        }
    }
}

/// C·A^k·B for k = 0..=k_max, computed iteratively as C·(A·(A^{k−1}B)), so
/// each step costs one n×n by n×m product and one p×n by n×m product.
pub fn markov_parameters<F: Field>(
    a: &Matrix<F>,
    b: &Matrix<F>,
    c: &Matrix<F>,
    k_max: usize,
) -> Result<Vec<Matrix<F>>, SystemError> {
    check_shapes(a, b, c)?;
    let mut seq = MarkovSeq::new(a, b, c);
    Ok((0..=k_max).map(|k| seq.get(k).clone()).collect())
}

/// The relative degrees of the entries and rows of G(s) = C(sI − A)⁻¹B.
pub fn relative_degrees<F: Field>(
    a: &Matrix<F>,
    b: &Matrix<F>,
    c: &Matrix<F>,
) -> Result<RelativeDegrees, SystemError> {
    check_shapes(a, b, c)?;
    let n = a.rows();
    Ok(RelativeDegrees::from_markov(&markov_parameters(
        a,
        b,
        c,
        n.max(1) - 1,
    )?))
}

/// Markov parameters generated on demand and cached: the interactor needs a
/// number of them that is only known while it is being built.
pub(crate) struct MarkovSeq<'a, F> {
    a: &'a Matrix<F>,
    c: &'a Matrix<F>,
    /// A^k·B for the last computed k.
    akb: Matrix<F>,
    params: Vec<Matrix<F>>,
}

impl<'a, F: Field> MarkovSeq<'a, F> {
    pub(crate) fn new(a: &'a Matrix<F>, b: &'a Matrix<F>, c: &'a Matrix<F>) -> Self {
        let first = c * b;
        MarkovSeq {
            a,
            c,
            akb: b.clone(),
            params: vec![first],
        }
    }

    /// C·A^k·B.
    pub(crate) fn get(&mut self, k: usize) -> &Matrix<F> {
        while self.params.len() <= k {
            self.akb = self.a * &self.akb;
            self.params.push(self.c * &self.akb);
        }
        &self.params[k]
    }

    pub(crate) fn states(&self) -> usize {
        self.a.rows()
    }

    /// (outputs, inputs) of G.
    pub(crate) fn shape(&self) -> (usize, usize) {
        self.params[0].shape()
    }
}

/// Relative degrees read off the Markov parameters of G(s) = Σ_{k≥1} C·A^{k−1}·B·s^{−k}:
/// entry (i, j) has relative degree k + 1 for the first k with (C·A^k·B)_ij ≠ 0.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RelativeDegrees {
    /// `entries[i][j]`; `None` when the entry is identically zero.
    pub entries: Vec<Vec<Option<usize>>>,
    /// The relative degree of row i (the least over its entries); `None`
    /// when the whole row is identically zero.
    pub rows: Vec<Option<usize>>,
}

impl RelativeDegrees {
    /// From C·A^k·B, k = 0, 1, …; `None` means zero in every parameter given,
    /// which is identical zero when the list covers k < n (Cayley–Hamilton).
    pub fn from_markov<F: Field>(markov: &[Matrix<F>]) -> RelativeDegrees {
        let (p, m) = markov.first().map_or((0, 0), Matrix::shape);
        let first_nonzero = |i: usize, j: usize| {
            markov
                .iter()
                .position(|mk| !mk[(i, j)].is_zero())
                .map(|k| k + 1)
        };
        let entries: Vec<Vec<Option<usize>>> = (0..p)
            .map(|i| (0..m).map(|j| first_nonzero(i, j)).collect())
            .collect();
        let rows = entries
            .iter()
            .map(|row| row.iter().flatten().min().copied())
            .collect();
        RelativeDegrees { entries, rows }
    }
}

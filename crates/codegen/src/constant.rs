//! Baked-in constants ([`Constant`]: doc lines, type, value) and their Rust text,
//! the builders every scheme's constants are made of, and the source line their
//! docs name.

use crate::CodegenError;
use crate::literal::{float, rust_f64};
use nalgebra::DMatrix;
use rotorproof_field::Q;
use rotorproof_matrix::Matrix;

/// A nested array of f64 literals.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Leaf(String),
    List(Vec<Value>),
}

/// One baked-in constant: its doc lines, type and value; `exact` holds the
/// exact values (row-major) it rounds, when it is exact (not a ZOH result).
#[derive(Clone, Debug)]
pub struct Constant {
    pub name: String,
    pub doc: Vec<String>,
    pub ty: String,
    pub value: Value,
    pub exact: Option<Vec<Q>>,
}

impl Constant {
    /// `pub const NAME: TY = VALUE;`. Arrays carry `#[rustfmt::skip]` and one
    /// innermost row a line: matrices stay readable as matrices, and rustfmt
    /// (whose array heuristics are not a stable spec) leaves them as written.
    pub fn code(&self) -> String {
        let head = format!("pub const {}: {} = ", self.name, self.ty);
        match &self.value {
            Value::Leaf(s) => format!("{head}{s};"),
            list => format!("#[rustfmt::skip]\n{head}{};", layout(list, 0)),
        }
    }

    /// Every literal, row-major.
    pub fn literals(&self) -> Vec<String> {
        fn walk(v: &Value, out: &mut Vec<String>) {
            match v {
                Value::Leaf(s) => out.push(s.clone()),
                Value::List(items) => items.iter().for_each(|i| walk(i, out)),
            }
        }
        let mut out = Vec::new();
        walk(&self.value, &mut out);
        out
    }
}

fn one_line(v: &Value) -> String {
    match v {
        Value::Leaf(s) => s.clone(),
        Value::List(items) => format!(
            "[{}]",
            items.iter().map(one_line).collect::<Vec<_>>().join(", ")
        ),
    }
}

/// A list of leaves on one line; a list of lists one element a line.
fn layout(v: &Value, indent: usize) -> String {
    let Value::List(items) = v else {
        return one_line(v);
    };
    if items.iter().all(|i| matches!(i, Value::Leaf(_))) {
        return one_line(v);
    }
    let pad = " ".repeat(indent + 4);
    let body: String = items
        .iter()
        .map(|i| format!("{pad}{},\n", layout(i, indent + 4)))
        .collect();
    format!("[\n{body}{}]", " ".repeat(indent))
}

pub(crate) fn leaf_q(q: &Q) -> Value {
    Value::Leaf(rust_f64(q))
}

pub(crate) fn matrix_value(m: &Matrix<Q>) -> Value {
    Value::List(
        (0..m.rows())
            .map(|i| Value::List((0..m.cols()).map(|j| leaf_q(&m[(i, j)])).collect()))
            .collect(),
    )
}

pub(crate) fn row_value(v: &[Q]) -> Value {
    Value::List(v.iter().map(leaf_q).collect())
}

pub(crate) fn f64_matrix_value(m: &DMatrix<f64>) -> Value {
    Value::List(
        (0..m.nrows())
            .map(|i| {
                Value::List(
                    (0..m.ncols())
                        .map(|j| Value::Leaf(float(m[(i, j)])))
                        .collect(),
                )
            })
            .collect(),
    )
}

pub(crate) fn exact_matrix(name: &str, doc: Vec<String>, m: &Matrix<Q>) -> Constant {
    let ty = format!("[[f64; {}]; {}]", m.cols(), m.rows());
    Constant {
        name: name.into(),
        doc,
        ty,
        value: matrix_value(m),
        exact: Some(m.as_slice().to_vec()),
    }
}

pub(crate) fn usize_const(name: &str, doc: &str, v: usize, src: &Source<'_>) -> Constant {
    let doc = vec![doc.to_string(), src.line("derived dimension")];
    Constant {
        name: name.into(),
        doc,
        ty: "usize".into(),
        value: Value::Leaf(v.to_string()),
        exact: None,
    }
}

pub(crate) fn scalar(name: &str, doc: Vec<String>, lit: String, exact: Option<Vec<Q>>) -> Constant {
    Constant {
        name: name.into(),
        doc,
        ty: "f64".into(),
        value: Value::Leaf(lit),
        exact,
    }
}

/// What every doc comment names.
#[derive(Clone, Copy, Debug)]
pub struct Source<'a> {
    pub path: &'a str,
    pub hash: u64,
    pub condition: &'a str,
}

impl Source<'_> {
    pub(crate) fn line(&self, eq: &str) -> String {
        format!(
            "Source: {} (fnv1a64 {:016x}), condition \"{}\", {eq}.",
            self.path, self.hash, self.condition
        )
    }
}

/// The last line of defence: `inf` or `NaN` in a constant would not compile
/// (and a controller with one would be meaningless), so refuse to write it.
pub(crate) fn check_finite(constants: &[Constant]) -> Result<(), CodegenError> {
    for c in constants.iter().filter(|c| c.ty.contains("f64")) {
        if let Some(l) = c
            .literals()
            .into_iter()
            .find(|l| !l.parse::<f64>().is_ok_and(f64::is_finite))
        {
            return Err(CodegenError(format!(
                "constant {} would be {l}, not a finite f64: the options are beyond what the design can represent",
                c.name
            )));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_non_finite_literal_is_refused_by_constant_name() {
        let ok = scalar("A", vec![], "1e300".into(), None);
        let flags = Constant {
            name: "F".into(),
            doc: vec![],
            ty: "[bool; 1]".into(),
            value: Value::List(vec![Value::Leaf("false".into())]),
            exact: None,
        };
        assert!(check_finite(&[ok.clone(), flags]).is_ok());
        for lit in ["inf", "-inf", "NaN"] {
            let c = Constant {
                name: "B".into(),
                doc: vec![],
                ty: "[f64; 2]".into(),
                value: Value::List(vec![Value::Leaf("1.0".into()), Value::Leaf(lit.into())]),
                exact: None,
            };
            let e = check_finite(&[ok.clone(), c]).expect_err(lit);
            assert!(
                e.0.starts_with(&format!("constant B would be {lit}, not a finite f64")),
                "{e}"
            );
        }
    }
}

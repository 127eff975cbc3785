//! The one way rotorproof walks a parsed input document (models, scenarios):
//! a [`Node`] is a value and its JSON path, read as the type the format
//! wants (exact numbers within [`NumberLimits::INPUT`], strings, arrays,
//! objects); an [`Obj`] checks off every key it reads, so the keys left over
//! at [`Obj::finish`] are "unknown field" errors naming their path. Every
//! error is a [`PathError`].

use crate::PathError;
use rotorproof_field::{NumberLimits, OrderedField, Q, Q23, quote, shorten_key};
use serde_json::{Map, Value};
use std::cell::RefCell;
use std::collections::BTreeSet;

type Res<T> = Result<T, PathError>;

/// `path.key`, or `key` at the top of the document.
pub fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

/// What a value is, for "expected …, found …".
pub fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

/// A JSON value and where it sits.
#[derive(Clone, Debug)]
pub struct Node<'a> {
    path: String,
    value: &'a Value,
}

impl<'a> Node<'a> {
    /// The whole document (path "").
    pub fn root(value: &'a Value) -> Node<'a> {
        Node::at(String::new(), value)
    }

    pub fn at(path: impl Into<String>, value: &'a Value) -> Node<'a> {
        Node {
            path: path.into(),
            value,
        }
    }

    pub fn path(&self) -> &str {
        &self.path
    }

    pub fn value(&self) -> &'a Value {
        self.value
    }

    /// A [`PathError`] at this node.
    pub fn error(&self, problem: impl Into<String>) -> PathError {
        PathError::new(self.path.as_str(), problem)
    }

    pub fn err<T>(&self, problem: impl Into<String>) -> Res<T> {
        Err(self.error(problem))
    }

    fn expected<T>(&self, what: &str) -> Res<T> {
        self.err(format!("expected {what}, found {}", kind(self.value)))
    }

    /// The text of a number or numeric string ("0.225", "9/40", "√3/2").
    fn number_text(&self) -> Res<String> {
        match self.value {
            Value::Number(n) => Ok(n.to_string()),
            Value::String(s) => Ok(s.clone()),
            _ => self.expected("a number"),
        }
    }

    /// An exact rational: a JSON number (its text, kept by
    /// `arbitrary_precision`) or a string such as "9/40", within [`NumberLimits::INPUT`].
    pub fn number(&self) -> Res<Q> {
        Q::parse_within(&self.number_text()?, &NumberLimits::INPUT)
            .or_else(|e| self.err(e.to_string()))
    }

    /// An exact element of Q(√2, √3): a rational as for [`Node::number`], or
    /// a string in the form `Q23` prints ("5√3/6", "3/16 + √2/32"), each of
    /// its numbers within [`NumberLimits::INPUT`].
    pub fn q23(&self) -> Res<Q23> {
        let text = self.number_text()?;
        if text.contains('√') || text.contains("sqrt") {
            Q23::parse_within(&text, &NumberLimits::INPUT).or_else(|e| self.err(e.to_string()))
        } else {
            self.number().map(Q23::from)
        }
    }

    pub fn positive(&self) -> Res<Q> {
        let q = self.number()?;
        if q.is_positive() {
            Ok(q)
        } else {
            self.err(format!("must be positive (got {q})"))
        }
    }

    pub fn nonnegative(&self) -> Res<Q> {
        let q = self.number()?;
        if q.is_negative() {
            self.err(format!("must not be negative (got {q})"))
        } else {
            Ok(q)
        }
    }

    /// A whole number ≥ 0 that fits a `usize`.
    pub fn count(&self) -> Res<usize> {
        let q = self.number()?;
        match q
            .is_integer()
            .then(|| usize::try_from(q.floor()))
            .and_then(Result::ok)
        {
            Some(n) => Ok(n),
            None => self.err(format!("expected a whole number, got {q}")),
        }
    }

    /// The nearest double of an exact number (simulation input); finite.
    pub fn float(&self) -> Res<f64> {
        let q = self.number()?;
        let x = q.to_f64();
        if x.is_finite() {
            Ok(x)
        } else {
            self.err(format!("{q} is out of the floating-point range"))
        }
    }

    pub fn string(&self) -> Res<&'a str> {
        match self.value {
            Value::String(s) => Ok(s),
            _ => self.expected("a string"),
        }
    }

    /// The value of the word written here, one of `words`; otherwise
    /// "'x' is not `what`" (say `what` with the choices: "a drag law (absolute, per_mass)").
    pub fn one_of<T: Copy>(&self, words: &[(&str, T)], what: &str) -> Res<T> {
        let s = self.string()?;
        match words.iter().find(|(w, _)| *w == s) {
            Some((_, v)) => Ok(*v),
            None => self.err(format!("{} is not {what}", quote(s))),
        }
    }

    pub fn boolean(&self) -> Res<bool> {
        match self.value {
            Value::Bool(b) => Ok(*b),
            _ => self.expected("a boolean"),
        }
    }

    /// The entries of an array, each at `path[i]`.
    pub fn items(&self) -> Res<Vec<Node<'a>>> {
        match self.value {
            Value::Array(a) => Ok(a
                .iter()
                .enumerate()
                .map(|(i, v)| Node::at(format!("{}[{i}]", self.path), v))
                .collect()),
            _ => self.expected("an array"),
        }
    }

    /// An array of exactly `n` entries; otherwise `problem(len)` at this node.
    pub fn items_exactly(
        &self,
        n: usize,
        problem: impl FnOnce(usize) -> String,
    ) -> Res<Vec<Node<'a>>> {
        let items = self.items()?;
        if items.len() == n {
            Ok(items)
        } else {
            self.err(problem(items.len()))
        }
    }

    /// The object here, its keys to be checked off.
    pub fn object(&self) -> Res<Obj<'a>> {
        match self.value {
            Value::Object(map) => Ok(Obj {
                path: self.path.clone(),
                map,
                used: RefCell::new(BTreeSet::new()),
            }),
            _ => self.expected("an object"),
        }
    }

    /// A map with free keys: each key (shortened) and its value at `path.key`.
    pub fn entries(&self) -> Res<Vec<(&'a str, Node<'a>)>> {
        match self.value {
            Value::Object(map) => Ok(map
                .iter()
                .map(|(k, v)| (k.as_str(), Node::at(join(&self.path, &shorten_key(k)), v)))
                .collect()),
            _ => self.expected("an object"),
        }
    }
}

/// An object whose keys are checked off as they are read; leftovers are
/// errors at [`Obj::finish`]. A key given as `null` counts as absent.
pub struct Obj<'a> {
    path: String,
    map: &'a Map<String, Value>,
    used: RefCell<BTreeSet<&'a str>>,
}

impl<'a> Obj<'a> {
    pub fn path(&self) -> &str {
        &self.path
    }

    /// The path of `key` in this object.
    pub fn key_path(&self, key: &str) -> String {
        join(&self.path, key)
    }

    /// An error at `key` of this object.
    pub fn error_at(&self, key: &str, problem: impl Into<String>) -> PathError {
        PathError::new(self.key_path(key), problem)
    }

    /// `key` read by `f`, or `None` when it is absent (or null).
    pub fn opt<T>(&self, key: &'a str, f: impl FnOnce(Node<'a>) -> Res<T>) -> Res<Option<T>> {
        self.used.borrow_mut().insert(key);
        match self.map.get(key) {
            None | Some(Value::Null) => Ok(None),
            Some(v) => f(Node::at(self.key_path(key), v)).map(Some),
        }
    }

    /// `key` read by `f`; "missing" when absent.
    pub fn req<T>(&self, key: &'a str, f: impl FnOnce(Node<'a>) -> Res<T>) -> Res<T> {
        self.opt(key, f)?
            .ok_or_else(|| self.error_at(key, "missing"))
    }

    /// Declares every key this object may have and checks now, before they
    /// are read, that it has no other (so a misspelt key is reported as
    /// unknown rather than the key it should have been as missing).
    pub fn known(&self, keys: &[&'a str]) -> Res<()> {
        self.used.borrow_mut().extend(keys);
        self.check()
    }

    /// Every key was read (or declared [`Obj::known`]): the first one that
    /// was not is an unknown field.
    pub fn finish(self) -> Res<()> {
        self.check()
    }

    fn check(&self) -> Res<()> {
        let used = self.used.borrow();
        match self.map.keys().find(|k| !used.contains(k.as_str())) {
            None => Ok(()),
            Some(k) => {
                let known: Vec<&str> = used.iter().copied().collect();
                Err(self.error_at(&shorten_key(k), unknown_field(k, &known)))
            }
        }
    }
}

/// "unknown field (did you mean 'mass'?)" for a near miss, else the known
/// keys, shortened so that the error stays one readable line.
fn unknown_field(key: &str, known: &[&str]) -> String {
    let near = known
        .iter()
        .map(|k| (edit_distance(key, k), *k))
        .filter(|(d, k)| *d <= 2 && *d < k.chars().count())
        .min();
    if let Some((_, k)) = near {
        return format!("unknown field (did you mean '{k}'?)");
    }
    let mut list = String::new();
    for (i, k) in known.iter().enumerate() {
        if list.len() + k.len() > 90 {
            list.push_str(&format!(", … {} more", known.len() - i));
            break;
        }
        if i > 0 {
            list.push_str(", ");
        }
        list.push_str(k);
    }
    format!("unknown field (known here: {list})")
}

/// Levenshtein distance over characters (keys are short).
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for j in 0..b.len() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != b[j]))
                .min(row[j] + 1)
                .min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

//! The certificate: what was proved and the proof data, as typed values
//! serialized with serde (and described by schemars).
//!
//! Format `rotorproof-certificate/1` (every number an exact rational as a
//! string, e.g. "-3/4"; polynomials as coefficient arrays, constant term first):
//!
//! ```text
//! { "format": "rotorproof-certificate/1",
//!   "model": string,
//!   ...H (the caller's top-level fields; rotorproof-families: "failure_geometry"),
//!   "families": [ {
//!       "name": string (the family kind, e.g. "hover"),
//!       "condition": string (e.g. "hover(psi symbolic, t_psi = tan(psi/2))"),
//!       "angle": string (e.g. "psi"),
//!       "degrees": { "lo": q, "lo_open": bool, "hi": q, "hi_open": bool },
//!       "variables": [ { "name": "t_psi", "lo": bound, "hi": bound } ],
//!       "minors": [string] (Δ_1 … Δ_k, as the multipoly crate prints them),
//!       "pattern": "+---",
//!       "proofs": [ one per minor, in order:
//!           { "minor": k, "sign": "+"|"-", "method": "constant", "value": q }
//!         | { "minor": k, "sign": "+"|"-", "method": "sturm", "var": name, "sample": q,
//!             "numerator": sturm, "denominator": sturm }
//!         | { "minor": k, "sign": "+"|"-", "method": "bernstein", "vars": [name],
//!             "numerator": bern, "denominator": bern }
//!         | { "minor": k, "sign": "+"|"-", "method": "factored", "vars": [name],
//!             "numerator": fside, "denominator": fside } ],
//!       ...C (the caller's family fields; rotorproof-families: "failed"),
//!       "radicals"?: [ { "var": name, "square": q } ] } ] }
//! bound: { "open": q } | { "closed": q } | "-inf" | "+inf"
//! sturm: { "coeffs": [q], "square_free": [q], "sturm": [[q]], "roots": 0, "sign": "+"|"-" }
//! bern:  { "terms": [ { "c": q, "e": [int] (exponent of each of "vars") } ], "sign": "+"|"-",
//!          "tree": node }
//! node:  { "leaf": "+"|"-" } | { "split": int (index into "vars"), "at": q, "lo": node, "hi": node }
//! fside: { "terms": [ { "c": q, "e": [int] (exponent of each of "vars") } ], "unit": q,
//!          "factors": [factor], "sign": "+"|"-" }
//! factor: { "method": "sturm", "var": name, "sample": q, "poly": sturm }
//!       | { "method": "bernstein", "vars": [name], "poly": bern }
//! ```
//!
//! A factored side claims terms = unit · Π factors (the checker multiplies
//! out and compares exactly) and sign = sign(unit) · Π factor signs. A Sturm
//! factor is a polynomial in its one variable with no root in that
//! variable's interval as stated (open or infinite bounds included), its
//! sample inside; a Bernstein factor is proved on the closed box of its
//! variables ([`crate::factored`]).
//!
//! A Bernstein tree's root box is the closure of the variables' bounds; a
//! split at `at` (strictly inside the current range of that variable) gives
//! the children [lo, at] and [at, hi], so the leaves cover the box. The
//! checker recomputes each leaf's Bernstein coefficients from the stored
//! terms and the leaf box and checks they all have the leaf's sign.
//!
//! What the checker (crates/certcheck) re-verifies, and its limits, are in
//! docs/certificates.md: the proofs, and that the stated claim
//! (family kind, condition, angle, variables, degrees → t-bounds, radicals,
//! compensable failure pattern from "failure_geometry") is what they prove.
//! The t-interval is an exact or outer image of the degree bounds
//! ([`crate::angle`]).
//!
//! This module owns the document of proved sign patterns over boxes; it
//! does not know what a family's condition means. The two fields that name
//! airframe concepts ("failure_geometry" at the top, "failed" in a family)
//! come from the families crate through the extension parameters `H` and
//! `C` of [`Certificate`] and [`FamilyCert`] (flattened into the object;
//! [`NoExtension`] adds nothing).
//!
//! Every struct declares its fields in alphabetical order, so serializing it
//! directly gives the same text as serializing it through a
//! `serde_json::Value` (whose map sorts keys): the text the certificates
//! have always had.

use crate::{
    BernsteinNode, BernsteinProof, BernsteinTree, Bound, Factor, FactoredProof, FactoredSide,
    Interval, MinorOutcome, PatternProof, PolySturm, SignProof, SturmProof,
};
use rotorproof_field::{Q, Sign};
use rotorproof_multipoly::{MPoly, RatFunc, Var};
use rotorproof_poly::Poly;
use schemars::{JsonSchema, Schema, SchemaGenerator, json_schema};
use serde::Serialize;
use std::borrow::Cow;

pub const FORMAT: &str = "rotorproof-certificate/1";

/// An exact rational as text: an integer or "p/q" in lowest terms, q > 1.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(transparent)]
pub struct Rational(pub String);

impl From<&Q> for Rational {
    fn from(x: &Q) -> Rational {
        Rational(x.to_string())
    }
}

impl JsonSchema for Rational {
    fn schema_name() -> Cow<'static, str> {
        "Rational".into()
    }

    fn json_schema(_: &mut SchemaGenerator) -> Schema {
        json_schema!({
            "type": "string",
            "pattern": "^-?[0-9]+(/[0-9]+)?$",
            "description": "An exact rational: an integer or p/q in lowest terms, e.g. \"-3/4\"."
        })
    }
}

fn q(x: &Q) -> Rational {
    Rational::from(x)
}

fn poly(p: &Poly<Q>) -> Vec<Rational> {
    p.coeffs().iter().map(q).collect()
}

/// A proved sign ("0" is never proved).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, JsonSchema)]
pub enum SignSymbol {
    #[serde(rename = "+")]
    Plus,
    #[serde(rename = "-")]
    Minus,
}

impl SignSymbol {
    /// `None` for zero.
    pub fn of(s: Sign) -> Option<SignSymbol> {
        match s {
            Sign::Positive => Some(SignSymbol::Plus),
            Sign::Negative => Some(SignSymbol::Minus),
            Sign::Zero => None,
        }
    }
}

/// One end of a variable's interval.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub enum BoundCert {
    #[serde(rename = "-inf")]
    NegInf,
    #[serde(rename = "+inf")]
    PosInf,
    #[serde(rename = "open")]
    Open(Rational),
    #[serde(rename = "closed")]
    Closed(Rational),
}

impl From<&Bound> for BoundCert {
    fn from(b: &Bound) -> BoundCert {
        match b {
            Bound::NegInf => BoundCert::NegInf,
            Bound::PosInf => BoundCert::PosInf,
            Bound::Open(x) => BoundCert::Open(q(x)),
            Bound::Closed(x) => BoundCert::Closed(q(x)),
        }
    }
}

/// A variable of the box and its bounds.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct VariableCert {
    pub hi: BoundCert,
    pub lo: BoundCert,
    pub name: String,
}

impl VariableCert {
    pub fn new(name: &str, iv: &Interval) -> VariableCert {
        VariableCert {
            hi: (&iv.hi).into(),
            lo: (&iv.lo).into(),
            name: name.to_string(),
        }
    }
}

/// The angle's bounds in degrees, each open or closed.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct Degrees {
    pub hi: Rational,
    pub hi_open: bool,
    pub lo: Rational,
    pub lo_open: bool,
}

impl Degrees {
    pub fn new((lo, lo_open, hi, hi_open): &(Q, bool, Q, bool)) -> Degrees {
        Degrees {
            hi: q(hi),
            hi_open: *hi_open,
            lo: q(lo),
            lo_open: *lo_open,
        }
    }
}

/// A variable standing for a square root, and its square.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct Radical {
    pub square: Rational,
    pub var: String,
}

/// A polynomial in one variable, square-free part, Sturm sequence and the
/// number of roots in the interval (0 for a proof).
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct SturmCert {
    /// Coefficients, constant term first.
    pub coeffs: Vec<Rational>,
    pub roots: usize,
    pub sign: SignSymbol,
    pub square_free: Vec<Rational>,
    pub sturm: Vec<Vec<Rational>>,
}

impl SturmCert {
    fn new(s: &PolySturm) -> Option<SturmCert> {
        Some(SturmCert {
            coeffs: poly(&s.poly),
            roots: s.roots,
            sign: SignSymbol::of(s.sign)?,
            square_free: poly(&s.square_free),
            sturm: s.sturm.iter().map(poly).collect(),
        })
    }
}

/// One term c·Π vars^e of a polynomial in the variables "vars".
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct Term {
    pub c: Rational,
    /// The exponent of each of "vars", in order.
    pub e: Vec<u32>,
}

fn terms(p: &MPoly, vars: &[Var]) -> Vec<Term> {
    p.terms()
        .map(|(m, c)| Term {
            c: q(c),
            e: vars.iter().map(|v| m.exponent(v)).collect(),
        })
        .collect()
}

/// A node of a Bernstein subdivision tree.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum NodeCert {
    /// Every Bernstein coefficient on this box has the sign.
    Leaf { leaf: SignSymbol },
    /// Variable `split` (index into "vars") cut at `at`: [lo, at] and [at, hi].
    Split {
        at: Rational,
        hi: Box<NodeCert>,
        lo: Box<NodeCert>,
        split: usize,
    },
}

impl NodeCert {
    fn new(n: &BernsteinNode) -> Option<NodeCert> {
        Some(match n {
            BernsteinNode::Leaf { sign } => NodeCert::Leaf {
                leaf: SignSymbol::of(*sign)?,
            },
            BernsteinNode::Split { var, at, children } => NodeCert::Split {
                at: q(at),
                hi: Box::new(NodeCert::new(&children[1])?),
                lo: Box::new(NodeCert::new(&children[0])?),
                split: *var,
            },
        })
    }
}

/// A polynomial and the Bernstein tree proving its sign on the closed box.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct BernsteinCert {
    pub sign: SignSymbol,
    pub terms: Vec<Term>,
    pub tree: NodeCert,
}

impl BernsteinCert {
    fn new(t: &BernsteinTree, vars: &[Var]) -> Option<BernsteinCert> {
        Some(BernsteinCert {
            sign: SignSymbol::of(t.sign)?,
            terms: terms(&t.poly, vars),
            tree: NodeCert::new(&t.root)?,
        })
    }
}

macro_rules! method_tag {
    ($name:ident, $text:literal) => {
        #[doc = concat!("The method tag \"", $text, "\".")]
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, JsonSchema)]
        pub enum $name {
            #[serde(rename = $text)]
            Tag,
        }
    };
}

method_tag!(ConstantTag, "constant");
method_tag!(SturmTag, "sturm");
method_tag!(BernsteinTag, "bernstein");
method_tag!(FactoredTag, "factored");

/// A factor of a factored side.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum FactorCert {
    /// One variable, no root in its interval as stated, `sample` inside.
    Sturm {
        method: SturmTag,
        poly: SturmCert,
        sample: Rational,
        var: String,
    },
    /// Proved on the closed box of its variables.
    Bernstein {
        method: BernsteinTag,
        poly: BernsteinCert,
        vars: Vec<String>,
    },
}

fn names(vars: &[crate::VarBound]) -> (Vec<String>, Vec<Var>) {
    let n: Vec<String> = vars.iter().map(|v| v.name.clone()).collect();
    let v = n.iter().map(|n| Var::new(n)).collect();
    (n, v)
}

impl FactorCert {
    fn new(f: &Factor) -> Option<FactorCert> {
        Some(match f {
            Factor::Sturm(s) => FactorCert::Sturm {
                method: SturmTag::Tag,
                poly: SturmCert::new(&s.data)?,
                sample: q(&s.sample),
                var: s.var.clone(),
            },
            Factor::Bernstein { vars, tree } => {
                let (n, v) = names(vars);
                FactorCert::Bernstein {
                    method: BernsteinTag::Tag,
                    poly: BernsteinCert::new(tree, &v)?,
                    vars: n,
                }
            }
        })
    }
}

/// terms = unit · Π factors, sign = sign(unit) · Π factor signs.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct FactoredSideCert {
    pub factors: Vec<FactorCert>,
    pub sign: SignSymbol,
    pub terms: Vec<Term>,
    pub unit: Rational,
}

impl FactoredSideCert {
    fn new(s: &FactoredSide, vars: &[Var]) -> Option<FactoredSideCert> {
        Some(FactoredSideCert {
            factors: s
                .factors
                .iter()
                .map(FactorCert::new)
                .collect::<Option<_>>()?,
            sign: SignSymbol::of(s.sign)?,
            terms: terms(&s.poly, vars),
            unit: q(&s.unit),
        })
    }
}

/// The proof of one minor ("minor": k from 1), by its method.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum MinorProofCert {
    /// A nonzero constant.
    Constant {
        method: ConstantTag,
        minor: usize,
        sign: SignSymbol,
        value: Rational,
    },
    /// One variable: Sturm counts of numerator and denominator, both 0.
    Sturm {
        denominator: SturmCert,
        method: SturmTag,
        minor: usize,
        numerator: SturmCert,
        sample: Rational,
        sign: SignSymbol,
        var: String,
    },
    /// Several variables on a closed box: Bernstein subdivision trees.
    Bernstein {
        denominator: BernsteinCert,
        method: BernsteinTag,
        minor: usize,
        numerator: BernsteinCert,
        sign: SignSymbol,
        vars: Vec<String>,
    },
    /// Several variables, each side a product of one-signed factors.
    Factored {
        denominator: FactoredSideCert,
        method: FactoredTag,
        minor: usize,
        numerator: FactoredSideCert,
        sign: SignSymbol,
        vars: Vec<String>,
    },
}

impl MinorProofCert {
    /// The proof of minor `k` (from 1), or `None` when it was not proved.
    pub fn new(k: usize, minor: &RatFunc, o: &MinorOutcome) -> Option<MinorProofCert> {
        let MinorOutcome::Proved { sign, proof } = o else {
            return None;
        };
        let sign = SignSymbol::of(*sign)?;
        Some(match proof {
            SignProof::Constant => MinorProofCert::Constant {
                method: ConstantTag::Tag,
                minor: k,
                sign,
                value: q(&minor.as_constant()?),
            },
            SignProof::Sturm(p) => sturm_proof(k, sign, p)?,
            SignProof::Bernstein(b) => bernstein_proof(k, sign, b)?,
            SignProof::Factored(f) => factored_proof(k, sign, f)?,
        })
    }
}

fn sturm_proof(minor: usize, sign: SignSymbol, p: &SturmProof) -> Option<MinorProofCert> {
    Some(MinorProofCert::Sturm {
        denominator: SturmCert::new(&p.denom)?,
        method: SturmTag::Tag,
        minor,
        numerator: SturmCert::new(&p.numer)?,
        sample: q(&p.sample),
        sign,
        var: p.var.clone(),
    })
}

fn bernstein_proof(minor: usize, sign: SignSymbol, b: &BernsteinProof) -> Option<MinorProofCert> {
    let (n, v) = names(&b.vars);
    Some(MinorProofCert::Bernstein {
        denominator: BernsteinCert::new(&b.denom, &v)?,
        method: BernsteinTag::Tag,
        minor,
        numerator: BernsteinCert::new(&b.numer, &v)?,
        sign,
        vars: n,
    })
}

fn factored_proof(minor: usize, sign: SignSymbol, f: &FactoredProof) -> Option<MinorProofCert> {
    let (n, v) = names(&f.vars);
    Some(MinorProofCert::Factored {
        denominator: FactoredSideCert::new(&f.denom, &v)?,
        method: FactoredTag::Tag,
        minor,
        numerator: FactoredSideCert::new(&f.numer, &v)?,
        sign,
        vars: n,
    })
}

/// An extension that adds no field.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, JsonSchema)]
pub struct NoExtension {}

/// One proved family as it goes into the certificate.
pub struct FamilyEntry<'a> {
    pub name: &'a str,
    pub condition: &'a str,
    pub angle: &'a str,
    pub degrees: &'a (Q, bool, Q, bool),
    pub proof: &'a PatternProof,
    /// Variables standing for square roots and their squares, written as
    /// "radicals" when non-empty.
    pub radicals: &'a [(String, Q)],
}

/// A proved family: the claim (name, condition, angle, degrees, variables,
/// minors, pattern) and one proof per minor.
// `C` adds the caller's own claim fields, flattened between "degrees" and
// "minors" (for the sorted key order their names sort between those two).
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[schemars(rename = "Family")]
pub struct FamilyCert<C = NoExtension> {
    /// The symbolic angle(s), e.g. "psi" or "phi, theta, psi".
    pub angle: String,
    /// The condition, e.g. "hover(psi symbolic, t_psi = tan(psi/2))".
    pub condition: String,
    /// The angle's bounds in degrees.
    pub degrees: Degrees,
    #[serde(flatten)]
    pub claim: C,
    /// Δ_1 … Δ_k, as the multipoly crate prints them.
    pub minors: Vec<String>,
    /// The family kind, e.g. "hover", "cruise_x", "fixed_attitude".
    pub name: String,
    /// The proved signs of the minors, e.g. "+---".
    #[schemars(pattern(r"^[+-]+$"))]
    pub pattern: String,
    /// One per minor, in order.
    pub proofs: Vec<MinorProofCert>,
    /// Variables standing for square roots (left out when none).
    #[serde(skip_serializing_if = "Vec::is_empty", default)]
    pub radicals: Vec<Radical>,
    /// The box: each variable's bounds.
    pub variables: Vec<VariableCert>,
}

impl<C> FamilyCert<C> {
    /// The family of a fully proved pattern (`None` when a minor is not
    /// proved), with the caller's claim fields `claim`.
    pub fn new(f: &FamilyEntry, claim: C) -> Option<FamilyCert<C>> {
        let p = f.proof;
        let proofs: Option<Vec<MinorProofCert>> = p
            .minors
            .iter()
            .zip(&p.outcomes)
            .enumerate()
            .map(|(i, (m, o))| MinorProofCert::new(i + 1, m, o))
            .collect();
        Some(FamilyCert {
            angle: f.angle.to_string(),
            condition: f.condition.to_string(),
            degrees: Degrees::new(f.degrees),
            claim,
            minors: p.minors.iter().map(|m| m.to_string()).collect(),
            name: f.name.to_string(),
            pattern: p.pattern()?,
            proofs: proofs?,
            radicals: f
                .radicals
                .iter()
                .map(|(n, sq)| Radical {
                    square: q(sq),
                    var: n.clone(),
                })
                .collect(),
            variables: p
                .vars
                .iter()
                .map(|v| VariableCert::new(&v.name, &v.interval))
                .collect(),
        })
    }
}

/// The format tag "rotorproof-certificate/1".
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, JsonSchema)]
pub enum FormatTag {
    #[default]
    #[serde(rename = "rotorproof-certificate/1")]
    V1,
}

/// A rotorproof sign certificate: the model's name and its proved families,
/// every number an exact rational as a string.
// `H` adds the caller's top-level fields, flattened first (for the sorted
// key order their names sort before "families"); `C` each family's.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[schemars(rename = "Certificate")]
pub struct Certificate<H = NoExtension, C = NoExtension> {
    #[serde(flatten)]
    pub header: H,
    pub families: Vec<FamilyCert<C>>,
    pub format: FormatTag,
    /// The model's name.
    pub model: String,
}

impl<H, C> Certificate<H, C> {
    pub fn new(model: &str, header: H, families: Vec<FamilyCert<C>>) -> Certificate<H, C> {
        Certificate {
            header,
            families,
            format: FormatTag::V1,
            model: model.to_string(),
        }
    }
}

/// The certificate for `families` without extensions, or `None` if any of
/// them is not fully proved (only proofs are certified).
pub fn certificate(model: &str, families: &[FamilyEntry]) -> Option<Certificate> {
    let fams: Option<Vec<FamilyCert>> = families
        .iter()
        .map(|f| FamilyCert::new(f, NoExtension {}))
        .collect();
    Some(Certificate::new(model, NoExtension {}, fams?))
}

/// The JSON Schema of a certificate with the extensions `H` and `C`.
pub fn schema_of<H: JsonSchema, C: JsonSchema>() -> Schema {
    schemars::schema_for!(Certificate<H, C>)
}

/// The JSON Schema of a certificate without extensions.
pub fn certificate_schema() -> Schema {
    schema_of::<NoExtension, NoExtension>()
}

/// Pretty JSON text of a certificate, newline-terminated (as `prove --out`
/// writes it).
pub fn to_text<H: Serialize, C: Serialize>(
    cert: &Certificate<H, C>,
) -> Result<String, serde_json::Error> {
    Ok(serde_json::to_string_pretty(cert)? + "\n")
}

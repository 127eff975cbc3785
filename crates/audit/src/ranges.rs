//! Sign-range claims: "if θ_o ∈ (a·π, b·π) the leading principal minors of
//! K_p have the signs …". Each printed range is decided by the prover
//! ([`rotorproof_proof::prove_pattern`], Sturm in one angle) for the built-in
//! quadrotor (Table 6.1 parameters), and symbolically (m, J, g > 0, by
//! coefficient signs) where the range maps onto a half-angle tangent in
//! (−1, 1). A range inside (−180°, 180°) uses t = tan(α/2); a range inside
//! (0°, 360°) around 180° uses u = cot(α/2), i.e. t = 1/u, and u ∈ (−1, 1) is
//! exactly α ∈ (90°, 270°).

use crate::finding::{Finding, Verdict, str_of};
use crate::interactors::{POSITIVE, Setup, condition, derive, model_of};
use rotorproof_airframe::builtin;
use rotorproof_design::{airframe_model, certified_pattern};
use rotorproof_dynamics::{Angle, Model, RatFunc};
use rotorproof_field::{Field, OrderedField, Q};
use rotorproof_interactor::{Interactor, leading_minors};
use rotorproof_poly::{Interval, RootInterval};
use rotorproof_proof::angle::half_tan_interval;
use rotorproof_proof::{Limits, MinorOutcome, VarBound, prove_pattern};
use serde_json::Value;

/// One printed range as a box in one variable.
#[derive(Clone)]
pub(crate) struct Piece {
    /// The range as printed, e.g. "θ_o ∈ (0.77π, 1.23π)".
    pub(crate) label: String,
    pub(crate) var: String,
    /// t = tan(α/2) in terms of `var`.
    pub(crate) t: RatFunc,
    pub(crate) interval: Interval,
    /// t = 1/u: α = 180° − 2·atan(u).
    flipped: bool,
    /// False for a plain parameter such as ż_o (its value is shown as is).
    is_angle: bool,
}

impl Piece {
    /// The angle in degrees of a value of the variable (display only).
    fn show(&self, v: &Q) -> String {
        if !self.is_angle {
            return format!("{:.3}", v.to_f64());
        }
        let a = 2.0 * v.to_f64().atan().to_degrees();
        format!("{:.1}°", if self.flipped { 180.0 - a } else { a })
    }

    /// An angle whose half-angle tangent is the variable itself, unbounded.
    pub(crate) fn half_tangent(var: &str) -> Piece {
        let t = RatFunc::var(var);
        Piece {
            label: var.to_string(),
            var: var.to_string(),
            t,
            interval: Interval::all(),
            flipped: false,
            is_angle: true,
        }
    }

    /// A parameter over the whole real line (e.g. "zdot_o").
    pub(crate) fn real_line(var: &str, label: &str) -> Piece {
        let t = RatFunc::zero();
        Piece {
            label: label.to_string(),
            var: var.to_string(),
            t,
            interval: Interval::all(),
            flipped: false,
            is_angle: false,
        }
    }

    /// The range is exactly a half-angle tangent in (−1, 1).
    pub(crate) fn unit(&self) -> bool {
        self.interval == Interval::open(-Q::one(), Q::one())
    }
}

pub(crate) fn greek(angle: &str) -> &str {
    match angle {
        "psi" => "ψ",
        "theta" => "θ",
        "phi" => "φ",
        other => other,
    }
}

fn parse_q(s: &str) -> Result<Q, String> {
    Q::parse(s).map_err(|e| format!("claims: '{s}': {e}"))
}

/// The open range (lo·π, hi·π) of `angle` as a box.
pub(crate) fn piece(angle: &str, lo: &str, hi: &str) -> Result<Piece, String> {
    let label = format!("{} ∈ ({lo}·π, {hi}·π)", greek(angle));
    let (mut a, mut b) = (parse_q(lo)? * Q::from(180), parse_q(hi)? * Q::from(180));
    if a >= b {
        return Err(format!("claims: {label} is empty"));
    }
    let turn = Q::from(360);
    while a <= Q::from(-180) {
        (a, b) = (a + turn.clone(), b + turn.clone());
    }
    while a > Q::from(180) {
        (a, b) = (a - turn.clone(), b - turn.clone());
    }
    let direct = b < Q::from(180);
    if !direct && (b >= turn || a <= Q::zero()) {
        return Err(format!(
            "claims: {label} is not inside (−180°, 180°) or (0°, 360°)"
        ));
    }
    let (var, t, interval) = if direct {
        let var = format!("t_{angle}");
        (
            var.clone(),
            RatFunc::var(var.as_str()),
            half_tan_interval(&a, true, &b, true)?,
        )
    } else {
        let var = format!("u_{angle}");
        let t = RatFunc::one()
            .checked_div(&RatFunc::var(var.as_str()))
            .ok_or("1/u")?;
        let (lo, hi) = (Q::from(180) - b, Q::from(180) - a);
        (var, t, half_tan_interval(&lo, true, &hi, true)?)
    };
    Ok(Piece {
        label,
        var,
        t,
        interval,
        flipped: !direct,
        is_angle: true,
    })
}

/// The leading principal minors of K_p (K_pc when compensated) of `model`
/// at `cond` with `angle` given by the piece and every other angle zero.
pub(crate) fn minors_at(
    model: Model,
    cond: &str,
    angle: &str,
    p: &Piece,
    comp: bool,
) -> Result<Vec<RatFunc>, String> {
    let x = interactor_at(model, cond, Some((angle, p)), comp)?;
    leading_minors(&x.kp).map_err(|e| e.to_string())
}

/// ξ_m and K_p (K_pc) at `cond` with the given angle symbolic as in the piece
/// and every other angle zero.
pub(crate) fn interactor_at(
    model: Model,
    cond: &str,
    angle: Option<(&str, &Piece)>,
    comp: bool,
) -> Result<Interactor<RatFunc>, String> {
    let at = match angle {
        Some((_, p)) => Angle::from_half_tan_expr(p.t.clone()).map_err(|e| e.to_string())?,
        None => Angle::zero(),
    };
    let name = angle.map(|(a, _)| a);
    let (cond, _) = condition(cond, &|a| {
        Ok(if Some(a) == name {
            at.clone()
        } else {
            Angle::zero()
        })
    })?;
    derive(&Setup {
        model,
        cond,
        angles: vec![],
        compensated: comp,
    })
}

/// The built-in quadrotor's model (the under-actuated K_p does not depend on
/// the rotor geometry, so X and + give the same minors).
pub(crate) fn quad_model() -> Result<Model, String> {
    let a = builtin("quad", "X").map_err(|e| e.to_string())?;
    airframe_model(&a).map_err(|e| e.to_string())
}

fn where_it_changes(p: &Piece, roots: &[RootInterval]) -> String {
    let at: Vec<String> = roots
        .iter()
        .map(|r| p.show(&((r.lo() + r.hi()) / Q::from(2))))
        .collect();
    at.join(", ")
}

/// The prover's verdict on each minor over one piece for the quadrotor:
/// (disagreements, undecided minors, the line to print).
pub(crate) fn prove_piece(
    minors: &[RatFunc],
    p: &Piece,
    stated: &[char],
) -> Result<(Vec<String>, usize, String), String> {
    let bx = [VarBound {
        name: p.var.clone(),
        interval: p.interval.clone(),
    }];
    let proof = prove_pattern(minors, &bx, &Limits::default()).map_err(|e| e.to_string())?;
    let (mut differ, mut undecided, mut got) = (Vec::new(), 0, String::new());
    for (k, (o, want)) in proof.outcomes.iter().zip(stated).enumerate() {
        match o {
            MinorOutcome::Proved { sign, .. } => {
                got.push(sign.symbol());
                if sign.symbol() != *want {
                    differ.push(format!(
                        "  Δ_{}: text {want}, proved {} on the whole range",
                        k + 1,
                        sign.symbol()
                    ));
                }
            }
            MinorOutcome::Counterexample(c) => {
                got.push('±');
                let roots = if c.sign_changes.is_empty() {
                    &c.zeros
                } else {
                    &c.sign_changes
                };
                let what = if c.sign_changes.is_empty() {
                    "vanishes"
                } else {
                    "changes sign"
                };
                differ.push(format!(
                    "  Δ_{}: text {want}, but it {what} at {} ≈ {}",
                    k + 1,
                    p.label.split(' ').next().unwrap_or(""),
                    where_it_changes(p, roots)
                ));
            }
            MinorOutcome::Undecided { .. } => {
                got.push('?');
                undecided += 1;
            }
        }
    }
    Ok((
        differ,
        undecided,
        format!("{}, quad (Table 6.1), prover: {got}", p.label),
    ))
}

/// One claim of the `sign_ranges` list.
pub(crate) fn sign_range_claim(c: &Value) -> Result<Finding, String> {
    let cond = str_of(c, "condition")?;
    let angle = str_of(c, "angle")?;
    let stated: Vec<char> = str_of(c, "signs")?.chars().collect();
    let comp = crate::interactors::compensated(c)?;
    let ranges = c["ranges_pi"]
        .as_array()
        .ok_or("claims: 'ranges_pi' must be a list of [lo, hi]")?;
    let (mut details, mut differ, mut undecided) = (Vec::new(), false, false);
    for r in ranges {
        let ends: Vec<&str> = r
            .as_array()
            .into_iter()
            .flatten()
            .filter_map(Value::as_str)
            .collect();
        let [lo, hi] = ends[..] else {
            return Err("claims: a range is [lo, hi] in units of π".into());
        };
        let p = piece(&angle, lo, hi)?;
        let minors = minors_at(quad_model()?, &cond, &angle, &p, comp)?;
        if minors.len() != stated.len() {
            return Err(format!(
                "claims: {} signs printed, {} minors",
                stated.len(),
                minors.len()
            ));
        }
        let (d, u, line) = prove_piece(&minors, &p, &stated)?;
        details.push(line);
        differ |= !d.is_empty();
        undecided |= u > 0;
        details.extend(d);
        if p.unit() {
            let symbolic = minors_at(model_of("under")?, &cond, &angle, &p, comp)?;
            let pat = certified_pattern(&symbolic, &POSITIVE, &[p.var.as_str()]);
            details.push(format!(
                "{}, every m, J, g > 0: {pat} (coefficient signs; ? = not certified)",
                p.label
            ));
        }
    }
    Finding::of(c, Verdict::of(differ, undecided), details)
}

//! Proposition claims (Propositions 1–3, the attitude region (7.19), the
//! remark of §7.2.2 that K_pc = K_p where ξ_m is diagonal): for each operating
//! condition a proposition covers, the structure of ξ_m (diagonal, or equal to
//! a printed matrix, or non-diagonal), the signs of the minors of K_p (K_pc)
//! and, if stated, K_pc = K_p, each decided on the symbolic model (m, J, g > 0,
//! the stated angle range); where coefficient signs do not decide a minor, the
//! prover decides it for the built-in quadrotor over the stated range (or over
//! the whole real line for an unrestricted ż_o).

use crate::finding::{Finding, Verdict, str_of};
use crate::interactors::{POSITIVE, compare_matrix, compensated, model_of, text_matrix, xi_in_s};
use crate::ranges::{Piece, greek, interactor_at, minors_at, piece, prove_piece, quad_model};
use rotorproof_design::certify_sign;
use rotorproof_dynamics::RatFunc;
use rotorproof_field::Field;
use rotorproof_interactor::{Interactor, leading_minors};
use rotorproof_multipoly::Var;
use serde_json::Value;

/// One operating condition of a proposition.
struct Case {
    cond: String,
    /// The symbolic angle and its range, if any.
    angle: Option<(String, Piece)>,
    /// §4.1.2 relaxes the angle to nonzero.
    nonzero: bool,
}

fn case(v: &Value) -> Result<Case, String> {
    let cond = str_of(v, "condition")?;
    let angle = match v["angle"].as_str() {
        None => None,
        Some(a) => {
            let r: Vec<&str> = v["range_pi"]
                .as_array()
                .into_iter()
                .flatten()
                .filter_map(Value::as_str)
                .collect();
            let [lo, hi] = r[..] else {
                return Err("claims: 'range_pi' is [lo, hi] in units of π".into());
            };
            Some((a.to_string(), piece(a, lo, hi)?))
        }
    };
    Ok(Case {
        cond,
        angle,
        nonzero: v["angle_nonzero"].as_bool().unwrap_or(false),
    })
}

impl Case {
    fn name(&self) -> String {
        match &self.angle {
            Some((_, p)) => format!("{} ({})", self.cond, p.label),
            None => self.cond.clone(),
        }
    }

    fn derive(&self, symbolic: bool, comp: bool) -> Result<Interactor<RatFunc>, String> {
        let model = if symbolic {
            model_of("under")?
        } else {
            quad_model()?
        };
        interactor_at(
            model,
            &self.cond,
            self.angle.as_ref().map(|(a, p)| (a.as_str(), p)),
            comp,
        )
    }

    /// The half-angle tangents the certificate may take in (−1, 1).
    fn units(&self) -> Vec<&str> {
        match &self.angle {
            Some((_, p)) if p.unit() => vec![p.var.as_str()],
            _ => vec![],
        }
    }
}

/// Off-diagonal entries of ξ_m: none nonzero → diagonal. Otherwise where in
/// the range it is non-diagonal, by certifying one coefficient (or it over the
/// angle's variable) nonzero.
fn structure(x: &Interactor<RatFunc>, c: &Case) -> (bool, String) {
    let n = x.xi.rows();
    let off: Vec<RatFunc> = (0..n)
        .flat_map(|i| (0..n).filter(move |&j| j != i).map(move |j| (i, j)))
        .flat_map(|(i, j)| x.xi[(i, j)].coeffs().to_vec())
        .filter(|v| !v.is_zero())
        .collect();
    if off.is_empty() {
        return (true, "diagonal".into());
    }
    let units = c.units();
    for f in &off {
        if certify_sign(f, &POSITIVE, &units).is_some_and(|s| s.symbol() != '0') {
            return (false, "non-diagonal on the whole range".into());
        }
        if let Some((a, p)) = &c.angle {
            let v = RatFunc::var(p.var.as_str());
            if f.substitute(&Var::new(&p.var), &rotorproof_field::Q::zero())
                .is_some_and(|z| z.is_zero())
                && f.checked_div(&v)
                    .and_then(|g| certify_sign(&g, &POSITIVE, &units))
                    .is_some_and(|s| s.symbol() != '0')
            {
                return (
                    false,
                    format!(
                        "non-diagonal for {} ≠ 0, diagonal at {} = 0",
                        greek(a),
                        greek(a)
                    ),
                );
            }
        }
    }
    (
        false,
        "non-diagonal somewhere in the range (its zero set not certified)".into(),
    )
}

/// The signs of the minors: certified symbolically, else by the prover for
/// the quadrotor; disagreement lines and whether anything stayed undecided.
fn signs(
    c: &Case,
    comp: bool,
    stated: &str,
    out: &mut Vec<String>,
) -> Result<(bool, bool), String> {
    let x = c.derive(true, comp)?;
    let minors = leading_minors(&x.kp).map_err(|e| e.to_string())?;
    let pat: String = minors
        .iter()
        .map(|m| certify_sign(m, &POSITIVE, &c.units()).map_or('?', |s| s.symbol()))
        .collect();
    out.push(format!(
        "{}: minor signs for every m, J, g > 0: {pat}",
        c.name()
    ));
    if pat == stated {
        return Ok((false, false));
    }
    if !pat.contains('?') {
        out.push(format!("  text {stated}"));
        return Ok((true, false));
    }
    let p = match &c.angle {
        Some((_, p)) => p.clone(),
        None => Piece::real_line("zdot_o", "ż_o ∈ ℝ"),
    };
    let minors = match &c.angle {
        Some((a, _)) => minors_at(quad_model()?, &c.cond, a, &p, comp)?,
        None => leading_minors(&c.derive(false, comp)?.kp).map_err(|e| e.to_string())?,
    };
    let stated: Vec<char> = stated.chars().collect();
    let (d, undecided, line) = prove_piece(&minors, &p, &stated)?;
    out.push(format!("  {line}"));
    let differ = !d.is_empty();
    out.extend(d);
    Ok((differ, undecided > 0))
}

/// One claim of the `propositions` list.
pub(crate) fn proposition_claim(c: &Value) -> Result<Finding, String> {
    let comp = compensated(c)?;
    let cases: Vec<Case> = c["conditions"]
        .as_array()
        .ok_or("claims: 'conditions'")?
        .iter()
        .map(case)
        .collect::<Result<_, _>>()?;
    let (mut details, mut differ, mut undecided) = (Vec::new(), false, false);
    for k in &cases {
        let x = k.derive(true, comp)?;
        if let Some(want) = c["xi"].as_str() {
            let (diagonal, how) = structure(&x, k);
            let ok = match want {
                "diagonal" => diagonal,
                "non_diagonal" => !diagonal && (k.nonzero || !how.contains("diagonal at")),
                other => return Err(format!("claims: unknown xi structure '{other}'")),
            };
            let note = if ok {
                String::new()
            } else {
                format!(" (text: {want})")
            };
            details.push(format!("{}: ξ_m {how}{note}", k.name()));
            differ |= !ok;
        }
        if c.get("xi_matrix").is_some() {
            let angles: Vec<&str> = k
                .angle
                .as_ref()
                .map(|(a, _)| vec![a.as_str()])
                .unwrap_or_default();
            let d = compare_matrix(
                &text_matrix(c, "xi_matrix", &angles)?,
                &xi_in_s(&x),
                &angles,
            );
            details.push(format!(
                "{}: ξ_m {} the printed one",
                k.name(),
                if d.is_empty() {
                    "equals"
                } else {
                    "differs from"
                }
            ));
            differ |= !d.is_empty();
            details.extend(d.into_iter().map(|l| format!("  {l}")));
        }
        if c["kpc_equals_kp"].as_bool() == Some(true) {
            let same = k.derive(true, false)?.kp == x.kp;
            details.push(format!(
                "{}: K_pc {} K_p",
                k.name(),
                if same { "=" } else { "≠" }
            ));
            differ |= !same;
        }
        if let Some(stated) = c["signs"].as_str() {
            let (d, u) = signs(k, comp, stated, &mut details)?;
            differ |= d;
            undecided |= u;
        }
    }
    Finding::of(c, Verdict::of(differ, undecided), details)
}

//! Model files (JSON) → validated [`Airframe`], with errors that name the field.
//!
//! Numbers may be JSON numbers or strings ("0.225", "9/40"); either way their
//! text is read exactly (serde_json keeps number text: `arbitrary_precision`).
//! Distributor entries may also be written as `verify` prints elements of
//! Q(√2, √3) ("5√2/8", "3/16 + √2/32"). Unknown keys are errors, so a misspelt
//! field is never silently ignored. The walking ([`Node`], [`Obj`]) and the
//! error type ([`PathError`]) are rotorproof-json's; this module knows the
//! model format.

use crate::family::{known_alias_note, regular_rotors};
use crate::model::{
    Airframe, Alias, AngleSpec, ConditionKind, CruiseSpec, DEFAULT_MAX_DENOMINATOR, DegreeRange,
    Envelope, EnvelopeExpectations, Expectations, MAX_DENOMINATOR_LIMIT, MAX_ROTORS, MIN_ROTORS,
    OperatingCondition, ProofEnvelope, Rotor, Spin,
};
use rotorproof_field::trig::{cos_15, multiple_of_15, sin_15};
use rotorproof_field::{Field, OrderedField, Q, Q23, quote};
use rotorproof_json::{Limits, Node, Obj, PathError, join};
use rotorproof_matrix::Matrix;
use serde_json::Value;

type Res<T> = Result<T, PathError>;

/// Parses and validates a model file's text.
pub fn parse_model(text: &str) -> Res<Airframe> {
    let value = rotorproof_json::parse(text, &Limits::INPUT)?;
    let top = Node::root(&value).object()?;
    let name = top.req("name", |n| n.string().map(str::to_string))?;
    let description = top
        .opt("description", |n| n.string().map(str::to_string))?
        .unwrap_or_default();
    let spins = top.req("spins", parse_spins)?;
    let (positions, arm_length) = top.req("frame", |n| parse_frame(n, spins.len()))?;
    let tilts = top.opt("tilt_deg", |n| parse_tilts(n, spins.len()))?;
    let resolved_from = top.opt("arrangement_name", |n| {
        let written = n.string()?;
        let note = known_alias_note(spins.len(), written).map_or_else(
            || {
                format!(
                    "{} is the name this model file gives the arrangement",
                    quote(written)
                )
            },
            str::to_string,
        );
        Ok(Alias {
            written: written.to_string(),
            note,
        })
    })?;
    let count = spins.len();
    let c_m = top.req("c_m", |n| per_rotor(n, count, |n| n.positive()))?;
    let f_max = top.opt("f_max", |n| per_rotor(n, count, |n| n.positive()))?;
    let f_min = top.opt("f_min", |n| per_rotor(n, count, nonpositive))?;
    let motors = motors(&top, c_m, f_max, f_min)?;
    let rotors = build_rotors(&spins, positions, tilts.as_deref(), motors)?;
    let testing_order = top.opt("testing_order", |n| parse_testing_order(n, count))?;
    let mass = top.req("mass", |n| n.positive())?;
    let inertia = top.req("inertia", parse_inertia)?;
    let (c_t, c_r, drag_per_mass) = top.req("drag", parse_drag)?;
    let g = top.req("g", |n| n.positive())?;
    let distributor = top.opt("distributor", |n| parse_distributor(n, spins.len()))?;
    let expect = top
        .opt("expect", |n| parse_expect(n, spins.len()))?
        .unwrap_or_default();
    let mut envelope = top
        .opt("envelope", |n| parse_envelope(n, &c_t))?
        .unwrap_or_default();
    // Kept with the envelope so every other constructor of Airframe stays valid.
    envelope.proof = top.opt("proof", parse_proof)?;
    top.finish()?;
    Ok(Airframe {
        name,
        description,
        rotors,
        arm_length,
        mass,
        inertia,
        c_t,
        c_r,
        drag_per_mass,
        g,
        distributor,
        expect,
        resolved_from,
        envelope,
        testing_order,
    })
}

/// One value for every rotor, or an array of exactly `count` values.
fn per_rotor(n: Node, count: usize, read: impl Fn(&Node) -> Res<Q>) -> Res<Vec<Q>> {
    match n.value() {
        Value::Array(_) => n
            .items_exactly(count, |len| {
                format!("{len} values but 'spins' has {count} letters")
            })?
            .iter()
            .map(&read)
            .collect(),
        _ => Ok(vec![read(&n)?; count]),
    }
}

fn nonpositive(n: &Node) -> Res<Q> {
    let q = n.number()?;
    if q.is_positive() {
        return n.err(format!(
            "{} > 0: a motor's least thrust is 0, or negative when it reverses (idle thrust above 0 is not modelled)",
            q.to_decimal_string()
        ));
    }
    Ok(q)
}

/// Each rotor's (c_m, f_max, f_min); f_min < 0 needs an f_max to bound the reverse thrust.
type Motor = (Q, Option<Q>, Q);

fn motors(top: &Obj, c_m: Vec<Q>, f_max: Option<Vec<Q>>, f_min: Option<Vec<Q>>) -> Res<Vec<Motor>> {
    let count = c_m.len();
    let f_min = f_min.unwrap_or_else(|| vec![Q::from(0); count]);
    if f_max.is_none()
        && let Some(j) = f_min.iter().position(Q::is_negative)
    {
        return Err(top.error_at(
            "f_min",
            format!(
                "rotor {} reverses (f_min < 0) but the model has no f_max",
                j + 1
            ),
        ));
    }
    let f_max = f_max.map_or_else(|| vec![None; count], |v| v.into_iter().map(Some).collect());
    Ok(c_m
        .into_iter()
        .zip(f_max)
        .zip(f_min)
        .map(|((c, hi), lo)| (c, hi, lo))
        .collect())
}

/// A permutation of 1..=count: the flight stack's motor testing order.
fn parse_testing_order(n: Node, count: usize) -> Res<Vec<usize>> {
    let items = n.items_exactly(count, |len| {
        format!("{len} entries but 'spins' has {count} letters")
    })?;
    let mut seen = vec![false; count];
    items
        .iter()
        .map(|n| {
            let k = n.count()?;
            if k == 0 || k > count {
                return n.err(format!("{k} is not in 1..={count}"));
            }
            if std::mem::replace(&mut seen[k - 1], true) {
                return n.err(format!("{k} appears twice"));
            }
            Ok(k)
        })
        .collect()
}

fn parse_spins(n: Node) -> Res<Vec<Spin>> {
    let s = n.string()?;
    let spins: Option<Vec<Spin>> = s.chars().map(Spin::from_letter).collect();
    let spins = spins.map_or_else(
        || n.err(format!("{} must consist of the letters N and P", quote(s))),
        Ok,
    )?;
    if !(MIN_ROTORS..=MAX_ROTORS).contains(&spins.len()) {
        return n.err(format!(
            "{} rotors: rotorproof handles {MIN_ROTORS} to {MAX_ROTORS}",
            spins.len()
        ));
    }
    Ok(spins)
}

/// A rotor position; `angle_15` is known when the arm angle is exact.
struct Position {
    x: Q23,
    y: Q23,
    z: Q23,
    angle_15: Option<i64>,
}

fn parse_frame(n: Node, count: usize) -> Res<(Vec<Position>, Option<Q>)> {
    let frame = n.object()?;
    let regular = frame.opt("regular", |n| parse_regular(n, count))?;
    let explicit = frame.opt("explicit", |n| parse_explicit(n, count))?;
    frame.finish()?;
    match (regular, explicit) {
        (Some(r), None) => Ok(r),
        (None, Some(e)) => Ok((e, None)),
        _ => n.err("give exactly one of 'regular' or 'explicit'"),
    }
}

fn parse_regular(n: Node, count: usize) -> Res<(Vec<Position>, Option<Q>)> {
    let o = n.object()?;
    let rotors = o.req("rotors", |n| n.count())?;
    let arm = o.req("arm_length", |n| n.positive())?;
    let first = o.opt("first_arm_deg", angle_15)?.unwrap_or(0);
    let numbering = [("ccw", true), ("cw", false)];
    let what = "a numbering direction (ccw or cw)";
    let ccw = o.opt("numbering", |n| n.one_of(&numbering, what))?;
    let ccw = ccw.unwrap_or(true);
    o.finish()?;
    let path = join(n.path(), "rotors");
    if rotors != count {
        return Err(PathError::new(
            path,
            format!("{rotors} rotors but 'spins' has {count} letters"),
        ));
    }
    let placeholder = vec![Spin::P; count];
    let step = if ccw { 1 } else { -1 } * 24 / count as i64;
    let rotors = regular_rotors(&placeholder, &arm, first, ccw, &Q::from(1)).ok_or_else(|| {
        PathError::new(
            &path,
            format!("a regular {count}-gon is not exact in Q(√2,√3); give explicit coordinates"),
        )
    })?;
    let positions = rotors
        .into_iter()
        .enumerate()
        .map(|(i, r)| Position {
            x: r.x,
            y: r.y,
            z: Q23::zero(),
            angle_15: Some(first + step * i as i64),
        })
        .collect();
    Ok((positions, Some(arm)))
}

fn parse_explicit(n: Node, count: usize) -> Res<Vec<Position>> {
    let items = n.items_exactly(count, |len| {
        format!("{len} positions but 'spins' has {count} letters")
    })?;
    items
        .into_iter()
        .map(|n| {
            let o = n.object()?;
            let cart = (o.opt("x", |n| n.q23())?, o.opt("y", |n| n.q23())?);
            let polar = (o.opt("r", |n| n.positive())?, o.opt("deg", angle_15)?);
            let z = o.opt("z", |n| n.q23())?.unwrap_or_else(Q23::zero);
            o.finish()?;
            match (cart, polar) {
                ((Some(x), Some(y)), (None, None)) => Ok(Position {
                    x,
                    y,
                    z,
                    angle_15: None,
                }),
                ((None, None), (Some(r), Some(k))) => {
                    let r = Q23::from(r);
                    Ok(Position {
                        x: r.clone() * cos_15(k),
                        y: r * sin_15(k),
                        z,
                        angle_15: Some(k),
                    })
                }
                _ => n.err("give either x and y, or r and deg"),
            }
        })
        .collect()
}

fn parse_tilts(n: Node, count: usize) -> Res<Vec<i64>> {
    n.items_exactly(count, |len| {
        format!("{len} tilts but 'spins' has {count} letters")
    })?
    .into_iter()
    .map(angle_15)
    .collect()
}

/// An angle in degrees that must be a multiple of 15° (exact in Q(√2,√3)).
fn angle_15(n: Node) -> Res<i64> {
    let deg = n.number()?;
    multiple_of_15(&deg).map_or_else(
        || {
            n.err(format!(
                "{deg}° is not a multiple of 15°, so its sine is not exact in Q(√2,√3)"
            ))
        },
        Ok,
    )
}

/// Tilt β about the arm axis e_r turns e_z into cos β·e_z − sin β·e_t, with
/// e_t = (−sin α, cos α, 0) the tangential direction of arm angle α.
/// Coincident hubs are allowed: a coaxial pair is two columns of C_a that
/// differ only in the yaw entry (or not at all, which the analysis handles).
fn build_rotors(
    spins: &[Spin],
    pos: Vec<Position>,
    tilts: Option<&[i64]>,
    motors: Vec<Motor>,
) -> Res<Vec<Rotor>> {
    pos.into_iter()
        .zip(spins)
        .zip(motors)
        .enumerate()
        .map(|(i, ((p, &spin), (c_m, f_max, f_min)))| {
            let beta = tilts.map_or(0, |t| t[i]);
            let thrust_dir = match (beta, p.angle_15) {
                (0, _) => [Q23::zero(), Q23::zero(), Q23::one()],
                (b, Some(a)) => {
                    let s = sin_15(b);
                    [s.clone() * sin_15(a), -(s * cos_15(a)), cos_15(b)]
                }
                (_, None) => {
                    return Err(PathError::new(
                        format!("tilt_deg[{i}]"),
                        "a tilted rotor needs an exact arm angle: use a regular frame or r/deg positions",
                    ));
                }
            };
            Ok(Rotor {
                x: p.x,
                y: p.y,
                z: p.z,
                thrust_dir,
                spin,
                c_m,
                f_max,
                f_min,
            })
        })
        .collect()
}

fn parse_inertia(n: Node) -> Res<[Q; 3]> {
    let o = n.object()?;
    let j = [
        o.req("J_x", |n| n.positive())?,
        o.req("J_y", |n| n.positive())?,
        o.req("J_z", |n| n.positive())?,
    ];
    o.finish()?;
    Ok(j)
}

fn parse_drag(n: Node) -> Res<(Q, Q, bool)> {
    let o = n.object()?;
    let (c_t, c_r) = (
        o.req("c_t", |n| n.nonnegative())?,
        o.req("c_r", |n| n.nonnegative())?,
    );
    let laws = [("absolute", false), ("per_mass", true)];
    let what = "a drag law (absolute: −c_t·v, per_mass: −(c_t/m)·v)";
    let per_mass = o.opt("law", |n| n.one_of(&laws, what))?.unwrap_or(false);
    o.finish()?;
    Ok((c_t, c_r, per_mass))
}

fn parse_distributor(n: Node, count: usize) -> Res<Matrix<Q23>> {
    let rows = n.items_exactly(count, |len| {
        format!("{len} rows but the airframe has {count} rotors (C_d is n × 4)")
    })?;
    let parsed: Res<Vec<Vec<Q23>>> = rows
        .into_iter()
        .map(|row| {
            row.items_exactly(4, |len| {
                format!("{len} entries, expected 4 (F_z, T_x, T_y, T_z)")
            })?
            .iter()
            .map(Node::q23)
            .collect()
        })
        .collect();
    Matrix::from_rows(parsed?).map_err(|e| n.error(e.to_string()))
}

fn parse_expect(n: Node, count: usize) -> Res<Expectations> {
    let o = n.object()?;
    let counts = o.opt("compensable_counts", |n| {
        n.entries()?
            .into_iter()
            .map(|(k, n)| {
                let failed: usize = k.parse().ok().filter(|&f| f <= count).ok_or_else(|| {
                    n.error(format!("key must be a number of failed rotors 0..={count}"))
                })?;
                Ok((failed, n.count()?))
            })
            .collect()
    })?;
    let minimal = o.opt("minimal_uncompensable", |n| {
        n.items()?
            .into_iter()
            .map(|n| parse_rotor_set(n, count))
            .collect()
    })?;
    o.finish()?;
    Ok(Expectations {
        compensable_counts: counts.unwrap_or_default(),
        minimal_uncompensable: minimal,
    })
}

/// A set of rotor numbers (from 1), sorted.
fn parse_rotor_set(n: Node, count: usize) -> Res<Vec<usize>> {
    let mut set = Vec::new();
    for n in n.items()? {
        let r = n.count()?;
        if r == 0 || r > count {
            return n.err(format!("rotor {r} does not exist (rotors are 1..={count})"));
        }
        set.push(r);
    }
    set.sort_unstable();
    set.dedup();
    Ok(set)
}

/// `envelope`: {`max_denominator`?, `conditions`: [...]}.
fn parse_envelope(n: Node, c_t: &Q) -> Res<Envelope> {
    let o = n.object()?;
    let max_denominator = o
        .opt("max_denominator", |n| {
            let k = n.count()?;
            match u64::try_from(k)
                .ok()
                .filter(|k| (1..=MAX_DENOMINATOR_LIMIT).contains(k))
            {
                Some(k) => Ok(k),
                None => n.err(format!("must be in 1..={MAX_DENOMINATOR_LIMIT} (got {k})")),
            }
        })?
        .unwrap_or(DEFAULT_MAX_DENOMINATOR);
    let conditions = o.req("conditions", |n| {
        n.items()?
            .into_iter()
            .map(|n| parse_condition(n, c_t))
            .collect::<Res<Vec<_>>>()
    })?;
    let expect = o.opt("expect", parse_envelope_expect)?.unwrap_or_default();
    let path = o.key_path("conditions");
    o.finish()?;
    for (i, c) in conditions.iter().enumerate() {
        if let Some(j) = conditions[..i].iter().position(|d| d.name == c.name) {
            return Err(PathError::new(
                format!("{path}[{i}].name"),
                format!(
                    "duplicate condition name {} (also {path}[{j}])",
                    quote(&c.name)
                ),
            ));
        }
    }
    Ok(Envelope {
        conditions,
        max_denominator,
        expect,
        proof: None,
    })
}

/// `proof`: {`hover_psi_deg`, `cruise_theta_deg`, `failure_theta_deg`,
/// `attitude_deg`: range; `box`: {`m`, `J_x`, `J_y`, `J_z`: [lo, hi]}}, all optional.
fn parse_proof(n: Node) -> Res<ProofEnvelope> {
    let o = n.object()?;
    let p = ProofEnvelope {
        hover_psi_deg: o.opt("hover_psi_deg", parse_degree_range)?,
        cruise_theta_deg: o.opt("cruise_theta_deg", parse_degree_range)?,
        failure_theta_deg: o.opt("failure_theta_deg", parse_degree_range)?,
        attitude_deg: o.opt("attitude_deg", parse_degree_range)?,
        param_box: o.opt("box", parse_param_box)?.unwrap_or_default(),
    };
    o.finish()?;
    Ok(p)
}

/// Two numbers [lo, hi].
fn pair(n: &Node) -> Res<(Q, Q)> {
    let a = n.items_exactly(2, |len| format!("expected [lo, hi], found {len} entries"))?;
    Ok((a[0].number()?, a[1].number()?))
}

/// A range of degrees: [lo, hi] is closed, {"open": [lo, hi]} open at both
/// ends; −180 < lo, hi < 180 (half-angle tangents exist), lo ≤ hi (lo < hi
/// when open).
fn parse_degree_range(n: Node) -> Res<DegreeRange> {
    let (lo, hi, open) = match n.value() {
        Value::Object(_) => {
            let o = n.object()?;
            let (lo, hi) = o.req("open", |n| pair(&n))?;
            o.finish()?;
            (lo, hi, true)
        }
        _ => {
            let (lo, hi) = pair(&n)?;
            (lo, hi, false)
        }
    };
    let limit = Q::from(180);
    if lo <= -limit.clone() || hi >= limit {
        return n.err(format!("degrees must lie in (-180, 180) (got {lo}, {hi})"));
    }
    if lo > hi || (open && lo == hi) {
        return n.err(format!("the range from {lo} to {hi} is empty"));
    }
    Ok(DegreeRange {
        lo,
        lo_open: open,
        hi,
        hi_open: open,
    })
}

/// `box`: closed positive ranges for any of m, J_x, J_y, J_z.
fn parse_param_box(n: Node) -> Res<Vec<(String, Q, Q)>> {
    let o = n.object()?;
    let mut out = Vec::new();
    for key in ["m", "J_x", "J_y", "J_z"] {
        let range = o.opt(key, |n| {
            let (lo, hi) = pair(&n)?;
            if !lo.is_positive() || lo >= hi {
                return n.err(format!("need 0 < lo < hi (got [{lo}, {hi}])"));
            }
            Ok((lo, hi))
        })?;
        if let Some((lo, hi)) = range {
            out.push((key.to_string(), lo, hi));
        }
    }
    o.finish()?;
    if out.is_empty() {
        return n.err("give at least one of m, J_x, J_y, J_z");
    }
    Ok(out)
}

/// `envelope.expect`: {`kp_minor_signs`: "+---", `assumptions_hold`: true}.
fn parse_envelope_expect(n: Node) -> Res<EnvelopeExpectations> {
    let o = n.object()?;
    let kp_minor_signs = o.opt("kp_minor_signs", |n| {
        let s = n.string()?;
        if s.len() == 4 && s.chars().all(|c| "+-0".contains(c)) {
            Ok(s.to_string())
        } else {
            n.err(format!(
                "{} is not a sign pattern of four minors (letters +, -, 0)",
                quote(s)
            ))
        }
    })?;
    let assumptions_hold = o.opt("assumptions_hold", |n| n.boolean())?;
    o.finish()?;
    Ok(EnvelopeExpectations {
        kp_minor_signs,
        assumptions_hold,
    })
}

/// The range an angle may take: yaw anywhere but ±180° (where t = tan(ψ/2)
/// is infinite), roll and pitch strictly inside ±90° (where cos vanishes and
/// the under-actuated trim does not exist).
#[derive(Clone, Copy)]
enum AngleRange {
    Yaw,
    Tilt,
}

/// One condition: `kind`, optional `name`, and the keys of that kind.
fn parse_condition(n: Node, c_t: &Q) -> Res<OperatingCondition> {
    let o = n.object()?;
    let kind_name = o.req("kind", |n| n.string().map(str::to_string))?;
    let name = o.opt("name", |n| match n.string()? {
        "" => n.err("must not be empty"),
        s => Ok(s.to_string()),
    })?;
    let kind = match kind_name.as_str() {
        "hover" => ConditionKind::Hover {
            psi: angle(&o, "psi", AngleRange::Yaw)?.unwrap_or_else(AngleSpec::zero),
        },
        "vertical_climb" => ConditionKind::VerticalClimb {
            zdot: o.req("zdot", |n| n.number())?,
        },
        "cruise_x" => ConditionKind::CruiseX(cruise(&o, "theta")?),
        "cruise_y" => ConditionKind::CruiseY(cruise(&o, "phi")?),
        "fixed_attitude" => ConditionKind::FixedAttitude {
            phi: angle(&o, "phi", AngleRange::Tilt)?.unwrap_or_else(AngleSpec::zero),
            theta: angle(&o, "theta", AngleRange::Tilt)?.unwrap_or_else(AngleSpec::zero),
            psi: angle(&o, "psi", AngleRange::Yaw)?.unwrap_or_else(AngleSpec::zero),
        },
        other => {
            return Err(o.error_at(
                "kind",
                format!(
                    "{} is not a condition kind (hover, vertical_climb, cruise_x, cruise_y, fixed_attitude)",
                    quote(other)
                ),
            ));
        }
    };
    o.finish()?;
    // A tilted thrust, or any steady horizontal speed, is balanced only by drag.
    let moves = matches!(
        kind,
        ConditionKind::CruiseX(_) | ConditionKind::CruiseY(_) | ConditionKind::FixedAttitude { .. }
    );
    if moves && !c_t.is_positive() {
        return n.err(format!(
            "a {kind_name} trim needs translational drag (drag.c_t > 0) to balance the thrust"
        ));
    }
    let name = name.unwrap_or_else(|| default_name(&kind));
    Ok(OperatingCondition { name, kind })
}

/// `<axis>_deg` or `<axis>_half_tan` (at most one), validated for `range`.
fn angle(o: &Obj, axis: &'static str, range: AngleRange) -> Res<Option<AngleSpec>> {
    let (deg_key, t_key) = angle_keys(axis);
    let deg = o.opt(deg_key, |n| {
        let d = n.number()?;
        let limit = Q::from(match range {
            AngleRange::Yaw => 180,
            AngleRange::Tilt => 90,
        });
        if d.clone().abs() < limit {
            Ok(d)
        } else {
            n.err(format!(
                "{d}° is not in the open interval (-{limit}°, {limit}°)"
            ))
        }
    })?;
    let t = o.opt(t_key, |n| {
        let t = n.number()?;
        match range {
            AngleRange::Tilt if t.clone().abs() >= Q::from(1) => n.err(format!(
                "tan(angle/2) = {t} is not in (-1, 1), i.e. the angle is not in (-90°, 90°)"
            )),
            _ => Ok(t),
        }
    })?;
    match (deg, t) {
        (Some(_), Some(_)) => {
            Err(o.error_at(t_key, format!("give {deg_key} or {t_key}, not both")))
        }
        (Some(d), None) => Ok(Some(AngleSpec::Degrees(d))),
        (None, t) => Ok(t.map(AngleSpec::HalfTan)),
    }
}

pub(crate) fn angle_keys(axis: &'static str) -> (&'static str, &'static str) {
    match axis {
        "phi" => ("phi_deg", "phi_half_tan"),
        "theta" => ("theta_deg", "theta_half_tan"),
        _ => ("psi_deg", "psi_half_tan"),
    }
}

/// A cruise: exactly one of `speed`, `<axis>_deg`, `<axis>_half_tan`.
fn cruise(o: &Obj, axis: &'static str) -> Res<CruiseSpec> {
    let speed = o.opt("speed", |n| n.number())?;
    let tilt = angle(o, axis, AngleRange::Tilt)?;
    let (deg_key, t_key) = angle_keys(axis);
    match (speed, tilt) {
        (Some(v), None) => Ok(CruiseSpec::Speed(v)),
        (None, Some(a)) => Ok(CruiseSpec::Angle(a)),
        (Some(_), Some(_)) => Err(o.error_at(
            "speed",
            format!("give speed or the angle ({deg_key}/{t_key}), not both"),
        )),
        (None, None) => Err(PathError::new(
            o.path(),
            format!("a cruise needs speed, {deg_key} or {t_key}"),
        )),
    }
}

/// "hover psi=30°", "cruise_x speed=4", ...: the kind and what was written.
pub(crate) fn default_name(kind: &ConditionKind) -> String {
    let ang = |axis: &str, a: &AngleSpec| match a {
        AngleSpec::Degrees(d) => format!(" {axis}={}°", d.to_decimal_string()),
        AngleSpec::HalfTan(t) => format!(" tan({axis}/2)={t}"),
    };
    let opt_ang = |axis: &str, a: &AngleSpec| {
        if a.is_zero() {
            String::new()
        } else {
            ang(axis, a)
        }
    };
    let cruise = |axis: &str, c: &CruiseSpec| match c {
        CruiseSpec::Speed(v) => format!(" speed={}", v.to_decimal_string()),
        CruiseSpec::Angle(a) => ang(axis, a),
    };
    let detail = match kind {
        ConditionKind::Hover { psi } => opt_ang("psi", psi),
        ConditionKind::VerticalClimb { zdot } => format!(" zdot={}", zdot.to_decimal_string()),
        ConditionKind::CruiseX(c) => cruise("theta", c),
        ConditionKind::CruiseY(c) => cruise("phi", c),
        ConditionKind::FixedAttitude { phi, theta, psi } => {
            format!(
                "{}{}{}",
                opt_ang("phi", phi),
                opt_ang("theta", theta),
                opt_ang("psi", psi)
            )
        }
    };
    format!("{}{detail}", kind.name())
}

//! Built-in frame families and the dissertation's arrangement names.

use crate::model::{Airframe, Alias, Envelope, Expectations, Rotor, Spin};
use rotorproof_field::trig::{cos_15, sin_15};
use rotorproof_field::{Q, Q23};
use rotorproof_json::PathError;

/// Family name → rotor count.
pub const FAMILIES: [(&str, usize); 4] = [("quad", 4), ("hexa", 6), ("octo", 8), ("dodeca", 12)];

/// Names the dissertation uses that are not literal spin strings:
/// (family, written, resolved spins from rotor 1, why).
const ALIASES: [(&str, &str, &str, &str); 5] = [
    (
        "quad",
        "X",
        "PNPN",
        "quad X: arms at 45°, 135°, …; rotors 1 and 3 spin P as in Fig. 3.1",
    ),
    (
        "quad",
        "+",
        "PNPN",
        "quad +: arms on the body axes; rotors 1 and 3 spin P as in Fig. 3.1",
    ),
    (
        "hexa",
        "NNPPNP",
        "PNPNNP",
        "NNPPNP is the dissertation's name for the hexarotor of Fig. 3.2, whose spins from rotor 1 are PNPNNP (Remark 2); rotors are numbered as in Fig. 3.2",
    ),
    (
        "hexa",
        "NPNNP",
        "NPNPNP",
        "NPNNP (five letters, §3.1.2) is read as the alternating hexarotor NPNPNP of Fig. 3.3",
    ),
    (
        "octo",
        "NNPPNPP",
        "NNPPNNPP",
        "NNPPNPP (seven letters, Fig. 5.4) is read as NNPPNNPP, the octorotor of §5.2.2",
    ),
];

/// The octorotor heading of §5.2.1 is a typo for the alternating arrangement.
const OCTO_HEADING_ALIAS: (&str, &str, &str) = (
    "NPNNPNNP",
    "NPNPNPNP",
    "NPNNPNNP (heading of §5.2.1) is read as NPNPNPNP, the octorotor of Fig. 5.3",
);

/// The note for a dissertation name of an `n`-rotor arrangement, if it is one.
pub(crate) fn known_alias_note(n: usize, written: &str) -> Option<&'static str> {
    let family = FAMILIES.iter().find(|(_, c)| *c == n)?.0;
    let (w, _, why) = OCTO_HEADING_ALIAS;
    ALIASES
        .iter()
        .find(|(f, a, _, _)| *f == family && *a == written)
        .map(|a| a.3)
        .or_else(|| (family == "octo" && written == w).then_some(why))
}

pub fn family_rotor_count(family: &str) -> Option<usize> {
    FAMILIES.iter().find(|(f, _)| *f == family).map(|&(_, n)| n)
}

/// Angle of arm 1 in multiples of 15°: the hexarotor's rotor 1 lies on y_B as in
/// the first column of (3.39); quad X is rotated by 45°; otherwise on x_B.
fn first_arm_15(family: &str, written: &str) -> i64 {
    match (family, written) {
        ("quad", "X") => 3,
        ("hexa", _) => 6,
        _ => 0,
    }
}

/// Spins from rotor 1 for `written`, with the alias note when it is a dissertation name.
pub fn resolve_arrangement(
    family: &str,
    written: &str,
) -> Result<(Vec<Spin>, Option<Alias>), PathError> {
    let n = family_rotor_count(family).ok_or_else(|| {
        let known: Vec<&str> = FAMILIES.iter().map(|(f, _)| *f).collect();
        PathError::new(
            "frame",
            format!(
                "unknown frame {} (known: {})",
                rotorproof_field::quote(family),
                known.join(", ")
            ),
        )
    })?;
    let alias = ALIASES
        .iter()
        .find(|(f, w, _, _)| *f == family && *w == written)
        .map(|&(_, w, to, why)| (to, w, why))
        .or_else(|| {
            let (w, to, why) = OCTO_HEADING_ALIAS;
            (family == "octo" && written == w).then_some((to, w, why))
        });
    let (spins, note) = match alias {
        Some((to, w, why)) => (
            to,
            Some(Alias {
                written: w.to_string(),
                note: why.to_string(),
            }),
        ),
        None => (written, None),
    };
    let letters: Option<Vec<Spin>> = spins.chars().map(Spin::from_letter).collect();
    match letters {
        Some(s) if s.len() == n => Ok((s, note)),
        _ => Err(PathError::new(
            "arrangement",
            format!(
                "{} is not an arrangement of {family}: expected {n} letters, each N or P{}",
                rotorproof_field::quote(written),
                if family == "quad" { " (or X, +)" } else { "" }
            ),
        )),
    }
}

/// Rotors on a regular polygon: arm 1 at `first_15`·15°, spaced 360°/n in the
/// numbering direction, exact when 360/n is a multiple of 15.
pub(crate) fn regular_rotors(
    spins: &[Spin],
    arm: &Q,
    first_15: i64,
    ccw: bool,
    c_m: &Q,
) -> Option<Vec<Rotor>> {
    let n = spins.len() as i64;
    if n == 0 || 24 % n != 0 {
        return None;
    }
    let step = (24 / n) * if ccw { 1 } else { -1 };
    let d = Q23::from(arm.clone());
    let rotors = spins
        .iter()
        .enumerate()
        .map(|(i, &spin)| {
            let k = first_15 + step * i as i64;
            Rotor::untilted(
                d.clone() * cos_15(k),
                d.clone() * sin_15(k),
                spin,
                c_m.clone(),
            )
        })
        .collect();
    Some(rotors)
}

/// The dissertation's parameter table (Table 6.1, repeated as Table 9.1).
pub(crate) fn table_6_1() -> [(&'static str, Q); 8] {
    let q = |s: &str| Q::parse(s).expect("table literal");
    [
        ("c_m", q("0.0025")),
        ("c_r", q("0.001")),
        ("c_t", q("0.25")),
        ("d", q("0.2")),
        ("g", q("9.8")),
        ("J_x", q("0.005")),
        ("J_y", q("0.005")),
        ("J_z", q("0.009")),
    ]
}

/// A built-in airframe: `family` with `arrangement`, Table 6.1's parameters
/// (m = 2 kg), no thrust limit.
pub fn builtin(family: &str, arrangement: &str) -> Result<Airframe, PathError> {
    let (spins, resolved_from) = resolve_arrangement(family, arrangement)?;
    let p: std::collections::BTreeMap<&str, Q> = table_6_1().into_iter().collect();
    let first = first_arm_15(family, arrangement);
    let rotors = regular_rotors(&spins, &p["d"], first, true, &p["c_m"])
        .expect("families have 360/n a multiple of 15");
    let letters: String = spins.iter().map(|s| s.letter()).collect();
    Ok(Airframe {
        name: format!("{family} {letters}"),
        description: format!("built-in {family}, Table 6.1 parameters, no thrust limit"),
        rotors,
        arm_length: Some(p["d"].clone()),
        mass: Q::from(2),
        inertia: [p["J_x"].clone(), p["J_y"].clone(), p["J_z"].clone()],
        c_t: p["c_t"].clone(),
        c_r: p["c_r"].clone(),
        drag_per_mass: false,
        g: p["g"].clone(),
        distributor: None,
        expect: Expectations::default(),
        resolved_from,
        envelope: Envelope::standard(),
        testing_order: None,
    })
}

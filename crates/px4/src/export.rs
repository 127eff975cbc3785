//! Exact rotors → a PX4 airframe script that [`crate::read`] reads back exactly.

use crate::frame::{Px4Rotor, Rotation};
use crate::number::{PLACES, rounded, short_decimal};
use rotorproof_field::{Field, Q23};
use std::fmt::Write;

/// One parameter line, preceded by its `# rotorproof-exact` annotation when the value is not a
/// short decimal (PX4 stores floats: the decimal is what PX4 flies, the annotation what
/// rotorproof analysed).
fn param(out: &mut String, name: &str, v: &Q23) {
    match short_decimal(v) {
        Some(text) => {
            let _ = writeln!(out, "param set-default {name} {text}");
        }
        None => {
            let _ = writeln!(out, "# rotorproof-exact {name} = {v}");
            let _ = writeln!(out, "param set-default {name} {}", rounded(v, PLACES));
        }
    }
}

/// The airframe script of `rotors` (rotorproof's body frame FLU, rotor 1 first) named
/// `name`: `# @name`, `CA_AIRFRAME 0`, `CA_ROTOR_COUNT`, and per rotor
/// `CA_ROTORi_PX/PY/PZ/KM` (PZ only when not 0), `CA_ROTORi_CT` when `ct` is set, and
/// `CA_R_REV` when a rotor is reversible.
pub fn export(name: &str, rotors: &[Px4Rotor]) -> String {
    // One line of metadata: control characters would end the comment.
    let name: String = name
        .chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect();
    let mut out = String::new();
    let _ = writeln!(out, "#!/bin/sh");
    let _ = writeln!(out, "#");
    let _ = writeln!(out, "# @name {}", name.trim());
    let _ = writeln!(out, "#");
    let _ = writeln!(out, "# @class Copter");
    let _ = writeln!(out, "#");
    let _ = writeln!(
        out,
        "# Written by rotorproof export px4. Body frame FRD (PX forward, PY right, PZ down);"
    );
    let _ = writeln!(
        out,
        "# KM > 0 counter-clockwise, KM < 0 clockwise. A value that is not a short decimal is"
    );
    let _ = writeln!(
        out,
        "# rounded to {PLACES} places and preceded by its exact value (# rotorproof-exact),"
    );
    let _ = writeln!(out, "# which rotorproof import px4 reads back.");
    let _ = writeln!(out, "#");
    let _ = writeln!(out);
    let _ = writeln!(out, ". ${{R}}etc/init.d/rc.mc_defaults");
    let _ = writeln!(out);
    let _ = writeln!(out, "param set-default CA_AIRFRAME 0");
    let _ = writeln!(out, "param set-default CA_ROTOR_COUNT {}", rotors.len());
    for (i, r) in rotors.iter().enumerate() {
        let p = |s: &str| format!("CA_ROTOR{i}_{s}");
        param(&mut out, &p("PX"), &r.x);
        param(&mut out, &p("PY"), &-r.y.clone());
        if !r.z.is_zero() {
            param(&mut out, &p("PZ"), &-r.z.clone());
        }
        let km = Q23::from(match r.rotation {
            Rotation::CounterClockwise => r.c_m.clone(),
            Rotation::Clockwise => -r.c_m.clone(),
        });
        param(&mut out, &p("KM"), &km);
        if let Some(ct) = &r.ct {
            param(&mut out, &p("CT"), &Q23::from(ct.clone()));
        }
    }
    let rev = rotors
        .iter()
        .enumerate()
        .filter(|(_, r)| r.reversible)
        .fold(0u64, |m, (i, _)| m | 1 << i);
    if rev != 0 {
        let _ = writeln!(out, "param set-default CA_R_REV {rev}");
    }
    out
}

//! A pattern's verdict in three classes (the page's colours) and why a pattern is not
//! compensable, from the document's own fields (rank, ACAI, by_subset, threshold).

use crate::html::{exact_text, set};
use crate::view::{PatternView, VerifyView};

/// What the colours say.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Class {
    /// Compensable with the model's motors.
    Ok,
    /// Compensable only with larger motors (a higher thrust-to-weight).
    Needs,
    /// Not compensable at any motor size.
    Never,
}

impl Class {
    pub fn of(p: &PatternView) -> Class {
        if p.compensable {
            Class::Ok
        } else if p.compensable_unlimited {
            Class::Needs
        } else {
            Class::Never
        }
    }

    /// The CSS class.
    pub fn css(self) -> &'static str {
        match self {
            Class::Ok => "ok",
            Class::Needs => "needs",
            Class::Never => "never",
        }
    }

    pub fn words(self) -> &'static str {
        match self {
            Class::Ok => "compensable",
            Class::Needs => "compensable only with stronger motors",
            Class::Never => "not compensable at any motor size",
        }
    }
}

/// Why the pattern is not compensable with the model's motors; `None` when it is.
pub fn why_not(doc: &VerifyView, p: &PatternView) -> Option<String> {
    if p.compensable {
        return None;
    }
    if let Some(sub) = &p.by_subset {
        return Some(format!(
            "its subset {} is already not compensable at any motor size",
            set(sub)
        ));
    }
    if p.rank < 4 {
        return Some(format!(
            "the remaining rotors span only {} of the 4 directions (F_z, T_x, T_y, T_z): rank of C_a(I − σ) = {} < 4",
            p.rank, p.rank
        ));
    }
    if !p.compensable_unlimited {
        let place = if p.acai == 0.0 {
            "on the boundary of"
        } else {
            "outside"
        };
        return Some(format!(
            "the hover wrench lies {place} what the remaining rotors can produce (ACAI {:.4}), at any motor size",
            p.acai
        ));
    }
    let need = p
        .min_thrust_to_weight
        .as_ref()
        .map_or("more".into(), |t| format!("more than {}", exact_text(t)));
    let have = doc
        .survival
        .model_thrust_to_weight
        .as_ref()
        .map_or(String::new(), |t| {
            format!("; the model's motors give {}", exact_text(t))
        });
    Some(format!("needs a thrust-to-weight {need}{have}"))
}

/// A pattern's tooltip: the set, its verdict, its least thrust-to-weight, and why not.
pub fn tooltip(doc: &VerifyView, p: &PatternView) -> String {
    let mut s = format!("{}: {}", set(&p.failed), Class::of(p).words());
    if let Some(t) = &p.min_thrust_to_weight {
        s.push_str(&format!(
            "; least thrust-to-weight {}",
            crate::html::exact_full(t)
        ));
    }
    s.push_str(&format!("; rank {}, ACAI {:.4}", p.rank, p.acai));
    if let Some(why) = why_not(doc, p) {
        s.push_str(&format!("; {why}"));
    }
    s
}

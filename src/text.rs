//! The text kit of every renderer: numbers as the tables show them, and prose and
//! item lists wrapped at 100 columns.

use std::fmt::Write;

/// Tables wrap prose at this many columns (docs/commands.md: output fits 100 columns).
pub(crate) const WIDTH: usize = 100;

/// The ACAI with enough digits that a positive value never reads as zero.
pub(crate) fn acai_text(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if x.abs() >= 1e-3 {
        format!("{x:.4}")
    } else {
        format!("{x:.3e}")
    }
}

/// A double to 6 significant digits ("0.490544", "-1697.24", "1772.00", "1.20000e-7").
pub(crate) fn decimal(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return if x == 0.0 { "0".into() } else { x.to_string() };
    }
    let magnitude = x.abs().log10().floor() as i32;
    if !(-4..9).contains(&magnitude) {
        return format!("{x:.5e}");
    }
    // Trailing zeros stay: "1772.00" is a rounded value, "1772" would read as exact.
    let places = (5 - magnitude).max(0) as usize;
    format!("{x:.places$}")
}

/// An exact value's text as it is when it is an integer or a short decimal, else (without
/// `--exact`) its value to 6 significant digits.
pub(crate) fn shown(exact_text: &str, value: f64, exact: bool) -> String {
    let plain = exact_text.len() <= 10
        && exact_text
            .chars()
            .all(|c| c.is_ascii_digit() || c == '-' || c == '.');
    if exact || plain {
        exact_text.to_string()
    } else {
        decimal(value)
    }
}

/// Every line of `text` broken at spaces into lines of at most 100 columns;
/// a continuation line is indented four columns past its line's indent.
pub fn fit(text: &str) -> String {
    let mut s = String::new();
    for line in text.lines() {
        let body = line.trim_start_matches(' ');
        let indent = " ".repeat(line.len() - body.len());
        wrap_into(&mut s, body, &indent, &format!("{indent}    "));
    }
    s
}

/// `text` after `first`, broken at spaces into lines of at most 100 columns,
/// continuation lines after `rest`.
pub(crate) fn wrap_into(s: &mut String, text: &str, first: &str, rest: &str) {
    let mut line = first.to_string();
    let mut fresh = true;
    for word in text.split(' ') {
        let width = line.chars().count() + usize::from(!fresh) + word.chars().count();
        if !fresh && width > WIDTH {
            let _ = writeln!(s, "{line}");
            line = rest.to_string();
            fresh = true;
        }
        if !fresh {
            line.push(' ');
        }
        // A word longer than a line (a long expression) is cut at the margin.
        for c in word.chars() {
            if line.chars().count() >= WIDTH {
                let _ = writeln!(s, "{line}");
                line = rest.to_string();
            }
            line.push(c);
        }
        fresh = false;
    }
    let _ = writeln!(s, "{line}");
}

/// The width of each of the first `count` columns: its widest cell, the header's included.
pub(crate) fn column_widths<const N: usize>(
    head: &[String; N],
    rows: &[[String; N]],
    count: usize,
) -> Vec<usize> {
    (0..count)
        .map(|k| {
            rows.iter()
                .chain([head])
                .map(|r| r[k].chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect()
}

/// `items` joined by spaces after `first`, broken between items (never inside one) into
/// lines of at most 100 columns, continuation lines after `rest`.
pub(crate) fn wrap_items(s: &mut String, items: &[String], first: &str, rest: &str) {
    let mut line = first.to_string();
    let mut fresh = true;
    for item in items {
        if !fresh && line.chars().count() + 1 + item.chars().count() > WIDTH {
            let _ = writeln!(s, "{line}");
            line = rest.to_string();
            fresh = true;
        }
        if !fresh {
            line.push(' ');
        }
        line.push_str(item);
        fresh = false;
    }
    let _ = writeln!(s, "{line}");
}

//! Escaping and the few text forms every section shares. Every text that comes from
//! a document (model names, notes, exact values) passes through [`esc`].

use crate::view::ExactView;

/// Text safe inside an element or a quoted attribute.
pub fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// Exact texts up to this long are shown beside the decimal; longer ones only in tooltips.
const SHORT_EXACT: usize = 40;

/// A short decimal as it is; else "1.2345 (exact)", or the decimal alone when the exact
/// text is long.
pub fn exact_text(x: &ExactView) -> String {
    let plain = x.exact.len() <= 10
        && x.exact
            .chars()
            .all(|c| c.is_ascii_digit() || c == '-' || c == '.');
    if plain {
        return x.exact.clone();
    }
    let decimal = format!("{:.4}", x.value);
    if x.exact.chars().count() > SHORT_EXACT {
        decimal
    } else {
        format!("{decimal} ({})", x.exact)
    }
}

/// The full exact text with its decimal, for a tooltip.
pub fn exact_full(x: &ExactView) -> String {
    format!("{} ≈ {:.6}", x.exact, x.value)
}

/// `{1,4}` (the empty pattern `{}`), as verify prints patterns.
pub fn set(failed: &[usize]) -> String {
    let items: Vec<String> = failed.iter().map(usize::to_string).collect();
    format!("{{{}}}", items.join(","))
}

/// A coordinate in the SVG, to 0.01 px: fixed digits keep the page deterministic.
pub fn px(x: f64) -> String {
    let s = format!("{x:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// n choose k (the number of patterns of k failed rotors).
pub fn choose(n: usize, k: usize) -> usize {
    if k > n {
        return 0;
    }
    (0..k).fold(1, |acc, i| acc * (n - i) / (i + 1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_every_markup_character() {
        assert_eq!(
            esc(r#"<a href="x">&'</a>"#),
            "&lt;a href=&quot;x&quot;&gt;&amp;&#39;&lt;/a&gt;"
        );
    }

    #[test]
    fn choose_counts_subsets() {
        let n = 7;
        let total: usize = (0..=n).map(|k| choose(n, k)).sum();
        assert_eq!(total, 1 << n);
        assert_eq!(choose(3, 4), 0);
    }

    #[test]
    fn pixels_are_short_and_signless_at_zero() {
        assert_eq!(px(-0.001), "0");
        assert_eq!(px(12.5), "12.5");
        assert_eq!(px(3.0), "3");
    }
}

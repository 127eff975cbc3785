//! A stored certificate as `check` reads it: the prove options it implies (from the
//! families it holds) and the first way it differs from a fresh proof's, by family and
//! minor. Certificates are compared as JSON values, as `prove --out` writes them.

use crate::{DegRange, ProveRequest, Source};
use rotorproof_field::{NumberLimits, Q};
use serde_json::Value;
use std::path::Path;

/// "hover", "hover [no failure]", "cruise_x [failed 1,4]": a family as the checker
/// names it.
pub(crate) fn family_label(name: &str, failed: Option<&[usize]>) -> String {
    match failed {
        None => name.to_string(),
        Some([]) => format!("{name} [no failure]"),
        Some(r) => {
            let r: Vec<String> = r.iter().map(usize::to_string).collect();
            format!("{name} [failed {}]", r.join(","))
        }
    }
}

fn families(cert: &Value) -> &[Value] {
    cert.get("families")
        .and_then(Value::as_array)
        .map_or(&[], Vec::as_slice)
}

fn failed_of(f: &Value) -> Option<Vec<usize>> {
    f.get("failed")?
        .as_array()?
        .iter()
        .map(|r| r.as_u64().and_then(|r| usize::try_from(r).ok()))
        .collect()
}

fn label_of(f: &Value) -> String {
    let name = f.get("name").and_then(Value::as_str).unwrap_or("?");
    family_label(name, failed_of(f).as_deref())
}

fn q(v: &Value) -> Option<Q> {
    Q::parse_within(v.as_str()?, &NumberLimits::INPUT).ok()
}

/// A family's `degrees` (lo, lo open, hi, hi open).
fn degrees(f: &Value) -> Option<DegRange> {
    let d = f.get("degrees")?;
    Some((
        q(d.get("lo")?)?,
        d.get("lo_open")?.as_bool()?,
        q(d.get("hi")?)?,
        d.get("hi_open")?.as_bool()?,
    ))
}

/// The endpoints of a family's variable ({"closed": x} or {"open": x}).
fn variable_range(f: &Value, name: &str) -> Option<(Q, Q)> {
    let v = f
        .get("variables")?
        .as_array()?
        .iter()
        .find(|v| v.get("name").and_then(Value::as_str) == Some(name))?;
    let end = |e: &Value| e.get("closed").or_else(|| e.get("open")).and_then(q);
    Some((end(v.get("lo")?)?, end(v.get("hi")?)?))
}

fn open_quarter(d: &DegRange) -> bool {
    *d == (Q::from(-90), true, Q::from(90), true)
}

/// The `prove` request whose certificate holds the families `cert` holds: each family
/// beyond hover and cruise x turns its option on, with its range where it is not the
/// default (the climb's rates from its variable; the failures' depth from the largest
/// failed set).
pub(crate) fn implied_request(cert: &Value, model: &Path) -> ProveRequest {
    let fams = families(cert);
    let find = |n: &str, failure: bool| {
        fams.iter()
            .find(|f| f["name"] == n && f.get("failed").is_some() == failure)
    };
    let plain = |n: &str| find(n, false);
    let failure = |n: &str| find(n, true);
    let mut req = ProveRequest::new(Source::File(model.to_path_buf()));
    req.attitude_box = plain("fixed_attitude").is_some();
    req.compensated = plain("hover_compensated").is_some();
    if let Some(f) = plain("cruise_y") {
        req.cruise_y = true;
        req.phi_deg = degrees(f).filter(|d| !open_quarter(d));
    }
    req.climb = plain("vertical_climb").and_then(|f| variable_range(f, "zdot"));
    req.failures = fams.iter().any(|f| f.get("failed").is_some());
    if req.failures {
        req.max_failures = fams.iter().filter_map(failed_of).map(|r| r.len()).max();
        req.failures_psi = failure("hover")
            .and_then(degrees)
            .filter(|d| *d != (Q::from(0), false, Q::from(0), false));
    }
    // A closed cruise range is `theta_deg`, which also sets the failures' cruise range.
    let cruise = plain("cruise_x").and_then(degrees);
    let failure_cruise = failure("cruise_x").and_then(degrees);
    if let Some((lo, false, hi, false)) = cruise
        && failure_cruise
            .as_ref()
            .is_none_or(|d| *d == (lo.clone(), false, hi.clone(), false))
    {
        req.theta_deg = Some((lo, hi));
    }
    req
}

/// The first difference of a stored certificate from a fresh one, naming the family
/// (and the minor where one differs); `None` when they are equal.
pub(crate) fn difference(stored: &Value, fresh: &Value) -> Option<String> {
    if stored == fresh {
        return None;
    }
    // The families first: a header (the failure geometry) follows from them.
    if families(stored) != families(fresh) {
        return Some(families_difference(families(stored), families(fresh)));
    }
    Some(key_difference(stored, fresh))
}

/// `its "KEY" differs …` for the first key, in name order, whose values differ.
fn key_difference(stored: &Value, fresh: &Value) -> String {
    let keys = |v: &Value| -> Vec<String> {
        v.as_object()
            .map(|o| o.keys().cloned().collect())
            .unwrap_or_default()
    };
    let mut all = keys(stored);
    all.extend(keys(fresh));
    all.sort();
    all.dedup();
    let k = all.iter().find(|k| stored.get(k) != fresh.get(k));
    format!(
        "its \"{}\" differs from a fresh proof's",
        k.map_or("?", String::as_str)
    )
}

fn families_difference(stored: &[Value], fresh: &[Value]) -> String {
    let labels = |fs: &[Value]| fs.iter().map(label_of).collect::<Vec<_>>();
    let (s, f) = (labels(stored), labels(fresh));
    if let Some(missing) = f.iter().find(|l| !s.contains(l)) {
        return format!("family {missing} is missing (a fresh proof has it)");
    }
    if let Some(extra) = s.iter().find(|l| !f.contains(l)) {
        return format!("family {extra} is not in a fresh proof");
    }
    let differing: Vec<usize> = (0..stored.len().min(fresh.len()))
        .filter(|&i| stored[i] != fresh[i])
        .collect();
    match differing.first() {
        None => "its families are in another order than a fresh proof's".into(),
        Some(&i) => {
            let more = match differing.len() {
                1 => String::new(),
                n => format!(" ({n} families differ)"),
            };
            format!(
                "family {}: {}{more}",
                s[i],
                family_difference(&stored[i], &fresh[i])
            )
        }
    }
}

/// How one family's entry differs: its pattern's first minor, a minor, a proof, a key.
fn family_difference(stored: &Value, fresh: &Value) -> String {
    let text = |v: &Value, k: &str| v.get(k).and_then(Value::as_str).unwrap_or("").to_string();
    let (ps, pf) = (text(stored, "pattern"), text(fresh, "pattern"));
    if ps != pf {
        let at = ps.chars().zip(pf.chars()).position(|(a, b)| a != b);
        return match at {
            Some(k) => format!(
                "minor {} is {} in the certificate where a fresh proof gives {}",
                k + 1,
                ps.chars().nth(k).unwrap_or('?'),
                pf.chars().nth(k).unwrap_or('?')
            ),
            None => format!("pattern {ps} where a fresh proof gives {pf}"),
        };
    }
    let list = |v: &Value, k: &str| {
        v.get(k)
            .and_then(Value::as_array)
            .cloned()
            .unwrap_or_default()
    };
    let (ms, mf) = (list(stored, "minors"), list(fresh, "minors"));
    if let Some(k) = (0..ms.len().max(mf.len())).find(|&k| ms.get(k) != mf.get(k)) {
        return format!("minor {} differs from a fresh proof's", k + 1);
    }
    let (ps, pf) = (list(stored, "proofs"), list(fresh, "proofs"));
    if let Some(k) = (0..ps.len().max(pf.len())).find(|&k| ps.get(k) != pf.get(k)) {
        let minor = pf
            .get(k)
            .or(ps.get(k))
            .and_then(|p| p.get("minor"))
            .cloned();
        return match minor {
            Some(m) => format!("the proof of minor {m} differs from a fresh proof's"),
            None => "a proof differs from a fresh proof's".into(),
        };
    }
    key_difference(stored, fresh)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn cert(families: Value) -> Value {
        json!({"format": "f", "model": "m", "families": families})
    }

    #[test]
    fn differences_name_the_family_and_minor() {
        let hover = json!({"name": "hover", "pattern": "+---", "minors": ["1", "-2"],
                           "proofs": [{"minor": 1}, {"minor": 2}]});
        let fresh = cert(json!([hover.clone()]));
        assert_eq!(difference(&fresh, &fresh), None);
        let mut flipped = hover.clone();
        flipped["pattern"] = json!("+-+-");
        assert_eq!(
            difference(&cert(json!([flipped])), &fresh).unwrap(),
            "family hover: minor 3 is + in the certificate where a fresh proof gives -"
        );
        let mut proof = hover.clone();
        proof["proofs"][1] = json!({"minor": 2, "x": 1});
        assert_eq!(
            difference(&cert(json!([proof])), &fresh).unwrap(),
            "family hover: the proof of minor 2 differs from a fresh proof's"
        );
        let failed = json!({"name": "hover", "failed": [1, 4], "pattern": "+---"});
        assert_eq!(
            difference(&fresh, &cert(json!([hover.clone(), failed]))).unwrap(),
            "family hover [failed 1,4] is missing (a fresh proof has it)"
        );
        let mut renamed = fresh.clone();
        renamed["model"] = json!("other");
        assert!(difference(&renamed, &fresh).unwrap().contains("\"model\""));
    }

    #[test]
    fn the_options_come_from_the_families_held() {
        let closed =
            |lo: &str, hi: &str| json!({"lo": lo, "lo_open": false, "hi": hi, "hi_open": false});
        let c = cert(json!([
            {"name": "cruise_x", "degrees": closed("-20", "20")},
            {"name": "cruise_y", "degrees": closed("-10", "10")},
            {"name": "vertical_climb", "variables": [
                {"name": "zdot", "lo": {"closed": "-3"}, "hi": {"open": "5"}}]},
            {"name": "hover", "failed": [2, 3], "degrees": closed("0", "0")},
            {"name": "cruise_x", "failed": [], "degrees": closed("-20", "20")},
        ]));
        let r = implied_request(&c, Path::new("m.json"));
        assert!(r.cruise_y && r.failures && !r.attitude_box && !r.compensated);
        assert_eq!(r.theta_deg, Some((Q::from(-20), Q::from(20))));
        assert_eq!(r.phi_deg, Some((Q::from(-10), false, Q::from(10), false)));
        assert_eq!(r.climb, Some((Q::from(-3), Q::from(5))));
        assert_eq!((r.max_failures, r.failures_psi), (Some(2), None));
        let plain = implied_request(&cert(json!([])), Path::new("m.json"));
        assert_eq!(plain, ProveRequest::new(Source::File("m.json".into())));
    }
}

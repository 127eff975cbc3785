//! The C API of a generated crate ([`Options::c_api`]): a second package in `c-api/`
//! with `extern "C"` functions over `#[repr(C)]` structs, built as a static library.
//! Owns: the package's files and the size of the caller-owned state. Does not know:
//! the law (the package calls the crate's `Controller`), the header (cbindgen makes it
//! from [`C_API_SOURCE`] in the engine: it parses sources only from files).
//!
//! A second package, not a second crate type of the first: a static library needs a
//! `#[panic_handler]` and `panic = "abort"`, which the rlib linked into Rust programs
//! (the engine, the tests) must not carry.

use crate::files::{finish, generated_banner, template_error};
use crate::literal::fnv1a64;
use crate::options::Options;
use crate::{CodegenError, Scheme};
use askama::Template;
use std::collections::BTreeMap;

#[derive(Template)]
#[template(path = "c-api/Cargo.toml", escape = "none")]
struct CargoToml<'a> {
    hashline: &'a str,
    crate_name: &'a str,
    lib: &'a str,
}

#[derive(Template)]
#[template(path = "c-api/lib.rs", escape = "none")]
struct LibRs<'a> {
    banner: &'a str,
    crate_name: &'a str,
    lib: &'a str,
    up: &'a str,
    n: usize,
    m: usize,
    out: usize,
    out_doc: &'a str,
    words: usize,
    magic: String,
    sig_controller: String,
    sig_init: String,
    sig_reset: String,
    sig_step: String,
    sig_fault: String,
    sig_fault_count: String,
}

/// The package's source, from which the header is generated.
pub const C_API_SOURCE: &str = "c-api/src/lib.rs";

/// Where the header goes, for the crate `crate_name`.
pub fn c_api_header(crate_name: &str) -> String {
    format!("c-api/include/{}.h", crate_name.replace('-', "_"))
}

/// The `c-api/` files for the crate whose files are `crate_files` (as [`crate::generate`]
/// renders them): its ignore list, manifest and source, in a fixed order. The header is
/// made from the source by cbindgen, which reads only files: the engine runs it.
pub(crate) fn files(
    o: &Options<'_>,
    crate_files: &[(String, String)],
) -> Result<Vec<(String, String)>, CodegenError> {
    let text = |rel: &str| {
        crate_files
            .iter()
            .find(|(p, _)| p == rel)
            .map(|(_, t)| t.as_str())
            .unwrap_or_default()
    };
    let dims = usize_constants(&[text("src/constants.rs"), text("src/lib.rs")]);
    let dim = |name: &str| {
        dims.get(name)
            .copied()
            .ok_or_else(|| CodegenError(format!("c-api: the crate defines no dimension {name}")))
    };
    let lib = o.crate_name.replace('-', "_");
    let up = lib.to_uppercase();
    let (m, out) = (dim("M")?, dim("OUT")?);
    let banner = generated_banner(o.model_path, "//");
    let ext = format!("pub unsafe extern \"C\" fn {lib}");
    let mut_state = format!("state: *mut {lib}_state");
    let const_state = format!("state: *const {lib}_state");
    let source = LibRs {
        banner: &banner,
        crate_name: o.crate_name,
        lib: &lib,
        up: &up,
        n: dim("N")?,
        m,
        out,
        out_doc: if out == m {
            "the wrench F_z, T_x, T_y, T_z"
        } else {
            "one thrust per rotor"
        },
        words: state_words(o.scheme, &dim)?,
        magic: format!("{:016x}", fnv1a64(o.crate_name)),
        sig_controller: signature(
            "unsafe fn controller",
            &[format!("state: *mut {lib}_state")],
            " -> Option<*mut Controller>",
        ),
        sig_init: signature(&format!("{ext}_init"), std::slice::from_ref(&mut_state), ""),
        sig_reset: signature(
            &format!("{ext}_reset"),
            std::slice::from_ref(&mut_state),
            "",
        ),
        sig_step: signature(
            &format!("{ext}_step"),
            &[
                mut_state,
                format!("input: *const {lib}_input"),
                format!("output: *mut {lib}_output"),
            ],
            " -> bool",
        ),
        sig_fault: signature(
            &format!("{ext}_fault"),
            std::slice::from_ref(&const_state),
            " -> bool",
        ),
        sig_fault_count: signature(&format!("{ext}_fault_count"), &[const_state], " -> u32"),
    }
    .render()
    .map_err(template_error)?;
    let manifest = CargoToml {
        hashline: &generated_banner(o.model_path, "#"),
        crate_name: o.crate_name,
        lib: &lib,
    }
    .render()
    .map_err(template_error)?;
    let ignore = format!(
        "{}\n/target\n/Cargo.lock\n",
        generated_banner(o.model_path, "#")
    );
    Ok(finish(vec![
        ("c-api/.gitignore", ignore),
        ("c-api/Cargo.toml", manifest),
        (C_API_SOURCE, source),
    ]))
}

/// A function's first lines as rustfmt lays them out: on one line when it fits in
/// 100 columns, else one parameter a line (the crate name sets the length).
fn signature(head: &str, params: &[String], ret: &str) -> String {
    let one = format!("{head}({}){ret} {{", params.join(", "));
    if one.chars().count() <= 100 {
        return one;
    }
    let params: String = params.iter().map(|p| format!("    {p},\n")).collect();
    format!("{head}(\n{params}){ret} {{")
}

/// `pub const NAME: usize = VALUE;` items of generated sources, aliases
/// (`= OTHER;`) resolved in order.
fn usize_constants(texts: &[&str]) -> BTreeMap<String, usize> {
    let mut out = BTreeMap::new();
    for line in texts.iter().flat_map(|t| t.lines()) {
        let Some((name, value)) = line
            .strip_prefix("pub const ")
            .and_then(|r| r.split_once(": usize = "))
        else {
            continue;
        };
        let value = value.trim_end_matches(';');
        let v = value.parse().ok().or_else(|| out.get(value).copied());
        if let Some(v) = v {
            out.insert(name.to_string(), v);
        }
    }
    out
}

/// At least `size_of::<Controller>()` in 8-byte words: every f64 of the scheme's
/// controller (templates/mrac/lib.rs, templates/failure/lib.rs), plus one word per
/// group of flags. The package asserts the bound when it compiles, so a template
/// field added without it here fails the build, never the memory.
fn state_words(
    scheme: Scheme,
    dim: &dyn Fn(&str) -> Result<usize, CodegenError>,
) -> Result<usize, CodegenError> {
    let (m, p, k, nf, out) = (dim("M")?, dim("P")?, dim("K")?, dim("NF")?, dim("OUT")?);
    let flags = 1;
    Ok(match scheme {
        Scheme::Mrac | Scheme::Distributed => {
            let gains = 5 + flags;
            let estimates = m * p + 2 * m * m;
            let filters = 3 * m * k + p * k + 2 * nf + dim("NC")?;
            let signals = 2 * p + 7 * m + 1;
            gains + estimates + filters + signals + m + out + flags
        }
        Scheme::Failure => {
            let (nr, q, npat) = (dim("NR")?, dim("Q")?, dim("NPAT")?);
            let gains = 3 + flags;
            let estimates = npat + nr + nr * q;
            let filters = 2 * nf + 2 * m * k + p * k + q * k + nr * k;
            let signals = 5 * m + nr + p + 2 * q + 1;
            gains + estimates + filters + signals + m + out + flags
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn usize_constants_resolve_aliases_in_order() {
        let c = usize_constants(&[
            "pub const M: usize = 4;\npub const X: f64 = 1.0;",
            "pub const OUT: usize = M;\npub const BAD: usize = NOPE;",
        ]);
        assert_eq!(c.get("M"), Some(&4));
        assert_eq!(c.get("OUT"), Some(&4));
        assert_eq!(c.get("X"), None);
        assert_eq!(c.get("BAD"), None);
    }
}

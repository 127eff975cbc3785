//! Which controller flies, decided in one place for `simulate` and the campaign:
//! a generated crate the caller's [`Registry`] links (by package name, or a directory
//! holding that very crate), or the engine's reference law ([`MracReference`] for
//! the mrac and distributed schemes, [`FailureReference`] for failure) rebuilt
//! from a crate directory's `[package.metadata.rotorproof]` — so a crate generated
//! for a new model flies without editing rotorproof. The reference law sits
//! behind the same adapter contract as the linked crates (rotorproof-controllers): trims
//! removed and added, wrench or rotor commands, the same estimates and names,
//! and the crate's fault guard (a step with a non-finite input or result changes
//! nothing, counts a fault and holds the last command).
//!
//! Either way the crate must have been generated from the MODEL file's text: its
//! recorded `model_hash` (FNV-1a) must equal the hash of that text, and the
//! design is rebuilt from that text.

use crate::EngineError;
use rotorproof_codegen::{
    FAILURE_DEFAULT_GAINS, FailureGains, FailureReference, MracReference, Options, Recorded,
    ReferenceGains, Scheme, distributed_design, failure_design, fnv1a64, nearest_f64,
};
use rotorproof_field::{OrderedField, quote, shorten};
use rotorproof_sim::{Command, Controller, OUTPUT_NAMES, Registry, STATES};
use std::io::Read;
use std::path::Path;

/// A controller choice, resolved and checked: owned data and the registry it was
/// found in (Send + Sync), the reference law's design computed once.
pub struct ControllerSource<'r> {
    registry: &'r dyn Registry,
    package: String,
    flown: String,
    kind: Kind,
}

enum Kind {
    Linked,
    Reference(Box<Rebuilt>),
}

/// The reference law at Θ(0) with the crate's default gains, and its adapter's data.
struct Rebuilt {
    law: Law,
    recorded: Recorded,
    trims: Trims,
}

// One per controller, cloned whole each step (the guard): a box would only add an allocation.
#[allow(clippy::large_enum_variant)]
#[derive(Clone)]
enum Law {
    Mrac(MracReference),
    Failure(FailureReference),
}

/// The crate's trims and layout, as its constants.rs holds them.
#[derive(Clone)]
struct Trims {
    sample_time: f64,
    /// TRIM_STATE.
    state: [f64; STATES],
    /// PLANT_C·TRIM_STATE: the outputs at the trim.
    output: [f64; 4],
    /// TRIM_INPUT (a wrench command) or TRIM_ROTOR (rotor commands).
    command: Vec<f64>,
    wrench: bool,
    /// The column of K_r's first entry in Θᵀ: after the plant's and W_c's states.
    kr_column: usize,
}

const _: () = {
    const fn owned<T: Send + Sync>() {}
    owned::<ControllerSource<'static>>();
};

/// A crate found by `spec`: its package name, manifest text, and where the text is from.
struct Located {
    package: String,
    manifest: String,
    /// The Cargo.toml as reports show it.
    origin: String,
    /// The manifest is that of a crate compiled into this binary.
    linked: bool,
}

impl<'r> ControllerSource<'r> {
    /// `spec`: a package name `registry` links or a crate directory; `model`: the MODEL path.
    pub fn resolve(
        registry: &'r dyn Registry,
        spec: &str,
        model: &Path,
        force_reference: bool,
    ) -> Result<ControllerSource<'r>, EngineError> {
        Self::resolve_as(registry, "controller", spec, model, force_reference)
    }

    /// [`ControllerSource::resolve`], with errors naming `field` (the scenario's
    /// `controller` when no `--controller` is given).
    pub(crate) fn resolve_as(
        registry: &'r dyn Registry,
        field: &str,
        spec: &str,
        model: &Path,
        force_reference: bool,
    ) -> Result<ControllerSource<'r>, EngineError> {
        let bad = |why: String| EngineError::Input(format!("{field}: {why}"));
        let found = locate(registry, spec).map_err(bad)?;
        let shown = quote(&found.origin);
        let recorded =
            Recorded::parse(&found.manifest).map_err(|e| bad(format!("{shown}: {e}")))?;
        let text = crate::input::read_text(model, crate::input::Format::Model)?;
        check_model(&recorded, &text, model, &shown).map_err(bad)?;
        if found.linked && !force_reference {
            return Ok(ControllerSource {
                registry,
                flown: format!("linked crate {} (compiled into this binary)", found.package),
                package: found.package,
                kind: Kind::Linked,
            });
        }
        let rebuilt =
            rebuild(recorded, &text, &found.package).map_err(|e| bad(format!("{shown}: {e}")))?;
        Ok(ControllerSource {
            registry,
            flown: format!(
                "reference law rebuilt from {} [package.metadata.rotorproof] (equal to the crate's step within 1e-9 by property test)",
                found.origin
            ),
            package: found.package,
            kind: Kind::Reference(Box::new(rebuilt)),
        })
    }

    pub fn package(&self) -> &str {
        &self.package
    }

    /// A fresh controller: adaptive (default gains) or the frozen baseline (adaptation off).
    pub fn build(&self, adaptive: bool) -> Result<Box<dyn Controller>, EngineError> {
        match &self.kind {
            Kind::Linked => (self.registry.controller(&self.package, adaptive)).ok_or_else(|| {
                EngineError::Input(format!("controller: {} is not linked", self.package))
            }),
            Kind::Reference(r) => {
                let law = match r.law.clone() {
                    Law::Mrac(m) => Law::Mrac(m.with_gains(gains(&r.recorded, adaptive))),
                    Law::Failure(f) => Law::Failure(f.with_gains(failure_gains(adaptive))),
                };
                let last = vec![0.0; r.trims.command.len()];
                Ok(Box::new(Reference {
                    law,
                    trims: r.trims.clone(),
                    last,
                    faults: 0,
                }))
            }
        }
    }

    /// What flies, for reports: the linked crate, or the reference law and its source.
    pub fn flown(&self) -> String {
        self.flown.clone()
    }
}

/// The adaptation gains of the rebuilt mrac/distributed law: the crate's recorded
/// defaults (its `Gains::DEFAULT`: γ and the robust modifications), or zero for the baseline.
fn gains(recorded: &Recorded, adaptive: bool) -> ReferenceGains {
    if adaptive {
        recorded.default_gains()
    } else {
        ReferenceGains::zero()
    }
}

/// The failure scheme's gains: the ones it bakes (no `gamma` option), or zero.
fn failure_gains(adaptive: bool) -> FailureGains {
    if adaptive {
        FAILURE_DEFAULT_GAINS
    } else {
        FailureGains {
            lambda: 0.0,
            chi: 0.0,
            upsilon: 0.0,
            ..FAILURE_DEFAULT_GAINS
        }
    }
}

/// At most this many bytes of a Cargo.toml are read (a generated one has < 1 KB).
const MANIFEST_MAX: u64 = 1 << 16;

/// A directory holding a generated crate, else a linked package name.
fn locate(registry: &dyn Registry, spec: &str) -> Result<Located, String> {
    let path = Path::new(spec);
    if path.is_dir() {
        return in_directory(registry, spec, path);
    }
    if let Some(manifest) = registry.manifest(spec) {
        return Ok(Located {
            package: spec.to_string(),
            manifest: manifest.to_string(),
            origin: format!("generated/{spec}/Cargo.toml"),
            linked: true,
        });
    }
    let linked = registry.linked().join(", ");
    if path.exists() {
        return Err(format!(
            "{} is not a directory (give a generated crate's directory or a linked crate: {linked})",
            quote(spec)
        ));
    }
    if spec.contains(['/', '\\']) || spec.starts_with('.') {
        return Err(format!("no directory {}", quote(spec)));
    }
    Err(format!(
        "controller crate {} is not linked into this build (linked: {linked}) and is not a directory",
        shorten(spec)
    ))
}

fn in_directory(registry: &dyn Registry, spec: &str, dir: &Path) -> Result<Located, String> {
    let cargo = dir.join("Cargo.toml");
    let not_generated = || {
        format!(
            "{} is not a generated controller crate (its Cargo.toml does not open with the @generated banner of rotorproof and hold [package.metadata.rotorproof])",
            quote(spec)
        )
    };
    let manifest = read_manifest(&cargo).ok_or_else(not_generated)?;
    let generated = manifest
        .lines()
        .next()
        .is_some_and(|l| l.contains("@generated by rotorproof from"))
        && manifest.contains("[package.metadata.rotorproof]");
    if !generated {
        return Err(not_generated());
    }
    let origin = cargo.display().to_string();
    let package = package_name(&manifest).map_err(|why| format!("{}: {why}", quote(&origin)))?;
    // The compiled crate flies only when the directory holds what was compiled.
    let linked = registry
        .manifest(&package)
        .is_some_and(|m| Recorded::parse(m).ok() == Recorded::parse(&manifest).ok());
    Ok(Located {
        package,
        manifest,
        origin,
        linked,
    })
}

fn read_manifest(path: &Path) -> Option<String> {
    // A regular file only: opening a FIFO named Cargo.toml would block.
    if !path.is_file() {
        return None;
    }
    let mut text = String::new();
    std::fs::File::open(path)
        .ok()?
        .take(MANIFEST_MAX)
        .read_to_string(&mut text)
        .ok()?;
    Some(text)
}

/// The `[package] name`, or why there is none (a TOML error, e.g. a key given twice).
fn package_name(manifest: &str) -> Result<String, String> {
    let doc: toml::Table = manifest
        .parse()
        .map_err(|e: toml::de::Error| e.message().trim().to_string())?;
    let name = doc.get("package").and_then(|p| p.get("name"));
    name.and_then(toml::Value::as_str)
        .map(str::to_string)
        .ok_or_else(|| "no [package] name".to_string())
}

/// The crate's recorded model hash must be that of the MODEL file's text.
fn check_model(r: &Recorded, text: &str, model: &Path, origin: &str) -> Result<(), String> {
    let Some(want) = r.model_hash else {
        return Err(format!(
            "{origin} records no model_hash (generated by an older rotorproof): regenerate the crate"
        ));
    };
    let got = fnv1a64(text);
    if got == want {
        return Ok(());
    }
    Err(format!(
        "the crate was generated from a different model: {origin} records {} (fnv1a64 {want:016x}), MODEL {} has fnv1a64 {got:016x}",
        quote(&r.model),
        quote(&model.display().to_string())
    ))
}

/// The reference law and the trims of the crate `package` recorded in `r`, designed from `text`.
fn rebuild(r: Recorded, text: &str, package: &str) -> Result<Rebuilt, String> {
    let o = r.options(text, package);
    let airframe = rotorproof_airframe::parse_model(text).map_err(|e| e.to_string())?;
    let err = |e: rotorproof_codegen::CodegenError| e.0;
    let (law, trims) = match r.scheme {
        Scheme::Mrac => {
            let d = o.mrac_design(&airframe).map_err(err)?;
            let trim = d.trim_inputs.iter().map(OrderedField::to_f64).collect();
            (mrac_law(&o, &r)?, trims(&o, &d, trim, true)?)
        }
        Scheme::Distributed => {
            let d = distributed_design(&airframe, &o).map_err(err)?;
            let trim = d.trim_rotor().iter().map(nearest_f64).collect();
            (mrac_law(&o, &r)?, trims(&o, &d.mrac, trim, false)?)
        }
        Scheme::Failure => {
            let d = failure_design(&airframe, &o).map_err(err)?;
            let trim = d.trim_rotor().iter().map(nearest_f64).collect();
            let law = FailureReference::for_options(&o, failure_gains(true)).map_err(err)?;
            (Law::Failure(law), trims(&o, &d.mrac, trim, false)?)
        }
    };
    Ok(Rebuilt {
        law,
        recorded: r,
        trims,
    })
}

fn mrac_law(o: &Options<'_>, r: &Recorded) -> Result<Law, String> {
    MracReference::for_options(o, gains(r, true))
        .map(Law::Mrac)
        .map_err(|e| e.0)
}

fn trims(
    o: &Options<'_>,
    d: &rotorproof_codegen::MracDesign,
    command: Vec<f64>,
    wrench: bool,
) -> Result<Trims, String> {
    let c = d.plant.c();
    if d.states() != STATES || c.rows() != 4 || d.trim_state.len() != STATES {
        return Err(format!(
            "the design has {} states and {} outputs; the simulator flies {STATES} and 4",
            d.states(),
            c.rows()
        ));
    }
    let state: [f64; STATES] = std::array::from_fn(|i| d.trim_state[i]);
    let output = std::array::from_fn(|i| (0..STATES).map(|j| c[(i, j)].to_f64() * state[j]).sum());
    Ok(Trims {
        sample_time: o.sample_time,
        state,
        output,
        command,
        wrench,
        kr_column: d.regressor_states(),
    })
}

/// The reference law behind the simulator's `Controller`, as rotorproof-controllers' adapter.
struct Reference {
    law: Law,
    trims: Trims,
    /// The last accepted command (deviation from the trim).
    last: Vec<f64>,
    faults: u32,
}

impl Law {
    fn step(&mut self, x: &[f64], r: &[f64]) -> Vec<f64> {
        match self {
            Law::Mrac(m) => m.step(x, r).command,
            Law::Failure(f) => f.step(x, r),
        }
    }

    fn y_m(&self) -> &[f64] {
        match self {
            Law::Mrac(m) => m.y_m(),
            Law::Failure(f) => f.y_m(),
        }
    }

    /// Every estimate and y_m finite: the crate's guard, judged on what the law shows
    /// (its m² and filter states are private; they overflow only for states far
    /// beyond any scenario's `bound`, where the run has stopped).
    fn is_finite(&self) -> bool {
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        finite(self.y_m())
            && match self {
                Law::Mrac(m) => {
                    finite(m.theta_t().as_slice())
                        && finite(m.theta_l().as_slice())
                        && finite(m.psi().as_slice())
                }
                Law::Failure(f) => {
                    finite(f.chi().as_slice())
                        && finite(f.lambda().as_slice())
                        && finite(f.upsilon().as_slice())
                }
            }
    }

    /// The linked adapter's: k_f and diag K_r (theta), or λ then χ (failure).
    fn estimates(&self, kr_column: usize) -> Vec<f64> {
        match self {
            Law::Mrac(m) => {
                let th = m.theta_t();
                let kf = (0..th.nrows()).map(|i| th[(i, th.ncols() - 1)]);
                kf.chain((0..th.nrows()).map(|i| th[(i, kr_column + i)]))
                    .collect()
            }
            Law::Failure(f) => f.lambda().iter().chain(f.chi().iter()).copied().collect(),
        }
    }

    fn estimate_names(&self) -> Vec<String> {
        let o = OUTPUT_NAMES;
        match self {
            Law::Mrac(_) => o
                .iter()
                .map(|n| format!("k_f[{n}]"))
                .chain(o.iter().map(|n| format!("K_r[{n}]")))
                .collect(),
            Law::Failure(f) => (1..=f.lambda().len())
                .map(|j| format!("lambda[{j}]"))
                .chain((0..f.chi().len()).map(|i| format!("chi[{i}]")))
                .collect(),
        }
    }
}

impl Reference {
    /// One step on a copy, kept only when finite (the generated crates' guard).
    fn guarded(&mut self, x: &[f64], r: &[f64]) -> Vec<f64> {
        if x.iter().chain(r).all(|v| v.is_finite()) {
            let mut next = self.law.clone();
            let u = next.step(x, r);
            if u.iter().all(|v| v.is_finite()) && next.is_finite() {
                self.law = next;
                self.last.clone_from(&u);
                return u;
            }
        }
        self.faults = self.faults.saturating_add(1);
        self.last.clone()
    }
}

impl Controller for Reference {
    fn sample_time(&self) -> f64 {
        self.trims.sample_time
    }

    fn step(&mut self, x: &[f64; STATES], r: &[f64; 4]) -> Command {
        let t = &self.trims;
        let xd: Vec<f64> = x.iter().zip(&t.state).map(|(a, b)| a - b).collect();
        let rd: Vec<f64> = r.iter().zip(&t.output).map(|(a, b)| a - b).collect();
        let u = self.guarded(&xd, &rd);
        let t = &self.trims;
        let absolute = u.iter().zip(&t.command).map(|(a, b)| a + b).collect();
        if t.wrench {
            Command::Wrench(absolute)
        } else {
            Command::Rotors(absolute)
        }
    }

    fn model_output(&self) -> [f64; 4] {
        let y_m = self.law.y_m();
        std::array::from_fn(|i| y_m[i] + self.trims.output[i])
    }

    fn estimates(&self) -> Vec<f64> {
        self.law.estimates(self.trims.kr_column)
    }

    fn estimate_names(&self) -> Vec<String> {
        self.law.estimate_names()
    }

    fn faults(&self) -> u32 {
        self.faults
    }
}

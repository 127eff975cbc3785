//! Command-line arguments → a [`Command`]; every mistake is a one-line [`UsageError`].

use rotorproof_field::{NumberLimits, OrderedField, Q, quote};
use std::fmt;
use std::path::PathBuf;

pub const USAGE: &str = "\
usage:
  rotorproof verify <FRAME> <ARRANGEMENT> [options]   built-in frame: quad, hexa, octo, dodeca
  rotorproof verify <MODEL.json> [options]            a model file (see models/)
  rotorproof prove <MODEL.json | FRAME ARRANGEMENT> [prove options]
                                                      prove the K_p minor signs over condition families
  rotorproof check-cert <CERT.json> [--model MODEL.json]
                                                      re-verify a certificate independently; with --model
                                                      also rebuild its minors from the model and compare
  rotorproof generate <MODEL.json> --scheme SCHEME --out <DIR> [generate options]
                                                      write a no_std controller crate; SCHEME: mrac (Ch. 6-7),
                                                      failure (Ch. 8), distributed (Ch. 9)
  rotorproof simulate <MODEL.json> <SCENARIO.json> --out <DIR> [--horizon T] [--allow-noncompensable]
                                                      nonlinear closed loop with a generated controller and its baseline
  rotorproof audit                                    where the dissertation's matrices differ from the derivation
  rotorproof help

verify options:
  --max-failures K   analyse patterns of up to K failed rotors (default n - 4)
  --f-max F          per-rotor thrust limit in N, overriding the model's (exact decimal or fraction)
  --json             print one JSON object instead of tables
  --dot FILE         write the failure lattice as Graphviz DOT to FILE
  --allocations      also print the allocation matrix of every compensable pattern
  --kf-convention C  k_f* of (6.18): moving (default; offset from the nominal motion, 0 at a trim)
                     or text (the dissertation's f_o = f(x_o, u_o), position rows = velocity)

prove (families: hover with psi in (-90, 90) deg; cruise along x_E with theta in (-90, 90) deg;
       every range: a flag, else the model's \"proof\" object, else the default shown):
  --out FILE         write the certificate (only when every family is proved)
  --theta-deg LO,HI  cruise theta over the closed [LO, HI] degrees instead (-180 < LO <= HI < 180)
  --attitude-box     also: fixed attitude, phi, theta, psi in [-60, 60] deg, m in [1.5, 3],
                     J_x, J_y in [0.004, 0.008], J_z in [0.007, 0.012] (Bernstein)
  --failures         also: K_p*C_a(I-sigma)*C_d for every compensable failure pattern with the
                     distributor, at hover (psi = 0) and cruise x over theta in [-30, 30] deg
                     (or --theta-deg), sqrt 2 and sqrt 3 as variables in enclosing intervals (Bernstein)
  --max-failures K   failure patterns of up to K failed rotors (default n - 4; implies --failures)
  --failures-psi R   failure families at hover with psi symbolic over R instead of psi = 0 (implies
                     --failures; factored proofs, exact sign-change locations at sqrt 2, sqrt 3)
  --cruise-y         also: cruise along y_E, phi in (-90, 90) deg (Sturm)
  --phi-deg R        cruise y over R instead (implies --cruise-y)
  --climb LO,HI      also: vertical climb, zdot in [LO, HI] m/s; the rates where the trim thrust would
                     be <= 0 or above n*f_max are reported and excluded (Sturm)
  --compensated      also: K_pc of G*W_c, W_c = diag(1/(s+2)^2, 1, 1, 1) (7.11), at hover and cruise x
                     over the hover and cruise ranges (Sturm)
  --attitude-box over an open range (the model's \"proof\" \"attitude_deg\": {\"open\": [-90, 90]}) is
  proved by factors (one-signed cosines and parameters, Sturm each)
  R: LO,HI closed or (LO,HI) open, degrees, -180 < LO <= HI < 180

generate options:
  --condition NAME   the envelope condition to design at (default hover)
  --sample-time T    seconds in [1e-6, 1] (default 0.001; the filters are discretised exactly by ZOH at T)
  --patterns P       failure: the patterns to compensate, e.g. \"{},{1},{1,4}\" (default: every
                     compensable one); a non-compensable pattern is refused
  --basis W1,W2      failure-signal basis sin(W t), cos(W t) in the regressor (default 1 rad/s for
                     failure and distributed, none for mrac); at most 8, each in [1e-3, 1e4] rad/s
  --pole A           reference model W_m = diag(1/(s + A)^k) (exact in [1/1000, 1000], default 1)
  --compensator      mrac, distributed: design for G(s) W_c(s), W_c = diag(1/(s + 2)^2, 1, 1, 1) (7.11)
  --gamma G          the default adaptation gains in [0, 1e6] (default 1)";

/// A bad command line: printed as one line, exit code 2.
#[derive(Debug)]
pub struct UsageError(pub String);

impl fmt::Display for UsageError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.0)
    }
}

/// Where the airframe comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    Builtin { frame: String, arrangement: String },
    File(PathBuf),
}

#[derive(Debug, Clone, PartialEq)]
pub struct VerifyArgs {
    pub source: Source,
    pub max_failures: Option<usize>,
    pub f_max: Option<Q>,
    pub json: bool,
    pub dot: Option<PathBuf>,
    pub allocations: bool,
    pub kf_convention: KfConvention,
}

/// Which offset k_f* of (6.18) rejects (README, "Definitions used").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum KfConvention {
    /// f(x_o, u_o) − (ξ̇_o, 0, …, 0): deviations from the nominal motion.
    #[default]
    Moving,
    /// The text's f_o = f(x_o, u_o): deviations from the fixed point x_o.
    Text,
}

impl KfConvention {
    pub fn name(self) -> &'static str {
        match self {
            KfConvention::Moving => "moving",
            KfConvention::Text => "text",
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct ProveArgs {
    pub source: Source,
    pub out: Option<PathBuf>,
    /// Closed cruise θ bounds in degrees; `None`: the open (−90°, 90°).
    pub theta_deg: Option<(Q, Q)>,
    pub attitude_box: bool,
    /// Also every compensable failure pattern (K_p·C_a(I−σ)·C_d).
    pub failures: bool,
    /// Failure patterns of up to K failed rotors (default n − 4).
    pub max_failures: Option<usize>,
    /// `--failures-psi R`: the failure hover families over ψ ∈ R.
    pub failures_psi: Option<DegRange>,
    /// `--cruise-y`, `--phi-deg R`: cruise along y_E (default φ ∈ (−90°, 90°)).
    pub cruise_y: bool,
    pub phi_deg: Option<DegRange>,
    /// `--climb LO,HI`: vertical climb over ż ∈ [LO, HI] m/s.
    pub climb: Option<(Q, Q)>,
    /// `--compensated`: K_pc of G·W_c (7.11) at hover and cruise x.
    pub compensated: bool,
}

/// Degrees (lo, lo open, hi, hi open).
pub type DegRange = (Q, bool, Q, bool);

#[derive(Debug, Clone, PartialEq)]
pub struct GenerateArgs {
    pub model: PathBuf,
    pub scheme: rotorproof_codegen::Scheme,
    pub out: PathBuf,
    /// An envelope condition by name; default "hover".
    pub condition: Option<String>,
    /// Seconds; default 0.001.
    pub sample_time: Option<f64>,
    /// `--patterns "{},{1},{1,4}"`: the failure scheme's patterns (rotors from 1).
    pub patterns: Option<Vec<Vec<usize>>>,
    /// `--basis 1,2.5`: angular frequencies of the failure-signal basis.
    pub basis: Option<Vec<f64>>,
    /// `--pole A`: ξ_m = diag((s + A)^k), exact, positive.
    pub pole: Option<Q>,
    /// `--compensator`: design for G·W_c with the thrust lag of (7.11).
    pub compensator: bool,
    /// `--gamma G`: the default adaptation gains.
    pub gamma: Option<f64>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct SimulateArgs {
    pub model: PathBuf,
    pub scenario: PathBuf,
    pub out: PathBuf,
    /// Seconds; shortens (or lengthens) the scenario's horizon.
    pub horizon: Option<f64>,
    /// Simulate even when a failed set is not compensable.
    pub allow_noncompensable: bool,
}

// Parsed once per run: the size of the largest variant does not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq)]
pub enum Command {
    Generate(GenerateArgs),
    Simulate(SimulateArgs),
    Verify(VerifyArgs),
    Prove(ProveArgs),
    /// The certificate and the model to bind it to (`--model`).
    CheckCert(PathBuf, Option<PathBuf>),
    Audit,
    Help,
}

pub fn parse(args: &[String]) -> Result<Command, UsageError> {
    match args.first().map(String::as_str) {
        None | Some("help" | "--help" | "-h") => Ok(Command::Help),
        Some("verify") => parse_verify(&args[1..]).map(Command::Verify),
        Some("prove") => parse_prove(&args[1..]).map(Command::Prove),
        Some("generate") => parse_generate(&args[1..]).map(Command::Generate),
        Some("simulate") => parse_simulate(&args[1..]).map(Command::Simulate),
        Some("check-cert") => match &args[1..] {
            [file] if !file.starts_with("--") => Ok(Command::CheckCert(PathBuf::from(file), None)),
            [file, flag, model] | [flag, model, file]
                if flag == "--model" && !file.starts_with("--") =>
            {
                Ok(Command::CheckCert(
                    PathBuf::from(file),
                    Some(PathBuf::from(model)),
                ))
            }
            _ => Err(UsageError(
                "check-cert: give one certificate file, optionally with --model MODEL.json".into(),
            )),
        },
        Some("audit") if args.len() == 1 => Ok(Command::Audit),
        Some("audit") => Err(UsageError(format!(
            "audit takes no arguments (got {})",
            quote(&args[1])
        ))),
        Some(other) => Err(UsageError(format!(
            "unknown command {} (commands: verify, prove, check-cert, generate, simulate, audit, help)",
            quote(other)
        ))),
    }
}

/// A number flag's exact value, its text within [`NumberLimits::INPUT`].
fn exact(flag: &str, s: &str) -> Result<Q, UsageError> {
    Q::parse_within(s, &NumberLimits::INPUT).map_err(|e| UsageError(format!("{flag}: {e}")))
}

/// A number flag as a double (exact text first, so "1e400" is refused, not infinite).
fn real(flag: &str, s: &str) -> Result<f64, UsageError> {
    Ok(exact(flag, s)?.to_f64())
}

/// A whole-number flag (`--max-failures`).
fn whole(flag: &str, s: &str) -> Result<usize, UsageError> {
    s.trim()
        .parse()
        .map_err(|_| UsageError(format!("{flag}: {} is not a whole number", quote(s))))
}

fn value<'a>(
    flag: &str,
    it: &mut impl Iterator<Item = &'a String>,
) -> Result<&'a String, UsageError> {
    it.next()
        .ok_or_else(|| UsageError(format!("{flag} needs a value")))
}

fn parse_verify(args: &[String]) -> Result<VerifyArgs, UsageError> {
    let mut positional = Vec::new();
    let mut v = VerifyArgs {
        source: Source::File(PathBuf::new()),
        max_failures: None,
        f_max: None,
        json: false,
        dot: None,
        allocations: false,
        kf_convention: KfConvention::Moving,
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--json" => v.json = true,
            "--kf-convention" => {
                v.kf_convention = match value(a, &mut it)?.as_str() {
                    "moving" => KfConvention::Moving,
                    "text" => KfConvention::Text,
                    other => {
                        let shown: String = other.chars().take(40).collect();
                        return Err(UsageError(format!(
                            "--kf-convention: '{shown}' is not 'moving' or 'text'"
                        )));
                    }
                };
            }
            "--allocations" => v.allocations = true,
            "--dot" => v.dot = Some(PathBuf::from(value(a, &mut it)?)),
            "--max-failures" => {
                let s = value(a, &mut it)?;
                v.max_failures = Some(whole(a, s)?);
            }
            "--f-max" => {
                let s = value(a, &mut it)?;
                let q = exact(a, s)?;
                if !q.is_positive() {
                    return Err(UsageError(format!("--f-max: must be positive (got {q})")));
                }
                v.f_max = Some(q);
            }
            flag if flag.starts_with("--") => {
                return Err(UsageError(format!(
                    "verify: unknown option {}",
                    quote(flag)
                )));
            }
            _ => positional.push(a.clone()),
        }
    }
    v.source = match positional.as_slice() {
        [file] => Source::File(PathBuf::from(file)),
        [frame, arrangement] => Source::Builtin {
            frame: frame.clone(),
            arrangement: arrangement.clone(),
        },
        [] => {
            return Err(UsageError(
                "verify: give a frame and an arrangement (e.g. octo NNPPNNPP) or a model file"
                    .into(),
            ));
        }
        more => {
            return Err(UsageError(format!(
                "verify: too many arguments ({})",
                quote(&more.join(" "))
            )));
        }
    };
    Ok(v)
}

/// "LO,HI" with LO ≤ HI, exact decimals or fractions.
fn parse_pair(flag: &str, s: &str) -> Result<(Q, Q), UsageError> {
    let bad = || UsageError(format!("{flag}: {} is not LO,HI", quote(s)));
    let (lo, hi) = s.split_once(',').ok_or_else(bad)?;
    let (lo, hi) = (exact(flag, lo.trim())?, exact(flag, hi.trim())?);
    if lo > hi {
        return Err(UsageError(format!(
            "{flag}: need LO <= HI (got {})",
            quote(s)
        )));
    }
    Ok((lo, hi))
}

/// "LO,HI" (closed) or "(LO,HI)" (open, LO < HI), degrees in (−180, 180).
fn parse_range(flag: &str, s: &str) -> Result<DegRange, UsageError> {
    let t = s.trim();
    let inner = t.strip_prefix('(').and_then(|x| x.strip_suffix(')'));
    let (lo, hi) = parse_pair(flag, inner.unwrap_or(t))?;
    let open = inner.is_some();
    if lo <= Q::from(-180) || hi >= Q::from(180) || (open && lo == hi) {
        return Err(UsageError(format!(
            "{flag}: need -180 < LO <= HI < 180, LO < HI when open (got {})",
            quote(s)
        )));
    }
    Ok((lo, open, hi, open))
}

fn parse_theta(s: &str) -> Result<(Q, Q), UsageError> {
    let bad = || UsageError(format!("--theta-deg: {} is not LO,HI in degrees", quote(s)));
    let (lo, hi) = s.split_once(',').ok_or_else(bad)?;
    let (lo, hi) = (
        exact("--theta-deg", lo.trim())?,
        exact("--theta-deg", hi.trim())?,
    );
    if lo > hi || lo <= Q::from(-180) || hi >= Q::from(180) {
        return Err(UsageError(format!(
            "--theta-deg: need -180 < LO <= HI < 180 (got {})",
            quote(s)
        )));
    }
    Ok((lo, hi))
}

fn parse_prove(args: &[String]) -> Result<ProveArgs, UsageError> {
    let mut positional = Vec::new();
    let mut p = ProveArgs {
        source: Source::File(PathBuf::new()),
        out: None,
        theta_deg: None,
        attitude_box: false,
        failures: false,
        max_failures: None,
        failures_psi: None,
        cruise_y: false,
        phi_deg: None,
        climb: None,
        compensated: false,
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--out" => p.out = Some(PathBuf::from(value(a, &mut it)?)),
            "--attitude-box" => p.attitude_box = true,
            "--failures" => p.failures = true,
            "--max-failures" => {
                let s = value(a, &mut it)?;
                (p.failures, p.max_failures) = (true, Some(whole(a, s)?));
            }
            "--theta-deg" => p.theta_deg = Some(parse_theta(value(a, &mut it)?)?),
            "--failures-psi" => {
                (p.failures, p.failures_psi) = (true, Some(parse_range(a, value(a, &mut it)?)?))
            }
            "--cruise-y" => p.cruise_y = true,
            "--phi-deg" => {
                (p.cruise_y, p.phi_deg) = (true, Some(parse_range(a, value(a, &mut it)?)?))
            }
            "--climb" => p.climb = Some(parse_pair(a, value(a, &mut it)?)?),
            "--compensated" => p.compensated = true,
            flag if flag.starts_with("--") => {
                return Err(UsageError(format!("prove: unknown option {}", quote(flag))));
            }
            _ => positional.push(a.clone()),
        }
    }
    p.source = match positional.as_slice() {
        [file] => Source::File(PathBuf::from(file)),
        [frame, arrangement] => Source::Builtin {
            frame: frame.clone(),
            arrangement: arrangement.clone(),
        },
        [] => {
            return Err(UsageError(
                "prove: give a model file or a frame and an arrangement".into(),
            ));
        }
        more => {
            return Err(UsageError(format!(
                "prove: too many arguments ({})",
                quote(&more.join(" "))
            )));
        }
    };
    Ok(p)
}

fn parse_generate(args: &[String]) -> Result<GenerateArgs, UsageError> {
    let (mut positional, mut scheme, mut out, mut condition, mut sample_time) =
        (Vec::new(), None, None, None, None);
    let (mut patterns, mut basis, mut pole, mut compensator, mut gamma) =
        (None, None, None, false, None);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--scheme" => {
                let s = value(a, &mut it)?;
                scheme = Some(
                    rotorproof_codegen::Scheme::parse(s)
                        .map_err(|e| UsageError(format!("--scheme: {e}")))?,
                );
            }
            "--out" => out = Some(PathBuf::from(value(a, &mut it)?)),
            "--condition" => condition = Some(value(a, &mut it)?.clone()),
            "--sample-time" => {
                let s = value(a, &mut it)?;
                let t = real(a, s)?;
                if t <= 0.0 {
                    return Err(UsageError(format!(
                        "--sample-time: must be positive (got {})",
                        quote(s)
                    )));
                }
                sample_time = Some(t);
            }
            "--patterns" => {
                let p = rotorproof_codegen::parse_patterns(value(a, &mut it)?)
                    .map_err(|e| UsageError(format!("--patterns: {e}")))?;
                patterns = Some(p);
            }
            "--basis" => basis = Some(parse_basis(value(a, &mut it)?)?),
            "--compensator" => compensator = true,
            "--gamma" => {
                let s = value(a, &mut it)?;
                let g = real(a, s)?;
                if g < 0.0 {
                    return Err(UsageError(format!(
                        "--gamma: {} is not a non-negative number",
                        quote(s)
                    )));
                }
                gamma = Some(g);
            }
            "--pole" => {
                let s = value(a, &mut it)?;
                let q = exact(a, s)?;
                if !q.is_positive() {
                    return Err(UsageError(format!(
                        "--pole: {} is not a positive exact number (e.g. 3 or 5/2)",
                        quote(s)
                    )));
                }
                pole = Some(q);
            }
            flag if flag.starts_with("--") => {
                return Err(UsageError(format!(
                    "generate: unknown option {}",
                    quote(flag)
                )));
            }
            _ => positional.push(a.clone()),
        }
    }
    let model = match positional.as_slice() {
        [file] => PathBuf::from(file),
        [] => return Err(UsageError("generate: give a model file".into())),
        more => {
            return Err(UsageError(format!(
                "generate: too many arguments ({})",
                quote(&more.join(" "))
            )));
        }
    };
    let scheme = scheme.ok_or_else(|| {
        UsageError("generate: --scheme is required (schemes: mrac, failure, distributed)".into())
    })?;
    let out = out.ok_or_else(|| UsageError("generate: --out DIR is required".into()))?;
    Ok(GenerateArgs {
        model,
        scheme,
        out,
        condition,
        sample_time,
        patterns,
        basis,
        pole,
        compensator,
        gamma,
    })
}

/// "1,2.5" → [1.0, 2.5]; each a positive finite rad/s (empty: no basis).
fn parse_basis(s: &str) -> Result<Vec<f64>, UsageError> {
    s.split(',')
        .map(str::trim)
        .filter(|t| !t.is_empty())
        .map(|t| {
            let w = real("--basis", t)?;
            if w > 0.0 {
                Ok(w)
            } else {
                Err(UsageError(format!(
                    "--basis: {} is not a positive frequency in rad/s",
                    quote(t)
                )))
            }
        })
        .collect()
}

fn parse_simulate(args: &[String]) -> Result<SimulateArgs, UsageError> {
    let (mut positional, mut out, mut horizon, mut allow) = (Vec::new(), None, None, false);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--out" => out = Some(PathBuf::from(value(a, &mut it)?)),
            "--allow-noncompensable" => allow = true,
            "--horizon" => {
                let s = value(a, &mut it)?;
                let t = real(a, s)?;
                if t <= 0.0 {
                    return Err(UsageError(format!(
                        "--horizon: must be positive (got {})",
                        quote(s)
                    )));
                }
                horizon = Some(t);
            }
            flag if flag.starts_with("--") => {
                return Err(UsageError(format!(
                    "simulate: unknown option {}",
                    quote(flag)
                )));
            }
            _ => positional.push(a.clone()),
        }
    }
    let (model, scenario) = match positional.as_slice() {
        [m, s] => (PathBuf::from(m), PathBuf::from(s)),
        [] | [_] => {
            return Err(UsageError(
                "simulate: give a model file and a scenario file".into(),
            ));
        }
        more => {
            return Err(UsageError(format!(
                "simulate: too many arguments ({})",
                quote(&more.join(" "))
            )));
        }
    };
    let out = out.ok_or_else(|| UsageError("simulate: --out DIR is required".into()))?;
    Ok(SimulateArgs {
        model,
        scenario,
        out,
        horizon,
        allow_noncompensable: allow,
    })
}

//! Command-line arguments → a [`Command`]; every mistake is a one-line [`UsageError`].

use rotorproof_field::{OrderedField, Q};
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

generate options:
  --condition NAME   the envelope condition to design at (default hover)
  --sample-time T    seconds (default 0.001; the filters are discretised exactly by ZOH at T)
  --patterns P       failure: the patterns to compensate, e.g. \"{},{1},{1,4}\" (default: every
                     compensable one); a non-compensable pattern is refused
  --basis W1,W2      failure-signal basis sin(W t), cos(W t) in the regressor (default 1 rad/s for
                     failure and distributed, none for mrac)
  --pole A           reference model W_m = diag(1/(s + A)^k) (exact, default 1)
  --compensator      mrac, distributed: design for G(s) W_c(s), W_c = diag(1/(s + 2)^2, 1, 1, 1) (7.11)
  --gamma G          the default adaptation gains (default 1)";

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
}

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
            [file, flag, model] | [flag, model, file] if flag == "--model" && !file.starts_with("--") => {
                Ok(Command::CheckCert(PathBuf::from(file), Some(PathBuf::from(model))))
            }
            _ => Err(UsageError("check-cert: give one certificate file, optionally with --model MODEL.json".into())),
        },
        Some("audit") if args.len() == 1 => Ok(Command::Audit),
        Some("audit") => Err(UsageError(format!("audit takes no arguments (got '{}')", args[1]))),
        Some(other) => Err(UsageError(format!("unknown command '{other}' (commands: verify, prove, check-cert, generate, simulate, audit, help)"))),
    }
}

fn value<'a>(flag: &str, it: &mut impl Iterator<Item = &'a String>) -> Result<&'a String, UsageError> {
    it.next().ok_or_else(|| UsageError(format!("{flag} needs a value")))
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
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--json" => v.json = true,
            "--allocations" => v.allocations = true,
            "--dot" => v.dot = Some(PathBuf::from(value(a, &mut it)?)),
            "--max-failures" => {
                let s = value(a, &mut it)?;
                let k = s.parse().map_err(|_| UsageError(format!("--max-failures: '{s}' is not a whole number")))?;
                v.max_failures = Some(k);
            }
            "--f-max" => {
                let s = value(a, &mut it)?;
                let q = Q::parse(s).map_err(|e| UsageError(format!("--f-max: {e}")))?;
                if !q.is_positive() {
                    return Err(UsageError(format!("--f-max: must be positive (got {q})")));
                }
                v.f_max = Some(q);
            }
            flag if flag.starts_with("--") => return Err(UsageError(format!("verify: unknown option '{flag}'"))),
            _ => positional.push(a.clone()),
        }
    }
    v.source = match positional.as_slice() {
        [file] => Source::File(PathBuf::from(file)),
        [frame, arrangement] => Source::Builtin { frame: frame.clone(), arrangement: arrangement.clone() },
        [] => return Err(UsageError("verify: give a frame and an arrangement (e.g. octo NNPPNNPP) or a model file".into())),
        more => return Err(UsageError(format!("verify: too many arguments ({})", more.join(" ")))),
    };
    Ok(v)
}

fn parse_theta(s: &str) -> Result<(Q, Q), UsageError> {
    let bad = || UsageError(format!("--theta-deg: '{s}' is not LO,HI in degrees"));
    let (lo, hi) = s.split_once(',').ok_or_else(bad)?;
    let lo = Q::parse(lo.trim()).map_err(|_| bad())?;
    let hi = Q::parse(hi.trim()).map_err(|_| bad())?;
    if lo > hi || lo <= Q::from(-180) || hi >= Q::from(180) {
        return Err(UsageError(format!("--theta-deg: need -180 < LO <= HI < 180 (got {s})")));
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
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--out" => p.out = Some(PathBuf::from(value(a, &mut it)?)),
            "--attitude-box" => p.attitude_box = true,
            "--failures" => p.failures = true,
            "--max-failures" => {
                let s = value(a, &mut it)?;
                let k = s.parse().map_err(|_| UsageError(format!("--max-failures: '{s}' is not a whole number")))?;
                (p.failures, p.max_failures) = (true, Some(k));
            }
            "--theta-deg" => p.theta_deg = Some(parse_theta(value(a, &mut it)?)?),
            flag if flag.starts_with("--") => return Err(UsageError(format!("prove: unknown option '{flag}'"))),
            _ => positional.push(a.clone()),
        }
    }
    p.source = match positional.as_slice() {
        [file] => Source::File(PathBuf::from(file)),
        [frame, arrangement] => Source::Builtin { frame: frame.clone(), arrangement: arrangement.clone() },
        [] => return Err(UsageError("prove: give a model file or a frame and an arrangement".into())),
        more => return Err(UsageError(format!("prove: too many arguments ({})", more.join(" ")))),
    };
    Ok(p)
}

fn parse_generate(args: &[String]) -> Result<GenerateArgs, UsageError> {
    let (mut positional, mut scheme, mut out, mut condition, mut sample_time) = (Vec::new(), None, None, None, None);
    let (mut patterns, mut basis, mut pole, mut compensator, mut gamma) = (None, None, None, false, None);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--scheme" => {
                let s = value(a, &mut it)?;
                scheme = Some(rotorproof_codegen::Scheme::parse(s).map_err(|e| UsageError(format!("--scheme: {e}")))?);
            }
            "--out" => out = Some(PathBuf::from(value(a, &mut it)?)),
            "--condition" => condition = Some(value(a, &mut it)?.clone()),
            "--sample-time" => {
                let s = value(a, &mut it)?;
                let t: f64 = s.parse().map_err(|_| UsageError(format!("--sample-time: '{s}' is not a number")))?;
                if !(t.is_finite() && t > 0.0) {
                    return Err(UsageError(format!("--sample-time: must be positive (got {s})")));
                }
                sample_time = Some(t);
            }
            "--patterns" => {
                let p = rotorproof_codegen::parse_patterns(value(a, &mut it)?).map_err(|e| UsageError(format!("--patterns: {e}")))?;
                patterns = Some(p);
            }
            "--basis" => basis = Some(parse_basis(value(a, &mut it)?)?),
            "--compensator" => compensator = true,
            "--gamma" => {
                let s = value(a, &mut it)?;
                let g = s.parse::<f64>().ok().filter(|g| g.is_finite() && *g >= 0.0);
                gamma = Some(g.ok_or_else(|| UsageError(format!("--gamma: '{s}' is not a non-negative number")))?);
            }
            "--pole" => {
                let s = value(a, &mut it)?;
                let q = Q::parse(s).ok().filter(|q| q.is_positive());
                pole = Some(q.ok_or_else(|| UsageError(format!("--pole: '{s}' is not a positive exact number (e.g. 3 or 5/2)")))?);
            }
            flag if flag.starts_with("--") => return Err(UsageError(format!("generate: unknown option '{flag}'"))),
            _ => positional.push(a.clone()),
        }
    }
    let model = match positional.as_slice() {
        [file] => PathBuf::from(file),
        [] => return Err(UsageError("generate: give a model file".into())),
        more => return Err(UsageError(format!("generate: too many arguments ({})", more.join(" ")))),
    };
    let scheme = scheme.ok_or_else(|| UsageError("generate: --scheme is required (schemes: mrac, failure, distributed)".into()))?;
    let out = out.ok_or_else(|| UsageError("generate: --out DIR is required".into()))?;
    Ok(GenerateArgs { model, scheme, out, condition, sample_time, patterns, basis, pole, compensator, gamma })
}

/// "1,2.5" → [1.0, 2.5]; each a positive finite rad/s (empty: no basis).
fn parse_basis(s: &str) -> Result<Vec<f64>, UsageError> {
    s.split(',').map(str::trim).filter(|t| !t.is_empty()).map(|t| {
        t.parse::<f64>().ok().filter(|w| w.is_finite() && *w > 0.0).ok_or_else(|| UsageError(format!("--basis: '{t}' is not a positive frequency in rad/s")))
    }).collect()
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
                let t: f64 = s.parse().map_err(|_| UsageError(format!("--horizon: '{s}' is not a number")))?;
                if !(t.is_finite() && t > 0.0) {
                    return Err(UsageError(format!("--horizon: must be positive (got {s})")));
                }
                horizon = Some(t);
            }
            flag if flag.starts_with("--") => return Err(UsageError(format!("simulate: unknown option '{flag}'"))),
            _ => positional.push(a.clone()),
        }
    }
    let (model, scenario) = match positional.as_slice() {
        [m, s] => (PathBuf::from(m), PathBuf::from(s)),
        [] | [_] => return Err(UsageError("simulate: give a model file and a scenario file".into())),
        more => return Err(UsageError(format!("simulate: too many arguments ({})", more.join(" ")))),
    };
    let out = out.ok_or_else(|| UsageError("simulate: --out DIR is required".into()))?;
    Ok(SimulateArgs { model, scenario, out, horizon, allow_noncompensable: allow })
}

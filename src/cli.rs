//! Command-line arguments → a [`Command`]; every mistake is a one-line [`UsageError`].

use rotorproof_field::{OrderedField, Q};
use std::fmt;
use std::path::PathBuf;

pub const USAGE: &str = "\
usage:
  rotorproof verify <FRAME> <ARRANGEMENT> [options]   built-in frame: quad, hexa, octo, dodeca
  rotorproof verify <MODEL.json> [options]            a model file (see models/)
  rotorproof audit                                    where the dissertation's matrices differ from the derivation
  rotorproof help

verify options:
  --max-failures K   analyse patterns of up to K failed rotors (default n - 4)
  --f-max F          per-rotor thrust limit in N, overriding the model's (exact decimal or fraction)
  --json             print one JSON object instead of tables
  --dot FILE         write the failure lattice as Graphviz DOT to FILE
  --allocations      also print the allocation matrix of every compensable pattern";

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
pub enum Command {
    Verify(VerifyArgs),
    Audit,
    Help,
}

pub fn parse(args: &[String]) -> Result<Command, UsageError> {
    match args.first().map(String::as_str) {
        None | Some("help" | "--help" | "-h") => Ok(Command::Help),
        Some("verify") => parse_verify(&args[1..]).map(Command::Verify),
        Some("audit") if args.len() == 1 => Ok(Command::Audit),
        Some("audit") => Err(UsageError(format!("audit takes no arguments (got '{}')", args[1]))),
        Some(other) => Err(UsageError(format!("unknown command '{other}' (commands: verify, audit, help)"))),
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

//! FRAME_CLASS 15 scripts: the writer of `export ardupilot` and a reader of
//! `MotorsMatrix:add_motor_raw(...)` scripts (ours, and ArduPilot's own
//! `AP_Scripting/examples/MotorMatrix_*.lua`).
//!
//! The reader does not execute Lua. It tokenizes the script and reads straight-line
//! statements: `local NAME = number` constants, ArduPilot's `add_motor` helper (checked
//! token by token to be `add_motor_raw(num, cos(rad(angle + 90)), cos(rad(angle)), yaw,
//! order)`), `MotorsMatrix:add_motor_raw(...)`, `add_motor(...)`, `MotorsMatrix:init(n)`
//! (alone or in `assert`) and `motors:set_frame_string("...")`. Arguments are evaluated
//! exactly: decimals, constants, + − × ÷, `math.cos`/`math.sin` of `math.rad` of a
//! multiple of 15°, `math.sqrt` of a rational whose root lies in Q(√2,√3). A motor added
//! inside a loop, a condition or another function, a dynamic matrix (`Motors_dynamic`,
//! FRAME_CLASS 17) or `set_throttle_factor` is refused by line; any other statement is
//! ignored and counted. Our writer adds `-- exact: roll=… pitch=…` where a float literal
//! is not the exact value; the reader uses those comments (after checking that they
//! agree with the literal to 1e-9), so our scripts read back exactly. Without them a
//! literal such as 0.7071067811865476 is read as the rational it spells, not √2/2.
//! Limits: a script of at most [`MAX_SCRIPT_BYTES`], at most [`MAX_MOTORS`] motors, 1000
//! local constants, expressions nested at most 16 deep; the work is linear in the script.

use crate::Error;
use rotorproof_field::trig::{cos_15, multiple_of_15, sin_15};
use rotorproof_field::{Field, NumberLimits, OrderedField, Q, Q23, quote, shorten};

/// The largest script the reader accepts.
pub const MAX_SCRIPT_BYTES: usize = 1 << 20;
/// ArduPilot's AP_MOTORS_MAX_NUM_MOTORS (32 in current code).
pub const MAX_MOTORS: usize = 32;
const MAX_DEPTH: usize = 16;
/// Local numeric constants a script may define (ArduPilot's examples use about 20).
const MAX_CONSTANTS: usize = 1000;

// ---------------------------------------------------------------------------------------
// Writer.

/// One rotor to export: position (m, x forward, y left, z up), spin, yaw magnitude, order.
#[derive(Clone, Debug, PartialEq)]
pub struct ExportRotor {
    pub x: Q23,
    pub y: Q23,
    /// Height (m); ArduPilot ignores it, the exact comment carries it when it is not 0.
    pub z: Q23,
    /// Counter-clockwise seen from above (yaw factor > 0).
    pub ccw: bool,
    /// |yaw factor| in (0, 1]: the rotor's c_m over the largest c_m.
    pub yaw: Q,
    pub testing_order: usize,
}

/// The exact scale s: the largest rotor distance when Q(√2,√3) holds its root, else the
/// largest |x| or |y|. Factors are position / s (ArduPilot normalises each axis anyway).
pub fn scale(rotors: &[ExportRotor]) -> (Q23, bool) {
    let r2 = rotors
        .iter()
        .map(|r| r.x.clone() * r.x.clone() + r.y.clone() * r.y.clone())
        .max()
        .unwrap_or_else(Q23::one);
    if let Some(r) = r2.to_q().and_then(|q| sqrt_q(&q)).filter(|r| !r.is_zero()) {
        return (r, true);
    }
    let m = rotors
        .iter()
        .flat_map(|r| [r.x.abs(), r.y.abs()])
        .max()
        .filter(|m| !m.is_zero())
        .unwrap_or_else(Q23::one);
    (m, false)
}

/// √q in Q(√2,√3) when it lies there: q = s²·m with m ∈ {1, 2, 3, 6}.
pub fn sqrt_q(q: &Q) -> Option<Q23> {
    if q.is_negative() {
        return None;
    }
    let root = |x: &Q| -> Option<Q> {
        let (n, d) = (x.numer(), x.denom());
        let (rn, rd) = (n.sqrt(), d.sqrt());
        (&rn * &rn == n && &rd * &rd == d).then(|| Q::new(rn, rd))
    };
    let basis = [Q23::one(), Q23::sqrt2(), Q23::sqrt3(), Q23::sqrt6()];
    for (m, b) in [1, 2, 3, 6].into_iter().zip(basis) {
        if let Some(s) = root(&(q.clone() / Q::from(m))) {
            return Some(b.scale(&s));
        }
    }
    None
}

/// A Lua number literal for an exact value (shortest f64 text that reads back to the
/// same double) and whether the literal is the exact value.
fn literal(v: &Q23) -> (String, bool) {
    let f = v.to_f64();
    let text = if f == 0.0 {
        "0".to_string()
    } else {
        format!("{f}")
    };
    let exact = v
        .to_q()
        .is_some_and(|q| Q::parse_within(&text, &NumberLimits::INPUT).is_ok_and(|l| l == q));
    (text, exact)
}

/// A Lua string literal (quotes, backslashes and control characters escaped).
fn lua_string(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars().take(120) {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 || c == '\u{7f}' => out.push(' '),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// (pitch, roll) in ArduPilot's axes for exact model-axis factors, when the model's x_B
/// is `deg` degrees clockwise of the nose: x' = x·cos A + y·sin A, y' = −x·sin A + y·cos A.
/// Floats: a rotation by 22.5° has no exact value in Q(√2,√3); these are the literals.
fn nose_axes(pitch: &Q23, roll: &Q23, deg: &Q) -> (f64, f64) {
    let a = deg.to_f64().to_radians();
    let (p, r) = (pitch.to_f64(), roll.to_f64());
    (p * a.cos() + r * a.sin(), -p * a.sin() + r * a.cos())
}

/// The shortest f64 text.
fn float_text(f: f64) -> String {
    if f == 0.0 || f.abs() < 1e-15 {
        "0".to_string()
    } else {
        format!("{f}")
    }
}

/// The script for FRAME_CLASS 15, in the style of AP_Scripting/examples/MotorMatrix_setup.lua.
/// `rotation`: the model's x_B is that many degrees clockwise of the nose (an OCTA/X import:
/// 22.5); the literals are then in ArduPilot's axes and the exact comments in the model's.
pub fn write_script(name: &str, rotors: &[ExportRotor], rotation: Option<&Q>) -> String {
    let (s, is_radius) = scale(rotors);
    let one_line = |t: &str| t.replace(['\n', '\r'], " ");
    let mut out = String::new();
    out.push_str(&format!(
        "-- Motor matrix for ArduPilot FRAME_CLASS 15 (scripting matrix): {}\n",
        one_line(&shorten(name))
    ));
    out.push_str(
        "-- written by rotorproof export ardupilot. Copy to APM/scripts/, set SCR_ENABLE 1 and\n",
    );
    out.push_str("-- FRAME_CLASS 15. add_motor_raw(motor, roll, pitch, yaw, testing_order): roll = y_left/s,\n");
    out.push_str("-- pitch = x_forward/s (AP_MotorsMatrix's add_motor: cos(angle + 90°), cos(angle) for an\n");
    out.push_str("-- angle clockwise from the nose), yaw +1 counter-clockwise, -1 clockwise.\n");
    out.push_str(&format!(
        "-- rotorproof-scale: {s} (m, {}): rotor j is at s·(pitch_j, roll_j)\n\n",
        if is_radius {
            "the largest rotor distance"
        } else {
            "the largest |x| or |y|"
        }
    ));
    if let Some(a) = rotation {
        let a = a.to_decimal_string();
        out.push_str(&format!(
            "-- rotorproof-rotation: {a} (the model's x_B is {a}° clockwise of the nose: the factors\n\
             -- are in ArduPilot's axes, nose forward; the exact comments in the model's axes)\n\n"
        ));
    }
    for (j, r) in rotors.iter().enumerate() {
        let roll = r.y.checked_div(&s).unwrap_or_else(Q23::zero);
        let pitch = r.x.checked_div(&s).unwrap_or_else(Q23::zero);
        let ((rl, re), (pl, pe)) = match rotation {
            None => (literal(&roll), literal(&pitch)),
            Some(a) => {
                let (p, r) = nose_axes(&pitch, &roll, a);
                ((float_text(r), false), (float_text(p), false))
            }
        };
        let yaw = Q23::from(if r.ccw { r.yaw.clone() } else { -r.yaw.clone() });
        let (yl, ye) = literal(&yaw);
        out.push_str(&format!(
            "MotorsMatrix:add_motor_raw({j}, {rl}, {pl}, {yl}, {})",
            r.testing_order
        ));
        let mut exact = Vec::new();
        if !re {
            exact.push(format!("roll={roll}"));
        }
        if !pe {
            exact.push(format!("pitch={pitch}"));
        }
        if !ye {
            exact.push(format!("yaw={yaw}"));
        }
        if !r.z.is_zero() {
            exact.push(format!("z={}", r.z));
        }
        if !exact.is_empty() {
            out.push_str(&format!(" -- exact: {}", exact.join(" ")));
        }
        out.push('\n');
    }
    out.push_str(&format!(
        "\nassert(MotorsMatrix:init({}), \"Failed to init MotorsMatrix\")\n\n",
        rotors.len()
    ));
    out.push_str(&format!(
        "motors:set_frame_string({})\n",
        lua_string(&one_line(name))
    ));
    out
}

// ---------------------------------------------------------------------------------------
// Reader.

/// One motor a script adds.
#[derive(Clone, Debug, PartialEq)]
pub struct ScriptMotor {
    /// ArduPilot's motor number + 1 (rotorproof's rotor number).
    pub number: usize,
    pub roll: Q23,
    pub pitch: Q23,
    pub yaw: Q23,
    /// Height (m) from the exact comment's `z=` (ArduPilot has none): 0 without it.
    pub z: Q23,
    pub testing_order: usize,
    /// The line of the call.
    pub line: usize,
    /// Every value exact: an exact comment, an exact literal or an exact expression.
    pub exact: bool,
}

/// What a script sets up.
#[derive(Clone, Debug, PartialEq)]
pub struct Script {
    /// By motor number.
    pub motors: Vec<ScriptMotor>,
    pub init: Option<usize>,
    pub frame_string: Option<String>,
    /// Our `-- rotorproof-scale:` line.
    pub scale: Option<Q23>,
    /// `add_motor` angles rotated to be exact (motor 1's angle, clockwise from the nose).
    pub rotation_deg: Option<Q>,
    /// Statements that set up no motor (counted, not read).
    pub ignored: usize,
    /// Literals read as the rationals they spell (no exact comment, not exact decimals).
    pub inexact: usize,
}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Name(String),
    Num(String),
    Str(String),
    Punct(&'static str),
}

#[derive(Clone, Debug)]
struct Token {
    tok: Tok,
    line: usize,
}

fn err(line: usize, what: impl std::fmt::Display) -> Error {
    Error(format!("line {line}: {what}"))
}

const PUNCT: [&str; 22] = [
    "...", "..", "==", "~=", "<=", ">=", "::", "+", "-", "*", "/", "%", "^", "#", "(", ")", "{",
    "}", "[", "]", ";", ":",
];
const PUNCT_MORE: [&str; 5] = [",", ".", "=", "<", ">"];

/// The long-bracket level at `s` ("[[" → 0, "[==[" → 2), if one opens there.
fn long_bracket(s: &str) -> Option<usize> {
    let rest = s.strip_prefix('[')?;
    let level = rest.chars().take_while(|&c| c == '=').count();
    rest[level..].starts_with('[').then_some(level)
}

/// The comments of a script: (line, text after `--`).
type Comments = Vec<(usize, String)>;

/// Tokens and the comments of each line (1-based line → comment text).
fn tokenize(text: &str) -> Result<(Vec<Token>, Comments), Error> {
    let mut toks = Vec::new();
    let mut comments = Vec::new();
    let mut line = 1;
    let mut i = 0;
    let b = text.as_bytes();
    while i < b.len() {
        let rest = &text[i..];
        let c = rest.chars().next().unwrap_or(' ');
        if c == '\n' {
            line += 1;
            i += 1;
            continue;
        }
        if c.is_whitespace() {
            i += c.len_utf8();
            continue;
        }
        let (len, lines) = if let Some(body) = rest.strip_prefix("--") {
            comment(body, line, &mut comments)?
        } else if let Some(level) = long_bracket(rest) {
            long_string(rest, level, line, &mut toks)?
        } else if c == '"' || c == '\'' {
            quoted(rest, c, line, &mut toks)?
        } else {
            (word(rest, c, line, &mut toks)?, 0)
        };
        i += len;
        line += lines;
    }
    Ok((toks, comments))
}

/// A comment (`body` follows its `--`): a long one skipped, a line one kept. The bytes it
/// spans from the `--` and the newlines inside it.
fn comment(body: &str, line: usize, comments: &mut Comments) -> Result<(usize, usize), Error> {
    if let Some(level) = long_bracket(body) {
        let close = format!("]{}]", "=".repeat(level));
        let start = level + 2;
        let Some(end) = body[start..].find(&close) else {
            return Err(err(line, "unterminated long comment"));
        };
        let lines = body[..start + end].matches('\n').count();
        Ok((2 + start + end + close.len(), lines))
    } else {
        let end = body.find('\n').unwrap_or(body.len());
        comments.push((line, body[..end].to_string()));
        Ok((2 + end, 0))
    }
}

/// A long string `[==[ … ]==]` at the start of `rest`: its bytes and newlines.
fn long_string(
    rest: &str,
    level: usize,
    line: usize,
    toks: &mut Vec<Token>,
) -> Result<(usize, usize), Error> {
    let close = format!("]{}]", "=".repeat(level));
    let start = level + 2;
    let Some(end) = rest[start..].find(&close) else {
        return Err(err(line, "unterminated long string"));
    };
    toks.push(Token {
        tok: Tok::Str(rest[start..start + end].to_string()),
        line,
    });
    let lines = rest[..start + end].matches('\n').count();
    Ok((start + end + close.len(), lines))
}

/// A string quoted by `q` at the start of `rest`: its bytes and escaped newlines.
fn quoted(
    rest: &str,
    q: char,
    line: usize,
    toks: &mut Vec<Token>,
) -> Result<(usize, usize), Error> {
    // Lazily: a script of many strings stays linear.
    let mut s = String::new();
    let mut chars = rest.char_indices().skip(1);
    let mut end = None;
    let mut lines = 0;
    while let Some((at, d)) = chars.next() {
        match d {
            '\n' => return Err(err(line, "unterminated string")),
            '\\' => match chars.next() {
                Some((_, e)) => {
                    if e == '\n' {
                        lines += 1;
                    }
                    s.push(e);
                }
                None => break,
            },
            d if d == q => {
                end = Some(at + 1);
                break;
            }
            d => s.push(d),
        }
    }
    let Some(end) = end else {
        return Err(err(line, "unterminated string"));
    };
    toks.push(Token {
        tok: Tok::Str(s),
        line,
    });
    Ok((end, lines))
}

/// A number, a name or a punctuation mark (`c` opens `rest`): its bytes.
fn word(rest: &str, c: char, line: usize, toks: &mut Vec<Token>) -> Result<usize, Error> {
    let (tok, len) = if c.is_ascii_digit()
        || (c == '.' && rest[1..].starts_with(|d: char| d.is_ascii_digit()))
    {
        let j = number_len(rest);
        (Tok::Num(rest[..j].to_string()), j)
    } else if c.is_ascii_alphabetic() || c == '_' {
        let j = rest
            .find(|d: char| !(d.is_ascii_alphanumeric() || d == '_'))
            .unwrap_or(rest.len());
        (Tok::Name(rest[..j].to_string()), j)
    } else if let Some(p) = PUNCT
        .iter()
        .chain(PUNCT_MORE.iter())
        .find(|p| rest.starts_with(**p))
    {
        (Tok::Punct(p), p.len())
    } else {
        return Err(err(
            line,
            format!("unexpected character {}", quote(&c.to_string())),
        ));
    };
    toks.push(Token { tok, line });
    Ok(len)
}

/// The length of the numeral opening `rest` (digits, letters, dots, an exponent's sign).
fn number_len(rest: &str) -> usize {
    let rb = rest.as_bytes();
    let mut j = 0;
    while j < rb.len() {
        let d = rb[j] as char;
        let exp_sign = (d == '-' || d == '+')
            && j > 0
            && matches!(rb[j - 1], b'e' | b'E')
            && !rest.starts_with("0x");
        if d.is_ascii_alphanumeric() || d == '.' || exp_sign {
            j += 1;
        } else {
            break;
        }
    }
    j
}

fn is_name(t: &Token, n: &str) -> bool {
    matches!(&t.tok, Tok::Name(s) if s == n)
}

fn is_punct(t: &Token, p: &str) -> bool {
    matches!(&t.tok, Tok::Punct(q) if *q == p)
}

fn text_of(t: &Token) -> String {
    match &t.tok {
        Tok::Name(s) | Tok::Num(s) => s.clone(),
        Tok::Str(s) => format!("\"{s}\""),
        Tok::Punct(p) => (*p).to_string(),
    }
}

/// Block openers and closers (for skipping blocks and finding `end`).
fn block_delta(t: &Token) -> i64 {
    match &t.tok {
        Tok::Name(s) => match s.as_str() {
            "function" | "do" | "then" | "repeat" => 1,
            "elseif" => -1,
            "end" | "until" => -1,
            _ => 0,
        },
        _ => 0,
    }
}

/// The index after the `end` that closes a block opened at or after `start`.
fn block_end(toks: &[Token], start: usize) -> Result<usize, Error> {
    let mut depth = 0i64;
    let mut opened = false;
    // `while … do` / `for … do`: the `do` opens; `if … then` likewise.
    for (k, t) in toks.iter().enumerate().skip(start) {
        let d = block_delta(t);
        depth += d;
        if d > 0 {
            opened = true;
        }
        if opened && depth == 0 {
            return Ok(k + 1);
        }
    }
    Err(err(toks[start].line, "block without its 'end'"))
}

/// The index after the balanced bracket group opening at `start`.
fn group_end(toks: &[Token], start: usize) -> Result<usize, Error> {
    let mut depth = 0i64;
    for (k, t) in toks.iter().enumerate().skip(start) {
        if is_punct(t, "(") || is_punct(t, "{") || is_punct(t, "[") {
            depth += 1;
        } else if is_punct(t, ")") || is_punct(t, "}") || is_punct(t, "]") {
            depth -= 1;
            if depth == 0 {
                return Ok(k + 1);
            }
        }
    }
    Err(err(toks[start].line, "unbalanced brackets"))
}

/// Splits the tokens of a call's argument list (between its parentheses) at top-level commas.
fn split_args(toks: &[Token]) -> Vec<&[Token]> {
    let mut out = Vec::new();
    let mut depth = 0i64;
    let mut start = 0;
    for (k, t) in toks.iter().enumerate() {
        if is_punct(t, "(") || is_punct(t, "{") || is_punct(t, "[") {
            depth += 1;
        } else if is_punct(t, ")") || is_punct(t, "}") || is_punct(t, "]") {
            depth -= 1;
        } else if depth == 0 && is_punct(t, ",") {
            out.push(&toks[start..k]);
            start = k + 1;
        }
    }
    if start < toks.len() || !out.is_empty() {
        out.push(&toks[start..]);
    }
    out
}

/// A value while evaluating: a number, or degrees inside `math.rad`.
#[derive(Clone, Debug)]
enum Val {
    Num(Q23),
    Deg(Q),
}

struct Eval<'a> {
    toks: &'a [Token],
    pos: usize,
    consts: &'a [(String, Q23)],
    depth: usize,
}

impl Eval<'_> {
    fn line(&self) -> usize {
        self.toks
            .get(self.pos.min(self.toks.len().saturating_sub(1)))
            .map_or(0, |t| t.line)
    }

    fn peek_punct(&self, p: &str) -> bool {
        self.toks.get(self.pos).is_some_and(|t| is_punct(t, p))
    }

    fn expect(&mut self, p: &str) -> Result<(), Error> {
        if self.peek_punct(p) {
            self.pos += 1;
            Ok(())
        } else {
            Err(err(self.line(), format!("expected '{p}'")))
        }
    }

    fn num(&self, v: Val) -> Result<Q23, Error> {
        match v {
            Val::Num(q) => Ok(q),
            Val::Deg(_) => Err(err(
                self.line(),
                "math.rad(...) used outside math.cos/math.sin",
            )),
        }
    }

    fn expr(&mut self) -> Result<Q23, Error> {
        let v = self.sum()?;
        self.num(v)
    }

    fn sum(&mut self) -> Result<Val, Error> {
        let mut acc = self.term()?;
        loop {
            let plus = self.peek_punct("+");
            if !plus && !self.peek_punct("-") {
                return Ok(acc);
            }
            self.pos += 1;
            let a = self.num(acc)?;
            let b = self.term()?;
            let b = self.num(b)?;
            acc = Val::Num(if plus { a + b } else { a - b });
        }
    }

    fn term(&mut self) -> Result<Val, Error> {
        let mut acc = self.unary()?;
        loop {
            let times = self.peek_punct("*");
            if !times && !self.peek_punct("/") {
                return Ok(acc);
            }
            self.pos += 1;
            let a = self.num(acc)?;
            let b = self.unary()?;
            let b = self.num(b)?;
            acc = Val::Num(if times {
                a * b
            } else {
                a.checked_div(&b)
                    .ok_or_else(|| err(self.line(), "division by zero"))?
            });
        }
    }

    fn unary(&mut self) -> Result<Val, Error> {
        if self.peek_punct("-") {
            self.pos += 1;
            self.depth += 1;
            if self.depth > MAX_DEPTH {
                return Err(err(self.line(), "expression nested too deeply"));
            }
            let v = self.unary()?;
            self.depth -= 1;
            return Ok(Val::Num(-self.num(v)?));
        }
        self.primary()
    }

    fn call_arg(&mut self) -> Result<Val, Error> {
        self.expect("(")?;
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(err(self.line(), "expression nested too deeply"));
        }
        let v = self.sum()?;
        self.depth -= 1;
        self.expect(")")?;
        Ok(v)
    }

    fn primary(&mut self) -> Result<Val, Error> {
        let Some(t) = self.toks.get(self.pos).cloned() else {
            return Err(err(self.line(), "missing value"));
        };
        self.pos += 1;
        match &t.tok {
            Tok::Num(s) => Q::parse_within(s, &NumberLimits::INPUT)
                .map(|q| Val::Num(Q23::from(q)))
                .map_err(|e| err(t.line, e)),
            Tok::Punct("(") => {
                self.pos -= 1;
                self.call_arg()
            }
            Tok::Name(n) if n == "math" => {
                self.expect(".")?;
                let f = match self.toks.get(self.pos).map(|t| &t.tok) {
                    Some(Tok::Name(f)) => f.clone(),
                    _ => return Err(err(t.line, "expected a math function")),
                };
                self.pos += 1;
                let v = self.call_arg()?;
                match (f.as_str(), v) {
                    ("rad", Val::Num(q)) => q
                        .to_q()
                        .map(Val::Deg)
                        .ok_or_else(|| err(t.line, "math.rad of an irrational number of degrees")),
                    ("cos" | "sin", Val::Deg(d)) => {
                        let k = multiple_of_15(&d).ok_or_else(|| {
                            err(
                                t.line,
                                format!(
                                    "math.{f} of {}°: only multiples of 15° are exact in Q(√2,√3)",
                                    d.to_decimal_string()
                                ),
                            )
                        })?;
                        Ok(Val::Num(if f == "cos" { cos_15(k) } else { sin_15(k) }))
                    }
                    ("sqrt", Val::Num(q)) => q
                        .to_q()
                        .and_then(|q| sqrt_q(&q))
                        .map(Val::Num)
                        .ok_or_else(|| {
                            err(
                                t.line,
                                "math.sqrt of a number whose root is not in Q(√2,√3)",
                            )
                        }),
                    (f, _) => Err(err(
                        t.line,
                        format!(
                            "math.{f}(...) is not read (only math.cos/math.sin of math.rad(degrees) and math.sqrt)"
                        ),
                    )),
                }
            }
            Tok::Name(n) => self
                .consts
                .iter()
                .rev()
                .find(|(c, _)| c == n)
                .map(|(_, v)| Val::Num(v.clone()))
                .ok_or_else(|| {
                    err(
                        t.line,
                        format!("{} is not a number or a local constant", quote(n)),
                    )
                }),
            _ => Err(err(t.line, format!("unexpected {}", quote(&text_of(&t))))),
        }
    }
}

fn eval(toks: &[Token], consts: &[(String, Q23)], line: usize) -> Result<Q23, Error> {
    if toks.is_empty() {
        return Err(err(line, "missing argument"));
    }
    let mut e = Eval {
        toks,
        pos: 0,
        consts,
        depth: 0,
    };
    let v = e.expr()?;
    if e.pos != toks.len() {
        return Err(err(
            toks[e.pos].line,
            format!("unexpected {}", quote(&text_of(&toks[e.pos]))),
        ));
    }
    Ok(v)
}

/// Whether the argument is one number literal (possibly negated) that is exact as written.
fn single_literal(toks: &[Token]) -> bool {
    match toks {
        [t] | [_, t] => {
            matches!(t.tok, Tok::Num(_)) && (toks.len() == 1 || is_punct(&toks[0], "-"))
        }
        _ => false,
    }
}

/// A rational with at most 6 digits after the decimal point: taken as meant exactly.
fn short_decimal(v: &Q23) -> bool {
    v.to_q().is_some_and(|q| {
        let d = q.to_decimal_string();
        !d.contains('/') && d.split_once('.').is_none_or(|(_, f)| f.len() <= 6)
    })
}

/// A small whole number (motor number, testing order, init count).
fn whole(v: &Q23, line: usize, what: &str) -> Result<usize, Error> {
    v.to_q()
        .filter(Q::is_integer)
        .and_then(|q| usize::try_from(q.floor()).ok())
        .filter(|&k| k <= 1000)
        .ok_or_else(|| {
            err(
                line,
                format!("{what} must be a whole number 0..=1000 (got {v})"),
            )
        })
}

/// The exact comment of a line: `exact: roll=… pitch=… yaw=…`.
fn exact_comment(comments: &[(usize, String)], line: usize) -> Result<Vec<(String, Q23)>, Error> {
    let Some((_, c)) = comments.iter().find(|(l, _)| *l == line) else {
        return Ok(Vec::new());
    };
    let Some(rest) = c.trim().strip_prefix("exact:") else {
        return Ok(Vec::new());
    };
    // A value may itself hold spaces ("roll=-√2/4 + √6/4"): a word with '=' starts a pair,
    // the words after it continue its value.
    let mut pairs: Vec<(String, String)> = Vec::new();
    for word in rest.split_whitespace() {
        match (word.split_once('='), pairs.last_mut()) {
            (Some((k, v)), _) => pairs.push((k.to_string(), v.to_string())),
            (None, Some((_, v))) => {
                v.push(' ');
                v.push_str(word);
            }
            (None, None) => {
                return Err(err(
                    line,
                    format!("exact comment: {} is not key=value", quote(word)),
                ));
            }
        }
    }
    pairs
        .into_iter()
        .map(|(k, v)| {
            if !["roll", "pitch", "yaw", "z"].contains(&k.as_str()) {
                return Err(err(
                    line,
                    format!("exact comment: unknown key {}", quote(&k)),
                ));
            }
            let q = Q23::parse_within(&v, &NumberLimits::INPUT)
                .map_err(|e| err(line, format!("exact comment {k}: {e}")))?;
            Ok((k, q))
        })
        .collect()
}

/// `|a − b| ≤ 1e-9·max(1, |b|)`, decided exactly.
fn close(a: &Q23, b: &Q23) -> bool {
    let tol = Q23::from(Q::new(1, 1_000_000_000));
    let big = if b.abs() > Q23::one() {
        b.abs()
    } else {
        Q23::one()
    };
    (a.clone() - b.clone()).abs() <= tol * big
}

/// The canonical body of ArduPilot's add_motor helper, with its parameters substituted.
fn helper_body(p: &[String]) -> Vec<String> {
    let text = format!(
        "MotorsMatrix : add_motor_raw ( {0} , math . cos ( math . rad ( {1} + 90 ) ) , math . cos ( math . rad ( {1} ) ) , {2} , {3} )",
        p[0], p[1], p[2], p[3]
    );
    text.split(' ').map(str::to_string).collect()
}

fn mentions_motors(toks: &[Token]) -> bool {
    toks.iter().any(|t| {
        [
            "MotorsMatrix",
            "Motors_dynamic",
            "add_motor_raw",
            "add_motor",
        ]
        .iter()
        .any(|n| is_name(t, n))
    })
}

/// The end of an expression statement starting at `k` (a name with suffixes:
/// `.name`, `:name(args)`, `(args)`, `[k]`, `"str"`, `{...}`), and of an assignment.
fn statement_end(toks: &[Token], k: usize) -> Result<usize, Error> {
    let mut p = k + 1;
    loop {
        match toks.get(p) {
            Some(t) if is_punct(t, ".") || is_punct(t, ":") => p += 2,
            Some(t) if is_punct(t, "(") || is_punct(t, "[") || is_punct(t, "{") => {
                p = group_end(toks, p)?
            }
            Some(Token {
                tok: Tok::Str(_), ..
            }) => p += 1,
            Some(t) if is_punct(t, "=") || is_punct(t, ",") => {
                // An assignment: the right side runs to the first name that cannot continue
                // an expression (one after an operand); a `function … end` inside is skipped
                // whole, so the motors of a function value are never read as top-level calls.
                p += 1;
                while let Some(t) = toks.get(p) {
                    if is_name(t, "function") {
                        p = block_end(toks, p)?;
                        continue;
                    }
                    let keyword = ["and", "or", "not", "nil", "true", "false"]
                        .iter()
                        .any(|w| is_name(t, w));
                    if matches!(t.tok, Tok::Name(_)) && !keyword && !is_prev_operator(toks, p) {
                        break;
                    }
                    if is_punct(t, "(") || is_punct(t, "{") || is_punct(t, "[") {
                        p = group_end(toks, p)?;
                    } else {
                        p += 1;
                    }
                }
                return Ok(p);
            }
            _ => return Ok(p.min(toks.len())),
        }
    }
}

fn is_prev_operator(toks: &[Token], p: usize) -> bool {
    const OPS: [&str; 21] = [
        "+", "-", "*", "/", "%", "^", "#", "..", "=", ",", "(", "{", "[", "==", "~=", "<", ">",
        "<=", ">=", ".", ":",
    ];
    let Some(prev) = p.checked_sub(1).map(|q| &toks[q]) else {
        return false;
    };
    matches!(&prev.tok, Tok::Punct(q) if OPS.contains(q))
        || ["and", "or", "not"].iter().any(|w| is_name(prev, w))
}

struct Call {
    line: usize,
    number: Q23,
    roll: Q23,
    pitch: Q23,
    yaw: Q23,
    order: Q23,
    z: Q23,
    /// `add_motor(…)`: the angle (clockwise from the nose), factors still to compute.
    angle: Option<Q>,
    exact: bool,
}

/// Reads a FRAME_CLASS 15 script.
pub fn read_script(text: &str) -> Result<Script, Error> {
    if text.len() > MAX_SCRIPT_BYTES {
        return Err(Error(format!(
            "the script has {} bytes; the limit is {MAX_SCRIPT_BYTES}",
            text.len()
        )));
    }
    let (toks, comments) = tokenize(text)?;
    let (scale, rotation) = annotations(&comments)?;
    let mut r = ScriptReader {
        toks: &toks,
        comments: &comments,
        rotation: rotation.clone(),
        consts: Vec::new(),
        helper: None,
        calls: Vec::new(),
        init: None,
        frame_string: None,
        ignored: 0,
        inexact: 0,
    };
    let mut k = 0;
    while k < toks.len() {
        k = r.statement_at(k)?;
    }
    let mut script = finish(r.calls, r.init, r.frame_string, scale, r.ignored, r.inexact)?;
    if let Some(a) = rotation {
        if script.rotation_deg.is_some() {
            return Err(Error(
                "a rotorproof-rotation line and add_motor angles that need a rotation: only one"
                    .into(),
            ));
        }
        script.rotation_deg = Some(a);
    }
    Ok(script)
}

/// The `-- rotorproof-scale:` and `-- rotorproof-rotation:` lines (the last of each).
fn annotations(comments: &Comments) -> Result<(Option<Q23>, Option<Q>), Error> {
    let mut scale = None;
    let mut rotation: Option<Q> = None;
    for (line, c) in comments {
        if let Some(s) = c.trim().strip_prefix("rotorproof-rotation:") {
            let s = s.split_whitespace().next().unwrap_or("");
            let q = Q::parse_within(s, &NumberLimits::INPUT)
                .map_err(|e| err(*line, format!("rotorproof-rotation: {e}")))?;
            rotation = Some(q);
        }
        if let Some(s) = c.trim().strip_prefix("rotorproof-scale:") {
            let s = s.split_whitespace().next().unwrap_or("");
            let q = Q23::parse_within(s, &NumberLimits::INPUT)
                .map_err(|e| err(*line, format!("rotorproof-scale: {e}")))?;
            if !q.is_positive() {
                return Err(err(*line, "rotorproof-scale must be positive"));
            }
            scale = Some(q);
        }
    }
    Ok((scale, rotation))
}

/// The arguments of the call whose `(` is at `open`, which must end the statement `s`.
fn call_args(s: &[Token], open: usize) -> Result<Vec<Vec<Token>>, Error> {
    let close = group_end(s, open)?;
    if close != s.len() {
        return Err(err(
            s[close.min(s.len() - 1)].line,
            "unexpected text after the call",
        ));
    }
    Ok(split_args(&s[open + 1..close - 1])
        .into_iter()
        .map(<[Token]>::to_vec)
        .collect())
}

/// `obj:m(` opens `s`.
fn is_method(s: &[Token], obj: &str, m: &str) -> bool {
    s.len() >= 4
        && is_name(&s[0], obj)
        && is_punct(&s[1], ":")
        && is_name(&s[2], m)
        && is_punct(&s[3], "(")
}

/// A script read statement by statement: what the statements so far set up.
struct ScriptReader<'a> {
    toks: &'a [Token],
    comments: &'a Comments,
    /// The `rotorproof-rotation:` line's angle.
    rotation: Option<Q>,
    consts: Vec<(String, Q23)>,
    /// The parameters of ArduPilot's `add_motor` helper, once defined.
    helper: Option<Vec<String>>,
    calls: Vec<Call>,
    init: Option<usize>,
    frame_string: Option<String>,
    ignored: usize,
    inexact: usize,
}

impl ScriptReader<'_> {
    /// Reads the statement at token `k`; the index after it.
    fn statement_at(&mut self, k: usize) -> Result<usize, Error> {
        let t = &self.toks[k];
        let line = t.line;
        let name = match &t.tok {
            Tok::Name(n) => n.as_str(),
            Tok::Punct(";") => return Ok(k + 1),
            _ => return Err(err(line, format!("unexpected {}", quote(&text_of(t))))),
        };
        // local function NAME(params) … end / function NAME(…) … end
        let func_at = if name == "function" {
            Some(k)
        } else if name == "local" && self.toks.get(k + 1).is_some_and(|t| is_name(t, "function")) {
            Some(k + 1)
        } else {
            None
        };
        if let Some(f) = func_at {
            return self.function(f, line);
        }
        if ["if", "for", "while", "repeat", "do"].contains(&name) {
            let end = block_end(self.toks, k)?;
            if mentions_motors(&self.toks[k..end]) {
                return Err(err(
                    line,
                    format!(
                        "motors set up inside '{name}': rotorproof reads straight-line scripts only"
                    ),
                ));
            }
            self.ignored += 1;
            return Ok(end);
        }
        if name == "return" {
            self.ignored += 1;
            return Ok(self.toks.len());
        }
        if name == "local" {
            return self.local(k, line);
        }
        let end = statement_end(self.toks, k)?;
        self.call(&self.toks[k..end], line)?;
        Ok(end.max(k + 1))
    }

    /// A function definition at `f`: ArduPilot's `add_motor` helper, or one that sets up no
    /// motor (ignored).
    fn function(&mut self, f: usize, line: usize) -> Result<usize, Error> {
        let toks = self.toks;
        let end = block_end(toks, f)?;
        let fname = toks.get(f + 1).map(text_of).unwrap_or_default();
        let open = (f + 2..end)
            .find(|&p| is_punct(&toks[p], "("))
            .unwrap_or(end);
        let close = (open..end)
            .find(|&p| is_punct(&toks[p], ")"))
            .unwrap_or(end);
        let params: Vec<String> = toks[open.min(end)..close]
            .iter()
            .filter(|t| matches!(t.tok, Tok::Name(_)))
            .map(text_of)
            .collect();
        let body: Vec<String> = toks[(close + 1).min(end)..end.saturating_sub(1)]
            .iter()
            .map(text_of)
            .collect();
        if fname == "add_motor" {
            if params.len() != 4 || body != helper_body(&params) {
                return Err(err(
                    line,
                    "function add_motor is not AP_MotorsMatrix's add_motor helper \
                     (add_motor_raw(num, cos(rad(angle + 90)), cos(rad(angle)), yaw, order)); \
                     rotorproof does not execute other functions",
                ));
            }
            self.helper = Some(params);
        } else if mentions_motors(&toks[f..end]) {
            return Err(err(
                line,
                format!(
                    "function {} sets up motors: rotorproof reads straight-line scripts only",
                    quote(&fname)
                ),
            ));
        } else {
            self.ignored += 1;
        }
        Ok(end)
    }

    /// `local NAME = NUMBER-EXPRESSION` (a constant), or another local (ignored).
    fn local(&mut self, k: usize, line: usize) -> Result<usize, Error> {
        let end = statement_end(self.toks, k + 1)?;
        let stmt = &self.toks[k..end];
        if mentions_motors(stmt) {
            return Err(err(
                line,
                "motors set up in a local assignment are not read",
            ));
        }
        if let [
            _,
            Token {
                tok: Tok::Name(c), ..
            },
            eq,
            value @ ..,
        ] = stmt
            && is_punct(eq, "=")
            && let Ok(v) = eval(value, &self.consts, line)
        {
            if self.consts.len() >= MAX_CONSTANTS {
                return Err(err(
                    line,
                    format!("more than {MAX_CONSTANTS} local constants"),
                ));
            }
            self.consts.push((c.clone(), v));
        } else {
            self.ignored += 1;
        }
        Ok(end)
    }

    /// A call statement: a motor, `init`, the frame string, or one that sets up no motor.
    fn call(&mut self, stmt: &[Token], line: usize) -> Result<(), Error> {
        if is_method(stmt, "MotorsMatrix", "add_motor_raw") {
            self.add_motor_raw(stmt, line)
        } else if stmt.len() >= 2 && is_name(&stmt[0], "add_motor") && is_punct(&stmt[1], "(") {
            self.add_motor(stmt, line)
        } else if is_method(stmt, "MotorsMatrix", "init") {
            self.init(stmt, line)
        } else if stmt.len() >= 6
            && is_name(&stmt[0], "assert")
            && is_punct(&stmt[1], "(")
            && is_method(&stmt[2..], "MotorsMatrix", "init")
        {
            let close = group_end(stmt, 5)?;
            self.init(&stmt[2..close], line)
        } else if is_method(stmt, "motors", "set_frame_string") {
            let args = call_args(stmt, 3)?;
            match args.as_slice() {
                [a] if matches!(
                    a.as_slice(),
                    [Token {
                        tok: Tok::Str(_),
                        ..
                    }]
                ) =>
                {
                    if let Tok::Str(s) = &a[0].tok {
                        self.frame_string = Some(shorten(s));
                    }
                }
                _ => self.ignored += 1,
            }
            Ok(())
        } else if is_method(stmt, "MotorsMatrix", "set_throttle_factor") {
            Err(err(
                line,
                "set_throttle_factor is not read: rotorproof's motors have one thrust scale",
            ))
        } else if mentions_motors(stmt) {
            Err(unread(stmt, line))
        } else {
            self.ignored += 1;
            Ok(())
        }
    }

    /// `MotorsMatrix:init(N)`, its `(` at 3.
    fn init(&mut self, stmt: &[Token], line: usize) -> Result<(), Error> {
        let args = call_args(stmt, 3)?;
        self.init = Some(whole(
            &eval(args.first().map_or(&[][..], |a| a), &self.consts, line)?,
            line,
            "init",
        )?);
        Ok(())
    }

    /// `add_motor(motor, angle, yaw, testing_order)`, through ArduPilot's helper.
    fn add_motor(&mut self, stmt: &[Token], line: usize) -> Result<(), Error> {
        if self.helper.is_none() {
            return Err(err(
                line,
                "add_motor(...) without ArduPilot's add_motor helper defined before it",
            ));
        }
        let args = call_args(stmt, 1)?;
        if args.len() != 4 {
            return Err(err(
                line,
                format!(
                    "add_motor takes 4 arguments (motor, angle, yaw, testing_order), got {}",
                    args.len()
                ),
            ));
        }
        let ev = |i: usize| eval(&args[i], &self.consts, line);
        if self.calls.len() >= MAX_MOTORS {
            return Err(err(line, format!("more than {MAX_MOTORS} motors")));
        }
        let angle = ev(1)?
            .to_q()
            .ok_or_else(|| err(line, "the angle must be a rational number of degrees"))?;
        let call = Call {
            line,
            number: ev(0)?,
            roll: Q23::zero(),
            pitch: Q23::zero(),
            yaw: ev(2)?,
            order: ev(3)?,
            z: Q23::zero(),
            angle: Some(angle),
            exact: true,
        };
        self.calls.push(call);
        Ok(())
    }

    /// `MotorsMatrix:add_motor_raw(motor, roll, pitch, yaw, testing_order[, 1])`, its
    /// factors made exact by the line's exact comment where there is one.
    fn add_motor_raw(&mut self, stmt: &[Token], line: usize) -> Result<(), Error> {
        let args = call_args(stmt, 3)?;
        if !(5..=6).contains(&args.len()) {
            return Err(err(
                line,
                format!(
                    "add_motor_raw takes 5 arguments (motor, roll, pitch, yaw, testing_order), got {}",
                    args.len()
                ),
            ));
        }
        if args.len() == 6 {
            let f = eval(&args[5], &self.consts, line)?;
            if f != Q23::one() {
                return Err(err(line, "a throttle factor other than 1 is not read"));
            }
        }
        let ev = |i: usize| eval(&args[i], &self.consts, line);
        let last_line = stmt.last().map_or(line, |t| t.line);
        let comment = exact_comment(self.comments, last_line)?;
        let mut vals = [ev(1)?, ev(2)?, ev(3)?];
        if let Some(a) = &self.rotation {
            unrotate(&mut vals, &comment, a, last_line)?;
        }
        let rotated = self.rotation.is_some();
        let inexact = exact_factors(&mut vals, &args, &comment, rotated, last_line)?;
        self.inexact += inexact;
        if self.calls.len() >= MAX_MOTORS {
            return Err(err(line, format!("more than {MAX_MOTORS} motors")));
        }
        let [roll, pitch, yaw] = vals;
        let z = comment
            .iter()
            .find(|(k, _)| k == "z")
            .map_or_else(Q23::zero, |(_, z)| z.clone());
        let call = Call {
            line,
            number: ev(0)?,
            roll,
            pitch,
            yaw,
            order: ev(4)?,
            z,
            angle: None,
            exact: inexact == 0,
        };
        self.calls.push(call);
        Ok(())
    }
}

/// Replaces each factor by its exact comment (which it must match; roll and pitch are
/// already the comment's when `rotated`); the number of long literals without one.
fn exact_factors(
    vals: &mut [Q23; 3],
    args: &[Vec<Token>],
    comment: &[(String, Q23)],
    rotated: bool,
    last_line: usize,
) -> Result<usize, Error> {
    let mut inexact = 0;
    for (i, key) in ["roll", "pitch", "yaw"].into_iter().enumerate() {
        if rotated && i < 2 {
            continue;
        }
        if let Some((_, q)) = comment.iter().find(|(k, _)| k == key) {
            if !close(&vals[i], q) {
                return Err(err(
                    last_line,
                    format!(
                        "the exact comment says {key}={q} but the argument is {}",
                        shorten(&vals[i].to_string())
                    ),
                ));
            }
            vals[i] = q.clone();
        } else if single_literal(&args[i + 1]) && !short_decimal(&vals[i]) {
            // A long literal (0.7071067811865476) is most likely a rounded irrational.
            inexact += 1;
        }
    }
    Ok(inexact)
}

/// Roll and pitch from the exact comment (model axes), which the factors must be turned
/// by the rotation `a`, to float precision.
fn unrotate(
    vals: &mut [Q23; 3],
    comment: &[(String, Q23)],
    a: &Q,
    last_line: usize,
) -> Result<(), Error> {
    let find = |key: &str| {
        comment
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.clone())
    };
    let (Some(r), Some(p)) = (find("roll"), find("pitch")) else {
        return Err(err(
            last_line,
            "a script with a rotorproof-rotation line needs exact roll= and pitch= comments",
        ));
    };
    // The literals are the exact values turned by the rotation, to float precision.
    let (wp, wr) = nose_axes(&p, &r, a);
    if (vals[0].to_f64() - wr).abs() > 1e-9 || (vals[1].to_f64() - wp).abs() > 1e-9 {
        return Err(err(
            last_line,
            format!(
                "the exact comment (model axes, turned by {}°) does not match the factors",
                a.to_decimal_string()
            ),
        ));
    }
    vals[0] = r;
    vals[1] = p;
    Ok(())
}

/// A statement that mentions the motors in a way the reader does not read.
fn unread(stmt: &[Token], line: usize) -> Error {
    let what = stmt
        .iter()
        .take(8)
        .map(text_of)
        .collect::<Vec<_>>()
        .join("");
    let dynamic = stmt.iter().any(|t| is_name(t, "Motors_dynamic"));
    err(
        line,
        if dynamic {
            "Motors_dynamic is FRAME_CLASS 17 (a dynamic matrix): only MotorsMatrix:add_motor_raw scripts are read".to_string()
        } else {
            format!("{} is not a statement rotorproof reads", quote(&what))
        },
    )
}

fn finish(
    mut calls: Vec<Call>,
    init: Option<usize>,
    frame_string: Option<String>,
    scale: Option<Q23>,
    ignored: usize,
    inexact: usize,
) -> Result<Script, Error> {
    if calls.is_empty() {
        return Err(Error(
            "the script adds no motor (no MotorsMatrix:add_motor_raw or add_motor call)".into(),
        ));
    }
    if calls.len() > MAX_MOTORS {
        return Err(err(
            calls[MAX_MOTORS].line,
            format!("more than {MAX_MOTORS} motors"),
        ));
    }
    let rotation_deg = angle_factors(&mut calls)?;
    let mut motors: Vec<ScriptMotor> = Vec::new();
    for c in &calls {
        let m = motor(c, &motors)?;
        motors.push(m);
    }
    motors.sort_by_key(|m| m.number);
    if let Some(gap) = (1..=motors.len()).find(|&k| motors[k - 1].number != k) {
        return Err(Error(format!(
            "motor numbers must be 0..{} without gaps (motor {} is missing)",
            motors.len() - 1,
            gap - 1
        )));
    }
    if let Some(n) = init
        && n != motors.len()
    {
        return Err(Error(format!(
            "MotorsMatrix:init({n}) but the script adds {} motors",
            motors.len()
        )));
    }
    testing_orders(&motors)?;
    Ok(Script {
        motors,
        init,
        frame_string,
        scale,
        rotation_deg,
        ignored,
        inexact,
    })
}

/// The factors of the `add_motor` calls from their angles: exact as they are, or after
/// rotating by the first motor's angle (returned).
fn angle_factors(calls: &mut [Call]) -> Result<Option<Q>, Error> {
    let angles: Vec<Q> = calls.iter().filter_map(|c| c.angle.clone()).collect();
    if angles.is_empty() {
        return Ok(None);
    }
    let mut rotation_deg = None;
    let exact = |a: &Q| multiple_of_15(a).is_some();
    if !angles.iter().all(exact) {
        let first = calls
            .iter()
            .filter(|c| c.angle.is_some())
            .min_by(|a, b| a.number.cmp(&b.number))
            .and_then(|c| c.angle.clone())
            .unwrap_or_else(|| Q::from(0));
        if angles.len() != calls.len()
            || !angles.iter().all(|a| exact(&(a.clone() - first.clone())))
        {
            return Err(Error(format!(
                "add_motor angles that are not multiples of 15° (and do not all differ by multiples of 15° from motor {}'s) are not exact in Q(√2,√3)",
                1
            )));
        }
        rotation_deg = Some(first);
    }
    for c in calls.iter_mut() {
        if let Some(a) = &c.angle {
            let a = a.clone() - rotation_deg.clone().unwrap_or_else(|| Q::from(0));
            let k = multiple_of_15(&a).unwrap_or(0);
            // roll = cos(a + 90°) = −sin a, pitch = cos a
            c.roll = -sin_15(k);
            c.pitch = cos_15(k);
        }
    }
    Ok(rotation_deg)
}

/// The motor of call `c`, numbered from 1, not one of `motors` already read.
fn motor(c: &Call, motors: &[ScriptMotor]) -> Result<ScriptMotor, Error> {
    let number = whole(&c.number, c.line, "the motor number")?;
    if number >= MAX_MOTORS {
        return Err(err(
            c.line,
            format!("motor number {number} is not in 0..{MAX_MOTORS}"),
        ));
    }
    if let Some(m) = motors.iter().find(|m| m.number == number + 1) {
        return Err(err(
            c.line,
            format!("motor {number} is added twice (also line {})", m.line),
        ));
    }
    if c.yaw.is_zero() {
        return Err(err(
            c.line,
            "yaw factor 0: rotorproof's rotors all produce drag torque (c_m > 0)",
        ));
    }
    Ok(ScriptMotor {
        number: number + 1,
        roll: c.roll.clone(),
        pitch: c.pitch.clone(),
        yaw: c.yaw.clone(),
        z: c.z.clone(),
        testing_order: whole(&c.order, c.line, "the testing order")?,
        line: c.line,
        exact: c.exact,
    })
}

/// The testing orders are 1..=n, each once.
fn testing_orders(motors: &[ScriptMotor]) -> Result<(), Error> {
    let mut orders: Vec<usize> = motors.iter().map(|m| m.testing_order).collect();
    orders.sort_unstable();
    if orders == (1..=motors.len()).collect::<Vec<_>>() {
        return Ok(());
    }
    let m = motors.iter().find(|m| {
        m.testing_order == 0
            || m.testing_order > motors.len()
            || motors
                .iter()
                .filter(|o| o.testing_order == m.testing_order)
                .count()
                > 1
    });
    Err(match m {
        Some(m) => err(
            m.line,
            format!(
                "testing order {} of motor {}: the testing orders must be 1..={} each once",
                m.testing_order,
                m.number - 1,
                motors.len()
            ),
        ),
        None => Error("the testing orders must be a permutation".into()),
    })
}

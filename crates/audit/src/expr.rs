//! A small exact expression language for transcribed symbolic claims:
//! numbers (decimals or fractions), symbols, + − * / ^ (integer exponent) and
//! parentheses, e.g. `-g*C_psi/J_x` or `-T_theta*(s+1)^4`. Symbols are
//! resolved by the caller, so a misspelt one is an error, never a new variable.

use rotorproof_field::{Field, Q};
use rotorproof_multipoly::RatFunc;

/// Parses `text`; `symbol` maps each identifier to its value.
pub fn parse_expr(text: &str, symbol: &dyn Fn(&str) -> Option<RatFunc>) -> Result<RatFunc, String> {
    let tokens = tokenize(text)?;
    let mut p = Parser {
        tokens,
        pos: 0,
        symbol,
        text,
    };
    let value = p.sum()?;
    match p.tokens.get(p.pos) {
        None => Ok(value),
        Some(t) => Err(format!("'{text}': unexpected '{}'", t.show())),
    }
}

#[derive(Clone, Debug, PartialEq)]
enum Token {
    Number(String),
    Ident(String),
    Op(char),
}

impl Token {
    fn show(&self) -> String {
        match self {
            Token::Number(s) | Token::Ident(s) => s.clone(),
            Token::Op(c) => c.to_string(),
        }
    }
}

fn tokenize(text: &str) -> Result<Vec<Token>, String> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let start = i;
        if c.is_whitespace() {
            i += 1;
        } else if c.is_ascii_digit() || c == '.' {
            while i < chars.len() && (chars[i].is_ascii_digit() || chars[i] == '.') {
                i += 1;
            }
            out.push(Token::Number(chars[start..i].iter().collect()));
        } else if c.is_alphabetic() || c == '_' {
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            out.push(Token::Ident(chars[start..i].iter().collect()));
        } else if "+-*/^()".contains(c) {
            out.push(Token::Op(c));
            i += 1;
        } else {
            return Err(format!("'{text}': unexpected character '{c}'"));
        }
    }
    Ok(out)
}

struct Parser<'a> {
    tokens: Vec<Token>,
    pos: usize,
    symbol: &'a dyn Fn(&str) -> Option<RatFunc>,
    text: &'a str,
}

impl Parser<'_> {
    fn peek_op(&self) -> Option<char> {
        match self.tokens.get(self.pos) {
            Some(Token::Op(c)) => Some(*c),
            _ => None,
        }
    }

    fn err<T>(&self, what: &str) -> Result<T, String> {
        Err(format!("'{}': {what}", self.text))
    }

    fn sum(&mut self) -> Result<RatFunc, String> {
        let mut acc = self.product()?;
        while let Some(op @ ('+' | '-')) = self.peek_op() {
            self.pos += 1;
            let rhs = self.product()?;
            acc = if op == '+' { acc + rhs } else { acc - rhs };
        }
        Ok(acc)
    }

    fn product(&mut self) -> Result<RatFunc, String> {
        let mut acc = self.unary()?;
        while let Some(op @ ('*' | '/')) = self.peek_op() {
            self.pos += 1;
            let rhs = self.unary()?;
            acc = if op == '*' {
                acc * rhs
            } else {
                match acc.checked_div(&rhs) {
                    Some(q) => q,
                    None => return self.err("division by zero"),
                }
            };
        }
        Ok(acc)
    }

    fn unary(&mut self) -> Result<RatFunc, String> {
        if self.peek_op() == Some('-') {
            self.pos += 1;
            return Ok(-self.unary()?);
        }
        self.power()
    }

    fn power(&mut self) -> Result<RatFunc, String> {
        let base = self.atom()?;
        if self.peek_op() != Some('^') {
            return Ok(base);
        }
        self.pos += 1;
        let negative = self.peek_op() == Some('-');
        if negative {
            self.pos += 1;
        }
        let e: u32 = match self.tokens.get(self.pos) {
            Some(Token::Number(n)) => n
                .parse()
                .or_else(|_| self.err("exponent must be a whole number"))?,
            _ => return self.err("exponent must be a whole number"),
        };
        self.pos += 1;
        let p = Field::pow(&base, e);
        if negative {
            p.inv().map_or_else(|| self.err("division by zero"), Ok)
        } else {
            Ok(p)
        }
    }

    fn atom(&mut self) -> Result<RatFunc, String> {
        let token = self.tokens.get(self.pos).cloned();
        self.pos += 1;
        match token {
            Some(Token::Number(n)) => Q::parse(&n)
                .map(RatFunc::constant)
                .map_err(|e| format!("'{}': {e}", self.text)),
            Some(Token::Ident(name)) => (self.symbol)(&name)
                .map_or_else(|| self.err(&format!("unknown symbol '{name}'")), Ok),
            Some(Token::Op('(')) => {
                let inner = self.sum()?;
                if self.peek_op() != Some(')') {
                    return self.err("missing ')'");
                }
                self.pos += 1;
                Ok(inner)
            }
            Some(t) => self.err(&format!("unexpected '{}'", t.show())),
            None => self.err("unexpected end"),
        }
    }
}

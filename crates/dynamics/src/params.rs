//! Physical parameters: each is an exact rational, its own symbol, or a
//! rational function of caller symbols.

use crate::DynamicsError;
use crate::vars::check_free_of_model_vars;
use rotorproof_field::{Field, Q};
use rotorproof_multipoly::{RatFunc, Var};
use std::collections::BTreeMap;

/// The physical parameters of (3.1)–(3.9) and (3.17)–(3.25).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Param {
    Mass,
    Jx,
    Jy,
    Jz,
    /// Translational drag coefficient c_t (see [`crate::Drag`]).
    Ct,
    /// Rotational drag coefficient c_r.
    Cr,
    Gravity,
}

impl Param {
    pub const ALL: [Param; 7] = [
        Param::Mass,
        Param::Jx,
        Param::Jy,
        Param::Jz,
        Param::Ct,
        Param::Cr,
        Param::Gravity,
    ];

    /// The symbol the model equations are written in.
    pub fn name(self) -> &'static str {
        match self {
            Param::Mass => "m",
            Param::Jx => "J_x",
            Param::Jy => "J_y",
            Param::Jz => "J_z",
            Param::Ct => "c_t",
            Param::Cr => "c_r",
            Param::Gravity => "g",
        }
    }

    pub fn var(self) -> Var {
        Var::new(self.name())
    }

    /// Mass and inertias divide the equations, so they may not be zero.
    fn is_divisor(self) -> bool {
        matches!(self, Param::Mass | Param::Jx | Param::Jy | Param::Jz)
    }
}

/// A value for every parameter; by default each is its own symbol.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Params {
    values: BTreeMap<Param, RatFunc>,
}

impl Default for Params {
    fn default() -> Params {
        Params::symbolic()
    }
}

impl Params {
    /// Every parameter kept as its symbol (m, J_x, ..., g).
    pub fn symbolic() -> Params {
        Params {
            values: Param::ALL
                .iter()
                .map(|p| (*p, RatFunc::var(p.name())))
                .collect(),
        }
    }

    /// `self` with `p` set to an exact rational.
    pub fn with(self, p: Param, value: Q) -> Params {
        self.with_expr(p, RatFunc::constant(value))
    }

    /// `self` with `p` set to an expression (validated by [`Params::check`]).
    pub fn with_expr(mut self, p: Param, value: RatFunc) -> Params {
        self.values.insert(p, value);
        self
    }

    pub fn get(&self, p: Param) -> RatFunc {
        self.values
            .get(&p)
            .cloned()
            .unwrap_or_else(|| RatFunc::var(p.name()))
    }

    pub fn is_symbolic(&self, p: Param) -> bool {
        self.get(p) == RatFunc::var(p.name())
    }

    /// Rejects values that mention model variables, are zero where they
    /// divide, or refer to a parameter that is itself being replaced (the
    /// substitution is simultaneous, so such a reference would be stale).
    pub fn check(&self) -> Result<(), DynamicsError> {
        for p in Param::ALL {
            let value = self.get(p);
            check_free_of_model_vars(&value)?;
            if p.is_divisor() && value.is_zero() {
                return Err(DynamicsError::InvalidParameter {
                    param: p.name(),
                    reason: "must be nonzero".into(),
                });
            }
            let referenced = Param::ALL
                .into_iter()
                .filter(|o| *o != p && value.variables().contains(&o.var()));
            if let Some(o) = referenced.into_iter().find(|o| !self.is_symbolic(*o)) {
                return Err(DynamicsError::ParameterCycle {
                    param: p.name(),
                    refers_to: o.name(),
                });
            }
        }
        Ok(())
    }

    /// The substitution parameter symbol ↦ value.
    pub(crate) fn substitution(&self) -> BTreeMap<Var, RatFunc> {
        Param::ALL.iter().map(|p| (p.var(), self.get(*p))).collect()
    }
}

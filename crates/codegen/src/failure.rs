//! The `failure` scheme (Ch. 8): adaptive failure compensation, Λ_i, χ_i, λ, Υ.

use crate::{CodegenError, Options};
use rotorproof_airframe::Airframe;

pub(crate) fn generate(_o: &Options<'_>, _a: &Airframe) -> Result<Vec<(String, String)>, CodegenError> {
    Err(CodegenError("scheme 'failure' is not implemented yet".into()))
}

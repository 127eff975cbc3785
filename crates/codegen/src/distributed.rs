//! The `distributed` scheme (Ch. 9): distributor C_d and MRAC with β(t).

use crate::{CodegenError, Options};
use rotorproof_airframe::Airframe;

pub(crate) fn generate(_o: &Options<'_>, _a: &Airframe) -> Result<Vec<(String, String)>, CodegenError> {
    Err(CodegenError("scheme 'distributed' is not implemented yet".into()))
}

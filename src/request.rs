//! The command line's verify arguments as the engine's request. (prove,
//! generate and simulate parse straight into the engine's request types; verify
//! adds rendering flags, and its k_f* convention carries clap's value names.)

use crate::cli;
use rotorproof_engine as engine;

pub fn kf_convention(k: cli::KfConvention) -> engine::KfConvention {
    match k {
        cli::KfConvention::Moving => engine::KfConvention::Moving,
        cli::KfConvention::Text => engine::KfConvention::Text,
    }
}

pub fn verify(a: &cli::VerifyArgs) -> engine::VerifyRequest {
    engine::VerifyRequest {
        source: a.source.clone(),
        max_failures: a.max_failures,
        f_max: a.f_max.clone(),
        reversible: a.reversible.clone(),
        allocations: a.allocations,
        lock_in_place: a.lock_in_place,
        policy: a.policy.clone(),
        kf_convention: kf_convention(a.kf_convention),
    }
}

pub fn check_cert(
    certificate: &std::path::Path,
    model: Option<&std::path::Path>,
) -> engine::CheckCertRequest {
    engine::CheckCertRequest {
        certificate: certificate.to_path_buf(),
        model: model.map(std::path::Path::to_path_buf),
    }
}

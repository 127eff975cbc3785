//! The command line's arguments ([`crate::cli`]) as the engine's requests.

use crate::cli;
use rotorproof_engine as engine;

pub fn source(s: &cli::Source) -> engine::Source {
    match s {
        cli::Source::Builtin { frame, arrangement } => engine::Source::Builtin {
            frame: frame.clone(),
            arrangement: arrangement.clone(),
        },
        cli::Source::File(path) => engine::Source::File(path.clone()),
    }
}

pub fn kf_convention(k: cli::KfConvention) -> engine::KfConvention {
    let e = match k {
        cli::KfConvention::Moving => engine::KfConvention::Moving,
        cli::KfConvention::Text => engine::KfConvention::Text,
    };
    // The two enums name their conventions alike (the JSON's `kf_convention`).
    debug_assert_eq!(k.name(), e.name());
    e
}

pub fn verify(a: &cli::VerifyArgs) -> engine::VerifyRequest {
    engine::VerifyRequest {
        source: source(&a.source),
        max_failures: a.max_failures,
        f_max: a.f_max.clone(),
        allocations: a.allocations,
        kf_convention: kf_convention(a.kf_convention),
    }
}

pub fn prove(a: &cli::ProveArgs) -> engine::ProveRequest {
    engine::ProveRequest {
        source: source(&a.source),
        out: a.out.clone(),
        theta_deg: a.theta_deg.clone(),
        attitude_box: a.attitude_box,
        failures: a.failures,
        max_failures: a.max_failures,
        failures_psi: a.failures_psi.clone(),
        cruise_y: a.cruise_y,
        phi_deg: a.phi_deg.clone(),
        climb: a.climb.clone(),
        compensated: a.compensated,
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

pub fn generate(a: &cli::GenerateArgs) -> engine::GenerateRequest {
    engine::GenerateRequest {
        model: a.model.clone(),
        scheme: a.scheme,
        out: a.out.clone(),
        condition: a.condition.clone(),
        sample_time: a.sample_time,
        patterns: a.patterns.clone(),
        basis: a.basis.clone(),
        pole: a.pole.clone(),
        compensator: a.compensator,
        gamma: a.gamma,
    }
}

pub fn simulate(a: &cli::SimulateArgs) -> engine::SimulateRequest {
    engine::SimulateRequest {
        model: a.model.clone(),
        scenario: a.scenario.clone(),
        out: a.out.clone(),
        horizon: a.horizon,
        allow_noncompensable: a.allow_noncompensable,
    }
}

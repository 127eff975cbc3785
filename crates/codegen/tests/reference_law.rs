//! Property (a): every generated MRAC-family crate's `step` equals the engine's
//! reference law ([`MracReference`], dynamic matrices straight from the equations)
//! within 1e-9 relative, for random states, references, gains and step counts, and
//! so do the estimates afterwards. The reference is built from the model file the
//! crate's Cargo.toml names, so a stale crate fails here too.

use proptest::prelude::*;
use rotorproof_codegen::{MracReference, Recorded, ReferenceGains};
use std::path::Path;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .and_then(Path::parent)
        .expect("workspace root")
}

/// The reference law built with the options the crate records in its Cargo.toml.
fn reference(crate_name: &str, gains: ReferenceGains) -> MracReference {
    let cargo =
        std::fs::read_to_string(root().join("generated").join(crate_name).join("Cargo.toml"))
            .expect("Cargo.toml");
    let recorded = Recorded::parse(&cargo).expect("metadata");
    let text = std::fs::read_to_string(root().join(&recorded.model)).expect("model file");
    MracReference::for_options(&recorded.options(&text, crate_name), gains).expect("reference law")
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()))
}

fn all_close<'a>(
    a: impl IntoIterator<Item = &'a f64>,
    b: impl IntoIterator<Item = &'a f64>,
) -> bool {
    a.into_iter().zip(b).all(|(x, y)| close(*x, *y))
}

/// Gains (γ_θ, γ_l, γ_ψ), then per step a state and a reference.
type Run = ((f64, f64, f64), Vec<(Vec<f64>, Vec<f64>)>);

/// The robust modifications: dead zone, σ, projection, saturation-aware error, and the
/// priority allocation and command shaping.
fn modifications() -> impl Strategy<Value = (f64, f64, bool, bool, (bool, bool))> {
    (
        prop_oneof![Just(0.0), 0.0..0.01f64],
        prop_oneof![Just(0.0), 0.0..2.0f64],
        any::<bool>(),
        any::<bool>(),
        (any::<bool>(), any::<bool>()),
    )
}

/// Inputs for one run: gains, then per step a state and a reference in [-1, 1].
fn runs(n: usize, m: usize) -> impl Strategy<Value = Run> {
    let gains = (0.0..50.0f64, 0.0..50.0f64, 0.0..50.0f64);
    let step = (
        prop::collection::vec(-1.0..1.0f64, n),
        prop::collection::vec(-1.0..1.0f64, m),
    );
    (gains, prop::collection::vec(step, 1..200))
}

macro_rules! agrees_with_reference {
    ($test:ident, $krate:ident, $name:expr) => {
        proptest! {
            #![proptest_config(ProptestConfig::with_cases(24))]
            #[test]
            fn $test(((gt, gl, gp), steps) in runs($krate::constants::N, $krate::constants::M), (dz, sigma, projection, freeze, (allocate, shape)) in modifications()) {
                use $krate::constants::{M, N};
                let gains = $krate::Gains { theta: gt, l: gl, psi: gp, dead_zone: dz, sigma, projection, saturation_aware: freeze, allocate, shape };
                let mut c = $krate::Controller::with_gains(gains);
                let mut r = reference($name, ReferenceGains { theta: gt, l: gl, psi: gp, dead_zone: dz, sigma, projection, saturation_aware: freeze, allocate, shape });
                for (k, (x, y)) in steps.iter().enumerate() {
                    let (x, y): ([f64; N], [f64; M]) = (x.clone().try_into().unwrap(), y.clone().try_into().unwrap());
                    let got = c.step(&x, &y);
                    let want = r.step(&x, &y);
                    prop_assert!(all_close(&got, &want.command), "step {}: command {:?} vs {:?}", k, got, want.command);
                    prop_assert!(all_close(&c.signals().u, &want.u), "step {}: u", k);
                }
                // nalgebra is column-major; the crate's arrays are row-major.
                prop_assert!(all_close(c.theta_t().iter().flatten(), r.theta_t().transpose().iter()), "Theta");
                prop_assert!(all_close(c.theta_l().iter().flatten(), r.theta_l().transpose().iter()), "theta_i");
                prop_assert!(all_close(c.psi().iter().flatten(), r.psi().transpose().iter()), "Psi");
            }
        }
    };
}

agrees_with_reference!(quad_x_mrac_agrees, quad_x_mrac, "quad-x-mrac");
agrees_with_reference!(quad_x_mrac_wc_agrees, quad_x_mrac_wc, "quad-x-mrac-wc");
agrees_with_reference!(
    hexa_distributed_agrees,
    hexa_nnppnp_distributed,
    "hexa-nnppnp-distributed"
);
agrees_with_reference!(
    octo_distributed_agrees,
    octo_nnppnnpp_distributed,
    "octo-nnppnnpp-distributed"
);

/// The reference is not trivially equal: a different gain gives different estimates.
#[test]
fn reference_adapts() {
    let mut r = reference("quad-x-mrac", ReferenceGains::uniform(10.0));
    let before = r.theta_t().clone();
    for _ in 0..50 {
        r.step(&[0.3; 12], &[0.5; 4]);
    }
    assert!(r.theta_t() != &before);
}

/// The same for the `failure` scheme (Ch. 8) against `FailureReference`:
/// the rotor commands and χ, λ, Υ afterwards.
mod failure {
    use super::*;
    use rotorproof_codegen::{FailureGains, FailureReference};

    fn reference(gains: FailureGains) -> FailureReference {
        let cargo =
            std::fs::read_to_string(root().join("generated/hexa-nnppnp-failure/Cargo.toml"))
                .expect("Cargo.toml");
        let recorded = Recorded::parse(&cargo).expect("metadata");
        let text = std::fs::read_to_string(root().join(&recorded.model)).expect("model file");
        FailureReference::for_options(&recorded.options(&text, "hexa-nnppnp-failure"), gains)
            .expect("reference law")
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(24))]
        #[test]
        fn hexa_failure_agrees(((gl, gc, gu), steps) in runs(hexa_nnppnp_failure::constants::N, hexa_nnppnp_failure::constants::M), (allocate, shape) in (any::<bool>(), any::<bool>())) {
            use hexa_nnppnp_failure::constants::{M, N};
            let (gl, gc, gu) = (gl * 4.0, gc * 4.0, gu * 40.0);
            let mut c = hexa_nnppnp_failure::Controller::with_gains(hexa_nnppnp_failure::Gains { lambda: gl, chi: gc, upsilon: gu, allocate, shape });
            let mut r = reference(FailureGains { lambda: gl, chi: gc, upsilon: gu, allocate, shape });
            for (k, (x, y)) in steps.iter().enumerate() {
                let (x, y): ([f64; N], [f64; M]) = (x.clone().try_into().unwrap(), y.clone().try_into().unwrap());
                let got = c.step(&x, &y);
                let want = r.step(&x, &y);
                prop_assert!(all_close(&got, &want), "step {}: {:?} vs {:?}", k, got, want);
            }
            prop_assert!(all_close(c.chi(), r.chi().iter()), "chi");
            prop_assert!(all_close(c.lambda(), r.lambda().iter()), "lambda");
            prop_assert!(all_close(c.upsilon().iter().flatten(), r.upsilon().transpose().iter()), "Upsilon");
        }
    }
}

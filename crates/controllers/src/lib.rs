//! The generated controller crates linked into the rotorproof binary, by package name,
//! each behind the simulator's `Controller` trait, and [`LINKED`], the
//! [`rotorproof_sim::Registry`] the binary hands the engine. Only this crate and the binary
//! depend on generated/*: regenerating a crate recompiles these two, not the engine.
//!
//! A generated crate works in deviations from its trim (x − TRIM_STATE, r − C·TRIM_STATE,
//! command − TRIM_INPUT or − TRIM_ROTOR); the adapter adds and removes the trims so the
//! simulator sees absolute values. A wrench controller's command (F_z, T_x, T_y, T_z) is
//! distributed to the rotors by the plant (the airframe's C_d: for the square quad C_a,
//! exactly C_a⁻¹; otherwise the minimum-norm right inverse).

use rotorproof_sim::{Command, Controller, Registry, STATES};

/// Wraps one generated crate's `Controller`.
struct Adapter<C> {
    inner: C,
}

fn mat_vec<const R: usize, const C: usize>(a: &[[f64; C]; R], v: &[f64; C]) -> [f64; R] {
    a.map(|row| row.iter().zip(v).map(|(x, y)| x * y).sum())
}

/// Implements `Controller` for `Adapter<$krate::Controller>`; `$kind` is
/// `wrench` (step returns the wrench deviation from TRIM_INPUT) or `rotors`
/// (rotor thrust deviations from TRIM_ROTOR); `$est` says which estimates to
/// plot: `theta` (MRAC and distributed, Θᵀ = [K_xᵀ | K_r | … | k_f]: k_f and diag
/// K_r) or `failure` (Ch. 8: λ, the estimate of diag(I − σ), and the indicators χ).
macro_rules! adapter {
    ($krate:ident, $kind:ident, $est:ident) => {
        impl Controller for Adapter<$krate::Controller> {
            fn sample_time(&self) -> f64 {
                $krate::constants::SAMPLE_TIME
            }

            fn step(&mut self, x: &[f64; STATES], r: &[f64; 4]) -> Command {
                use $krate::constants as c;
                const { assert!(c::N == STATES && c::M == 4) };
                let xd: [f64; c::N] = std::array::from_fn(|i| x[i] - c::TRIM_STATE[i]);
                let y_o = mat_vec(&c::PLANT_C, &c::TRIM_STATE);
                let rd: [f64; c::M] = std::array::from_fn(|i| r[i] - y_o[i]);
                let u = self.inner.step(&xd, &rd);
                adapter!(@command $kind, c, u)
            }

            fn model_output(&self) -> [f64; 4] {
                use $krate::constants as c;
                let y_o = mat_vec(&c::PLANT_C, &c::TRIM_STATE);
                std::array::from_fn(|i| self.inner.signals().y_m[i] + y_o[i])
            }

            fn estimates(&self) -> Vec<f64> {
                adapter!(@estimates $est, $krate, self)
            }

            fn estimate_names(&self) -> Vec<String> {
                adapter!(@names $est, $krate)
            }

            fn faults(&self) -> u32 {
                self.inner.fault_count()
            }
        }
    };
    (@command wrench, $c:ident, $u:ident) => {
        Command::Wrench($u.iter().zip($c::TRIM_INPUT.iter()).map(|(a, b)| a + b).collect())
    };
    // k_f (the last column of Θᵀ, the trim-offset estimate) and the diagonal of K_r
    // (the columns after the N state and NC compensator columns).
    (@estimates theta, $krate:ident, $s:ident) => {{
        use $krate::constants as c;
        let th = $s.inner.theta_t();
        let kf = th.iter().map(|row| row[row.len() - 1]);
        kf.chain((0..c::M).map(|i| th[i][c::N + c::NC + i])).collect()
    }};
    (@names theta, $krate:ident) => {{
        let o = rotorproof_sim::OUTPUT_NAMES;
        o.iter().map(|n| format!("k_f[{n}]")).chain(o.iter().map(|n| format!("K_r[{n}]"))).collect()
    }};
    (@estimates failure, $krate:ident, $s:ident) => {
        $s.inner.lambda().iter().chain($s.inner.chi().iter()).copied().collect()
    };
    (@names failure, $krate:ident) => {{
        use $krate::constants as c;
        (1..=c::NR).map(|j| format!("lambda[{j}]")).chain((0..c::NPAT).map(|i| format!("chi[{i}]"))).collect()
    }};
    (@command rotors, $c:ident, $u:ident) => {
        Command::Rotors($u.iter().zip($c::TRIM_ROTOR.iter()).map(|(a, b)| a + b).collect())
    };
}

/// One line per linked crate: "package-name" => lib_name kind estimates. Each also needs
/// a `[dependencies]` entry in this crate's Cargo.toml (`lib-name.workspace = true`).
macro_rules! registry {
    ($($name:literal => $krate:ident $kind:ident $est:ident),* $(,)?) => {
        $( adapter!($krate, $kind, $est); )*

        /// Package names of the linked controller crates.
        const NAMES: &[&str] = &[$($name),*];

        impl Registry for Linked {
            fn linked(&self) -> &[&'static str] {
                NAMES
            }

            fn manifest(&self, name: &str) -> Option<&'static str> {
                match name {
                    $( $name => Some(include_str!(concat!(
                        env!("CARGO_MANIFEST_DIR"), "/../../generated/", $name, "/Cargo.toml"
                    ))), )*
                    _ => None,
                }
            }

            fn controller(&self, name: &str, adaptive: bool) -> Option<Box<dyn Controller>> {
                match name {
                    $( $name => Some(Box::new(Adapter {
                        inner: if adaptive { $krate::Controller::new() } else { $krate::Controller::with_gains($krate::Gains::ZERO) },
                    })), )*
                    _ => None,
                }
            }
        }
    };
}

/// The controller crates compiled into this build.
#[derive(Debug, Clone, Copy, Default)]
pub struct Linked;

/// The registry of this build's controllers.
pub static LINKED: Linked = Linked;

registry! {
    "quad-x-mrac" => quad_x_mrac wrench theta,
    "quad-x-mrac-wc" => quad_x_mrac_wc wrench theta,
    "hexa-nnppnp-distributed" => hexa_nnppnp_distributed rotors theta,
    "hexa-nnppnp-failure" => hexa_nnppnp_failure rotors failure,
    "octo-nnppnnpp-distributed" => octo_nnppnnpp_distributed rotors theta,
}

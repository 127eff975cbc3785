//! The integration tests of rotorproof-codegen, one binary (one link instead of
//! one per file): each module is one topic.

mod allocate;
mod failure_generate;
mod failure_lyapunov;
mod generate;
mod mrac_lyapunov;
mod reference_law;
mod robust_lyapunov;

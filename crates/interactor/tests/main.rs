//! The integration tests of rotorproof-interactor, one binary (one link instead of
//! one per file): each module is one topic.

mod common;
mod compensator;
mod conditions;
mod interactor;
mod lds;
mod markov;
mod matching;
mod quadrotor;

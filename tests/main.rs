//! The integration tests of the rotorproof binary, one module per area, linked once
//! (`autotests = false`): `cargo test --release --test main [FILTER]`, e.g.
//! `cargo test --release --test main prove_cli` for one module.

mod common;

mod agreement;
mod ardupilot_cli;
mod audit_cli;
mod bad_input;
mod c_api;
mod campaign_cli;
mod cert_mutations;
mod check_cert_model;
mod check_cli;
mod cli_help;
mod design_conditions;
mod dissertation_ch5;
mod doc_links;
mod fly_any;
mod fuzz_parsers;
mod generate_cli;
mod generated_fresh;
mod import_flow;
mod output_width;
mod policies;
mod prove_cli;
mod px4_import;
mod readme_frames;
mod real_survival;
mod report_browser;
mod reversible;
mod search_cli;
mod shipped_models;
mod simulate_cli;
mod structure;
mod thrust_limit;
mod tidy;
mod verify_cli;

//! The rotorsim library's integration tests, one module per file beside this one (one
//! binary, so that a change to the library links one test executable instead of one per file).
//! `vectorised.rs` stays its own binary: it switches a process-wide setting.

mod support;

mod analysis;
mod bad_case_corpus;
mod bad_input;
mod critical_speeds;
mod dense_record;
mod drives;
mod equations_of_motion;
mod fe_bad_cases;
mod fe_closed_forms;
mod fe_cross_coupled;
mod fe_examples;
mod fe_gyro_residual;
mod fe_prescribed;
mod fe_reduction_error;
mod fe_ross;
mod fe_static_correction;
mod fe_switching_reads;
mod fe_transient;
mod fluid_film;
mod force_element_one_file;
mod friction_law;
mod fuzz_case_parser;
mod initial_contact;
mod issue_11_ignored_fields;
mod issue_11_summaries;
mod issue_19_contacts_supports;
mod issue_19_fe_moving_stator;
mod issue_19_fe_stators;
mod issue_19_moving_stator;
mod linear_analyses;
mod linear_ross;
mod linear_speed;
mod physics;
mod steady_fe;
mod steady_summary_window;
mod summary_without_rows;
mod sweeps;
mod third_model_oscillator;
mod verification;

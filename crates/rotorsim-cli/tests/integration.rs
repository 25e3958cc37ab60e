//! The `rotorsim` binary's end-to-end tests, one module per file beside this one (one
//! binary, so that a change links one test executable instead of one per file).

mod bearing_command;
mod builtin_and_run_plot;
mod cli;
mod demo_sommerfeld;
mod issue_11_commands;
mod paper_outputs_unchanged;
mod plot_command;
mod shared_flags;
mod steady_fe;
mod sweep_command;

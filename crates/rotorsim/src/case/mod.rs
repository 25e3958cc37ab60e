//! Case files: the schema a user writes ([`CaseFile`]), the built-in paper cases, `--set`
//! overrides, and validation into a checked [`Case`] in SI units.

mod any_case;
mod error;
mod fe_load;
mod fe_run;
mod fe_schema;
mod fe_template;
mod fe_validate;
mod load;
mod paper_cases;
mod schema;
mod shared_rules;
mod suggest;
mod template;
mod validate;
mod validate_options;

pub(crate) use any_case::no_probe_node_on_four_dof;
pub use any_case::AnyCase;
pub use error::CaseError;
pub use fe_load::{
    apply_fe_overrides, is_finite_element_text, load_any_case_file, parse_fe_case_text,
    parse_finite_element_case_text, AnyCaseFile, FINITE_ELEMENT_MODEL,
};
pub use fe_run::FeRun;
pub use fe_schema::{
    BearingEntry, CoefficientValue, DiskEntry, FeCaseFile, FeSolverSection, FeStatorEntry,
    FiniteElementModel, MaterialEntry, MotorEntry, PointMassEntry, ProbeEntry, ReductionName,
    ShaftSection, TamEntry,
};
pub use fe_template::default_fe_case_template;
pub use fe_validate::FeCase;
pub use load::{apply_overrides, load_case_file, parse_case_text, read_case_text, MODEL_NAMES};
pub use paper_cases::{
    builtin_case_names, builtin_cases, paper_case, scaled_variant, ScaledVariant, FIG4_DRIVE,
    PAPER_CASES, SCALED_VARIANTS,
};
pub use schema::{
    BearingSection, CaseFile, ContactDampingModel, ContactDampingTable, CrossCouplingSetting,
    CrossCouplingTable, DriveProfile, DriveSection, FormulationName, FrictionLawName,
    InitialOrbitName, LoadSection, MethodName, ModelName, ReferenceProfile, RotorSection,
    SolverSection, StatorSection, StopSection, TorsionalStiffness, TunedToLateral,
};
pub use suggest::{edit_distance, nearest};
pub use template::default_case_template;
pub use validate::{Case, SolverSettings, StopRules};

//! Scenario files: their format ([`schema`]), reading and checking them ([`load`]), and turning
//! the timeline into joint commands as the run goes ([`timeline`]).

pub mod load;
pub mod schema;
pub mod timeline;

pub use load::{
    load_scenario, parse_scenario, step_problem, validate, LoadedScenario, ScenarioError,
};
pub use schema::*;
pub use timeline::JointTimeline;

//! Designs of the seat searched for: decision variables (any numeric scenario keys within
//! bounds), a candidate's score over a compare grid with common random numbers (the same roads
//! and seeds for every candidate) on the batched kernel, a particle swarm (argmin) over them, and
//! the Pareto front of a_w against suspension travel among everything evaluated, densified on
//! request by ε-constraint searches under travel limits; and the design study of `reproduce`
//! ([`study`]).

mod epsilon;
mod evaluate;
mod pareto;
mod search;
pub mod study;
mod vary;

pub use epsilon::{front_search, front_search_rides, travel_limits, FrontSearch};
pub use evaluate::{DesignProblem, Evaluation, Origin};
pub use pareto::front;
pub use search::{optimize, Outcome, SearchSettings};
pub use vary::DesignVar;

//! The suspension's elements beside the damper: the spring (`[seat.spring]`: the paper's linear
//! k_s or an air spring), the linkage friction (`[seat.friction]`) and the end stops
//! (`[seat.end_stops]`: counted, or Hunt–Crossley buffers). Every default is the paper's ideal
//! seat.

mod air_spring;
mod assembly;
mod end_stops;
mod friction;
mod hunt_crossley;
mod linear_spring;
mod spring;

pub use air_spring::{AirSpring, STANDARD_GRAVITY_M_S2};
pub use assembly::SuspensionElements;
pub use end_stops::{AnyEndStops, CountedStops, EndStopModel, EndStops, EndStopsConfig};
pub use friction::{Friction, FrictionConfig};
pub use hunt_crossley::HuntCrossley;
pub use linear_spring::LinearSpring;
pub use spring::{AnySpring, Spring, SpringConfig, SpringInputs, SpringModel};

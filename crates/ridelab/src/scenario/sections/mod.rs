//! The experiments' sections of the scenario: each experiment's settings, their defaults (the
//! paper's) and their checks. They live with the schema, which reads and validates them; the
//! experiments take them as their config.

mod damper_test;
mod durability;
mod seat_test;
mod sine;
mod transmissibility;
mod validation;

pub use damper_test::DamperTestConfig;
pub use durability::DurabilityConfig;
pub use seat_test::SeatTestConfig;
pub use sine::SineTestConfig;
pub use transmissibility::TransmissibilityConfig;
pub use validation::ValidationConfig;

//! The library's tests across modules, one binary: the dampers and occupants of the registries
//! against their physics, the semi-active stage's energy, the sine response and the examples a
//! user runs. (`no_allocation` stays a binary of its own: it counts the allocator's calls.)

pub mod damper_models;
mod examples;
mod fit;
mod occupants;
mod seat_elements;
mod semi_active;
mod sine_response;
mod table_damper;
mod validation;

//! What a controller sees and what it asks for, and the one trait every controller implements.

use crate::damper::Stroke;
use crate::seat::PaperState;

/// What a controller sees at a sample.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Observation {
    /// Time of the sample, s.
    pub t_s: f64,
    /// The paper's X = [q1, q2, q̇1, q̇2] (true or estimated; q2 the occupant's seat-contact
    /// point), m and m/s.
    pub x: PaperState,
    /// Floor displacement q0, m.
    pub q0: f64,
    /// Floor velocity q̇0, m/s.
    pub v0: f64,
}

impl Observation {
    /// q̇1 − q̇0, the damper's relative velocity, m/s.
    #[inline(always)]
    pub fn relative_velocity(&self) -> f64 {
        self.x[2] - self.v0
    }

    /// The damper's stroke q1 − q0 and its rate.
    #[inline(always)]
    pub fn stroke(&self) -> Stroke {
        Stroke { x_m: self.x[0] - self.q0, v_m_s: self.relative_velocity() }
    }
}

/// What a controller asks of the damper.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Demand {
    /// A controllable force u, N (Eq. 9's sign: positive opposes a positive q̇1 − q̇0). The
    /// semi-active stage keeps what the damper can do (Eq. 18) and inverts it (Eq. 19).
    Force(f64),
    /// A command in the damper's own unit (a field, a coil voltage), limited to its range.
    Command(f64),
}

/// A seat controller. The closed loop is generic over it: a controller of one's own needs no
/// registration anywhere; the built-in family is also selectable by name
/// ([`ControllerKind`](super::ControllerKind)).
///
/// # Example: a clipped skyhook written by a user
/// ```
/// use ridelab::control::{Controller, Demand, Observation};
///
/// struct MySkyhook { c_ns_m: f64 }
///
/// impl Controller for MySkyhook {
///     fn demand(&mut self, obs: &Observation) -> Demand {
///         // A damper between the frame and the sky: u = c·q̇1; the stage clips it.
///         Demand::Force(self.c_ns_m * obs.x[2])
///     }
///     fn name(&self) -> &str { "my-skyhook" }
/// }
///
/// let system = ridelab::System::default();
/// let mut ride = ridelab::ride::RideConfig::default();
/// ride.road = "paved".into();
/// ride.duration_s = 5.0;
/// let (spec, road) = ridelab::ride::RideRoad::plan(&system, &ride, None).unwrap();
/// let r = ridelab::ride::run(&system, &ride, MySkyhook { c_ns_m: 2000.0 }, &spec, &road).unwrap();
/// assert_eq!(r.summary.controller, "my-skyhook");
/// assert!(r.summary.cushion.aw_m_s2 > 0.0);
/// ```
pub trait Controller {
    /// The demand for what the controller observes now.
    fn demand(&mut self, obs: &Observation) -> Demand;
    /// The name in summaries and tables.
    fn name(&self) -> &str {
        "custom"
    }
    /// Back to the state before the first sample (for a controller with memory).
    fn reset(&mut self) {}
}

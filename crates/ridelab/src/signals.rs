//! The one table of signal names: every time history, the co-simulation block, the Python
//! package and the FMU name their inputs and outputs from here, with the unit and the sign
//! convention.
//!
//! Displacements are measured from static equilibrium, upward positive. The damper's stroke is
//! the suspension travel q1 − q0 (extension positive); its force resists the stroke velocity
//! (positive when it opposes a positive q̇1 − q̇0: the frame feels −F, the floor +F).

/// A named signal.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Signal {
    /// The name used in CSV headers, block ports, Python and the FMU (units in the name).
    pub name: &'static str,
    /// The SI unit (kV/mm for the ER field, as in the paper).
    pub unit: &'static str,
    /// What it is and its sign convention.
    pub description: &'static str,
}

impl Signal {
    /// The name split into the quantity and the unit's suffix (`field_kv_mm` → `field`,
    /// `kv_mm`), for keys that put a statistic between them (`field_mean_kv_mm`).
    pub fn quantity_and_unit(&self) -> (&'static str, &'static str) {
        for suffix in ["_kv_mm", "_m_s2", "_m_s", "_m", "_n", "_v", "_a", "_s"] {
            if let Some(q) = self.name.strip_suffix(suffix) {
                return (q, &suffix[1..]);
            }
        }
        (self.name, "")
    }
}

impl std::fmt::Display for Signal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name)
    }
}

macro_rules! signals {
    ($($(#[$doc:meta])* $id:ident = ($name:literal, $unit:literal, $desc:literal);)*) => {
        $( $(#[$doc])* pub const $id: Signal = Signal { name: $name, unit: $unit, description: $desc }; )*
        /// Every signal of the table.
        pub const ALL: &[Signal] = &[$($id),*];
    };
}

signals! {
    /// Time.
    TIME_S = ("time_s", "s", "simulated time");
    /// Road under the front tyre.
    ROAD_FRONT_M = ("road_front_m", "m", "road elevation under the front tyre, up positive");
    /// Cabin floor (platform) displacement q0, the seat's input.
    FLOOR_M = ("floor_m", "m", "cabin floor (platform) displacement q0 under the seat, up positive");
    /// Cabin floor velocity q̇0, the seat's input.
    FLOOR_VELOCITY_M_S = ("floor_velocity_m_s", "m/s", "cabin floor velocity q̇0, up positive");
    /// Cabin floor acceleration q̈0.
    FLOOR_ACCEL_M_S2 = ("floor_accel_m_s2", "m/s²", "cabin floor acceleration q̈0, up positive");
    /// Seat frame displacement q1.
    Q1_M = ("q1_m", "m", "seat frame displacement q1, up positive");
    /// The occupant's seat-contact displacement q2 (the rigid driver of the paper).
    Q2_M = ("q2_m", "m", "displacement q2 of the occupant's seat-contact point, up positive");
    /// Suspension travel q1 − q0, the damper's stroke.
    TRAVEL_M = ("travel_m", "m", "suspension travel q1 − q0, the damper's stroke, extension positive");
    /// Acceleration of the occupant's seat-contact point q̈2, the cushion accelerometer.
    CUSHION_ACCEL_M_S2 = ("cushion_accel_m_s2", "m/s²", "acceleration q̈2 of the occupant's seat-contact point, up positive");
    /// Head acceleration, for occupants that have a head.
    HEAD_ACCEL_M_S2 = ("head_accel_m_s2", "m/s²", "head acceleration of a multi-body occupant, up positive (NaN without a head)");
    /// The damper's total force.
    DAMPER_FORCE_N = ("damper_force_n", "N", "total damper force, positive when it resists a positive stroke velocity (frame −F, floor +F)");
    /// The controller's demand: u of Eq. 9.
    DEMAND_N = ("demand_n", "N", "controllable force demanded by the controller (u of Eq. 9: positive opposes a positive q̇1 − q̇0)");
    /// The ER damper's command: the electric field.
    FIELD_KV_MM = ("field_kv_mm", "kV/mm", "electric field applied to the ER fluid");
    /// An MR damper's command: the coil voltage.
    COIL_VOLTAGE_V = ("coil_voltage_v", "V", "voltage applied to the MR damper's coil driver");
    /// An MR damper's command as a dyno table gives it: the coil current.
    COIL_CURRENT_A = ("current_a", "A", "current through the MR damper's coil");
}

/// The signal of `name`, if the table has it.
pub fn by_name(name: &str) -> Option<Signal> {
    ALL.iter().copied().find(|s| s.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_carry_their_unit() {
        for (i, a) in ALL.iter().enumerate() {
            assert!(ALL[i + 1..].iter().all(|b| b.name != a.name), "{} twice", a.name);
            let suffix = a.name.rsplit_once('_').map(|(_, s)| s).unwrap_or("");
            assert!(!suffix.is_empty() && !a.unit.is_empty(), "{}", a.name);
        }
        assert_eq!(by_name("q2_m"), Some(Q2_M));
        assert_eq!(by_name("nope"), None);
    }
}

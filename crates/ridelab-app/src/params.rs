//! The declared table of named inputs: each command-line flag with its Python argument and, for
//! those that set a parameter, its scenario key. A request's fields are written with these, so a
//! flag or an argument becomes a key in one place, and an error names the input as its caller
//! knows it.

/// Who fills in a request: how its inputs are named in errors.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Caller {
    /// The command line: `--driver-mass`.
    #[default]
    Cli,
    /// The Python package: `driver_mass`.
    Python,
}

/// A named input of a command.
#[derive(Debug, PartialEq, Eq)]
pub struct Arg {
    /// The command-line flag, `--driver-mass`.
    pub flag: &'static str,
    /// The Python argument, `driver_mass`.
    pub python: &'static str,
}

impl Arg {
    /// The input's name for `caller`.
    pub fn name(&self, caller: Caller) -> &'static str {
        match caller {
            Caller::Cli => self.flag,
            Caller::Python => self.python,
        }
    }
}

/// A named input that sets a scenario key.
#[derive(Debug, PartialEq, Eq)]
pub struct Param {
    /// The flag and the argument.
    pub arg: Arg,
    /// The dotted scenario key it sets (`ridelab config`).
    pub key: &'static str,
}

macro_rules! table {
    (
        params { $($p:ident = $flag:literal, $py:literal => $key:literal;)* }
        args { $($a:ident = $aflag:literal, $apy:literal;)* }
    ) => {
        $(
            #[doc = concat!("`", $flag, "` (Python `", $py, "`) sets `", $key, "`.")]
            pub const $p: Param = Param { arg: Arg { flag: $flag, python: $py }, key: $key };
        )*
        $(
            #[doc = concat!("`", $aflag, "` (Python `", $apy, "`), an input of its command alone.")]
            pub const $a: Arg = Arg { flag: $aflag, python: $apy };
        )*
        /// Every parameter of the table.
        pub const PARAMS: &[&Param] = &[$(&$p),*];
        /// Every command-only input of the table.
        pub const ARGS: &[&Arg] = &[$(&$a),*];
    };
}

table! {
    params {
        DAMPER = "--damper", "damper" => "damper.model";
        OCCUPANT = "--occupant", "occupant" => "seat.occupant";
        OCCUPANT_MODEL = "--model", "model" => "seat.occupant";
        CONTROLLER = "--controller", "controller" => "control.controller";
        DESIGN_SURFACE = "--design-surface", "design_surface" => "control.smc.surface";
        DRIVER_MASS = "--driver-mass", "driver_mass" => "seat.driver_mass_kg";
        ROAD = "--road", "road" => "ride.road";
        SPEED = "--speed", "speed" => "ride.speed_m_s";
        RIDE_DURATION = "--duration", "duration_s" => "ride.duration_s";
        SEED = "--seed", "seed" => "ride.seed";
        WEIGHTING_METHOD = "--weighting-method", "weighting_method" => "ride.weighting_method";
        HISTORY = "--history", "history" => "ride.history_decimation";
        SINE_FREQ = "--freq", "freq" => "sine.freq_hz";
        SINE_AMPLITUDE = "--amplitude", "amplitude" => "sine.amplitude_m";
        SINE_DURATION = "--duration", "duration" => "sine.duration_s";
        TRANSMISSIBILITY_AMPLITUDE = "--amplitude", "amplitude" => "transmissibility.amplitude_m";
        DURABILITY_DURATION = "--duration", "duration" => "durability.duration_s";
        POLES = "--poles", "poles" => "control.smc.poles";
        SEAT_TEST_DURATION = "--duration", "duration_s" => "seat_test.duration_s";
        HIGHPASS = "--highpass-hz", "highpass_hz" => "validate.highpass_hz";
        SEGMENT = "--segment-s", "segment_s" => "validate.segment_s";
        MIN_COHERENCE = "--min-coherence", "min_coherence" => "validate.min_coherence";
    }
    args {
        DAMPER_FIELDS = "--fields", "fields";
        DAMPER_VOLTAGES = "--voltages", "voltages";
        DAMPER_CURRENTS = "--currents", "currents";
        DAMPER_FREQS = "--freq", "freq";
        DAMPER_AMPLITUDE = "--amplitude", "amplitude";
        CLASS = "--class", "cls";
        SURFACE_C = "--c", "c";
        OCCUPANT_MASS = "--mass", "mass";
        OCCUPANT_POINTS = "--points", "points";
        SEAT_LIMIT = "--seat-limit", "seat_limit";
        DAMPING_LIMIT = "--damping-limit", "damping_limit";
        SPECTRUM_DURATION = "--duration", "duration_s";
        SAMPLE_RATE = "--sample-rate", "sample_rate_hz";
        SPECTRUM_SEED = "--seed", "seed";
        STROKE = "--stroke-m", "stroke_m";
        RIG_RATE = "--rate", "rate_hz";
        HIL_WATCHDOG = "--watchdog", "watchdog_periods";
        HIL_RT_PRIORITY = "--rt-priority", "rt_priority";
        HIL_PIN_CPU = "--pin-cpu", "pin_cpu";
        HIL_RIG = "--rig", "rig";
        RIG_DROP = "--drop", "drop";
        RIG_DELAY = "--delay-ms", "delay_ms";
        RIG_DUPLICATE = "--duplicate", "duplicate";
        RIG_CORRUPT = "--corrupt", "corrupt";
        RIG_SESSIONS = "--sessions", "sessions";
        RIG_SESSION_TIMEOUT = "--session-timeout", "session_timeout_s";
        MAX_RIDE_STEPS = "--max-ride-steps", "max_ride_steps";
    }
}

//! The FMI 2.0 Co-Simulation C ABI (the 34 functions of `fmi2Functions.h`) over [`Instance`].
//!
//! Every entry point checks its pointers, never unwinds into the importer (a panic becomes
//! `fmi2Fatal` with a logged message) and reports misuse as `fmi2Error` through the logger.

#![allow(non_snake_case, clippy::missing_safety_doc, non_camel_case_types)]

use crate::instance::Instance;
use ridelab::scenario::Scenario;
use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// fmi2Status.
pub type fmi2Status = c_int;
const OK: fmi2Status = 0;
const WARNING: fmi2Status = 1;
const DISCARD: fmi2Status = 2;
const ERROR: fmi2Status = 3;
const FATAL: fmi2Status = 4;

/// fmi2Component: a boxed [`Component`].
pub type fmi2Component = *mut c_void;
/// fmi2FMUstate: a boxed [`Instance`].
pub type fmi2FMUstate = *mut c_void;
/// fmi2ValueReference.
pub type fmi2ValueReference = c_uint;

/// The importer's logger (C variadic).
pub type Logger =
    Option<unsafe extern "C" fn(*mut c_void, *const c_char, fmi2Status, *const c_char, *const c_char, ...)>;

/// fmi2CallbackFunctions.
#[repr(C)]
pub struct CallbackFunctions {
    /// The logger.
    pub logger: Logger,
    /// Unused (canNotUseMemoryManagementFunctions).
    pub allocate_memory: *const c_void,
    /// Unused.
    pub free_memory: *const c_void,
    /// Unused (no asynchronous steps).
    pub step_finished: *const c_void,
    /// Passed back to the logger.
    pub component_environment: *mut c_void,
}

/// What an instance needs to talk back to its importer.
#[derive(Clone)]
struct Voice {
    logger: Logger,
    environment: *mut c_void,
    name: CString,
}

impl Voice {
    fn log(&self, status: fmi2Status, message: &str) {
        if let Some(f) = self.logger {
            let text = CString::new(message.replace('\0', " ")).unwrap_or_default();
            let category = if status >= ERROR { c"logStatusError" } else { c"logAll" };
            // The message goes as an argument of "%s": it is never read as a format.
            unsafe {
                f(
                    self.environment,
                    self.name.as_ptr(),
                    status,
                    category.as_ptr(),
                    c"%s".as_ptr(),
                    text.as_ptr(),
                )
            };
        }
    }
}

/// An instance with what it needs to talk back to its importer.
pub struct Component {
    instance: Instance,
    voice: Voice,
    logging: bool,
}

impl Component {
    fn log(&self, status: fmi2Status, message: &str) {
        self.voice.log(status, message)
    }

    fn check(&self, r: Result<(), String>) -> fmi2Status {
        match r {
            Ok(()) => OK,
            Err(m) => {
                self.log(ERROR, &m);
                ERROR
            }
        }
    }
}

/// Runs `f` on the component behind `c`; a null component is an error, a panic a fatal one.
unsafe fn with(c: fmi2Component, f: impl FnOnce(&mut Component) -> fmi2Status) -> fmi2Status {
    if c.is_null() {
        return ERROR;
    }
    let comp = unsafe { &mut *(c as *mut Component) };
    match catch_unwind(AssertUnwindSafe(|| f(comp))) {
        Ok(s) => s,
        Err(_) => {
            comp.log(FATAL, "internal error (panic) in the FMU");
            FATAL
        }
    }
}

unsafe fn text(p: *const c_char) -> Option<String> {
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

/// The directory of a `file:` resource URI.
fn resource_dir(uri: &str) -> Option<std::path::PathBuf> {
    let rest = uri.strip_prefix("file://").or_else(|| uri.strip_prefix("file:"))?;
    let rest = rest.strip_prefix("localhost").unwrap_or(rest);
    let mut out = Vec::new();
    let b = rest.as_bytes();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' && i + 2 < b.len() {
            if let Ok(v) = u8::from_str_radix(&rest[i + 1..i + 3], 16) {
                out.push(v);
                i += 3;
                continue;
            }
        }
        out.push(b[i]);
        i += 1;
    }
    Some(std::path::PathBuf::from(String::from_utf8_lossy(&out).into_owned()))
}

/// The scenario in the FMU's resources (`scenario.toml`), or the paper's defaults.
fn load_scenario(resources: Option<String>) -> Result<(Scenario, Option<String>), String> {
    let Some(dir) = resources.as_deref().and_then(resource_dir) else {
        return Ok((Scenario::default(), Some("no resource location: the paper's defaults are used".into())));
    };
    let path = dir.join("scenario.toml");
    match Scenario::read_file(&path) {
        Ok(t) => Scenario::from_file_text(&t, &path).map(|s| (s, None)).map_err(|e| e.to_string()),
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(format!("{}: {e}", path.display())),
        Err(_) => Ok((
            Scenario::default(),
            Some(format!("{} not found: the paper's defaults are used", path.display())),
        )),
    }
}

/// `fmi2GetTypesPlatform` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: *const c_char,
    fmu_type: c_int,
    fmu_guid: *const c_char,
    resource_location: *const c_char,
    functions: *const CallbackFunctions,
    _visible: c_int,
    logging_on: c_int,
) -> fmi2Component {
    let r = catch_unwind(|| {
        let (logger, environment) = if functions.is_null() {
            (None, std::ptr::null_mut())
        } else {
            let f = unsafe { &*functions };
            (f.logger, f.component_environment)
        };
        let name = unsafe { text(instance_name) }.unwrap_or_else(|| "ridelab_seat".into());
        let voice =
            Voice { logger, environment, name: CString::new(name.replace('\0', " ")).unwrap_or_default() };
        let say = |status: fmi2Status, message: &str| voice.log(status, message);
        if fmu_type != 1 {
            say(ERROR, "this FMU is Co-Simulation only (fmuType must be fmi2CoSimulation)");
            return std::ptr::null_mut();
        }
        let instance = match load_scenario(unsafe { text(resource_location) }).and_then(|(s, note)| {
            if let Some(n) = note {
                say(WARNING, &n);
            }
            Instance::new(s)
        }) {
            Ok(i) => i,
            Err(e) => {
                say(ERROR, &e);
                return std::ptr::null_mut();
            }
        };
        if unsafe { text(fmu_guid) }.as_deref() != Some(instance.guid().as_str()) {
            say(
                ERROR,
                &format!("GUID does not match the {} of this binary and its resources", instance.guid()),
            );
            return std::ptr::null_mut();
        }
        let comp = Component { instance, voice, logging: logging_on != 0 };
        Box::into_raw(Box::new(comp)) as fmi2Component
    });
    r.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if !c.is_null() {
        drop(unsafe { Box::from_raw(c as *mut Component) });
    }
}

/// `fmi2SetDebugLogging` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    logging_on: c_int,
    _n: usize,
    _categories: *const *const c_char,
) -> fmi2Status {
    unsafe {
        with(c, |comp| {
            comp.logging = logging_on != 0;
            OK
        })
    }
}

/// `fmi2SetupExperiment` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _tolerance_defined: c_int,
    _tolerance: f64,
    start_time: f64,
    _stop_time_defined: c_int,
    _stop_time: f64,
) -> fmi2Status {
    unsafe {
        with(c, |comp| {
            let r = comp.instance.setup(start_time);
            comp.check(r)
        })
    }
}

/// `fmi2EnterInitializationMode` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe {
        with(c, |comp| {
            let r = comp.instance.enter_initialization();
            comp.check(r)
        })
    }
}

/// `fmi2ExitInitializationMode` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe {
        with(c, |comp| {
            let r = comp.instance.exit_initialization();
            comp.check(r)
        })
    }
}

/// `fmi2Terminate` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    unsafe {
        with(c, |comp| {
            comp.instance.terminate();
            OK
        })
    }
}

/// `fmi2Reset` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    unsafe {
        with(c, |comp| {
            comp.instance.reset();
            OK
        })
    }
}

/// `fmi2GetReal` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut f64,
) -> fmi2Status {
    unsafe {
        with(c, |comp| {
            if n > 0 && (vr.is_null() || value.is_null()) {
                return comp.check(Err("fmi2GetReal: null value reference or value array".into()));
            }
            for i in 0..n {
                match comp.instance.get_real(*vr.add(i)) {
                    Ok(v) => *value.add(i) = v,
                    Err(e) => return comp.check(Err(e)),
                }
            }
            OK
        })
    }
}

/// `fmi2SetReal` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const f64,
) -> fmi2Status {
    unsafe {
        with(c, |comp| {
            if n > 0 && (vr.is_null() || value.is_null()) {
                return comp.check(Err("fmi2SetReal: null value reference or value array".into()));
            }
            for i in 0..n {
                if let Err(e) = comp.instance.set_real(*vr.add(i), *value.add(i)) {
                    return comp.check(Err(e));
                }
            }
            OK
        })
    }
}

/// Integer, Boolean and String variables: this FMU has none.
unsafe fn none_of(c: fmi2Component, n: usize, what: &str) -> fmi2Status {
    unsafe {
        with(c, |comp| if n == 0 { OK } else { comp.check(Err(format!("this FMU has no {what} variables"))) })
    }
}

/// `fmi2GetInteger` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    _vr: *const c_uint,
    n: usize,
    _v: *mut c_int,
) -> fmi2Status {
    unsafe { none_of(c, n, "integer") }
}

/// `fmi2SetInteger` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    _vr: *const c_uint,
    n: usize,
    _v: *const c_int,
) -> fmi2Status {
    unsafe { none_of(c, n, "integer") }
}

/// `fmi2GetBoolean` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    _vr: *const c_uint,
    n: usize,
    _v: *mut c_int,
) -> fmi2Status {
    unsafe { none_of(c, n, "Boolean") }
}

/// `fmi2SetBoolean` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    _vr: *const c_uint,
    n: usize,
    _v: *const c_int,
) -> fmi2Status {
    unsafe { none_of(c, n, "Boolean") }
}

/// `fmi2GetString` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    _vr: *const c_uint,
    n: usize,
    _v: *mut *const c_char,
) -> fmi2Status {
    unsafe { none_of(c, n, "string") }
}

/// `fmi2SetString` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    _vr: *const c_uint,
    n: usize,
    _v: *const *const c_char,
) -> fmi2Status {
    unsafe { none_of(c, n, "string") }
}

/// `fmi2GetFMUstate` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        with(c, |comp| {
            if state.is_null() {
                return comp.check(Err("fmi2GetFMUstate: null state pointer".into()));
            }
            if !(*state).is_null() {
                drop(Box::from_raw(*state as *mut Instance));
            }
            *state = Box::into_raw(Box::new(comp.instance.clone())) as fmi2FMUstate;
            OK
        })
    }
}

/// `fmi2SetFMUstate` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    unsafe {
        with(c, |comp| {
            if state.is_null() {
                return comp.check(Err("fmi2SetFMUstate: null state".into()));
            }
            comp.instance = (*(state as *const Instance)).clone();
            OK
        })
    }
}

/// `fmi2FreeFMUstate` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        with(c, |_| {
            if !state.is_null() && !(*state).is_null() {
                drop(Box::from_raw(*state as *mut Instance));
                *state = std::ptr::null_mut();
            }
            OK
        })
    }
}

/// What this FMU does not support: an error with a message.
unsafe fn unsupported(c: fmi2Component, what: &str) -> fmi2Status {
    unsafe { with(c, |comp| comp.check(Err(format!("{what} is not supported by this FMU")))) }
}

/// `fmi2SerializedFMUstateSize` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    _s: fmi2FMUstate,
    _size: *mut usize,
) -> fmi2Status {
    unsafe { unsupported(c, "serialising the FMU state") }
}

/// `fmi2SerializeFMUstate` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    _s: fmi2FMUstate,
    _bytes: *mut c_char,
    _size: usize,
) -> fmi2Status {
    unsafe { unsupported(c, "serialising the FMU state") }
}

/// `fmi2DeSerializeFMUstate` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    _bytes: *const c_char,
    _size: usize,
    _s: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe { unsupported(c, "serialising the FMU state") }
}

/// `fmi2GetDirectionalDerivative` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _u: *const c_uint,
    _nu: usize,
    _z: *const c_uint,
    _nz: usize,
    _dv: *const f64,
    _dz: *mut f64,
) -> fmi2Status {
    unsafe { unsupported(c, "fmi2GetDirectionalDerivative") }
}

/// `fmi2SetRealInputDerivatives` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const c_uint,
    _n: usize,
    _order: *const c_int,
    _v: *const f64,
) -> fmi2Status {
    unsafe { unsupported(c, "input derivatives (canInterpolateInputs is false)") }
}

/// `fmi2GetRealOutputDerivatives` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const c_uint,
    _n: usize,
    _order: *const c_int,
    _v: *mut f64,
) -> fmi2Status {
    unsafe { unsupported(c, "output derivatives (maxOutputDerivativeOrder is 0)") }
}

/// `fmi2DoStep` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_prior: c_int,
) -> fmi2Status {
    unsafe {
        with(c, |comp| {
            let r = comp.instance.do_step(current_communication_point, communication_step_size);
            comp.check(r)
        })
    }
}

/// `fmi2CancelStep` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    unsafe { unsupported(c, "fmi2CancelStep (steps are synchronous)") }
}

/// `fmi2GetStatus` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, _kind: c_int, _v: *mut c_int) -> fmi2Status {
    unsafe { with(c, |_| DISCARD) }
}

/// `fmi2GetRealStatus` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, _kind: c_int, _v: *mut f64) -> fmi2Status {
    unsafe { with(c, |_| DISCARD) }
}

/// `fmi2GetIntegerStatus` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, _kind: c_int, _v: *mut c_int) -> fmi2Status {
    unsafe { with(c, |_| DISCARD) }
}

/// `fmi2GetBooleanStatus` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, _kind: c_int, _v: *mut c_int) -> fmi2Status {
    unsafe { with(c, |_| DISCARD) }
}

/// `fmi2GetStringStatus` of FMI 2.0 Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    _kind: c_int,
    _v: *mut *const c_char,
) -> fmi2Status {
    unsafe { with(c, |_| DISCARD) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_uris_become_paths() {
        assert_eq!(
            resource_dir("file:///tmp/a%20b/resources").unwrap(),
            std::path::PathBuf::from("/tmp/a b/resources")
        );
        assert_eq!(resource_dir("file:/tmp/r").unwrap(), std::path::PathBuf::from("/tmp/r"));
        assert!(resource_dir("http://x").is_none());
    }

    #[test]
    fn null_pointers_and_a_wrong_guid_are_errors_not_crashes() {
        unsafe {
            assert_eq!(fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-3, 0), ERROR);
            let c = fmi2Instantiate(
                c"x".as_ptr(),
                1,
                c"{wrong}".as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0,
            );
            assert!(c.is_null());
            let g = CString::new(Instance::new(Scenario::default()).unwrap().guid()).unwrap();
            let c = fmi2Instantiate(c"x".as_ptr(), 1, g.as_ptr(), std::ptr::null(), std::ptr::null(), 0, 0);
            assert!(!c.is_null());
            assert_eq!(fmi2GetReal(c, std::ptr::null(), 1, std::ptr::null_mut()), ERROR);
            let vr = [100u32];
            let mut v = [0.0];
            assert_eq!(fmi2GetReal(c, vr.as_ptr(), 1, v.as_mut_ptr()), OK);
            assert_eq!(v[0], 50.0);
            assert_eq!(fmi2EnterInitializationMode(c), OK);
            assert_eq!(fmi2ExitInitializationMode(c), OK);
            assert_eq!(fmi2SetReal(c, vr.as_ptr(), 1, [60.0].as_ptr()), ERROR, "fixed after initialisation");
            assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 0), OK);
            assert_eq!(fmi2DoStep(c, 1e-3, 1.5e-3, 0), ERROR);
            let mut s: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut s), OK);
            assert_eq!(fmi2DoStep(c, 1e-3, 1e-3, 0), OK);
            assert_eq!(fmi2SetFMUstate(c, s), OK);
            assert_eq!(fmi2DoStep(c, 1e-3, 1e-3, 0), OK, "the state went back to t = 1 ms");
            assert_eq!(fmi2FreeFMUstate(c, &mut s), OK);
            assert!(s.is_null());
            fmi2FreeInstance(c);
        }
    }
}

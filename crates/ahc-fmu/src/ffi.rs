//! The FMI 2.0 C API (fmi2Functions.h): every function the standard names, for Model Exchange
//! and Co-Simulation. Each converts its arguments, runs the [`Instance`] method inside
//! `catch_unwind` (no panic crosses the C boundary) and reports a refusal to the importer's
//! logger with the status it returns.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use crate::instance::{Fail, Instance, Kind, Status};
use crate::variables::Type;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use toml::Value;

pub type Fmi2Status = c_int;
pub type Fmi2Boolean = c_int;
pub type Fmi2Component = *mut c_void;
pub type Fmi2String = *const c_char;

/// `fmi2CallbackLogger`: printf-like; the FMU always passes `"%s"` and the message.
pub type Logger = unsafe extern "C" fn(
    env: *mut c_void,
    instance_name: Fmi2String,
    status: Fmi2Status,
    category: Fmi2String,
    message: Fmi2String,
    ...
);

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct CallbackFunctions {
    pub logger: Option<Logger>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, Fmi2Status)>,
    pub component_environment: *mut c_void,
}

/// `fmi2EventInfo`.
#[repr(C)]
pub struct EventInfo {
    pub new_discrete_states_needed: Fmi2Boolean,
    pub terminate_simulation: Fmi2Boolean,
    pub nominals_of_continuous_states_changed: Fmi2Boolean,
    pub values_of_continuous_states_changed: Fmi2Boolean,
    pub next_event_time_defined: Fmi2Boolean,
    pub next_event_time: f64,
}

/// What `fmi2Component` points to: the instance and the importer's callbacks.
pub struct Component {
    name: CString,
    callbacks: CallbackFunctions,
    debug_logging: bool,
    instance: Instance,
    /// Strings handed out by `fmi2GetString`, valid until the next call.
    strings: Vec<CString>,
}

impl Component {
    fn log(&self, status: Status, category: &str, message: &str) {
        if status == Status::Ok && !self.debug_logging {
            return;
        }
        log_to(&self.callbacks, &self.name, status, category, message);
    }
}

fn log_to(cb: &CallbackFunctions, name: &CStr, status: Status, category: &str, message: &str) {
    let Some(logger) = cb.logger else { return };
    let clean = |s: &str| CString::new(s.replace('\0', " ")).unwrap_or_default();
    let (category, message) = (clean(category), clean(message));
    // SAFETY: the importer's logger with its own environment; "%s" and a C string.
    unsafe {
        logger(
            cb.component_environment,
            name.as_ptr(),
            status as Fmi2Status,
            category.as_ptr(),
            c"%s".as_ptr(),
            message.as_ptr(),
        );
    }
}

fn category(status: Status) -> &'static str {
    match status {
        Status::Ok => "logInfo",
        Status::Warning | Status::Discard => "logStatusWarning",
        Status::Error | Status::Fatal => "logStatusError",
    }
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Run `f` on the component behind `c`: its failure logged and returned as the status, a
/// panic caught and reported as fmi2Fatal.
unsafe fn with(
    c: Fmi2Component,
    call: &str,
    f: impl FnOnce(&mut Component) -> Result<(), Fail>,
) -> Fmi2Status {
    if c.is_null() {
        return Status::Error as Fmi2Status;
    }
    // SAFETY: `c` came from fmi2Instantiate and was not freed (the importer's duty).
    let comp = unsafe { &mut *(c as *mut Component) };
    match catch_unwind(AssertUnwindSafe(|| f(comp))) {
        Ok(Ok(())) => Status::Ok as Fmi2Status,
        Ok(Err(fail)) => {
            comp.log(
                fail.status,
                category(fail.status),
                &format!("{call}: {}", fail.message),
            );
            fail.status as Fmi2Status
        }
        Err(p) => {
            let text = panic_text(p.as_ref());
            comp.log(
                Status::Fatal,
                "logStatusError",
                &format!("{call}: internal error (please report): {text}"),
            );
            Status::Fatal as Fmi2Status
        }
    }
}

unsafe fn slice<'a, T>(p: *const T, n: usize) -> &'a [T] {
    if p.is_null() || n == 0 {
        &[]
    } else {
        unsafe { std::slice::from_raw_parts(p, n) }
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> &'a mut [T] {
    if p.is_null() || n == 0 {
        &mut []
    } else {
        unsafe { std::slice::from_raw_parts_mut(p, n) }
    }
}

unsafe fn text(p: Fmi2String) -> String {
    if p.is_null() {
        String::new()
    } else {
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> Fmi2String {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> Fmi2String {
    c"2.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: Fmi2String,
    fmu_type: c_int,
    guid: Fmi2String,
    resource_location: Fmi2String,
    functions: *const CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: the importer passes a valid struct; it is copied.
    let callbacks = unsafe { *functions };
    let name_text = unsafe { text(instance_name) };
    let name = CString::new(name_text).unwrap_or_default();
    let result = catch_unwind(AssertUnwindSafe(|| {
        let kind = match fmu_type {
            0 => Kind::ModelExchange,
            1 => Kind::CoSimulation,
            t => {
                return Err(Fail::error(format!(
                    "fmuType {t} is neither 0 (ME) nor 1 (CS)"
                )));
            }
        };
        let location = unsafe { text(resource_location) };
        let dir = crate::resources::path_of_uri(&location).ok_or_else(|| {
            Fail::error(format!(
                "fmuResourceLocation `{location}` is not a local file URI"
            ))
        })?;
        Instance::new(kind, &unsafe { text(guid) }, &dir)
    }));
    let fail = match result {
        Ok(Ok(instance)) => {
            let comp = Component {
                name,
                callbacks,
                debug_logging: logging_on != 0,
                instance,
                strings: Vec::new(),
            };
            comp.log(
                Status::Ok,
                "logInfo",
                &format!(
                    "instantiated: {} sheaves, {} variables",
                    comp.instance.table.sheaves,
                    comp.instance.table.variables.len()
                ),
            );
            return Box::into_raw(Box::new(comp)) as Fmi2Component;
        }
        Ok(Err(fail)) => fail.message,
        Err(p) => format!("internal error (please report): {}", panic_text(p.as_ref())),
    };
    log_to(
        &callbacks,
        &name,
        Status::Error,
        "logStatusError",
        &format!("fmi2Instantiate: {fail}"),
    );
    std::ptr::null_mut()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    if !c.is_null() {
        // SAFETY: made by Box::into_raw in fmi2Instantiate; freed once (the importer's duty).
        let _ = catch_unwind(|| drop(unsafe { Box::from_raw(c as *mut Component) }));
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    on: Fmi2Boolean,
    _n: usize,
    _categories: *const Fmi2String,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2SetDebugLogging", |comp| {
            comp.debug_logging = on != 0;
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: f64,
    start_time: f64,
    _stop_time_defined: Fmi2Boolean,
    _stop_time: f64,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2SetupExperiment", |comp| {
            comp.instance.setup_experiment(start_time)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with(c, "fmi2EnterInitializationMode", |comp| {
            comp.instance.enter_initialization()
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with(c, "fmi2ExitInitializationMode", |comp| {
            comp.instance.exit_initialization()?;
            comp.log(
                Status::Ok,
                "logInfo",
                "initialized: the model starts in its compensated steady state",
            );
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    unsafe { with(c, "fmi2Terminate", |comp| comp.instance.terminate()) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with(c, "fmi2Reset", |comp| {
            comp.instance.reset();
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *mut f64,
) -> Fmi2Status {
    unsafe {
        let (vr, value) = (slice(vr, n), slice_mut(value, n));
        with(c, "fmi2GetReal", |comp| comp.instance.get_real(vr, value))
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *const f64,
) -> Fmi2Status {
    unsafe {
        let (vr, value) = (slice(vr, n), slice(value, n));
        with(c, "fmi2SetReal", |comp| comp.instance.set_real(vr, value))
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *mut c_int,
) -> Fmi2Status {
    unsafe {
        let (vr, value) = (slice(vr, n), slice_mut(value, n));
        with(c, "fmi2GetInteger", |comp| {
            for (r, o) in vr.iter().zip(value.iter_mut()) {
                *o = match comp.instance.get_value(*r, Type::Integer)? {
                    Value::Integer(i) => i as c_int,
                    _ => 0,
                };
            }
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *const c_int,
) -> Fmi2Status {
    unsafe {
        let (vr, value) = (slice(vr, n), slice(value, n));
        with(c, "fmi2SetInteger", |comp| {
            for (r, v) in vr.iter().zip(value) {
                comp.instance
                    .set_value(*r, Type::Integer, Value::Integer((*v).into()))?;
            }
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        let (vr, value) = (slice(vr, n), slice_mut(value, n));
        with(c, "fmi2GetBoolean", |comp| {
            for (r, o) in vr.iter().zip(value.iter_mut()) {
                *o = Fmi2Boolean::from(matches!(
                    comp.instance.get_value(*r, Type::Boolean)?,
                    Value::Boolean(true)
                ));
            }
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        let (vr, value) = (slice(vr, n), slice(value, n));
        with(c, "fmi2SetBoolean", |comp| {
            for (r, v) in vr.iter().zip(value) {
                comp.instance
                    .set_value(*r, Type::Boolean, Value::Boolean(*v != 0))?;
            }
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    unsafe {
        let (vr, value) = (slice(vr, n), slice_mut(value, n));
        with(c, "fmi2GetString", |comp| {
            comp.strings.clear();
            for r in vr {
                let s = match comp.instance.get_value(*r, Type::String)? {
                    Value::String(s) => s,
                    other => other.to_string(),
                };
                comp.strings.push(CString::new(s).unwrap_or_default());
            }
            for (o, s) in value.iter_mut().zip(&comp.strings) {
                *o = s.as_ptr();
            }
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    unsafe {
        let (vr, value) = (slice(vr, n), slice(value, n));
        with(c, "fmi2SetString", |comp| {
            for (r, v) in vr.iter().zip(value) {
                comp.instance
                    .set_value(*r, Type::String, Value::String(text(*v)))?;
            }
            Ok(())
        })
    }
}

/// The optional capabilities this FMU does not have (its model description says so).
unsafe fn unsupported(c: Fmi2Component, call: &str) -> Fmi2Status {
    unsafe {
        with(c, call, |_| {
            Err(Fail::error(
                "not supported by this FMU (see modelDescription.xml)",
            ))
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, _s: *mut *mut c_void) -> Fmi2Status {
    unsafe { unsupported(c, "fmi2GetFMUstate") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, _s: *mut c_void) -> Fmi2Status {
    unsafe { unsupported(c, "fmi2SetFMUstate") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: Fmi2Component, _s: *mut *mut c_void) -> Fmi2Status {
    unsafe { unsupported(c, "fmi2FreeFMUstate") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    _s: *mut c_void,
    _size: *mut usize,
) -> Fmi2Status {
    unsafe { unsupported(c, "fmi2SerializedFMUstateSize") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    _s: *mut c_void,
    _bytes: *mut c_char,
    _size: usize,
) -> Fmi2Status {
    unsafe { unsupported(c, "fmi2SerializeFMUstate") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    _bytes: *const c_char,
    _size: usize,
    _s: *mut *mut c_void,
) -> Fmi2Status {
    unsafe { unsupported(c, "fmi2DeSerializeFMUstate") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    _unknown: *const u32,
    _n_unknown: usize,
    _known: *const u32,
    _n_known: usize,
    _dv_known: *const f64,
    _dv_unknown: *mut f64,
) -> Fmi2Status {
    unsafe { unsupported(c, "fmi2GetDirectionalDerivative") }
}

// Model Exchange.

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterEventMode(c: Fmi2Component) -> Fmi2Status {
    unsafe { with(c, "fmi2EnterEventMode", |_| Ok(())) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: Fmi2Component,
    info: *mut EventInfo,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2NewDiscreteStates", |_| {
            // The plant has no discrete states: an event (seabed contact) changes nothing.
            if let Some(info) = info.as_mut() {
                *info = EventInfo {
                    new_discrete_states_needed: 0,
                    terminate_simulation: 0,
                    nominals_of_continuous_states_changed: 0,
                    values_of_continuous_states_changed: 0,
                    next_event_time_defined: 0,
                    next_event_time: 0.0,
                };
            }
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
    unsafe { with(c, "fmi2EnterContinuousTimeMode", |_| Ok(())) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: Fmi2Component,
    _no_set_prior: Fmi2Boolean,
    enter_event_mode: *mut Fmi2Boolean,
    terminate_simulation: *mut Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2CompletedIntegratorStep", |_| {
            for p in [enter_event_mode, terminate_simulation] {
                if let Some(p) = p.as_mut() {
                    *p = 0;
                }
            }
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetTime(c: Fmi2Component, t: f64) -> Fmi2Status {
    unsafe { with(c, "fmi2SetTime", |comp| comp.instance.set_time(t)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: Fmi2Component,
    x: *const f64,
    n: usize,
) -> Fmi2Status {
    unsafe {
        let x = slice(x, n);
        with(c, "fmi2SetContinuousStates", |comp| {
            comp.instance.set_states(x)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: Fmi2Component,
    x: *mut f64,
    n: usize,
) -> Fmi2Status {
    unsafe {
        let x = slice_mut(x, n);
        with(c, "fmi2GetContinuousStates", |comp| comp.instance.states(x))
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: Fmi2Component,
    dx: *mut f64,
    n: usize,
) -> Fmi2Status {
    unsafe {
        let dx = slice_mut(dx, n);
        with(c, "fmi2GetDerivatives", |comp| {
            comp.instance.derivatives(dx)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: Fmi2Component,
    z: *mut f64,
    n: usize,
) -> Fmi2Status {
    unsafe {
        let z = slice_mut(z, n);
        with(c, "fmi2GetEventIndicators", |comp| {
            comp.instance.event_indicators(z)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: Fmi2Component,
    x: *mut f64,
    n: usize,
) -> Fmi2Status {
    unsafe {
        let x = slice_mut(x, n);
        with(c, "fmi2GetNominalsOfContinuousStates", |comp| {
            comp.instance.nominals(x)
        })
    }
}

// Co-Simulation.

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    _vr: *const u32,
    _n: usize,
    _order: *const c_int,
    _value: *const f64,
) -> Fmi2Status {
    unsafe { unsupported(c, "fmi2SetRealInputDerivatives") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const u32,
    _n: usize,
    _order: *const c_int,
    _value: *mut f64,
) -> Fmi2Status {
    unsafe { unsupported(c, "fmi2GetRealOutputDerivatives") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    t: f64,
    h: f64,
    _no_set_prior: Fmi2Boolean,
) -> Fmi2Status {
    unsafe { with(c, "fmi2DoStep", |comp| comp.instance.do_step(t, h)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    unsafe { unsupported(c, "fmi2CancelStep") }
}

/// `fmi2StatusKind`: 0 DoStepStatus, 1 PendingStatus, 2 LastSuccessfulTime, 3 Terminated.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Fmi2Component,
    _kind: c_int,
    value: *mut Fmi2Status,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2GetStatus", |_| {
            if let Some(v) = value.as_mut() {
                *v = Status::Ok as Fmi2Status;
            }
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut f64,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2GetRealStatus", |comp| {
            match (kind, comp.instance.time()) {
                (2, Some(t)) => {
                    if let Some(v) = value.as_mut() {
                        *v = t;
                    }
                    Ok(())
                }
                _ => Err(Fail {
                    status: Status::Discard,
                    message: format!("status kind {kind} is not available"),
                }),
            }
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    _kind: c_int,
    _value: *mut c_int,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2GetIntegerStatus", |_| {
            Err(Fail {
                status: Status::Discard,
                message: "no integer status".into(),
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2GetBooleanStatus", |_| {
            // fmi2Terminated: the FMU never asks to stop.
            if kind == 3
                && let Some(v) = value.as_mut()
            {
                *v = 0;
                return Ok(());
            }
            Err(Fail {
                status: Status::Discard,
                message: format!("status kind {kind} is not available"),
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    _kind: c_int,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2GetStringStatus", |_| {
            Err(Fail {
                status: Status::Discard,
                message: "no string status".into(),
            })
        })
    }
}

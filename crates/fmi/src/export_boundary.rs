//! The C boundary FMI 2.0 (co-simulation and Model Exchange) and FMI 3.0 share: the registry
//! of live handles, the typed handles with their API tag, the panic boundary, the checks of
//! fmi2Instantiate and fmi3Instantiate*, and the checked pointer helpers. The shims of
//! [`export`](crate::export), [`export_me`](crate::export_me) and [`export3`](crate::export3)
//! are built from these pieces and add only what their API names differently.
//!
//! # Why the pointer conversions are sound
//!
//! Every `unsafe` operation of the shims is one of two kinds, argued here once:
//!
//! - **Handles.** An `fmi2Component`, `fmi3Instance`, `fmi2FMUstate` or `fmi3FMUState` is
//!   dereferenced only by `Handles::instance` and `Handles::state`, and only when its
//!   address is in that API's registry (every registered address is a `Box` this module made
//!   and has not freed) and the object there carries that API's tag. A freed, foreign or
//!   never-instantiated handle, or a handle of the other API, is refused before any memory is
//!   touched. The FMI standard forbids using one instance (or state) from two threads at once
//!   and freeing it during a call, so the reference handed out is the only one in use.
//! - **Arguments.** Arrays, out-parameters and strings passed by the importer are valid for
//!   the counts given, for the duration of the call, and not aliased (the FMI standard's
//!   contract, which every `unsafe extern "C"` shim states as its own). `slice`,
//!   `slice_mut`, `out`, `c_string` and `category_names` turn them into references after the NULL check;
//!   a shim calls them in one `unsafe` block per function, naming that contract.
#![allow(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]
#![warn(clippy::undocumented_unsafe_blocks)]

use super::instance::{Api, Component, FmiError, FmuState, Status};
use super::Entry;
use std::any::Any;
use std::cell::Cell;
use std::collections::HashMap;
use std::ffi::{c_char, c_void, CStr};
use std::panic::{self, catch_unwind, AssertUnwindSafe};
use std::sync::{Mutex, MutexGuard, Once};

// ---------------------------------------------------------------------------------------------
// Registry and handles.

/// The live handles of one API: every instance (by address) with the FMU states it created,
/// so that only live handles are ever dereferenced and freeing an instance frees the states a
/// host forgot.
#[derive(Default)]
struct Registry {
    /// Live instance address → addresses of the live FMU states it created.
    instances: HashMap<usize, Vec<usize>>,
    /// Live FMU state address → the instance that created it.
    states: HashMap<usize, usize>,
}

/// What an instance handle points to: the instance, the API's tag, and what that API keeps
/// beside the instance (`X`).
pub(crate) struct Handle<X> {
    tag: u64,
    /// The safe instance.
    pub(crate) instance: Box<dyn Component>,
    /// The API's own part (FMI 3.0: its logger and model entry).
    pub(crate) extra: X,
}

/// What an FMU state handle points to.
pub(crate) struct Saved {
    tag: u64,
    /// The saved state.
    pub(crate) state: FmuState,
}

/// The handles of one API: its registry and its tags (an instance or state of the other API
/// is never in this registry and never carries these tags).
pub(crate) struct Handles<X: 'static> {
    registry: Mutex<Option<Registry>>,
    instance_tag: u64,
    state_tag: u64,
    /// How this API spells the state type in messages (`FMUstate`, `FMUState`).
    state_name: &'static str,
    _extra: std::marker::PhantomData<fn() -> X>,
}

impl<X: 'static> Handles<X> {
    /// The empty registry of an API with these tags.
    pub(crate) const fn new(instance_tag: u64, state_tag: u64, state_name: &'static str) -> Self {
        Handles {
            registry: Mutex::new(None),
            instance_tag,
            state_tag,
            state_name,
            _extra: std::marker::PhantomData,
        }
    }

    /// Runs `f` on the registry; a panic while it was held cannot leave it inconsistent
    /// (every update is one insert or remove), so a poisoned lock is taken over.
    fn with<T>(&self, f: impl FnOnce(&mut Registry) -> T) -> T {
        let mut guard: MutexGuard<'_, Option<Registry>> =
            self.registry.lock().unwrap_or_else(|e| e.into_inner());
        f(guard.get_or_insert_with(Registry::default))
    }

    /// Whether `c` is a live instance of this API.
    pub(crate) fn is_live(&self, c: *mut c_void) -> bool {
        self.with(|r| r.instances.contains_key(&(c as usize)))
    }

    /// A new live instance handle.
    pub(crate) fn adopt(&self, instance: Box<dyn Component>, extra: X) -> *mut c_void {
        let handle = Box::new(Handle {
            tag: self.instance_tag,
            instance,
            extra,
        });
        let c = Box::into_raw(handle) as *mut c_void;
        self.with(|r| r.instances.insert(c as usize, Vec::new()));
        c
    }

    /// The instance behind `c`, if it is a live instance of this API (see the module doc).
    pub(crate) fn instance<'a>(&self, c: *mut c_void) -> Option<&'a mut Handle<X>> {
        if !self.is_live(c) {
            return None;
        }
        // SAFETY: registered addresses are boxed `Handle<X>`s made by `adopt` and not yet
        // freed; the FMI standard forbids concurrent use, so this is the only reference.
        let h = unsafe { &mut *(c as *mut Handle<X>) };
        (h.tag == self.instance_tag).then_some(h)
    }

    /// Frees instance `c` and every state it created that is still live; anything that is not
    /// a live instance of this API is ignored (there is no status to return).
    pub(crate) fn free(&self, c: *mut c_void) {
        let Some(states) = self.with(|r| r.instances.remove(&(c as usize))) else {
            return;
        };
        for s in states {
            self.free_state(s as *mut c_void);
        }
        // SAFETY: `c` was a live instance made by Box::into_raw in `adopt`, now unregistered
        // (no later call can reach it).
        let boxed = unsafe { Box::from_raw(c as *mut Handle<X>) };
        let _ = guarded(move || drop(boxed));
    }

    /// The saved state behind `s`, if it is a live state of this API (see the module doc).
    pub(crate) fn state<'a>(&self, s: *mut c_void) -> Result<&'a mut Saved, FmiError> {
        if s.is_null() {
            return Err(FmiError::Null(self.state_name));
        }
        if !self.with(|r| r.states.contains_key(&(s as usize))) {
            return Err(self.not_live());
        }
        // SAFETY: registered addresses are boxed `Saved`s made by `new_state` and not yet
        // freed; the importer does not use one state from two threads.
        let saved = unsafe { &mut *(s as *mut Saved) };
        if saved.tag == self.state_tag {
            Ok(saved)
        } else {
            Err(FmiError::Invalid(format!(
                "{} is not a state of this FMU",
                self.state_name
            )))
        }
    }

    /// The refusal of a state that is not live.
    pub(crate) fn not_live(&self) -> FmiError {
        FmiError::Invalid(format!(
            "{} is not a live state of this FMU (never created, freed, or foreign)",
            self.state_name
        ))
    }

    /// A new FMU state owned by instance `owner`, registered as live.
    pub(crate) fn new_state(&self, owner: *mut c_void, state: FmuState) -> *mut c_void {
        let s = Box::into_raw(Box::new(Saved {
            tag: self.state_tag,
            state,
        })) as *mut c_void;
        self.with(|r| {
            r.states.insert(s as usize, owner as usize);
            if let Some(owned) = r.instances.get_mut(&(owner as usize)) {
                owned.push(s as usize);
            }
        });
        s
    }

    /// Frees FMU state `s` if it is live (unregistering it first); `false` if it was not.
    pub(crate) fn free_state(&self, s: *mut c_void) -> bool {
        let was_live = self.with(|r| {
            let Some(owner) = r.states.remove(&(s as usize)) else {
                return false;
            };
            if let Some(owned) = r.instances.get_mut(&owner) {
                owned.retain(|&x| x != s as usize);
            }
            true
        });
        if was_live {
            // SAFETY: `s` was live (just unregistered, so no later call can reach it) and was
            // made by Box::into_raw in `new_state`.
            drop(unsafe { Box::from_raw(s as *mut Saved) });
        }
        was_live
    }

    /// fmi2FreeFMUstate / fmi3FreeFMUState once the instance allowed it: frees `*slot` and
    /// sets it to NULL; a NULL slot or a NULL state is ignored.
    pub(crate) fn free_slot(&self, slot: Option<&mut *mut c_void>) -> Result<Status, FmiError> {
        let Some(slot) = slot else {
            return Ok(Status::Ok);
        };
        if slot.is_null() {
            return Ok(Status::Ok);
        }
        if !self.free_state(*slot) {
            return Err(self.not_live());
        }
        *slot = std::ptr::null_mut();
        Ok(Status::Ok)
    }
}

// ---------------------------------------------------------------------------------------------
// Panic boundary.

thread_local! {
    /// Depth of FMI calls on this thread: a panic inside one goes to the importer's logger.
    static IN_FMI_CALL: Cell<u32> = const { Cell::new(0) };
    /// Message of the last panic caught on this thread.
    static LAST_PANIC: Cell<Option<String>> = const { Cell::new(None) };
}

/// Keeps panics inside FMI calls off stderr (their message is logged instead); other panics of
/// the process still reach the previous hook.
pub fn install_panic_hook() {
    static HOOK: Once = Once::new();
    HOOK.call_once(|| {
        let previous = panic::take_hook();
        panic::set_hook(Box::new(move |info| {
            if IN_FMI_CALL.with(Cell::get) > 0 {
                LAST_PANIC.with(|m| m.set(Some(info.to_string())));
            } else {
                previous(info);
            }
        }));
    });
}

/// Runs `f` inside the panic boundary, with the hook diverting panic messages.
pub(crate) fn guarded<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    IN_FMI_CALL.with(|d| d.set(d.get() + 1));
    let result = catch_unwind(AssertUnwindSafe(f));
    IN_FMI_CALL.with(|d| d.set(d.get() - 1));
    result.map_err(|payload: Box<dyn Any + Send>| {
        LAST_PANIC.with(|m| m.take()).unwrap_or_else(|| {
            payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "panic".into())
        })
    })
}

/// One instance function inside the panic boundary: `body`'s status, or after a panic
/// [`Status::Fatal`] with the instance marked unusable (and why logged).
pub(crate) fn call(
    instance: &mut dyn Component,
    api: Api,
    body: impl FnOnce(&mut dyn Component) -> Status,
) -> Status {
    match guarded(|| body(&mut *instance)) {
        Ok(status) => status,
        Err(why) => {
            let _ = guarded(|| instance.set_fatal(api, &why));
            Status::Fatal
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Instantiation.

impl AsRef<Entry> for Entry {
    fn as_ref(&self) -> &Entry {
        self
    }
}

impl AsRef<Entry> for crate::Entry3 {
    fn as_ref(&self) -> &Entry {
        &self.entry
    }
}

/// The instance name: refused unless a non-empty string.
pub(crate) fn instance_name(name: Option<String>) -> Result<String, String> {
    match name {
        Some(n) if !n.is_empty() => Ok(n),
        _ => Err("instanceName must be a non-empty string".into()),
    }
}

/// The model whose GUID is `token` (named `token_name` in messages, as the API calls it), able
/// to run as Model Exchange if asked (`model_exchange`: how the API names that request).
pub(crate) fn find_model<'m, E: AsRef<Entry>>(
    models: &'m [E],
    token_name: &str,
    token: Option<String>,
) -> Result<&'m E, String> {
    let known = || {
        models
            .iter()
            .map(|e| format!("{} {}", e.as_ref().identifier, (e.as_ref().guid)()))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let Some(given) = token else {
        return Err(format!(
            "{token_name} must not be NULL (expected one of: {})",
            known()
        ));
    };
    models
        .iter()
        .find(|e| (e.as_ref().guid)() == given)
        .ok_or_else(|| {
            format!(
                "{token_name} {given} does not match any model of this binary ({}): the \
                 modelDescription.xml belongs to another build",
                known()
            )
        })
}

/// Refuses Model Exchange for a co-simulation-only model (`request`: how the API names it).
pub(crate) fn check_interface(
    entry: &Entry,
    model_exchange: bool,
    request: &str,
) -> Result<(), String> {
    if model_exchange && !entry.model_exchange {
        Err(format!(
            "{} is a co-simulation FMU only: {request} is not supported",
            entry.identifier
        ))
    } else {
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Pointer arguments.

/// `n` elements at `p`; NULL is accepted only for `n == 0`.
///
/// # Safety
/// A non-NULL `p` points to `n` initialised elements valid for the call (the importer's part
/// of the FMI contract).
pub(crate) unsafe fn slice<'a, T>(
    p: *const T,
    n: usize,
    what: &'static str,
) -> Result<&'a [T], FmiError> {
    match n {
        0 => Ok(&[]),
        _ if p.is_null() => Err(FmiError::Null(what)),
        // SAFETY: non-NULL, and valid for `n` elements by this function's contract.
        _ => Ok(unsafe { std::slice::from_raw_parts(p, n) }),
    }
}

/// `n` writable elements at `p`; NULL is accepted only for `n == 0`.
///
/// # Safety
/// A non-NULL `p` points to `n` writable elements valid for the call, not aliased.
pub(crate) unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    what: &'static str,
) -> Result<&'a mut [T], FmiError> {
    match n {
        0 => Ok(&mut []),
        _ if p.is_null() => Err(FmiError::Null(what)),
        // SAFETY: non-NULL, and valid and unaliased for `n` elements by this function's
        // contract.
        _ => Ok(unsafe { std::slice::from_raw_parts_mut(p, n) }),
    }
}

/// A writable out-parameter.
///
/// # Safety
/// A non-NULL `p` points to one writable element valid for the call.
pub(crate) unsafe fn out<'a, T>(p: *mut T, what: &'static str) -> Result<&'a mut T, FmiError> {
    // SAFETY: NULL is checked by `as_mut`; otherwise valid by this function's contract.
    unsafe { p.as_mut() }.ok_or(FmiError::Null(what))
}

/// The text of a C string, `None` for NULL (invalid UTF-8 replaced).
///
/// # Safety
/// A non-NULL `p` is a NUL-terminated string valid for the call.
pub(crate) unsafe fn c_string(p: *const c_char) -> Option<String> {
    // SAFETY: non-NULL, and NUL-terminated by this function's contract.
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

/// The log categories of fmi2SetDebugLogging / fmi3SetDebugLogging.
///
/// # Safety
/// Every non-NULL pointer of `ptrs` is a NUL-terminated string valid for the call.
pub(crate) unsafe fn category_names<'a>(ptrs: &[*const c_char]) -> Result<Vec<&'a str>, FmiError> {
    let mut names = Vec::with_capacity(ptrs.len());
    for &p in ptrs {
        if p.is_null() {
            return Err(FmiError::Null("categories[i]"));
        }
        // SAFETY: non-NULL, and NUL-terminated by this function's contract.
        let name = unsafe { CStr::from_ptr(p) };
        names.push(
            name.to_str()
                .map_err(|_| FmiError::Invalid("category is not UTF-8".into()))?,
        );
    }
    Ok(names)
}

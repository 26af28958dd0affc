//! Long calls: the library works on a thread of its own (and the rayon pool) while the calling
//! thread, GIL released between polls, checks Ctrl-C and calls the progress callback. A
//! cancelled call ends at the library's next progress tick by unwinding with [`Cancelled`]:
//! the library's progress hooks cannot return an error, and every value the unwinding drops
//! is local to the call, so nothing half-done is left behind.

use ballscrew::simulation::{Dynamics, Run};
use ballscrew::solver::SolverError;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering::Relaxed};
use std::sync::{Condvar, Mutex, Once};
use std::time::Duration;

/// How often the calling thread checks Ctrl-C and reports progress.
pub const POLL: Duration = Duration::from_millis(50);

/// The unwinding payload that ends a cancelled call.
pub struct Cancelled;

/// Keeps the panic hook from printing the [`Cancelled`] unwinding (every other panic is
/// reported as before).
pub fn quiet_cancellation() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !info.payload().is::<Cancelled>() {
                previous(info)
            }
        }));
    });
}

/// Progress and cancellation shared by the worker and the calling thread.
pub struct Watch {
    done: AtomicU64,
    cancel: AtomicBool,
    finished: Mutex<bool>,
    wake: Condvar,
}

impl Watch {
    /// One unit of work done; unwinds (to [`run_long`]) once the call is cancelled.
    pub fn tick(&self) {
        self.done.fetch_add(1, Relaxed);
        self.check();
    }

    /// Unwinds once the call is cancelled.
    pub fn check(&self) {
        if self.cancel.load(Relaxed) {
            std::panic::panic_any(Cancelled);
        }
    }
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Calls `progress(done, total)` if given; its exception cancels the call.
fn report(progress: Option<&Bound<'_, PyAny>>, done: u64, total: u64) -> PyResult<()> {
    match progress {
        Some(cb) => cb.call1((done, total)).map(|_| ()),
        None => Ok(()),
    }
}

/// Runs `work` without the GIL. Ctrl-C (KeyboardInterrupt) or an exception of `progress`
/// cancels it and is raised; a panic in the library becomes a RuntimeError.
pub fn run_long<T: Send>(
    py: Python<'_>,
    total: u64,
    progress: Option<&Bound<'_, PyAny>>,
    work: impl FnOnce(&Watch) -> T + Send,
) -> PyResult<T> {
    let watch = Watch {
        done: AtomicU64::new(0),
        cancel: AtomicBool::new(false),
        finished: Mutex::new(false),
        wake: Condvar::new(),
    };
    let (result, interrupt) = std::thread::scope(|s| {
        let w = &watch;
        let handle = s.spawn(move || {
            let r = catch_unwind(AssertUnwindSafe(|| work(w)));
            *w.finished.lock().unwrap_or_else(|e| e.into_inner()) = true;
            w.wake.notify_all();
            r
        });
        let mut interrupt: Option<PyErr> = None;
        loop {
            let finished = py.detach(|| {
                let guard = w.finished.lock().unwrap_or_else(|e| e.into_inner());
                let (guard, _) = w
                    .wake
                    .wait_timeout_while(guard, POLL, |f| !*f)
                    .unwrap_or_else(|e| e.into_inner());
                *guard
            });
            if interrupt.is_none() {
                let checked = py
                    .check_signals()
                    .and_then(|()| report(progress, w.done.load(Relaxed), total));
                if let Err(e) = checked {
                    interrupt = Some(e);
                    w.cancel.store(true, Relaxed);
                }
            }
            if finished {
                break;
            }
        }
        let joined = handle.join();
        (joined, interrupt)
    });
    if let Some(e) = interrupt {
        return Err(e);
    }
    match result {
        Ok(Ok(value)) => Ok(value),
        Ok(Err(payload)) | Err(payload) => Err(PyRuntimeError::new_err(format!(
            "internal error in the ballscrew library: {}",
            panic_text(payload.as_ref())
        ))),
    }
}

/// Runs `step` without the GIL until it says it is done, returning to the calling thread every
/// [`POLL`] for Ctrl-C and `progress(done, total)`. `step` returns (units done, finished). For
/// the binding's own loops, which need no thread of their own.
pub fn run_steps<E: Send>(
    py: Python<'_>,
    total: u64,
    progress: Option<&Bound<'_, PyAny>>,
    mut step: impl FnMut() -> Result<(u64, bool), E> + Send,
) -> PyResult<Result<(), E>> {
    loop {
        let r = py.detach(|| {
            let t0 = std::time::Instant::now();
            loop {
                match step() {
                    Ok((_, false)) if t0.elapsed() < POLL => continue,
                    other => return other,
                }
            }
        });
        let (done, finished) = match r {
            Err(e) => return Ok(Err(e)),
            Ok(d) => d,
        };
        py.check_signals()?;
        report(progress, done, total)?;
        if finished {
            return Ok(Ok(()));
        }
    }
}

/// A time simulation on the output grid `times` (from `sim`'s start at `times[0]`): before
/// each step the inputs of `table` at its start are set (held over the step, as an FMU host
/// sets them), each step limited to `max_ball_evaluations` (the FMU's doStep bound, or
/// `u64::MAX`), a non-finite state refused. The states and excitation phases at every output
/// time; GIL released, Ctrl-C and `progress` between steps.
pub fn run_grid<M, const N: usize, const NI: usize>(
    py: Python<'_>,
    sim: &mut Run<M, N, NI>,
    times: &[f64],
    table: Option<&[[f64; NI]]>,
    max_ball_evaluations: u64,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<(Vec<[f64; N]>, Vec<f64>)>
where
    M: Dynamics<N, NI> + Send,
{
    let n = (times.len() - 1) as u64;
    let mut states = Vec::with_capacity(times.len());
    let mut phases = Vec::with_capacity(times.len());
    states.push(*sim.state());
    phases.push(sim.phase());
    let mut k = 0usize;
    let outcome = run_steps(py, n, progress, || {
        if let Some(u) = table {
            for (i, v) in u[k].iter().enumerate() {
                sim.set_input(i, *v);
            }
        }
        sim.advance_within(times[k + 1], max_ball_evaluations)?;
        if sim.state().iter().any(|v| !v.is_finite()) {
            return Err(SolverError::NonFinite { t: times[k + 1] });
        }
        states.push(*sim.state());
        phases.push(sim.phase());
        k += 1;
        Ok((k as u64, k as u64 == n))
    })?;
    outcome.map_err(|e| crate::args::run_error(format!("at t = {} s: {e}", times[k])))?;
    Ok((states, phases))
}

//! Criterion benches of the C boundary's own cost: the registry lookup that guards every call
//! (`is_live_instance`), and a whole fmi2GetReal of one output through the exported function
//! (registry, panic boundary, state-machine check, table lookup, value). Compare with the
//! 2.7 µs per call that fmpy itself adds (README, Benchmarks).

use ballscrew::fmi::export::*;
use ballscrew::fmi::types::*;
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::ffi::{c_void, CString};
use std::ptr;

unsafe extern "C" fn quiet(
    _env: fmi2ComponentEnvironment,
    _name: fmi2String,
    _status: fmi2Status,
    _category: fmi2String,
    _message: fmi2String,
) {
}

fn instance() -> fmi2Component {
    type Fixed = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
    );
    // SAFETY: the logger reads only its fixed arguments; the variadic tail is never touched.
    let logger = unsafe { std::mem::transmute::<Fixed, fmi2CallbackLogger>(quiet) };
    let functions = fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: ptr::null_mut::<c_void>(),
    };
    let name = CString::new("bench").unwrap();
    let guid = CString::new(ballscrew::fmus::guid()).unwrap();
    // SAFETY: valid strings and callback table for the call.
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            ptr::null(),
            &functions,
            fmi2False,
            fmi2False,
        )
    };
    assert!(!c.is_null());
    // SAFETY: `c` is a live instance.
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2OK);
    }
    c
}

fn boundary(c: &mut Criterion) {
    let inst = instance();
    // A few more live instances, so the lookup is not in a one-entry map.
    let others: Vec<_> = (0..7).map(|_| instance()).collect();
    c.bench_function("registry_lookup", |b| {
        b.iter(|| black_box(is_live_instance(black_box(inst))))
    });
    let vr = [ballscrew::fmus::ballscrew::by_name("z").unwrap().vr];
    let mut value = [0.0];
    c.bench_function("fmi2GetReal_one_output", |b| {
        b.iter(|| {
            // SAFETY: live instance, one reference and one value slot.
            let s = unsafe { fmi2GetReal(black_box(inst), vr.as_ptr(), 1, value.as_mut_ptr()) };
            black_box((s, value[0]))
        })
    });
    for c in others.into_iter().chain([inst]) {
        // SAFETY: live instances made above, freed once.
        unsafe { fmi2FreeInstance(c) };
    }
}

criterion_group!(benches, boundary);
criterion_main!(benches);

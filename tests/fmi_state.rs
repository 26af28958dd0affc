//! FMU state: get/set, serialize/deserialize into another instance, and refusal of damaged
//! buffers.

mod common;

use ballscrew::fmi::export::*;
use ballscrew::fmi::state::{crc32, FORMAT_VERSION};
use ballscrew::fmi::types::fmi2Status;
use common::*;

const H: f64 = 1e-4;

/// An instance mid-run with non-default parameters, inputs, input rates and tunables, so the
/// state holds more than defaults.
fn busy_instance() -> Fmu {
    let fmu = Fmu::new();
    assert_eq!(fmu.setup(0.0, Some(1.0)), OK);
    assert_eq!(
        fmu.set_reals(&[
            ("F_preload", 1500.0),
            ("deflection_angle", 2e-4),
            ("exc_F0", 150.0)
        ]),
        OK
    );
    assert_eq!(fmu.set_integer("ball_layout", 2), OK);
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.exit(), OK);
    fmu.run(0.0, H, 20);
    assert_eq!(
        fmu.set_reals(&[("F_y", 40.0), ("exc_omega", 2500.0), ("zeta_a", 0.05)]),
        OK
    );
    let rate = 1e4;
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr("F_z"), 1, &1, &rate) },
        OK
    );
    fmu.run(20.0 * H, H, 5);
    fmu
}

#[test]
fn get_and_set_state_continue_bit_for_bit() {
    let fmu = busy_instance();
    let saved = fmu.get_state();
    let first = fmu.run(25.0 * H, H, 30);
    assert_eq!(
        fmu.set_real("exc_F0", 999.0),
        OK,
        "changes after the save are undone by the restore"
    );
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, OK);
    assert_eq!(fmu.last_successful_time(), 25.0 * H);
    assert_eq!(fmu.real("exc_F0"), 150.0);
    let second = fmu.run(25.0 * H, H, 30);
    assert_eq!(first, second);
    // Overwriting a state in place, then restoring it, also works.
    let mut slot = saved;
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut slot) }, OK);
    assert_eq!(slot, saved);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, OK);
    assert_eq!(fmu.last_successful_time(), 55.0 * H);
    fmu.free_state(saved);
}

#[test]
fn a_restored_state_recovers_from_a_failed_step() {
    let fmu = Fmu::new();
    assert_eq!(fmu.setup(0.0, None), OK);
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.set_integer("on_invalid", 2), OK);
    assert_eq!(fmu.exit(), OK);
    fmu.run(0.0, H, 2);
    let saved = fmu.get_state();
    // The largest force in range drives the state out of the validity domain within the
    // step; with on_invalid = 2 that is a failed step.
    assert_eq!(fmu.set_real("F_x", 1e9), OK);
    assert_eq!(fmu.step(2.0 * H, H), fmi2Status::fmi2Discard);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, OK);
    assert_eq!(fmu.real("F_x"), 0.0);
    fmu.run(2.0 * H, H, 2);
    fmu.free_state(saved);
}

#[test]
fn serialized_state_continues_bit_for_bit_in_another_instance() {
    let a = busy_instance();
    let saved = a.get_state();
    let bytes = a.serialize(saved);
    assert_eq!(&bytes[..5], b"BSFMU");
    assert_eq!(u16::from_le_bytes([bytes[5], bytes[6]]), FORMAT_VERSION);
    let expected = a.run(25.0 * H, H, 40);

    // A fresh instance, never initialised itself.
    let b = Fmu::new();
    let (status, restored) = b.deserialize(&bytes);
    assert_eq!(status, OK, "{:?}", b.messages());
    assert_eq!(unsafe { fmi2SetFMUstate(b.c, restored) }, OK);
    assert_eq!(b.last_successful_time(), 25.0 * H);
    assert_eq!(
        b.reals(&["F_y", "exc_omega", "zeta_a", "F_preload"]),
        vec![40.0, 2500.0, 0.05, 1500.0]
    );
    assert_eq!(b.integer("ball_layout"), 2);
    assert_eq!(b.run(25.0 * H, H, 40), expected);
    // Serializing the restored state gives the same bytes.
    assert_eq!(b.serialize(restored), bytes);
    b.free_state(restored);
    a.free_state(saved);
}

#[test]
fn state_saved_before_initialization_round_trips() {
    let a = Fmu::new();
    assert_eq!(a.set_real("m", 6.5), OK);
    let saved = a.get_state();
    let bytes = a.serialize(saved);
    let b = Fmu::new();
    let (status, restored) = b.deserialize(&bytes);
    assert_eq!(status, OK);
    assert_eq!(unsafe { fmi2SetFMUstate(b.c, restored) }, OK);
    assert_eq!(b.setup(0.0, None), OK, "restored into Instantiated");
    assert_eq!(b.enter(), OK);
    assert_eq!(b.real("m"), 6.5);
    b.free_state(restored);
    a.free_state(saved);
}

fn refused(fmu: &Fmu, bytes: &[u8], fragment: &str) {
    fmu.clear_log();
    let (status, state) = fmu.deserialize(bytes);
    assert_eq!(status, ERROR, "accepted a damaged buffer ({fragment})");
    assert!(state.is_null());
    assert!(
        fmu.logged(&["fmi2DeSerializeFMUstate", fragment]),
        "{fragment}: {:?}",
        fmu.messages()
    );
}

/// Recomputes the trailing CRC, so a deliberate change passes the checksum.
fn with_crc(mut bytes: Vec<u8>) -> Vec<u8> {
    let n = bytes.len() - 4;
    let crc = crc32(&bytes[..n]);
    bytes[n..].copy_from_slice(&crc.to_le_bytes());
    bytes
}

#[test]
fn truncated_and_corrupted_buffers_are_refused() {
    let a = busy_instance();
    let saved = a.get_state();
    let bytes = a.serialize(saved);
    let fmu = Fmu::new();
    fmu.init();
    refused(&fmu, &[], "truncated");
    refused(&fmu, &bytes[..3], "truncated");
    refused(&fmu, &bytes[..40], "truncated");
    refused(&fmu, &bytes[..bytes.len() / 2], "truncated");
    refused(&fmu, &bytes[..bytes.len() - 1], "truncated");
    let mut longer = bytes.clone();
    longer.push(0);
    refused(&fmu, &longer, "declares");
    for i in [12, 60, bytes.len() / 2, bytes.len() - 20, bytes.len() - 1] {
        let mut bad = bytes.clone();
        bad[i] ^= 0x10;
        refused(&fmu, &bad, "corrupted");
    }
    let mut bad = bytes.clone();
    bad[0] = b'X';
    refused(&fmu, &bad, "magic");
    let mut bad = bytes.clone();
    bad[5] = 99;
    refused(&fmu, &bad, "format version 99");
    let mut bad = bytes.clone();
    bad[12] = b'f';
    refused(&fmu, &with_crc(bad), "GUID");
    // A consistent checksum over impossible content: a NaN parameter.
    let mut bad = bytes.clone();
    bad[50..58].copy_from_slice(&f64::NAN.to_le_bytes());
    refused(&fmu, &with_crc(bad), "not finite");
    // The instance is untouched and runs on.
    fmu.run(0.0, H, 3);
    a.free_state(saved);
}

#[test]
fn foreign_and_null_state_pointers() {
    let fmu = Fmu::new();
    fmu.init();
    let mut not_a_state = [0u64; 16];
    let p = not_a_state.as_mut_ptr() as *mut std::ffi::c_void;
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, p) }, ERROR);
    assert!(fmu.logged(&["not a live state of this FMU"]));
    let mut null: *mut std::ffi::c_void = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi2FreeFMUstate(fmu.c, &mut null) },
        OK,
        "freeing NULL is a no-op"
    );
    let saved = fmu.get_state();
    let bytes = fmu.serialize(saved);
    let mut small = vec![0u8; bytes.len() - 1];
    assert_eq!(
        unsafe {
            fmi2SerializeFMUstate(
                fmu.c,
                saved,
                small.as_mut_ptr() as *mut ballscrew::fmi::types::fmi2Byte,
                small.len(),
            )
        },
        ERROR
    );
    assert!(fmu.logged(&["too small"]));
    fmu.free_state(saved);
}

#[test]
fn crc32_matches_zlib() {
    assert_eq!(crc32(b""), 0);
    assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
    assert_eq!(
        crc32(b"The quick brown fox jumps over the lazy dog"),
        0x414F_A339
    );
}

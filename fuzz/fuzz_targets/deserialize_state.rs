//! fmi2DeSerializeFMUstate on all six models. The first byte chooses the model (its low seven
//! bits) and whether the harness recomputes the length and CRC-32 after the fuzzer's change
//! (its top bit), so that mutations reach the field checks behind the checksum, as a
//! deliberate tamperer's would.
#![no_main]

use ballscrew::fmi::state::crc32;
use ballscrew_fuzz::{Fmu, IDENTIFIERS};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((&head, body)) = data.split_first() else {
        return;
    };
    let m = (head & 0x7f) as usize % IDENTIFIERS.len();
    let mut bytes = body.to_vec();
    if head & 0x80 != 0 && bytes.len() >= 15 {
        let n = bytes.len() as u32;
        bytes[7..11].copy_from_slice(&n.to_le_bytes());
        let k = bytes.len() - 4;
        let crc = crc32(&bytes[..k]);
        bytes[k..].copy_from_slice(&crc.to_le_bytes());
    }
    let mut fmu = Fmu::new(m);
    if fmu.restore(&bytes) {
        // An accepted state must run on without a non-finite output behind fmi2OK.
        unsafe {
            let mut t = 0.0;
            ballscrew::fmi::export::fmi2GetRealStatus(
                fmu.c,
                ballscrew::fmi::types::fmi2LastSuccessfulTime,
                &mut t,
            );
            let st = ballscrew::fmi::export::fmi2DoStep(fmu.c, t, 1e-4, 1);
            if st == ballscrew::fmi::types::fmi2Status::fmi2OK {
                fmu.check_reals();
            }
        }
    }
});

//! The FRF CSV reader (`ballscrew identify` input): any text is parsed without a panic; what
//! it accepts has finite, non-negative, strictly increasing frequencies, one finite value per
//! frequency, and writes and reads back to the same numbers.
#![no_main]

use ballscrew::identify::frf_csv::{parse, write};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(frf) = parse(text) {
        let f = &frf.frequency_hz;
        assert!(f.iter().all(|x| x.is_finite() && *x >= 0.0));
        assert!(f.windows(2).all(|w| w[0] < w[1]));
        let mag = frf.magnitude();
        assert_eq!(mag.len(), f.len());
        assert!(mag.iter().all(|m| m.is_finite()), "{mag:?}");
        let again = parse(&write(&frf, &[])).expect("a written FRF reads back");
        assert_eq!(again.frequency_hz, frf.frequency_hz);
        assert_eq!(again.magnitude(), mag);
    }
});

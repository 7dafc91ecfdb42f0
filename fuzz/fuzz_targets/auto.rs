//! Fuzz target: auto-detection (empty, image, binary, zip, WCON, JSON, DLC, long CSV) and the
//! whole `pca` pipeline on arbitrary bytes, with few points so that each run stays fast. Any
//! panic is a bug; an internal error on such input is one too.
#![no_main]
use geophase::kinematics::{analyze, PcaOptions};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let opts = PcaOptions {
        points: 8,
        ..Default::default()
    };
    if let Err(e) = analyze(&[("fuzz.input".to_string(), data)], &opts) {
        assert!(e.is_input_error(), "internal error on input: {e}");
    }
});

//! Fuzz target: the dlc reader on arbitrary bytes (format forced to Dlc), then the structural
//! checks. Any panic is a bug; errors are the expected answer to garbage.
#![no_main]
use geophase::kinematics::midline::{self, Format, ReadOptions};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let opts = ReadOptions {
        min_likelihood: 0.6,
        ..Default::default()
    };
    if let Ok(files) = midline::read_bytes("fuzz.dlc", data, Some(Format::Dlc), &opts) {
        for f in files {
            let _ = midline::check_point_counts(&f.trials);
        }
    }
});

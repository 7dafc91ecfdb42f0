//! Fuzz target: the HDF5 layer and the pose readers (DeepLabCut table and its pickled labels,
//! SLEAP analysis and .slp, Tierpsy, NWB, WormPose) on arbitrary bytes behind the HDF5
//! signature, through the whole `pca` pipeline with few points. Any panic is a bug; an
//! internal error on such input is one too.
#![no_main]
use geophase::kinematics::{analyze, PcaOptions};

const SIGNATURE: &[u8] = b"\x89HDF\r\n\x1a\n";

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    // Seeds are real HDF5 files; mutations that break the signature would only test the sniffer.
    let mut bytes = SIGNATURE.to_vec();
    bytes.extend_from_slice(data.strip_prefix(SIGNATURE).unwrap_or(data));
    let opts = PcaOptions {
        points: 8,
        ..Default::default()
    };
    if let Err(e) = analyze(&[("fuzz.h5".to_string(), bytes.as_slice())], &opts) {
        assert!(e.is_input_error(), "internal error on input: {e}");
    }
});

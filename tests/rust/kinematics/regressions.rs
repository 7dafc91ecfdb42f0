//! Replays the fuzzing regression corpus (`fuzz/regressions/`, every input that ever crashed a
//! reader plus a few seeds) through the auto-detecting reader and the whole `pca` pipeline:
//! each must return Ok or an input error, never panic; the known-bad ones must give the
//! error they were fixed to give.

use geophase::kinematics::{analyze, PcaOptions};
use geophase::Error;

/// (file, what its error must start with after the file name).
/// `sleap-bytes-beyond-limit.h5` (written with h5py): 10⁷ × 1 × 2 × 2 unsigned bytes, none
/// written (fill value), 2 KiB on disk: 40 MB stored, within the 256 MiB read limit, but
/// 320 MB (305 MiB) as `f64`, beyond it.
const KNOWN_BAD: [(&str, &str); 8] = [
    (
        "sleap-bytes-beyond-limit.h5",
        ": dataset `/tracks`: holds 40000000 values, 305 MiB as numbers, beyond the read limit of 256 MiB",
    ),
    ("multibyte-at-4096.wcon", ":1: invalid JSON"),
    (
        "nwb-groups-linking-back.nwb",
        ": more than 4096 groups to search for PoseEstimation, reached at `",
    ),
    (
        "sleap-extent-beyond-maximum.h5",
        ": dataset `/tracks`: has extent [1, 2, 2, 2097155] beyond its declared maximum [1, 2, 2, 3]",
    ),
    ("png-named.csv", " is a PNG image, not a midline file"),
    ("overflow-1.5e150.csv", ":3: field `x`: 1.5e150 is beyond"),
    (
        "nul-after-probe.csv",
        ":322: field `x`: `1\\u{0}` is not a number",
    ),
    ("empty.wcon", " is empty, not a midline file"),
];

#[test]
fn every_regression_input_is_refused_or_read_without_panic() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../fuzz/regressions");
    let mut seen = 0;
    let mut entries: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for path in entries {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        if name.ends_with(".md") {
            continue;
        }
        let bytes = std::fs::read(&path).unwrap();
        let result = analyze(&[(name.clone(), bytes)], &PcaOptions::default());
        if let Err(e) = &result {
            assert!(e.is_input_error(), "{name}: internal error {e}");
            assert!(!matches!(e, Error::Internal(_)));
        }
        if let Some((_, want)) = KNOWN_BAD.iter().find(|k| k.0 == name) {
            let e = result.expect_err(&name).to_string();
            assert!(e.starts_with(&format!("{name}{want}")), "{name}: {e}");
        }
        seen += 1;
    }
    assert!(
        seen >= KNOWN_BAD.len(),
        "regression corpus missing: {seen} files in {}",
        dir.display()
    );
}

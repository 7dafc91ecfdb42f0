//! Replays the fuzzing regression corpus (`fuzz/regressions/`, every input that ever crashed a
//! reader plus a few seeds) through the auto-detecting reader and the whole `pca` pipeline:
//! each must return Ok or an input error, never panic; the known-bad ones must give the
//! error they were fixed to give.

use geophase::kinematics::{analyze, PcaOptions};
use geophase::Error;

/// (file, what its error must start with after the file name).
const KNOWN_BAD: [(&str, &str); 5] = [
    ("multibyte-at-4096.wcon", ":1: invalid JSON"),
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

//! Foreign files users really have, on the real data in `../shared/data`: zipped WCON (made
//! at test time with the usual `zip` tool, else Python's zipfile), DeepLabCut likelihoods and
//! the plausibility warnings on data that is not a midline.

use geophase::kinematics::midline::{self, dlc, ReadOptions};
use geophase::kinematics::{analyze, PcaOptions};
use std::path::{Path, PathBuf};
use std::process::Command;

fn shared(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../shared/data")
        .join(rel)
}

/// Zips `src` into `dir/<name>.zip` with `zip -j` (or Python's zipfile where `zip` is absent).
fn zip_file(src: &Path, dir: &Path) -> PathBuf {
    let out = dir.join(format!(
        "{}.zip",
        src.file_name().unwrap().to_string_lossy()
    ));
    let zipped = Command::new("zip")
        .arg("-j")
        .arg("-q")
        .arg(&out)
        .arg(src)
        .status()
        .is_ok_and(|s| s.success());
    if !zipped {
        let script = "import sys, zipfile, os\nwith zipfile.ZipFile(sys.argv[1], 'w', zipfile.ZIP_DEFLATED) as z: z.write(sys.argv[2], os.path.basename(sys.argv[2]))";
        let ok = Command::new("python3")
            .args(["-c", script])
            .arg(&out)
            .arg(src)
            .status()
            .is_ok_and(|s| s.success());
        assert!(ok, "neither `zip` nor python3 could make {}", out.display());
    }
    out
}

#[test]
fn zipped_wcon_examples_load_exactly_as_their_unzipped_twins() {
    let dir = std::env::temp_dir().join(format!("geophase-zip-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut compared = 0;
    for folder in ["wcon_examples_trackercommons", "lamprey_midline_tytell"] {
        for entry in std::fs::read_dir(shared(folder)).unwrap() {
            let src = entry.unwrap().path();
            if src.extension().is_none_or(|e| e != "wcon") {
                continue;
            }
            let name = src.file_name().unwrap().to_string_lossy().to_string();
            let plain = std::fs::read(&src).unwrap();
            let zipped = std::fs::read(zip_file(&src, &dir)).unwrap();
            // Same file name for both, so that trial names (`file:id`) agree too.
            let a = midline::read_bytes(&name, &plain, None, &ReadOptions::default());
            let b = midline::read_bytes(&name, &zipped, None, &ReadOptions::default());
            assert_eq!(a, b, "{name}: zipped and plain differ");
            compared += 1;
        }
    }
    std::fs::remove_dir_all(&dir).ok();
    // Six tracker-commons examples and the lamprey WCON.
    assert_eq!(compared, 7);
}

#[test]
fn zipped_lamprey_gives_the_same_pca() {
    let dir = std::env::temp_dir().join(format!("geophase-zip-pca-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let src = shared("lamprey_midline_tytell/lamprey_midline.wcon");
    let zipped = std::fs::read(zip_file(&src, &dir)).unwrap();
    std::fs::remove_dir_all(&dir).ok();
    let plain = std::fs::read(&src).unwrap();
    let opts = PcaOptions::default();
    let a = analyze(&[("lamprey.wcon".to_string(), plain)], &opts).unwrap();
    let b = analyze(&[("lamprey.wcon".to_string(), zipped)], &opts).unwrap();
    assert_eq!(
        serde_json::to_string(&a).unwrap(),
        serde_json::to_string(&b).unwrap()
    );
}

#[test]
fn dlc_likelihood_default_drops_and_counts() {
    // The network output's likelihoods lie in 0.43–0.61 (README of the data folder), so the
    // DLC default of 0.6 drops nearly all of them, and says so.
    let path =
        shared("dlc_format_examples/reachingvideo1shortDLC_resnet50_TESTNov4shuffle1_10.csv");
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(
        PcaOptions::default().min_likelihood,
        dlc::DEFAULT_MIN_LIKELIHOOD
    );
    let files = [("reach.csv".to_string(), bytes)];
    let e = analyze(&files, &PcaOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("at least 2 frames are needed (found 0 usable of 12"),
        "{e}"
    );
    assert!(e.contains("points were below min_likelihood 0.6"), "{e}");
    let all = analyze(
        &files,
        &PcaOptions {
            min_likelihood: 0.0,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(
        (all.frames_used, all.points_dropped_low_likelihood),
        (12, 0)
    );
    // The count is exactly the likelihood cells below 0.6, counted here from the text.
    let text = String::from_utf8(files[0].1.clone()).unwrap();
    let low = text
        .lines()
        .skip(3)
        .flat_map(|l| {
            l.split(',')
                .skip(1)
                .skip(2)
                .step_by(3)
                .map(|c| c.parse::<f64>().unwrap())
                .collect::<Vec<_>>()
        })
        .filter(|&l| l < dlc::DEFAULT_MIN_LIKELIHOOD)
        .count();
    let (_, dropped) = dlc::read_counted("reach.csv", &text, dlc::DEFAULT_MIN_LIKELIHOOD).unwrap();
    assert!(low > 0);
    assert_eq!(dropped, low);
}

#[test]
fn a_mouse_is_not_an_undulatory_midline() {
    // Four mouse body parts (snout, ears, tail base): the modes are no sines.
    let bytes = std::fs::read(shared("dlc_format_examples/CollectedData_Pranav.csv")).unwrap();
    let rep = analyze(&[("mouse.csv".to_string(), bytes)], &PcaOptions::default()).unwrap();
    assert!(
        rep.warnings
            .iter()
            .any(|w| w.contains("not an undulatory midline?")),
        "{:?}",
        rep.warnings
    );
}

#[test]
fn real_midlines_have_no_warning() {
    for rel in [
        "lamprey_midline_tytell/lampreydata.csv",
        "lamprey_midline_tytell/lamprey_midline.wcon",
    ] {
        let bytes = std::fs::read(shared(rel)).unwrap();
        let rep = analyze(&[(rel.to_string(), bytes)], &PcaOptions::default()).unwrap();
        assert!(rep.warnings.is_empty(), "{rel}: {:?}", rep.warnings);
    }
}

#[test]
fn mm_and_px_files_together_are_warned_about() {
    let files: Vec<(String, Vec<u8>)> = [
        "lamprey_midline_tytell/lampreydata.csv",
        "wormpose_sample_skeletons/skeletons_long.csv",
    ]
    .iter()
    .map(|r| (r.to_string(), std::fs::read(shared(r)).unwrap()))
    .collect();
    let rep = analyze(&files, &PcaOptions::default()).unwrap();
    assert!(
        rep.warnings
            .iter()
            .any(|w| w.contains("files disagree in length units")),
        "{:?}",
        rep.warnings
    );
}

/// A DeepLabCut network output of a travelling wave (9 body parts, 30 frames) whose middle
/// part is rated 0.3 in every third frame and whose tail tip is rated 0.3 in frame 1.
fn network_output() -> Vec<u8> {
    let (parts, frames) = (9, 30);
    let mut text = String::from("scorer");
    for _ in 0..parts * 3 {
        text.push_str(",net");
    }
    text.push_str("\nbodyparts");
    for j in 0..parts {
        text.push_str(&format!(",p{j},p{j},p{j}"));
    }
    text.push_str("\ncoords");
    for _ in 0..parts {
        text.push_str(",x,y,likelihood");
    }
    for k in 0..frames {
        text.push_str(&format!("\n{k}"));
        for j in 0..parts {
            let s = j as f64 / (parts - 1) as f64;
            let y = 0.1 * (2.0 * std::f64::consts::PI * (s - k as f64 / 10.0)).sin();
            let low = (j == parts / 2 && k % 3 == 0) || (j == parts - 1 && k == 1);
            let l = if low { 0.3 } else { 0.95 };
            text.push_str(&format!(",{:.6},{y:.6},{l}", 100.0 * s));
        }
    }
    text.into_bytes()
}

#[test]
fn a_low_rated_interior_point_is_bridged_and_a_low_rated_end_drops_its_frame() {
    let files = [("net.csv".to_string(), network_output())];
    let r = analyze(&files, &PcaOptions::default()).unwrap();
    // Frames 0, 3, …, 27 lose the middle part (10 points, bridged); frame 1 its tail tip.
    assert_eq!(r.points_dropped_low_likelihood, 11);
    assert_eq!(r.points_bridged, 10);
    assert_eq!((r.frames_used, r.frames_missing), (29, 1));
    assert!(
        r.warnings
            .iter()
            .any(|w| w.starts_with("10 missing points in 10 frames filled")),
        "{:?}",
        r.warnings
    );
    // A likelihood threshold of 0 keeps every point: nothing to bridge, no warning.
    let all = analyze(
        &files,
        &PcaOptions {
            min_likelihood: 0.0,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!((all.points_bridged, all.frames_used), (0, 30));
    assert!(all.warnings.iter().all(|w| !w.contains("filled")));
}

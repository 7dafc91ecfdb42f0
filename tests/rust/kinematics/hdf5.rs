//! HDF5 pose files on the real data in `../shared/data/hdf5_examples` (see the README there
//! for what each file is): every file loads or is refused with a reason, and each file that
//! has a twin in another format loads exactly as the twin.

use geophase::kinematics::midline::{read_bytes, Format, Loaded, ReadOptions, Trial};
use geophase::kinematics::{analyze, PcaOptions};
use std::path::{Path, PathBuf};

fn shared(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../shared/data")
        .join(rel)
}

fn bytes(rel: &str) -> Vec<u8> {
    std::fs::read(shared(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

fn load_with(rel: &str, opts: &ReadOptions) -> geophase::Result<Loaded> {
    read_bytes(rel, &bytes(rel), None, opts).map(|mut l| l.remove(0))
}

fn load(rel: &str) -> Loaded {
    load_with(
        rel,
        &ReadOptions {
            min_likelihood: 0.6,
            ..Default::default()
        },
    )
    .unwrap_or_else(|e| panic!("{e}"))
}

fn points(t: &Trial) -> Vec<(f64, Vec<Option<[f64; 2]>>)> {
    t.frames
        .iter()
        .map(|f| (f.frame, f.points.clone()))
        .collect()
}

fn pca(rel: &str) -> geophase::kinematics::PcaReport {
    analyze(&[(rel.to_string(), bytes(rel))], &PcaOptions::default())
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Same PCA: counts equal, body length and the variance fractions and modes to 1e-12
/// (the twins hold the same doubles, so only summation order could differ).
fn same_pca(a: &str, b: &str) {
    let (x, y) = (pca(a), pca(b));
    assert_eq!(
        (x.frames_total, x.frames_used, x.points),
        (y.frames_total, y.frames_used, y.points),
        "{a} vs {b}"
    );
    assert!(
        (x.body_length - y.body_length).abs() <= 1e-12 * y.body_length,
        "{} vs {}",
        x.body_length,
        y.body_length
    );
    for (u, v) in x.variance_fraction.iter().zip(&y.variance_fraction) {
        assert!((u - v).abs() < 1e-12, "variance {u} vs {v}");
    }
    for (m, n) in x.modes.iter().zip(&y.modes) {
        assert!(
            m.iter().zip(n).all(|(p, q)| (p - q).abs() < 1e-12),
            "modes differ"
        );
    }
}

#[test]
fn every_shared_hdf5_file_loads_or_is_refused_with_a_reason() {
    // (file, layout, trials, frames of the first trial, points, units, fps), from the files
    // themselves (h5py listing) and shared/data/README.md.
    type Expected = (
        &'static str,
        &'static str,
        usize,
        usize,
        usize,
        &'static str,
        Option<f64>,
    );
    let table: [Expected; 9] = [
        (
            "dlc_CollectedData_Pranav.h5",
            "DeepLabCut HDF5",
            1,
            116,
            4,
            "px",
            None,
        ),
        (
            "sleap_centered_pair_standard.analysis.h5",
            "SLEAP analysis HDF5",
            27,
            1100,
            24,
            "px",
            None,
        ),
        (
            "sleap_simple_matlab.analysis.h5",
            "SLEAP analysis HDF5",
            1,
            3,
            2,
            "px",
            None,
        ),
        (
            "sleap_centered_pair_predictions.slp",
            "SLEAP .slp",
            27,
            1100,
            24,
            "px",
            None,
        ),
        ("sleap_typical.slp", "SLEAP .slp", 3, 1, 2, "px", None),
        (
            "tierpsy_featuresN.hdf5",
            "Tierpsy featuresN HDF5",
            1,
            1000,
            52,
            "µm",
            Some(30.0),
        ),
        (
            "tierpsy_skeletons.hdf5",
            "Tierpsy skeletons HDF5",
            1,
            1000,
            52,
            "px",
            Some(30.0),
        ),
        (
            "0.3.0_poseestimation_one_camera.nwb",
            "NWB ndx-pose",
            1,
            10,
            2,
            "px",
            None,
        ),
        (
            "wormpose_features.h5",
            "WormPose HDF5",
            1,
            1000,
            52,
            "px",
            Some(15.0),
        ),
    ];
    for (name, layout, trials, frames, pts, units, fps) in table {
        let l = load(&format!("hdf5_examples/{name}"));
        assert!(matches!(l.format, Format::Hdf5(_)), "{name}");
        assert_eq!(l.format.name(), layout, "{name}");
        assert_eq!(l.trials.len(), trials, "{name}");
        assert_eq!(l.trials[0].frames.len(), frames, "{name}");
        assert!(
            l.trials
                .iter()
                .flat_map(|t| &t.frames)
                .all(|f| f.points.len() == pts),
            "{name}"
        );
        assert_eq!(l.units.as_deref(), Some(units), "{name}");
        assert_eq!(l.fps, fps, "{name}");
    }
    // The three 2-node files load, and the PCA refuses them for their point count.
    for name in [
        "sleap_simple_matlab.analysis.h5",
        "sleap_typical.slp",
        "0.3.0_poseestimation_one_camera.nwb",
    ] {
        let rel = format!("hdf5_examples/{name}");
        let e = analyze(&[(rel.clone(), bytes(&rel))], &PcaOptions::default())
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("2 points per frame, at least 4 are needed"),
            "{e}"
        );
    }
    // A truncated file is refused with its name, never a panic: cut in the superblock, in the
    // object headers, and in the middle of the skeletons. (A cut in the last bytes only loses
    // part of `/width`, which the reader does not read, so that file still loads.)
    let whole = bytes("hdf5_examples/wormpose_features.h5");
    for cut in [16, 512, whole.len() / 2] {
        let e = read_bytes("cut.h5", &whole[..cut], None, &ReadOptions::default()).unwrap_err();
        assert!(
            e.is_input_error() && e.to_string().starts_with("cut.h5"),
            "{e}"
        );
    }
}

#[test]
fn dlc_h5_loads_as_its_csv_twin() {
    let h5 = load("hdf5_examples/dlc_CollectedData_Pranav.h5");
    let csv = load("dlc_format_examples/CollectedData_Pranav.csv");
    assert_eq!(h5.trials.len(), csv.trials.len());
    assert_eq!(points(&h5.trials[0]), points(&csv.trials[0]));
    assert_eq!(
        h5.nodes.as_deref(),
        Some(&["snout", "leftear", "rightear", "tailbase"].map(String::from)[..])
    );
    same_pca(
        "hdf5_examples/dlc_CollectedData_Pranav.h5",
        "dlc_format_examples/CollectedData_Pranav.csv",
    );
}

#[test]
fn wormpose_h5_loads_as_its_csv_twin() {
    let h5 = load("hdf5_examples/wormpose_features.h5");
    let csv = load("wormpose_sample_skeletons/skeletons_long.csv");
    assert_eq!(points(&h5.trials[0]), points(&csv.trials[0]));
    same_pca(
        "hdf5_examples/wormpose_features.h5",
        "wormpose_sample_skeletons/skeletons_long.csv",
    );
    // The file's `framerate` (15 Hz) gives the times.
    assert_eq!(h5.trials[0].frames[30].t, Some(2.0));
}

#[test]
fn tierpsy_micrometres_are_pixels_times_microns_per_pixel() {
    let um = load("hdf5_examples/tierpsy_featuresN.hdf5");
    let px = load("hdf5_examples/tierpsy_skeletons.hdf5");
    // make_tierpsy.py: float32 pixels × 4 µm/px stored as float32, exact (a power of 2).
    let scaled: Vec<_> = points(&px.trials[0])
        .into_iter()
        .map(|(f, p)| {
            (
                f,
                p.into_iter()
                    .map(|q| q.map(|[x, y]| [4.0 * x, 4.0 * y]))
                    .collect::<Vec<_>>(),
            )
        })
        .collect();
    assert_eq!(points(&um.trials[0]), scaled);
    // And the skeletons file holds the WormPose skeletons (float64 → float32).
    let wp = load("hdf5_examples/wormpose_features.h5");
    for (a, b) in px.trials[0].frames.iter().zip(&wp.trials[0].frames) {
        for (p, q) in a.points.iter().zip(&b.points) {
            assert_eq!(p.is_some(), q.is_some());
            if let (Some(p), Some(q)) = (p, q) {
                assert!(
                    (p[0] - q[0]).abs() <= 1e-5 * q[0].abs()
                        && (p[1] - q[1]).abs() <= 1e-5 * q[1].abs()
                );
            }
        }
    }
}

#[test]
fn slp_predictions_load_as_the_analysis_file_exported_from_them() {
    let slp = load("hdf5_examples/sleap_centered_pair_predictions.slp");
    let ana = load("hdf5_examples/sleap_centered_pair_standard.analysis.h5");
    assert_eq!(slp.nodes, ana.nodes);
    assert_eq!(slp.trials.len(), ana.trials.len());
    for t in &ana.trials {
        let name = t.name.rsplit(':').next().unwrap();
        let s = slp
            .trials
            .iter()
            .find(|s| s.name.rsplit(':').next() == Some(name))
            .unwrap_or_else(|| panic!("track {name}"));
        assert_eq!(points(s), points(t), "track {name}");
    }
    same_pca(
        "hdf5_examples/sleap_centered_pair_predictions.slp",
        "hdf5_examples/sleap_centered_pair_standard.analysis.h5",
    );
}

#[test]
fn sleap_matlab_order_is_read_through_its_dims() {
    // tracks (track, xy, node, frame) = (1, 2, 2, 3) starts 100, 101, 102 (x of node 0 in
    // frames 0, 1, 2), 150, 151, 152 (x of node 1); y follows, starting at 200.
    let l = load("hdf5_examples/sleap_simple_matlab.analysis.h5");
    let f = &l.trials[0].frames;
    assert_eq!(f[0].points[0], Some([100.0, 200.0]));
    assert_eq!(f[1].points[0].map(|p| p[0]), Some(101.0));
    assert_eq!(f[2].points[1].map(|p| p[0]), Some(152.0));
}

#[test]
fn nodes_pick_and_order_body_parts() {
    let opts = ReadOptions {
        nodes: Some(vec!["tailbase".into(), "snout".into()]),
        ..Default::default()
    };
    let mut l = load("hdf5_examples/dlc_CollectedData_Pranav.h5");
    let full = points(&l.trials[0]);
    geophase::kinematics::midline::select_nodes(&mut l, opts.nodes.as_ref().unwrap()).unwrap();
    assert_eq!(
        l.trials[0].frames[0].points,
        vec![full[0].1[3], full[0].1[0]]
    );
    let e = geophase::kinematics::midline::select_nodes(&mut l, &["tail".into()])
        .unwrap_err()
        .to_string();
    assert!(e.contains("has no node `tail`"), "{e}");
    // The DeepLabCut CSV twin names the same body parts, so `nodes` picks the same points.
    let mut twin = load("dlc_format_examples/CollectedData_Pranav.csv");
    assert_eq!(
        twin.nodes,
        load("hdf5_examples/dlc_CollectedData_Pranav.h5").nodes
    );
    geophase::kinematics::midline::select_nodes(&mut twin, opts.nodes.as_ref().unwrap()).unwrap();
    assert_eq!(points(&twin.trials[0]), points(&l.trials[0]));
    let mut csv = load("wormpose_sample_skeletons/skeletons_long.csv");
    assert!(geophase::kinematics::midline::select_nodes(&mut csv, &["a".into()]).is_err());
}

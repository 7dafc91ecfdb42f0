//! Readers on the real files of the shared data folder, and format round trips.

use super::data;
use geophase::kinematics::midline::{self, Format, ReadOptions};
use geophase::kinematics::{analyze, PcaOptions};

fn read(rel: &str, format: Format) -> Vec<midline::Trial> {
    let (name, text) = data(rel);
    assert_eq!(
        Format::detect(&name, &text),
        format,
        "{rel} detected as {format:?}"
    );
    midline::read(&name, &text, None, &ReadOptions::default())
        .unwrap_or_else(|e| panic!("{rel}: {e}"))
}

#[test]
fn lamprey_wcon_matches_csv() {
    let csv = analyze(
        &[data("lamprey_midline_tytell/lampreydata.csv")],
        &PcaOptions::default(),
    )
    .unwrap();
    let wcon = analyze(
        &[data("lamprey_midline_tytell/lamprey_midline.wcon")],
        &PcaOptions::default(),
    )
    .unwrap();
    eprintln!(
        "wcon lamprey: {} {} {} L {} vf {:?}",
        wcon.frames_total,
        wcon.frames_used,
        wcon.frames_missing,
        wcon.body_length,
        &wcon.variance_fraction[..3]
    );
    // Same 80 frames (README), the first two without coordinates (`null` in the WCON).
    assert_eq!(
        (wcon.frames_total, wcon.frames_missing, wcon.frames_used),
        (80, 2, 78)
    );
    // The WCON rounds coordinates to 1 µm (3 decimals of mm) against ~1e-12 in the CSV;
    // at 20 points over 154 mm that moves κ by ≲ 1e-3/(7.7 mm)² relative to the signal
    // ~ 2π/154 mm⁻¹ … hence agreement to 1e-3 in length and 5e-3 in variance fractions.
    assert!((wcon.body_length - csv.body_length).abs() < 1e-3 * csv.body_length);
    for (a, b) in wcon
        .variance_fraction
        .iter()
        .zip(&csv.variance_fraction)
        .take(3)
    {
        assert!((a - b).abs() < 5e-3, "{a} vs {b}");
    }
}

#[test]
fn wcon_examples_load() {
    let dir = "wcon_examples_trackercommons/";
    // spine.wcon: one worm, one frame, 5 points (its own comments).
    let t = read(&format!("{dir}spine.wcon"), Format::Wcon);
    assert_eq!(t.len(), 1);
    assert_eq!(t[0].frames[0].points.len(), 5);
    assert_eq!(t[0].frames[0].points[2], Some([2.0, 1.7]));
    // intermediate.wcon: worms 1 (two records, merged) and 2.
    let t = read(&format!("{dir}intermediate.wcon"), Format::Wcon);
    assert_eq!(
        t.iter().map(|t| t.frames.len()).collect::<Vec<_>>(),
        vec![2, 1]
    );
    // offset_and_centroid.wcon: x + ox, y + oy (same units, mm): worm 1 point 0 = (4.5+2, 4.3+4).
    let t = read(&format!("{dir}offset_and_centroid.wcon"), Format::Wcon);
    let p = t[0].frames[0].points[0].unwrap();
    assert!(
        (p[0] - 6.5).abs() < 1e-12 && (p[1] - 8.3).abs() < 1e-12,
        "{p:?}"
    );
    // minimax.wcon: y in metres → ×1000 mm; worm 1 at t = 1.5 has head "R" (reversed) and a
    // null x (missing point), with ox = 5001 mm.
    let t = read(&format!("{dir}minimax.wcon"), Format::Wcon);
    let w1 = t.iter().find(|t| t.name.ends_with(":1")).unwrap();
    let f = w1.frames.iter().find(|f| f.t == Some(1.5)).unwrap();
    assert_eq!(
        f.points[2], None,
        "head R reverses, so the null first x is last"
    );
    assert!((f.points[0].unwrap()[0] - (1217.12 + 5001.0)).abs() < 1e-9);
    assert!((f.points[0].unwrap()[1] - 235.08e3).abs() < 1e-6);
    for name in ["all_movements.wcon", "multiworm.wcon"] {
        let t = read(&format!("{dir}{name}"), Format::Wcon);
        assert!(!t.is_empty());
    }
    // These hand-made examples have 1–5 points per worm: analysis must refuse them cleanly.
    let err = analyze(
        &[data(&format!("{dir}multiworm.wcon"))],
        &PcaOptions::default(),
    )
    .unwrap_err();
    assert!(err.to_string().contains("at least 4"), "{err}");
}

#[test]
fn dlc_examples_load() {
    let dir = "dlc_format_examples/";
    // Human labels: 116 labelled images (119 lines − 3 header rows), 4 body parts, x/y only.
    let t = read(&format!("{dir}CollectedData_Pranav.csv"), Format::Dlc);
    assert_eq!(t.len(), 1);
    assert_eq!(t[0].frames.len(), 116);
    assert!(t[0].frames.iter().all(|f| f.points.len() == 4));
    // Network output: 12 frames (15 lines − 3), 4 body parts with likelihoods 0.43–0.61.
    let (name, text) = data(&format!(
        "{dir}reachingvideo1shortDLC_resnet50_TESTNov4shuffle1_10.csv"
    ));
    let all = midline::read(&name, &text, None, &ReadOptions::default()).unwrap();
    assert_eq!(all[0].frames.len(), 12);
    assert_eq!(all[0].frames[0].frame, 0.0);
    let strict = ReadOptions {
        min_likelihood: 0.55,
        ..Default::default()
    };
    let some = midline::read(&name, &text, None, &strict).unwrap();
    let missing = |t: &[midline::Trial]| {
        t[0].frames
            .iter()
            .flat_map(|f| &f.points)
            .filter(|p| p.is_none())
            .count()
    };
    assert_eq!(missing(&all), 0);
    assert!(missing(&some) > 0);
    let file = [(name, text)];
    // min_likelihood 0 keeps every point (the default, DLC's pcutoff 0.6, drops most: see
    // foreign.rs).
    let rep = analyze(
        &file,
        &PcaOptions {
            min_likelihood: 0.0,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!((rep.frames_total, rep.frames_used), (12, 12));
    // Every frame has a body part below 0.55. A frame stays usable when both end parts are
    // kept and of its two interior parts at most one is missing (that one is bridged from its
    // neighbours, prep::bridge); counted here from the text's likelihood columns.
    let kept: Vec<Vec<bool>> = file[0]
        .1
        .lines()
        .skip(3)
        .map(|l| {
            l.split(',')
                .skip(3)
                .step_by(3)
                .map(|c| c.parse::<f64>().unwrap() >= 0.55)
                .collect()
        })
        .collect();
    let usable = kept.iter().filter(|k| k[0] && k[3] && (k[1] || k[2]));
    let bridged = usable.clone().filter(|k| !(k[1] && k[2])).count();
    let rep = analyze(
        &file,
        &PcaOptions {
            min_likelihood: 0.55,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(
        (rep.frames_used, rep.points_bridged),
        (usable.count(), bridged)
    );
    assert!(rep.frames_used < 12 && rep.points_bridged > 0);
    // The labelled mouse file analyses too (4 points per frame: the minimum).
    let rep = analyze(
        &[data(&format!("{dir}CollectedData_Pranav.csv"))],
        &PcaOptions::default(),
    )
    .unwrap();
    assert_eq!(rep.frames_total, 116);
    eprintln!(
        "dlc labels: used {} missing {}",
        rep.frames_used, rep.frames_missing
    );
}

#[test]
fn geophase_json_round_trip() {
    use geophase::kinematics::{serpenoid_midlines, ExampleOptions};
    let trials = serpenoid_midlines(&ExampleOptions {
        trials: 2,
        frames: 30,
        ..Default::default()
    })
    .unwrap();
    let body: Vec<serde_json::Value> = trials
        .iter()
        .map(|t| {
            let frames: Vec<serde_json::Value> = t
                .frames
                .iter()
                .map(|f| serde_json::json!(f.points))
                .collect();
            serde_json::json!({ "name": t.name, "frames": frames })
        })
        .collect();
    let mut doc = serde_json::json!({ "format": "geophase-midlines/1", "units": "mm", "fps": 30, "trials": body });
    // One missing frame and one missing interior point (bridged from its neighbours).
    doc["trials"][0]["frames"][3] = serde_json::Value::Null;
    doc["trials"][1]["frames"][5][7] = serde_json::Value::Null;
    let text = doc.to_string();
    assert_eq!(Format::detect("x.json", &text), Format::Json);
    let rep = analyze(&[("x.json".into(), text)], &PcaOptions::default()).unwrap();
    assert_eq!(
        (
            rep.frames_total,
            rep.frames_missing,
            rep.frames_used,
            rep.trials,
            rep.points_bridged
        ),
        (60, 1, 59, 2, 1)
    );
}

#[test]
fn several_files_are_trials_of_one_species() {
    let a = data("lamprey_midline_tytell/lampreydata.csv");
    let b = data("lamprey_midline_tytell/lamprey_midline.wcon");
    let rep = analyze(&[a, b], &PcaOptions::default()).unwrap();
    // Two trials (one per file), 78 + 78 usable frames.
    assert_eq!(
        (rep.trials, rep.frames_total, rep.frames_used),
        (2, 160, 156)
    );
}

#[test]
fn dlc_multi_animal() {
    // A maDLC header: two individuals with 4 body parts each, x/y/likelihood.
    let mut text = String::from("scorer");
    let mut ind = String::from("individuals");
    let mut bps = String::from("bodyparts");
    let mut coords = String::from("coords");
    for a in ["m1", "m2"] {
        for bp in ["head", "neck", "mid", "tail"] {
            for c in ["x", "y", "likelihood"] {
                text.push_str(",net");
                ind.push_str(&format!(",{a}"));
                bps.push_str(&format!(",{bp}"));
                coords.push_str(&format!(",{c}"));
            }
        }
    }
    text = format!("{text}\n{ind}\n{bps}\n{coords}\n");
    for f in 0..3 {
        text.push_str(&f.to_string());
        for a in 0..2 {
            for j in 0..4 {
                let l = if a == 1 && j == 2 && f == 1 { 0.1 } else { 0.9 };
                text.push_str(&format!(",{},{},{l}", 10 * a + j, (j * j + f) as f64 * 0.1));
            }
        }
        text.push('\n');
    }
    let opts = ReadOptions {
        min_likelihood: 0.5,
        ..Default::default()
    };
    let t = midline::read("ma.csv", &text, None, &opts).unwrap();
    assert_eq!(
        t.iter().map(|t| t.name.as_str()).collect::<Vec<_>>(),
        vec!["ma.csv:m1", "ma.csv:m2"]
    );
    assert_eq!(t[0].frames.len(), 3);
    assert_eq!(t[1].frames[0].points[3], Some([13.0, 0.9]));
    assert_eq!(t[1].frames[1].points[2], None, "likelihood 0.1 < 0.5");
}

#[test]
fn eigenworm_postures_give_two_curvature_modes() {
    use geophase::kinematics::analyze_trials;
    use geophase::kinematics::midline::{RawFrame, Trial};
    // The two first N2 eigenworms (Brown et al. 2013, 48 tangent angles, orthonormal rows)
    // superposed as a travelling wave, θ(s) = 5 (cos t e₁ + sin t e₂): κ = dθ/ds then lies
    // in the span of e₁', e₂', so the curvature PCA must find two modes. Real mode shapes
    // (not sines) test the spline + curvature path on worm-like postures.
    let (_, text) = data("eigenworms_brown2013/eigenworms_N2_7x48.csv");
    let rows: Vec<Vec<f64>> = text
        .lines()
        .map(|l| l.split(',').map(|v| v.trim().parse().unwrap()).collect())
        .collect();
    assert_eq!((rows.len(), rows[0].len()), (7, 48));
    let frames = (0..200)
        .map(|k| {
            let t = 2.0 * std::f64::consts::PI * k as f64 / 50.0;
            let mut p = [0.0, 0.0];
            let mut points = vec![Some(p)];
            for (e1, e2) in rows[0].iter().zip(&rows[1]) {
                let th = 5.0 * (t.cos() * e1 + t.sin() * e2);
                p = [p[0] + th.cos() / 48.0, p[1] + th.sin() / 48.0];
                points.push(Some(p));
            }
            RawFrame {
                frame: k as f64,
                t: None,
                line: k + 1,
                points,
            }
        })
        .collect();
    let trial = Trial {
        file: "eigenworms".into(),
        name: "eigenworms".into(),
        frames,
    };
    let rep = analyze_trials(vec![trial], &PcaOptions::default(), "eigenworms").unwrap();
    let vf = &rep.variance_fraction;
    // The spline is linear in the points but the points are not linear in θ, so a little
    // variance leaks past two modes: measured 3e-7 (vf = 0.736, 0.264: e₂ is the rougher
    // shape, so e₂' carries less curvature variance). 1e-4 leaves room for estimator changes.
    assert!(vf[0] + vf[1] > 1.0 - 1e-4, "{:?}", &vf[..4]);
}

#[test]
fn wcon_units() {
    use geophase::kinematics::midline::units::parse;
    // WCON_format.md, "Units": prefixes, plurals, compound expressions and scalar factors;
    // values convert to mm and s.
    let mm = |s: &str| parse(s).map(|u| (u.factor, u.length, u.time));
    assert_eq!(mm("mm"), Some((1.0, 1, 0)));
    assert_eq!(mm("m"), Some((1000.0, 1, 0)));
    assert_eq!(mm("millimetres"), Some((1.0, 1, 0)));
    assert_eq!(mm("microns"), Some((1e-3, 1, 0)));
    assert_eq!(mm("um"), Some((1e-3, 1, 0)));
    assert_eq!(mm("µm").map(|u| u.0), Some(1e-3));
    assert_eq!(mm("inches"), Some((25.4, 1, 0)));
    assert_eq!(
        mm("in/72").map(|u| (u.0 - 25.4 / 72.0).abs() < 1e-15),
        Some(true)
    );
    assert_eq!(mm("0.04*s"), Some((0.04, 0, 1)));
    assert_eq!(mm("ms"), Some((1e-3, 0, 1)));
    assert_eq!(mm("min"), Some((60.0, 0, 1)));
    assert_eq!(mm("mm^2/s"), Some((1.0, 2, -1)));
    assert_eq!(
        mm("Mm"),
        Some((1e9, 1, 0)),
        "capitalisation matters: megametre"
    );
    assert_eq!(
        mm("msecond"),
        None,
        "abbreviated and full forms must not be mixed"
    );
    assert_eq!(mm("furlong"), None);
}

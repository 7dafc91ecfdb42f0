//! Hostile inputs: every file a user might feed the `pca` command by
//! mistake is refused with a message that names the file and says why, or loads, and none
//! panics. Each case asserts the message it must show; the CLI and the page repeat a subset
//! (tests/node/hostile.test.mjs, tests/e2e/hostile.test.mjs).

use geophase::kinematics::{analyze, LambdaSMode, PcaOptions, PcaReport};
use geophase::Error;

/// A long CSV of `frames` serpenoid frames of `m` points (a real undulation, so a PCA fits).
pub fn wave_csv(frames: usize, m: usize) -> String {
    let mut s = String::from("frame,point,x,y\n");
    for f in 0..frames {
        for j in 0..m {
            let x = j as f64 / (m - 1) as f64;
            let y = 0.1 * (2.0 * std::f64::consts::PI * x - 0.4 * f as f64).sin();
            s.push_str(&format!("{f},{j},{x},{y}\n"));
        }
    }
    s
}

fn run(name: &str, bytes: &[u8], opts: &PcaOptions) -> Result<PcaReport, Error> {
    analyze(&[(name.to_string(), bytes.to_vec())], opts)
}

/// The error of a refused input; it must be an input error (CLI exit 2) naming the file.
fn refused(name: &str, bytes: &[u8]) -> String {
    refused_with(name, bytes, &PcaOptions::default())
}

fn refused_with(name: &str, bytes: &[u8], opts: &PcaOptions) -> String {
    match run(name, bytes, opts) {
        Ok(_) => panic!("{name}: accepted a hostile input"),
        Err(e) => {
            assert!(
                e.is_input_error(),
                "{name}: internal error for bad input: {e}"
            );
            e.to_string()
        }
    }
}

#[test]
fn empty_binary_and_image_files_say_what_they_are() {
    assert_eq!(refused("e.csv", b""), "e.csv is empty, not a midline file");
    assert_eq!(
        refused("blank.csv", b"\xef\xbb\xbf \r\n\n"),
        "blank.csv is empty, not a midline file"
    );
    let png = b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\0\x01";
    assert_eq!(
        refused("picture.png", png),
        "picture.png is a PNG image, not a midline file"
    );
    // The extension does not matter, the bytes do.
    assert_eq!(
        refused("worm.csv", png),
        "worm.csv is a PNG image, not a midline file"
    );
    assert_eq!(
        refused("p.jpg", b"\xff\xd8\xff\xe0\0\x10JFIF"),
        "p.jpg is a JPEG image, not a midline file"
    );
    assert_eq!(
        refused("a.gif", b"GIF89a\x01\0"),
        "a.gif is a GIF image, not a midline file"
    );
    assert_eq!(
        refused("x.bin", b"frame\0\x01\x02\x03"),
        "x.bin is binary data, not a midline file"
    );
    assert!(refused("x.h5", b"\x89HDF\r\n\x1a\n\0").starts_with("x.h5: not a readable HDF5 file"));
    let latin1 = b"frame,point,x,y\n0,0,1,caf\xe9\n";
    assert_eq!(
        refused("l.csv", latin1),
        "l.csv:2: not UTF-8 text (byte 0xE9); save the file as UTF-8"
    );
}

#[test]
fn truncated_json_and_wcon_name_the_line() {
    let e = refused(
        "t.json",
        b"{\"format\": \"geophase-midlines/1\",\n \"trials\": [",
    );
    assert!(e.starts_with("t.json:2: invalid JSON"), "{e}");
    let e = refused(
        "t.wcon",
        b"{\"units\": {\"t\": \"s\"},\n\"data\": [{\"id\": 1, ",
    );
    assert!(e.starts_with("t.wcon:2: invalid JSON"), "{e}");
}

#[test]
fn a_multibyte_character_across_the_probe_end_does_not_panic() {
    // Byte 4096 and 8192 (the probe end) fall inside a 2-byte `é`, whatever the prefix.
    for pad in [4090, 4095, 8186, 8191] {
        let text = format!(
            "{{\"note\": \"{}{}\", \"units\": {{}}}}",
            "a".repeat(pad),
            "é".repeat(8)
        );
        let e = refused("u.wcon", text.as_bytes());
        assert_eq!(e, "u.wcon: no `data` field");
    }
}

#[test]
fn too_few_points_or_frames() {
    let e = refused("one.csv", b"frame,point,x,y\n0,0,1,2\n1,0,1,3\n");
    assert!(
        e.contains("1 points per frame, at least 4 are needed"),
        "{e}"
    );
    let e = refused("f1.csv", wave_csv(1, 10).as_bytes());
    assert!(e.contains("at least 2 frames are needed (found 1 usable of 1: 0 have a missing point, 0 are degenerate)"), "{e}");
}

#[test]
fn all_nan_and_infinite_values() {
    let mut nan = String::from("frame,point,x,y\n");
    for f in 0..3 {
        for j in 0..5 {
            nan.push_str(&format!("{f},{j},NaN,NaN\n"));
        }
    }
    let e = refused("nan.csv", nan.as_bytes());
    assert!(
        e.contains("found 0 usable of 3: 3 have a missing point"),
        "{e}"
    );
    let inf = wave_csv(3, 5).replacen("0.25,", "inf,", 1);
    let e = refused("inf.csv", inf.as_bytes());
    assert!(e.starts_with("inf.csv:3: field `x`: infinite value"), "{e}");
}

#[test]
fn overflowing_coordinates_are_bad_input_naming_the_field() {
    // 1.5e150 once gave "internal error: non-finite covariance".
    let big = wave_csv(3, 5).replacen("0.25,", "1.5e150,", 1);
    let e = refused("big.csv", big.as_bytes());
    assert!(
        e.starts_with("big.csv:3: field `x`: 1.5e150 is beyond ±1e100"),
        "{e}"
    );
    let wcon = br#"{"units": {"t": "s", "x": "mm", "y": "mm"}, "data": [{"id": "w", "t": [0], "x": [[0, 1, 2, 3]], "y": [[0, 1e200, 0, 1]]}]}"#;
    let e = refused("big.wcon", wcon);
    assert!(
        e.contains("big.wcon: data[0].y[0][1]: 1e200 is beyond ±1e100"),
        "{e}"
    );
}

#[test]
fn an_absurd_user_lambda_s_is_a_parameter_error() {
    let opts = PcaOptions {
        lambda_s_mode: LambdaSMode::User,
        lambda_s: Some(1e300),
        ..Default::default()
    };
    let e = run("w.csv", wave_csv(20, 12).as_bytes(), &opts).unwrap_err();
    assert!(
        matches!(&e, Error::Parameter { name, .. } if name == "lambda_s"),
        "{e}"
    );
    assert!(e.to_string().contains("body lengths"), "{e}");
}

#[test]
fn duplicated_points_are_degenerate_frames() {
    // Points 0 and 1 coincide in every frame.
    let mut dup = String::from("frame,point,x,y\n");
    for f in 0..3 {
        for j in 0..6usize {
            let x = j.max(1) as f64 - 1.0;
            dup.push_str(&format!("{f},{j},{x},{}\n", (x + f as f64).sin()));
        }
    }
    let e = refused("dup.csv", dup.as_bytes());
    assert!(e.contains("3 are degenerate; first degenerate frame: dup.csv: frame 0 (line/record 2): point 1 duplicates point 0"), "{e}");
}

#[test]
fn a_million_points_in_a_frame_loads() {
    let rep = run(
        "million.csv",
        wave_csv(2, 1_000_000).as_bytes(),
        &PcaOptions::default(),
    )
    .unwrap();
    assert_eq!((rep.frames_used, rep.points), (2, 100));
}

#[test]
fn mixed_point_counts_and_wrong_columns() {
    let mut mixed = wave_csv(2, 5);
    mixed.push_str("2,0,0,0\n2,1,1,0\n2,2,2,0\n2,3,3,0\n");
    let e = refused("mixed.csv", mixed.as_bytes());
    assert!(e.contains("frame 2 (line/record 12) has 4 points, earlier frames have 5: inconsistent point counts"), "{e}");
    let e = refused("cols.csv", b"frame,node,px,py\n0,0,1,2\n");
    assert_eq!(e, "cols.csv:1: no point (`point`) column in the header");
    let e = refused("cols.csv", b"f,point,x,y\n0,0,1,2\n");
    assert_eq!(
        e,
        "cols.csv:1: no frame (`frame`, `t` or `time`) column in the header"
    );
}

#[test]
fn a_byte_order_mark_is_accepted_in_every_format() {
    let csv = wave_csv(20, 12);
    let plain = run("w.csv", csv.as_bytes(), &PcaOptions::default()).unwrap();
    let bom = run(
        "w.csv",
        format!("\u{feff}{csv}").as_bytes(),
        &PcaOptions::default(),
    )
    .unwrap();
    assert_eq!(plain.variance_fraction, bom.variance_fraction);
    let wcon = r#"{"units": {"t": "s", "x": "mm", "y": "mm"}, "data": [
        {"id": "w", "t": [0, 1, 2], "x": [[0, 1, 2, 3], [0, 1, 2, 3], [0, 1, 2, 3]],
         "y": [[0, 0.5, 0, -0.5], [0.5, 0, -0.5, 0], [0, -0.5, 0, 0.5]]}]}"#;
    run(
        "w.wcon",
        format!("\u{feff}{wcon}").as_bytes(),
        &PcaOptions::default(),
    )
    .unwrap();
    let json = r#"{"format": "geophase-midlines/1", "trials": [{"frames": [
        [[0, 0], [1, 0.5], [2, 0], [3, -0.5]], [[0, 0.5], [1, 0], [2, -0.5], [3, 0]], [[0, 0], [1, -0.5], [2, 0], [3, 0.5]]]}]}"#;
    run(
        "w.json",
        format!("\u{feff}{json}").as_bytes(),
        &PcaOptions::default(),
    )
    .unwrap();
}

#[test]
fn crlf_line_numbers_are_exact() {
    let text = "frame,point,x,y\r\n0,0,1,2\r\n0,1,oops,2\r\n";
    let e = refused("crlf.csv", text.as_bytes());
    assert!(
        e.starts_with("crlf.csv:3: field `x`: `oops` is not a number"),
        "{e}"
    );
}

#[test]
fn control_characters_are_escaped_in_messages() {
    let e = refused("esc.csv", b"frame,point,x,y\n0,0,1\x1b[31m,2\n");
    assert!(
        !e.chars().any(|c| c.is_control()),
        "raw control character echoed: {e:?}"
    );
    assert!(e.contains("`1\\u{1b}[31m` is not a number"), "{e}");
    // A NUL early in a file makes it binary; past the probe it is echoed escaped.
    assert_eq!(
        refused("nul.csv", b"frame,point,x,y\n0,0,1\0,2\n"),
        "nul.csv is binary data, not a midline file"
    );
    let mut late = wave_csv(400, 4);
    late.push_str("400,0,1\0,2\n");
    let e = refused("late.csv", late.as_bytes());
    assert!(
        e.starts_with("late.csv:1602: field `x`: `1\\u{0}` is not a number"),
        "{e}"
    );
}

#[test]
fn dlc_multi_animal_with_unique_body_parts_under_single() {
    // maDLC: one animal with 4 body parts, and a landmark under the `single` individual.
    let mut rows = [
        String::from("scorer"),
        String::from("individuals"),
        String::from("bodyparts"),
        String::from("coords"),
    ];
    let parts: Vec<(&str, &str)> = ["head", "neck", "mid", "tail"]
        .iter()
        .map(|b| ("snake1", *b))
        .chain([("single", "corner")])
        .collect();
    for (ind, bp) in &parts {
        for c in ["x", "y", "likelihood"] {
            rows[0].push_str(",net");
            rows[1].push_str(&format!(",{ind}"));
            rows[2].push_str(&format!(",{bp}"));
            rows[3].push_str(&format!(",{c}"));
        }
    }
    let mut text = rows.join("\n") + "\n";
    for f in 0..6 {
        text.push_str(&f.to_string());
        for j in 0..4 {
            let y = (0.9 * j as f64 - 0.5 * f as f64).sin();
            text.push_str(&format!(",{j},{y},0.95"));
        }
        text.push_str(",100,100,0.99\n");
    }
    let rep = run("ma.csv", text.as_bytes(), &PcaOptions::default()).unwrap();
    assert_eq!(
        (rep.trials, rep.frames_used),
        (1, 6),
        "the snake, not the landmark"
    );
}

#[test]
fn units_that_disagree_are_warned_about() {
    let mm = wave_csv(20, 12).replace("frame,point,x,y", "frame,point,x_mm,y_mm");
    let px = wave_csv(20, 12).replace("frame,point,x,y", "frame,point,x_px,y_px");
    let files = [
        ("a.csv".to_string(), mm.into_bytes()),
        ("b.csv".to_string(), px.into_bytes()),
    ];
    let rep = analyze(&files, &PcaOptions::default()).unwrap();
    assert!(
        rep.warnings
            .iter()
            .any(|w| w.contains("files disagree in length units (a.csv in mm, b.csv in px)")),
        "{:?}",
        rep.warnings
    );
    let same = analyze(&files[..1], &PcaOptions::default()).unwrap();
    assert!(
        same.warnings.is_empty(),
        "a clean undulation has no warning: {:?}",
        same.warnings
    );
}

//! Bad input: every structural error of a midline file gets an error naming the file, the line or
//! record, and the field; partial problems are skipped and counted.

use geophase::kinematics::midline::{prep::Head, Format};
use geophase::kinematics::{analyze, LambdaSMode, PcaOptions, PcaReport};
use geophase::Error;

fn csv_frames(frames: &[Vec<[f64; 2]>]) -> String {
    let mut s = String::from("frame,point,x,y\n");
    for (f, pts) in frames.iter().enumerate() {
        for (j, p) in pts.iter().enumerate() {
            s.push_str(&format!("{f},{j},{},{}\n", p[0], p[1]));
        }
    }
    s
}

fn wave(f: usize, m: usize) -> Vec<[f64; 2]> {
    (0..m)
        .map(|j| [j as f64, (0.5 * j as f64 + 0.3 * f as f64).sin()])
        .collect()
}

fn run(name: &str, text: &str) -> Result<PcaReport, Error> {
    analyze(
        &[(name.to_string(), text.to_string())],
        &PcaOptions::default(),
    )
}

fn err(name: &str, text: &str) -> String {
    match run(name, text) {
        Ok(_) => panic!("{name}: accepted bad input"),
        Err(e) => {
            assert!(e.is_input_error(), "{e}");
            let s = e.to_string();
            assert!(s.starts_with(name), "the message names the file: {s}");
            s
        }
    }
}

#[test]
fn malformed_csv() {
    let e = err("a.csv", "frame,point,x,y\n0,0,1,2\n0,1,1\n");
    assert!(
        e.starts_with("a.csv:3:") && e.contains("malformed CSV"),
        "{e}"
    );
    let e = err("b.csv", "frame,point,x,y\n0,0,1,2\n0,1,abc,2\n");
    assert!(
        e.starts_with("b.csv:3:") && e.contains("field `x`") && e.contains("abc"),
        "{e}"
    );
    let e = err("c.csv", "frame,point,a,y\n0,0,1,2\n");
    assert!(e.starts_with("c.csv:1:") && e.contains("no x"), "{e}");
    let e = err(
        "d.csv",
        "frame,point,x,y\n0,0,1,2\n0,0,1,3\n0,2,1,4\n0,3,1,5\n",
    );
    assert!(
        e.starts_with("d.csv:3:") && e.contains("field `point`") && e.contains("twice"),
        "{e}"
    );
    let e = err("e.csv", "frame,point,x,y\n");
    assert!(e.contains("no data rows"), "{e}");
    let e = err("f.csv", "frame,point,x,y\n,0,1,2\n");
    assert!(
        e.starts_with("f.csv:2:") && e.contains("field `frame` is empty"),
        "{e}"
    );
    // A second `x` column (case and padding ignored, as the lookup ignores them): both positions.
    let e = err("g.csv", "frame,point,x,y, X \n0,0,1,2,3\n");
    assert!(
        e.starts_with("g.csv:1:") && e.contains("columns 3 and 5 of the header are both named `X`"),
        "{e}"
    );
    // Line numbers under CR-only line ends: the bad row is on line 3.
    let e = err("h.csv", "frame,point,x,y\r0,0,1,2\r0,1,abc,2\r");
    assert!(e.starts_with("h.csv:3:"), "{e}");
}

#[test]
fn nan_is_missing_inf_is_an_error() {
    let good = csv_frames(&[wave(0, 8), wave(1, 8), wave(2, 8)]);
    // Point 3 of frame 0 is interior with both neighbours present: bridged, not dropped. Its
    // end point missing instead drops the frame.
    let with_nan = good.replacen("0,3,3,", "0,3,NaN,", 1);
    let rep = run("nan.csv", &with_nan).unwrap();
    assert_eq!(
        (rep.frames_missing, rep.frames_used, rep.points_bridged),
        (0, 3, 1)
    );
    let end_nan = good.replacen("0,7,7,", "0,7,NaN,", 1);
    let rep = run("nan.csv", &end_nan).unwrap();
    assert_eq!(
        (rep.frames_missing, rep.frames_used, rep.points_bridged),
        (1, 2, 0)
    );
    let e = err("inf.csv", &good.replacen("0,3,3,", "0,3,inf,", 1));
    assert!(
        e.starts_with("inf.csv:5:") && e.contains("field `x`") && e.contains("infinite"),
        "{e}"
    );
}

#[test]
fn too_few_or_inconsistent_points() {
    let e = err("few.csv", &csv_frames(&[wave(0, 3), wave(1, 3)]));
    assert!(e.contains("3 points per frame, at least 4"), "{e}");
    let e = err("mixed.csv", &csv_frames(&[wave(0, 8), wave(1, 7)]));
    assert!(
        e.contains("frame 1 (line/record 10) has 7 points, earlier frames have 8"),
        "{e}"
    );
}

#[test]
fn degenerate_frames_are_skipped_then_refused() {
    let mut frames = vec![wave(0, 8), wave(1, 8), wave(2, 8)];
    frames[1][4] = frames[1][3];
    let rep = run("dup.csv", &csv_frames(&frames)).unwrap();
    assert_eq!(
        (rep.frames_degenerate, rep.frames_used, rep.frames_skipped),
        (1, 2, 1)
    );
    let still = vec![[1.0, 1.0]; 8];
    let e = err(
        "zero.csv",
        &csv_frames(&[still.clone(), still.clone(), still]),
    );
    assert!(
        e.contains("3 are degenerate")
            && e.contains("frame 0 (line/record 2): point 1 duplicates point 0"),
        "{e}"
    );
}

#[test]
fn all_frames_missing() {
    let text =
        "frame,point,x,y\n0,0,,\n0,1,,\n0,2,,\n0,3,,\n1,0,NA,NA\n1,1,NA,NA\n1,2,NA,NA\n1,3,NA,NA\n";
    let e = err("empty.csv", text);
    assert!(
        e.contains("at least 2 frames are needed (found 0 usable of 2: 2 have a missing point"),
        "{e}"
    );
}

#[test]
fn json_formats() {
    let e = err("bad.wcon", "{\"units\": {\"t\": \"s\"},\n \"data\": [ }");
    assert!(
        e.starts_with("bad.wcon:2:") && e.contains("invalid JSON"),
        "{e}"
    );
    let e = err("nounits.wcon", r#"{"data": []}"#);
    assert!(e.contains("no `units`"), "{e}");
    let e = err(
        "unit.wcon",
        r#"{"units": {"t": "s", "x": "furlong", "y": "mm"}, "data": []}"#,
    );
    assert!(
        e.contains("unit.wcon: units.x: unknown unit `furlong`"),
        "{e}"
    );
    let rec = r#"{"units": {"t": "s", "x": "mm", "y": "mm"}, "data": [{"id": "1", "t": [0, 1], "x": [[1, 2, 3, 4], [1, 2, 3, 4]], "y": [[1, 2, 3]]}]}"#;
    let e = err("len.wcon", rec);
    assert!(e.contains("data[0].y: has 1 entry but `t` has 2"), "{e}");
    let rec = r#"{"units": {"t": "s", "x": "mm", "y": "mm"}, "data": [{"id": "1", "t": [0], "x": [[1, 2, "a", 4]], "y": [[1, 2, 3, 4]]}]}"#;
    let e = err("str.wcon", rec);
    assert!(
        e.contains("data[0].x[0][2]: \"a\" is not a number or null"),
        "{e}"
    );
    let own = r#"{"format": "geophase-midlines/1", "trials": [{"frames": [[[0, 0], [1, 0], [2, "x"], [3, 0]]]}]}"#;
    let e = err("own.json", own);
    assert!(e.contains("trial 1 (trial 1): frame 0, point 2"), "{e}");
}

/// WCON refusals name the value by its JSON path, once, with what was there.
#[test]
fn wcon_messages_name_the_value_by_its_path() {
    let wcon =
        |data: &str| format!(r#"{{"units": {{"t": "s", "x": "mm", "y": "mm"}}, "data": {data}}}"#);
    let cases = [
        (
            r#"{"id": "1", "t": 0, "x": [0, 1, 2, "3"], "y": [0, 1, 0, 1]}"#,
            r#"data.x[3]: "3" is not a number or null"#,
        ),
        (
            r#"[{"id": "1", "t": [0, 1], "x": [[0, 1, 2, 3], [0, 1, 2, 3]], "y": [[0, 1, 0, 1], [0, 1, 0, 1]], "head": ["L", "Q"]}]"#,
            r#"data[0].head[1]: "Q" is not "L", "R" or "?""#,
        ),
        (
            r#"[{"id": "1", "t": 0, "x": [0, 1, 2, 3], "y": [0, 1, 0, 1]}, {"id": "1", "t": 1, "x": [0, 1, 2, 3], "y": [0, 1, 0, 1], "ox": 2}]"#,
            "data[1].oy: missing, but `ox` is given: origins come in pairs",
        ),
        (
            r#"[{"id": true, "t": 0, "x": [0, 1, 2, 3], "y": [0, 1, 0, 1]}]"#,
            "data[0].id: true is not a string or a number",
        ),
        (r#"[7]"#, "data[0]: 7 is not an object"),
        (
            r#"[{"id": "1", "t": [0, "s"], "x": [[0, 1, 2, 3], [0, 1, 2, 3]], "y": [[0, 1, 0, 1], [0, 1, 0, 1]]}]"#,
            r#"data[0].t[1]: "s" is not a number or null"#,
        ),
    ];
    for (data, want) in cases {
        let e = err("w.wcon", &wcon(data));
        assert!(e.contains(want), "{e}\nwanted: {want}");
        let field = want.split(':').next().unwrap_or_default();
        assert_eq!(
            e.matches("field").count(),
            0,
            "no second field name: {e} ({field})"
        );
    }
}

#[test]
fn dlc_headers() {
    let e = err("dlc.csv", "scorer,a,a\ncoords,x,y\n0,1,2\n");
    assert!(
        e.starts_with("dlc.csv:2:") && e.contains("bodyparts"),
        "{e}"
    );
    let bad = "scorer,a,a,a,a,a,a,a,a\nbodyparts,p,p,q,q,r,r,s,s\ncoords,x,y,x,y,x,y,x,y\n0,1,2,3,4,5,6,oops,8\n";
    let e = err("dlc2.csv", bad);
    assert!(
        e.starts_with("dlc2.csv:4:") && e.contains("field `s.x`"),
        "{e}"
    );
}

#[test]
fn bad_parameters() {
    let text = csv_frames(&[wave(0, 8), wave(1, 8)]);
    let f = [("p.csv".to_string(), text)];
    let bad = |o: PcaOptions| analyze(&f, &o).unwrap_err().to_string();
    assert!(bad(PcaOptions {
        points: 3,
        ..Default::default()
    })
    .contains("`points`"));
    assert!(bad(PcaOptions {
        modes: 0,
        ..Default::default()
    })
    .contains("`modes`"));
    assert!(bad(PcaOptions {
        lambda_s_mode: LambdaSMode::User,
        ..Default::default()
    })
    .contains("`lambda_s`"));
    assert!(bad(PcaOptions {
        fps: Some(0.0),
        ..Default::default()
    })
    .contains("`fps`"));
    assert!(bad(PcaOptions {
        smooth: Some(f64::NAN),
        ..Default::default()
    })
    .contains("`smooth`"));
}

/// The choices arrive by name from the CLI and the page (JSON through the bindings). A name
/// outside them is refused with the message users have always seen (the bindings prefix it
/// with ``invalid parameter `format`: ``); the names the CLI lists are the enums' own.
#[test]
fn option_names_read_into_enums_and_bad_names_are_refused() {
    // As the bindings read them: a JSON value (no line and column in the message).
    let read = |json: &str| serde_json::from_value::<PcaOptions>(json.parse().unwrap());
    let o = read(r#"{"format": " CSV ", "head": "last", "lambda_s_mode": "waves"}"#).unwrap();
    assert_eq!(
        (o.format, o.head, o.lambda_s_mode),
        (Some(Format::Csv), Head::Last, LambdaSMode::Waves)
    );
    let o = read(r#"{"format": "auto", "head": "auto", "lambda_s_mode": "user"}"#).unwrap();
    assert_eq!(
        (o.format, o.head, o.lambda_s_mode),
        (None, Head::Auto, LambdaSMode::User)
    );
    let refused = |json: &str| read(json).unwrap_err().to_string();
    assert_eq!(
        refused(r#"{"format": "XLS"}"#),
        "unknown format `xls` (expected auto, csv, wcon, dlc or json)"
    );
    assert_eq!(
        refused(r#"{"head": "middle"}"#),
        "`middle` is not first, last or auto"
    );
    assert_eq!(
        refused(r#"{"lambda_s_mode": "often"}"#),
        "unknown mode `often` (auto, zero_crossings, waves, user)"
    );
    let names = |c: &[&str]| c.join("|");
    assert_eq!(
        names(&Format::CHOICES.map(|c| c.0)),
        "auto|csv|wcon|dlc|json"
    );
    assert_eq!(names(&Head::CHOICES.map(|c| c.0)), "first|last|auto");
    assert_eq!(
        names(&LambdaSMode::CHOICES.map(|c| c.0)),
        "auto|zero_crossings|waves|user"
    );
}

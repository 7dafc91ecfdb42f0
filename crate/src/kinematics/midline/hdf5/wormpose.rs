//! WormPose `.h5` (the `features.h5` of its data sets): `/skeletons` of shape (frames,
//! points, 2) in pixels, NaN where the frame has no skeleton, and the root attribute
//! `framerate` (Hz; t = frame / framerate). One trial, one frame per row, frame k = row k.

use super::file::H5;
use super::{frame, point, rate, trial, Pose};
use crate::error::Result;

/// Reads the skeletons.
pub fn read(h5: &H5) -> Result<Pose> {
    let path = "/skeletons";
    let sk = h5.array(path)?;
    let [n, m, 2] = sk.shape[..] else {
        return Err(h5.fail(
            path,
            format!("shape {:?} is not (frames, points, 2)", sk.shape),
        ));
    };
    let fps = rate(h5.attr_f64("/", "framerate"));
    let mut frames = Vec::with_capacity(n);
    for k in 0..n {
        let row = &sk.data[k * m * 2..(k + 1) * m * 2];
        let points = row
            .chunks_exact(2)
            .map(|p| point(h5, path, p[0], p[1]))
            .collect::<Result<_>>()?;
        frames.push(frame(k as f64, fps.map(|f| k as f64 / f), k, points));
    }
    Ok(Pose {
        trials: vec![trial(h5, None, frames)],
        units: Some("px".into()),
        fps,
        nodes: None,
        dropped_low_likelihood: 0,
    })
}

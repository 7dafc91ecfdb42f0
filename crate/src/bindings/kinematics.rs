//! Exports for the data panel: the built-in example, the kind of a file, the PCA of midline
//! files and the observed path of its cycles.

use super::{field_names, from_js, js_error, to_js};
use crate::kinematics::midline::sniff::{self, Kind};
use crate::kinematics::midline::Format;
use crate::kinematics::observe::observe_inputs;
use crate::kinematics::observed_path::{observed_path as observed_path_of, CycleSpan};
use crate::kinematics::options::PcaOptions;
use crate::kinematics::report::{analyze, analyze_inputs, Inputs, Projection};
use crate::kinematics::synthetic::{example_csv as synthetic_csv, ExampleOptions};
use crate::Error;
use js_sys::{Array, Reflect, Uint8Array};
use wasm_bindgen::prelude::*;

/// `files` as (name, bytes): each element is `{name, text}` (a string) or `{name, bytes}`
/// (a `Uint8Array` of the file's raw bytes, needed for zip archives and for telling binary
/// files apart).
fn file_inputs(files: &JsValue) -> Result<Vec<(String, Vec<u8>)>, JsError> {
    let bad = |why: &str| {
        JsError::new(&format!(
            "invalid files: expected [{{name, text}} or {{name, bytes}}]: {why}"
        ))
    };
    let list = files
        .dyn_ref::<Array>()
        .ok_or_else(|| bad("not an array"))?;
    let mut out = Vec::with_capacity(list.length() as usize);
    for (i, f) in list.iter().enumerate() {
        let get =
            |key: &str| Reflect::get(&f, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED);
        let name = get("name")
            .as_string()
            .ok_or_else(|| bad(&format!("file {} has no string `name`", i + 1)))?;
        let (text, bytes) = (get("text"), get("bytes"));
        let data = if let Some(t) = text.as_string() {
            t.into_bytes()
        } else if let Some(b) = bytes.dyn_ref::<Uint8Array>() {
            b.to_vec()
        } else {
            return Err(bad(&format!(
                "{name}: neither a string `text` nor a Uint8Array `bytes`"
            )));
        };
        out.push((name, data));
    }
    Ok(out)
}

/// `example_csv({trials, frames, points, waves, amplitude, noise, seed, ...})` → the built-in
/// synthetic serpenoid data set as a long CSV (`trial,frame,point,x,y`).
#[wasm_bindgen]
pub fn example_csv(options: JsValue) -> Result<String, JsError> {
    let opts: ExampleOptions = from_js(options, &field_names::<ExampleOptions>())?;
    synthetic_csv(&opts).map_err(js_error)
}

/// `preset_example(name)` → the built-in example of preset `name` (its n and κ_mλ_s, see
/// [`crate::physics::preset_example`]) as a long CSV.
#[wasm_bindgen]
pub fn preset_example(name: &str) -> Result<String, JsError> {
    crate::physics::preset_example_csv(name).map_err(js_error)
}

/// `pca([{name, text} or {name, bytes}, ...], {format, points, modes, frame_col, ...})` →
/// the PCA report of the `pca` CLI command (`frames_total`, `frames_used`, `frames_skipped`,
/// `points`, `body_length`, `lambda_s`, `variance_fraction`, `modes`, `fit`, `warnings`, ...).
/// Files are trials of one species, read by the caller (File in the page, fs in node); pass
/// `bytes` (a `Uint8Array`) for files from disk, so that zip archives and binary files are
/// recognised from their content.
#[wasm_bindgen]
pub fn pca(files: JsValue, options: JsValue) -> Result<JsValue, JsError> {
    let files = file_inputs(&files)?;
    let opts: PcaOptions = from_js(options, &field_names::<PcaOptions>())?;
    to_js(&analyze(&files, &opts).map_err(js_error)?)
}

/// `new PcaReader(options)`: the `pca` binding for files read in chunks, so that no file's
/// text is ever whole in memory (the CLI reads files from disk this way, the page's workers
/// read large `File`s with `file.stream()`). For each file: `begin(name, size)` (`size` in
/// bytes when known), `push(chunk)` for each `Uint8Array` chunk (any size; cuts anywhere)
/// while it returns true, `end()`; then `report()` gives what `pca` gives for the same files.
/// Errors naming a file and line come from `end()`; `push` returns false once the file is
/// refused (binary, or past a limit of `reader_limits()`), so that the caller stops reading.
#[wasm_bindgen]
pub struct PcaReader {
    inputs: Inputs,
    opts: PcaOptions,
}

#[wasm_bindgen]
impl PcaReader {
    /// Options as for `pca`.
    #[wasm_bindgen(constructor)]
    pub fn new(options: JsValue) -> Result<PcaReader, JsError> {
        let opts: PcaOptions = from_js(options, &field_names::<PcaOptions>())?;
        Ok(PcaReader {
            inputs: Inputs::new(&opts).map_err(js_error)?,
            opts,
        })
    }

    /// Starts file `name`, of `size` bytes when the caller knows it.
    pub fn begin(&mut self, name: &str, size: Option<f64>) -> Result<(), JsError> {
        self.inputs.begin(name).map_err(js_error)?;
        match size {
            Some(s) if s.is_finite() && s >= 0.0 => self.inputs.expect(s as u64).map_err(js_error),
            Some(s) => Err(js_error(Error::param(
                "size",
                format!("a file size in bytes, got {s}"),
            ))),
            None => Ok(()),
        }
    }

    /// The next chunk of the current file: false once the file is refused (stop reading it
    /// and call `end`, which throws the reason).
    pub fn push(&mut self, chunk: &[u8]) -> Result<bool, JsError> {
        self.inputs.push(chunk).map_err(js_error)
    }

    /// Ends the current file (reads what is left of it).
    pub fn end(&mut self) -> Result<(), JsError> {
        self.inputs.end().map_err(js_error)
    }

    /// The PCA report of all files (the reader is used up).
    pub fn report(self) -> Result<JsValue, JsError> {
        to_js(&analyze_inputs(self.inputs, &self.opts).map_err(js_error)?)
    }

    /// The `observe` report of all files (the reader is used up): `displacement_per_cycle
    /// {mean, sd, n}`, `forward_per_cycle`, `rotation_per_cycle`, `travel_angle`, `frequency`,
    /// `speed`, `wave_speed`, `wave_efficiency`, `slip`, `cycle_list`, `trials`, `frame`, `template`.
    pub fn observe(self) -> Result<JsValue, JsError> {
        to_js(&observe_inputs(self.inputs, &self.opts).map_err(js_error)?)
    }
}

/// `pca_choices()` → `{format, head, lambda_s_mode}`: the names each of these `pca` options
/// accepts, in the order listed to users (the CLI's flags and help read them from here).
#[wasm_bindgen]
pub fn pca_choices() -> Result<JsValue, JsError> {
    use crate::kinematics::{curvature::LambdaSMode, midline::prep::Head};
    #[derive(serde::Serialize)]
    struct Choices {
        format: [&'static str; 5],
        head: [&'static str; 3],
        lambda_s_mode: [&'static str; 4],
    }
    to_js(&Choices {
        format: Format::CHOICES.map(|c| c.0),
        head: Head::CHOICES.map(|c| c.0),
        lambda_s_mode: LambdaSMode::CHOICES.map(|c| c.0),
    })
}

/// `reader_limits()` → `{whole, record, cells, points, samples, zip_ratio}`: what a file may
/// make the readers hold (bytes of a file read whole, bytes of one CSV record, CSV cells of
/// one file, midline points of all files, resampled frames × N, inflated / compressed size of
/// a zip entry); [`crate::kinematics::midline::limits`] gives each one's reason.
#[wasm_bindgen]
pub fn reader_limits() -> Result<JsValue, JsError> {
    to_js(&crate::kinematics::midline::limits::LIMITS)
}

/// `midline_kind(name, bytes)` → what the first bytes say the file is (`long CSV`, `WCON`,
/// `DeepLabCut CSV`, `geophase JSON`, `zip archive`, `HDF5`), or an error naming the file and what it
/// is instead (empty, an image, binary data). Cheap (looks at the head only): the page calls
/// it before a full load so that a wrong file never replaces the current data.
#[wasm_bindgen]
pub fn midline_kind(name: &str, bytes: &[u8]) -> Result<String, JsError> {
    let not = |what: &str| {
        js_error(Error::NotMidline {
            file: name.to_string(),
            what: what.to_string(),
        })
    };
    match sniff::kind(bytes) {
        Kind::Empty => Err(not("empty")),
        Kind::Foreign(what) => Err(not(what)),
        Kind::Zip => Ok("zip archive".into()),
        Kind::Hdf5 => Ok("HDF5".into()),
        Kind::Text => {
            let body = sniff::strip_bom(bytes);
            let head = &body[..body.len().min(sniff::PROBE)];
            let text = match std::str::from_utf8(head) {
                Ok(t) => t,
                // A multi-byte character cut by the probe's end is still text.
                Err(e) if e.error_len().is_none() => {
                    std::str::from_utf8(&head[..e.valid_up_to()]).unwrap_or("")
                }
                Err(_) => return Err(not("binary data (or text that is not UTF-8)")),
            };
            Ok(Format::detect(name, text).name().into())
        }
    }
}

/// `observed_path(pca)` → `{points, sd, cycles}` or `null`: the cycle-averaged (w1, w2) path
/// of a `pca` report with `include_projections` and `include_cycles` (its other keys are
/// ignored): `points` and `sd` are `[w1, w2]` per phase, mean and sample sd over `cycles`
/// cycles, 64 phases from the highest w2 ([`crate::kinematics::observed_path()`]); `null` without a usable cycle.
#[wasm_bindgen]
pub fn observed_path(pca: JsValue) -> Result<JsValue, JsError> {
    #[derive(serde::Deserialize)]
    struct Report {
        #[serde(default)]
        projections: Option<Vec<Projection>>,
        #[serde(default)]
        cycles: Option<Vec<CycleSpan>>,
    }
    let report: Report = serde_wasm_bindgen::from_value(pca)
        .map_err(|e| JsError::new(&format!("invalid pca report: {e}")))?;
    let path = observed_path_of(
        &report.projections.unwrap_or_default(),
        &report.cycles.unwrap_or_default(),
    );
    match path {
        Some(p) => to_js(&p),
        None => Ok(JsValue::NULL),
    }
}

// CLI commands of observed locomotion: simulate (direct RFT exported as world-frame midlines),
// observe (the motion measured from midline files, one report or one line per file) and
// calibrate (the substrate parameter at which direct RFT of the measured template moves the
// body as far per cycle as the animal did).
import fs from 'node:fs';
import { readerOf, readInput } from './io.mjs';
import { MODEL } from './flags.mjs';
import { withPresetAmplitude } from './physics.mjs';
import { InputError, UsageError, shown } from './types.mjs';

const READ_FLAGS = ['format', 'points', 'frame-col', 'point-col', 'x-col', 'y-col', 'smooth',
  'lambda-s-mode', 'lambda-s', 'min-likelihood', 'fps', 'nodes', 'fill-gaps', 'head'];
const ARCHIVE_FLAGS = ['per-file', 'manifest', 'shard'];
const WORLD_KEYS = ['cycles', 'frames_per_cycle', 'substeps', 'fps', 'heading', 'noise', 'seed'];
const OWN_KEYS = ['export_midlines', 'fit', 'fit_range', 'observed', 'observed_sd', 'per_file', 'manifest', 'shard', ...WORLD_KEYS, 'amplitude', 'offset'];

/** The options without the keys of this module (the model and the reading options). */
function without(p, keys) {
  return Object.fromEntries(Object.entries(p).filter(([k]) => !keys.includes(k)));
}

/** The observe report of `files` (read in chunks). */
function observeFiles(g, opts, files) {
  return readerOf(g, opts, files).observe();
}

/** The file list: positional files, then the manifest's (one path per line, or a CSV/JSON
 *  lines manifest whose first field or `file` key is the path), then this shard's part
 *  (`i/N`: every N-th file from the i-th, 1-based, so shards concatenate into one table). */
function fileList(g, p, positional) {
  let files = [...positional];
  if (p.manifest !== undefined) {
    const { text } = readInput('manifest', p.manifest, g.reader_limits().whole);
    for (const line of text.split(/\r?\n/)) {
      const t = line.trim();
      if (t === '' || t.startsWith('#') || /^file([,\t]|$)/.test(t)) continue;
      let file;
      try {
        file = t.startsWith('{') ? JSON.parse(t).file : t.split(/[,\t]/)[0];
      } catch {
        throw new InputError(`--manifest ${shown(p.manifest)}: a line is neither a path nor a JSON object`);
      }
      if (typeof file !== 'string' || file === '') throw new InputError(`--manifest ${shown(p.manifest)}: a line names no file`);
      files.push(file);
    }
  }
  if (p.shard !== undefined) {
    const m = /^(\d+)\/(\d+)$/.exec(p.shard);
    if (!m || +m[1] < 1 || +m[1] > +m[2]) throw new UsageError(`invalid value for --shard: ${JSON.stringify(p.shard)} (i/N with 1 <= i <= N)`);
    const [i, n] = [+m[1], +m[2]];
    files = files.filter((_, k) => k % n === i - 1);
  }
  return files;
}

/** One JSON line per file: file, frames, template, observed (and the refusal, if any). */
function perFile(g, opts, files) {
  const lines = [];
  let refused = 0;
  for (const file of files) {
    try {
      const r = observeFiles(g, opts, [file]);
      lines.push({ file, frames: r.frames_used, template: r.template, smoothing: r.smoothing, frame: r.frame,
        observed: { displacement_per_cycle: r.displacement_per_cycle, forward_per_cycle: r.forward_per_cycle,
          rotation_per_cycle: r.rotation_per_cycle, frequency: r.frequency, slip: r.slip } });
    } catch (e) {
      refused++;
      lines.push({ file, refused: String(e.message ?? e).split('\n')[0] });
    }
  }
  return { lines, refused };
}

export const LOCOMOTION = {
  simulate: {
    synopsis: 'simulate --substrate S|--preset P [params] [--waves n] --amplitude r [--offset xc] --export-midlines FILE [--num-cycles 3] [--frames-per-cycle 50] [--substeps 4] [--fps 50] [--heading rad] [--noise sd] [--seed k]',
    about: 'direct RFT in the world frame, written to FILE as geophase-midlines/1 JSON (BL, times from fps; the data of a closure test): file, frames, points, fps, net {dx, dy, dtheta, bl} per cycle, solver',
    flags: [...MODEL, 'amplitude', 'offset', 'export-midlines', 'num-cycles', 'frames-per-cycle', 'substeps', 'fps', 'heading', 'noise', 'seed'],
    required: ['substrate|preset', 'amplitude|preset', 'export-midlines'],
    run(g, p) {
      const r = g.world_midlines(without(withPresetAmplitude(g, p), ['export_midlines']));
      try {
        fs.writeFileSync(p.export_midlines, r.text);
      } catch (e) {
        throw new InputError(`--export-midlines ${shown(p.export_midlines)}: cannot write file (${e.code ?? 'unwritable'})`);
      }
      return { file: p.export_midlines, frames: r.frames, points: r.points, fps: r.fps, net: r.net, solver: r.solver };
    },
    check: (g, p) => g.work('predict', without(withPresetAmplitude(g, p), ['export_midlines', ...WORLD_KEYS])),
  },
  observe: {
    synopsis: `observe FILE... [the pca reading flags: --format --points --fps --smooth --head ...] [--per-file] [--manifest FILE] [--shard i/N]`,
    about: 'the motion measured from world-frame midlines per gait cycle: displacement_per_cycle {mean, sd, n} (BL), forward_per_cycle, rotation_per_cycle (rad), travel_angle, frequency, speed, wave_speed, wave_efficiency, slip, cycle_list, trials, frame (world, or body: then no displacement), template; --per-file: one JSON line per file (refused files as {file, refused})',
    positional: 'FILE',
    flags: [...READ_FLAGS, ...ARCHIVE_FLAGS],
    required: [],
    run(g, p, positional) {
      const files = fileList(g, p, positional);
      const opts = without(p, ARCHIVE_FLAGS.map((f) => f.replace(/-/g, '_')));
      // A job of an array whose shard holds no file writes an empty table, not an error.
      if (files.length === 0 && p.per_file && p.shard !== undefined) return { jsonLines: [], refused: 0 };
      if (files.length === 0) throw new UsageError(p.shard === undefined ? 'observe needs at least one FILE (or --manifest)' : `--shard ${shown(p.shard)}: no FILE falls in this shard`);
      if (!p.per_file) return observeFiles(g, opts, files);
      const { lines, refused } = perFile(g, opts, files);
      return { jsonLines: lines, refused };
    },
  },
  calibrate: {
    synopsis: 'calibrate FILE... --substrate S [params] --fit PARAM [--fit-range lo:hi] [the pca reading flags]   or   calibrate --substrate S --fit PARAM --waves n --amplitude r [--offset xc] --observed D [--observed-sd s]',
    about: 'the value of one substrate parameter at which direct RFT of the measured template (n, kappa_m lambda_s, x_c) moves the body forward as far per cycle as observed: fitted {PARAM: value}, interval (from the observed sd), observed, rft, geometric, reachable, range; exit 2 with the reachable range when none does',
    positional: 'FILE',
    flags: [...MODEL, ...READ_FLAGS, 'fit', 'fit-range', 'amplitude', 'offset', 'observed', 'observed-sd'],
    required: ['substrate|preset', 'fit'],
    // The bindings' search range is --fit-range.
    aliases: { range: 'fit-range' },
    run(g, p, files) {
      const model = without(p, [...OWN_KEYS, ...READ_FLAGS.map((f) => f.replace(/-/g, '_'))]);
      let template = { amplitude: p.amplitude, offset: p.offset ?? 0, waves: p.waves };
      let observed = { mean: p.observed, sd: p.observed_sd ?? 0 };
      let measured = null;
      if (files.length > 0) {
        if (p.observed !== undefined || p.amplitude !== undefined) throw new UsageError('calibrate takes FILE... or --observed and --amplitude, not both');
        const readOpts = Object.fromEntries(READ_FLAGS.map((f) => f.replace(/-/g, '_')).filter((k) => p[k] !== undefined).map((k) => [k, p[k]]));
        measured = observeFiles(g, readOpts, files);
        if (!measured.template) throw new InputError(`${files.join(', ')}: no full gait cycle, so no template to calibrate with`);
        if (!measured.forward_per_cycle) throw new InputError(`${files.join(', ')}: ${measured.note ?? 'no observed displacement'}`);
        template = { ...measured.template, waves: p.waves ?? measured.template.waves };
        observed = measured.forward_per_cycle;
      } else if (p.observed === undefined || p.amplitude === undefined) {
        throw new UsageError('calibrate needs FILE... or --observed D with --amplitude r (and --waves n)');
      }
      const range = p.fit_range === undefined ? undefined : [p.fit_range[0], p.fit_range[p.fit_range.length - 1]];
      const out = g.calibrate({ ...model, waves: template.waves, fit: p.fit, range, amplitude: template.amplitude,
        offset: template.offset, observed: observed.mean, observed_sd: observed.sd });
      return measured ? { ...out, template, observed_motion: { forward_per_cycle: measured.forward_per_cycle, displacement_per_cycle: measured.displacement_per_cycle } } : out;
    },
    check(g, p, files) {
      const model = without(p, [...OWN_KEYS, ...READ_FLAGS.map((f) => f.replace(/-/g, '_'))]);
      // With files the template and the observation are measured; here they stand in.
      const measured = files.length > 0 ? { amplitude: 1, offset: 0, observed: 0 } : {};
      const range = p.fit_range === undefined ? undefined : [p.fit_range[0], p.fit_range[p.fit_range.length - 1]];
      g.work('calibrate', { ...model, fit: p.fit, range, amplitude: p.amplitude ?? 1, offset: p.offset ?? 0,
        observed: p.observed ?? 0, observed_sd: p.observed_sd ?? 0, ...measured });
      return g.work('predict', { ...model, amplitude: p.amplitude ?? 1 });
    },
  },
};

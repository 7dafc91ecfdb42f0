// Midline files into the `pca` binding's chunked reader (PcaReader), for both workers. An
// entry is {name, file} (a File, read with file.stream() chunk by chunk, so that its text is
// never whole in memory), {name, bytes} (a Uint8Array) or {name, text} (the built-in examples).
// The reader is told each File's size first, so that a file over the readers' limits is
// refused before it is read, and reading stops as soon as `push` returns false (refused).

/** The PCA report of `files` with the `pca` options `opts`. */
export async function pcaOf(gp, files, opts) {
  return (await readerOf(gp, files, opts)).report();
}

/** The `observe` report of `files` (the CLI's `observe` with the same reading options). */
export async function observeOf(gp, files, opts) {
  return (await readerOf(gp, files, opts)).observe();
}

/** A PcaReader that has read every file of `files`. */
async function readerOf(gp, files, opts) {
  const reader = new gp.PcaReader(opts ?? {});
  try {
    for (const f of files) {
      reader.begin(f.name, f.file?.size);
      if (f.file) {
        let stream;
        try {
          stream = f.file.stream().getReader();
        } catch (e) {
          throw new Error(`${f.name}: cannot read file (${e.message})`);
        }
        for (;;) {
          let chunk;
          try {
            chunk = await stream.read();
          } catch (e) {
            throw new Error(`${f.name}: cannot read file (${e.message})`);
          }
          if (chunk.done) break;
          if (!reader.push(chunk.value)) {
            stream.cancel().catch(() => {});
            break;
          }
        }
      } else {
        reader.push(f.bytes ?? new TextEncoder().encode(f.text));
      }
      reader.end();
    }
  } catch (e) {
    reader.free();
    throw e;
  }
  return reader;
}

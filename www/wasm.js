// The wasm compiled once per page: the main thread compiles it while it downloads
// (compileStreaming, which needs the server's application/wasm type; else from the bytes)
// and hands the WebAssembly.Module to every worker (rpc.js), so it travels over the network once.
export async function compileWasm(url) {
  if (WebAssembly.compileStreaming) {
    try {
      return await WebAssembly.compileStreaming(fetch(url));
    } catch (e) {
      if (!(e instanceof TypeError)) throw e; // a wrong MIME type: compile the bytes instead
    }
  }
  const r = await fetch(url);
  if (!r.ok) throw new Error(`${url.pathname}: HTTP ${r.status}`);
  return WebAssembly.compile(await r.arrayBuffer());
}

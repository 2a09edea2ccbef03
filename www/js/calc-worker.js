// The calculation worker: runs one scenario (or the validation table) per message, so
// the page never waits on the solver. Created with railimpactWorker(), which posts the
// compiled wasm module; the glue and loader are already in the Blob in the single file.
if (typeof railimpactInit === "undefined") {
  importScripts("../pkg/no-modules/railimpact.js", "../pkg/railimpact-loader.js");
}
const ready = railimpactInit();
// which module this worker was given (the loader's fast one or the page's own): told
// with every answer, so the page can replace a worker left on the small module
const done = (m, transfer) => self.postMessage(Object.assign(m, { fast: self.railimpactFast === true }), transfer || []);

self.onmessage = async (e) => {
  const msg = e.data || {};
  const id = msg.id;
  let wasm;
  try {
    wasm = await ready;
  } catch (err) {
    self.postMessage({ id, error: [{ field: "", message: String((err && err.message) || err) }] });
    return;
  }
  try {
    if (msg.op === "validate") {
      done({ id, result: wasm.validationRows() });
      return;
    }
    if (msg.op === "split") {
      done({ id, result: wasm.flatSweepSplit(msg.text, msg.workers) });
      return;
    }
    let last = 0;
    self.postMessage({ id, started: true }); // the wasm is ready: the run's own time starts now
    // the page's wall-clock budget for this run (RI.calc.budget()), enforced by the core
    const budget = typeof msg.budget_s === "number" && msg.budget_s > 0 ? msg.budget_s : undefined;
    const out = wasm.runScenarioWithProgress(
      msg.text,
      (f) => {
        const now = Date.now();
        if (f >= 1 || now - last > 40) {
          last = now;
          self.postMessage({ id, progress: f });
        }
        return true;
      },
      budget
    );
    done({ id, result: out }, buffers(out));
  } catch (err) {
    done({ id, error: Array.isArray(err) ? err : [{ field: "", message: String((err && err.message) || err) }] });
  }
};

// the Float64Arrays of series and grids travel without a copy
function buffers(out) {
  const seen = new Set();
  for (const group of [out && out.series, out && out.grids]) {
    if (!group) continue;
    for (const k of Object.keys(group)) {
      for (const v of Object.values(group[k])) {
        if (v instanceof Float64Array) seen.add(v.buffer);
      }
    }
  }
  return Array.from(seen);
}

// Where the calculations run. Closed-form kinds (jenkins, exceedance) run on the page
// (microseconds); every time-domain kind runs in a worker, one per "channel": a new
// request on a busy channel ends the old run (terminate) instead of queueing behind it.
// Sweeps split their lengths over up to 4 workers.
(function (RI) {
  "use strict";
  const WORKER = "js/calc-worker.js";
  let wasm = null;
  let nextId = 1;
  const channels = {};

  class Channel {
    constructor(name) {
      this.name = name;
      this.worker = null;
      this.job = null;
    }

    ensure() {
      if (this.worker) return this.worker;
      const w = railimpactWorker(WORKER);
      w.onmessage = (e) => this.message(e.data || {});
      w.onerror = (e) => {
        e.preventDefault();
        this.fail([{ field: "", message: "the calculation stopped: " + (e.message || "worker error") }], true);
      };
      this.worker = w;
      return w;
    }

    message(m) {
      const job = this.job;
      if (!job || m.id !== job.id) return;
      if (m.started) {
        if (job.onStart) job.onStart();
        return;
      }
      if ("progress" in m) {
        if (job.onProgress) job.onProgress(m.progress);
        return;
      }
      this.job = null;
      this.fast = m.fast === true;
      // a worker still on the small module is replaced once the fast one is ready
      if (m.fast === false && window.railimpactFastReady && window.railimpactFastReady()) this.stop();
      if (m.error) job.reject(m.error);
      else job.resolve(m.result);
    }

    fail(err, kill) {
      const job = this.job;
      this.job = null;
      if (kill) this.stop();
      if (job) job.reject(err);
    }

    stop() {
      if (this.worker) this.worker.terminate();
      this.worker = null;
    }

    run(msg, onProgress, onStart) {
      if (this.job) this.cancel();
      const id = nextId++;
      return new Promise((resolve, reject) => {
        this.job = { id, resolve, reject, onProgress, onStart };
        this.ensure().postMessage(Object.assign({ id }, msg));
      });
    }

    cancel() {
      const job = this.job;
      this.job = null;
      this.stop(); // a wasm call cannot be interrupted from outside: end the worker
      if (job) job.reject(RI.calc.CANCELLED);
    }
  }

  function channel(name) {
    return channels[name] || (channels[name] = new Channel(name));
  }

  // The loader's fast module is ready (pkg/railimpact-loader.js): workers created from
  // now on get it, so the idle ones are ended (a busy one finishes its run first, on
  // the small module, and is replaced after it).
  window.addEventListener("railimpact-fast", (e) => {
    if (!e.detail || !e.detail.ok) return;
    Object.keys(channels).forEach((n) => {
      if (!channels[n].job) channels[n].stop();
    });
  });

  RI.calc = {
    CANCELLED: [{ field: "", message: "cancelled" }],
    /** Default wall-clock budget of one worker run, s (a sweep's share on each worker). */
    BUDGET_S: 300,

    init(w) {
      wasm = w;
    },

    isCancel: (e) => e === RI.calc.CANCELLED,

    /** A closed-form scenario, on the page. Returns the result or throws [{field, message}]. */
    runHere(doc) {
      return wasm.runScenario(JSON.stringify(doc));
    },

    /**
     * The wall-clock budget of one run on a worker, s: BUDGET_S, or the page address's
     * ?budget=SECONDS (0 < s <= 86400). The core stops a run that exceeds it with a
     * message naming the budget (crate budget module).
     */
    budget() {
      const b = Number(new URLSearchParams(location.search).get("budget"));
      return isFinite(b) && b > 0 && b <= 86400 ? b : RI.calc.BUDGET_S;
    },

    /** A scenario on worker channel `name`, within the page's run budget. */
    run(name, doc, onProgress) {
      return channel(name).run({ op: "run", text: JSON.stringify(doc), budget_s: RI.calc.budget() }, onProgress);
    },

    /**
     * Runs `doc` on its own worker channel for at most `ms` of run time (the worker's
     * start-up not counted), then ends the worker. Resolves to { ok: true, ms } (the core
     * accepted and finished it), { ok: false, errors } (refused: [{field, message}]) or
     * { ok: null } (still running after `ms`: accepted so far, too long to run unasked).
     */
    check(name, doc, ms) {
      const ch = channel(name);
      let timer = 0;
      let t0 = 0;
      const done = (v) => {
        clearTimeout(timer);
        ch.stop();
        return v;
      };
      return ch
        .run({ op: "run", text: JSON.stringify(doc) }, null, () => {
          t0 = performance.now();
          timer = setTimeout(() => ch.cancel(), ms);
        })
        .then(
          () => done({ ok: true, ms: performance.now() - t0 }),
          (e) => done(e === RI.calc.CANCELLED ? { ok: null } : { ok: false, errors: Array.isArray(e) ? e : [{ field: "", message: String((e && e.message) || e) }] })
        );
    },

    validate() {
      return channel("validation").run({ op: "validate" });
    },

    /** A flat sweep's grid split by the core over `workers` (flatSweepSplit), on worker channel `name`. */
    splitSweep(name, doc, workers) {
      return channel(name).run({ op: "split", text: JSON.stringify(doc), workers });
    },

    cancel(name) {
      if (channels[name]) channels[name].cancel();
    },

    /** Whether channel `name`'s worker said in its last answer that it runs the fast module. */
    onFast(name) {
      return !!(channels[name] && channels[name].fast);
    },

    workerCount() {
      const n = navigator.hardwareConcurrency || 2;
      return Math.max(1, Math.min(4, n));
    },

    /**
     * Runs docs[k] on sweep worker k in parallel; onProgress(fraction over all,
     * weights = cells of each doc). Resolves to the results in order.
     */
    parallel(docs, weights, onProgress) {
      const total = weights.reduce((a, b) => a + b, 0) || 1;
      const done = docs.map(() => 0);
      const report = () => onProgress && onProgress(done.reduce((a, f, k) => a + f * weights[k], 0) / total);
      return Promise.all(
        docs.map((d, k) =>
          RI.calc.run("sweep" + k, d, (f) => {
            done[k] = f;
            report();
          }).then((r) => {
            done[k] = 1;
            report();
            return r;
          })
        )
      );
    },

    cancelParallel() {
      Object.keys(channels).forEach((n) => {
        if (n.indexOf("sweep") === 0) channels[n].cancel();
      });
    },
  };
})((window.RI = window.RI || {}));

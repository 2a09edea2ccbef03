// Browser benchmark of the built page (dist/). Prints ONE JSON line, then (on stderr)
// every target with its figure and PASS/MISS. Reported, never asserted (timings flake).
//
//   sweep_100x100_workers_s   the page's "Run sweep": lengths 0.5-4 in x speeds 5-100 mph,
//                             100 x 100, loaded car (table4_2_flat), rounded, split over
//                             the page's workers; from the click to the merged result.
//   per_cell_wasm_over_native (wall time x workers / cells) over the native per-cell time
//                             of `railimpact --threads 1 run` on the 20 x 100 part of the
//                             grid (same tolerance), timed in this run alternately with the
//                             page's warm thread, so both see the machine's load. Target <= 1.5.
//   per_cell_one_worker_warm_over_native  the 20 x 100 document on one warm worker (the
//                             module the page's workers run: the fast one, `fast_module`,
//                             which the bench waits for), best of 3, over native (best of 3):
//                             the core's wasm speed without worker start-up or tier-up.
//                             Target <= 1.3.
//   per_cell_one_thread_warm_over_native  the same on the page's own thread, whose module is
//                             the small one (it runs no time-domain kind itself). Reported.
//   wasm_opt_bytes, wasm_gzip_bytes, wasm_brotli_bytes  dist/pkg/no-modules/railimpact_bg.wasm
//                             after wasm-opt and its precompressed copies. Targets <= 400 KB
//                             and <= 170 KB gzipped. fast_wasm_bytes, fast_wasm_brotli_bytes:
//                             the fast module (fetched after the first result), reported.
//   beam_flat_impact_s        the beam model ("model": "beam"), one 20 ms flat impact (2 in
//                             rounded, loaded car, 30 mph), warm, page thread. Target <= 60 ms.
//   beam_sweep_20x20_workers_s  a 20 x 20 beam flat sweep split over the page's workers
//                             (RI.calc.parallel, as the page's sweep does). Target <= 10 s.
//   first_result_cached_s     navigation start to the first Jenkins result shown, second
//                             load with the service worker's cache (median of 3 reloads).
//   cold_fast3g_first_result_s  a fresh profile (no cache), network emulated as Fast 3G
//                             (1.6 Mbit/s down, 750 kbit/s up, 150 ms RTT, CDP
//                             Network.emulateNetworkConditions) and a 4x CPU slowdown
//                             (Emulation.setCPUThrottlingRate): navigation start to the first
//                             P1/P2 result. Served from dist/ with its precompressed .br/.gz
//                             (Content-Encoding negotiated, as a static server configured to
//                             serve them does); `_plain` is the same from scripts/serve.sh's
//                             server (python http.server: no compression). Target <= 3 s.
//   cold_slow3g_first_result_s  the same at Slow 3G (400 kbit/s, 400 ms RTT), reported only.
//   cold_network              for each cold load: KB transferred before the first result and
//                             when its last byte arrived (the network's share of the time;
//                             the rest is parsing, compiling and running on the slowed CPU).
//
// BENCH_SKIP_COLD=1 leaves out the cold loads, BENCH_SKIP_BEAM=1 the beam model; BENCH_DIST=dir
// benchmarks another build of the site; BENCH_NATIVE_JSON=file reuses a saved
// `railimpact bench --json` instead of running it (it takes a minute).

import { execFileSync } from "node:child_process";
import { existsSync, readFileSync, rmSync, statSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { createServer } from "node:http";
import { dirname, extname, join, normalize } from "node:path";
import { fileURLToPath } from "node:url";
import { launch, serve, stop } from "./lib.mjs";

const ROOT = join(dirname(fileURLToPath(import.meta.url)), "..", "..");
const DIST = process.env.BENCH_DIST || join(ROOT, "dist");
const log = (...a) => console.error("bench:", ...a);

async function main() {
  if (!existsSync(join(DIST, "index.html"))) throw new Error("no dist/index.html: run scripts/build-web.sh");
  const bin = join(ROOT, "target", "release", "railimpact");
  const opts = { encoding: "utf8", maxBuffer: 64 * 1024 * 1024 };
  log("native: railimpact bench --json");
  const nat = process.env.BENCH_NATIVE_JSON ? JSON.parse(readFileSync(process.env.BENCH_NATIVE_JSON, "utf8")) : JSON.parse(existsSync(bin) ? execFileSync(bin, ["bench", "--json"], opts) : execFileSync("cargo", ["run", "--release", "-q", "-p", "railimpact", "--", "bench", "--json"], { cwd: ROOT, ...opts }));
  const nativePerCell = 1 / nat.sweep_cells_per_s;

  const { url } = await serve(DIST);
  const ctx = await launch({ viewport: { width: 1366, height: 900 } });
  const page = await ctx.newPage();
  await page.goto(url + "index.html");
  await page.waitForFunction(() => document.body.dataset.firstResult === "1");
  // the loader's fast module (wasm-pack.toml [fast]) arrives after the first result; the
  // sweeps below run on it, as they do for a user who has had the page open a few seconds
  const fast = await page
    .waitForFunction(() => window.railimpactFastReady && window.railimpactFastReady(), null, { timeout: 60000 })
    .then(() => true, () => false);
  log(`fast module in use: ${fast}`);

  // the sweep, as a user runs it
  await page.click("#tab-flat");
  const set = async (path, v) => page.locator(`#panel-flat_sweep .field[data-path="${path}"] input`).fill(v);
  await page.selectOption('#panel-flat-vehicle .field[data-path="inputs.vehicle_track.preset"] select', "table4_2_flat");
  await page.selectOption('#panel-flat_sweep .field[data-path="inputs.shape"] select', "rounded");
  await set("inputs.length_min", "0.5 in");
  await set("inputs.length_max", "4 in");
  await set("inputs.length_count", "100");
  await set("inputs.speed_min", "5 mph");
  await set("inputs.speed_max", "100 mph");
  await set("inputs.speed_count", "100");
  const runs = [];
  let workers = 0;
  for (let i = 0; i < 3; i++) {
    const prev = await page.evaluate(() => document.getElementById("panel-flat_sweep").dataset.done || "");
    const t = await page.evaluate(() => performance.now());
    await page.click("#panel-flat_sweep .btn.primary");
    await page.waitForFunction((p) => {
      const el = document.getElementById("panel-flat_sweep");
      return el.dataset.done && el.dataset.done !== p && !el.classList.contains("busy");
    }, prev, { timeout: 120000 });
    const r = await page.evaluate((t0) => ({ s: (performance.now() - t0) / 1000, status: document.querySelector("#panel-flat_sweep .status").textContent }), t);
    const m = /(\d+) cells in ([\d.]+) s on (\d+) worker/.exec(r.status);
    if (!m || m[1] !== "10000") throw new Error("unexpected sweep status: " + r.status);
    workers = Number(m[3]);
    runs.push(Number(m[2]));
    log(`sweep ${i + 1}: ${r.status} (click to shown ${r.s.toFixed(3)} s)`);
  }
  runs.sort((a, b) => a - b);
  const sweepS = runs[1];

  // the same cells on one thread, warm (no workers, no splitting): the core's own speed,
  // against native `railimpact --threads 1 run` of the same document timed the same way
  // and alternated with it, so both see the same load on the machine
  const doc20 = { version: 1, kind: "flat_sweep", units: "us", inputs: { vehicle_track: { preset: "table4_2_flat" }, shape: "rounded", length_min: "0.5 in", length_max: "4 in", length_count: 20, speed_min: "5 mph", speed_max: "100 mph", speed_count: 100 } };
  const docFile = join(tmpdir(), `railimpact-bench-${process.pid}.json`);
  writeFileSync(docFile, JSON.stringify(doc20));
  const wasmOnce = () =>
    page.evaluate(async (doc) => {
      const w = await railimpactInit();
      const t = performance.now();
      w.runScenario(JSON.stringify(doc));
      return (performance.now() - t) / 1000 / 2000;
    }, doc20);
  const nativeOnce = () => {
    const t = performance.now();
    if (existsSync(bin)) execFileSync(bin, ["--threads", "1", "run", docFile], opts);
    return (performance.now() - t) / 1000 / 2000;
  };
  // and on one warm worker, where the page runs every time-domain calculation (the fast
  // module once loaded): the run's message to its answer, a result of 2,000 cells
  const workerOnce = () =>
    page.evaluate(async (doc) => {
      const t = performance.now();
      await RI.calc.run("bench-one", doc);
      return (performance.now() - t) / 1000 / 2000;
    }, doc20);
  await wasmOnce(); // warm-up: tier-up of the wasm code
  await workerOnce();
  const ws = [];
  const wk = [];
  const ns = [];
  for (let i = 0; i < 3; i++) {
    ns.push(nativeOnce());
    ws.push(await wasmOnce());
    wk.push(await workerOnce());
  }
  rmSync(docFile, { force: true });
  const single = Math.min(...ws);
  const singleWorker = Math.min(...wk);
  const nativeSame = existsSync(bin) ? Math.min(...ns) : nativePerCell;
  log(`one thread, warm: page's module ${(single * 1e6).toFixed(1)} µs per cell, one worker (${fast ? "fast" : "page's"} module) ${(singleWorker * 1e6).toFixed(1)} µs; native, same document, same window: ${(nativeSame * 1e6).toFixed(1)} µs (bench --json: ${(nativePerCell * 1e6).toFixed(1)} µs)`);

  // the beam model: one 20 ms flat impact on this thread (warm), and a 20 x 20 sweep on
  // the page's workers
  const skipBeam = process.env.BENCH_SKIP_BEAM === "1";
  const beamImpact = skipBeam ? NaN : await page.evaluate(async () => {
    const w = await railimpactInit();
    const doc = { version: 1, kind: "impact", units: "us", inputs: { model: "beam", speed: "30 mph", duration: "20 ms", vehicle_track: { preset: "table4_2_flat" }, excitations: [{ type: "flat", shape: "rounded", length: "2 in" }] } };
    w.runScenario(JSON.stringify(doc));
    const ts = [];
    for (let i = 0; i < 3; i++) {
      const t = performance.now();
      w.runScenario(JSON.stringify(doc));
      ts.push((performance.now() - t) / 1000);
    }
    return Math.min(...ts);
  });
  log(`beam model, one 20 ms flat impact: ${(beamImpact * 1e3).toFixed(1)} ms (native ${((nat.beam?.flat_impact_s ?? NaN) * 1e3).toFixed(1)} ms)`);
  const beamSweep = skipBeam ? { s: NaN, workers: 0 } : await page.evaluate(async () => {
    const nw = RI.calc.workerCount();
    const n = 20;
    const lengths = Array.from({ length: n }, (_, i) => 0.5 + (3.5 * i) / (n - 1));
    const docs = [];
    const weights = [];
    for (let k = 0; k < nw; k++) {
      const a = Math.floor((k * n) / nw);
      const b = Math.floor(((k + 1) * n) / nw);
      if (b <= a) continue;
      docs.push({ version: 1, kind: "flat_sweep", units: "us", inputs: { model: "beam", vehicle_track: { preset: "table4_2_flat" }, shape: "rounded", length_min: lengths[a] + " in", length_max: lengths[b - 1] + " in", length_count: b - a, speed_min: "5 mph", speed_max: "100 mph", speed_count: n } });
      weights.push((b - a) * n);
    }
    const t = performance.now();
    await RI.calc.parallel(docs, weights, null);
    return { s: (performance.now() - t) / 1000, workers: docs.length };
  });
  log(`beam model, 20 x 20 sweep on ${beamSweep.workers} workers: ${beamSweep.s.toFixed(2)} s`);

  // second load from the service worker's cache, opening on the joint section
  await page.click("#tab-joint");
  await page.waitForTimeout(600); // the page saves its state (debounced)
  await page.goto(url + "index.html");
  await page.evaluate(() => navigator.serviceWorker.ready);
  await page.waitForFunction(() => !!navigator.serviceWorker.controller, null, { timeout: 20000 });
  const firsts = [];
  for (let i = 0; i < 3; i++) {
    await page.reload();
    await page.waitForFunction(() => document.body.dataset.firstResult === "1");
    const s = await page.evaluate(() => {
      const m = performance.getEntriesByName("ri-first-result")[0];
      return m ? m.startTime / 1000 : NaN;
    });
    const ctrl = await page.evaluate(() => !!navigator.serviceWorker.controller);
    if (!ctrl) throw new Error("the reload was not served by the service worker");
    firsts.push(s);
    log(`cached load ${i + 1}: first Jenkins result at ${s.toFixed(3)} s`);
  }
  firsts.sort((a, b) => a - b);

  const hw = await page.evaluate(() => navigator.hardwareConcurrency);
  await ctx.close();

  // cold loads: fresh profile, throttled network and CPU
  const cold = {};
  if (process.env.BENCH_SKIP_COLD !== "1") {
    const pre = await servePrecompressed(DIST);
    const nets = {
      fast3g: { latency: 150, downloadThroughput: 1.6e6 / 8, uploadThroughput: 750e3 / 8 },
      slow3g: { latency: 400, downloadThroughput: 400e3 / 8, uploadThroughput: 400e3 / 8 },
    };
    for (const [name, net, base] of [["fast3g", nets.fast3g, pre.url], ["fast3g_plain", nets.fast3g, url], ["slow3g", nets.slow3g, pre.url]]) {
      cold[name] = await coldLoad(base, net);
      cold[name + "_net"] = coldNet[base + JSON.stringify(net)];
      log(`cold load, ${name}: first result at ${cold[name].toFixed(3)} s`);
    }
    pre.close();
  }

  const wasmPath = join(DIST, "pkg", "no-modules", "railimpact_bg.wasm");
  const fastPath = join(DIST, "pkg", "no-modules", "railimpact_fast_bg.wasm");
  const wasmBytes = statSync(wasmPath).size;
  const sizeOf = (p) => (existsSync(p) ? statSync(p).size : NaN);
  const perCell = (sweepS * workers) / 10000;
  const out = {
    sweep_100x100_workers_s: Number(sweepS.toFixed(3)),
    workers,
    per_cell_wasm_over_native: Number((perCell / nativeSame).toFixed(2)),
    wasm_opt_bytes: wasmBytes,
    first_result_cached_s: Number(firsts[1].toFixed(3)),
    native_sweep_100x100_s: Number((10000 * nativePerCell).toFixed(3)),
    fast_module: fast,
    per_cell_one_worker_warm_over_native: Number((singleWorker / nativeSame).toFixed(2)),
    per_cell_one_thread_warm_over_native: Number((single / nativeSame).toFixed(2)),
    native_per_cell_same_window_s: Number(nativeSame.toPrecision(4)),
    wasm_gzip_bytes: sizeOf(wasmPath + ".gz"),
    wasm_brotli_bytes: sizeOf(wasmPath + ".br"),
    fast_wasm_bytes: sizeOf(fastPath),
    fast_wasm_brotli_bytes: sizeOf(fastPath + ".br"),
    beam_flat_impact_s: Number(beamImpact.toFixed(4)),
    beam_sweep_20x20_workers_s: Number(beamSweep.s.toFixed(3)),
    cold_fast3g_first_result_s: cold.fast3g ?? null,
    cold_fast3g_plain_first_result_s: cold.fast3g_plain ?? null,
    cold_slow3g_first_result_s: cold.slow3g ?? null,
    cold_network: { fast3g: cold.fast3g_net ?? null, fast3g_plain: cold.fast3g_plain_net ?? null, slow3g: cold.slow3g_net ?? null },
    hardware_concurrency: hw,
    load_average: Number(readFileSync("/proc/loadavg", "utf8").split(" ")[0]),
  };
  console.log(JSON.stringify(out));
  const targets = [
    ["page's 100 x 100 sweep on workers, per cell over native", out.per_cell_wasm_over_native, 1.5, "x"],
    ["one warm thread (a worker, the module it runs), per cell over native", out.per_cell_one_worker_warm_over_native, 1.3, "x"],
    ["one warm thread (the page's own, small module), per cell over native", out.per_cell_one_thread_warm_over_native, 1.3, "x"],
    ["wasm after wasm-opt (the page's module; the fast one is fetched after the first result)", out.wasm_opt_bytes / 1000, 400, "KB"],
    ["wasm gzipped", out.wasm_gzip_bytes / 1000, 170, "KB"],
    ["beam model, one 20 ms flat impact", out.beam_flat_impact_s * 1e3, 60, "ms"],
    ["beam model, 20 x 20 sweep on the page's workers", out.beam_sweep_20x20_workers_s, 10, "s"],
    ["first result, site cached", out.first_result_cached_s, 1, "s"],
    ["first P1/P2 result, cold, Fast 3G + 4x CPU (precompressed)", out.cold_fast3g_first_result_s, 3, "s"],
  ];
  for (const [name, v, t, unit] of targets) {
    const pass = typeof v === "number" && Number.isFinite(v) && v <= t;
    console.error(`bench: ${pass ? "PASS" : "MISS"} ${name}: ${typeof v === "number" ? v.toFixed(3) : v} ${unit} (target <= ${t} ${unit})`);
  }
  if (out.cold_slow3g_first_result_s != null) console.error(`bench: (reported) first result, cold, Slow 3G + 4x CPU: ${out.cold_slow3g_first_result_s.toFixed(3)} s`);
}

const TYPES = { ".html": "text/html", ".js": "text/javascript", ".mjs": "text/javascript", ".css": "text/css", ".wasm": "application/wasm", ".json": "application/json", ".svg": "image/svg+xml", ".png": "image/png", ".ico": "image/x-icon", ".webmanifest": "application/manifest+json", ".txt": "text/plain" };

/** A static server of `dir` on 127.0.0.1 that sends the precompressed .br/.gz copy of a
 *  file when the request accepts that encoding (what a server set up for dist/ does). */
async function servePrecompressed(dir) {
  const server = createServer((req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url, "http://x").pathname)).replace(/^([/\\])+/, "");
    let file = join(dir, path || "index.html");
    if (!file.startsWith(dir) || !existsSync(file)) {
      res.writeHead(404);
      res.end();
      return;
    }
    if (statSync(file).isDirectory()) file = join(file, "index.html");
    const accept = String(req.headers["accept-encoding"] || "");
    const headers = { "Content-Type": TYPES[extname(file)] || "application/octet-stream", Vary: "Accept-Encoding", "Cache-Control": "no-cache" };
    let body;
    if (/\bbr\b/.test(accept) && existsSync(file + ".br")) {
      body = readFileSync(file + ".br");
      headers["Content-Encoding"] = "br";
    } else if (/\bgzip\b/.test(accept) && existsSync(file + ".gz")) {
      body = readFileSync(file + ".gz");
      headers["Content-Encoding"] = "gzip";
    } else body = readFileSync(file);
    headers["Content-Length"] = body.length;
    res.writeHead(200, headers);
    res.end(body);
  });
  await new Promise((r) => server.listen(0, "127.0.0.1", r));
  return { url: `http://127.0.0.1:${server.address().port}/`, close: () => server.close() };
}

const coldNet = {};

/** Navigation start to the page's first result (the "ri-first-result" mark), s, in a
 *  fresh profile with the network emulated as `net` and the CPU slowed 4x. */
async function coldLoad(base, net) {
  const ctx = await launch({ viewport: { width: 1366, height: 900 } });
  try {
    const page = await ctx.newPage();
    const cdp = await ctx.newCDPSession(page);
    await cdp.send("Network.enable");
    await cdp.send("Network.setCacheDisabled", { cacheDisabled: true });
    await cdp.send("Network.emulateNetworkConditions", { offline: false, ...net });
    await cdp.send("Emulation.setCPUThrottlingRate", { rate: 4 });
    await page.goto(base + "index.html", { timeout: 180000 });
    await page.waitForFunction(() => document.body.dataset.firstResult === "1", null, { timeout: 180000 });
    const r = await page.evaluate(() => {
      const m = performance.getEntriesByName("ri-first-result")[0];
      const t = m ? m.startTime : NaN;
      // the network's share: the last response that ended before the first result
      const res = performance.getEntriesByType("resource").filter((e) => e.responseEnd <= t);
      const nav = performance.getEntriesByType("navigation")[0];
      const ends = res.map((e) => e.responseEnd).concat(nav ? [nav.responseEnd] : []);
      const bytes = res.reduce((a, e) => a + (e.transferSize || 0), nav ? nav.transferSize || 0 : 0);
      return { s: t / 1000, net: Math.max(0, ...ends) / 1000, bytes };
    });
    log(`  ${(r.bytes / 1000).toFixed(0)} KB transferred before the first result, the last byte at ${r.net.toFixed(3)} s`);
    coldNet[base + JSON.stringify(net)] = { last_byte_s: Number(r.net.toFixed(3)), kb: Math.round(r.bytes / 1000) };
    return Number(r.s.toFixed(3));
  } finally {
    await ctx.close().catch(() => {});
  }
}

let code = 1;
try {
  await main();
  code = 0;
} catch (e) {
  console.error("bench: " + (e.stack || e));
} finally {
  await stop();
}
process.exit(code);

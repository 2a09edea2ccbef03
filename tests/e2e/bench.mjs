// Browser benchmark of the built page (dist/). Prints ONE JSON line:
//   {"sweep_100x100_workers_s", "workers", "per_cell_wasm_over_native",
//    "wasm_opt_bytes", "first_result_cached_s", ...}
// Reported, never asserted (timings flake). Targets: < 1 s, <= 1.5x, <= 400 KB, <= 1 s.
//
//   sweep_100x100_workers_s   the page's "Run sweep": lengths 0.5-4 in x speeds 5-100 mph,
//                             100 x 100, loaded car (table4_2_flat), rounded, split over
//                             the page's workers; from the click to the merged result.
//   per_cell_wasm_over_native (wall time x workers / cells) over native 1 / sweep_cells_per_s
//                             of `railimpact bench --json` (same grid, same tolerance),
//                             measured in this run.
//   per_cell_one_thread_warm_over_native  the same on the page's thread after a warm-up:
//                             the core's wasm speed without worker start-up or tier-up.
//   wasm_opt_bytes            size of dist/pkg/no-modules/railimpact_bg.wasm (after wasm-opt).
//   first_result_cached_s     navigation start to the first Jenkins result shown, second
//                             load with the service worker's cache (median of 3 reloads).

import { execFileSync } from "node:child_process";
import { existsSync, statSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { launch, serve, stop } from "./lib.mjs";

const ROOT = join(dirname(fileURLToPath(import.meta.url)), "..", "..");
const DIST = join(ROOT, "dist");
const log = (...a) => console.error("bench:", ...a);

async function main() {
  if (!existsSync(join(DIST, "index.html"))) throw new Error("no dist/index.html: run scripts/build-web.sh");
  const bin = join(ROOT, "target", "release", "railimpact");
  const opts = { encoding: "utf8", maxBuffer: 64 * 1024 * 1024 };
  log("native: railimpact bench --json");
  const nat = JSON.parse(existsSync(bin) ? execFileSync(bin, ["bench", "--json"], opts) : execFileSync("cargo", ["run", "--release", "-q", "-p", "railimpact", "--", "bench", "--json"], { cwd: ROOT, ...opts }));
  const nativePerCell = 1 / nat.sweep_cells_per_s;

  const { url } = await serve(DIST);
  const ctx = await launch({ viewport: { width: 1366, height: 900 } });
  const page = await ctx.newPage();
  await page.goto(url + "index.html");
  await page.waitForFunction(() => document.body.dataset.firstResult === "1");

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

  // the same cells on one thread, warm (no workers, no splitting): the core's own speed
  const single = await page.evaluate(async () => {
    const w = await railimpactInit();
    const doc = { version: 1, kind: "flat_sweep", units: "us", inputs: { vehicle_track: { preset: "table4_2_flat" }, shape: "rounded", length_min: "0.5 in", length_max: "4 in", length_count: 20, speed_min: "5 mph", speed_max: "100 mph", speed_count: 100 } };
    w.runScenario(JSON.stringify(doc)); // warm-up: tier-up of the wasm code
    const t = performance.now();
    w.runScenario(JSON.stringify(doc));
    return (performance.now() - t) / 1000 / 2000;
  });
  log(`one thread, warm: ${(single * 1e6).toFixed(1)} µs per cell (native ${(nativePerCell * 1e6).toFixed(1)} µs)`);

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

  const wasmBytes = statSync(join(DIST, "pkg", "no-modules", "railimpact_bg.wasm")).size;
  const perCell = (sweepS * workers) / 10000;
  const out = {
    sweep_100x100_workers_s: Number(sweepS.toFixed(3)),
    workers,
    per_cell_wasm_over_native: Number((perCell / nativePerCell).toFixed(2)),
    wasm_opt_bytes: wasmBytes,
    first_result_cached_s: Number(firsts[1].toFixed(3)),
    native_sweep_100x100_s: Number((10000 * nativePerCell).toFixed(3)),
    per_cell_one_thread_warm_over_native: Number((single / nativePerCell).toFixed(2)),
    hardware_concurrency: await page.evaluate(() => navigator.hardwareConcurrency),
  };
  console.log(JSON.stringify(out));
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

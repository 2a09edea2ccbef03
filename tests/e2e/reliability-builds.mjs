// Reliability checks of the page (issue 16), in headless Chromium: builds and deploys.
//   builds   two builds served in turn on ONE origin (same port), the second with OLDER
//            file dates (a rollback, `cp -p`): no page load ever runs files of two
//            builds, the new build is offered ("a new version is ready") and applied
//            on Reload, also after a browser restart; then a rollback the same way;
//   build    precompressed .br/.gz beside the wasm and scripts; the loading state
//            names the stage; scripts preloaded; the workers' fast module (fetched
//            after the first result, the same results as the page's module).
// reliability-inputs.mjs and reliability-links.mjs have the other reliability checks.
// Uses www/ and the wasm in www/pkg from scripts/build-web.sh, and dist/ for the
// loading check. Prints one line per check; exits 1 on a failure.
//   node tests/e2e/reliability-builds.mjs [words]   only the checks whose names contain a word
// RELIABILITY_SRC=<dir> RELIABILITY_STAMP=0 runs the build checks on another site
// source without the build stamps, RELIABILITY_DIST=<dir> the loading check on another
// built site (to see what an older page does).

import { execFileSync } from "node:child_process";
import { appendFileSync, cpSync, existsSync, readFileSync, readdirSync, renameSync, rmSync, statSync, symlinkSync, utimesSync } from "node:fs";
import { mkdtemp } from "node:fs/promises";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { CHROMIUM, CHROMIUM_ARGS, EXPECTED_LOAD_ERRORS, ROOT, assert, assertNoPageErrors, checks, firstResult, launch, runChecks, serve } from "./lib.mjs";

const HERE = dirname(fileURLToPath(import.meta.url));
const DIST = process.env.RELIABILITY_DIST || join(ROOT, "dist");
const SRC = process.env.RELIABILITY_SRC || join(ROOT, "www");
const STAMP = process.env.RELIABILITY_STAMP !== "0";

const { check, newPage, results, watched } = checks();
const ready = (page) => firstResult(page, 60000);
const t0 = Date.now();

// --- builds ------------------------------------------------------------------------

/** A copy of the site source marked `label` in every script, stamped like build-web.sh. */
function makeBuild(label, out) {
  rmSync(out, { recursive: true, force: true });
  cpSync(SRC, out, { recursive: true, filter: (p) => !p.endsWith(".d.ts") });
  const walk = (d) => {
    for (const n of readdirSync(d)) {
      const p = join(d, n);
      if (statSync(p).isDirectory()) walk(p);
      else if (n.endsWith(".js") && n !== "sw.js") appendFileSync(p, `\n;(self.__testMarks=self.__testMarks||[]).push(${JSON.stringify(label)});\n`);
    }
  };
  walk(out);
  if (STAMP) execFileSync("python3", [join(ROOT, "scripts/web/stamp_build.py"), "--dir", out, "--single", "railimpact.html"], { stdio: "pipe" });
}

function setDates(dir, when) {
  const walk = (d) => {
    for (const n of readdirSync(d)) {
      const p = join(d, n);
      if (statSync(p).isDirectory()) walk(p);
      utimesSync(p, when, when);
    }
  };
  walk(dir);
}

/** Points the served directory at `dir` (an atomic rename of a symlink). */
function deploy(site, dir) {
  const tmp = site + ".new";
  rmSync(tmp, { force: true });
  symlinkSync(dir, tmp);
  renameSync(tmp, site);
}

/**
 * Clicks Reload on the update offer and waits for the page's load. On a timeout the
 * error says where the page and its service workers were (this step timed out in 2 of
 * 5 CI runs, each passing when run again, and never here: the next failure must say
 * more than "Timeout").
 */
async function reloadOnOffer(page) {
  try {
    await Promise.all([page.waitForEvent("load", { timeout: 30000 }), page.click('#notice-update [data-action="Reload"]')]);
  } catch (e) {
    const state = await page
      .evaluate(async () => {
        const reg = await navigator.serviceWorker.getRegistration();
        const w = (x) => (x ? new URL(x.scriptURL).search + " " + x.state : "none");
        return JSON.stringify({
          url: location.href,
          readyState: document.readyState,
          build: document.documentElement.dataset.build || "",
          controller: w(navigator.serviceWorker.controller),
          installing: w(reg && reg.installing),
          waiting: w(reg && reg.waiting),
          active: w(reg && reg.active),
          notice: (document.getElementById("notice-update") || {}).textContent || "",
        });
      })
      .catch((err) => "page state unreadable: " + err.message);
    throw new Error(e.message.split("\n")[0] + "; page then: " + state);
  }
}

/** What the loaded page runs: its marks (one per script), build stamp, update offer. */
async function loaded(page) {
  return page.evaluate(() => ({
    marks: Array.from(new Set(self.__testMarks || [])),
    count: (self.__testMarks || []).length,
    build: document.documentElement.dataset.build || "",
    mixed: document.documentElement.dataset.mixed || "",
    controlled: !!navigator.serviceWorker.controller,
    update: !!document.getElementById("notice-update") && !document.getElementById("notice-update").hidden,
  }));
}

async function oneBuild(page, label, what) {
  await ready(page);
  const s = await loaded(page);
  assert(s.marks.length === 1 && s.marks[0] === label, `${what}: the page ran scripts of builds ${JSON.stringify(s.marks)}, expected only ${label}`);
  assert(!s.mixed, `${what}: the page reports mixed builds: ${s.mixed}`);
  return s;
}

async function buildChecks() {
  const work = await mkdtemp(join(tmpdir(), "railimpact-builds-"));
  const [A, B, A2] = ["A", "B", "A2"].map((l) => join(work, l));
  makeBuild("A", A);
  makeBuild("B", B);
  const site = join(work, "site");
  deploy(site, A);
  const srv = await serve(site);
  const url = srv.url + "index.html";
  const profile = await mkdtemp(join(tmpdir(), "railimpact-profile-"));
  const open = () => chromium.launchPersistentContext(profile, { executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS, viewport: { width: 1366, height: 900 } });
  let ctx = await open();
  const notes = [];
  try {
    let p = await newPage(ctx, "builds");
    await p.goto(url);
    await oneBuild(p, "A", "first visit");
    await p.waitForFunction(() => !!navigator.serviceWorker.controller, null, { timeout: 30000 });
    await p.reload();
    await oneBuild(p, "A", "second load");

    // the new build, its files dated before the old build's (rollback, cp -p)
    setDates(B, new Date("2001-01-01T00:00:00Z"));
    deploy(site, B);
    if (!STAMP) {
      // an older page has no update offer: record what each load ran, then fail
      const seen = [];
      for (let i = 0; i < 6; i++) {
        if (i === 4) {
          await ctx.close();
          ctx = await open();
          p = await newPage(ctx, "builds after restart");
          await p.goto(url);
        } else {
          await p.reload();
        }
        await ready(p);
        await p.waitForTimeout(1500);
        seen.push((i >= 4 ? "restart:" : "") + (await loaded(p)).marks.join("+"));
      }
      throw new Error("loads after deploying B (older dates): " + seen.join(", "));
    }
    await p.reload();
    let s = await oneBuild(p, "A", "first load after B was deployed");
    await p.waitForFunction(() => {
      const n = document.getElementById("notice-update");
      return n && !n.hidden;
    }, null, { timeout: 30000 });
    for (let i = 0; i < 3; i++) {
      await p.reload();
      s = await oneBuild(p, "A", `reload ${i + 1} before accepting the update`);
      await p.waitForFunction(() => document.getElementById("notice-update") && !document.getElementById("notice-update").hidden, null, { timeout: 30000 });
    }
    notes.push("A kept, update offered on 4 loads");
    const other = await newPage(ctx, "builds, second tab");
    await other.goto(url);
    await oneBuild(other, "A", "a second tab before the update");
    await reloadOnOffer(p);
    s = await oneBuild(p, "B", "after Reload on the update offer");
    await other.waitForFunction(() => /another tab/.test(document.getElementById("notice-update")?.textContent || ""), null, { timeout: 10000 });
    await other.close();
    notes.push("the other tab of A told to reload");
    assert(s.controlled, "B is not served by the service worker");
    await p.waitForFunction(() => document.querySelector("#panel-joint_impact")?.dataset.done, null, { timeout: 60000 });
    notes.push("Reload gave B (worker run done)");

    // a browser restart keeps B
    await ctx.close();
    ctx = await open();
    p = await newPage(ctx, "builds after restart");
    await p.goto(url);
    await oneBuild(p, "B", "after a browser restart");

    // rollback to A, dated even earlier
    makeBuild("A", A2);
    setDates(A2, new Date("2000-01-01T00:00:00Z"));
    deploy(site, A2);
    await p.reload();
    await oneBuild(p, "B", "first load after the rollback");
    await p.waitForFunction(() => document.getElementById("notice-update") && !document.getElementById("notice-update").hidden, null, { timeout: 30000 });
    await reloadOnOffer(p);
    await oneBuild(p, "A", "after Reload on the rollback");
    notes.push("rollback offered and applied");
  } finally {
    await ctx.close();
    await srv.close();
    rmSync(profile, { recursive: true, force: true });
    rmSync(work, { recursive: true, force: true });
  }
  return notes.join("; ");
}

// --- main --------------------------------------------------------------------------

async function main() {
  await check("builds: two builds in turn on one origin (older file dates), never mixed, update offered and applied", buildChecks);
  if (!existsSync(join(DIST, "index.html"))) throw new Error("dist/index.html missing: run scripts/build-web.sh");
  const { url } = await serve(DIST);
  const page0 = url + "index.html";

  await check("build: precompressed .br/.gz beside the wasm and scripts; loading state names the stage", async () => {
    const miss = ["pkg/no-modules/railimpact_bg.wasm", "pkg/no-modules/railimpact.js", "js/main.js", "index.html"].flatMap((f) => [".br", ".gz"].map((e) => f + e)).filter((f) => !existsSync(join(DIST, f)));
    assert(!miss.length, "missing " + miss.join(", "));
    const ctx = await launch({ viewport: { width: 1366, height: 900 } });
    const p = await newPage(ctx, "loading");
    const texts = [];
    await p.exposeFunction("__seen", (t) => texts.push(t));
    await p.addInitScript(() => window.addEventListener("railimpact-loading", (e) => window.__seen(e.detail.stage)));
    await p.goto(page0);
    await ready(p);
    await ctx.close();
    assert(texts.includes("ready") && (texts.includes("download") || texts.includes("compile")), "stages " + texts.join(","));
    const w = statSync(join(DIST, "pkg/no-modules/railimpact_bg.wasm")).size;
    const br = statSync(join(DIST, "pkg/no-modules/railimpact_bg.wasm.br")).size;
    return `wasm ${w} -> ${br} bytes brotli; stages ${Array.from(new Set(texts)).join(" → ")}`;
  });

  await check("build: every script of the page is preloaded from its head, so on a slow network they download together", async () => {
    const html = readFileSync(join(DIST, "index.html"), "utf8");
    const scripts = [...html.matchAll(/<script src="([^"]+)"><\/script>/g)].map((m) => m[1]);
    const preloads = [...html.matchAll(/<link rel="preload" href="([^"]+)" as="script">/g)].map((m) => m[1]);
    assert(scripts.length > 5 && JSON.stringify(preloads) === JSON.stringify(scripts), `scripts ${scripts.length}, preloaded ${preloads.length}`);
    // 150 ms per round trip: fetched one after another, each script would start only
    // after the one before it ended (25 round trips); preloaded, all start before any ends
    const ctx = await launch({ viewport: { width: 1366, height: 900 } });
    const p = await newPage(ctx, "preload");
    const cdp = await ctx.newCDPSession(p);
    await cdp.send("Network.enable");
    await cdp.send("Network.emulateNetworkConditions", { offline: false, latency: 150, downloadThroughput: 1.6e6 / 8, uploadThroughput: 750e3 / 8 });
    await p.goto(page0);
    await ready(p);
    const t = await p.evaluate(() => performance.getEntriesByType("resource").filter((e) => /\.js$/.test(new URL(e.name).pathname) && !/worker/.test(e.name)).map((e) => [e.startTime, e.responseEnd]));
    await ctx.close();
    const lastStart = Math.max(...t.map((x) => x[0]));
    const firstEnd = Math.min(...t.map((x) => x[1]));
    assert(t.length >= scripts.length && lastStart < firstEnd, `${t.length} scripts; the last started at ${lastStart.toFixed(0)} ms, the first ended at ${firstEnd.toFixed(0)} ms`);
    return `${scripts.length} scripts preloaded; all ${t.length} requested by ${lastStart.toFixed(0)} ms, before the first arrived (${firstEnd.toFixed(0)} ms)`;
  });

  await check("build: the workers run the fast module, fetched after the first result, with the page's results to the bit", async () => {
    assert(existsSync(join(DIST, "pkg/no-modules/railimpact_fast_bg.wasm")), "no pkg/no-modules/railimpact_fast_bg.wasm in dist/ (wasm-pack.toml [fast])");
    const ctx = await launch({ viewport: { width: 1366, height: 900 } });
    const p = await newPage(ctx, "fast");
    await p.goto(page0);
    await ready(p);
    await p.waitForFunction(() => window.railimpactFastReady(), null, { timeout: 60000 });
    const r = await p.evaluate(async () => {
      const res = performance.getEntriesByType("resource");
      const small = res.find((e) => /\/railimpact_bg\.wasm$/.test(e.name));
      const fast = res.find((e) => /\/railimpact_fast_bg\.wasm$/.test(e.name));
      const first = performance.getEntriesByName("ri-first-result")[0];
      // a time-domain run and a sweep on a worker (the fast module now) and on the page's
      // own module; every number printed shortest-round-trip, so equal text = equal bits
      const text = (v) => JSON.stringify(v, (k, x) => (x instanceof Float64Array ? Array.from(x) : x));
      const docs = [
        { version: 1, kind: "impact", units: "us", inputs: { speed: "65 mph", vehicle_track: { preset: "table4_2_joint" }, excitations: [{ type: "joint", preset: "joint50" }], p2_lowpass: "200 Hz" } },
        { version: 1, kind: "flat_sweep", units: "us", inputs: { vehicle_track: { preset: "table4_2_flat" }, shape: "rounded", length_min: "0.5 in", length_max: "4 in", length_count: 8, speed_min: "5 mph", speed_max: "100 mph", speed_count: 12 } },
      ];
      const w = await railimpactInit();
      const same = [];
      for (const d of docs) {
        const a = text(await RI.calc.run("fast-check", d));
        const b = text(w.runScenario(JSON.stringify(d)));
        same.push([d.kind, a === b, a.length]);
      }
      return { smallEnd: small && small.responseEnd, fastStart: fast && fast.startTime, first: first && first.startTime, onFast: RI.calc.onFast("fast-check"), same };
    });
    await ctx.close();
    assert(r.fastStart !== undefined && r.smallEnd !== undefined, "resources: " + JSON.stringify(r));
    // the loader waits FAST_DELAY_MS (1.5 s) after the page's module is ready
    assert(r.fastStart >= r.smallEnd + 1000, `fast module requested at ${r.fastStart} ms, the page's wasm arrived at ${r.smallEnd} ms`);
    assert(r.onFast, "the worker's answers say it ran the page's (small) module");
    for (const [kind, eq, n] of r.same) assert(eq && n > 1000, `${kind}: the worker's result differs from the page module's (${n} chars)`);
    return `fast module requested ${(r.fastStart - r.smallEnd).toFixed(0)} ms after the page's arrived (first result at ${r.first.toFixed(0)} ms); ${r.same.map((x) => `${x[0]} ${x[2]} chars equal`).join(", ")}`;
  });

  await check("no page errors on any page", () => assertNoPageErrors(watched, { ignore: EXPECTED_LOAD_ERRORS }));
}

await runChecks(main, results, { t0, label: "reliability builds" });

// The page in the engines tablets run (issue 14): a smoke of every section in Firefox
// ESR (geckodriver), WebKitGTK's MiniBrowser (WebKitWebDriver, under Xvfb; the engine
// of Safari and of every iPad browser) and Chromium (chromedriver), through the small
// W3C WebDriver client in webdriver.mjs. scripts/test-all.sh runs it after run.mjs.
//
//   node tests/e2e/engines.mjs                   chromium, firefox and webkit, in turn
//   node tests/e2e/engines.mjs firefox webkit    only these engines
//
// Per engine, on a fresh profile and a fresh server (its own origin):
//   1. dist/index.html computes Jenkins P1/P2 on the Dipped joint tab; the numbers equal
//      `railimpact run examples/jenkins_nominal_joint.json` (the native CLI)
//   2. every section shows its results; the flat sweep (24 × 30 cells) runs on workers
//      and finishes; every number shown is recorded for step 7
//   3. a share link made here restores its inputs (and not the later saved ones)
//   4. with the service worker in control, the server is stopped and a reload computes
//      (skipped, and said so, where the engine has no service worker in this setup)
//   5. dist/railimpact.html from file:// computes Jenkins and a joint passage (Blob worker)
// and at the end: 7. the numbers every engine showed are the same as the first engine's.
// Prints one line per check with its time, and "N passed, M failed"; exits 1 on a failure.

import { existsSync } from "node:fs";
import { join } from "node:path";
import { KIP, ROOT, SECTIONS, assert, fileUrl, fmt4, native as nativeRun, serve, stop } from "./lib.mjs";
import { ENGINES, startEngine, stopEngines } from "./webdriver.mjs";

const DIST = join(ROOT, "dist");
const asked = process.argv.slice(2);
const engines = asked.length ? asked : ["chromium", "firefox", "webkit"];
const results = [];
const t0 = Date.now();

for (const e of engines) if (!ENGINES[e]) throw new Error(`unknown engine "${e}" (${Object.keys(ENGINES).join(", ")})`);

async function check(name, fn) {
  const t = Date.now();
  try {
    const note = await fn();
    results.push({ name, ok: true, skipped: note && note.skipped });
    const text = note && note.skipped ? `SKIP: ${note.skipped}` : note || "";
    console.log(`${note && note.skipped ? "skip " : "ok   "} ${name} (${((Date.now() - t) / 1000).toFixed(1)} s)${text ? ": " + text : ""}`);
  } catch (e) {
    results.push({ name, ok: false });
    console.log(`FAIL  ${name} (${((Date.now() - t) / 1000).toFixed(1)} s): ${e && e.message ? e.message : e}`);
  }
}

/** `railimpact run <example>` with the native CLI: its results. */
const native = (example) => nativeRun(example).results;

// --- in-page probes (sent as source: self-contained) ------------------------------

const firstResult = () => document.body.dataset.firstResult === "1";

/** Panel `k` idle with a result newer than `prev`, or its error message. */
const panelState = (k, prev) => {
  const el = document.getElementById("panel-" + k);
  if (!el) return null;
  const err = el.querySelector(".status.error");
  if (err && err.textContent) return { error: err.textContent };
  return el.dataset.done && el.dataset.done !== prev && !el.classList.contains("busy") ? { done: el.dataset.done } : null;
};

/**
 * Every result panel `k` shows: [key, SI value, text] of its big values and value rows,
 * and [table:row:column, null, text] of the cells of its result tables.
 */
const panelValues = (k) => {
  const p = "#panel-" + k;
  const vals = Array.from(document.querySelectorAll(p + " .big[data-key], " + p + " .value-row[data-key]")).map((e) => [
    e.dataset.key,
    Number(e.dataset.si),
    (e.querySelector(".big-value, dd") || e).textContent.trim(),
  ]);
  document.querySelectorAll(p + " .out table").forEach((t, ti) =>
    t.querySelectorAll("tr").forEach((tr, ri) => tr.querySelectorAll("td").forEach((td, ci) => vals.push(["table" + ti + ":" + ri + ":" + ci, null, td.textContent.trim()])))
  );
  return vals;
};

/** Per visible canvas of panel `k`: the share of sampled pixels that are not white. */
const chartInk = (k) =>
  Array.from(document.querySelectorAll("#panel-" + k + " canvas"))
    .filter((c) => c.width > 0 && c.height > 0 && c.getClientRects().length > 0)
    .map((c) => {
      const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
      let ink = 0;
      for (let i = 0; i < d.length; i += 64) if (d[i] < 245 || d[i + 1] < 245 || d[i + 2] < 245) ink++;
      return ink / (d.length / 64);
    });

const bigOf = (k, key) => {
  const e = document.querySelector("#panel-" + k + ' .big[data-key="' + key + '"]');
  return e ? [Number(e.dataset.si), e.querySelector(".big-value").textContent.trim()] : null;
};

async function panelDone(b, key, prev = "", timeout = 90000) {
  const s = await b.waitFor(panelState, [key, prev], { timeout, what: `panel ${key} to finish` });
  if (s.error) throw new Error(`panel ${key}: ${s.error}`);
  return s.done;
}

/**
 * After typing: panel `key` has run the value as typed to its end, not a prefix of it
 * (each key press may start a run): done, then no newer run within 500 ms.
 */
async function settled(b, key, prev) {
  let d = await panelDone(b, key, prev);
  for (;;) {
    await new Promise((r) => setTimeout(r, 500));
    const now = await b.exec((k) => {
      const el = document.getElementById("panel-" + k);
      return el.classList.contains("busy") ? "busy" : el.dataset.done;
    }, key);
    if (now === d) return d;
    d = await panelDone(b, key, d);
  }
}

const doneMark = (b, key) => b.exec((k) => document.getElementById("panel-" + k).dataset.done || "", key);

/** Jenkins P1 and P2 on the page against the CLI: SI within 1e-9 (libm ulps), text exact. */
async function jenkinsMatches(b, ref) {
  await panelDone(b, "joint_jenkins");
  const out = [];
  for (const [key, si] of [["p1", ref.p1_n], ["p2", ref.p2_n]]) {
    const v = await b.exec(bigOf, "joint_jenkins", key);
    assert(v, `no ${key} on the Jenkins panel`);
    const rel = Math.abs(v[0] - si) / Math.abs(si);
    assert(rel < 1e-9, `${key}: page ${v[0]} N, CLI ${si} N (rel ${rel.toExponential(2)})`);
    const want = fmt4(si / KIP) + " kip";
    assert(v[1] === want, `${key} shown "${v[1]}", CLI ${want}`);
    out.push(`${key.toUpperCase()} ${v[1]}`);
  }
  return out.join(", ");
}

// --- the smoke of one engine ------------------------------------------------------

/** Shows section `s`, runs every panel that waits for its button, records its numbers. */
async function smokeSection(b, s, seen) {
  await b.exec(() => window.scrollTo(0, 0));
  await b.click("#tab-" + s);
  await b.waitFor((n) => !document.getElementById("sec-" + n).hidden, [s], { what: `section ${s} shown` });
  if (s === "validation") {
    const st = await b.waitFor(
      () => {
        const e = document.querySelector("#panel-validation .status");
        return e && /rows pass|could not run/.test(e.textContent) ? [e.className, e.textContent] : null;
      },
      [],
      { timeout: 240000, what: "the validation rows" }
    );
    assert(!/error/.test(st[0]), `validation: ${st[1]}`);
    seen.validation = [st[1], await b.exec(() => Array.from(document.querySelectorAll("#panel-validation tr[data-id]")).map((r) => r.dataset.id + ":" + r.className))];
    return st[1];
  }
  const keys = await b.exec((n) => Array.from(document.querySelectorAll("#sec-" + n + " .panel[data-panel]")).map((e) => e.dataset.panel), s);
  assert(keys.length, `section ${s} has no panels`);
  const notes = [];
  let charts = 0;
  for (const k of keys) {
    if (k === "flat_sweep") {
      notes.push(await sweep(b));
    } else if (!(await doneMark(b, k)) && (await b.exec((sel) => !!document.querySelector(sel), `#panel-${k} button.btn.primary`))) {
      // a panel that runs on request (its button), not as its inputs change
      await b.click(`#panel-${k} button.btn.primary`);
      await panelDone(b, k);
    } else {
      await panelDone(b, k);
    }
    const vals = await b.exec(panelValues, k);
    assert(vals.length, `panel ${k} shows no numbers`);
    const bad = vals.filter((v) => (v[1] !== null && !Number.isFinite(v[1])) || /NaN|undefined|Infinity/.test(v[2]));
    assert(!bad.length, `panel ${k}: ${JSON.stringify(bad)}`);
    seen[k] = vals;
    // charts draw after the next frame: wait until every visible one has ink
    const ink = await b
      .waitFor(`(k) => { const a = (${chartInk})(k); return a.every((x) => x > 0.01) ? a : null; }`, [k], { timeout: 15000, what: `the charts of ${k} drawn` })
      .catch(async (e) => {
        throw new Error(`${e.message}: ink ${JSON.stringify(await b.exec(chartInk, k))}`);
      });
    charts += ink.length;
  }
  const banner = await b.exec(() => {
    const e = document.getElementById("banner");
    return e && !e.hidden && e.getClientRects().length ? e.textContent.trim() : "";
  });
  assert(!banner, `banner: ${banner}`);
  return `${keys.length} panel(s), ${charts} chart(s) drawn${notes.length ? "; " + notes.join("; ") : ""}`;
}

/** The flat sweep, 24 × 30 cells, on workers: counts the workers the page starts. */
async function sweep(b) {
  const field = (p) => `#panel-flat_sweep .field[data-path="${p}"] input`;
  await b.type(field("inputs.length_count"), "24");
  await b.type(field("inputs.speed_count"), "30");
  await b.exec(() => {
    window.__workers = 0;
    // the fast module arriving mid-sweep replaces each worker after its answer
    // (scripts/WEB_CONVENTIONS.md, "The fast module"): one more construction per worker
    window.__fastDuring = false;
    window.addEventListener("railimpact-fast", () => (window.__fastDuring = true), { once: true });
    const W = window.Worker;
    window.Worker = function (...a) {
      window.__workers++;
      return new W(...a);
    };
    window.Worker.prototype = W.prototype;
  });
  const prev = await doneMark(b, "flat_sweep");
  const t = Date.now();
  await b.click("#panel-flat_sweep .btn.primary");
  await panelDone(b, "flat_sweep", prev, 180000);
  const secs = (Date.now() - t) / 1000;
  const [pct, workers, status, fastDuring] = await b.exec(() => [
    document.querySelector("#panel-flat_sweep [role=progressbar]").getAttribute("aria-valuenow"),
    window.__workers,
    document.querySelector("#panel-flat_sweep .status").textContent,
    window.__fastDuring,
  ]);
  assert(pct === "100", `sweep progress ends at ${pct}`);
  const n = await b.exec(() => Math.max(1, Math.min(4, navigator.hardwareConcurrency || 2)));
  if (fastDuring) {
    assert(workers >= n && workers <= 2 * n, `the sweep started ${workers} workers with the fast module arriving during it; the page asks for ${n}, each replaced at most once`);
  } else {
    assert(workers === n, `the sweep started ${workers} workers, the page asks for ${n}`);
  }
  return `sweep 720 cells on ${workers} workers in ${secs.toFixed(1)} s ("${status}")`;
}

async function smokeEngine(name, ref, seenAll) {
  const server = await serve(DIST);
  const url = server.url + "index.html";
  let b;
  const label = (s) => `[${name}] ${s}`;
  await check(label("start the driver and a session"), async () => {
    b = await startEngine(name, { width: 1366, height: 900 });
    return `${b.version}, user agent "${await b.exec(() => navigator.userAgent)}"`;
  });
  if (!b) return;
  const seen = (seenAll[name] = {});

  await check(label("dist/index.html loads; Jenkins P1/P2 on the Dipped joint tab = railimpact run examples/jenkins_nominal_joint.json"), async () => {
    await b.get(url);
    await b.waitFor(firstResult, [], { timeout: 60000, what: "the first result" });
    return jenkinsMatches(b, ref);
  });

  for (const s of SECTIONS) {
    await check(label(`section ${s}: every panel shows finite results, its charts drawn`), () => smokeSection(b, s, seen));
  }

  await check(label("share link round trip: the link restores its inputs over the ones saved later"), async () => {
    await b.click("#tab-joint");
    const speed = '#panel-joint_jenkins .field[data-path="inputs.speed"] input';
    let prev = await doneMark(b, "joint_jenkins");
    await b.type(speed, "40");
    prev = await settled(b, "joint_jenkins", prev);
    const at40 = await b.exec(bigOf, "joint_jenkins", "p1");
    await b.click("#share-btn");
    const link = await b.waitFor(() => {
      const e = document.getElementById("share-url");
      return e && /#s=/.test(e.value) ? e.value : null;
    }, [], { what: "the share link" });
    assert(link.startsWith(url), `link ${link.slice(0, 80)} is not on ${url}`);
    await b.type(speed, "50");
    await settled(b, "joint_jenkins", prev);
    const at50 = await b.exec(bigOf, "joint_jenkins", "p1");
    assert(at50[1] !== at40[1], `P1 at 50 mph ${at50[1]} = at 40 mph`);
    await b.get("about:blank");
    await b.get(link);
    await b.waitFor(firstResult, [], { timeout: 60000, what: "the first result from the link" });
    // the page runs the saved inputs first, then the link's: wait for the link's result
    const p1 = await b
      .waitFor((want) => {
        const e = document.querySelector('#panel-joint_jenkins .big[data-key="p1"] .big-value');
        return e && e.textContent.trim() === want && !document.getElementById("panel-joint_jenkins").classList.contains("busy") ? e.textContent.trim() : null;
      }, [at40[1]], { timeout: 20000, what: `P1 ${at40[1]} from the link` })
      .catch(async (e) => {
        throw new Error(`${e.message}; shown ${JSON.stringify(await b.exec(bigOf, "joint_jenkins", "p1"))}`);
      });
    const [v, addr] = await b.exec((sel) => [document.querySelector(sel).value, location.href], speed);
    assert(/^40(\.0*)?\s*(mph)?$/.test(v.trim()), `speed after the link: "${v}"`);
    return `${Math.round(link.length / 1024)} KB link; speed "${v}", P1 ${p1} (50 mph typed after the link: ${at50[1]}); address ${/#s=/.test(addr) ? "keeps" : "drops"} #s=`;
  });

  await check(label("offline: with the service worker in control and the server stopped, a reload computes"), async () => {
    const has = await b.exec(() => "serviceWorker" in navigator && window.isSecureContext);
    if (!has) return { skipped: "no navigator.serviceWorker in this engine and setup" };
    await b.get(url);
    await b.waitFor(firstResult, [], { timeout: 60000, what: "the first result" });
    await b.waitFor(() => !!navigator.serviceWorker.controller, [], { timeout: 60000, what: "a controlling service worker" });
    await panelDone(b, "joint_jenkins");
    const online = [await b.exec(bigOf, "joint_jenkins", "p1"), await b.exec(bigOf, "joint_jenkins", "p2")];
    await server.close();
    const down = await fetch(url).then(() => false, () => true);
    assert(down, "the server still answers");
    // a reload as the user's (F5): geckodriver's Navigate Refresh bypasses the service
    // worker (Firefox shows its connection-failure page), location.reload() does not
    await b.exec(() => setTimeout(() => location.reload(), 0));
    await b.waitFor(() => performance.getEntriesByType("navigation")[0].type === "reload", [], { what: "the reloaded page" });
    await b.waitFor(firstResult, [], { timeout: 60000, what: "the first result offline" });
    await panelDone(b, "joint_impact", "", 120000);
    const ctrl = await b.exec(() => !!navigator.serviceWorker.controller);
    assert(ctrl, "the reloaded page has no controlling service worker");
    await panelDone(b, "joint_jenkins");
    const offline = [await b.exec(bigOf, "joint_jenkins", "p1"), await b.exec(bigOf, "joint_jenkins", "p2")];
    assert(JSON.stringify(offline) === JSON.stringify(online), `Jenkins P1/P2 offline ${JSON.stringify(offline)}, online ${JSON.stringify(online)}`);
    return `reloaded with no server: Jenkins P1 ${offline[0][1]}, P2 ${offline[1][1]} (as online); joint passage P1 ${(await b.exec(bigOf, "joint_impact", "p1"))[1]}`;
  });

  await check(label("dist/railimpact.html from file:// computes (Jenkins on the page, joint passage in a Blob worker)"), async () => {
    await b.get(fileUrl(join(DIST, "railimpact.html")));
    await b.waitFor(firstResult, [], { timeout: 60000, what: "the first result from file://" });
    const j = await jenkinsMatches(b, ref);
    await panelDone(b, "joint_impact", "", 120000);
    const ip1 = await b.exec(bigOf, "joint_impact", "p1");
    assert(ip1 && ip1[1] === seen.joint_impact.find((r) => r[0] === "p1")[2], `joint passage P1 ${ip1 && ip1[1]} from file://, ${JSON.stringify(seen.joint_impact[0])} over http`);
    return `${j}; joint passage P1 ${ip1[1]}`;
  });

  await b.quit();
  await stopEngines();
  await server.close();
}

/** Every number of every panel the same as the first engine's (text exact, SI to 1e-9). */
async function compareEngines(seenAll) {
  const names = Object.keys(seenAll);
  if (names.length < 2) return;
  const [refName, ...others] = names;
  const ref = seenAll[refName];
  for (const name of others) {
    await check(`[${name}] every number shown equals ${refName}'s (${Object.keys(ref).length} panels)`, () => {
      const got = seenAll[name];
      const diff = [];
      let n = 0;
      for (const [k, rows] of Object.entries(ref)) {
        if (!got[k]) {
          diff.push(`${k}: not seen`);
          continue;
        }
        if (k === "validation") {
          if (JSON.stringify(rows) !== JSON.stringify(got[k])) diff.push(`validation: "${got[k][0]}" vs "${rows[0]}"`);
          n += rows[1].length;
          continue;
        }
        rows.forEach((r, i) => {
          const g = got[k][i];
          n++;
          if (!g || g[0] !== r[0] || g[2] !== r[2] || (r[1] !== null && !(Math.abs(g[1] - r[1]) <= 1e-9 * Math.abs(r[1])))) diff.push(`${k}.${r[0]}: ${g ? `${g[2]} (${g[1]})` : "missing"} vs ${r[2]} (${r[1]})`);
        });
      }
      assert(!diff.length, diff.length + " differ: " + diff.slice(0, 8).join("; "));
      return `${n} numbers and validation rows equal`;
    });
  }
}

async function main() {
  assert(existsSync(join(DIST, "index.html")) && existsSync(join(DIST, "railimpact.html")), "no dist/: run scripts/build-web.sh first");
  const ref = native("examples/jenkins_nominal_joint.json");
  const seenAll = {};
  for (const name of engines) {
    const t = Date.now();
    await smokeEngine(name, ref, seenAll);
    console.log(`      [${name}] ${((Date.now() - t) / 1000).toFixed(1)} s`);
  }
  await compareEngines(seenAll);
}

main()
  .catch((e) => {
    results.push({ name: "main", ok: false });
    console.log("FAIL  " + (e && e.stack ? e.stack : e));
  })
  .finally(async () => {
    await stopEngines();
    await stop();
    const failed = results.filter((r) => !r.ok).length;
    const skipped = results.filter((r) => r.skipped).length;
    console.log(`${results.length - failed - skipped} passed, ${failed} failed${skipped ? `, ${skipped} skipped` : ""} (${((Date.now() - t0) / 1000).toFixed(1)} s)`);
    process.exit(failed ? 1 : 0);
  });

// End-to-end tests of the page's edges, in headless Chromium (scripts/test-all.sh runs
// them after run.mjs): hostile share links, dist/railimpact.html from file://, a reload
// offline (the service worker), embed mode, export CSV/JSON/PNG and import, no
// localStorage, the print stylesheet, core errors on the exact input, and a measured
// profile uploaded as CSV. Prints one line per check and "N passed, M failed"; exits 1
// on a failure.
//
//   node tests/e2e/run-edges.mjs                every check
//   node tests/e2e/run-edges.mjs hostile print  only the checks whose names contain a word

import { existsSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { mkdir, mkdtemp } from "node:fs/promises";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { KIP, ROOT, assert, assertNoPageErrors, b64url, big, canvasStats, checks, doneMark, fileUrl, firstResult, fmt4, input, launch, native, panelDone, runChecks, same, serve } from "./lib.mjs";

const HERE = dirname(fileURLToPath(import.meta.url));
const DIST = join(ROOT, "dist");
const OUT = join(HERE, "out");

const { check, newPage, results, watched } = checks();
const ready = (page) => firstResult(page);
let base = "";
const t0 = Date.now();

async function main() {
  assert(existsSync(join(DIST, "index.html")), "no dist/index.html: run scripts/build-web.sh first");
  await mkdir(OUT, { recursive: true });

  const server = await serve(DIST);
  base = server.url;
  const ctx = await launch({ viewport: { width: 1366, height: 900 } });
  let page = await newPage(ctx, "main page");
  await page.goto(base + "index.html");
  await ready(page);

  await check("(i) hostile fragments: banner, nothing loaded or run, no script, page still usable", async () => {
    const ctx3 = await launch({ viewport: { width: 1366, height: 900 } });
    const p = await newPage(ctx3, "hostile links");
    let dialogs = 0;
    p.on("dialog", (d) => {
      dialogs++;
      d.dismiss().catch(() => {});
    });
    const doc = (title, name) =>
      JSON.stringify({
        version: 1,
        page: "railimpact",
        section: "traffic",
        units: "si",
        scenarios: { traffic_exceedance: { version: 1, kind: "exceedance", title, inputs: { classes: [{ table3_1_row: 1, name }] } } },
      });
    const cases = [
      ["invalid base64", "#s=@@not*base64!!", /not base64url|not valid base64/],
      ["bad base64 length", "#s=A", /not valid base64/],
      ["invalid UTF-8", "#s=" + Buffer.from([0xff, 0xfe, 0x7b]).toString("base64url"), /UTF-8/],
      ["invalid JSON", "#s=" + b64url("{not json"), /not valid JSON/],
      ["JSON not an object", "#s=" + b64url("[1,2,3]"), /not a JSON object/],
      ["unknown kind", "#s=" + b64url(JSON.stringify({ version: 1, kind: "rm -rf", inputs: {} })), /no section/],
      ["<script> in a title", "#s=" + b64url(doc("<script>window.__pwned = 1; alert(1)</script>", "x")), /markup or script/],
      ["<img onerror> in a title", "#s=" + b64url(doc('<img src=x onerror="window.__pwned=1">', "x")), /markup or script/],
      ["javascript: in a class name", "#s=" + b64url(doc("t", "javascript:window.__pwned=1")), /markup or script/],
      ["1.5 MB fragment", "#s=" + "A".repeat(1.5 * 1024 * 1024), /1 MB/],
    ];
    const seen = [];
    for (const [what, frag, re] of cases) {
      await p.goto("about:blank");
      await p.goto(base + "index.html" + frag);
      await ready(p);
      const banner = await p.locator("#banner-text").textContent();
      assert(await p.locator("#banner").isVisible(), `${what}: no banner`);
      assert(re.test(banner), `${what}: banner says "${banner}"`);
      assert((await p.evaluate(() => document.querySelector("#sec-traffic").hidden)) === true, `${what}: the hostile section was opened`);
      assert((await p.locator('.app-header [data-units="us"]').getAttribute("aria-pressed")) === "true", `${what}: units changed`);
      seen.push(what);
    }
    // a 10 MB fragment (Chromium refuses to navigate to URLs over 2 MB, so it arrives as a hash change)
    await p.evaluate(() => (location.hash = "s=" + "A".repeat(10 * 1024 * 1024)));
    await p.waitForFunction(() => /10\.0 MB/.test(document.querySelector("#banner-text").textContent), null, { timeout: 10000 });
    seen.push("10 MB fragment (hash change)");
    // script text in the class name arriving by hash change on a loaded page
    await p.evaluate((f) => (location.hash = f), "#s=" + b64url(doc("fine", "<script>window.__pwned=2</script>")));
    await p.waitForFunction(() => /markup or script/.test(document.querySelector("#banner-text").textContent), null, { timeout: 10000 });
    const pwned = await p.evaluate(() => window.__pwned);
    assert(pwned === undefined && dialogs === 0, `a script ran: __pwned=${pwned}, dialogs=${dialogs}`);
    // still usable: typing recomputes
    const prev = await doneMark(p, "joint_jenkins");
    await (await input(p, "joint_jenkins", "inputs.speed")).fill("40");
    await panelDone(p, "joint_jenkins", prev);
    const p1 = await big(p, "joint_jenkins", "p1");
    assert(/^\d+(\.\d+)? kip$/.test(p1), "P1 after the hostile links: " + p1);
    // bad input on the page: the message sits on the exact input, and a banner
    await (await input(p, "joint_jenkins", "inputs.speed")).fill("65 kip");
    await p.waitForFunction(() => document.querySelector('#panel-joint_jenkins .field[data-path="inputs.speed"]').classList.contains("invalid"));
    const msg = await p.locator('#panel-joint_jenkins .field[data-path="inputs.speed"] .msg').textContent();
    assert(/force unit/.test(msg) && (await p.locator("#banner").isVisible()), "bad input message: " + msg);
    const vt = p.locator('#panel-joint_impact .field[data-path="inputs.vehicle_track.ma"] input');
    await p.locator('#panel-joint_impact summary:has-text("vehicle & track")').click();
    await vt.fill("1e-9");
    await p.waitForFunction(() => document.querySelector('#panel-joint_impact .field[data-path="inputs.vehicle_track.ma"]').classList.contains("invalid"));
    const vmsg = await p.locator('#panel-joint_impact .field[data-path="inputs.vehicle_track.ma"] .msg').textContent();
    assert(/range/i.test(vmsg), "vehicle_track.ma message: " + vmsg);
    const shown = await p.evaluate(() => document.body.innerText);
    assert(!/\bNaN\b|undefined/.test(shown), "NaN or undefined on the page");
    await p.close();
    await ctx3.close();
    return seen.length + " hostile links refused; field messages: speed \"" + msg.slice(0, 60) + "…\", ma \"" + vmsg.slice(0, 50) + "…\"";
  });

  let httpJenkinsP1 = "";
  await check("(e) dist/railimpact.html from file:// loads and computes (Jenkins on the page, joint passage in a Blob worker)", async () => {
    httpJenkinsP1 = await big(page, "joint_jenkins", "p1");
    // a high-DPI tablet: the canvas backing store is CSS size × devicePixelRatio
    const ctx4 = await launch({ viewport: { width: 1024, height: 768 }, deviceScaleFactor: 2 });
    const p = await newPage(ctx4, "file:// single file");
    await p.goto(fileUrl(join(DIST, "railimpact.html")));
    await ready(p);
    await panelDone(p, "joint_impact", "");
    await p.waitForTimeout(300);
    const st = await canvasStats(p, "#panel-joint_impact canvas");
    assert(Math.abs(st.w - 2 * st.css) <= 1 && st.ink > 0.05 * st.samples, `canvas ${st.w} px for ${st.css} CSS px at dpr 2`);
    const p1 = await big(p, "joint_jenkins", "p1");
    const ip1 = await big(p, "joint_impact", "p1");
    const ref = native("examples/joint50_65mph.json").results;
    assert(p1 === httpJenkinsP1, `Jenkins P1 ${p1} from file://, ${httpJenkinsP1} over http`);
    assert(ip1 === fmt4(ref.p1_n / KIP) + " kip", `joint passage P1 ${ip1} from file://`);
    const sw = await p.evaluate(() => !!(navigator.serviceWorker && navigator.serviceWorker.controller));
    assert(!sw, "a service worker controls the file:// page");
    await p.close();
    await ctx4.close();
    return `Jenkins P1 ${p1}, joint passage P1 ${ip1}; chart ${st.w} px wide for ${Math.round(st.css)} CSS px at dpr 2`;
  });

  await check("(f) reload with the network cut is served by the service worker", async () => {
    const ctx5 = await launch({ viewport: { width: 1366, height: 900 } });
    const p = await newPage(ctx5, "offline reload");
    await p.goto(base + "index.html");
    await ready(p);
    await p.evaluate(() => navigator.serviceWorker.ready);
    await p.waitForFunction(() => !!navigator.serviceWorker.controller, null, { timeout: 20000 });
    await ctx5.setOffline(true);
    await p.reload();
    await ready(p);
    await panelDone(p, "joint_impact", "");
    const p1 = await big(p, "joint_impact", "p1");
    const ctrl = await p.evaluate(() => !!navigator.serviceWorker.controller);
    const online = await p.evaluate(() => navigator.onLine);
    await ctx5.setOffline(false);
    assert(ctrl && !online, `controlled ${ctrl}, navigator.onLine ${online}`);
    await p.close();
    await ctx5.close();
    return `offline reload computed joint P1 ${p1}`;
  });

  await check("(k) embed mode: compact layout, section switch, height posted to the parent", async () => {
    // the host is a page of another origin, as a wiki page embedding the calculator
    const hostDir = await mkdtemp(join(tmpdir(), "railimpact-host-"));
    writeFileSync(join(hostDir, "index.html"), "<!doctype html><title>host</title><link rel=icon href=data:,><h1>Wiki page</h1>\n");
    const host = await serve(hostDir);
    const p = await newPage(ctx, "embed");
    const heights = [];
    await p.exposeFunction("__height", (h) => heights.push(h));
    await p.goto(host.url + "index.html");
    await p.evaluate((u) => {
      window.addEventListener("message", (e) => e.data && e.data.type === "railimpact-height" && window.__height(e.data.height));
      const f = document.createElement("iframe");
      f.src = u;
      f.width = "700";
      f.height = "400";
      document.body.appendChild(f);
    }, base + "index.html?embed=1");
    let frame = null;
    for (let i = 0; i < 100 && !frame; i++) {
      frame = p.frames().find((f) => f.url().includes("embed=1"));
      if (!frame) await p.waitForTimeout(100);
    }
    assert(frame, "no embedded frame");
    await frame.waitForFunction(() => document.body.dataset.firstResult === "1", null, { timeout: 30000 });
    const chrome = await frame.evaluate(() => ({
      header: getComputedStyle(document.querySelector(".app-header")).display,
      tabs: getComputedStyle(document.querySelector(".tabs")).display,
      bar: !document.getElementById("embed-bar").hidden,
    }));
    assert(chrome.header === "none" && chrome.tabs === "none" && chrome.bar, "embed chrome: " + JSON.stringify(chrome));
    // heights are posted once the layout settles (250 ms without a change)
    for (let i = 0; i < 30 && !heights.length; i++) await p.waitForTimeout(100);
    const n = heights.length;
    await frame.selectOption("#embed-section", "traffic");
    await p.waitForTimeout(1000);
    assert(n >= 1 && heights.length > n && heights.every((h) => h > 200), "heights posted: " + heights.join(","));
    await p.close();
    await host.close();
    rmSync(hostDir, { recursive: true, force: true });
    return `heights posted: ${heights.join(", ")}`;
  });

  await check("(l) export CSV / JSON / PNG and import the JSON in a fresh browser", async () => {
    await page.click("#tab-flat");
    await panelDone(page, "flat_impact", "");
    await input(page, "flat_sweep", "inputs.length_count").fill("24");
    await input(page, "flat_sweep", "inputs.speed_count").fill("30");
    const prev = await doneMark(page, "flat_sweep");
    await page.click("#panel-flat_sweep .btn.primary");
    await panelDone(page, "flat_sweep", prev);
    const grab = async (click) => {
      const [d] = await Promise.all([page.waitForEvent("download"), click()]);
      return { name: d.suggestedFilename(), bytes: readFileSync(await d.path()) };
    };
    const csv = await grab(() => page.click('#panel-flat_impact .btn:has-text("Export CSV")'));
    const text = csv.bytes.toString("utf8");
    assert(/^# values\nquantity,value,unit\n/.test(text) && /"Peak wheel\/rail force",[\d.e+-]+,"kip"/.test(text), "impact CSV: " + text.slice(0, 120));
    assert(/# Forces\n"Time \(ms\)","Wheel\/rail \(kip\)"/.test(text), "impact CSV has no force history");
    const grid = (await grab(() => page.click('#panel-flat_sweep .btn:has-text("Export CSV")'))).bytes.toString("utf8");
    const gridRows = grid.split("# Peak wheel/rail force\n")[1].split("\n\n")[0].trim().split("\n");
    assert(gridRows.length === 1 + 24 * 30, `sweep CSV grid has ${gridRows.length - 1} rows, want 720`);
    const png = await grab(() => page.click("#panel-flat_impact .chart-foot .btn"));
    assert(png.bytes.subarray(1, 4).toString() === "PNG" && png.bytes.length > 5000, "PNG export: " + png.name + " " + png.bytes.length + " bytes");
    const json = await grab(() => page.click('#panel-flat_impact .btn:has-text("Export JSON")'));
    const doc = JSON.parse(json.bytes.toString("utf8"));
    assert(doc.version === 1 && doc.kind === "impact" && doc.inputs.excitations[0].type === "flat", "exported JSON: " + json.bytes.toString("utf8").slice(0, 100));
    const want = await page.locator("#panel-flat_impact .big-value").allTextContents();
    const ctx6 = await launch({ viewport: { width: 1366, height: 900 } });
    const p = await newPage(ctx6, "import");
    await p.goto(base + "index.html");
    await ready(p);
    const tmp = join(await mkdtemp(join(tmpdir(), "railimpact-import-")), json.name);
    writeFileSync(tmp, json.bytes);
    await p.setInputFiles("#import-file", tmp);
    await p.waitForFunction(() => !document.getElementById("sec-flat").hidden);
    await panelDone(p, "flat_impact", "");
    const got = await p.locator("#panel-flat_impact .big-value").allTextContents();
    same({ values: want }, { values: got }, "imported scenario");
    await p.close();
    await ctx6.close();
    return `${csv.name}, ${png.name} (${png.bytes.length} bytes), ${json.name} imported: ${got.join(", ")}`;
  });

  await check("(m) works with localStorage unavailable", async () => {
    const ctx7 = await launch({ viewport: { width: 1366, height: 900 } });
    await ctx7.addInitScript(() => {
      Object.defineProperty(window, "localStorage", {
        get() {
          throw new DOMException("storage is disabled", "SecurityError");
        },
      });
    });
    const p = await newPage(ctx7, "no localStorage");
    await p.goto(base + "index.html");
    await ready(p);
    await p.click("#tab-traffic");
    await panelDone(p, "traffic_exceedance", "");
    await p.click('.app-header [data-units="si"]');
    await p.waitForTimeout(600); // a save is attempted (debounced) and must not throw
    const t = await p.locator('#panel-traffic_exceedance [data-table="table3_3"] td').first().textContent();
    await p.close();
    await ctx7.close();
    return "Table 3-3 first cell " + t;
  });

  await check("(n) print stylesheet: no chrome, inputs and charts kept", async () => {
    await page.click("#tab-joint");
    await page.emulateMedia({ media: "print" });
    const st = await page.evaluate(() => ({
      header: getComputedStyle(document.querySelector(".app-header")).display,
      tabs: getComputedStyle(document.querySelector(".tabs")).display,
      actions: getComputedStyle(document.querySelector("#panel-joint_impact .actions")).display,
      canvas: getComputedStyle(document.querySelector("#panel-joint_impact canvas")).display,
      inputs: getComputedStyle(document.querySelector("#panel-joint_jenkins .inputs")).display,
    }));
    await page.screenshot({ path: join(OUT, "e2e-print-joint.png"), fullPage: true });
    await page.emulateMedia({ media: "screen" });
    assert(st.header === "none" && st.tabs === "none" && st.actions === "none" && st.canvas !== "none" && st.inputs !== "none", JSON.stringify(st));
    return "tests/e2e/out/e2e-print-joint.png";
  });

  await check("(o) core errors land on the exact input (cross-field checks in the core, via workers)", async () => {
    await page.click("#tab-flat");
    const sweepField = '#panel-flat_sweep .field[data-path="inputs.length_max"]';
    await input(page, "flat_sweep", "inputs.length_min").fill("4");
    await input(page, "flat_sweep", "inputs.length_max").fill("1");
    await page.click("#panel-flat_sweep .btn.primary");
    await page.waitForFunction((sel) => document.querySelector(sel).classList.contains("invalid"), sweepField);
    const m1 = await page.locator(sweepField + " .msg").textContent();
    assert(/^Longest flat\b/.test(m1) && !/inputs\./.test(m1) && (await page.locator("#banner").isVisible()), "sweep message: " + m1);
    // the banner follows the inputs: while the refused input is still marked it names
    // it; once the user has changed it, it goes (the sweep has not run again yet)
    await input(page, "flat_sweep", "inputs.length_min").fill("0.5");
    const still = await page.locator("#banner-text").textContent();
    assert((await page.locator("#banner").isVisible()) && /Longest flat\b/.test(still), "the banner while the refused input is still marked: " + still);
    await input(page, "flat_sweep", "inputs.length_max").fill("4");
    await page.waitForFunction(() => document.querySelector("#banner").hidden, null, { timeout: 5000 });
    const status = await page.locator("#panel-flat_sweep .status").first().textContent();
    assert(!(await page.locator(sweepField).evaluate((e) => e.classList.contains("invalid"))), "the refused input is still marked after its change");
    assert(/^Inputs changed: press /.test(status), "the sweep's status after the fix: " + status);
    // run again: it calculates, and no banner comes back
    const prevSweep = await doneMark(page, "flat_sweep");
    await page.click("#panel-flat_sweep .btn.primary");
    await panelDone(page, "flat_sweep", prevSweep);
    assert(await page.locator("#banner").isHidden(), "a banner after the sweep's fix: " + (await page.locator("#banner").textContent()));
    // a flat longer than the wheel radius: the limit comes from another input (RWHL), and
    // the page checks it as the vehicle changes (the core would refuse it too)
    const lenField = '#panel-flat_impact .field[data-path="inputs.excitations[0].length"]';
    const details = page.locator("#panel-flat-vehicle details").first();
    if (!(await details.evaluate((d) => d.open))) await details.locator("summary").click();
    await input(page, "flat_impact", "inputs.excitations[0].length").fill("2");
    await page.locator('#panel-flat-vehicle .field[data-path="inputs.vehicle_track.rwhl"] input').fill("1.99");
    await page.waitForFunction((sel) => document.querySelector(sel).classList.contains("invalid"), lenField, { timeout: 20000 });
    const m2 = await page.locator(lenField + " .msg").textContent();
    assert(/^Flat length L\b/.test(m2) && !/inputs\./.test(m2), "flat length message: " + m2);
    // the range follows the wheel radius, in the hint and the message, on every flat panel
    const hint = (sel) => page.locator(sel + " .hint").first().textContent();
    const sweepMax = '#panel-flat_sweep .field[data-path="inputs.length_max"]';
    assert(/ to 1\.99 in\b/.test(await hint(lenField)) && / to 1\.99 in\b/.test(m2), "hint or message without the radius: " + (await hint(lenField)) + " / " + m2);
    assert(/ to 1\.99 in\b/.test(await hint(sweepMax)) && (await page.locator(sweepMax).evaluate((e) => e.classList.contains("invalid"))), "sweep's longest flat: " + (await hint(sweepMax)));
    // the lift-off list (1, 2, 3 in) and the detector's flat follow it too
    const liftLengths = '#panel-flat_liftoff .field[data-path="inputs.lengths"]';
    const detLength = '#panel-flat_detector .field[data-path="inputs.defect.length"]';
    const lm = await page.locator(liftLengths + " .msg").textContent();
    assert(/ to 1\.99 in\b/.test(await hint(liftLengths)) && /^Flat lengths\b.*value 2 is out of range/.test(lm), "lift-off lengths: " + (await hint(liftLengths)) + " / " + lm);
    assert(/ to 1\.99 in\b/.test(await hint(detLength)) && (await page.locator(detLength).evaluate((e) => e.classList.contains("invalid"))), "detector's flat length: " + (await hint(detLength)));
    const prev = await doneMark(page, "flat_impact");
    await page.locator('#panel-flat-vehicle .field[data-path="inputs.vehicle_track.rwhl"] input').fill("");
    await panelDone(page, "flat_impact", prev);
    assert(!(await page.locator(lenField).evaluate((e) => e.classList.contains("invalid"))), "the message stays after the fix");
    assert(!(await page.locator(sweepMax).evaluate((e) => e.classList.contains("invalid"))), "the sweep's message stays after the fix");
    for (const sel of [liftLengths, detLength]) assert(!(await page.locator(sel).evaluate((e) => e.classList.contains("invalid"))), sel + ": the message stays after the fix");
    assert(/ to 18 in\b/.test(await hint(lenField)), "the preset's radius: " + (await hint(lenField)));
    assert(await page.locator("#banner").isHidden(), "the banner stays after the fix: " + (await page.locator("#banner").textContent()));
    // a flat given by its depth: the deepest is the core's, for the shape and the wheel
    // (R/16 rounded, R(1 - √3/2) freshly slid; R = 18 in)
    const depField = '#panel-flat_impact .field[data-path="inputs.excitations[0].depth"]';
    const mode = page.locator("#panel-flat_impact select:has(option[value=depth])");
    const shape = page.locator('#panel-flat_impact .field[data-path="inputs.excitations[0].shape"] select');
    await mode.selectOption("depth");
    const rounded = await hint(depField);
    assert(/ to 1\.125 in\b/.test(rounded), "rounded depth range: " + rounded);
    await input(page, "flat_impact", "inputs.excitations[0].depth").fill("2");
    await page.waitForFunction((sel) => document.querySelector(sel).classList.contains("invalid"), depField);
    const m3 = await page.locator(depField + " .msg").textContent();
    assert(/^Flat depth\b.* to 1\.125 in\b/.test(m3), "depth message: " + m3);
    // freshly slid, 2 in is within range: the error goes and the impact runs
    const prevFresh = await doneMark(page, "flat_impact");
    await shape.selectOption("fresh");
    await page.waitForFunction((sel) => !document.querySelector(sel).classList.contains("invalid"), depField);
    const fresh = await hint(depField);
    assert(/ to 2\.412 in\b/.test(fresh), "fresh depth range: " + fresh);
    await panelDone(page, "flat_impact", prevFresh);
    await shape.selectOption("rounded");
    await page.waitForFunction((sel) => document.querySelector(sel).classList.contains("invalid"), depField);
    const prevDepth = await doneMark(page, "flat_impact");
    await input(page, "flat_impact", "inputs.excitations[0].depth").fill("0.05");
    await panelDone(page, "flat_impact", prevDepth);
    await mode.selectOption("length");
    return `"${m1.slice(0, 50)}…", "${m2.slice(0, 60)}…", "${m3.slice(0, 60)}…", fresh "${fresh}"; sweep status after the fix, before its run: "${status.slice(0, 60)}"`;
  });

  await check("(p) measured profile: upload a CSV (FileReader), see it plotted, simulate it", async () => {
    await page.click("#tab-profile");
    const rows = ["# rail profile, mm", "x_mm,dev_mm"];
    for (let i = 0; i <= 400; i++) {
      const x = i * 5;
      const d = x > 900 && x < 1100 ? -0.6 * Math.sin((Math.PI * (x - 900)) / 200) : 0;
      rows.push(`${x},${d.toFixed(4)}`);
    }
    const tmp = join(await mkdtemp(join(tmpdir(), "railimpact-profile-")), "rail.csv");
    writeFileSync(tmp, rows.join("\n") + "\n");
    await page.selectOption('#panel-profile_impact .field[data-path="inputs.excitations[0].x_unit"] select', "mm");
    await page.selectOption('#panel-profile_impact .field[data-path="inputs.excitations[0].y_unit"] select', "mm");
    await page.selectOption('#panel-profile_impact .field[data-path="inputs.excitations[0].source"] select', "rail");
    await page.setInputFiles("#panel-profile_impact input[type=file]", tmp);
    await page.waitForFunction(() => /^401 points read/.test(document.querySelector("#panel-profile_impact .preview .hint").textContent), null, { timeout: 10000 });
    await page.waitForTimeout(400);
    const st = await canvasStats(page, "#panel-profile_impact .preview canvas");
    assert(st.ink > 0.02 * st.samples, "profile preview looks blank");
    const prev = await doneMark(page, "profile_impact");
    await page.click("#panel-profile_impact .btn.primary");
    await panelDone(page, "profile_impact", prev);
    const peak = await big(page, "profile_impact", "peak_wheel_rail");
    assert(/^\d+(\.\d+)? kip$/.test(peak), "profile peak: " + peak);
    return `401 points from rail.csv; peak wheel/rail ${peak}`;
  });

  await check("(g) no console errors, page errors, failed requests or CSP violations on any page", () => assertNoPageErrors(watched));
}

await runChecks(main, results, { t0, label: "e2e edges" });

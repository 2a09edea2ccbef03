// Tablet-first checks of the page's layout (issue 14), in headless Chromium with touch
// emulation at four sizes: results visible while typing, the sticky section switcher,
// table reflow, scroll hints, tap targets and the charts' text alternatives.
// tablet-forms.mjs has the forms, accessibility and embed checks. scripts/test-all.sh
// runs both after tests/e2e/run.mjs.
//
//   node tests/e2e/tablet-layout.mjs               every check, on dist/
//   node tests/e2e/tablet-layout.mjs phone tables  only the checks whose names contain a word
//   DIST=/some/other/dist node tests/e2e/tablet-layout.mjs   (e.g. an older build, to compare)
// Prints one line per check, the measured positions, and "N passed, M failed".

import { existsSync } from "node:fs";
import { join, resolve } from "node:path";
import { ROOT, SECTIONS, SIZES, assert, assertNoPageErrors, checks, launch, runChecks, serve, showSection } from "./lib.mjs";

const DIST = resolve(process.env.DIST || join(ROOT, "dist"));
const { check, openPage, results, watched } = checks({ fullMessage: true });
const t0 = Date.now();

/**
 * For one panel: focus an input (first, last), type its value again (as a user
 * correcting a digit would), and measure where the panel's first result and its run
 * button are. The first result is the panel's key-result bar if it has one, else the
 * first result shown in its output area.
 */
async function measure(page, key, which) {
  const sel = `#panel-${key} .inputs input[type=text], #panel-${key} .inputs textarea, #panel-${key} .group.classes input[type=text]`;
  const handles = await page.$$(sel);
  const visible = [];
  for (const hd of handles) if (await hd.isVisible()) visible.push(hd);
  if (!visible.length) return null;
  const el = which === "first" ? visible[0] : visible[visible.length - 1];
  await el.focus();
  const value = await el.inputValue();
  if (value && (await el.evaluate((e) => e.tagName)) === "INPUT") {
    await el.press("End");
    await el.press("Backspace");
    await el.type(value.slice(-1));
  }
  await page.waitForTimeout(120);
  return page.evaluate(
    ([k, w]) => {
      const panel = document.getElementById("panel-" + k);
      const field = document.activeElement;
      const r = (e) => {
        const b = e.getBoundingClientRect();
        return { top: Math.round(b.top), bottom: Math.round(b.bottom), left: Math.round(b.left), right: Math.round(b.right) };
      };
      const vis = (e) => e && e.getClientRects().length > 0;
      let first = panel.querySelector("[data-key-result]");
      if (!vis(first)) first = Array.from(panel.querySelectorAll(".out .big, .out .value-row, .out .table-wrap, .out .chart")).find(vis) || null;
      const run = Array.from(panel.querySelectorAll("button.btn.primary")).find(vis) || null;
      const fr = r(field);
      const cx = Math.min(Math.max((fr.left + fr.right) / 2, 0), innerWidth - 1);
      const cy = Math.min(Math.max((fr.top + fr.bottom) / 2, 0), innerHeight - 1);
      const hit = document.elementFromPoint(cx, cy);
      return {
        which: w,
        label: (field.labels && field.labels[0] && field.labels[0].textContent.trim().slice(0, 30)) || field.getAttribute("aria-label") || field.tagName,
        vh: innerHeight,
        field: fr,
        fieldCovered: !(hit && (hit === field || field.contains(hit) || (hit.closest && hit.closest(".field") === field.closest(".field")))),
        first: first ? r(first) : null,
        firstText: first ? first.textContent.trim().replace(/\s+/g, " ").slice(0, 40) : "",
        run: run ? r(run) : null,
      };
    },
    [key, which]
  );
}

const inView = (b, vh) => b && b.top >= 0 && b.bottom <= vh;

async function layoutChecks(base) {
  for (const size of SIZES) {
    await check(`layout ${size.name}: the first result of the edited panel and its run button stay in view while typing, on every section`, async () => {
      const ctx = await launch({ viewport: size.viewport, hasTouch: size.hasTouch, isMobile: size.isMobile });
      const page = await openPage(ctx, base + "index.html", "layout " + size.name);
      const bad = [];
      const rows = [];
      for (const s of SECTIONS) {
        const keys = await showSection(page, s);
        if (!keys.length) {
          // validation: no inputs; its verdict summary must be in view once shown
          await page.waitForFunction(() => /rows pass/.test(document.querySelector("#panel-validation .status").textContent), null, { timeout: 90000 });
          const b = await page.locator("#panel-validation .status").boundingBox();
          const vh = size.viewport.height;
          rows.push(`${s}: summary ${Math.round(b.y)}-${Math.round(b.y + b.height)}`);
          if (!(b.y >= 0 && b.y + b.height <= vh)) bad.push(`${s}: summary at ${Math.round(b.y)} px (viewport ${vh})`);
          continue;
        }
        for (const k of keys) {
          for (const which of ["first", "last"]) {
            const m = await measure(page, k, which);
            if (!m) continue;
            rows.push(`${k}/${which} "${m.label}": field ${m.field.top}, result ${m.first ? m.first.top + "-" + m.first.bottom : "none"}${m.run ? ", run " + m.run.top : ""}`);
            if (!inView(m.field, m.vh) || m.fieldCovered) bad.push(`${k}: the ${which} field "${m.label}" is ${m.fieldCovered ? "covered" : "out of view"} (${m.field.top}-${m.field.bottom})`);
            if (!inView(m.first, m.vh)) bad.push(`${k}: first result "${m.firstText}" at ${m.first ? m.first.top + "-" + m.first.bottom : "none"} px while "${m.label}" is focused (viewport ${m.vh})`);
            if (m.run && !inView(m.run, m.vh)) bad.push(`${k}: run button at ${m.run.top} px while "${m.label}" is focused`);
          }
        }
      }
      console.log("      " + rows.join("\n      "));
      await page.close();
      assert(!bad.length, bad.length + " miss(es):\n    " + bad.join("\n    "));
      return `${rows.length} fields measured`;
    });
  }

  await check("layout phone: the section switcher stays on screen after scrolling, and the header is compact", async () => {
    const ctx = await launch({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
    const page = await openPage(ctx, base + "index.html", "sticky phone");
    await page.evaluate(() => window.scrollTo(0, document.body.scrollHeight));
    await page.waitForTimeout(200);
    const r = await page.evaluate(() => {
      const t = document.getElementById("tabs").getBoundingClientRect();
      const hd = document.querySelector(".app-header").getBoundingClientRect();
      return { top: t.top, bottom: t.bottom, header: hd.height };
    });
    await page.close();
    assert(r.top >= 0 && r.bottom <= 844 && r.bottom > 0, `tabs at ${Math.round(r.top)}-${Math.round(r.bottom)} after scrolling to the end`);
    assert(r.bottom - r.top <= 56, `the sticky switcher is ${Math.round(r.bottom - r.top)} px tall`);
    assert(r.header <= 120, `header ${Math.round(r.header)} px tall (over 1/7 of the screen)`);
    return `tabs at ${Math.round(r.top)}-${Math.round(r.bottom)}, header ${Math.round(r.header)} px`;
  });
}

async function chartChecks(base) {
  await check("charts: each has a text alternative (peak, where, value) tied to its canvas", async () => {
    const ctx = await launch({ viewport: { width: 768, height: 1024 }, hasTouch: true, isMobile: true });
    const page = await openPage(ctx, base + "index.html", "charts 768x1024");
    const seen = [];
    const bad = [];
    for (const s of ["joint", "flat", "profile", "traffic"]) {
      await showSection(page, s);
      await page.waitForTimeout(800);
      const r = await page.evaluate(() =>
        Array.from(document.querySelectorAll(".section:not([hidden]) figure.chart:not([hidden])")).map((f) => {
          const c = f.querySelector("canvas");
          const d = c.getAttribute("aria-describedby");
          const sum = d ? (document.getElementById(d) || {}).textContent || "" : "";
          return { name: c.getAttribute("aria-label"), drawn: f.dataset.drawn === "1", sum };
        })
      );
      r.forEach((c) => {
        if (!c.drawn) return;
        seen.push(`${c.name}: "${c.sum.slice(0, 70)}…"`);
        if (!/highest -?\d[\d.e-]*( \S+)? at /.test(c.sum)) bad.push(`${s}/${c.name}: summary "${c.sum.slice(0, 80)}"`);
      });
    }
    await page.close();
    console.log("      " + seen.join("\n      "));
    assert(seen.length >= 6 && !bad.length, `${seen.length} charts; ${bad.join("; ")}`);
    return `${seen.length} charts summarised`;
  });
}

async function tableChecks(base) {
  for (const size of [SIZES[0], SIZES[1], SIZES[3]]) {
    await check(`tables and charts ${size.name}: none wider than its box without a visible scroll hint; cards put the verdict first; tap targets ≥ 44 px`, async () => {
      const ctx = await launch({ viewport: size.viewport, hasTouch: true, isMobile: size.isMobile });
      const page = await openPage(ctx, base + "index.html", "tables " + size.name);
      const bad = [];
      const seen = [];
      let values = 0;
      for (const s of SECTIONS) {
        await showSection(page, s);
        if (s === "validation") await page.waitForFunction(() => /rows pass/.test(document.querySelector("#panel-validation .status").textContent), null, { timeout: 90000 });
        await page.waitForTimeout(400);
        const r = await page.evaluate(() => {
          const out = { bad: [], seen: [], small: [] };
          const vis = (e) => e.getClientRects().length > 0 && getComputedStyle(e).visibility !== "hidden";
          const box = (e) => e.closest(".panel") || e.closest("main");
          document.querySelectorAll("main .section:not([hidden]) .table-wrap, main .section:not([hidden]) .canvas-wrap").forEach((w) => {
            if (!vis(w)) return;
            const inner = w.querySelector("table, canvas");
            const name = w.dataset.table || (w.querySelector("caption") || {}).textContent || (inner && inner.getAttribute("aria-label")) || w.className;
            const wr = w.getBoundingClientRect();
            const pr = box(w).getBoundingClientRect();
            if (wr.right > pr.right + 1 || wr.left < pr.left - 1) out.bad.push(`${name.slice(0, 40)}: box ${Math.round(wr.left)}-${Math.round(wr.right)} outside its panel ${Math.round(pr.left)}-${Math.round(pr.right)}`);
            const over = inner && inner.scrollWidth > w.clientWidth + 1;
            const cap = w.querySelector("caption");
            const hint = cap && getComputedStyle(cap, "::after").content;
            const cards = w.classList.contains("cards");
            out.seen.push(`${name.slice(0, 24)} ${inner ? inner.scrollWidth : 0}/${w.clientWidth}${cards ? " cards" : over ? " scrolls" : ""}`);
            if (over && !(hint && hint !== "none" && w.tabIndex === 0)) out.bad.push(`${name.slice(0, 40)}: ${inner.scrollWidth} px in a ${w.clientWidth} px box, no scroll hint`);
            if (cards && w.querySelector("td.mark")) {
              const tr = w.querySelector("tbody tr");
              const first = Array.from(tr.children).sort((a, b) => a.getBoundingClientRect().top - b.getBoundingClientRect().top)[0];
              if (!first.classList.contains("mark")) out.bad.push(`${name.slice(0, 40)}: the card starts with "${first.textContent.slice(0, 20)}", not the verdict`);
            }
          });
          // a value (with its note) stays inside its box: the rail box's "17.28 kip (32.9 %
          // of the peak)" ran past the box's edge at 1024 px before it could wrap
          document.querySelectorAll("main .section:not([hidden]) .value-row dd").forEach((dd) => {
            if (!vis(dd)) return;
            const c = (dd.closest(".railbox") || box(dd)).getBoundingClientRect();
            const r = dd.getBoundingClientRect();
            if (r.right > c.right + 1 || dd.scrollWidth > dd.clientWidth + 1) out.bad.push(`value "${dd.textContent.slice(0, 40)}" (${Math.round(r.left)}-${Math.round(r.right)}, ${dd.scrollWidth} px of text) outside its box ${Math.round(c.left)}-${Math.round(c.right)}`);
            out.values = (out.values || 0) + 1;
          });
          if (document.documentElement.scrollWidth > innerWidth + 1) out.bad.push(`the page scrolls sideways: ${document.documentElement.scrollWidth} px in ${innerWidth}`);
          document.querySelectorAll("main .section:not([hidden]) button, main .section:not([hidden]) label.btn, main .section:not([hidden]) summary, [role=tab], .toolbar .btn, .toolbar .seg-btn").forEach((b) => {
            if (!vis(b)) return;
            const r = b.getBoundingClientRect();
            if (r.height < 43.5 || r.width < 43.5) out.small.push(`"${b.textContent.trim().slice(0, 20)}" ${Math.round(r.width)}×${Math.round(r.height)}`);
          });
          return out;
        });
        r.bad.forEach((b) => bad.push(`${s}: ${b}`));
        if (r.small.length) bad.push(`${s}: tap targets under 44 px: ${[...new Set(r.small)].slice(0, 6).join(", ")}`);
        seen.push(`${s}: ${r.seen.join(", ")}; ${r.values || 0} values`);
        values += r.values || 0;
      }
      console.log("      " + seen.join("\n      "));
      await page.close();
      assert(!bad.length, bad.length + " problem(s):\n    " + bad.join("\n    "));
      assert(values > 20, `only ${values} values seen`);
      return `${seen.length} sections, ${values} values inside their boxes`;
    });
  }
}

async function main() {
  assert(existsSync(join(DIST, "index.html")), `no ${DIST}/index.html: run scripts/build-web.sh`);
  const { url } = await serve(DIST);
  await layoutChecks(url);
  await tableChecks(url);
  await chartChecks(url);
  await check("no console errors, page errors, failed requests or CSP violations", () => assertNoPageErrors(watched));
}

await runChecks(main, results, { t0, label: "tablet layout e2e" });

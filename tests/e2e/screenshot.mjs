// Screenshots of a page at a tablet (768x1024) and a laptop (1366x768) size, into
// tests/e2e/out/ (gitignored), for a person to look at.
//
//   node tests/e2e/screenshot.mjs                       serves dist/, shoots index.html
//   node tests/e2e/screenshot.mjs dist/railimpact.html  a local file, via file://
//   node tests/e2e/screenshot.mjs http://127.0.0.1:8080/ any URL
// Options: --full (whole page, not only the viewport), --wait MS (extra settle time).
// Prints the PNG paths; exits non-zero if the page reports errors (listed).

import { mkdir } from "node:fs/promises";
import { existsSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { launch, serve, stop, fileUrl, watchErrors } from "./lib.mjs";

const HERE = dirname(fileURLToPath(import.meta.url));
const ROOT = join(HERE, "..", "..");
const OUT = join(HERE, "out");
const SIZES = [
  { width: 768, height: 1024 },
  { width: 1366, height: 768 },
];

async function main(argv) {
  let target = null;
  let fullPage = false;
  let waitMs = 500;
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === "--full") fullPage = true;
    else if (argv[i] === "--wait") waitMs = Number(argv[++i]);
    else target = argv[i];
  }
  let url;
  if (!target) {
    const dist = join(ROOT, "dist");
    if (!existsSync(join(dist, "index.html"))) throw new Error("no dist/index.html: run scripts/build-web.sh");
    url = (await serve(dist)).url + "index.html";
  } else if (/^(https?|file):/.test(target)) {
    url = target;
  } else {
    url = fileUrl(target);
  }
  await mkdir(OUT, { recursive: true });
  const slug = url.replace(/^[a-z]+:\/+/, "").replace(/[^A-Za-z0-9.-]+/g, "_").replace(/^_+|_+$/g, "") || "page";
  const context = await launch();
  const errors = [];
  for (const size of SIZES) {
    const page = await context.newPage();
    const pageErrors = watchErrors(page);
    await page.setViewportSize(size);
    await page.goto(url, { waitUntil: "load" });
    await page.waitForTimeout(waitMs);
    const file = join(OUT, `${slug}-${size.width}x${size.height}.png`);
    await page.screenshot({ path: file, fullPage });
    console.log(file);
    errors.push(...pageErrors.map((e) => `${size.width}x${size.height}: ${e}`));
    await page.close();
  }
  if (errors.length) {
    console.error(`the page reported ${errors.length} error(s):\n  ` + errors.join("\n  "));
    return 1;
  }
  return 0;
}

let code = 1;
try {
  code = await main(process.argv.slice(2));
} catch (e) {
  console.error(`screenshot: ${e.stack || e}`);
} finally {
  await stop();
}
process.exit(code);

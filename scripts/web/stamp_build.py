#!/usr/bin/env python3
"""Stamps one build of the site with its build id and writes its precache manifest.

    stamp_build.py --dir dist [--sw sw.js] [--page index.html]

Run by scripts/build-web.sh on the copied site (before the single file is made, so the
single file carries the same stamps). What it does, in order:
  1. build id = the first 16 hex digits of the SHA-256 over every file's path and bytes
     (a rebuild of the same sources gives the same id);
  2. stamps that id into every file the page runs, so the page can prove it never runs
     two builds at once (js/main.js checks, scripts/WEB_CONVENTIONS.md "Builds"):
       *.js   (not the service worker) end with
              ;(self.RAILIMPACT_BUILDS=self.RAILIMPACT_BUILDS||[]).push("<id>");
       *.css  end with :root{--railimpact-build:"<id>"}
       the page gets <meta name="railimpact-build" content="<id>"> before </head>,
       and a <link rel="preload" as="script"> there for each of its <script src>: the
       scripts at the end of the body are otherwise fetched one after another (Chromium
       holds back late-body scripts while the wasm downloads: 25 round trips, ~4 s of a
       cold load on Fast 3G), preloaded they arrive together and still run in order;
     and replaces __RAILIMPACT_BUILD__ / __RAILIMPACT_WASM_SHA256__ (and, when the
     build has the fast module, __RAILIMPACT_FAST_SHA256__) in the loader (it checks
     each wasm it compiles against its hash);
  3. writes build.json, {"build": id, "files": {path: sha256 hex}} of every file the
     service worker precaches (all but the service worker itself, build.json, the
     single file and precompressed copies), hashes taken after stamping;
  4. writes the id and that file list into the service worker (__RAILIMPACT_BUILD__,
     __RAILIMPACT_FILES__), so its bytes change with every build and the browser sees
     a new version.
Idempotence is not needed: build-web.sh always stamps a fresh copy of the site.
"""

import argparse
import hashlib
import json
import posixpath
import re
import sys
from pathlib import Path

SKIP_SUFFIXES = (".gz", ".br", ".d.ts")
MANIFEST = "build.json"
FILES_MARK = "{} /* __RAILIMPACT_FILES__ */"  # valid JS in the source, replaced in the build


def stamp_line(build: str) -> str:
    return f'\n;(self.RAILIMPACT_BUILDS=self.RAILIMPACT_BUILDS||[]).push("{build}");\n'


def script_preloads(page: str) -> str:
    """A preload link for every classic script the page runs (`<script src>` without a
    type, or type text/javascript), in document order."""
    out = []
    for m in re.finditer(r"<script\b([^>]*)>", page):
        attrs = m.group(1)
        src = re.search(r'\bsrc="([^"]+)"', attrs)
        typ = re.search(r'\btype="([^"]+)"', attrs)
        if src and (typ is None or typ.group(1) == "text/javascript"):
            out.append(f'<link rel="preload" href="{src.group(1)}" as="script">\n')
    return "".join(out)


def site_files(root: Path, exclude: set[str]) -> list[str]:
    out = []
    for p in sorted(root.rglob("*")):
        rel = p.relative_to(root).as_posix()
        if p.is_file() and rel not in exclude and not rel.endswith(SKIP_SUFFIXES):
            out.append(rel)
    return out


def precached(rel: str) -> bool:
    """All but the ES-module build in pkg/ (pkg/<name>.js, pkg/<name>_bg.wasm): the page
    never loads it (it uses pkg/no-modules/ and the loader), so it is not precached."""
    parts = rel.split("/")
    return not (len(parts) == 2 and parts[0] == "pkg" and not parts[1].endswith("-loader.js"))


def sha256(root: Path, rel: str) -> str:
    return hashlib.sha256((root / rel).read_bytes()).hexdigest()


def build_id(root: Path, files: list[str]) -> str:
    h = hashlib.sha256()
    for rel in files:
        data = (root / rel).read_bytes()
        h.update(rel.encode() + b"\0" + str(len(data)).encode() + b"\0" + data)
    return h.hexdigest()[:16]


def stamp(root: Path, page: str, sw: str, single: str) -> dict:
    if not (root / sw).is_file():
        raise SystemExit(f"stamp_build: no service worker {root / sw}")
    exclude = {sw, MANIFEST, single}
    files = site_files(root, exclude)
    build = build_id(root, files)
    for rel in files:
        p = root / rel
        if rel.endswith(".js"):
            text = p.read_text(encoding="utf-8")
            if rel.endswith("-loader.js"):
                # pkg/<name>-loader.js -> pkg/no-modules/<name>_bg.wasm, <name>_fast_bg.wasm
                stem = posixpath.join(posixpath.dirname(rel), "no-modules", posixpath.basename(rel)[: -len("-loader.js")])
                for mark, wasm in (("__RAILIMPACT_WASM_SHA256__", stem + "_bg.wasm"),
                                   ("__RAILIMPACT_FAST_SHA256__", stem + "_fast_bg.wasm")):
                    if wasm in files:
                        text = text.replace(mark, sha256(root, wasm))
            text = text.replace("__RAILIMPACT_BUILD__", build)
            p.write_text(text + stamp_line(build), encoding="utf-8")
        elif rel.endswith(".css"):
            p.write_text(p.read_text(encoding="utf-8") + f'\n:root{{--railimpact-build:"{build}"}}\n', encoding="utf-8")
        elif rel == page:
            text = p.read_text(encoding="utf-8")
            if "</head>" not in text:
                raise SystemExit(f"stamp_build: {rel} has no </head>")
            meta = f'<meta name="railimpact-build" content="{build}">\n' + script_preloads(text)
            p.write_text(text.replace("</head>", meta + "</head>", 1), encoding="utf-8")
    hashes = {rel: sha256(root, rel) for rel in files if precached(rel)}
    manifest = {"build": build, "files": hashes}
    (root / MANIFEST).write_text(json.dumps(manifest, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    swp = root / sw
    text = swp.read_text(encoding="utf-8")
    if FILES_MARK not in text or '"__RAILIMPACT_BUILD__"' not in text:
        raise SystemExit(f"stamp_build: {sw} lacks the __RAILIMPACT_BUILD__ / __RAILIMPACT_FILES__ placeholders")
    text = text.replace('"__RAILIMPACT_BUILD__"', json.dumps(build))
    text = text.replace(FILES_MARK, json.dumps(hashes, indent=1, sort_keys=True))
    swp.write_text(text, encoding="utf-8")
    return manifest


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dir", required=True, type=Path, help="the copied site (dist)")
    ap.add_argument("--page", default="index.html")
    ap.add_argument("--sw", default="sw.js")
    ap.add_argument("--single", default="railimpact.html", help="single-file build inside --dir (not precached)")
    args = ap.parse_args(argv[1:])
    m = stamp(args.dir, args.page, args.sw, args.single)
    size = sum((args.dir / f).stat().st_size for f in m["files"])
    print(f"stamp_build: build {m['build']}: {len(m['files'])} files, {size:,} bytes precached")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

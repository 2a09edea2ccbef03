// railimpact wasm loader. scripts/build-web.sh writes it to pkg/__OUT_NAME__-loader.js;
// edit scripts/web/loader.js, not the copy. The conventions it serves are in
// scripts/WEB_CONVENTIONS.md.
//
// A classic script (no ES modules: those do not load from file://). It needs the
// wasm-bindgen "no-modules" glue (the `wasm_bindgen` global) loaded before it, and
// defines two globals:
//   railimpactInit()        -> Promise of the `wasm_bindgen` namespace, ready to call
//                              (wasm.version(), wasm.runScenario(text), ...). Idempotent.
//   railimpactWorker(path)  -> a classic Worker (window only) whose railimpactInit()
//                              gets the already compiled module from this page.
// Where the wasm comes from:
//   single-file build: the base64 text of <script type="application/wasm-base64"
//                      id="railimpact-wasm"> (written by scripts/make_single_file.py);
//   served build:      fetched from no-modules/__OUT_NAME___bg.wasm next to this file;
//   worker:            posted by railimpactWorker(), so it is compiled only once.
// The fast module (wasm-pack.toml [fast]; served build only): the same crate built for
// speed, no-modules/__OUT_NAME___fast_bg.wasm, with the same glue. Fetched and compiled
// FAST_DELAY_MS after the page's own module is ready (so it never competes with the
// first result), checked against its hash like the other; from then on
// railimpactWorker() posts it instead, and window gets a "railimpact-fast" event
// (detail { ok }). railimpactFastReady() says whether it is in use; in a worker,
// self.railimpactFast says which module the worker was given. If it cannot be loaded
// the page keeps the small module: the results are the same, only slower.
// Builds (scripts/web/stamp_build.py): the built copy knows its build id and the SHA-256
// of its wasm. The page's compile checks the fetched bytes against that hash, and a
// worker refuses a module posted by a page of another build, so glue and wasm of two
// builds are never run together. The wasm download starts as soon as this script runs
// (compiled while it streams in), and its stages are reported as "railimpact-loading"
// events on window: detail { stage: "download" | "compile" | "ready" | "error",
// loaded, total (bytes) }.
(function (global) {
  "use strict";

  var OUT_NAME = "__OUT_NAME__";
  var EMBED_ID = "railimpact-wasm";
  var INIT_KEY = "railimpactWasm"; // message key of the module posted to workers
  var WORKER_WAIT_MS = 30000;
  var BUILD = known("__RAILIMPACT_BUILD__");
  var WASM_SHA256 = known("__RAILIMPACT_WASM_SHA256__");
  var FAST_SHA256 = known("__RAILIMPACT_FAST_SHA256__");
  var FAST_DELAY_MS = 1500;
  var inWindow = typeof document !== "undefined";

  // Captured while this script runs: currentScript is null later.
  var self_ = inWindow ? document.currentScript : null;
  var loaderText = self_ ? self_.textContent : ""; // non-empty only when inlined
  var wasmUrl = inWindow
    ? new URL("no-modules/" + OUT_NAME + "_bg.wasm", self_ && self_.src ? self_.src : document.baseURI).href
    : null;
  var fastUrl = wasmUrl ? wasmUrl.replace(/_bg\.wasm$/, "_fast_bg.wasm") : null;
  var fastModule = null; // the compiled fast module, once loaded
  var modulePromise = null;
  var initPromise = null;
  var workerBlobUrls = {};

  function railimpactInit() {
    if (!initPromise) {
      initPromise = wasmModule().then(function (module) {
        if (typeof wasm_bindgen === "undefined") {
          throw new Error("railimpact: load pkg/no-modules/" + OUT_NAME + ".js before the loader");
        }
        return wasm_bindgen({ module_or_path: module }).then(function () {
          return wasm_bindgen;
        });
      });
    }
    return initPromise;
  }

  function railimpactWorker(path, options) {
    if (!inWindow) throw new Error("railimpact: railimpactWorker() is for the page, not for a worker");
    if (options && options.type === "module") throw new Error("railimpact: workers must be classic scripts");
    var worker = new Worker(embedded() ? workerBlobUrl(path) : new URL(path, document.baseURI).href, options);
    wasmModule().then(
      function (module) {
        var msg = { railimpactBuild: BUILD, railimpactFast: !!fastModule };
        msg[INIT_KEY] = fastModule || module;
        worker.postMessage(msg);
      },
      function (err) {
        var msg = { railimpactWasmError: String((err && err.message) || err) };
        msg[INIT_KEY] = null;
        worker.postMessage(msg);
      }
    );
    return worker;
  }

  // --- helpers ---

  // a placeholder the build did not replace (www/pkg, unstamped): no check
  function known(v) {
    return v.indexOf("__RAILIMPACT_") === 0 ? "" : v;
  }

  function status(stage, loaded, total) {
    if (!inWindow || typeof CustomEvent !== "function") return;
    try {
      global.dispatchEvent(new CustomEvent("railimpact-loading", { detail: { stage: stage, loaded: loaded || 0, total: total || 0 } }));
    } catch (e) {
      /* a listener's error is not the loader's */
    }
  }

  function wasmModule() {
    if (!modulePromise) modulePromise = inWindow ? compileInWindow() : moduleFromPage();
    return modulePromise;
  }

  function embedded() {
    return document.getElementById(EMBED_ID) !== null;
  }

  function compileInWindow() {
    var p = compileInWindowRaw();
    p.then(
      function () {
        status("ready");
        if (FAST_SHA256 && !embedded() && location.protocol !== "file:") setTimeout(loadFast, FAST_DELAY_MS);
      },
      function () {
        status("error");
      }
    );
    return p;
  }

  function compileInWindowRaw() {
    var el = document.getElementById(EMBED_ID);
    if (el) {
      status("compile");
      return WebAssembly.compile(base64ToBytes(el.textContent));
    }
    if (location.protocol === "file:") {
      return Promise.reject(new Error(
        "railimpact: this page loads its wasm over http and cannot run from file://. " +
        "Serve it (scripts/serve.sh) or open the single-file build railimpact.html."));
    }
    status("download", 0, 0);
    return fetchCompiled(wasmUrl, WASM_SHA256, true);
  }

  /** The fast module: fetched, checked and compiled; handed to new workers from then on. */
  function loadFast() {
    fetchCompiled(fastUrl, FAST_SHA256, false).then(
      function (m) {
        fastModule = m;
        fastEvent(true);
      },
      function (err) {
        if (global.console) console.warn("railimpact: the fast module was not loaded (the small one stays in use):", err);
        fastEvent(false);
      }
    );
  }

  function fastEvent(ok) {
    try {
      global.dispatchEvent(new CustomEvent("railimpact-fast", { detail: { ok: ok } }));
    } catch (e) {
      /* a listener's error is not the loader's */
    }
  }

  /** The wasm at `url` compiled (while it streams in, where the server says it is wasm),
   * its bytes checked against `sha` (hex; none if empty); `report`: download events. */
  function fetchCompiled(url, sha, report) {
    return fetch(url, { credentials: "same-origin" }).then(function (resp) {
      if (!resp.ok) throw new Error("railimpact: cannot load " + url + ": HTTP " + resp.status);
      var type = (resp.headers.get("Content-Type") || "").split(";")[0].trim();
      var total = Number(resp.headers.get("Content-Length")) || 0;
      var counted = report ? counting(resp, total) : resp;
      var check = sha && global.crypto && crypto.subtle ? counted.clone() : null;
      var compiled;
      if (typeof WebAssembly.compileStreaming === "function" && type === "application/wasm") {
        compiled = WebAssembly.compileStreaming(counted); // compiled while it downloads
      } else {
        compiled = counted.arrayBuffer().then(function (buf) {
          if (report) status("compile", buf.byteLength, total);
          return WebAssembly.compile(buf);
        });
      }
      if (!check) return compiled;
      var verified = check.arrayBuffer().then(function (buf) {
        return crypto.subtle.digest("SHA-256", buf);
      }).then(function (d) {
        if (hex(d) !== sha) {
          throw new Error("railimpact: the wasm file is not the one of this page's build (" + BUILD +
            "): a new version was being deployed while the page loaded. Reload the page.");
        }
      });
      return Promise.all([compiled, verified]).then(function (r) {
        return r[0];
      });
    });
  }

  /** The response again, its body counted as it arrives (download progress). */
  function counting(resp, total) {
    if (!resp.body || typeof TransformStream !== "function") return resp;
    var loaded = 0;
    var last = 0;
    var body = resp.body.pipeThrough(new TransformStream({
      transform: function (chunk, ctl) {
        loaded += chunk.byteLength;
        var now = Date.now();
        if (now - last > 50) {
          last = now;
          status("download", loaded, total);
        }
        ctl.enqueue(chunk);
      },
      flush: function () {
        status("compile", loaded, total);
      },
    }));
    return new Response(body, { status: resp.status, headers: { "Content-Type": resp.headers.get("Content-Type") || "application/wasm" } });
  }

  function hex(buf) {
    var b = new Uint8Array(buf);
    var s = "";
    for (var i = 0; i < b.length; i++) s += (b[i] < 16 ? "0" : "") + b[i].toString(16);
    return s;
  }

  // In a worker: the first message carrying INIT_KEY is ours. It is hidden from the
  // worker's own handlers, which are registered after this listener.
  function moduleFromPage() {
    return new Promise(function (resolve, reject) {
      var timer = setTimeout(function () {
        reject(new Error("railimpact: no wasm module arrived; create this worker with railimpactWorker(path)"));
      }, WORKER_WAIT_MS);
      function onMessage(e) {
        var d = e.data;
        if (!d || typeof d !== "object" || !(INIT_KEY in d)) return;
        e.stopImmediatePropagation();
        global.removeEventListener("message", onMessage);
        clearTimeout(timer);
        var mine = global.RAILIMPACT_BUILDS || [];
        var other = d.railimpactBuild && mine.filter(function (b) { return b !== d.railimpactBuild; });
        if (other && other.length) {
          reject(new Error("railimpact: this page is build " + d.railimpactBuild + " but its worker files are build " +
            other[0] + ": a new version was installed. Reload the page."));
        } else if (d[INIT_KEY] instanceof WebAssembly.Module) {
          global.railimpactFast = !!d.railimpactFast;
          resolve(d[INIT_KEY]);
        }
        else reject(new Error(d.railimpactWasmError || "railimpact: the page could not load the wasm"));
      }
      global.addEventListener("message", onMessage);
    });
  }

  // Single-file build: the worker runs glue + loader + worker source from one Blob
  // (hence `worker-src blob:` in that file's CSP). One URL per path, kept for reuse.
  function workerBlobUrl(path) {
    if (workerBlobUrls[path]) return workerBlobUrls[path];
    var src = null;
    var nodes = document.querySelectorAll('script[type="text/x-railimpact-worker"]');
    for (var i = 0; i < nodes.length; i++) {
      if (nodes[i].getAttribute("data-src") === path) src = nodes[i];
    }
    var glue = document.querySelector("script[data-railimpact-glue]");
    if (!src) {
      throw new Error('railimpact: worker "' + path + '" is not in this file; declare it in index.html ' +
        'with a script element of type "text/x-railimpact-worker" and src "' + path + '"');
    }
    if (!glue || !loaderText) throw new Error("railimpact: the glue or the loader is not inlined in this file");
    var text = glue.textContent + "\n;\n" + loaderText + "\n;\n" + src.textContent + "\n//# sourceURL=" + path + "\n";
    workerBlobUrls[path] = URL.createObjectURL(new Blob([text], { type: "text/javascript" }));
    return workerBlobUrls[path];
  }

  function base64ToBytes(text) {
    var bin = atob(text.replace(/\s+/g, ""));
    var bytes = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    return bytes;
  }

  global.railimpactInit = railimpactInit;
  global.railimpactBuild = BUILD;
  if (inWindow) {
    global.railimpactWorker = railimpactWorker;
    global.railimpactFastReady = function () {
      return !!fastModule;
    };
  }
  // the page: start the download now, while the page's own scripts load; a worker:
  // listen for the module from the first moment
  wasmModule();
})(typeof self !== "undefined" ? self : this);

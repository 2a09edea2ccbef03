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
(function (global) {
  "use strict";

  var OUT_NAME = "__OUT_NAME__";
  var EMBED_ID = "railimpact-wasm";
  var INIT_KEY = "railimpactWasm"; // message key of the module posted to workers
  var WORKER_WAIT_MS = 30000;
  var inWindow = typeof document !== "undefined";

  // Captured while this script runs: currentScript is null later.
  var self_ = inWindow ? document.currentScript : null;
  var loaderText = self_ ? self_.textContent : ""; // non-empty only when inlined
  var wasmUrl = inWindow
    ? new URL("no-modules/" + OUT_NAME + "_bg.wasm", self_ && self_.src ? self_.src : document.baseURI).href
    : null;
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
        var msg = {};
        msg[INIT_KEY] = module;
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

  function wasmModule() {
    if (!modulePromise) modulePromise = inWindow ? compileInWindow() : moduleFromPage();
    return modulePromise;
  }

  function embedded() {
    return document.getElementById(EMBED_ID) !== null;
  }

  function compileInWindow() {
    var el = document.getElementById(EMBED_ID);
    if (el) return WebAssembly.compile(base64ToBytes(el.textContent));
    if (location.protocol === "file:") {
      return Promise.reject(new Error(
        "railimpact: this page loads its wasm over http and cannot run from file://. " +
        "Serve it (scripts/serve.sh) or open the single-file build railimpact.html."));
    }
    return fetch(wasmUrl).then(function (resp) {
      if (!resp.ok) throw new Error("railimpact: cannot load " + wasmUrl + ": HTTP " + resp.status);
      var type = (resp.headers.get("Content-Type") || "").split(";")[0].trim();
      if (typeof WebAssembly.compileStreaming === "function" && type === "application/wasm") {
        return WebAssembly.compileStreaming(resp);
      }
      return resp.arrayBuffer().then(function (buf) {
        return WebAssembly.compile(buf);
      });
    });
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
        if (d[INIT_KEY] instanceof WebAssembly.Module) resolve(d[INIT_KEY]);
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
  if (inWindow) global.railimpactWorker = railimpactWorker;
  else wasmModule(); // listen for the module from the first moment
})(typeof self !== "undefined" ? self : this);

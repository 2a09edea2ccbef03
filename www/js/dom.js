// DOM helpers shared by every file, under the one global namespace RI.
// All text goes in through textContent / text nodes: never HTML strings.
(function (RI) {
  "use strict";

  /** h("div", { class: "x", onclick: fn, dataset: {k: v} }, child, "text", [children]) */
  RI.h = function (tag, props) {
    const el = document.createElement(tag);
    if (props) {
      for (const k of Object.keys(props)) {
        const v = props[k];
        if (v === undefined || v === null || v === false) continue;
        if (k === "class") el.className = v;
        else if (k === "dataset") Object.assign(el.dataset, v);
        else if (k.startsWith("on") && typeof v === "function") el.addEventListener(k.slice(2), v);
        else if (k === "text") el.textContent = v;
        else if (k in el && typeof v !== "string") el[k] = v;
        else el.setAttribute(k, v === true ? "" : String(v));
      }
    }
    for (let i = 2; i < arguments.length; i++) append(el, arguments[i]);
    if (tag === "div" && el.classList.contains("table-wrap")) scrollBox(el);
    return el;
  };

  /**
   * A table box that may scroll sideways: reachable and scrollable from the keyboard
   * (tabindex 0), named after its table's caption for screen readers.
   */
  function scrollBox(el) {
    const cap = el.querySelector("caption");
    el.tabIndex = 0;
    el.setAttribute("role", "region");
    el.setAttribute("aria-label", (cap ? cap.textContent : "Table") + " (scrolls sideways when wider than the screen)");
    if (fitObserver) fitObserver.observe(el);
    if (typeof MutationObserver === "function") new MutationObserver(() => fitSoon(el)).observe(el, { childList: true, subtree: true });
    fitSoon(el);
  }

  // A table wider than its box: on a narrow screen (box under 720 px) its rows become
  // stacked cards, each cell labelled with its column (the verdict first); wider, it
  // scrolls sideways and says so ("overflows": a shadow and a hint in the caption).
  const CARDS_BELOW = 720;
  const fitObserver = typeof ResizeObserver === "function" ? new ResizeObserver((es) => es.forEach((e) => fitSoon(e.target))) : null;
  const fitPending = new Set();
  let fitRaf = 0;

  function fitSoon(el) {
    fitPending.add(el);
    if (!fitRaf) {
      fitRaf = requestAnimationFrame(() => {
        fitRaf = 0;
        const list = Array.from(fitPending);
        fitPending.clear();
        fitAll(list);
      });
    }
  }

  // All pending boxes in three passes — writes, one read, writes — so the browser lays
  // the page out once, not once per table (a class change then a size read per box
  // forced a layout each: 150 ms of a cold load with a 4x slower CPU).
  function fitAll(list) {
    const boxes = list.filter((el) => el.isConnected && el.querySelector("table"));
    boxes.forEach((el) => labelCells(el.querySelector("table")));
    const had = boxes.map((el) => el.classList.contains("cards"));
    boxes.forEach((el) => el.classList.remove("cards"));
    const sizes = boxes.map((el) => [el.clientWidth, el.querySelector("table").scrollWidth]);
    boxes.forEach((el, i) => {
      const [room, natural] = sizes[i];
      if (!room) {
        // hidden: fitted when shown (the observer sees the size change)
        el.classList.toggle("cards", had[i]);
        return;
      }
      const cards = natural > room + 1 && room < CARDS_BELOW;
      el.classList.toggle("cards", cards);
      el.classList.toggle("overflows", !cards && natural > room + 1);
    });
  }

  /** Each body cell names its column (data-col), for the card layout. */
  function labelCells(t) {
    const heads = Array.from(t.querySelectorAll("thead th")).map((x) => x.textContent.trim());
    t.querySelectorAll("tbody tr").forEach((tr) => {
      Array.from(tr.children).forEach((c, i) => {
        if (!c.dataset.col && heads[i]) c.dataset.col = heads[i];
      });
    });
  }

  function append(el, c) {
    if (c === undefined || c === null || c === false) return;
    if (Array.isArray(c)) c.forEach((x) => append(el, x));
    else if (c instanceof Node) el.appendChild(c);
    else el.appendChild(document.createTextNode(String(c)));
  }

  RI.clear = function (el) {
    while (el.firstChild) el.removeChild(el.firstChild);
    return el;
  };

  RI.$ = (id) => document.getElementById(id);

  RI.debounce = function (fn, ms) {
    let t = 0;
    const d = function () {
      clearTimeout(t);
      const args = arguments;
      t = setTimeout(() => fn.apply(null, args), ms);
    };
    d.cancel = () => clearTimeout(t);
    return d;
  };

  /**
   * Number for people: `sig` (default 4) significant figures, trailing zeros dropped,
   * scientific below 1e-3 and from 1e7, "—" for no number (the core's format::sig).
   */
  RI.fmt = function (x, sig) {
    if (typeof x !== "number" || !isFinite(x)) return "—";
    return RI.units.core().formatNumber(x, sig || 4);
  };

  // --- the error banner: one at a time, text only; `owner` the panel whose inputs it
  // speaks of (that panel keeps it current as they change), none for the page's own ---
  RI.banner = {
    owner: null,
    show(text, kind, owner) {
      this.owner = owner || null;
      const b = RI.$("banner");
      RI.$("banner-text").textContent = text;
      b.className = "banner " + (kind || "error");
      b.hidden = false;
    },
    hide() {
      this.owner = null;
      RI.$("banner").hidden = true;
    },
    get text() {
      return RI.$("banner").hidden ? "" : RI.$("banner-text").textContent;
    },
  };

  /**
   * A standing notice with its own buttons, beside the banner and never replacing it
   * (a new version ready, saving failed, undo after a link). One per id; text only.
   *   RI.notice.show("save", "Your inputs are not saved…", "error", [{ label, run }])
   *   RI.notice.hide("save")
   */
  RI.notice = {
    show(id, text, kind, actions) {
      let el = RI.$("notice-" + id);
      if (!el) {
        el = RI.h("div", { class: "banner notice", id: "notice-" + id, role: kind === "error" ? "alert" : "status" });
        const after = RI.$("banner");
        if (after && after.parentNode) after.parentNode.insertBefore(el, after.nextSibling);
        else document.body.insertBefore(el, document.body.firstChild);
      }
      RI.clear(el);
      el.className = "banner notice " + (kind || "info");
      el.appendChild(RI.h("p", null, text));
      (actions || []).concat([{ label: "Dismiss", run: () => RI.notice.hide(id) }]).forEach((a) => {
        el.appendChild(RI.h("button", { type: "button", class: "btn", dataset: { action: a.label }, onclick: a.run }, a.label));
      });
      el.hidden = false;
      return el;
    },
    hide(id) {
      const el = RI.$("notice-" + id);
      if (el) el.hidden = true;
    },
    shown(id) {
      const el = RI.$("notice-" + id);
      return !!el && !el.hidden;
    },
  };

  /** Saves a Blob as a file through an <a download> and a blob: URL (no network). */
  RI.download = function (blob, name) {
    const url = URL.createObjectURL(blob);
    const a = RI.h("a", { href: url, download: name, class: "visually-hidden" });
    document.body.appendChild(a);
    a.click();
    setTimeout(() => {
      URL.revokeObjectURL(url);
      a.remove();
    }, 1000);
  };

  /** localStorage that never throws (private mode, disabled storage, file://); set() says if it stored. */
  RI.store = {
    get(k) {
      try {
        return window.localStorage ? window.localStorage.getItem(k) : null;
      } catch (e) {
        return null;
      }
    },
    set(k, v) {
      try {
        if (!window.localStorage) return false;
        window.localStorage.setItem(k, v);
        return true;
      } catch (e) {
        return false; // storage unavailable or full: the page works without it (and says so)
      }
    },
    remove(k) {
      try {
        if (window.localStorage) window.localStorage.removeItem(k);
      } catch (e) {
        /* nothing to remove */
      }
    },
  };

  /** "inputs.excitations[0].length" -> ["inputs", "excitations", 0, "length"] */
  RI.pathParts = function (path) {
    const out = [];
    path.split(".").forEach((p) => {
      const m = p.split("[");
      if (m[0]) out.push(m[0]);
      for (let i = 1; i < m.length; i++) out.push(Number(m[i].replace("]", "")));
    });
    return out;
  };

  RI.getPath = function (obj, path) {
    let o = obj;
    for (const k of RI.pathParts(path)) {
      if (o === null || typeof o !== "object") return undefined;
      o = o[k];
    }
    return o;
  };

  /** Sets (or with value undefined deletes) a path, creating objects on the way. */
  RI.setPath = function (obj, path, value) {
    const parts = RI.pathParts(path);
    let o = obj;
    for (let i = 0; i < parts.length - 1; i++) {
      const k = parts[i];
      if (o[k] === null || typeof o[k] !== "object") {
        if (value === undefined) return;
        o[k] = typeof parts[i + 1] === "number" ? [] : {};
      }
      o = o[k];
    }
    const last = parts[parts.length - 1];
    if (value === undefined) delete o[last];
    else o[last] = value;
  };

  RI.clone = (x) => JSON.parse(JSON.stringify(x));

  let uid = 0;
  RI.uid = (prefix) => (prefix || "ri") + "-" + ++uid;
})((window.RI = window.RI || {}));

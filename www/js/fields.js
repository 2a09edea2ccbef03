// Input fields bound to a path of a scenario document. A field shows the stored value
// in the current unit system and writes what the user types back to the document:
// "65" typed while US units are on is stored as "65 mph" (exact, readable in an
// exported JSON), an empty field removes the key so the preset's value applies.
// Toggling units re-renders from the stored value, so nothing drifts.
(function (RI) {
  "use strict";
  const h = RI.h;
  const U = RI.units;

  /** A binding to `path` in every document `docs()` returns (the first is read). */
  RI.bind = function (docs, path) {
    return {
      path,
      get: () => RI.getPath(docs()[0], path),
      set: (v) => docs().forEach((d) => RI.setPath(d, path, v)),
    };
  };

  /** Document path -> the label of the first field made for it (for messages naming other fields). */
  RI.fieldLabels = {};

  /**
   * A core message in words: the field's document path (and any other known path in
   * it) replaced by the label the user sees, e.g. "inputs.speed: 'abc' is not a
   * number" -> "Speed V: 'abc' is not a number".
   */
  RI.wordy = function (message, labels) {
    let m = String(message || "");
    Object.keys(labels)
      .sort((a, b) => b.length - a.length)
      .forEach((p) => {
        m = m.split(p).join(labels[p]);
      });
    // what is left of a path: "inputs.excitations[0].points" -> "excitation 1, points"
    m = m.replace(/\binputs\.((?:[a-z_]+(?:\[\d+\])?\.)*[a-z_]+(?:\[\d+\])?)/g, (all, rest) =>
      rest
        .split(".")
        .map((seg) => seg.replace(/^([a-z_]+?)s?\[(\d+)\]$/, (x, n, i) => n.replace(/_/g, " ") + " " + (Number(i) + 1)).replace(/_/g, " "))
        .join(", ")
    );
    // a bare key of another input ("must not be below length_min"): that input's label
    m = m.replace(/\b[a-z][a-z0-9]*(?:_[a-z0-9]+)+\b/g, (k) => {
      const p = Object.keys(labels).find((x) => x === "inputs." + k || x.endsWith("." + k));
      return p ? labels[p] : k.replace(/_/g, " ");
    });
    return m;
  };

  class Field {
    constructor(spec, bind, onChange) {
      this.spec = spec;
      this.bind = bind;
      this.path = bind.path;
      this.onChange = onChange || (() => {});
      this.error = "";
      this.id = RI.uid("f");
      this.msg = h("p", { class: "msg", hidden: true, id: this.id + "-msg" });
      if (spec.label && !(bind.path in RI.fieldLabels)) RI.fieldLabels[bind.path] = spec.label.replace(/,? class \d+$/, "");
      this.hint = h("p", { class: "hint", id: this.id + "-hint" });
    }

    shell(control) {
      const s = this.spec;
      const label = h("label", { for: this.id }, h("span", { class: "label" }, s.label), s.cite ? h("span", { class: "cite" }, s.cite) : null);
      this.el = h("div", { class: "field" + (s.wide ? " wide" : ""), dataset: { path: this.path } }, label, control, this.hint, this.msg);
      if (s.compact) {
        // inside a table: the column header names it; the range is in the header's title
        label.classList.add("visually-hidden");
        this.hint.classList.add("visually-hidden");
        this.el.classList.add("compact");
      }
      return this.el;
    }

    /** The allowed range in display units ("" when the field has none). */
    rangeText() {
      return "";
    }

    /**
     * The largest allowed value, SI: the schema's, or the scenario's own bound when that is
     * lower (spec.cap(), e.g. the wheel radius for a flat's length; NaN or none: no cap).
     */
    maxSi() {
      const s = this.spec;
      const c = typeof s.cap === "function" ? s.cap() : NaN;
      return c > 0 && c < Infinity && !(c >= s.max) ? c : s.max;
    }

    /** Whether `si` lies outside [spec.min, maxSi()]. */
    outOfRange(si) {
      const max = this.maxSi();
      return (this.spec.min !== undefined && si < this.spec.min) || (max !== undefined && si > max);
    }

    /** A range error (`message`, or none when empty), told apart from the other errors. */
    setRangeError(message) {
      this.setError(message);
      this.rangeError = !!message;
    }

    /**
     * After the range moved (spec.cap() follows the scenario): the stored value's range
     * error comes or goes; an error of another kind (an unreadable entry) stays.
     */
    recheck() {
      if (this.error && !this.rangeError) return;
      this.setRangeError(this.rangeMessage());
    }

    /** The range error of the stored value ("" when none). */
    rangeMessage() {
      return "";
    }

    /** The hint under the input (a field with a range shows it there). */
    renderHint() {}

    /**
     * A message in the user's words: the field named by its label (not its document
     * path), and its allowed range with the unit.
     */
    words(message) {
      const own = {};
      own[this.path] = this.spec.label;
      let m = RI.wordy(message, Object.assign({}, RI.fieldLabels, own)).trim();
      const label = this.spec.label;
      if (m.indexOf(label) !== 0) {
        const lower = /^[A-Z][a-z]/.test(m) ? m.charAt(0).toLowerCase() + m.slice(1) : m;
        m = label + (/^is /.test(lower) ? " " : ": ") + lower;
      }
      const range = this.rangeText();
      if (range && m.indexOf(range) < 0) m = m.replace(/\.?$/, ". Allowed: " + range + ".");
      return m;
    }

    setError(message) {
      this.rangeError = false;
      if (message) message = this.words(message);
      this.error = message || "";
      this.msg.textContent = this.error;
      this.msg.hidden = !this.error;
      this.el.classList.toggle("invalid", !!this.error);
      if (this.input) this.input.setAttribute("aria-invalid", this.error ? "true" : "false");
    }

    changed() {
      this.onChange(this);
    }
  }

  /** A physical quantity. spec: { label, q, min, max (SI), def (SI default), cite, note } */
  class QuantityField extends Field {
    constructor(spec, bind, onChange) {
      super(spec, bind, onChange);
      this.input = h("input", {
        id: this.id,
        type: "text",
        // the number pad on a tablet; a hardware keyboard or a paste can still give
        // a unit ("65 mph"), which parseText reads
        inputmode: "decimal",
        autocomplete: "off",
        spellcheck: "false",
        autocapitalize: "off",
        enterkeyhint: "done",
        "aria-describedby": this.id + "-hint " + this.id + "-msg",
      });
      this.unitEl = h("span", { class: "unit" });
      this.input.addEventListener("input", () => this.read());
      this.shell(h("div", { class: "control" }, this.input, this.unitEl));
      this.render();
    }

    unitText() {
      return this.spec.percent ? "%" : U.unit(this.spec.q);
    }

    toDisplay(si) {
      return this.spec.percent ? si * 100 : U.toDisplay(si, this.spec.q);
    }

    parseText(text) {
      return U.typed(text, this.spec.q || "dimensionless", !!this.spec.percent, this.path);
    }

    read() {
      const text = this.input.value.trim();
      if (!text) {
        this.bind.set(undefined);
        this.setError("");
        this.changed();
        return;
      }
      let r;
      try {
        r = this.parseText(text);
      } catch (e) {
        this.setError(RI.errorText(e));
        this.changed();
        return;
      }
      this.setRangeError(this.outOfRange(r.si) ? "is out of range: allowed " + this.rangeText() + "." : "");
      this.bind.set(r.doc);
      this.changed();
    }

    /** The stored value in SI (NaN when unset or unreadable). */
    si() {
      const v = this.bind.get();
      if (v === undefined || v === null) return NaN;
      return U.docToSi(v, this.spec.q || "dimensionless", this.path);
    }

    rangeText() {
      const s = this.spec;
      const u = this.unitText() ? " " + this.unitText() : "";
      const max = this.maxSi();
      if (s.min === undefined) return "";
      // no fixed upper bound: the core caps it from the rest of the scenario
      if (max === undefined) return "at least " + RI.fmt(this.toDisplay(s.min)) + u;
      return RI.fmt(this.toDisplay(s.min)) + " to " + RI.fmt(this.toDisplay(max)) + u;
    }

    rangeMessage() {
      const si = this.si();
      return this.bind.get() !== undefined && isFinite(si) && this.outOfRange(si) ? "is out of range: allowed " + this.rangeText() + "." : "";
    }

    render() {
      const s = this.spec;
      this.unitEl.textContent = this.unitText();
      this.unitEl.hidden = !this.unitText();
      const v = this.bind.get();
      this.input.value = v === undefined || v === null ? "" : RI.fmt(this.toDisplay(this.si()), 6);
      const def = typeof s.def === "function" ? s.def() : s.def;
      this.input.placeholder = typeof def === "number" ? RI.fmt(this.toDisplay(def), 6) : s.placeholder || "";
      this.renderHint();
    }

    /** The hint under the input: the range, the default, the note. */
    renderHint() {
      const s = this.spec;
      const def = typeof s.def === "function" ? s.def() : s.def;
      const bits = [];
      if (this.rangeText()) bits.push(this.rangeText());
      if (typeof def === "number") bits.push((s.defLabel || "preset") + " " + RI.fmt(this.toDisplay(def), 4) + (this.unitText() ? " " + this.unitText() : ""));
      if (s.note) bits.push(s.note);
      this.hint.textContent = bits.join(" · ");
    }
  }

  /** A whole number. spec: { label, min, max, def } */
  class CountField extends Field {
    constructor(spec, bind, onChange) {
      super(spec, bind, onChange);
      this.input = h("input", { id: this.id, type: "text", inputmode: "numeric", autocomplete: "off", "aria-describedby": this.id + "-hint " + this.id + "-msg" });
      this.input.addEventListener("input", () => {
        const t = this.input.value.trim();
        if (!t) {
          this.bind.set(undefined);
          this.setError("");
        } else if (!/^\d+$/.test(t)) {
          this.setError("expected a whole number.");
        } else {
          const n = Number(t);
          this.setError(n < spec.min || n > spec.max ? "is out of range: allowed " + spec.min + " to " + spec.max + "." : "");
          this.bind.set(n);
        }
        this.changed();
      });
      this.shell(h("div", { class: "control" }, this.input));
      this.render();
    }

    value() {
      const v = this.bind.get();
      return typeof v === "number" ? v : this.spec.def;
    }

    rangeText() {
      return this.spec.min !== undefined ? this.spec.min + " to " + this.spec.max : "";
    }

    render() {
      const v = this.bind.get();
      this.input.value = typeof v === "number" ? String(v) : "";
      this.input.placeholder = this.spec.def !== undefined ? String(this.spec.def) : "";
      this.hint.textContent = this.spec.min + " to " + this.spec.max + (this.spec.note ? " · " + this.spec.note : "");
    }
  }

  /** A list of quantities typed as "1, 2, 3" (each may carry its own unit). */
  class ListField extends Field {
    constructor(spec, bind, onChange) {
      super(spec, bind, onChange);
      this.input = h("input", { id: this.id, type: "text", autocomplete: "off", spellcheck: "false", autocapitalize: "off", "aria-describedby": this.id + "-hint " + this.id + "-msg" });
      this.unitEl = h("span", { class: "unit" });
      this.input.addEventListener("input", () => this.read());
      this.shell(h("div", { class: "control" }, this.input, this.unitEl));
      this.render();
    }

    read() {
      const parts = this.input.value.split(/[,;]+/).map((s) => s.trim()).filter(Boolean);
      if (!parts.length) {
        this.bind.set(undefined);
        this.setError("");
        this.changed();
        return;
      }
      const out = [];
      for (let i = 0; i < parts.length; i++) {
        let r;
        try {
          r = U.typed(parts[i], this.spec.q, false, this.path + "[" + i + "]");
        } catch (e) {
          this.setError(RI.errorText(e));
          this.changed();
          return;
        }
        if (this.outOfRange(r.si)) {
          this.setRangeError("value " + (i + 1) + " is out of range: allowed " + this.rangeText() + ".");
          this.changed();
          return;
        }
        out.push(r.doc);
      }
      if (this.spec.maxLen && out.length > this.spec.maxLen) {
        this.setError("at most " + this.spec.maxLen + " values.");
        this.changed();
        return;
      }
      this.setError("");
      this.bind.set(out);
      this.changed();
    }

    rangeText() {
      const s = this.spec;
      if (s.min === undefined) return "";
      const unit = U.unit(s.q) ? " " + U.unit(s.q) : "";
      const max = this.maxSi();
      if (max === undefined) return "each at least " + RI.fmt(U.toDisplay(s.min, s.q)) + unit;
      return "each " + RI.fmt(U.toDisplay(s.min, s.q)) + " to " + RI.fmt(U.toDisplay(max, s.q)) + unit;
    }

    rangeMessage() {
      const v = this.bind.get();
      if (!Array.isArray(v)) return "";
      const i = v.findIndex((x) => this.outOfRange(U.docToSi(x, this.spec.q, this.path)));
      return i < 0 ? "" : "value " + (i + 1) + " is out of range: allowed " + this.rangeText() + ".";
    }

    values() {
      const v = this.bind.get();
      const list = Array.isArray(v) ? v : typeof this.spec.def === "function" ? this.spec.def() : this.spec.def || [];
      return list.map((x) => U.docToSi(x, this.spec.q, this.path));
    }

    render() {
      const unit = U.unit(this.spec.q);
      this.unitEl.textContent = unit;
      this.unitEl.hidden = !unit;
      const v = this.bind.get();
      // a value typed with a unit other than the display unit is shown as typed
      // ("200 kN" among kip, not "44.9618"); the others as numbers in the display unit
      const own = (x) => typeof x === "string" && /^\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?\s*\S/.test(x) && x.trim().replace(/^[-+0-9.eE\s]+/, "") !== unit;
      const show = (list) => list.map((x) => (own(x) ? x.trim() : RI.fmt(U.toDisplay(U.docToSi(x, this.spec.q, this.path), this.spec.q), 6))).join(", ");
      this.input.value = Array.isArray(v) ? show(v) : "";
      const def = typeof this.spec.def === "function" ? this.spec.def() : this.spec.def;
      this.input.placeholder = def ? show(def) : "";
      this.renderHint();
    }

    /** The hint under the input: the format, the range, the note. */
    renderHint() {
      const bits = ["comma-separated"];
      if (this.spec.min !== undefined) bits.push(this.rangeText().replace(/^each /, ""));
      if (this.spec.maxLen) bits.push("up to " + this.spec.maxLen + " values");
      if (this.spec.note) bits.push(this.spec.note);
      this.hint.textContent = bits.join(" · ");
    }
  }

  /** One of a list. spec: { label, options: [[value, text]], def } */
  class SelectField extends Field {
    constructor(spec, bind, onChange) {
      super(spec, bind, onChange);
      this.input = h("select", { id: this.id, "aria-describedby": this.id + "-hint " + this.id + "-msg" }, spec.options.map((o) => h("option", { value: o[0] }, o[1])));
      this.input.addEventListener("change", () => {
        this.bind.set(this.input.value);
        this.setError("");
        this.changed();
      });
      this.shell(h("div", { class: "control" }, this.input));
      this.render();
    }

    value() {
      const v = this.bind.get();
      return typeof v === "string" ? v : this.spec.def;
    }

    render() {
      const v = this.value();
      const known = this.spec.options.some((o) => o[0] === v);
      this.input.value = known ? v : this.spec.def;
      this.hint.textContent = this.spec.note || "";
      this.hint.hidden = !this.spec.note;
    }
  }

  /** A yes/no. spec: { label, def } */
  class CheckField extends Field {
    constructor(spec, bind, onChange) {
      super(spec, bind, onChange);
      this.input = h("input", { id: this.id, type: "checkbox" });
      this.input.addEventListener("change", () => {
        this.bind.set(this.input.checked);
        this.changed();
      });
      const label = h("label", { for: this.id, class: "check" }, this.input, h("span", { class: "label" }, spec.label), spec.cite ? h("span", { class: "cite" }, spec.cite) : null);
      this.el = h("div", { class: "field check-field", dataset: { path: this.path } }, label, this.hint, this.msg);
      this.render();
    }

    value() {
      const v = this.bind.get();
      return typeof v === "boolean" ? v : this.spec.def;
    }

    render() {
      this.input.checked = this.value();
      this.hint.textContent = this.spec.note || "";
      this.hint.hidden = !this.spec.note;
    }
  }

  /** Free text (a CSV profile). */
  class TextAreaField extends Field {
    constructor(spec, bind, onChange) {
      super(spec, bind, onChange);
      this.input = h("textarea", { id: this.id, rows: spec.rows || 8, spellcheck: "false", autocapitalize: "off", wrap: "off", "aria-describedby": this.id + "-hint " + this.id + "-msg" });
      this.input.addEventListener("input", () => {
        this.bind.set(this.input.value);
        this.setError("");
        this.changed();
      });
      this.shell(h("div", { class: "control" }, this.input));
      this.el.classList.add("wide");
      this.render();
    }

    value() {
      const v = this.bind.get();
      return typeof v === "string" ? v : "";
    }

    render() {
      this.input.value = this.value();
      this.hint.textContent = this.spec.note || "";
    }
  }

  /** A short text (a class name). */
  class TextField extends Field {
    constructor(spec, bind, onChange) {
      super(spec, bind, onChange);
      this.input = h("input", { id: this.id, type: "text", autocomplete: "off", maxlength: "80", "aria-describedby": this.id + "-msg" });
      this.input.addEventListener("input", () => {
        const t = this.input.value.trim();
        this.bind.set(t ? t : undefined);
        this.changed();
      });
      this.shell(h("div", { class: "control" }, this.input));
      this.render();
    }

    render() {
      const v = this.bind.get();
      this.input.value = typeof v === "string" ? v : "";
      const def = typeof this.spec.def === "function" ? this.spec.def() : this.spec.def;
      this.input.placeholder = def || "";
    }
  }

  /** The message of a core error ([{field, message}], Error or string). */
  RI.errorText = function (e) {
    if (Array.isArray(e)) return e.map((x) => (x && x.message) || String(x)).join("; ");
    if (e && e.message) return e.message;
    return String(e);
  };

  /**
   * Links two fields of different panels (one speed per tab): while linked, typing in
   * either writes the same value into the other's document, shows it there and runs
   * that panel too. Returns { el (the "linked" checkbox, to place by `b`), linked(),
   * set(on), sync() }; unlinking leaves both values as they are, linking again copies
   * a's value into b.
   */
  RI.linkFields = function (a, b, text) {
    let on = true;
    let busy = false;
    const copy = (from, to) => {
      if (!on || busy) return;
      busy = true;
      // the text as typed (a half-typed or bad value shows its message in both)
      to.input.value = from.input.value;
      to.read();
      busy = false;
    };
    [
      [a, b],
      [b, a],
    ].forEach(([from, to]) => {
      const orig = from.onChange;
      from.onChange = (f) => {
        orig(f);
        copy(from, to);
      };
    });
    const box = h("input", { type: "checkbox", id: RI.uid("link"), checked: true });
    const state = h("span", { class: "link-state" });
    const show = () => {
      box.checked = on;
      state.textContent = on ? "linked: one speed for both panels" : "not linked: this panel has its own speed";
      b.el.classList.toggle("linked", on);
    };
    box.addEventListener("change", () => {
      on = box.checked;
      show();
      if (on) copy(a, b);
    });
    const el = h("div", { class: "field link-field" }, h("label", { for: box.id, class: "check" }, box, h("span", { class: "label" }, text)), h("p", { class: "hint link-hint" }, state));
    show();
    return {
      el,
      linked: () => on,
      set(v) {
        on = !!v;
        show();
      },
      /** After a load: linked exactly when both hold the same value (a preset's default counts). */
      sync() {
        const eff = (f) => {
          const v = f.si();
          return isFinite(v) ? v : typeof f.spec.def === "number" ? f.spec.def : NaN;
        };
        const x = eff(a);
        const y = eff(b);
        on = x === y || Math.abs(x - y) <= 1e-9 * Math.max(Math.abs(x), Math.abs(y));
        show();
      },
    };
  };

  RI.fields = {
    quantity: (spec, bind, cb) => new QuantityField(spec, bind, cb),
    count: (spec, bind, cb) => new CountField(spec, bind, cb),
    list: (spec, bind, cb) => new ListField(spec, bind, cb),
    select: (spec, bind, cb) => new SelectField(spec, bind, cb),
    check: (spec, bind, cb) => new CheckField(spec, bind, cb),
    textarea: (spec, bind, cb) => new TextAreaField(spec, bind, cb),
    text: (spec, bind, cb) => new TextField(spec, bind, cb),
  };
})((window.RI = window.RI || {}));

// A panel: one calculation (one scenario document), its inputs, its run and its
// results. The document is the state: fields write into it, Run sends it to the core,
// Export JSON saves it, the share link carries it.
(function (RI) {
  "use strict";
  const h = RI.h;

  class Panel {
    /**
     * o: { key, title, cite, intro, doc, auto (run as you type), exec(doc, onProgress),
     *      render(panel), runLabel, cancellable, file }
     */
    constructor(o) {
      this.o = o;
      this.key = o.key;
      this.doc = RI.clone(o.doc);
      this.fields = [];
      this.charts = [];
      this.result = null;
      this.token = 0;
      this.debounced = RI.debounce(() => this.run(), o.delay || 300);

      this.inputs = h("div", { class: "inputs" });
      this.status = h("p", { class: "status", "aria-live": "polite" });
      this.bar = h("div", { class: "bar", role: "progressbar", "aria-valuemin": "0", "aria-valuemax": "100", "aria-valuenow": "0", "aria-label": o.title + " progress" }, h("span"));
      this.pct = h("span", { class: "pct" }, "0 %");
      this.progress = h("div", { class: "progress", hidden: true }, this.bar, this.pct);
      this.out = h("div", { class: "out" });
      const actions = h("div", { class: "actions" });
      if (!o.auto) {
        this.runBtn = h("button", { type: "button", class: "btn primary", onclick: () => this.run() }, o.runLabel || "Run");
        actions.appendChild(this.runBtn);
      }
      if (o.cancellable) {
        this.cancelBtn = h("button", { type: "button", class: "btn", disabled: true, onclick: () => this.cancel() }, "Cancel");
        actions.appendChild(this.cancelBtn);
      }
      this.csvBtn = h("button", { type: "button", class: "btn", disabled: true, onclick: () => this.exportCsv() }, "Export CSV");
      actions.appendChild(this.csvBtn);
      actions.appendChild(h("button", { type: "button", class: "btn", onclick: () => this.exportJson() }, "Export JSON"));
      this.el = h(
        "article",
        { class: "panel" + (o.wide ? " wide" : ""), id: "panel-" + o.key, dataset: { panel: o.key } },
        h("header", { class: "panel-head" }, h("h3", null, o.title, o.cite ? h("span", { class: "cite" }, o.cite) : null), o.intro ? h("p", { class: "panel-intro" }, o.intro) : null),
        h("div", { class: "panel-body" }, this.inputs, h("div", { class: "outputs" }, actions, this.progress, this.status, this.out))
      );
    }

    /** A group of inputs; advanced groups fold away (closed) in a <details>. */
    group(title, opts) {
      opts = opts || {};
      const box = h("div", { class: "field-grid" });
      if (opts.advanced) {
        const d = h("details", { class: "group advanced" }, h("summary", null, title), opts.note ? h("p", { class: "hint" }, opts.note) : null, box);
        this.inputs.appendChild(d);
      } else {
        this.inputs.appendChild(h("fieldset", { class: "group" }, title ? h("legend", null, title) : null, box));
      }
      return box;
    }

    /** Adds a field of `kind` bound to `path` in this panel's document (or in docs()). */
    field(box, kind, path, spec, docs) {
      const f = RI.fields[kind](spec, RI.bind(docs || (() => [this.doc]), path), () => this.changed());
      this.fields.push(f);
      box.appendChild(f.el);
      return f;
    }

    /** Adopts a field made elsewhere (shared between panels). */
    adopt(f) {
      this.fields.push(f);
    }

    changed() {
      if (this.o.onChange) this.o.onChange(this);
      RI.state.save();
      if (this.o.auto) this.debounced();
      else if (this.result) this.say("Inputs changed: press " + (this.o.runLabel || "Run") + " to update.", "stale");
    }

    renderFields() {
      this.fields.forEach((f) => f.render());
    }

    say(text, kind) {
      this.status.textContent = text;
      this.status.className = "status" + (kind ? " " + kind : "");
    }

    setProgress(f) {
      const p = Math.max(0, Math.min(100, Math.round(f * 100)));
      this.bar.firstChild.style.width = p + "%";
      this.bar.setAttribute("aria-valuenow", String(p));
      this.pct.textContent = p + " %";
    }

    /** The document to run, with the display system of the page. */
    prepared() {
      const d = RI.clone(this.doc);
      d.units = RI.units.system;
      return d;
    }

    async run() {
      this.debounced.cancel();
      const bad = this.fields.filter((f) => f.error && !f.coreError);
      if (bad.length) {
        this.say("Fix the marked input" + (bad.length > 1 ? "s" : "") + " first.", "error");
        RI.banner.show("Check the marked input: " + bad[0].spec.label + ": " + bad[0].error, "error");
        RI.banner.owner = this;
        return;
      }
      this.fields.forEach((f) => {
        if (f.coreError) {
          f.coreError = false;
          f.setError("");
        }
      });
      const token = ++this.token;
      this.running = true;
      this.busy(true);
      try {
        const r = await this.o.exec(this.prepared(), (f) => {
          if (token === this.token) this.setProgress(f);
        });
        if (token !== this.token) return;
        this.result = r;
        this.setProgress(1);
        this.csvBtn.disabled = false;
        this.say(this.o.doneText ? this.o.doneText(r) : "", "ok");
        this.o.render(this);
        if (RI.banner.owner === this) RI.banner.hide();
        this.el.dataset.done = String(token);
      } catch (e) {
        if (token !== this.token) return;
        if (RI.calc.isCancel(e)) this.say("Cancelled.", "stale");
        else this.showErrors(e);
      } finally {
        if (token === this.token) {
          this.running = false;
          this.busy(false);
        }
      }
    }

    busy(on) {
      this.el.classList.toggle("busy", on);
      if (this.runBtn) this.runBtn.disabled = on;
      if (this.cancelBtn) this.cancelBtn.disabled = !on;
      if (on) {
        this.say(this.o.busyText || "Calculating…", "busy");
        if (this.o.cancellable) {
          this.setProgress(0);
          this.progress.hidden = false;
        }
      }
    }

    cancel() {
      this.token++;
      this.running = false;
      if (this.o.onCancel) this.o.onCancel();
      this.busy(false);
      this.say("Cancelled.", "stale");
    }

    /** Marks core errors [{field, message}] on their inputs and in the banner. */
    showErrors(errs) {
      const list = Array.isArray(errs) ? errs : [{ field: "", message: RI.errorText(errs) }];
      let first = "";
      list.forEach((e) => {
        const f = this.fieldFor(e.field || "");
        if (f) {
          f.coreError = true;
          f.setError(e.message);
        }
        if (!first) first = (f ? "Check the marked input: " : "") + e.message;
      });
      this.say("Not calculated: " + RI.errorText(list), "error");
      RI.banner.show(first, "error");
      RI.banner.owner = this;
    }

    /** The field whose path is the longest prefix of an error's field. */
    fieldFor(path) {
      let best = null;
      this.fields.forEach((f) => {
        const p = f.path;
        if ((path === p || path.startsWith(p + ".") || path.startsWith(p + "[")) && (!best || p.length > best.path.length)) best = f;
      });
      return best;
    }

    exportJson() {
      const text = JSON.stringify(this.prepared(), null, 2) + "\n";
      RI.download(new Blob([text], { type: "application/json" }), (this.o.file || this.key) + ".json");
    }

    exportCsv() {
      if (!this.result) return;
      const text = this.o.csv ? this.o.csv(this) : RI.results.csv(this.result);
      RI.download(new Blob([text], { type: "text/csv" }), (this.o.file || this.key) + "-" + RI.units.system + ".csv");
    }

    /** Replaces the document (import, share link, preset) and shows it. */
    load(doc) {
      this.doc = RI.clone(doc);
      this.fields.forEach((f) => f.setError(""));
      this.renderFields();
      if (this.o.onLoad) this.o.onLoad(this);
    }
  }

  RI.Panel = Panel;
})((window.RI = window.RI || {}));

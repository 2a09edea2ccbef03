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
      // every render (a run, a units change, a view switch) refreshes the key-result bar
      const render = o.render;
      o.render = (pn) => {
        render(pn);
        pn.summarize();
      };
      this.key = o.key;
      this.doc = RI.clone(o.doc);
      this.fields = [];
      this.charts = [];
      this.result = null;
      this.token = 0;
      this.debounced = RI.debounce(() => this.run(), o.delay || 300);

      this.inputs = h("div", { class: "inputs" });
      // the status is shown in the key-result bar; screen readers hear the settled
      // result once per run through `announce`, not every status or drag readout
      this.status = h("p", { class: "status" });
      this.announce = h("p", { class: "visually-hidden", "aria-live": "polite", "aria-atomic": "true" });
      this.bar = h("div", { class: "bar", role: "progressbar", "aria-valuemin": "0", "aria-valuemax": "100", "aria-valuenow": "0", "aria-label": o.title + " progress" }, h("span"));
      this.pct = h("span", { class: "pct" }, "0 %");
      this.progress = h("div", { class: "progress", hidden: true }, this.bar, this.pct);
      this.out = h("div", { class: "out" });
      const actions = h("div", { class: "actions" });
      // the key-result bar: the panel's headline figures, its state and its run
      // button, sticky under the section switcher while any input of the panel is
      // in view (so it is beside the field being typed in at every width)
      this.keyvals = h("div", { class: "kb-values" }, h("span", { class: "kb-empty" }, "No result yet"));
      this.staleNote = h("span", { class: "kb-stale", hidden: true });
      const kbActions = h("div", { class: "kb-actions" });
      if (!o.auto) {
        this.runBtn = h("button", { type: "button", class: "btn primary", onclick: () => this.run() }, o.runLabel || "Run");
        kbActions.appendChild(this.runBtn);
      }
      if (o.cancellable) {
        this.cancelBtn = h("button", { type: "button", class: "btn", disabled: true, onclick: () => this.cancel() }, "Cancel");
        kbActions.appendChild(this.cancelBtn);
      }
      this.keybar = h("div", { class: "keybar", role: "group", "aria-label": o.title + ": key results" }, h("div", { class: "kb-main" }, this.keyvals, this.staleNote, this.status), kbActions);
      this.csvBtn = h("button", { type: "button", class: "btn", disabled: true, onclick: () => this.exportCsv() }, "Export CSV");
      actions.appendChild(this.csvBtn);
      actions.appendChild(h("button", { type: "button", class: "btn", onclick: () => this.exportJson() }, "Export JSON"));
      this.el = h(
        "article",
        { class: "panel" + (o.wide ? " wide" : ""), id: "panel-" + o.key, dataset: { panel: o.key } },
        h("header", { class: "panel-head" }, h("h3", null, o.title, o.cite ? h("span", { class: "cite" }, o.cite) : null), o.intro ? h("p", { class: "panel-intro" }, o.intro) : null),
        this.keybar,
        h("div", { class: "panel-body" }, this.inputs, h("div", { class: "outputs" }, actions, this.progress, this.announce, this.out))
      );
    }

    /** Copies the headline figures of the rendered result into the key-result bar. */
    summarize() {
      const items = [];
      const bigs = Array.from(this.out.querySelectorAll(".big")).slice(0, 3);
      bigs.forEach((b) => items.push([b.querySelector(".big-label").textContent, b.querySelector(".big-value").textContent]));
      if (!items.length) {
        // no headline figures: the first row of the first table (e.g. Table 3-3, lift-off speeds)
        const t = this.out.querySelector(".table-wrap table");
        if (t) {
          const heads = Array.from(t.querySelectorAll("thead th")).map((x) => x.textContent);
          const row = t.querySelector("tbody tr");
          const cells = row ? Array.from(row.children) : [];
          cells.slice(0, 3).forEach((c, i) => items.push([heads[i] || "", c.textContent]));
        }
      }
      RI.clear(this.keyvals);
      if (!items.length) this.keyvals.appendChild(h("span", { class: "kb-empty" }, "No result yet"));
      items.forEach((it, i) => this.keyvals.appendChild(h("span", { class: "kb-item", dataset: i === 0 ? { keyResult: "1" } : null }, h("span", { class: "kb-label", title: it[0] }, it[0]), " ", h("span", { class: "kb-value" }, it[1]))));
      return items.map((it) => it[0] + " " + it[1]).join("; ");
    }

    /** Greys the shown results and says why, or (reason empty) clears that. */
    markStale(reason) {
      const on = !!reason && !!this.result;
      this.el.classList.toggle("stale", on);
      this.staleNote.hidden = !on;
      this.staleNote.textContent = on ? reason : "";
      this.out.setAttribute("aria-describedby", on ? this.staleNote.id || (this.staleNote.id = RI.uid("stale")) : "");
      if (!on) this.out.removeAttribute("aria-describedby");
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

    /**
     * Adds a field of `kind` bound to `path` in this panel's document (or in docs()).
     * Its quantity, range, default and choices come from the core's schema for the
     * document's kind and the path (RI.schema.apply); `spec` gives the presentation.
     */
    field(box, kind, path, spec, docs) {
      const doc = (docs ? docs()[0] : this.doc) || {};
      spec = RI.schema.apply(doc.kind, path, spec);
      const f = RI.fields[kind](spec, RI.bind(docs || (() => [this.doc]), path), () => this.changed());
      this.fields.push(f);
      if (f.spec.cap) f.capShown = f.maxSi();
      box.appendChild(f.el);
      return f;
    }

    /** Adopts a field made elsewhere (shared between panels). */
    adopt(f) {
      this.fields.push(f);
    }

    /**
     * A field whose range follows the scenario (spec.cap: a flat's length the wheel radius,
     * its depth the shape too) shows it anew and checks its value against it once it moved.
     */
    followCaps() {
      this.fields.forEach((f) => {
        if (!f.spec.cap) return;
        const max = f.maxSi();
        if (max === f.capShown) return;
        f.capShown = max;
        f.renderHint();
        f.recheck();
      });
    }

    changed() {
      this.followCaps();
      if (this.o.onChange) this.o.onChange(this);
      RI.state.save();
      const bad = this.fields.find((f) => f.error && !f.coreError);
      if (bad) this.markStale("Out of date: " + bad.spec.label + " is not valid.");
      else if (this.o.auto) this.markStale("Updating…");
      else this.markStale("Out of date: inputs changed; press " + (this.o.runLabel || "Run") + ".");
      if (this.o.auto) this.debounced();
      // a result or the last run's refusal: either is now of other inputs
      else if (this.result || /\berror\b/.test(this.status.className)) this.say("Inputs changed: press " + (this.o.runLabel || "Run") + " to update.", "stale");
      this.followBanner();
    }

    /**
     * The banner this panel raised follows its inputs: it names the first input still
     * marked, and goes once none is (the status line says what the last run gave).
     */
    followBanner() {
      if (RI.banner.owner !== this) return;
      const still = this.fields.find((f) => f.error);
      if (still) RI.banner.show("Check the marked input: " + still.error, "error", this);
      else RI.banner.hide();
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
        this.markStale("Out of date: " + bad[0].spec.label + " is not valid.");
        this.say("Fix the marked input" + (bad.length > 1 ? "s" : "") + " first.", "error");
        RI.banner.show("Check the marked input: " + bad[0].error, "error", this);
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
        this.markStale("");
        if (document.body.dataset.firstResult !== "1") {
          // the page's first result, whichever section opened first (an embed's ?section=)
          if (performance.mark) performance.mark("ri-first-result");
          document.body.dataset.firstResult = "1";
        }
        const summary = this.summarize();
        this.announce.textContent = summary ? this.o.title + ": " + summary + "." : "";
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
      const worded = list.map((e) => {
        const f = this.fieldFor(e.field || "");
        if (f) {
          f.coreError = true;
          f.setError(e.message);
        }
        const text = f ? f.error : RI.wordy(e.message, RI.fieldLabels);
        if (!first) first = (f ? "Check the marked input: " : "") + text;
        return text;
      });
      this.say("Not calculated: " + worded.join("; "), "error");
      this.markStale("Out of date: the last inputs could not be calculated.");
      RI.banner.show(first, "error", this);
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

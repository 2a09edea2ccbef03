// Section 2, wheel flat: one impact (kind "impact", flat excitation), the flat length ×
// speed sweep (kind "flat_sweep", split over workers by lengths) drawn as a heatmap
// against editable alarm levels, and the lift-off critical speed (kind "liftoff").
// One vehicle/track setting feeds all three.
(function (RI) {
  "use strict";
  const h = RI.h;
  const R = RI.results;

  const SHAPE_LABELS = { rounded: "rounded (worn), BR depth L²/16R", fresh: "freshly slid (chord)" };
  const SHORT_SHAPE_LABELS = { rounded: "rounded (worn)", fresh: "freshly slid" };

  // FRA Safety Advisory 2023-04 wheel impact load detector levels, and a 200 kN one
  const DEFAULT_ALARMS = ["80 kip", "90 kip", "200 kN"];
  const extras = { alarms: DEFAULT_ALARMS.slice(), view: "peak_wheel_rail" };

  /** A flat is at most as long as its wheel's radius: the cap of panel `p`'s length fields. */
  const wheel = (p) => () => RI.vehicle.wheelRadius(p.doc);
  const isFlatImpact = (d) => d.kind === "impact" && Array.isArray(d.inputs && d.inputs.excitations) && d.inputs.excitations[0] && (d.inputs.excitations[0].type || "flat") === "flat";

  function alarms() {
    const list = Array.isArray(extras.alarms) ? extras.alarms : DEFAULT_ALARMS;
    // labelled in display units, with the unit it was entered in when that differs
    return list
      .map((a) => [RI.units.docToSi(a, "force", "alarms"), a])
      .filter((a) => isFinite(a[0]) && a[0] > 0)
      .map((a) => {
        const shown = RI.units.fmt(a[0], "force");
        const typed = typeof a[1] === "string" ? a[1].trim() : "";
        const own = typed && !typed.endsWith(" " + RI.units.unit("force"));
        return [a[0], own ? typed + " (" + shown + ")" : shown];
      });
  }

  function impactPanel() {
    const p = new RI.Panel({
      key: "flat_impact",
      title: "One flat impact",
      cite: "Section 4.3, Figs 4-8/4-9",
      intro: "Force history of a single passage of the flat; updates as you type.",
      doc: RI.presets.flat_loaded_40mph,
      auto: true,
      delay: 400,
      wide: true,
      file: "flat-impact",
      exec: (doc, prog) => RI.calc.run("flat", doc, prog),
      render: (pn) => {
        const r = pn.result;
        RI.clear(pn.out);
        pn.out.appendChild(R.big(r, ["peak_wheel_rail", "impact_factor", "peak_tie_plate"]));
        pn.out.appendChild(pn.chart.el);
        pn.out.appendChild(R.values(r, ["min_wheel_rail", "zero_load_time", "pulse", "t_peak_wheel_rail", "peak_ballast", "static_wheel_load", "speed"]));
        const z = R.findTable(r, "zero_load_intervals");
        if (z && z.si_rows.length) pn.out.appendChild(R.table(z));
        pn.out.appendChild(R.warnings(r) || h("span"));
        pn.out.appendChild(R.readings(r) || h("span"));
        pn.chart.set(RI.lineChart(() => pn.result && pn.result.series.forces, { ykeys: ["wheel_rail", "tie_plate"], title: "Flat impact: forces", yLabel: "Force", hlines: alarms }));
        RI.railbox.attach(pn, ["peak_wheel_rail"]);
      },
    });
    p.chart = RI.charts.create({ label: "Force history of the flat impact", file: "flat-forces" });
    const g = p.group("Flat and speed");
    const e = "inputs.excitations[0].";
    p.field(g, "quantity", "inputs.speed", { label: "Speed", cite: "Section 4.3" });
    // the flat excitation is read through the declarations of kind "flat_geometry"
    p.field(g, "select", e + "shape", { label: "Flat shape", cite: "Eqs 8-9", decl: "excitation_flat", labels: SHAPE_LABELS });
    // the flat is given by its length or by its depth, never both
    const mode = h("select", { id: RI.uid("mode") }, h("option", { value: "length" }, "by length L"), h("option", { value: "depth" }, "by depth"));
    const modeField = h("div", { class: "field" }, h("label", { for: mode.id }, h("span", { class: "label" }, "Flat given"), h("span", { class: "cite" }, "Eq 9")), h("div", { class: "control" }, mode));
    g.appendChild(modeField);
    const len = p.field(g, "quantity", e + "length", { label: "Flat length L", decl: "excitation_flat", defLabel: "default", cite: "Section 4.3", note: "up to the wheel radius", cap: wheel(p) });
    // the deepest flat is the core's (flat::max_depth): it follows the shape and the wheel
    const shapeOf = () => RI.getPath(p.doc, e + "shape") || "rounded";
    const depthCap = () => RI.units.core().flatDepthCap(shapeOf(), RI.vehicle.wheelRadius(p.doc));
    const dep = p.field(g, "quantity", e + "depth", { label: "Flat depth", decl: "excitation_flat", note: "up to the depth of a flat as long as the wheel radius", placeholder: "from L", cite: "Eqs 8-9", cap: depthCap });
    const syncMode = () => {
      const byDepth = RI.getPath(p.doc, e + "depth") !== undefined;
      mode.value = byDepth ? "depth" : "length";
      len.el.hidden = byDepth;
      dep.el.hidden = !byDepth;
    };
    mode.addEventListener("change", () => {
      if (mode.value === "depth") {
        RI.setPath(p.doc, e + "length", undefined);
        if (RI.getPath(p.doc, e + "depth") === undefined) RI.setPath(p.doc, e + "depth", "0.01 in");
      } else {
        RI.setPath(p.doc, e + "depth", undefined);
      }
      len.setError("");
      dep.setError("");
      len.render();
      dep.render();
      syncMode();
      p.changed();
    });
    p.o.onLoad = syncMode;
    syncMode();
    const a = p.group("Advanced", { advanced: true });
    p.field(a, "check", e + "repeat", { label: "Repeat once per wheel revolution", decl: "excitation_flat", cite: "IMPWHL" });
    p.field(a, "quantity", "inputs.duration", { label: "Simulated time", placeholder: "flat + 20 ms", cite: "Section 4.1" });
    RI.compare.attach(p); // the same case under the 4-DOF and the beam model
    RI.switchFields(p, a);
    return p;
  }

  function sweepPanel() {
    let t0 = 0;
    const p = new RI.Panel({
      key: "flat_sweep",
      title: "Flat length × speed sweep",
      cite: "Figs 4-10/4-11",
      intro: "Peak force for every flat length and speed, against wheel impact load detector alarm levels (FRA Safety Advisory 2023-04: 80 and 90 kip). Dots mark cells where the wheel leaves the rail.",
      doc: RI.presets.flat_sweep,
      runLabel: "Run sweep",
      cancellable: true,
      wide: true,
      file: "flat-sweep",
      exec: (doc, prog) => {
        t0 = performance.now();
        return runSweep(p, doc, prog);
      },
      onCancel: () => RI.calc.cancelParallel(),
      doneText: (r) => r.cells + " cells in " + ((performance.now() - t0) / 1000).toFixed(2) + " s on " + r.workers + " worker" + (r.workers > 1 ? "s" : ""),
      render: (pn) => {
        const r = pn.result;
        RI.clear(pn.out);
        const view = extras.view === "peak_tie_plate" ? "peak_tie_plate" : "peak_wheel_rail";
        const g = r.grids[view];
        const z = g[g.z.si_key];
        let max = -Infinity;
        for (let i = 0; i < z.length; i++) if (z[i] > max) max = z[i];
        const zl = r.grids.zero_load[r.grids.zero_load.z.si_key];
        let nz = 0;
        for (let i = 0; i < zl.length; i++) if (zl[i]) nz++;
        const bits = [h("div", { class: "big", dataset: { key: "grid_max", si: String(max) } }, h("span", { class: "big-label" }, "Highest " + g.z.label.toLowerCase()), h("span", { class: "big-value" }, RI.units.fmt(max, "force")))];
        alarms().forEach((al) => {
          let n = 0;
          for (let i = 0; i < z.length; i++) if (z[i] >= al[0]) n++;
          bits.push(h("div", { class: "big" }, h("span", { class: "big-label" }, "Cells at or above " + al[1]), h("span", { class: "big-value" }, n + " of " + z.length)));
        });
        bits.push(h("div", { class: "big" }, h("span", { class: "big-label" }, "Cells with zero load"), h("span", { class: "big-value" }, String(nz))));
        pn.out.appendChild(h("div", { class: "bigs" }, bits));
        pn.out.appendChild(pn.chart.el);
        pn.out.appendChild(R.readings(r) || h("span"));
        pn.chart.set(RI.heatChart(() => pn.result && pn.result.grids[view], { levels: alarms, mark: () => pn.result.grids.zero_load }));
        RI.railbox.sweep(pn, "peak_wheel_rail");
      },
    });
    p.chart = RI.charts.create({ label: "Heatmap of peak force over flat length and speed", file: "flat-sweep", tall: true });
    const g = p.group("Grid");
    // quantity, range, default and choices from the schema (the flat_sweep rows)
    p.field(g, "select", "inputs.shape", { label: "Flat shape", cite: "Eqs 8-9", labels: SHORT_SHAPE_LABELS });
    // a flat is at most as long as the wheel radius: the core checks that cap
    p.field(g, "quantity", "inputs.length_min", { label: "Shortest flat", defLabel: "default", cite: "Fig 4-11", note: "up to the wheel radius", cap: wheel(p) });
    p.field(g, "quantity", "inputs.length_max", { label: "Longest flat", cite: "Fig 4-11", defLabel: "default", note: "up to the wheel radius", cap: wheel(p) });
    p.field(g, "count", "inputs.length_count", { label: "Number of lengths", cite: "grid rows" });
    p.field(g, "quantity", "inputs.speed_min", { label: "Lowest speed", cite: "Figs 4-10/4-11", defLabel: "default" });
    p.field(g, "quantity", "inputs.speed_max", { label: "Highest speed", cite: "Figs 4-10/4-11", defLabel: "default" });
    p.field(g, "count", "inputs.speed_count", { label: "Number of speeds", cite: "grid columns", note: "at most 250,000 cells" });
    const ag = p.group("Alarm levels and view");
    const ext = () => [extras];
    const al = RI.fields.list({ label: "Alarm levels", q: "force", min: 1, max: 1e8, maxLen: 8, def: DEFAULT_ALARMS, cite: "FRA SA 2023-04", note: "drawn as boundaries on the map" }, RI.bind(ext, "alarms"), () => {
      RI.state.save();
      if (p.result) p.o.render(p);
      RI.sections.flat.redrawImpact();
    });
    ag.appendChild(al.el);
    p.adopt(al);
    const view = RI.fields.select(
      {
        label: "Show",
        options: [
          ["peak_wheel_rail", "peak wheel/rail force"],
          ["peak_tie_plate", "peak tie-plate force"],
        ],
        def: "peak_wheel_rail",
      },
      RI.bind(ext, "view"),
      () => {
        RI.state.save();
        if (p.result) p.o.render(p);
      }
    );
    ag.appendChild(view.el);
    p.extraFields = [al, view];
    return p;
  }

  /** Checks the sweep's inputs with a one-cell run, then runs its lengths split over workers. */
  async function runSweep(p, doc, prog) {
    const pre = RI.clone(doc);
    pre.inputs.length_count = 1;
    pre.inputs.speed_count = 1;
    // on a worker, never on the page: a tiny mass or a huge step budget makes even
    // one cell take seconds (throws [{field, message}] naming the user's own fields)
    await RI.calc.run("sweep0", pre);
    // the core lays out the grid and splits it by lengths over the workers (on a worker too)
    const core = RI.units.core();
    const plan = await RI.calc.splitSweep("sweep0", doc, RI.calc.workerCount());
    const nw = plan.docs.length;
    const docs = plan.docs;
    const idx = plan.rows;
    let parts;
    try {
      parts = await RI.calc.parallel(
        docs,
        idx.map((ids) => ids.length),
        prog
      );
    } catch (e) {
      RI.calc.cancelParallel();
      throw e;
    }
    // reassemble: grid z[j * nx + i], j = length index, i = speed index
    const out = parts[0];
    const nx = plan.speeds.length;
    Object.keys(out.grids).forEach((gk) => {
      const g = out.grids[gk];
      g[g.z.si_key] = core.flatSweepMerge(idx, parts.map((part) => part.grids[gk][g.z.si_key]), nx);
      g[g.y.si_key] = plan.lengths;
      g.ny = plan.lengths.length;
    });
    delete out.series.peak_vs_speed; // per worker; the grid holds it all
    out.cells = plan.lengths.length * nx;
    out.workers = nw;
    return out;
  }

  function liftoffPanel() {
    const p = new RI.Panel({
      key: "flat_liftoff",
      title: "Lift-off (zero-load) critical speed",
      cite: "Section 4.3, zero-load table",
      intro: "The lowest speed at which the wheel leaves the rail after the flat, for each flat length.",
      doc: RI.presets.liftoff_loaded,
      runLabel: "Find speeds",
      cancellable: true,
      file: "liftoff",
      exec: (doc, prog) => RI.calc.run("liftoff", doc, prog),
      onCancel: () => RI.calc.cancel("liftoff"),
      render: (pn) => {
        const r = pn.result;
        RI.clear(pn.out);
        const t = R.findTable(r, "liftoff");
        if (t) pn.out.appendChild(R.table(t));
        pn.out.appendChild(pn.chart.el);
        pn.out.appendChild(R.warnings(r) || h("span"));
        pn.out.appendChild(R.readings(r) || h("span"));
        const s = r.series.liftoff;
        pn.chart.set(s && s[s.x.si_key].length ? RI.lineChart(() => pn.result.series.liftoff, { title: "Lift-off critical speed" }) : null);
      },
    });
    p.chart = RI.charts.create({ label: "Lift-off critical speed versus flat length", file: "liftoff" });
    const g = p.group("Flats and speed range");
    p.field(g, "select", "inputs.shape", { label: "Flat shape", cite: "Eqs 8-9", labels: SHORT_SHAPE_LABELS });
    // the lengths' range from the schema; shown by default: length_min to length_max
    // in length_count, as the core lays them out (1, 2, 3 in)
    p.field(g, "list", "inputs.lengths", { label: "Flat lengths", note: "each up to the wheel radius", def: ["1 in", "2 in", "3 in"], cite: "Section 4.3", cap: wheel(p) });
    p.field(g, "quantity", "inputs.speed_min", { label: "Lowest speed scanned", cite: "Section 4.3", defLabel: "default" });
    p.field(g, "quantity", "inputs.speed_max", { label: "Highest speed scanned", cite: "Section 4.3", defLabel: "default" });
    const a = p.group("Advanced", { advanced: true });
    p.field(a, "count", "inputs.scan_count", { label: "Scan points", cite: "then bisection" });
    p.field(a, "quantity", "inputs.tolerance", { label: "Speed tolerance", cite: "bisection", defLabel: "default" });
    return p;
  }

  let imp = null;

  RI.sections = RI.sections || {};
  RI.sections.flat = {
    build() {
      imp = impactPanel();
      const sw = sweepPanel();
      const lo = liftoffPanel();
      const dt = RI.sections.detector.panel();
      const docs = () => [imp.doc, sw.doc, lo.doc, dt.doc];
      const root = RI.$("flat-panels");
      // one vehicle/track setting for all three calculations
      const card = h("article", { class: "panel vehicle-card", id: "panel-flat-vehicle" }, h("header", { class: "panel-head" }, h("h3", null, "Vehicle and track", h("span", { class: "cite" }, "Table 4-2")), h("p", { class: "panel-intro" }, "Used by the impact, the sweep, the lift-off speeds and the detector below.")));
      const box = h("div", { class: "field-grid" });
      card.appendChild(box);
      const v = RI.vehicle.build(
        box,
        docs,
        () => {
          // each panel's capped fields follow the wheel radius (Panel.followCaps)
          imp.changed();
          sw.changed();
          lo.changed();
          dt.changed();
        },
        ["table4_2_flat", "table4_2_flat_empty", "table4_3_as_4dof", "table4_3_amcoach", "table4_3_freight"],
        "table4_2_flat"
      );
      [imp, sw, lo, dt].forEach((pn) => {
        v.fields.forEach((f) => pn.adopt(f));
        const prev = pn.o.onLoad;
        pn.o.onLoad = () => {
          if (prev) prev();
          // a loaded document brings its vehicle: every flat calculation uses it
          const vt = pn.doc.inputs && pn.doc.inputs.vehicle_track;
          [imp, sw, lo, dt].forEach((o) => o !== pn && RI.setPath(o.doc, "inputs.vehicle_track", vt ? RI.clone(vt) : undefined));
          v.refresh();
        };
      });
      const sel = h(
        "select",
        { id: "flat-preset", "aria-label": "Flat preset" },
        h("option", { value: "loaded" }, "Loaded 100-ton car, 2 in rounded flat, 40 mph"),
        h("option", { value: "empty" }, "Empty car, 1 in rounded flat, 55 mph (Fig 4-9)")
      );
      const load = () => {
        const empty = sel.value === "empty";
        imp.load(empty ? RI.presets.flat_1in_empty_55mph : RI.presets.flat_loaded_40mph);
        const sd = RI.clone(RI.presets.flat_sweep);
        sd.inputs.vehicle_track = { preset: empty ? "table4_2_flat_empty" : "table4_2_flat" };
        sw.load(sd);
        lo.load(empty ? RI.presets.liftoff_zero_load_table : RI.presets.liftoff_loaded);
        imp.run();
        RI.state.save();
      };
      root.appendChild(h("div", { class: "preset-bar" }, h("div", { class: "preset-row" }, h("label", { for: "flat-preset" }, "Preset"), sel, h("button", { type: "button", class: "btn primary", onclick: load }, "Load preset"))));
      root.appendChild(card);
      root.appendChild(imp.el);
      root.appendChild(sw.el);
      root.appendChild(lo.el);
      root.appendChild(dt.el);
      RI.state.register("flat", "flat_impact", imp, isFlatImpact);
      RI.state.register("flat", "flat_sweep", sw, (d) => d.kind === "flat_sweep");
      RI.state.register("flat", "flat_liftoff", lo, (d) => d.kind === "liftoff");
      RI.state.register("flat", "flat_detector", dt, (d) => d.kind === "detector");
      RI.state.extra(
        "flat",
        () => RI.clone(extras),
        (x) => {
          if (!x || typeof x !== "object") return;
          if (Array.isArray(x.alarms) && x.alarms.length <= 8 && x.alarms.every((a) => typeof a === "string" || typeof a === "number")) extras.alarms = x.alarms.slice();
          if (x.view === "peak_wheel_rail" || x.view === "peak_tie_plate") extras.view = x.view;
          sw.extraFields.forEach((f) => f.render());
        }
      );
      RI.units.onChange(() => sw.extraFields.forEach((f) => f.render()));
      this.panels = [imp, sw, lo, dt];
    },

    redrawImpact() {
      if (imp && imp.result) imp.chart.set(RI.lineChart(() => imp.result && imp.result.series.forces, { ykeys: ["wheel_rail", "tie_plate"], title: "Flat impact: forces", yLabel: "Force", hlines: alarms }));
    },
  };
})((window.RI = window.RI || {}));

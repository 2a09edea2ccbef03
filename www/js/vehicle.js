// The "vehicle & track parameters" inputs: a Table 4-2 preset and an override of any
// of its rows. Each row shows the preset's value (placeholder and hint); an empty row
// uses it. The preset values come from the core (presetValues), never retyped here.
(function (RI) {
  "use strict";
  const h = RI.h;
  const cache = {};
  let wasm = null;

  const PRESET_LABELS = {
    table4_2_joint: "Rail joint column: loaded 100-ton hopper",
    table4_2_flat: "Flat wheel column: loaded 100-ton car",
    table4_2_flat_empty: "Empty 100-ton car (FST 8,000 lb, §4.3)",
    table4_3_as_4dof: "Amcoach on concrete ties, mapped onto the 4-DOF model",
    table4_3_amcoach: "7-DOF: Amcoach on concrete ties (Table 4-3)",
    table4_3_freight: "7-DOF: 100-ton freight car on concrete ties (§4.4)",
  };

  const MODEL_NAMES = { "4dof": "lumped 4-DOF model", "7dof": "7-DOF model", beam: "beam model" };
  let unusedCache = null;
  /** The rows `model` does not use, [{ key, instead }], from the core (unusedRows). */
  function unusedRows(model) {
    if (!unusedCache) unusedCache = wasm && wasm.unusedRows ? wasm.unusedRows() : {};
    return unusedCache[model];
  }

  /** The model a preset belongs to: the Table 4-3 presets run the 7-DOF model. */
  const modelOf = (preset) => (preset === "table4_3_amcoach" || preset === "table4_3_freight" ? "7dof" : "4dof");

  function values(name) {
    if (!cache[name]) {
      const m = {};
      wasm.presetValues(name).forEach((r) => (m[r.key] = r));
      cache[name] = m;
    }
    return cache[name];
  }

  RI.vehicle = {
    init(w) {
      wasm = w;
    },

    values,

    /**
     * The wheel radius of `doc`'s vehicle, m: its override (inputs.vehicle_track.rwhl) or
     * its preset's row; NaN when neither is readable (then nothing is capped by it).
     */
    wheelRadius(doc) {
      const vt = RI.getPath(doc, "inputs.vehicle_track") || {};
      if (vt.rwhl !== undefined && vt.rwhl !== null && vt.rwhl !== "") return RI.units.docToSi(vt.rwhl, "length");
      try {
        const row = vt.preset && values(vt.preset).rwhl;
        return row ? row.value : NaN;
      } catch (e) {
        return NaN; // an unknown preset: the core names it when the scenario runs
      }
    },

    /**
     * Builds the preset selector and the row overrides into `box`, bound to
     * inputs.vehicle_track of every document docs() returns. Returns the fields.
     */
    build(box, docs, onChange, presets, def) {
      const fields = [];
      const current = () => {
        const v = RI.getPath(docs()[0], "inputs.vehicle_track.preset");
        return presets.indexOf(v) >= 0 ? v : def;
      };
      const derived = h("dl", { class: "derived" });
      let grids = {};
      let modelField = null;
      const byKey = {}; // row key -> its field
      // the model the documents run: the preset's family, or the beam on a Table 4-2 preset
      const model = () => (modelOf(current()) === "7dof" ? "7dof" : RI.getPath(docs()[0], "inputs.model") === "beam" ? "beam" : "4dof");
      const unused = () => (unusedRows(model()) || []).reduce((m, r) => ((m[r.key] = r.instead), m), {});
      /** Overrides of rows the model does not use are dropped (the core refuses them). */
      const dropUnused = () => {
        const u = unused();
        docs().forEach((d) => {
          const vt = RI.getPath(d, "inputs.vehicle_track") || {};
          Object.keys(vt).forEach((k) => {
            if (k in u) delete vt[k];
          });
        });
      };
      const refresh = () => {
        Object.keys(grids).forEach((fam) => (grids[fam].hidden = fam !== modelOf(current())));
        if (modelField) modelField.el.hidden = modelOf(current()) !== "4dof";
        fields.forEach((f) => f.render());
        // rows the chosen model does not use: greyed, not editable, with what it uses instead
        const u = unused();
        Object.keys(byKey).forEach((k) => {
          const f = byKey[k];
          const off = k in u;
          f.input.disabled = off;
          f.el.classList.toggle("unused", off);
          f.el.dataset.unused = off ? "1" : "";
          if (!f.unusedNote) f.el.appendChild((f.unusedNote = h("p", { class: "hint unused-note" })));
          f.unusedNote.hidden = !off;
          f.unusedNote.textContent = off ? "Not used by the " + MODEL_NAMES[model()] + ": " + u[k] + "." : "";
        });
        RI.clear(derived);
        const vals = values(current());
        Object.keys(vals)
          .filter((k) => vals[k].derived)
          .forEach((k) => derived.appendChild(h("div", { class: "value-row" }, h("dt", null, vals[k].label), h("dd", null, RI.units.fmt(vals[k].value, vals[k].quantity)))));
      };
      const cb = (f) => {
        if (f === presetField) {
          // the preset picks the model; overrides of rows the other table lacks are dropped
          const p = current();
          const keep = values(p);
          docs().forEach((d) => {
            // a Table 4-2 preset keeps the chosen lumped or beam model
            const keepBeam = modelOf(p) === "4dof" && RI.getPath(d, "inputs.model") === "beam";
            RI.setPath(d, "inputs.model", keepBeam ? "beam" : modelOf(p));
            const vt = RI.getPath(d, "inputs.vehicle_track") || {};
            Object.keys(vt).forEach((k) => {
              if (k !== "preset" && !keep[k]) delete vt[k];
            });
          });
          dropUnused();
          refresh();
        }
        onChange(f);
      };
      const presetField = RI.fields.select(
        { label: "Vehicle/track preset", cite: "Tables 4-2, 4-3", options: presets.map((p) => [p, PRESET_LABELS[p] || p]), def, note: "a starting point: override any row below" },
        RI.bind(docs, "inputs.vehicle_track.preset"),
        cb
      );
      presetField.el.classList.add("wide");
      box.appendChild(presetField.el);
      fields.push(presetField);
      // Table 4-2 presets: the lumped 4-DOF model or the beam model on the same rows
      modelField = RI.fields.select(
        {
          label: "Impact model",
          cite: "Sections 4.1, 6",
          options: [
            ["4dof", "Lumped 4-DOF (Table 4-1)"],
            ["beam", "Beam on discrete supports (Timoshenko)"],
          ],
          def: "4dof",
          note: "the beam model builds its track from the same Table 4-2 rows (docs/MODEL.md)",
        },
        RI.bind(docs, "inputs.model"),
        (f) => {
          dropUnused();
          refresh();
          onChange(f);
        }
      );
      box.appendChild(modelField.el);
      fields.push(modelField);
      const adv = h("details", { class: "group advanced" }, h("summary", null, "Advanced: vehicle & track parameters (every row of the preset's table)"));
      adv.appendChild(h("p", { class: "hint" }, "Empty rows use the preset's value, shown as a placeholder. Rows the chosen model does not use are greyed and say what it uses instead; WTRF, WSF, WAXLE and WHL enter the lumped models through the static wheel load FST."));
      // one grid per model family; the current preset's family is shown
      grids = {};
      const families = {};
      presets.forEach((p) => {
        const fam = modelOf(p);
        if (!families[fam]) families[fam] = p;
      });
      // rows both tables have are shown once, in a grid that stays visible
      const famRows = {};
      Object.keys(families).forEach((fam) => (famRows[fam] = values(families[fam])));
      const fams = Object.keys(families);
      const shared = (k) => fams.length > 1 && fams.every((fam) => famRows[fam][k] && !famRows[fam][k].derived);
      // each row is declared by its table's object in the schema (vehicle_track_4_2,
      // vehicle_track_4_3: the models' parameter rows); a row both tables have is
      // read through the Table 4-2 one
      const addField = (grid, k, r, table, fam) => {
        const decl = fam === "7dof" ? "vehicle_track_4_3" : "vehicle_track_4_2";
        const f = RI.fields.quantity(
          RI.schema.apply(null, "inputs.vehicle_track." + k, { decl, label: r.label, q: r.quantity, min: r.min, max: r.max, def: () => (values(current())[k] || r).value, cite: table + k.toUpperCase() }),
          RI.bind(docs, "inputs.vehicle_track." + k),
          cb
        );
        grid.appendChild(f.el);
        fields.push(f);
        byKey[k] = f;
      };
      const tableOf = (fam) => (fam === "7dof" ? "Table 4-3 " : "Table 4-2 ");
      if (fams.length > 1) {
        const common = h("div", { class: "field-grid" });
        adv.appendChild(common);
        Object.keys(famRows[fams[0]])
          .filter(shared)
          .forEach((k) => addField(common, k, famRows[fams[0]][k], "Tables 4-2, 4-3 ", "4dof"));
      }
      fams.forEach((fam) => {
        const rows = famRows[fam];
        const grid = h("div", { class: "field-grid" });
        grids[fam] = grid;
        adv.appendChild(grid);
        Object.keys(rows)
          .filter((k) => !rows[k].derived && !shared(k))
          .forEach((k) => addField(grid, k, rows[k], tableOf(fam), fam));
      });
      adv.appendChild(h("p", { class: "sub" }, "Derived rows of the preset (Table 4-2, asterisked; under the static load)"));
      adv.appendChild(derived);
      box.appendChild(adv);
      const all = { fields, refresh };
      RI.units.onChange(refresh);
      refresh();
      return all;
    },
  };
})((window.RI = window.RI || {}));

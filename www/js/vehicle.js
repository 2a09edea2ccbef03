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
  };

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
      const refresh = () => {
        fields.forEach((f) => f.render());
        RI.clear(derived);
        const vals = values(current());
        Object.keys(vals)
          .filter((k) => vals[k].derived)
          .forEach((k) => derived.appendChild(h("div", { class: "value-row" }, h("dt", null, vals[k].label), h("dd", null, RI.units.fmt(vals[k].value, vals[k].quantity)))));
      };
      const cb = (f) => {
        if (f === presetField) refresh();
        onChange(f);
      };
      const presetField = RI.fields.select(
        { label: "Vehicle/track preset", cite: "Table 4-2", options: presets.map((p) => [p, PRESET_LABELS[p] || p]), def, note: "a starting point: override any row below" },
        RI.bind(docs, "inputs.vehicle_track.preset"),
        cb
      );
      presetField.el.classList.add("wide");
      box.appendChild(presetField.el);
      fields.push(presetField);
      const rows = values(def);
      const adv = h("details", { class: "group advanced" }, h("summary", null, "Advanced: vehicle & track parameters (every Table 4-2 row)"));
      const grid = h("div", { class: "field-grid" });
      adv.appendChild(h("p", { class: "hint" }, "Empty rows use the preset's value, shown greyed. Rows WTRF, WSF, WAXLE and WHL are listed by the report but not used by the 4-DOF equations."));
      adv.appendChild(grid);
      Object.keys(rows)
        .filter((k) => !rows[k].derived)
        .forEach((k) => {
          const r = rows[k];
          const f = RI.fields.quantity(
            { label: r.label, q: r.quantity, min: r.min, max: r.max, def: () => values(current())[k].value, cite: "Table 4-2 " + k.toUpperCase() },
            RI.bind(docs, "inputs.vehicle_track." + k),
            cb
          );
          grid.appendChild(f.el);
          fields.push(f);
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

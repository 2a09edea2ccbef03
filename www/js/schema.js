// The core's schema (wasm schema()) as the page's fields read it: each field's quantity,
// range, default and choices come from the declaration of its kind and path; a section
// gives only its label, group, cite and placement (RI.fields applies it).
(function (RI) {
  "use strict";
  const U = RI.units;

  let index = null;
  const near = (a, b) => (typeof a === "number" && typeof b === "number" ? a === b || Math.abs(a - b) <= 1e-12 * Math.max(Math.abs(a), Math.abs(b)) : JSON.stringify(a) === JSON.stringify(b));

  RI.schema = {
    /** Hand-written values in a section that differ from the schema (the schema wins). */
    conflicts: [],

    /** The declaration of `path` ("inputs.solver.rtol") in `kind`, or null. */
    field(kind, path) {
      if (!index) {
        index = {};
        U.core()
          .schema()
          .forEach((k) => {
            index[k.kind] = {};
            k.fields.forEach((f) => (index[k.kind][f.key] = f));
          });
      }
      const m = index[kind];
      const key = String(path).replace(/^inputs\./, "");
      return (m && (m[key] || m[key.replace(/\[\d+\]/g, "")])) || null;
    },

    /**
     * `spec` with the schema's quantity, range, default and choices for kind/path;
     * `spec.decl` names the kind whose declarations an object inside the document is
     * read through (an excitation through "joint_geometry"), its key the path's last part.
     */
    apply(kind, path, spec) {
      if (spec.decl) {
        kind = spec.decl;
        path = String(path).split(".").pop();
      }
      const f = RI.schema.field(kind, path);
      if (!f) return spec;
      const from = {};
      if (f.type === "quantity") {
        from.q = f.quantity;
        from.min = f.range.min;
        from.max = f.range.max;
        // no declared default: the preset's value the section shows (computed by the core)
        if (f.default !== null && f.default !== undefined) from.def = f.default;
      } else if (f.type === "list") {
        Object.assign(from, { q: f.quantity, min: f.range.min, max: f.range.max, maxLen: f.max_len });
        if (f.default && f.default.length) from.def = f.default;
      } else if (f.type === "count") {
        Object.assign(from, { min: f.min, max: f.max, def: f.default });
      } else if (f.type === "choice" || f.type === "flag") {
        from.def = f.default;
      }
      const s = Object.assign({}, spec, { kind, schemaKey: f.key });
      Object.keys(from).forEach((k) => {
        // a list's default may be written with units ("75 kip"): compared in SI
        const page = k === "def" && Array.isArray(spec[k]) ? spec[k].map((x) => U.docToSi(x, from.q, path)) : spec[k];
        const same = Array.isArray(page) && Array.isArray(from[k]) ? page.length === from[k].length && page.every((x, i) => near(x, from[k][i])) : near(page, from[k]);
        if (k in spec && typeof spec[k] !== "function" && !same) RI.schema.conflicts.push({ kind, path, prop: k, page: spec[k], schema: from[k] });
        s[k] = from[k];
      });
      if (f.type === "choice") {
        const labels = Object.assign({}, spec.labels);
        (spec.options || []).forEach((o) => (labels[o[0]] = labels[o[0]] || o[1]));
        if (spec.options && !near(spec.options.map((o) => o[0]), f.choices)) RI.schema.conflicts.push({ kind, path, prop: "choices", page: spec.options.map((o) => o[0]), schema: f.choices });
        s.options = f.choices.map((c) => [c, labels[c] || c]);
      }
      return s;
    },
  };
})((window.RI = window.RI || {}));

// "What this does to the rail": a compact box under a result with a peak (the joint,
// flat and profile sections, and a sweep's worst cell). The core runs the static rail
// analysis of Section 6 (kind "rail_analysis") with that peak on the first wheel, the
// result's own vehicle/track (its static wheel load and its track stiffness under a
// wheel) and the rail, ties, wheels and limit set of the "Rail and ties" section. One
// click opens that section with the same load and track filled in.
//
//   RI.railbox.attach(panel, ["p1", "p2"])       a box fed by a result value (the first
//                                                key is the default; several: a choice)
//   RI.railbox.sweep(panel, "peak_wheel_rail")   a box fed by a sweep's highest cell, and
//                                                a "hatch cells over a limit" choice
//                                                for the panel's heatmap
(function (RI) {
  "use strict";
  const h = RI.h;
  const FOUNDATION = ["track_modulus", "track_stiffness", "pad_stiffness", "tie_stiffness", "ballast_stiffness"];
  const RAILS = { report_140: "the report's 140 lb/yd", user: "user-defined" };
  const choice = {}; // panel key -> chosen result key
  const hatch = {}; // sweep panel key -> chosen limit (row index of the limit table), or -1

  function value(r, key) {
    const v = ((r && r.display && r.display.values) || []).find((x) => x.key === key);
    return v && typeof v.si === "number" && isFinite(v.si) ? v : null;
  }

  function railPanel() {
    const s = RI.sections && RI.sections.rail;
    return s && s.panels ? s.panels[0] : null;
  }

  /** The vehicle/track a time-domain document runs on when it names none (the core's
   * default: the Table 4-2 joint column with a joint, else the flat column). */
  function defaultVehicle(doc) {
    if (!doc || (doc.kind !== "impact" && doc.kind !== "flat_sweep")) return null;
    const ex = (doc.inputs && doc.inputs.excitations) || [];
    return { preset: ex.some((e) => e && e.type === "joint") ? "table4_2_joint" : "table4_2_flat" };
  }

  /**
   * The rail_analysis document for a peak (SI, N) from panel `src`: the Rail and ties
   * section's inputs with the peak on the first wheel, the static load `staticN` (N,
   * or that of the vehicle/track) and the vehicle/track's track when it has one.
   */
  function docFor(src, peakN, staticN) {
    const rp = railPanel();
    const inp = RI.clone((rp && rp.doc.inputs) || {});
    delete inp.dynamic_factor;
    inp.peak_wheel_load = peakN;
    const si = (src.doc && src.doc.inputs) || {};
    const vt = si.vehicle_track || defaultVehicle(src.doc);
    if (vt) {
      inp.vehicle_track = RI.clone(vt);
      if (si.model) inp.model = si.model;
      else delete inp.model;
      FOUNDATION.forEach((k) => delete inp[k]);
    }
    if (typeof staticN === "number") inp.static_wheel_load = staticN;
    else if (vt) delete inp.static_wheel_load;
    inp.points = 11;
    return { version: 1, kind: "rail_analysis", units: RI.units.system, inputs: inp };
  }

  /** Rows of the analysis' limit table as { label, exceeded, pct, reach (N or null) }. */
  function limitRows(r) {
    const t = RI.results.findTable(r, "limits");
    if (!t || !t.meta) return [];
    const col = (k) => t.meta.findIndex((c) => c.key === k);
    const [l, ex, pct, reach] = ["limit", "exceeded", "margin_pct", "peak_at_limit"].map(col);
    return t.si_rows.map((row) => ({ label: row[l], exceeded: row[ex] === "exceeded", pct: row[pct], reach: typeof row[reach] === "number" ? row[reach] : null }));
  }

  /** A value row; `note` (optional) follows the value and wraps below it as a whole. */
  function row(label, text, key, si, note) {
    const dd = note ? h("dd", { class: "with-note" }, h("span", null, text), " ", h("span", null, note)) : h("dd", null, text);
    return h("div", { class: "value-row", dataset: key ? { key, si: String(si) } : null }, h("dt", null, label), dd);
  }

  /** The box for `doc`, or a note saying why there is none. */
  function box(src, doc, title) {
    let r;
    try {
      r = RI.calc.runHere(doc);
    } catch (e) {
      return h("aside", { class: "railbox", dataset: { railbox: src.key } }, h("h4", null, "What this does to the rail"), h("p", { class: "hint" }, "Not analysed: " + RI.errorText(e)));
    }
    const U = RI.units;
    const g = (k) => value(r, k);
    const f = (k) => (g(k) ? U.fmt(g(k).si, g(k).quantity) : "—");
    const seat = g("rail_seat_load");
    const share = g("rail_seat_share");
    const rows = limitRows(r);
    // "label: computed > limit (by excess, +pct %)", without the source (the Rail and ties table has it)
    const over = (r.warnings || []).filter((w) => w.startsWith("limit exceeded: ")).map((w) => w.slice("limit exceeded: ".length).replace(/\s*\[[^\]]*\]$/, ""));
    const preset = doc.inputs.rail && doc.inputs.rail.preset ? doc.inputs.rail.preset : "report_140";
    const rail = RAILS[preset] || preset;
    const how = doc.inputs.vehicle_track ? "track stiffness " + f("track_stiffness") + " of this vehicle/track" : "track modulus " + f("track_modulus") + " (Rail and ties)";
    const el = h(
      "aside",
      { class: "railbox", dataset: { railbox: src.key }, "aria-label": "What this does to the rail" },
      h("h4", null, "What this does to the rail", h("span", { class: "cite" }, "Section 6")),
      title ? h("div", { class: "railbox-pick" }, title) : null,
      h("p", { class: "railbox-load" }, f("peak_wheel_load") + " on the first wheel, " + f("static_wheel_load") + " on the others; " + rail + " rail, " + how + "."),
      h(
        "dl",
        { class: "railbox-values" },
        row("Rail base stress (tension)", f("base_stress"), "base_stress", g("base_stress").si),
        row("Rail head stress", f("head_stress"), "head_stress", g("head_stress").si),
        row("Rail deflection", f("deflection"), "deflection", g("deflection").si),
        row("Most loaded rail seat", f("rail_seat_load"), "rail_seat_load", seat.si, "(" + RI.fmt(100 * share.si, 3) + " % of the peak)"),
        row("Limits exceeded", String(g("limits_exceeded").si) + " of " + rows.length, "limits_exceeded", g("limits_exceeded").si)
      ),
      over.length ? h("ul", { class: "railbox-over" }, over.map((w) => h("li", null, w))) : h("p", { class: "railbox-ok" }, "No limit of the set is exceeded.")
    );
    const open = h("button", { type: "button", class: "btn small railbox-open", onclick: () => openRail(doc, r) }, "Open in Rail and ties with this load");
    el.appendChild(open);
    el.__result = r;
    el.__doc = doc;
    return el;
  }

  /** Shows the Rail and ties section with the box's load and track in its own fields. */
  function openRail(doc, r) {
    const rp = railPanel();
    if (!rp) return;
    const d = RI.clone(rp.doc);
    d.inputs = d.inputs || {};
    delete d.inputs.dynamic_factor;
    d.inputs.peak_wheel_load = doc.inputs.peak_wheel_load;
    d.inputs.static_wheel_load = value(r, "static_wheel_load").si;
    if (doc.inputs.vehicle_track) {
      // the vehicle's track as the track modulus it gives (K = 2u/β), in the section's field
      FOUNDATION.forEach((k) => delete d.inputs[k]);
      d.inputs.track_modulus = value(r, "track_modulus").si;
    }
    rp.load(d);
    RI.main.show("rail");
    rp.run();
    RI.state.save();
    rp.el.scrollIntoView({ block: "start" });
  }

  /** A select over `opts` ([value, label]) remembered in `store[key]`. */
  function picker(label, opts, store, key, onPick) {
    const id = RI.uid("railbox-pick");
    const sel = h("select", { id }, opts.map((o) => h("option", { value: String(o[0]) }, o[1])));
    sel.value = String(store[key] !== undefined ? store[key] : opts[0][0]);
    sel.addEventListener("change", () => {
      store[key] = sel.value;
      onPick();
    });
    return h("span", null, h("label", { for: id }, label + " "), sel);
  }

  /** Puts `el` in the panel's output after `anchor`, else under the headline figures. */
  function place(pn, el, anchor) {
    const old = pn.out.querySelector(".railbox");
    if (old) old.remove();
    const bigs = pn.out.querySelector(".bigs");
    if (anchor && anchor.parentNode === pn.out) anchor.after(el);
    else if (bigs) bigs.after(el);
    else pn.out.prepend(el);
  }

  RI.railbox = {
    docFor,

    attach(pn, keys) {
      const r = pn.result;
      const have = keys.filter((k) => value(r, k));
      if (!have.length) return;
      const k = have.indexOf(choice[pn.key]) >= 0 ? choice[pn.key] : have[0];
      const st = value(r, "static_wheel_load") || value(r, "p0");
      const doc = docFor(pn, value(r, k).si, st ? st.si : undefined);
      const pick = have.length > 1 ? picker("Load:", have.map((x) => [x, value(r, x).label]), choice, pn.key, () => RI.railbox.attach(pn, keys)) : null;
      place(pn, box(pn, doc, pick));
    },

    sweep(pn, gridKey) {
      const r = pn.result;
      const g = r && r.grids && r.grids[gridKey];
      if (!g) return;
      // in a task of its own: the sweep's render stays short (the page's thread is never
      // held for long after a sweep); a newer result in between makes this one moot
      setTimeout(() => pn.result === r && sweepBox(pn, r, g), 0);
    },
  };

  /** The box of a sweep's highest cell in grid `g` of result `r`, and the hatch choice. */
  function sweepBox(pn, r, g) {
    const z = g[g.z.si_key];
    let hi = 0;
    for (let i = 1; i < z.length; i++) if (z[i] > z[hi]) hi = i;
    const nx = g[g.x.si_key].length;
    const U = RI.units;
    const at = g.x.label + " " + U.fmt(g[g.x.si_key][hi % nx], g.x.quantity) + ", " + g.y.label.toLowerCase() + " " + U.fmt(g[g.y.si_key][Math.floor(hi / nx)], g.y.quantity);
    const doc = docFor(pn, z[hi]);
    const el = box(pn, doc, h("span", null, "The highest cell: " + at));
    // under the heatmap, with its hatch choice: the map stays where the figures put it
    place(pn, el, pn.chart && pn.chart.el);
    const res = el.__result;
    if (!res || !pn.chart) return;
    // the heatmap: hatch the cells whose peak reaches a limit of the set
    const rows = limitRows(res);
    const opts = [[-1, "none"]].concat(rows.map((x, i) => [i, x.label + (x.reach === null ? " (not reached)" : " — at " + U.fmt(x.reach, "force"))]));
    const apply = () => {
      const i = Number(hatch[pn.key] === undefined ? -1 : hatch[pn.key]);
      const lim = rows[i];
      // only on this grid: the tie-plate view has other forces than the wheel/rail peak
      const was = pn.chart.exceed;
      pn.chart.exceed = lim && lim.reach !== null ? { si: lim.reach, label: lim.label, grid: g } : null;
      if (was || pn.chart.exceed) pn.chart.set(pn.chart.build); // else the render's own draw is plain
    };
    el.appendChild(h("p", { class: "railbox-hatch" }, picker("Hatch the map's cells that exceed:", opts, hatch, pn.key, apply)));
    apply();
  }
})((window.RI = window.RI || {}));

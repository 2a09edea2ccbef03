// Wheel flat section, "What the detector sees" (kind "detector", Section 5): the site's
// zones along the rail, the distribution of readings against the true peak, the
// capture probability and the passes needed. The flat section adds the panel and shares
// its vehicle/track setting with it.
(function (RI) {
  "use strict";
  const h = RI.h;
  const R = RI.results;

  function panel() {
    let t0 = 0;
    const p = new RI.Panel({
      key: "flat_detector",
      title: "What the detector sees",
      cite: "Section 5",
      intro: "A wayside detector reads the wheel load only inside its circuits' influence zones, so it usually reads less than the true peak. The flat's position on the wheel relative to the site is random: this shows how often one pass captures the highest impact, and how many passes make it likely.",
      doc: RI.presets.detector_edgewood_2in_5pct,
      runLabel: "Run",
      cancellable: true,
      wide: true,
      file: "detector",
      exec: (doc, prog) => {
        t0 = performance.now();
        return RI.calc.run("detector", doc, prog);
      },
      onCancel: () => RI.calc.cancel("detector"),
      doneText: () => "done in " + ((performance.now() - t0) / 1000).toFixed(2) + " s",
      render: (pn) => {
        const r = pn.result;
        RI.clear(pn.out);
        pn.out.appendChild(R.big(r, ["capture_probability_5pct", "passes_needed_5pct", "true_peak", "expected_reading"]));
        pn.out.appendChild(pn.layoutChart.el);
        pn.out.appendChild(pn.histChart.el);
        pn.out.appendChild(pn.phaseChart.el);
        pn.out.appendChild(R.values(r, ["capture_in_passes_5pct", "capture_probability_tol", "capture_in_passes_tol", "passes_needed_tol", "expected_ratio", "lowest_ratio", "geometric_share", "impact_factor", "static_wheel_load", "circumference", "phases", "phase_error"]));
        const sw = R.findTable(r, "capture_vs_speed");
        if (sw && sw.si_rows.length) pn.out.appendChild(R.table(sw));
        pn.out.appendChild(R.warnings(r) || h("span"));
        pn.out.appendChild(R.readings(r) || h("span"));
        pn.layoutChart.set(RI.lineChart(() => pn.result && pn.result.series.layout, { title: "Site layout: zone weights along the rail" }));
        pn.histChart.set(RI.lineChart(() => pn.result && pn.result.series.reading_histogram, { title: "Reading / true peak: probability per bin" }));
        pn.phaseChart.set(RI.lineChart(() => pn.result && pn.result.series.reading_vs_phase, { title: "Site reading versus the flat's position on the wheel", yLabel: "Force" }));
      },
    });
    p.layoutChart = RI.charts.create({ label: "Detector zones along the rail", file: "detector-layout" });
    p.histChart = RI.charts.create({ label: "Histogram of reading over true peak", file: "detector-histogram" });
    p.phaseChart = RI.charts.create({ label: "Site reading versus the flat's phase", file: "detector-phase" });
    // quantity, range, default and choices from the schema (the detector kind; its
    // defect and layout objects through their own rows, detector_defect and detector_layout)
    const defect = { decl: "detector_defect" };
    const site = { decl: "detector_layout" };
    const g = p.group("Flat and speed");
    p.field(g, "quantity", "inputs.speed", { label: "Speed", defLabel: "default", cite: "Section 5" });
    p.field(
      g,
      "select",
      "inputs.defect.shape",
      Object.assign(
        {
          label: "Flat shape",
          cite: "Eqs 8-9",
          labels: { rounded: "rounded (worn), BR depth L²/16R", fresh: "freshly slid (chord)" },
        },
        defect
      )
    );
    p.field(g, "quantity", "inputs.defect.length", Object.assign({ label: "Flat length L", defLabel: "default", cite: "Fig 4-12", note: "up to the wheel radius", cap: () => RI.vehicle.wheelRadius(p.doc) }, defect));
    const s = p.group("Site (Edgewood: 4 circuits in successive cribs)");
    p.field(s, "count", "inputs.layout.circuits", Object.assign({ label: "Circuits", cite: "Section 5" }, site));
    p.field(s, "quantity", "inputs.layout.spacing", Object.assign({ label: "Crib spacing (tie centres)", defLabel: "default", cite: "Section 5" }, site));
    p.field(s, "quantity", "inputs.layout.full_length", Object.assign({ label: "Zone length at full amplitude", defLabel: "default", cite: "Section 5" }, site));
    p.field(s, "quantity", "inputs.layout.skirt", Object.assign({ label: "Skirt at each end", defLabel: "default", cite: "Section 5" }, site));
    const c = p.group("Capture");
    p.field(c, "quantity", "inputs.tolerance", { label: "Capture tolerance", defLabel: "default", note: "a reading within this of the true peak counts (5 % is always shown)" });
    p.field(c, "count", "inputs.passes", { label: "Passes", note: "each pass draws a new position of the flat" });
    const a = p.group("Advanced", { advanced: true });
    p.field(a, "count", "inputs.phases", { label: "Phases sampled", cite: "midpoint rule" });
    p.field(a, "count", "inputs.speed_count", { label: "Speeds in the capture-versus-speed table", note: "from speed_min to speed_max (20-80 mph); 0 for none" });
    return p;
  }

  RI.sections = RI.sections || {};
  RI.sections.detector = { panel };
})((window.RI = window.RI || {}));

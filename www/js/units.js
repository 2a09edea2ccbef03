// The unit system of the page. Every value is kept in SI; this file turns SI into the
// current display unit and typed text into SI, always through the core (unitOf,
// parseInput) so the page and the CLI agree to the last bit.
(function (RI) {
  "use strict";

  const cache = {};
  const listeners = [];
  let wasm = null;

  const units = {
    system: "us",

    init(w) {
      wasm = w;
    },

    /** { unit, factor } of a quantity in a system (factor = SI per display unit). */
    info(q, sys) {
      sys = sys || units.system;
      const k = q + "/" + sys;
      if (!cache[k]) {
        const u = wasm.unitOf(q, sys);
        cache[k] = { unit: u.unit, factor: u.factor, units: u.units };
      }
      return cache[k];
    },

    unit(q) {
      return units.info(q).unit;
    },

    toDisplay(si, q) {
      if (typeof si !== "number" || !isFinite(si)) return NaN;
      return si / units.info(q).factor;
    },

    /** "72.76 kip" */
    fmt(si, q, sig) {
      const v = RI.fmt(units.toDisplay(si, q), sig);
      const u = units.unit(q);
      return u && v !== "—" ? v + " " + u : v;
    },

    /**
     * Typed text to SI: a bare number is in the current display unit, "65 mph" in
     * its own. Throws the core's [{ field, message }] on bad input.
     */
    parse(text, q, field) {
      return wasm.parseInput(String(text), q, units.system, field || "");
    },

    /** A value as stored in a scenario document (SI number, or text with a unit) to SI. */
    docToSi(v, q, field) {
      if (typeof v === "number") return v;
      if (typeof v !== "string") return NaN;
      const t = v.trim();
      // a bare number in a scenario string is SI, as the core reads it
      if (/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(t)) return Number(t);
      try {
        return wasm.parseInput(t, q, "si", field || "");
      } catch (e) {
        return NaN;
      }
    },

    set(sys) {
      if (sys !== "us" && sys !== "si") return;
      if (sys === units.system) return;
      units.system = sys;
      listeners.forEach((fn) => fn(sys));
    },

    onChange(fn) {
      listeners.push(fn);
    },

    /** The quantity a unit string belongs to (for tables printed in report units). */
    quantityOfUnit(u) {
      const k = "q:" + u;
      if (k in cache) return cache[k];
      let found = null;
      if (u) {
        for (const q of CANDIDATES) {
          try {
            wasm.parseInput("1 " + u, q, "us", "");
            found = q;
            break;
          } catch (e) {
            /* not this one */
          }
        }
      }
      cache[k] = found;
      return found;
    },
  };

  const CANDIDATES = ["force", "length", "speed", "time", "stiffness", "damping", "mass", "frequency", "angle", "pressure", "energy", "power"];

  RI.units = units;
})((window.RI = window.RI || {}));

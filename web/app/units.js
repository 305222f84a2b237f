// Units as the page writes them. The library's units use the metric table's
// convention (sim::kMetrics, design::kLoopOutputs, and the facade's controls):
// "[e]", "[y]", "[u]", "[d]" stand for the unit of the error, the output, the
// input and the disturbance, which controls()' "units" gives from the plant
// registry (output 0, input 0, disturbance 0 of the simulated plant). Where
// the plant gives none, the page says "units of y".
import { S } from './state.js';

const SLOT = { e: 'y', y: 'y', u: 'u', d: 'd' };

// The unit of a trace ("y", "u", "d", "ehat"): {unit, text} with text the
// unit or the placeholder ("units of y").
export function traceUnit(key) {
  const u = S.doc && S.doc.info.units && S.doc.info.units[key];
  if (!u) return { unit: '', text: `units of ${key}` };
  return { unit: u.unit, text: u.unit || u.placeholder };
}

// A library unit with its placeholders resolved: "[e] s" -> "rad·s", or
// "(units of e)·s" when the plant gives no unit.
export function resolveUnit(unit) {
  if (!unit) return '';
  return unit
    .split(' ')
    .join('·')
    .replace(/\[(\w)\]/g, (all, k) => {
      if (!(k in SLOT)) return all;
      const u = traceUnit(SLOT[k]);
      return u.unit ? u.unit.split(' ').join('·') : `(units of ${k === 'e' ? 'e' : u.text.replace(/^units of /, '')})`;
    });
}

// " [unit]" after a label, " (units of u)" for a placeholder alone, "" for none.
export function unitSuffix(unit) {
  const u = resolveUnit(unit);
  if (!u) return '';
  return /^\([^()]*\)$/.test(u) ? ` ${u}` : ` [${u}]`;
}

// An axis label: the quantity and its unit ("y₀ [rad]", "u₀ (units of u)").
export function axisLabel(name, key) {
  const u = traceUnit(key);
  return u.unit ? `${name} [${u.unit}]` : `${name} (${u.text})`;
}

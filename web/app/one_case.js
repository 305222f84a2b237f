// One Γ case recomputed: when a request differs from the last good result
// only in one case's Γ entries (the other cases' designs, runs and loops do
// not depend on them), the facade is asked for that case alone and its reply
// replaces the case's part of the result.
import { S } from './state.js';

// The Γ case a path of group gamma belongs to: compensator.Gamma[name] (a
// bare or "quoted" name) or compensator.Gamma[index]; null for another path.
function gammaCaseOf(path) {
  const m = /^compensator\.Gamma\[(?:"((?:[^"\\]|\\.)*)"|([^\]]*))\]/.exec(path);
  if (!m) return null;
  if (m[1] !== undefined) return m[1].replace(/\\(.)/g, '$1');
  return /^\d+$/.test(m[2]) ? S.doc.info.cases[+m[2]] ?? null : m[2];
}

// The one Γ case a request needs to recompute, else null.
export function onlyCase(set, setText) {
  const base = S.result;
  if (!base || !base.complete || base.doc !== S.doc || base.disturbance !== S.disturbance) return null;
  if (JSON.stringify(base.setText) !== JSON.stringify(setText)) return null;
  const a = new Map(base.set), b = new Map(set);
  let only = null;
  for (const p of new Set([...a.keys(), ...b.keys()])) {
    if (a.get(p) === b.get(p)) continue;
    const c = gammaCaseOf(p);
    if (c === null || (only !== null && c !== only)) return null;
    only = c;
  }
  return only;
}

// The full result with one case's parts replaced by a reply of that case alone.
export function mergeCase(full, part, name) {
  const one = (list, key, fallback) => list.map((x) => (x[key] === name ? fallback(x) : x));
  const pick = (list, key, x, extra) => list.find((y) => y[key] === name && (!extra || y[extra] === x[extra]));
  const order = S.doc.info.cases;
  const out = { ...part };
  out.design = { ...part.design, designs: one(full.design.designs, 'name', (x) => pick(part.design.designs, 'name', x)) };
  out.warnings = order.flatMap((c) => (c === name ? part : full).warnings.filter((w) => w.startsWith(c + ': ')));
  out.analysis = { ...part.analysis, cases: one(full.analysis.cases, 'name', (x) => pick(part.analysis.cases, 'name', x)) };
  out.loops = order.flatMap((c) => (c === name ? part : full).loops.filter((l) => l.case === c));
  if (full.metrics) {
    out.metrics = { ...part.metrics, cases: one(full.metrics.cases, 'Gamma', (x) => pick(part.metrics.cases, 'Gamma', x, 'disturbance')) };
    out.traces = one(full.traces, 'Gamma', (x) => pick(part.traces, 'Gamma', x, 'disturbance'));
  }
  return out;
}

// A reply of the requested case alone, complete enough to merge.
export function isPartOf(part, name, full) {
  const names = (r) => (r.design && r.design.designs ? r.design.designs.map((d) => d.name) : []);
  if (names(part).join('\n') !== name) return false;
  if (!part.analysis || !full.analysis || !part.loops || !full.loops) return false;
  return !full.metrics || (part.metrics && part.traces && full.traces);
}

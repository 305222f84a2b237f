// How the results are shown: each Γ case's line style, the pinned result's,
// and the loop kind the #loop-kind select asks for.
import { $ } from './dom.js';
import { S } from './state.js';

const PALETTE = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b', '#e377c2', '#bcbd22'];

// The time plots, the Bode plots and the pole map (index.html's canvases).
export const PLOTS = ['plot-y', 'plot-e', 'plot-u', 'plot-dhat', 'plot-mag', 'plot-phase', 'plot-poles'];

// name -> {color, dash, width, conventional}: the conventional case (named
// so, else the first whose Γ is all zero, else the first) is the dark grey
// dashed reference, wider, and drawn last (on top: where the cases' curves
// coincide, as u and ê nearly do, its dashes show them through); the others
// take the palette.
export function caseStyles(reply) {
  const designs = (reply.design && reply.design.designs) || [];
  const names = designs.map((d) => d.name);
  let conv = names.indexOf('conventional');
  if (conv < 0) conv = designs.findIndex((d) => (d.Gamma || []).every((r) => r.every((x) => x === 0)));
  if (conv < 0) conv = 0;
  const styles = new Map();
  let k = 0;
  names.forEach((n, i) => {
    if (i === conv) styles.set(n, { color: '#444', dash: [7, 5], width: 2.2, conventional: true });
    else styles.set(n, { color: PALETTE[k++ % PALETTE.length], dash: [], width: 1.6 });
  });
  return styles;
}

export const styleOf = (styles, name) => styles.get(name) || { color: '#000', dash: [], width: 1.5 };

// Whether a case is drawn (the legend's toggles: S.hidden).
export const shown = (name) => !S.hidden.has(name);

// Series of the cases in drawing order: the conventional case's last.
export function conventionalLast(list, styles, nameOf) {
  const rank = (x) => (styleOf(styles, nameOf(x)).conventional ? 1 : 0);
  return list.slice().sort((a, b) => rank(a) - rank(b));
}

// A pinned curve: its case's colour, dotted and lighter.
export const PIN_STYLE = (s) => ({ color: s.color, dash: [2, 3], width: 2.2, alpha: 0.55 });

// The loop shown: the one #loop-kind asks for where the reply has it, else the continuous one.
export function loopKind(r) {
  const want = $('loop-kind').value || 'continuous';
  if (!r.loops) return want; // not analysed yet
  return r.loops.some((l) => l.kind === want) ? want : 'continuous';
}

// The analysis of each case by name, and the part of the loop kind shown.
export const analysisOf = (r) => new Map(((r.analysis && r.analysis.cases) || []).map((c) => [c.name, c]));
export const partOf = (a, kind) => a && (kind === 'sampled' ? a.sampled : a.continuous);

// The metric table's columns, from the library's descriptor tables: the
// facade's describe() lists the simulation's metrics (sim::kMetrics: name,
// label, unit, description, of, format) and the loop analysis's outputs
// (design::kLoopOutputs) as "loop_outputs". A column is made from one
// descriptor; the table shows the ones named below, in that order.
//
// A column: {name, head, unit, title, value(row), text(v, row) (HTML), cellTitle(v), diff}
// (head: the label without a bracketed unit; unit: the descriptor's, its
// placeholders resolved by units.js: "[e] s" -> "rad·s", "(units of e)·s")
// where row = {c: the metrics case, a: the analysis case, kind: the loop shown}.
import { fmt } from '../plot.js';
import { esc } from './dom.js';
import { partOf } from './view.js';
import { resolveUnit } from './units.js';

// The metrics shown (of output 0 and input 0), by name.
const SHOWN_METRICS = ['iae', 'peak_abs_e', 'settling_time', 'max_abs_u', 'int_u2', 'saturated_fraction'];

// The loop columns shown, by name: the page's descriptors (value: where the
// reply has it), their unit and description taken from describe()'s
// loop_outputs where the library has the output.
const SHOWN_LOOP = ['slowest_rate', 'spectral_radius', 'gain_margin_dB', 'phase_margin'];
const LOOP_OUTPUTS = [
  { name: 'slowest_rate', label: 'slowest [1/s]', unit: '1/s', format: 'sci', diff: true,
    description: "the design's slowest closed-loop rate: max Re λ, or ln ρ / Ts", value: ({ c }) => c.slowest_rate },
  { name: 'spectral_radius', label: 'ρ', unit: '', format: 'sci', digits: 6,
    description: 'the sampled loop\'s spectral radius', value: ({ a }) => (a && a.sampled ? a.sampled.spectral_radius : null) },
  { name: 'gain_margin_dB', label: 'GM [dB]', unit: 'dB', format: 'sci', of: 'input',
    description: 'the gain margin at plant input 1, loop at a time' },
  { name: 'phase_margin', label: 'PM [deg]', unit: 'deg', format: 'sci', of: 'input',
    description: 'the phase margin at plant input 1, loop at a time' },
];

const OF = { output: 'output 0', input: 'input 0' };
const headTitle = (d) => {
  const what = [resolveUnit(d.unit), OF[d.of]].filter(Boolean).join(', ');
  return `${d.name}: ${d.description}${what ? ` (${what})` : ''}`;
};
// A head's label and unit line: "settle [s]" -> "settle", "s".
const headOf = (d) => d.label.replace(/\s*\[[^\]]*\]$/, '');
const unitOf = (d) => (d.format === 'percent' ? '%' : resolveUnit(d.unit));

// A value as the table writes it, by the descriptor's format.
function formatted(d, v) {
  if (d.format === 'percent') return v === null ? '—' : `${fmt(100 * v, 3)} %`;
  if (d.format === 'flag') return v === null || v === undefined ? '—' : v ? 'yes' : 'no';
  return fmt(v, d.digits || 4);
}

// A column of a simulation metric: evaluate's metrics case holds an array
// per output or per input ("of"), one number for the run.
function metricColumn(d) {
  return {
    name: d.name,
    head: headOf(d),
    get unit() { return unitOf(d); }, // the scenario's units, when drawn
    get title() { return headTitle(d); },
    value: ({ c }) => (d.of === 'run' || !Array.isArray(c[d.name]) ? c[d.name] : c[d.name][0]),
    text(v, { c }) {
      if (d.name === 'settling_time' && c.settled && c.settled[0] === false) {
        const band = c.settle_band ? ` ±${fmt(c.settle_band[0], 3)}` : '';
        return `<span class="muted" title="|e| is outside its settling band${esc(band)} at the end of the run">not settled</span>`;
      }
      const inner = esc(formatted(d, v));
      // The IAE cell: the browser test reads its full-precision value and case.
      if (d.name === 'iae')
        return `<span class="iae" data-iae="${v}" data-case="${esc(c.Gamma)}" data-disturbance="${esc(c.disturbance)}">${inner}</span>`;
      return inner;
    },
    cellTitle: (v) => String(v),
    diff: true,
  };
}

// A column of the loop analysis: the analysed loop of the kind shown (the
// first input's margins for one "of" input), unless the descriptor says where.
function loopColumn(d) {
  const lookup = ({ a, kind }) => {
    const part = partOf(a, kind);
    if (!part) return null;
    if (d.of === 'input') return part.input_margins && part.input_margins[0] ? part.input_margins[0][d.name] : null;
    return part[d.name] ?? null;
  };
  return {
    name: d.name,
    head: headOf(d),
    get unit() { return unitOf(d); }, // the scenario's units, when drawn
    get title() { return headTitle(d); },
    value: d.value || lookup,
    text: (v) => (v === null || v === undefined ? '—' : esc(formatted(d, v))),
    cellTitle: (v) => (v === null || v === undefined ? '' : String(v)),
    diff: !!d.diff,
  };
}

const byName = (list, names) => names.map((n) => list.find((d) => d.name === n)).filter(Boolean);

let columns = byName(LOOP_OUTPUTS, SHOWN_LOOP).map(loopColumn); // until describe() replies

// The columns from a describe() reply (its metrics, and its loop outputs where it has them).
export function setDescriptors(reply) {
  const metrics = reply && reply.ok ? reply.metrics : [];
  // The page's loop columns, with the library's unit and description where it
  // describes the output (design::kLoopOutputs; gain_margin_dB is the page's).
  const library = new Map(((reply && reply.ok && reply.loop_outputs) || []).map((d) => [d.name, d]));
  const loop = LOOP_OUTPUTS.map((d) =>
    library.has(d.name) ? { ...d, unit: library.get(d.name).unit, description: library.get(d.name).description } : d);
  columns = byName(metrics, SHOWN_METRICS).map(metricColumn).concat(byName(loop, SHOWN_LOOP).map(loopColumn));
}

export const tableColumns = () => columns;

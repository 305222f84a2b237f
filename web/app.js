// The web tuner's page, the entry module: loads a scenario, builds sliders
// from the facade's controls(), sends evaluate() to the worker on every
// change and draws what it returns. Nothing here recomputes the library's
// numbers; the page only displays the facade's replies (src/web/facade.hpp).
//
// The modules of app/, one concept each:
//   rpc.js          the worker RPC: call(fn, request, lane), lanes that coalesce
//   state.js        the shared state S (scenario, values, results, pin), timings T
//   dom.js          $, esc, fillSelect, download
//   messages.js     #error, #warning, #notes
//   scale.js        a control's slider scale and number text
//   feasible.js     where a Q, R or Γ entry's accepted values end (the 2×2 PSD bound)
//   units.js        units as the page writes them ("[e] s" -> "rad·s")
//   controls.js     the controls of a controls() reply; reset
//   loading.js      a scenario loaded (shipped or a file)
//   evaluate.js     evaluate() requests and their replies applied
//   one_case.js     one Γ case recomputed and merged into the result
//   view.js         the cases' line styles, the loop kind shown
//   draw.js         everything drawn from the result; the empty frames
//   traces.js       the time plots
//   loops.js        the Bode plot, the poles, the slowest mode
//   columns.js      the metric table's columns, from describe()'s descriptor tables
//   metric_table.js the metric table
//   compare.js      pin / unpin
//   export.js       the TOML and header downloads
//   sweep.js        the sweep overlay, its table read by the facade's read_table()
//
// Stable element ids (the browser test, tests/web/browser.test.mjs, uses them):
//   #scenario-select   the shipped scenarios (scenarios/index.json) and loaded files
//   #file-input        a scenario TOML file (in #drop-zone; a file dropped on the page too)
//   #disturbance-select, #loop-kind (continuous / sampled), #header-case
//   #pole-view         the pole map: "whole" plane, or "slow" (zoom near z = 1 / s = 0)
//   #error, #error-text  every refusal (the page's, the library's: as the CLI
//                      words it; hidden when none), #error-field the fields changed
//   #warning           unstable loop, spectral radius >= 1
//   #legend            a toggle per Γ case (button.key[data-case][aria-pressed])
//   #notes             the design's warnings
//   #metrics           the metric table; each IAE cell has title = the full
//                      precision value and holds <span data-iae="..."
//                      data-case="Γ case" data-disturbance="...">
//   input[type=range][data-path="<path>"]  a control's slider
//   input.num[data-path="<path>"]          its number field (type=text;
//                      applied on change, i.e. Enter or blur)
//   select[data-path="<path>"]             a string setting (the facade's
//                      "choices": discretization, integrator, ...; set_text)
//   #pin, #unpin, #reset, #export-toml, #export-header, #timing
//   #sweep-panel, #sweep-file, #sweep-x, #sweep-y, #sweep-info, #plot-sweep  the sweep overlay
//   body[data-state]   "loading" | "busy" | "idle"; body[data-results] counts
//                      evaluate replies applied (ok or not), body[data-good]
//                      the good ones (the test waits on them)
//   #plot-y, #plot-e, #plot-u, #plot-dhat, #plot-mag, #plot-phase, #plot-poles
//                      each with data-plot: what it drew (plot.js)
//   #table-note        why a column is left out of the metric table
//   window.adrcTuner.result  the last good evaluate reply (read-only);
//   window.adrcTuner.sweep   the sweep overlay's table, as read_table() replied
import { $, fillSelect } from './app/dom.js';
import { ready, call } from './app/rpc.js';
import { S, T } from './app/state.js';
import { showError } from './app/messages.js';
import { resetValues } from './app/controls.js';
import { loadScenario, loadShipped, loadFile, fetchText } from './app/loading.js';
import { evaluate } from './app/evaluate.js';
import { drawAll, drawFrames } from './app/draw.js';
import { setDescriptors } from './app/columns.js';
import { pin, unpin } from './app/compare.js';
import { exportToml, exportHeader } from './app/export.js';
import { loadSweep, drawSweep, sweepTable } from './app/sweep.js';

// The default: the sampled case study, with the plant integrated at h = Ts
// (examples/web_case_study.toml) where the site has it.
const DEFAULT_SCENARIOS = ['examples/web_case_study.toml', 'paper_case_study_sampled.toml'];

function wire() {
  const sel = $('scenario-select');
  sel.addEventListener('change', async () => {
    const v = sel.value;
    const ok = v.startsWith('file:')
      ? await loadScenario(v.slice(5), sel.selectedOptions[0].dataset.text)
      : await loadShipped(v);
    if (ok) S.lastSelect = v;
    else if (ok === false && S.lastSelect !== null) sel.value = S.lastSelect; // the previous scenario stays
  });
  $('file-input').addEventListener('change', (e) => {
    const f = e.target.files[0];
    if (f) loadFile(f).finally(() => (e.target.value = ''));
  });
  document.addEventListener('dragover', (e) => (e.preventDefault(), document.body.classList.add('dragging')));
  document.addEventListener('dragleave', (e) => e.relatedTarget === null && document.body.classList.remove('dragging'));
  document.addEventListener('drop', (e) => {
    e.preventDefault();
    document.body.classList.remove('dragging');
    const f = e.dataTransfer.files[0];
    if (f) loadFile(f);
  });
  $('disturbance-select').addEventListener('change', (e) => {
    S.disturbance = e.target.value;
    evaluate();
  });
  $('loop-kind').addEventListener('change', () => S.result && drawAll());
  $('pole-view').addEventListener('change', () => S.result && drawAll());
  $('pin').addEventListener('click', pin);
  $('unpin').addEventListener('click', unpin);
  $('reset').addEventListener('click', resetValues);
  $('export-toml').addEventListener('click', exportToml);
  $('export-header').addEventListener('click', exportHeader);
  $('error-close').addEventListener('click', () => ($('error').hidden = true));
  $('sweep-file').addEventListener('change', (e) => e.target.files[0] && loadSweep(e.target.files[0]).finally(() => (e.target.value = '')));
  $('sweep-x').addEventListener('change', drawSweep);
  $('sweep-y').addEventListener('change', drawSweep);
  $('sweep-panel').addEventListener('toggle', drawSweep);
  let pending = 0;
  new ResizeObserver(() => {
    cancelAnimationFrame(pending);
    pending = requestAnimationFrame(() => S.result && drawAll());
  }).observe($('results'));
}

async function main() {
  wire();
  drawFrames();
  // The index, the default scenario and the module load together; the
  // worker queues the first requests until its module is ready. describe()
  // goes first: the metric table's columns are known before any result.
  const index = fetch('scenarios/index.json').then((r) => (r.ok ? r.json() : []), () => []);
  const defaultText = fetchText('scenarios/' + DEFAULT_SCENARIOS[0]).catch(() => null);
  call('describe').then((m) => {
    if (!m.reply.ok) showError(m.reply.error, m.reply.stage);
    setDescriptors(m.reply);
    if (S.result) drawAll();
  });
  ready.then(
    (m) => {
      T.ready = performance.now();
      T.module = m.ms;
      document.body.dataset.version = m.version;
      if (!S.result) $('timing').textContent = `module ${m.ms.toFixed(0)} ms`;
    },
    (e) => showError(`the WebAssembly module did not load: ${e.message}`, 'load')
  );
  const names = await index;
  fillSelect($('scenario-select'), names);
  let first = DEFAULT_SCENARIOS[0], text = await defaultText;
  if (!names.includes(first) || text === null) {
    first = DEFAULT_SCENARIOS.find((n) => names.includes(n)) || names[0];
    text = null;
  }
  if (!first) return showError('scenarios/index.json lists no scenario: open a file', 'load');
  $('scenario-select').value = first;
  S.lastSelect = first;
  try {
    await loadScenario(first, text ?? (await fetchText('scenarios/' + first)));
  } catch (e) {
    showError(String(e.message || e), 'load');
  }
}

// Read-only access for tests and the console: the last good evaluate reply,
// the values set, the sweep overlay's table (the read_table reply).
window.adrcTuner = {
  timings: T,
  get result() { return S.result && S.result.reply; },
  get set() { return [...S.set.entries()]; },
  get sweep() { return sweepTable(); },
};

main();

// The web tuner's page: loads a scenario, builds sliders from the facade's
// controls(), sends evaluate() to the worker on every change and draws what it
// returns. Nothing here recomputes the library's numbers; the page only
// displays the facade's replies (src/web/facade.hpp).
//
// Stable element ids (the browser test, tests/web/browser.test.mjs, uses them):
//   #scenario-select   the shipped scenarios (scenarios/index.json) and loaded files
//   #file-input        a scenario TOML file (in #drop-zone; a file dropped on the page too)
//   #disturbance-select, #loop-kind (continuous / sampled), #header-case
//   #error, #error-text  the last error, as the CLI words it (hidden when none)
//   #warning           unstable loop, spectral radius >= 1, refused design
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
//   body[data-state]   "loading" | "busy" | "idle"; body[data-results] counts
//                      evaluate replies applied (ok or not), body[data-good]
//                      the good ones (the test waits on them)
//   #plot-y, #plot-e, #plot-u, #plot-dhat, #plot-mag, #plot-phase, #plot-poles
//   window.adrcTuner.result  the last good evaluate reply (read-only)
import { linePlot, polePlot, scatterPlot, prepare, fmt } from './plot.js';

const $ = (id) => document.getElementById(id);
// The default: the sampled case study, with the plant integrated at h = Ts
// (examples/web_case_study.toml) where the site has it.
const DEFAULT_SCENARIOS = ['examples/web_case_study.toml', 'paper_case_study_sampled.toml'];
const PALETTE = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b', '#e377c2', '#bcbd22'];
const GROUPS = {
  gamma: 'Γ, the entries that act',
  observer: 'Observer',
  lq: 'LQ weights',
  sampling: 'Sampling',
  limits: 'Input limits',
  plant: 'Plant',
  disturbance: 'Disturbance amplitudes',
  reference: 'Reference',
  simulation: 'Simulation',
};

// ---------------------------------------------------------------- worker RPC
// index.html starts the worker before this module loads, keeping its early messages.
let worker = window.adrcWorker, workerError = window.adrcWorkerError;
if (!worker && !workerError)
  try {
    worker = new Worker('worker.js');
  } catch (e) {
    workerError = e;
  }
const early = window.adrcWorkerEarly || [];
let nextId = 1;
const waiting = new Map();
const lanes = new Map(); // lane -> {busy, pending}
let moduleReady = null;
const ready = new Promise((resolve, reject) => (moduleReady = { resolve, reject }));

const onWorkerMessage = (ev) => {
  const m = ev.data;
  if (m.ready) return moduleReady.resolve(m);
  if (m.fatal) return moduleReady.reject(new Error(m.fatal));
  const w = waiting.get(m.id);
  if (!w) return;
  waiting.delete(m.id);
  w(m);
};
if (worker) {
  worker.onmessage = onWorkerMessage;
  worker.onerror = (e) => moduleReady.reject(new Error(e.message || 'the worker failed'));
  for (const data of early.splice(0)) onWorkerMessage({ data });
}
// e.g. the page opened as a file:// URL, where browsers refuse workers
const noWorker = `no Web Worker (${workerError && workerError.message}); serve the site over http, e.g. python3 -m http.server -d build/wasm/web`;
if (!worker) moduleReady.reject(new Error(noWorker));

function send(fn, request) {
  if (!worker) return Promise.resolve({ reply: { ok: false, stage: 'load', error: noWorker } });
  const id = nextId++;
  return new Promise((resolve) => {
    waiting.set(id, resolve);
    worker.postMessage({ id, fn, request });
  });
}

// A call in a lane runs one at a time; while one runs only the newest waits
// (older waiting calls resolve {superseded: true} unsent).
function call(fn, request, lane) {
  if (!lane) return send(fn, request);
  let L = lanes.get(lane);
  if (!L) lanes.set(lane, (L = { busy: false, pending: null }));
  return new Promise((resolve) => {
    const job = { fn, request, resolve };
    if (L.busy) {
      if (L.pending) L.pending.resolve({ superseded: true });
      L.pending = job;
      return;
    }
    const run = (j) => {
      L.busy = true;
      updateBusy();
      send(j.fn, j.request).then((m) => {
        const next = L.pending;
        L.pending = null;
        L.busy = false;
        if (next) run(next);
        j.resolve(m);
        updateBusy();
      });
    };
    run(job);
  });
}

function updateBusy() {
  let busy = false;
  for (const L of lanes.values()) busy = busy || L.busy || !!L.pending;
  document.body.dataset.state = busy ? 'busy' : 'idle';
}

// ---------------------------------------------------------------- state
const T = { start: performance.now() }; // load milestones (ms since navigation)
const S = {
  doc: null, // {source, text, info (controls reply)}
  set: new Map(), // path -> number or "inf"/"-inf": every modified value
  setText: new Map(), // path -> string: every modified choice (set_text)
  disturbance: null,
  result: null, // the last good evaluate: {reply, ms, set, setText, disturbance, doc, complete (with the analysis), key}
  refused: null, // the design stage's message of the latest evaluate, if it failed there
  analysisReply: null, // the latest reply with a design and loop analysis (the warnings)
  pinned: null, // {label, reply}
  results: 0,
  good: 0,
  seq: 0, // evaluate requests made
};
const controlsByPath = new Map(); // path -> {range, num, scale, control}
const choicesByPath = new Map(); // path -> {c, sel, row}: the string settings

// ---------------------------------------------------------------- messages
function showError(message, stage) {
  $('error-text').textContent = message;
  $('error-stage').textContent = stage ? ` (${stage})` : '';
  $('error').hidden = false;
}
function clearError() {
  $('error').hidden = true;
  $('error-text').textContent = '';
}

function updateWarning() {
  const lines = [];
  if (S.refused) lines.push(`Design refused: ${S.refused}`);
  const r = S.analysisReply;
  if (r && r.analysis)
    for (const c of r.analysis.cases) {
      if (c.continuous && c.continuous.stable === false)
        lines.push(`${c.name}: the continuous loop is unstable (slowest rate ${fmt(c.continuous.slowest_rate, 4)} 1/s)`);
      const s = c.sampled;
      if (s && (s.stable === false || (s.spectral_radius !== null && s.spectral_radius >= 1)))
        lines.push(`${c.name}: the sampled loop is unstable (spectral radius ${fmt(s.spectral_radius, 6)} ≥ 1)`);
    }
  if (r && r.analysis_error) lines.push(`Loop analysis failed: ${r.analysis_error}`);
  const w = $('warning');
  w.replaceChildren(...lines.map((l) => Object.assign(document.createElement('div'), { textContent: '⚠ ' + l })));
  w.hidden = lines.length === 0;
  const notes = r && r.warnings ? r.warnings : [];
  $('notes').replaceChildren(...notes.map((l) => Object.assign(document.createElement('div'), { textContent: l })));
  $('notes').hidden = notes.length === 0;
}

// ---------------------------------------------------------------- controls
// The slider's scale around a value: log over a decade each side for a
// nonzero value (by magnitude, sign kept), linear from 0 for a zero Γ entry.
function scaleAround(v, control) {
  const integer = !!control.integer;
  if (!Number.isFinite(v)) return { log: true, sign: v < 0 ? -1 : 1, lo: 1, hi: 1000, integer };
  if (v === 0) {
    if (control.group === 'gamma') return { log: false, lo: 0, hi: 100, integer };
    return { log: false, lo: -1, hi: 1, integer };
  }
  const a = Math.abs(v);
  if (integer && a < 10) return { log: false, lo: v > 0 ? 0 : -10 * a, hi: v > 0 ? 10 * a : 0, integer };
  return { log: true, sign: Math.sign(v), lo: a / 10, hi: a * 10, integer };
}
const STEPS = 1000;
function fromSlider(sc, p) {
  const f = p / STEPS;
  let v;
  if (!sc.log) v = sc.lo + f * (sc.hi - sc.lo);
  else if (sc.sign > 0) v = sc.lo * Math.pow(sc.hi / sc.lo, f);
  else v = -sc.hi * Math.pow(sc.lo / sc.hi, f); // left: most negative
  if (sc.integer) return Math.round(v);
  return Number(v.toPrecision(4));
}
function toSlider(sc, v) {
  if (!Number.isFinite(v)) return v > 0 ? STEPS : 0;
  let f;
  if (!sc.log) f = (v - sc.lo) / (sc.hi - sc.lo);
  else if (v * sc.sign <= 0) f = sc.sign > 0 ? 0 : 1;
  else if (sc.sign > 0) f = Math.log(v / sc.lo) / Math.log(sc.hi / sc.lo);
  else f = Math.log(-v / sc.hi) / Math.log(sc.lo / sc.hi);
  return Math.round(Math.max(0, Math.min(1, f)) * STEPS);
}
function inScale(sc, v) {
  if (!Number.isFinite(v)) return false;
  if (!sc.log) return v >= sc.lo && v <= sc.hi;
  return v * sc.sign > 0 && Math.abs(v) >= sc.lo * (1 - 1e-12) && Math.abs(v) <= sc.hi * (1 + 1e-12);
}

// The label of a path within its group: the leading table names dropped.
function shortLabel(c) {
  if (c.label) return c.label;
  const p = c.path;
  const cut = {
    gamma: 'compensator.Gamma',
    observer: 'observer.',
    lq: 'lq.',
    sampling: 'sampling.',
    limits: 'limits.',
    disturbance: 'simulation.disturbance',
    reference: 'simulation.reference',
    simulation: 'simulation.',
  }[c.group];
  if (p.startsWith('simulation.plant.')) return p.slice(17) + ' (simulated plant)';
  let s = cut && p.startsWith(cut) ? p.slice(cut.length) : p;
  if (c.group === 'gamma') s = s.replace('].value', '] ');
  return s.replace(/^\./, '');
}

function formatValue(v) {
  if (v === 'inf' || v === Infinity) return 'inf';
  if (v === '-inf' || v === -Infinity) return '-inf';
  if (v === null || v === undefined) return '';
  return String(v);
}

function buildControls() {
  const box = $('control-groups');
  box.replaceChildren();
  controlsByPath.clear();
  choicesByPath.clear();
  const byGroup = new Map();
  for (const c of S.doc.info.controls) {
    if (!byGroup.has(c.group)) byGroup.set(c.group, []);
    byGroup.get(c.group).push(c);
  }
  for (const g of Object.keys(GROUPS).concat([...byGroup.keys()].filter((k) => !(k in GROUPS)))) {
    const list = byGroup.get(g);
    if (!list) continue;
    const det = document.createElement('details');
    det.open = g !== 'simulation' && g !== 'reference';
    det.className = 'group';
    det.dataset.group = g;
    const sum = document.createElement('summary');
    sum.textContent = `${GROUPS[g] || g} (${list.length})`;
    det.append(sum);
    for (const c of list) det.append(controlRow(c));
    box.append(det);
  }
  // The string settings (set_text), where the facade offers them.
  const choices = S.doc.info.choices || [];
  if (choices.length) {
    const det = document.createElement('details');
    det.open = true;
    det.className = 'group';
    det.dataset.group = 'choices';
    const sum = document.createElement('summary');
    sum.textContent = `Settings (${choices.length})`;
    det.append(sum, ...choices.map(choiceRow));
    box.append(det);
  }
}

function choiceRow(c) {
  const row = document.createElement('div');
  row.className = 'ctl choice';
  const label = document.createElement('label');
  label.textContent = c.path;
  label.title = c.path;
  const sel = document.createElement('select');
  sel.dataset.path = c.path;
  sel.id = 'choice-' + c.path.replace(/\W/g, '-');
  label.htmlFor = sel.id;
  fillSelect(sel, c.options.includes(c.value) ? c.options : [c.value, ...c.options]);
  sel.value = c.value;
  sel.addEventListener('change', () => {
    if (sel.value === c.value) S.setText.delete(c.path);
    else S.setText.set(c.path, sel.value);
    row.classList.toggle('modified', S.setText.has(c.path));
    evaluate();
  });
  choicesByPath.set(c.path, { c, sel, row });
  row.append(label, sel);
  return row;
}

function controlRow(c) {
  const row = document.createElement('div');
  row.className = 'ctl';
  const label = document.createElement('label');
  label.textContent = shortLabel(c);
  label.title = c.path;
  const range = document.createElement('input');
  range.type = 'range';
  range.min = 0;
  range.max = STEPS;
  range.step = 1;
  range.dataset.path = c.path;
  range.title = c.path;
  const num = document.createElement('input');
  num.type = 'text';
  num.inputMode = 'decimal';
  num.className = 'num';
  num.dataset.path = c.path;
  num.title = c.path;
  num.spellcheck = false;
  // The facade spells infinities "inf" / "-inf" (JSON has none).
  const value = c.value === 'inf' ? Infinity : c.value === '-inf' ? -Infinity : c.value === null ? NaN : c.value;
  const entry = { c, range, num, scale: scaleAround(value, c), value };
  controlsByPath.set(c.path, entry);
  label.htmlFor = `num-${controlsByPath.size}`;
  num.id = label.htmlFor;
  num.value = formatValue(c.value);
  range.value = toSlider(entry.scale, value);
  range.addEventListener('input', () => {
    const v = fromSlider(entry.scale, Number(range.value));
    num.value = formatValue(v);
    num.classList.remove('invalid');
    applyValue(entry, v);
  });
  num.addEventListener('change', () => {
    const parsed = parseNumber(num.value);
    if (typeof parsed === 'object') {
      num.classList.add('invalid');
      const why = parsed && parsed.overflow ? 'is beyond the range of a double' : 'is not a number';
      showError(`${c.path}: "${num.value.trim()}" ${why}: a number is expected (e.g. 12.5, -3e-4, inf)`, 'input');
      return; // nothing sent, the previous result stays
    }
    num.classList.remove('invalid');
    const v = parsed;
    const finite = typeof v === 'number' ? v : v === 'inf' ? Infinity : -Infinity;
    if (!inScale(entry.scale, finite) && Number.isFinite(finite)) entry.scale = scaleAround(finite, c);
    range.value = toSlider(entry.scale, finite);
    applyValue(entry, v);
  });
  row.dataset.group = c.group;
  row.append(label, range, num);
  return row;
}

// A typed number, "inf" / "-inf" (the facade's spelling of infinities); null
// for text that is not a number, {overflow: true} for one beyond a double.
function parseNumber(text) {
  const t = text.trim();
  if (/^[+]?(inf|infinity)$/i.test(t)) return 'inf';
  if (/^-(inf|infinity)$/i.test(t)) return '-inf';
  if (t === '' || !/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(t)) return null;
  const v = Number(t);
  return Number.isFinite(v) ? v : { overflow: true };
}

function applyValue(entry, v) {
  if (v === entry.value) S.set.delete(entry.c.path);
  else S.set.set(entry.c.path, v);
  markModified(entry);
  evaluate();
}
function markModified(entry) {
  entry.range.parentElement.classList.toggle('modified', S.set.has(entry.c.path));
}

// ---------------------------------------------------------------- loading
// Loads a scenario: true, false if it is refused (the previous one stays), or
// null if a newer load superseded it.
async function loadScenario(source, text) {
  const m = await call('controls', { text, source }, 'load');
  T.controls = T.controls || performance.now();
  if (m.superseded) return null; // a newer load runs
  if (!m.reply.ok) {
    showError(m.reply.error, m.reply.stage);
    return false;
  }
  clearError();
  const info = m.reply;
  S.doc = { source, text, info };
  S.set.clear();
  S.setText.clear();
  S.refused = null;
  S.analysisReply = null;
  $('scenario-name').textContent = info.name;
  $('scenario-description').textContent = info.description || '';
  buildControls();
  fillSelect($('disturbance-select'), info.disturbances);
  $('disturbance-select').disabled = info.disturbances.length === 0;
  S.disturbance = info.disturbances.length ? info.disturbances[0] : null;
  fillSelect($('header-case'), info.cases);
  const conv = info.cases.indexOf('conventional');
  $('header-case').value = info.cases[info.cases.length > 1 && conv === 0 ? 1 : 0];
  fillSelect($('loop-kind'), info.sampled ? ['sampled', 'continuous'] : ['continuous']);
  // First the run alone (the table and the traces sooner), then everything.
  const quick = evaluate({ quick: true });
  const all = evaluate();
  await Promise.all([quick, all]);
  return true;
}

function fillSelect(sel, names) {
  sel.replaceChildren(...names.map((n) => new Option(n, n)));
}

async function fetchText(url) {
  const r = await fetch(url);
  if (!r.ok) throw new Error(`${url}: HTTP ${r.status}`);
  return r.text();
}

async function loadShipped(name) {
  try {
    return await loadScenario(name, await fetchText('scenarios/' + name));
  } catch (e) {
    showError(String(e.message || e), 'load');
    return false;
  }
}

async function loadFile(file) {
  const text = await file.text();
  const ok = await loadScenario(file.name, text);
  const sel = $('scenario-select');
  if (ok) {
    const value = 'file:' + file.name;
    let opt = [...sel.options].find((o) => o.value === value);
    if (!opt) sel.append((opt = new Option('file: ' + file.name, value)));
    opt.dataset.text = text;
    sel.value = value;
    lastSelect = value;
  }
}
let lastSelect = null;

// ---------------------------------------------------------------- evaluation
// The Γ case a path of group gamma belongs to: compensator.Gamma[name] (a
// bare or "quoted" name) or compensator.Gamma[index]; null for another path.
function gammaCaseOf(path) {
  const m = /^compensator\.Gamma\[(?:"((?:[^"\\]|\\.)*)"|([^\]]*))\]/.exec(path);
  if (!m) return null;
  if (m[1] !== undefined) return m[1].replace(/\\(.)/g, '$1');
  return /^\d+$/.test(m[2]) ? S.doc.info.cases[+m[2]] ?? null : m[2];
}

// The one Γ case a request needs to recompute: when the values differ from
// those of the last good result only in that case's Γ entries (the other
// cases' designs, runs and loops do not depend on them), else null.
function onlyCase(set, setText) {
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
function mergeCase(full, part, name) {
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
function isPartOf(part, name, full) {
  const names = (r) => (r.design && r.design.designs ? r.design.designs.map((d) => d.name) : []);
  if (names(part).join('\n') !== name) return false;
  if (!part.analysis || !full.analysis || !part.loops || !full.loops) return false;
  return !full.metrics || (part.metrics && part.traces && full.traces);
}

// Trace rows to ask for: two per pixel of a time plot is all a line can show
// (the metrics are the run's own, on every step, whatever the rows).
function tracePoints() {
  return Math.max(400, Math.min(1500, 2 * Math.round($('plot-y').clientWidth || 750)));
}

function evaluate(opts = {}) {
  const doc = S.doc;
  if (!doc) return Promise.resolve();
  const set = [...S.set.entries()];
  const setText = [...S.setText.entries()];
  const disturbance = S.disturbance;
  const req = { text: doc.text, source: doc.source, set, points: tracePoints() };
  if (setText.length) req.set_text = setText;
  if (disturbance) req.disturbance = disturbance;
  const only = opts.full || opts.quick ? null : onlyCase(set, setText);
  if (only !== null) req.cases = [only];
  if (opts.quick) req.analyze = false;
  const complete = !opts.quick;
  const seq = ++S.seq;
  return call('evaluate', req, 'evaluate').then((m) => {
    if (m.superseded || doc !== S.doc) return;
    let reply = m.reply;
    if (reply.ok && only !== null && reply.design.designs.length !== S.doc.info.cases.length) {
      // One case recomputed: merged into the last good result if that still
      // differs from this request only in the case's Γ (else all again).
      if (onlyCase(set, setText) !== only || !isPartOf(reply, only, S.result.reply)) return evaluate({ full: true });
      reply = mergeCase(S.result.reply, reply, only);
    }
    S.results++;
    if (reply.ok) {
      clearError();
      S.refused = null;
      const key = JSON.stringify([set, setText, disturbance]);
      // A pin of the quick reply of these values becomes their complete one.
      if (complete && S.pinned && S.result && !S.result.complete && S.pinned.reply === S.result.reply && S.result.key === key)
        S.pinned.reply = reply;
      S.result = { reply, ms: m.ms, set, setText, disturbance, doc, complete, key };
      S.analysisReply = reply;
      S.good++;
      const t0 = performance.now();
      drawAll();
      const drawMs = performance.now() - t0;
      T.firstResult = T.firstResult || performance.now();
      T.firstLibrary = T.firstLibrary || m.ms;
      if (complete) T.firstComplete = T.firstComplete || performance.now();
      $('timing').textContent = `library ${m.ms.toFixed(0)} ms · draw ${drawMs.toFixed(0)} ms`;
      $('timing').title = `The last evaluation: ${m.ms.toFixed(1)} ms in the worker (the library; ` +
        `${only !== null ? `the one Γ case ${only}` : 'every Γ case'}), ${drawMs.toFixed(1)} ms to draw`;
      $('timing').dataset.ms = m.ms.toFixed(1);
      $('timing').dataset.drawMs = drawMs.toFixed(1);
      $('timing').dataset.cases = only !== null ? 1 : S.doc.info.cases.length;
    } else if (reply.stage === 'design') {
      clearError();
      S.refused = reply.error; // the last good plots stay
      S.analysisReply = null;
    } else {
      showError(reply.error, reply.stage);
      if (reply.stage === 'simulation' && seq === S.seq) {
        // The run diverged: the loop analysis alone says why (the warnings).
        S.refused = null;
        S.analysisReply = null;
        call('evaluate', { ...req, simulate: false }, 'evaluate').then((a) => {
          if (a.superseded || seq !== S.seq || !a.reply.ok) return;
          S.analysisReply = a.reply;
          updateWarning();
        });
      }
    }
    updateWarning();
    document.body.dataset.results = S.results;
    document.body.dataset.good = S.good;
  });
}

// ---------------------------------------------------------------- drawing
function caseStyles(reply) {
  // The conventional case (named so, else the first whose Γ is all zero, else
  // the first) is the grey dashed reference; the others take the palette.
  const designs = (reply.design && reply.design.designs) || [];
  const names = designs.map((d) => d.name);
  let conv = names.indexOf('conventional');
  if (conv < 0) conv = designs.findIndex((d) => (d.Gamma || []).every((r) => r.every((x) => x === 0)));
  if (conv < 0) conv = 0;
  const styles = new Map();
  let k = 0;
  names.forEach((n, i) => {
    if (i === conv) styles.set(n, { color: '#777', dash: [6, 4], width: 1.6, conventional: true });
    else styles.set(n, { color: PALETTE[k++ % PALETTE.length], dash: [], width: 1.6 });
  });
  return styles;
}
const styleOf = (styles, name) => styles.get(name) || { color: '#000', dash: [], width: 1.5 };
const PIN_STYLE = (s) => ({ color: s.color, dash: [2, 3], width: 2.2, alpha: 0.55 });

const PLOTS = ['plot-y', 'plot-e', 'plot-u', 'plot-dhat', 'plot-mag', 'plot-phase', 'plot-poles'];

function drawAll() {
  const r = S.result.reply;
  prepare(PLOTS.map($).concat(sweep && $('sweep-panel').open ? [$('plot-sweep')] : []));
  const styles = caseStyles(r);
  drawLegend(styles);
  drawTraces(r, styles);
  drawLoops(r, styles);
  drawMetrics(r, styles);
  drawSweep();
}

function drawLegend(styles) {
  const items = [];
  for (const [name, s] of styles) {
    const el = document.createElement('span');
    el.className = 'key';
    el.innerHTML = `<svg width="26" height="10"><line x1="1" y1="5" x2="25" y2="5" stroke="${s.color}" stroke-width="2" stroke-dasharray="${s.dash.join(' ')}"/></svg>`;
    el.append(document.createTextNode(name + (s.conventional && name !== 'conventional' ? ' (conventional)' : '')));
    items.push(el);
  }
  if (S.pinned) {
    const el = document.createElement('span');
    el.className = 'key pinned';
    el.innerHTML = `<svg width="26" height="10"><line x1="1" y1="5" x2="25" y2="5" stroke="#555" stroke-width="2" stroke-dasharray="2 3" opacity="0.6"/></svg>`;
    el.append(document.createTextNode('pinned (dotted, ○)'));
    el.title = S.pinned.label;
    items.push(el);
  }
  $('legend').replaceChildren(...items);
}

function traceSeries(reply, styles, key, pinned) {
  const out = [];
  for (const tr of reply.traces || []) {
    if (S.disturbance && tr.disturbance !== S.disturbance) continue;
    if (!tr[key] || !tr[key].length) continue;
    const s = styleOf(styles, tr.Gamma);
    out.push({ x: tr.t, y: tr[key], ...(pinned ? PIN_STYLE(s) : s), label: tr.Gamma });
  }
  return out;
}

const sub = (k) => String(k).replace(/\d/g, (d) => '₀₁₂₃₄₅₆₇₈₉'[d]);

function drawTraces(r, styles) {
  const n = r.design && r.design.model ? r.design.model.A.length : 0; // the plant's states
  const plots = [
    ['plot-y', 'y', 'output y₀(t)'],
    ['plot-e', 'e', 'error e₀ = y₀ − v₀'],
    ['plot-u', 'u', 'input u₀(t)'],
    ['plot-dhat', 'dhat', `disturbance estimate ê${sub(n + 1)} (the ESO's state n+1)`],
  ];
  for (const [id, key, title] of plots) {
    const series = [];
    if (S.pinned) series.push(...traceSeries(S.pinned.reply, caseStyles(S.pinned.reply), key, true));
    // the conventional case first, so the others draw over it
    const cur = traceSeries(r, styles, key, false);
    cur.sort((a, b) => (styleOf(styles, b.label).conventional ? 1 : 0) - (styleOf(styles, a.label).conventional ? 1 : 0));
    series.push(...cur);
    linePlot($(id), { series, title, xlabel: 't [s]', ylabel: '' });
  }
}

const col = (loop, ch, what) => {
  const c = loop.columns;
  if (what === 'mag') return c['|L| [1]'] || c[`|l_${ch + 1}| [1]`];
  return c['phase L [deg]'] || c[`phase l_${ch + 1} [deg]`];
};
const db = (a) => (a || []).map((v) => (v > 0 ? 20 * Math.log10(v) : null));

function loopKind(r) {
  const want = $('loop-kind').value || 'continuous';
  if (!r.loops) return want; // not analysed yet
  return r.loops.some((l) => l.kind === want) ? want : 'continuous';
}

// Interpolated (log-frequency) value of a curve at w, to place the PM mark on the curve.
function at(ws, ys, w) {
  for (let i = 1; i < ws.length; ++i)
    if (ws[i - 1] <= w && w <= ws[i] && ys[i - 1] !== null && ys[i] !== null) {
      const f = Math.log(w / ws[i - 1]) / Math.log(ws[i] / ws[i - 1]);
      return ys[i - 1] + f * (ys[i] - ys[i - 1]);
    }
  return null;
}

function drawLoops(r, styles) {
  const kind = loopKind(r);
  const ch = 0; // the loop broken at input 1
  const analysis = new Map(((r.analysis && r.analysis.cases) || []).map((c) => [c.name, c]));
  const magS = [], phS = [], magMarks = [], phMarks = [];
  const addLoops = (reply, sty, pinned) => {
    for (const loop of reply.loops || []) {
      if (loop.kind !== kind) continue;
      const s = styleOf(sty, loop.case);
      const st = pinned ? PIN_STYLE(s) : s;
      const w = loop.columns['w [rad/s]'];
      magS.push({ x: w, y: db(col(loop, ch, 'mag')), ...st });
      phS.push({ x: w, y: col(loop, ch, 'phase'), ...st });
      if (pinned) continue;
      const a = analysis.get(loop.case);
      const part = a && (kind === 'sampled' ? a.sampled : a.continuous);
      const m = part && part.input_margins && part.input_margins[ch];
      if (m) {
        if (m.gm_frequency > 0 && m.gain_margin_dB !== null)
          magMarks.push({ x: m.gm_frequency, y0: 0, y1: -m.gain_margin_dB, color: s.color });
        const ph = m.pm_frequency > 0 ? at(w, col(loop, ch, 'phase'), m.pm_frequency) : null;
        if (ph !== null && m.phase_margin_deg !== null) {
          const base = -180 + 360 * Math.round((ph - m.phase_margin_deg + 180) / 360);
          phMarks.push({ x: m.pm_frequency, y0: base, y1: base + m.phase_margin_deg, color: s.color });
        }
      }
    }
  };
  if (S.pinned) addLoops(S.pinned.reply, caseStyles(S.pinned.reply), true);
  addLoops(r, styles, false);
  const Ts = r.design && r.design.Ts;
  const hl = [{ y: 0, color: '#888' }];
  const vl = kind === 'sampled' && Ts ? [{ x: Math.PI / Ts, color: '#999', label: 'π/Ts' }] : [];
  const what = (kind === 'sampled' ? `sampled loop (Ts = ${fmt(Ts)} s)` : 'continuous loop') +
    (r.loops ? '' : ' — computing…');
  linePlot($('plot-mag'), {
    series: magS, logx: true, title: `|L| [dB] at the plant input, ${what}; GM marked`, hlines: hl,
    marks: magMarks, yrange: clampRange(magS, -80, 80), vlines: vl,
  });
  linePlot($('plot-phase'), {
    series: phS, logx: true, title: "phase L [deg]; PM marked (values in the table)", xlabel: 'ω [rad/s]',
    marks: phMarks, hlines: [{ y: -180, color: '#888' }, { y: 180, color: '#888' }], vlines: vl,
  });
  drawPoles(r, styles, kind, analysis);
}

// The range of the curves, limited to [lo, hi] (|L| goes to ±∞ at the ends).
function clampRange(series, lo, hi) {
  let a = Infinity, b = -Infinity;
  for (const s of series) for (const v of s.y) if (v !== null && Number.isFinite(v)) { a = Math.min(a, v); b = Math.max(b, v); }
  if (a === Infinity) return undefined;
  a = Math.max(a, lo); b = Math.min(b, hi);
  const pad = (b - a) * 0.05 || 1;
  return [a - pad, b + pad];
}

function polesOf(reply, kind) {
  const out = new Map();
  for (const c of (reply.analysis && reply.analysis.cases) || []) {
    const part = kind === 'sampled' ? c.sampled : c.continuous;
    if (part && part.poles) out.set(c.name, part.poles);
  }
  if (out.size) return out;
  for (const d of (reply.design && reply.design.designs) || [])
    out.set(d.name, (kind === 'sampled' ? d.sampled_closed_loop_poles : d.closed_loop_poles) || []);
  return out;
}

function drawPoles(r, styles, kind, analysis) {
  const sets = [], legend = [];
  if (S.pinned)
    for (const [name, pts] of polesOf(S.pinned.reply, kind)) {
      const s = styleOf(caseStyles(S.pinned.reply), name);
      sets.push({ points: pts, color: s.color, shape: 'o', alpha: 0.55 });
    }
  for (const [name, pts] of polesOf(r, kind)) sets.push({ points: pts, color: styleOf(styles, name).color, shape: 'x' });
  legend.push({ label: 'current', color: '#333', shape: 'x' });
  if (S.pinned) legend.push({ label: 'pinned', color: '#333', shape: 'o', alpha: 0.6 });
  const z = kind === 'sampled';
  polePlot($('plot-poles'), { sets, unitCircle: z, title: `closed-loop poles, ${z ? 'z-plane (unit circle)' : 's-plane'}`, legend });

  // The slowest mode over the cases, as analysed (or designed); per case in the table.
  let slow = null, rho = null;
  for (const d of (r.design && r.design.designs) || []) {
    const a = analysis.get(d.name);
    const part = a && (z ? a.sampled : a.continuous);
    const rate = part ? part.slowest_rate : z ? d.sampled_slowest_rate : d.slowest_rate;
    const sr = part ? part.spectral_radius : d.spectral_radius;
    if (rate !== null && rate !== undefined && (!slow || rate > slow.rate)) slow = { rate, name: d.name };
    if (z && sr !== null && sr !== undefined && (!rho || sr > rho.v)) rho = { v: sr, name: d.name };
  }
  const parts = [];
  if (slow) parts.push(`slowest mode: <b class="${slow.rate >= 0 ? 'bad' : ''}" title="${slow.rate}">${fmt(slow.rate, 4)} 1/s</b> (${esc(slow.name)})`);
  if (rho) parts.push(`largest spectral radius: <b class="${rho.v >= 1 ? 'bad' : ''}" title="${rho.v}">ρ = ${fmt(rho.v, 6)}</b> (${esc(rho.name)})`);
  $('slowest').innerHTML = parts.join(' · ');
}

const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);

// The metric table: one row per Γ case of the disturbance case shown.
const METRICS = [
  ['iae', 'IAE y₀', 0],
  ['peak_abs_e', 'peak |e₀|', 0],
  ['settling_time', 'settling [s]', 0],
  ['max_abs_u', 'max |u₀|', 0],
  ['int_u2', '∫u₀²', 0],
  ['saturated_fraction', 'sat.', null],
  ['slowest_rate', 'slowest [1/s]', null],
];
const SAME = 1e-12; // a relative change below this shows no diff
function metricValue(c, key, i) {
  const v = c[key];
  return i === null ? v : Array.isArray(v) ? v[i] : v;
}

function drawMetrics(r, styles) {
  const table = $('metrics');
  const cases = ((r.metrics && r.metrics.cases) || []).filter((c) => !S.disturbance || c.disturbance === S.disturbance);
  const kind = loopKind(r);
  const analysis = new Map(((r.analysis && r.analysis.cases) || []).map((c) => [c.name, c]));
  const pinCases = S.pinned ? ((S.pinned.reply.metrics && S.pinned.reply.metrics.cases) || []) : [];
  const head = ['Γ case', ...METRICS.map((m) => m[1]), 'ρ', `GM [dB]`, `PM [deg]`];
  let html = `<thead><tr>${head.map((h) => `<th>${h}</th>`).join('')}</tr></thead><tbody>`;
  for (const c of cases) {
    const s = styleOf(styles, c.Gamma);
    const pin = pinCases.find((p) => p.Gamma === c.Gamma && p.disturbance === c.disturbance);
    const a = analysis.get(c.Gamma);
    const unstable = a && ((a.sampled && a.sampled.stable === false) || (a.continuous && a.continuous.stable === false));
    html += `<tr class="${unstable ? 'bad' : ''}"><td class="case"><i style="background:${s.color}"></i>${esc(c.Gamma)}</td>`;
    for (const [key, , i] of METRICS) {
      const v = metricValue(c, key, i);
      let inner = esc(fmt(v, 4));
      if (key === 'settling_time' && c.settled && c.settled[0] === false) inner = '<span class="muted">not settled</span>';
      if (key === 'saturated_fraction') inner = v === null ? '—' : `${fmt(100 * v, 3)} %`;
      if (key === 'iae')
        inner = `<span class="iae" data-iae="${v}" data-case="${esc(c.Gamma)}" data-disturbance="${esc(c.disturbance)}">${inner}</span>`;
      if (pin) inner += diffCell(v, metricValue(pin, key, i));
      html += `<td title="${v}">${inner}</td>`;
    }
    const rho = a && a.sampled ? a.sampled.spectral_radius : null;
    html += `<td title="${rho ?? ''}">${rho === null ? '—' : fmt(rho, 6)}</td>`;
    const part = a && (kind === 'sampled' ? a.sampled : a.continuous);
    const m = part && part.input_margins && part.input_margins[0];
    html += `<td title="${m ? m.gain_margin_dB : ''}">${m ? fmt(m.gain_margin_dB, 4) : '—'}</td>`;
    html += `<td title="${m ? m.phase_margin_deg : ''}">${m ? fmt(m.phase_margin_deg, 4) : '—'}</td></tr>`;
  }
  if (!cases.length) html += `<tr><td colspan="${head.length}">no [simulation] table: no metrics</td></tr>`;
  table.innerHTML = html + '</tbody>';
  table.dataset.rev = S.good;
  $('pin-info').textContent = S.pinned
    ? `Pinned: ${S.pinned.label}. The % after a value is its change from the pinned design's (in its title).`
    : '';
}

function diffCell(v, p) {
  if (p === undefined || p === null || v === null || v === undefined) return '';
  const rel = p !== 0 ? (v - p) / Math.abs(p) : v === 0 ? 0 : null;
  if (rel !== null && Math.abs(rel) < SAME) return '';
  const d = rel === null ? 'Δ' : `${rel >= 0 ? '+' : '−'}${fmt(Math.abs(100 * rel), 3)}%`;
  return `<small class="diff ${rel < 0 ? 'down' : rel > 0 ? 'up' : ''}" title="pinned: ${p}">${d}</small>`;
}

// ---------------------------------------------------------------- compare
function pin() {
  if (!S.result) return;
  const changes = S.result.set.map(([p, v]) => `${p} = ${formatValue(v)}`)
    .concat(S.result.setText.map(([p, v]) => `${p} = "${v}"`));
  S.pinned = {
    reply: S.result.reply,
    label: `${S.doc.info.name}${changes.length ? ' with ' + changes.join(', ') : ' (file values)'}`,
  };
  $('unpin').disabled = false;
  drawAll();
}
function unpin() {
  S.pinned = null;
  $('unpin').disabled = true;
  if (S.result) drawAll();
}

// ---------------------------------------------------------------- export
function download(name, text, type) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  document.body.append(a);
  a.click();
  setTimeout(() => (URL.revokeObjectURL(a.href), a.remove()), 1000);
}
const baseName = (s) => s.split(/[\\/]/).pop();

function exportToml() {
  if (!S.result) return;
  download(baseName(S.doc.source), S.result.reply.resolved, 'application/toml');
}
async function exportHeader() {
  if (!S.doc) return;
  const req = { text: S.doc.text, source: S.doc.source, set: [...S.set.entries()], case: $('header-case').value };
  if (S.setText.size) req.set_text = [...S.setText.entries()];
  const m = await call('emit_header', req);
  if (m.superseded) return;
  if (!m.reply.ok) return showError(m.reply.error, m.reply.stage);
  clearError();
  download(m.reply.file_name, m.reply.header, 'text/x-c');
}

function resetValues() {
  S.set.clear();
  S.setText.clear();
  for (const e of choicesByPath.values()) {
    e.sel.value = e.c.value;
    e.row.classList.remove('modified');
  }
  for (const e of controlsByPath.values()) {
    e.scale = scaleAround(e.value, e.c);
    e.range.value = toSlider(e.scale, e.value);
    e.num.value = formatValue(e.c.value);
    e.num.classList.remove('invalid');
    markModified(e);
  }
  evaluate();
}

// ---------------------------------------------------------------- sweep overlay
let sweep = null; // {columns: [names], rows: [{name: value}]}

function parseCsv(text) {
  const rows = [];
  let row = [], field = '', q = false;
  for (let i = 0; i < text.length; ++i) {
    const ch = text[i];
    if (q) {
      if (ch === '"' && text[i + 1] === '"') (field += '"'), ++i;
      else if (ch === '"') q = false;
      else field += ch;
    } else if (ch === '"') q = true;
    else if (ch === ',') row.push(field), (field = '');
    else if (ch === '\n' || ch === '\r') {
      if (ch === '\r' && text[i + 1] === '\n') ++i;
      row.push(field), rows.push(row), (row = []), (field = '');
    } else field += ch;
  }
  if (field !== '' || row.length) row.push(field), rows.push(row);
  const [head, ...body] = rows.filter((r) => r.length > 1 || r[0] !== '');
  return { columns: head, rows: body.map((r) => Object.fromEntries(head.map((h, j) => [h, r[j]]))) };
}

async function loadSweep(file) {
  const text = await file.text();
  try {
    if (/^\s*\{/.test(text)) {
      const j = JSON.parse(text);
      sweep = { columns: j.columns.map((c) => c.name), rows: j.rows };
    } else sweep = parseCsv(text);
  } catch (e) {
    return showError(`${file.name}: not a sweep table (CSV or JSON of adrc sweep): ${e.message}`, 'sweep');
  }
  const numeric = sweep.columns.filter((c) => sweep.rows.some((r) => Number.isFinite(num(r[c]))));
  fillSelect($('sweep-x'), numeric);
  fillSelect($('sweep-y'), numeric);
  // x: the first axis (the column after "point"), y: the IAE.
  const axis = sweep.columns[1] && sweep.columns[1] !== 'case' && numeric.includes(sweep.columns[1]) ? sweep.columns[1] : null;
  const pick = (names, fallback) => names.find((n) => numeric.includes(n)) || fallback;
  $('sweep-x').value = axis || pick(['max_abs_u', 'int_u2'], numeric[0]);
  $('sweep-y').value = pick(['iae', 'iae[0]'], numeric[1] || numeric[0]);
  $('sweep-info').textContent = `${file.name}: ${sweep.rows.length} rows`;
  drawSweep();
}
const num = (v) => (typeof v === 'number' ? v : v === 'inf' ? Infinity : v === '-inf' ? -Infinity : v === '' || v === null || v === undefined ? NaN : Number(v));

function drawSweep() {
  if (!sweep || !$('sweep-panel').open) return;
  const xc = $('sweep-x').value, yc = $('sweep-y').value;
  const styles = S.result ? caseStyles(S.result.reply) : new Map();
  const byCase = new Map();
  for (const r of sweep.rows) {
    const k = r.case ?? '';
    if (!byCase.has(k)) byCase.set(k, { x: [], y: [] });
    byCase.get(k).x.push(num(r[xc]));
    byCase.get(k).y.push(num(r[yc]));
  }
  const sets = [...byCase].map(([k, v]) => ({ ...v, color: styleOf(styles, k).color, shape: 'o', label: k }));
  const legend = sets.map((s) => ({ label: `sweep ${s.label}`, color: s.color, shape: 'o' }));
  // The current design, where the columns are metrics it has or the paths of
  // its controls (a sweep's axes), for the cases the sweep has.
  if (S.result && S.result.reply.metrics) {
    const value = (c, name) => {
      if (controlsByPath.has(name)) return S.set.has(name) ? S.set.get(name) : controlsByPath.get(name).value;
      const m = /^(.*)\[(\d+)\]$/.exec(name);
      const v = m ? c[m[1]] && c[m[1]][+m[2]] : c[name];
      return Array.isArray(v) ? v[0] : v;
    };
    const cur = { x: [], y: [] };
    for (const c of S.result.reply.metrics.cases)
      if ((!S.disturbance || c.disturbance === S.disturbance) && (byCase.has(c.Gamma) || byCase.has('')))
        cur.x.push(num(value(c, xc))), cur.y.push(num(value(c, yc)));
    if (cur.x.some(Number.isFinite) && cur.y.some(Number.isFinite)) {
      sets.push({ ...cur, color: '#000', shape: 'x' });
      legend.push({ label: 'current design', color: '#000', shape: 'x' });
    }
  }
  scatterPlot($('plot-sweep'), { sets, xlabel: xc, ylabel: yc, title: `${yc} against ${xc}`, legend });
}

// ---------------------------------------------------------------- wiring
function wire() {
  const sel = $('scenario-select');
  sel.addEventListener('change', async () => {
    const v = sel.value;
    const ok = v.startsWith('file:')
      ? await loadScenario(v.slice(5), sel.selectedOptions[0].dataset.text)
      : await loadShipped(v);
    if (ok) lastSelect = v;
    else if (ok === false && lastSelect !== null) sel.value = lastSelect; // the previous scenario stays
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
  $('pin').addEventListener('click', pin);
  $('unpin').addEventListener('click', unpin);
  $('reset').addEventListener('click', resetValues);
  $('export-toml').addEventListener('click', exportToml);
  $('export-header').addEventListener('click', exportHeader);
  $('error-close').addEventListener('click', () => ($('error').hidden = true));
  $('sweep-file').addEventListener('change', (e) => e.target.files[0] && loadSweep(e.target.files[0]));
  $('sweep-x').addEventListener('change', drawSweep);
  $('sweep-y').addEventListener('change', drawSweep);
  $('sweep-panel').addEventListener('toggle', drawSweep);
  let pending = 0;
  new ResizeObserver(() => {
    cancelAnimationFrame(pending);
    pending = requestAnimationFrame(() => S.result && drawAll());
  }).observe($('results'));
}

// Empty frames while the first result is computed (this also sets up the
// canvases and fonts off the critical path: the worker is busy meanwhile).
function drawFrames() {
  prepare(PLOTS.map($));
  const titles = { 'plot-y': 'output y₀(t)', 'plot-e': 'error e₀ = y₀ − v₀', 'plot-u': 'input u₀(t)', 'plot-dhat': 'disturbance estimate', 'plot-mag': '|L| [dB]', 'plot-phase': 'phase L [deg]' };
  for (const id of PLOTS.slice(0, 6))
    linePlot($(id), { series: [{ x: [1, 10], y: [0, 0], color: 'transparent' }], title: titles[id] + ' — computing…', logx: id === 'plot-mag' || id === 'plot-phase' });
  polePlot($('plot-poles'), { sets: [], unitCircle: true, title: 'closed-loop poles' });
}

async function main() {
  wire();
  drawFrames();
  // The index, the default scenario and the module load together; the
  // worker queues the first requests until its module is ready.
  const index = fetch('scenarios/index.json').then((r) => (r.ok ? r.json() : []), () => []);
  const defaultText = fetchText('scenarios/' + DEFAULT_SCENARIOS[0]).catch(() => null);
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
  lastSelect = first;
  try {
    await loadScenario(first, text ?? (await fetchText('scenarios/' + first)));
  } catch (e) {
    showError(String(e.message || e), 'load');
  }
}

// Read-only access for tests and the console: the last good evaluate reply.
window.adrcTuner = { timings: T, get result() { return S.result && S.result.reply; }, get set() { return [...S.set.entries()]; } };

main();

// The WebAssembly module against its native twin (issue 15): the same facade
// (src/web/facade.hpp) on the same requests, compiled by em++ with the
// Eigen-only design kernels (design/portable.hpp) and by g++ with SLICOT and
// LAPACK. Every number of every reply is compared: the shipped scenarios, and
// random designs (seeded changes of Gamma, Q, R, the observer and the plant's
// parameters).
//
// The tolerances (relative to the larger magnitude, with an absolute floor of
// 1e-20 for values that are zero in exact arithmetic), each from the measured
// difference and its cause (the worst seen, in brackets):
//   1e-12   the default: the design (gains K, L, F, P, Pi) and the metrics
//           [gains <= 1e-14, metrics 3e-13];
//   1e-9    the loop analysis (margins, crossover frequencies, bandwidth)
//           and its frequency responses [3e-10 for random designs, 3e-13 for
//           the shipped ones]: the loop holds the ESO's integrator, a pole
//           at the origin that rounding puts anywhere within ~1e-9 of it,
//           which moves |L| near DC and the low crossings; the crossings are
//           roots found from eigenvalues of far from normal matrices;
//   1e-11   traces, relative to the trace's largest entry [1.3e-13];
//   1e-10   H-infinity peak values [2.1e-11 random, 2.8e-12 shipped]: two
//           level-set iterations, each to its own stopping rule;
//   1e-8    H2 norms [1.1e-9, a random case study; 1.8e-11 shipped]: a
//           Lyapunov equation of condition ~|l_max/l_min|;
//   1e-4    the loops' frequency responses (the Bode data; see compareLoop);
//   1e-9    slowest_rate of a sampled loop, ln(rho)/Ts [4.9e-11]: the log near
//           rho = 1 multiplies rho's relative error by 1/|ln rho| ~ 500; the
//           spectral radius rho, an eigenvalue's modulus (poles, below) [9e-12];
//   1e-4    the frequency of a peak (Ms, Mt, the disk margin's, ...) [1.5e-5,
//           a broad d -> y peak of a random case study]; the peak's value is
//           checked at 1e-10, its place, the argmax of a flat maximum, only to
//           the relative width over which the peak is flat to eps,
//           or both below 1e-3 rad/s (a peak at DC): an argmax of a smooth
//           peak is fixed only to ~sqrt(eps), so the figure grids, which hold
//           these frequencies, differ there too;
//   poles   1e-9 of |p| where simple [2.4e-10]: the eigenvalues of far from
//           normal matrices (A~ - L C~ after single-output placement is
//           companion-like; the cart-pendulum's six observer poles at -40 ..
//           -65 have condition numbers ~1e5); 10 (1e-13)^(1/k) for a cluster of
//           k within 2% of each other (the observer's triple pole at -400,
//           which the loop splits by 6e-4 [5e-10]; a random triple at -200
//           [1.5e-4]): a perturbation eps ||A|| moves a k-fold eigenvalue by
//           ~(eps ||A||)^(1/k), with ||A|| / |lambda| up to ~1e3 (the
//           observer's gains), and no two eigensolvers agree closer;
//   steady_state_error, relative to the case's peak |e|: the tail of a
//           decaying response [7.3e-7 of its own size, 1e-13 of the peak];
//   overshoot, a fraction of the setpoint's change, relative to 1 [2e-16];
//   disturbance_dc, relative to the d -> y peak: zero in exact
//           arithmetic under integral action [6.5e-18 vs 1.8e-18];
//   text    the design's check messages: their figures at 1e-2 (printed to 3
//           or 4 digits), and residuals below 1e-9 only as residuals.
// examples/dc_motor.toml is compared both as shipped, at 1e-2 (its ideal
// Coulomb friction T_c sign(omega) is discontinuous: the stick-slip switches
// on a different step for a last-bit change, and the trajectories part), and
// with T_c = 0, at the tolerances above.
//
// Run: node --test tests/web/wasm_native.test.mjs
// Env: ADRC_WEB_DIR (default build/wasm/web), ADRC_WEB_EVAL (default
// build/release/src/web/adrc_web_eval).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const webDir = path.resolve(root, process.env.ADRC_WEB_DIR || 'build/wasm/web');
const nativeEval = path.resolve(root, process.env.ADRC_WEB_EVAL || 'build/release/src/web/adrc_web_eval');

async function loadModule() {
  const require = createRequire(import.meta.url);
  const createAdrc = require(path.join(webDir, 'adrc_web.js'));
  return createAdrc({ wasmBinary: fs.readFileSync(path.join(webDir, 'adrc_web.wasm')) });
}

function native(fn, request) {
  return JSON.parse(execFileSync(nativeEval, [fn], { input: JSON.stringify(request), maxBuffer: 1 << 30 }).toString());
}

// The largest |x| of an array of numbers.
function scale(v) {
  return Array.isArray(v) ? v.reduce((m, x) => (typeof x === 'number' ? Math.max(m, Math.abs(x)) : m), 0) : 0;
}

// How many of `all` lie within 2% of |p| of p: the multiplicity of its cluster.
function multiplicity(p, all) {
  const near = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]) <= 2e-2 * Math.max(1, Math.hypot(b[0], b[1]));
  return all.filter((q) => Array.isArray(q) && near(q, p)).length;
}

const PEAK_FREQUENCY = /\.(Ms|Mt|Ms_output|Mt_output|noise_to_u|disturbance_peak)\.frequency$|disk_frequency$/;
const NUMBER = /-?\d+(\.\d+)?(e[-+]?\d+)?/gi;

// The tolerance of a number at `where` (see the table above).
function tolerance(where, loose) {
  if (loose) return 1e-2;
  if (PEAK_FREQUENCY.test(where)) return 1e-4;
  if (/slowest_rate$|spectral_radius$/.test(where)) return 1e-9;
  if (/_h2$/.test(where)) return 1e-8;
  if (/\.(Ms|Mt|Ms_output|Mt_output|noise_to_u|disturbance_peak)\.value$/.test(where)) return 1e-10;
  if (/\.traces\[/.test(where)) return 1e-11;
  if (/\.analysis\./.test(where)) return 1e-9;
  return 1e-12;
}

function number(a, b, where, tol, ref, out) {
  const d = Math.abs(a - b);
  const rel = d / Math.max(Math.abs(a), Math.abs(b), ref, 1e-300);
  if (d <= 1e-20) return;
  if (PEAK_FREQUENCY.test(where) && Math.max(Math.abs(a), Math.abs(b)) < 1e-3) return;  // a peak at DC
  out.worst = Math.max(out.worst, rel);
  if (rel > tol) out.bad.push(`${where}: ${a} vs ${b} (rel ${rel.toExponential(2)} > ${tol})`);
}

// Compares two replies, collecting the mismatches (path: wasm vs native).
function compare(a, b, where, ctx, out) {
  if (typeof a === 'number' && typeof b === 'number') {
    number(a, b, where, ctx.tol ?? tolerance(where, ctx.loose), ctx.ref ?? 0, out);
    return;
  }
  if (Array.isArray(a) && Array.isArray(b)) {
    if (a.length !== b.length) {
      out.bad.push(`${where}: length ${a.length} vs ${b.length}`);
      return;
    }
    const poles = /poles$/.test(where) && b.every((p) => Array.isArray(p) && p.length === 2);
    const ref = a.length > 8 ? Math.max(scale(a), scale(b)) : ctx.ref;  // a trace: relative to its scale
    for (let i = 0; i < a.length; ++i) {
      if (poles) {
        const k = multiplicity(b[i], b);
        const tol = ctx.loose ? 1e-2 : k > 1 ? Math.max(1e-9, 10 * Math.pow(1e-13, 1 / k)) : 1e-9;
        compare(a[i], b[i], `${where}[${i}]`, { ...ctx, tol, ref: Math.hypot(...b[i]) }, out);
      } else {
        compare(a[i], b[i], `${where}[${i}]`, { ...ctx, ref }, out);
      }
    }
    return;
  }
  if (a && b && typeof a === 'object' && typeof b === 'object') {
    const ka = Object.keys(a), kb = Object.keys(b);
    if (ka.join() !== kb.join()) out.bad.push(`${where}: keys ${ka} vs ${kb}`);
    if (/\.loops\[\d+\]$/.test(where)) return compareLoop(a, b, where, ctx, out);
    for (const k of ka) {
      if (!(k in b)) continue;
      let c = ctx;
      if (k === 'steady_state_error' && Array.isArray(b.peak_abs_e))  // the tail, relative to the peak
        c = { ...ctx, tol: ctx.loose ? 1e-2 : 1e-12, ref: scale(b.peak_abs_e) };
      if (k === 'overshoot')  // a fraction of the setpoint change: relative to 1
        c = { ...ctx, ref: 1 };
      if (k === 'disturbance_dc' && b.disturbance_peak)  // zero with integral action
        c = { ...ctx, ref: b.disturbance_peak.value ?? 0 };
      compare(a[k], b[k], `${where}.${k}`, c, out);
    }
    return;
  }
  if (a === b) return;
  if (typeof a === 'string' && typeof b === 'string' && /\.checks\[\d+\]$/.test(where)) {
    // A check's message: the same words, its figures to the printed digits.
    const na = a.match(NUMBER) || [], nb = b.match(NUMBER) || [];
    if (a.replace(NUMBER, '#') === b.replace(NUMBER, '#') && na.length === nb.length) {
      na.forEach((x, i) => {
        const u = Number(x), v = Number(nb[i]);
        if (Math.max(Math.abs(u), Math.abs(v)) < 1e-9) return;  // a residual
        number(u, v, `${where}#${i}`, 1e-2, 0, out);
      });
      return;
    }
  }
  if (typeof a === 'string' && typeof b === 'string' && where.endsWith('.resolved')) {
    // The edited TOML: the same text but for the numbers written, which may be
    // spelled differently (fmt and std::to_chars) and must read back the same.
    if (a.replace(NUMBER, '#') === b.replace(NUMBER, '#')) {
      const na = a.match(NUMBER), nb = b.match(NUMBER);
      if (na.every((x, i) => Number(x) === Number(nb[i]))) return;
    }
  }
  out.bad.push(`${where}: ${JSON.stringify(a)?.slice(0, 200)} vs ${JSON.stringify(b)?.slice(0, 200)}`);
}

// A loop's frequency responses, the Bode data the page draws: row by row at
// 1e-4 of each column's largest entry. The grid is placed from the loop's
// poles (two decades below the slowest, dense clusters around lightly damped
// ones, the marked peaks located to ~sqrt(eps)), so its frequencies move with
// them [1e-4 for a random design's cluster; the margins themselves are
// compared in "analysis" at 1e-9].
function compareLoop(a, b, where, ctx, out) {
  compare(a.case, b.case, `${where}.case`, ctx, out);
  compare(a.kind, b.kind, `${where}.kind`, ctx, out);
  for (const [name, col] of Object.entries(b.columns)) {
    const x = a.columns[name];
    if (!x || x.length !== col.length) {
      out.bad.push(`${where}.${name}: ${x ? x.length : 'no'} rows vs ${col.length}`);
      continue;
    }
    const ref = Math.max(scale(x), scale(col));
    col.forEach((v, i) => {
      if (x[i] !== null || v !== null) number(x[i], v, `${where}.${name}[${i}]`, ctx.loose ? 1e-2 : 1e-4, ref, out);
    });
  }
}

function check(name, wasmReply, nativeReply, loose = false) {
  const out = { worst: 0, bad: [] };
  compare(wasmReply, nativeReply, name, { loose }, out);
  assert.deepEqual(out.bad.slice(0, 20), [], `${name}: ${out.bad.length} mismatches`);
  return out.worst;
}

const shipped = JSON.parse(fs.readFileSync(path.join(webDir, 'scenarios/index.json'), 'utf8'));

// A small deterministic generator (mulberry32), so every run draws the same designs.
function rng(seed) {
  return () => {
    seed |= 0;
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

test('the module and its twin are the same version', async () => {
  const M = await loadModule();
  assert.equal(M.version(), execFileSync(nativeEval, ['version']).toString().trim());
});

test('shipped scenarios: wasm equals native', async (t) => {
  const M = await loadModule();
  let worst = 0;
  for (const file of shipped) {
    const text = fs.readFileSync(path.join(webDir, 'scenarios', file), 'utf8');
    const req = { text, source: file, points: 400 };
    const wc = JSON.parse(M.controls(JSON.stringify(req)));
    if (!wc.ok && /equation plants need muparser/.test(wc.error)) {
      // The module has no muparser; the twin has: the refusal names the table.
      assert.match(wc.error, /\[plant\.equations\]/);
      assert.equal(native('controls', req).ok, true, `${file}: the native twin reads it`);
      continue;
    }
    check(`${file} controls`, wc, native('controls', req));
    const nonsmooth = file === 'examples/dc_motor.toml';
    for (const r of nonsmooth ? [req, { ...req, set: [['plant.parameters.T_c', 0]] }] : [req]) {
      const w = JSON.parse(M.evaluate(JSON.stringify(r)));
      const n = native('evaluate', r);
      assert.equal(w.ok, n.ok, `${file}: ${w.error || n.error}`);
      const d = check(`${file} ${JSON.stringify(r.set || [])} evaluate`, w, n, nonsmooth && !r.set);
      if (!nonsmooth || r.set) worst = Math.max(worst, d);
    }
  }
  t.diagnostic(`worst relative difference ${worst.toExponential(2)}`);
});

test('random designs: wasm equals native', async (t) => {
  const M = await loadModule();
  const next = rng(15);
  // The case study (sampled and continuous), the IWP, and the DC motor
  // without its discontinuous friction. Not the cart-pendulum (compared as
  // shipped): its two outputs and six observer poles at -40 .. -65, of
  // condition ~1e5, move by 1.3e-9 under random changes, and its loop's
  // phase then grazes -180 degrees, a crossing one build finds and the other not.
  const bases = [['examples/web_case_study.toml', []], ['paper_case_study.toml', []], ['embedded_iwp.toml', []],
                 ['examples/setpoint_step.toml', [['plant.parameters.T_c', 0]]]];
  let worst = 0, designs = 0, refused = 0, otherGain = 0, saturated = 0;
  for (let k = 0; k < 30; ++k) {
    const [file, fixed] = bases[k % bases.length];
    const text = fs.readFileSync(path.join(webDir, 'scenarios', file), 'utf8');
    const info = JSON.parse(M.controls(JSON.stringify({ text, source: file })));
    assert.ok(info.ok, `${file}: ${info.error}`);
    // Scale a few controls by 10^U(-1, 1) (a zero becomes U(0, 50)), keeping signs.
    const set = [...fixed];
    for (const c of info.controls) {
      if (set.some(([p]) => p === c.path)) continue;
      if (next() > 0.3 || !['gamma', 'lq', 'observer', 'plant'].includes(c.group)) continue;
      // Diagonal entries and scalars only: Q, R and Gamma stay symmetric and
      // Gamma >= 0 (an off-diagonal entry is refused, as both builds agree).
      const ij = /\[(\d+)\]\[(\d+)\]$/.exec(c.path);
      if (typeof c.value !== 'number' || (ij && ij[1] !== ij[2])) continue;
      const v = c.value === 0 ? 50 * next() : c.value * Math.pow(10, 2 * next() - 1);
      set.push([c.path, v]);
    }
    const req = { text, source: file, set, points: 200, disturbance: info.disturbances[0] };
    const w = JSON.parse(M.evaluate(JSON.stringify(req)));
    const n = native('evaluate', req);
    assert.equal(w.ok, n.ok, `${file} ${JSON.stringify(set)}: ${w.error} / ${n.error}`);
    if (!w.ok) {
      if (process.env.ADRC_WEB_DEBUG) console.log(w.error);
      ++refused;
      assert.equal(w.stage, n.stage);
      continue;
    }
    // Several outputs: the observer gain L of eq. (4) is one of a family that
    // places the same poles (multi-output placement is not unique), and the
    // builds choose between KNV and a second method by verified accuracy, the
    // second being SLICOT's SB01BD natively and an Eigen-only Hessenberg method
    // in the module. Where they chose differently, the poles must agree and
    // nothing downstream of L can.
    const Lw = w.design.L.flat(), Ln = n.design.L.flat();
    if (Lw.some((x, i) => Math.abs(x - Ln[i]) > 1e-8 * Math.max(Math.abs(x), Math.abs(Ln[i]), 1))) {
      assert.ok(n.design.L.length && n.design.L[0].length > 1, `${file}: L differs with one output`);
      const out = { worst: 0, bad: [] };
      compare(w.design.observer_poles, n.design.observer_poles, `${file} observer_poles`, { tol: 1e-9 }, out);
      assert.deepEqual(out.bad, [], `${file} ${JSON.stringify(set)}: another L, other poles`);
      ++otherGain;
      continue;
    }
    // A loop saturated for much of the run is a relay: its switching times
    // move with last-bit differences and the trajectories part (as the DC
    // motor's stick-slip). Its design and analysis are compared; its runs not.
    if (n.metrics && n.metrics.cases.some((c) => c.saturated_fraction > 0.2)) {
      for (const r of [w, n]) delete r.metrics, delete r.traces;
      ++saturated;
    }
    // Nor their Bode data: its grid is placed around the loop's poles, and a
    // random design's near-multiple cluster (a triple at -200) moves by ~1e-4
    // and its grid with it; the margins are compared in "analysis".
    for (const r of [w, n]) delete r.loops;
    ++designs;
    worst = Math.max(worst, check(`${file} ${JSON.stringify(set)}`, w, n));
  }
  t.diagnostic(`${designs} designs compared (${saturated} saturated > 20% of the run: design and analysis only), ${otherGain} with another observer gain placing the same poles, ` +
               `${refused} refused by both; the largest relative difference of any number (peak frequencies and pole clusters included) ${worst.toExponential(2)}`);
  assert.ok(designs >= 15, `only ${designs} of 30 random designs were accepted`);
});

test('bad requests: the same error, with the stage and the CLI wording, from both builds', async () => {
  const M = await loadModule();
  const file = 'paper_case_study_sampled.toml';
  const text = fs.readFileSync(path.join(webDir, 'scenarios', file), 'utf8');
  const cases = [
    ['{not json', 'request', /the request is not JSON/],
    [JSON.stringify([1, 2]), 'request', /not a JSON object/],
    [JSON.stringify({ source: file }), 'request', /no "text" string/],
    [JSON.stringify({ text, source: file, set: [['lq.R[0][0]', 'abc']] }), 'request', /lq\.R\[0\]\[0\] = "abc": expected a number/],
    [JSON.stringify({ text, source: file, set: [['lq.R[9][9]', 1]] }), 'scenario', /unknown path "lq\.R\[9\]\[9\]"/],
    [JSON.stringify({ text, source: file, set: [['lq.R[0][0]', -1]] }), 'design', /R/],
    [JSON.stringify({ text, source: file, set_text: [['sampling.discretization', 'bogus']] }), 'scenario', /discretization/],
    [JSON.stringify({ text: 'name = "x"\n[plant\n', source: 'bad.toml' }), 'scenario', /^bad\.toml: .*line 2/],
    [JSON.stringify({ text, source: file, cases: ['nope'] }), 'request', /no Gamma case "nope"/],
    [JSON.stringify({ text, source: file, set: [['observer.poles[0]', 400], ['observer.poles[1]', 400], ['observer.poles[2]', 400]] }), 'design', /./],
  ];
  for (const [req, stage, message] of cases) {
    const w = JSON.parse(M.evaluate(req));
    const n = JSON.parse(execFileSync(nativeEval, ['evaluate'], { input: req }).toString());
    assert.equal(w.ok, false, req.slice(0, 80));
    assert.deepEqual(w, n, `${req.slice(0, 80)}: the builds differ`);
    assert.equal(w.stage, stage, `${req.slice(0, 80)}: ${w.error}`);
    assert.match(w.error, message);
  }
  // Infinite limits travel as "inf" / "-inf" both ways.
  const inf = { text, source: file, set: [['limits.u_min[0]', '-inf'], ['limits.u_max[0]', 'inf']] };
  const ci = JSON.parse(M.controls(JSON.stringify(inf)));
  assert.deepEqual(ci, JSON.parse(execFileSync(nativeEval, ['controls'], { input: JSON.stringify(inf) }).toString()));
  assert.deepEqual(ci.controls.filter((c) => c.group === 'limits').map((c) => c.value), ['-inf', 'inf']);
  // The header: a continuous design is refused with the emitter's message.
  const continuous = fs.readFileSync(path.join(webDir, 'scenarios', 'paper_case_study.toml'), 'utf8');
  const h = JSON.parse(M.emit_header(JSON.stringify({ text: continuous, source: 'paper_case_study.toml', case: 'diag(1,10)' })));
  assert.equal(h.ok, false);
  assert.match(h.error, /Ts/);
  const ok = JSON.parse(M.emit_header(JSON.stringify({ text, source: file, case: 'diag(1,10)' })));
  const okNative = JSON.parse(execFileSync(nativeEval, ['emit_header'],
    { input: JSON.stringify({ text, source: file, case: 'diag(1,10)' }) }).toString());
  assert.equal(ok.ok, true, ok.error);
  assert.equal(ok.header, okNative.header, 'the same header from both builds');
});

test('describe: the same descriptor tables from both builds, the keys of the metrics evaluate returns', async () => {
  const M = await loadModule();
  const w = JSON.parse(M.describe());
  const n = JSON.parse(execFileSync(nativeEval, ['describe']).toString());
  assert.deepEqual(w, n);
  assert.equal(w.ok, true);
  assert.equal(w.version, M.version());
  assert.ok(w.metrics.length >= 10, `${w.metrics.length} metrics`);
  for (const d of w.metrics) {
    assert.deepEqual(Object.keys(d), ['name', 'label', 'unit', 'description', 'of', 'format'], d.name);
    assert.ok(['output', 'input', 'run'].includes(d.of), `${d.name}: of ${d.of}`);
    assert.ok(['sci', 'seconds', 'percent', 'flag'].includes(d.format), `${d.name}: format ${d.format}`);
  }
  assert.deepEqual(w.metrics.find((d) => d.name === 'iae'),
    { name: 'iae', label: 'IAE', unit: '[e] s', description: 'integral of |e| dt, eq. (19)', of: 'output', format: 'sci' });
  // Every metric is a key of evaluate's metrics cases (which has its keys
  // sorted): an array per output or input, one number (or null) for the run.
  const file = 'paper_case_study_sampled.toml';
  const text = fs.readFileSync(path.join(webDir, 'scenarios', file), 'utf8');
  const r = JSON.parse(M.evaluate(JSON.stringify({ text, source: file, points: 50, analyze: false })));
  assert.equal(r.ok, true, r.error);
  const c = r.metrics.cases[0];
  const names = w.metrics.map((d) => d.name);
  assert.deepEqual(Object.keys(c).filter((k) => names.includes(k)).sort(), [...names].sort());
  for (const d of w.metrics) assert.equal(Array.isArray(c[d.name]), d.of !== 'run', d.name);
});

test('read_table: the studies reader in both builds, the same tables and the same messages', async () => {
  const M = await loadModule();
  const both = (text, source) => {
    const req = { text, source };
    const w = JSON.parse(M.read_table(JSON.stringify(req)));
    const n = native('read_table', req);
    assert.deepEqual(w, n, `${source}: the builds differ`);
    return w;
  };
  // CSV: quoting, missing numbers, infinities, a leading '+', CRLF, text
  // columns (quoted, or a field that is not a whole number: hex, nan).
  const csv = 'point,axis,case,"a,b",iae,note\r\n' +
    '0,0.1,"diag(1,10)",2.2250738585072014e-308,inf,"say ""hi"""\r\n' +
    '1,+2.5e3,conventional,,-inf,0x1\r\n' +
    '\r\n' +
    '2,1.7976931348623157e308,"x\ny",-0.3,1e300,nan\r\n';
  const t = both(csv, 'sweep.csv');
  assert.equal(t.ok, true, t.error);
  assert.deepEqual(t.columns, [
    { name: 'point', kind: 'number' }, { name: 'axis', kind: 'number' }, { name: 'case', kind: 'text' },
    { name: 'a,b', kind: 'number' }, { name: 'iae', kind: 'number' }, { name: 'note', kind: 'text' }]);
  assert.deepEqual(t.rows.map((r) => r.case), ['diag(1,10)', 'conventional', 'x\ny']);
  assert.deepEqual(t.rows.map((r) => r.iae), ['inf', '-inf', 1e300]);
  assert.deepEqual(t.rows.map((r) => r['a,b']), [2.2250738585072014e-308, null, -0.3]);
  assert.deepEqual(t.rows.map((r) => r.axis), [0.1, 2500, 1.7976931348623157e308]);
  assert.deepEqual(t.rows.map((r) => r.note), ['say "hi"', '0x1', 'nan']);
  // JSON (adrc sweep --json): the declared kinds, null and "inf" kept, the meta.
  const json = JSON.stringify({
    meta: { scenario: 'x', axes: ['axis'] },
    columns: [{ name: 'point', kind: 'number' }, { name: 'case', kind: 'text' }, { name: 'iae', kind: 'number' }],
    rows: [{ point: 0, case: '1', iae: 0.5 }, { point: 1, case: 'b', iae: null }, { point: 2, case: 'c', iae: '-inf' }, { point: 3 }],
  });
  const j = both('  \n' + json, 'sweep.json');
  assert.equal(j.ok, true, j.error);
  assert.deepEqual(j.meta, { scenario: 'x', axes: ['axis'] });
  assert.deepEqual(j.rows, [{ point: 0, case: '1', iae: 0.5 }, { point: 1, case: 'b', iae: null },
    { point: 2, case: 'c', iae: '-inf' }, { point: 3, case: '', iae: null }]);
  // The CSV of a table reads back as its JSON (the numbers bit for bit).
  const header = 'point,case,iae\n';
  const fromCsv = both(header + j.rows.map((r) => [r.point, `"${r.case}"`, r.iae ?? ''].join(',')).join('\n'), 'back.csv');
  assert.deepEqual(fromCsv.rows, j.rows);
  assert.deepEqual(fromCsv.columns, j.columns);
  // Refused tables: the reader's message (source, line, what was expected), stage "table".
  const bad = [
    ['', 'empty.csv', /^empty\.csv: empty: expected a header row/],
    ['a,b\n1,2\n3\n', 'short.csv', /^short\.csv:3: 1 fields, expected 2 \(the header's\)$/],
    ['a,b\n1,"2\n', 'open.csv', /^open\.csv:2: a quoted field is not closed$/],
    ['a,b\n1,x"y"\n', 'quote.csv', /^quote\.csv:2: a quote inside an unquoted field$/],
    ['a,a\n1,2\n', 'twice.csv', /^twice\.csv:1: column "a" appears twice$/],
    ['a,,c\n1,2,3\n', 'noname.csv', /^noname\.csv:1: column 2 has no name$/],
    ['{"columns": [', 'broken.json', /^broken\.json: not valid JSON: /],
    ['{"rows": []}', 'nocols.json', /^nocols\.json: expected an object with "columns" \(an array\)$/],
    ['{"columns": [{"name": "x", "kind": "date"}], "rows": []}', 'kind.json', /^kind\.json: columns\[0\]: expected/],
    ['{"columns": [{"name": "x", "kind": "number"}], "rows": [{"x": "abc"}]}', 'cell.json',
      /^cell\.json: rows\[0\]\["x"\]: expected a number, null, "inf" or "-inf", found "abc"$/],
    ['{"columns": [{"name": "x", "kind": "number"}], "rows": [{"y": 1}]}', 'key.json', /^key\.json: rows\[0\]: "y" is not a column$/],
  ];
  for (const [text, source, message] of bad) {
    const r = both(text, source);
    assert.equal(r.ok, false, source);
    assert.equal(r.stage, 'table', `${source}: ${r.error}`);
    assert.match(r.error, message);
  }
  // A request that is not one: the facade's own stage.
  for (const req of ['{not json', JSON.stringify({ source: 'x.csv' })]) {
    const w = JSON.parse(M.read_table(req));
    assert.deepEqual(w, JSON.parse(execFileSync(nativeEval, ['read_table'], { input: req }).toString()));
    assert.equal(w.stage, 'request');
  }
});

// Subnormal numbers (below 2.2e-308) in a table: std::from_chars reads them
// (the twin), and so does the module's stand-in for emscripten's libc++,
// which has none for double (src/scenarscenario/from_chars.hpp, strtod: a finite,
// nonzero result under ERANGE is a subnormal, not out of range).
test('read_table: subnormal numbers read alike in both builds', async () => {
  const M = await loadModule();
  const req = { text: 'x\n1e-320\n5e-324\n', source: 'tiny.csv' };
  const n = native('read_table', req);
  assert.deepEqual(n.rows, [{ x: 1e-320 }, { x: 5e-324 }]);
  assert.deepEqual(JSON.parse(M.read_table(JSON.stringify(req))), n);
});

// The web tuner's performance (issue 15; docs/performance.md): the module's
// size, its start-up, and a slider move (one evaluate request with a changed
// Gamma entry) per scenario, in node's WebAssembly and in the native twin
// adrc_web_eval on the same requests, medians of one run.
//
//   node bench/web_tuner.mjs [--repeat N]
// Env: ADRC_WEB_DIR (build/wasm/web), ADRC_WEB_EVAL (build/release/src/web/adrc_web_eval).
// The browser's own figures (load to interactive, a redraw) are measured by
// tests/web/browser.test.mjs, which prints them.
import { spawnSync } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import zlib from 'node:zlib';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const webDir = path.resolve(root, process.env.ADRC_WEB_DIR || 'build/wasm/web');
const nativeEval = path.resolve(root, process.env.ADRC_WEB_EVAL || 'build/release/src/web/adrc_web_eval');
const repeat = Number(process.argv[process.argv.indexOf('--repeat') + 1]) || 21;
const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];

const wasm = fs.readFileSync(path.join(webDir, 'adrc_web.wasm'));
const js = fs.readFileSync(path.join(webDir, 'adrc_web.js'));
const gz = (b) => zlib.gzipSync(b, { level: 9 }).length;
console.log(`adrc_web.wasm ${(wasm.length / 1e6).toFixed(2)} MB, gzipped ${(gz(wasm) / 1e6).toFixed(3)} MB` +
            ` (goal <= 1 MB); adrc_web.js gzipped ${(gz(js) / 1e3).toFixed(1)} kB`);

const require = createRequire(import.meta.url);
const createAdrc = require(path.join(webDir, 'adrc_web.js'));
const starts = [];
let M;
for (let k = 0; k < 5; ++k) {
  const t0 = performance.now();
  M = await createAdrc({ wasmBinary: wasm });
  starts.push(performance.now() - t0);
}
console.log(`instantiate: median ${median(starts).toFixed(1)} ms of 5`);

// A slider move: the page's request after one Gamma entry changed, one
// disturbance case, traces decimated to the page's 1500 points.
const cases = [
  ['examples/web_case_study.toml', 'compensator.Gamma[diag(1,10)].value[1][1]', 'case study, RK4 at h = Ts (the page default)'],
  ['paper_case_study_sampled.toml', 'compensator.Gamma[diag(1,10)].value[1][1]', 'case study sampled, RK4 at h = Ts/10'],
  ['paper_case_study.toml', 'compensator.Gamma[diag(1,10)].value[1][1]', 'case study continuous, RK4 h = 1e-4'],
  ['paper_iwp.toml', 'compensator.Gamma["[1,20]"].value[0][0]', 'IWP, RK4 h = 1e-4'],
  ['embedded_iwp.toml', null, 'IWP embedded (1 case)'],
];
console.log(`\nslider move, median of ${repeat} (ms):`);
console.log('| scenario | what | wasm (node) | native twin | wasm/native |');
console.log('|---|---|---|---|---|');
for (const [file, gammaPath, what] of cases) {
  const f = path.join(webDir, 'scenarios', file);
  if (!fs.existsSync(f)) continue;
  const text = fs.readFileSync(f, 'utf8');
  const info = JSON.parse(M.controls(JSON.stringify({ text, source: file })));
  const request = (k) => ({
    text, source: file, disturbance: info.disturbances[info.disturbances.length - 1], points: 1500,
    set: gammaPath ? [[gammaPath, 5 + (k % 7)]] : [],
  });
  const times = [];
  for (let k = 0; k < repeat; ++k) {
    const req = JSON.stringify(request(k));
    const t0 = performance.now();
    const r = JSON.parse(M.evaluate(req));
    times.push(performance.now() - t0);
    if (!r.ok) throw new Error(`${file}: ${r.error}`);
  }
  let native = NaN;
  if (fs.existsSync(nativeEval)) {
    const out = spawnSync(nativeEval, ['evaluate', '--repeat', String(repeat)],
                          { input: JSON.stringify(request(3)), maxBuffer: 1 << 30 });
    native = Number(/median_ms (\S+)/.exec(out.stderr.toString())?.[1]);
  }
  const w = median(times);
  console.log(`| ${file} | ${what} | ${w.toFixed(1)} | ${native.toFixed(1)} | ${(w / native).toFixed(2)} |`);
}

// What the web tuner's browser tests share (browser.test.mjs, reading.test.mjs):
// the site of build/wasm/web served by a static server of their own, Debian's
// chromium driven by playwright-core, the native CLI the page is compared
// with, and the page helpers (waiting for the worker's replies, typing into
// a field, reading the message boxes and the plots' descriptions).
//
// Environment: ADRC_WEB_DIR (default build/wasm/web), ADRC_CLI (default
// build/release/adrc), ADRC_ARTIFACTS (default build/wasm/artifacts: the
// screenshot web_tuner.png goes there), relative to the repository root.
// `skip` is the reason the tests cannot run (no playwright-core: cd tests/web
// && npm ci; no /usr/bin/chromium; no built site), else false.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const WEB = path.resolve(root, process.env.ADRC_WEB_DIR || 'build/wasm/web');
export const CLI = path.resolve(root, process.env.ADRC_CLI || 'build/release/adrc');
export const ART = path.resolve(root, process.env.ADRC_ARTIFACTS || 'build/wasm/artifacts');
const CHROMIUM = '/usr/bin/chromium';
// The page's default scenario: the web's case study (h = Ts), or the sampled case study.
export const DEFAULTS = ['examples/web_case_study.toml', 'paper_case_study_sampled.toml'];

let chromium = null;
export let skip = false;
try {
  ({ chromium } = await import('playwright-core'));
} catch (e) {
  skip = `playwright-core is not installed (cd tests/web && npm ci): ${e.message}`;
}
if (!skip && !fs.existsSync(CHROMIUM)) skip = `${CHROMIUM} is missing (apt-get install chromium)`;
if (!skip && !fs.existsSync(path.join(WEB, 'adrc_web.wasm')))
  skip = `${WEB} has no adrc_web.wasm: build the site first (cmake --preset wasm && cmake --build --preset wasm)`;
if (skip) console.log(`# web tuner browser test skipped: ${skip}`);

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.toml': 'text/plain; charset=utf-8',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
};

// A static server of dir on 127.0.0.1, a free port.
function serve(dir) {
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://localhost');
    let rel = decodeURIComponent(url.pathname);
    if (rel.endsWith('/')) rel += 'index.html';
    const file = path.join(dir, path.normalize(rel).replace(/^([/\\])+/, ''));
    if (!file.startsWith(dir + path.sep) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      res.writeHead(404, { 'Content-Type': 'text/plain' });
      return res.end('not found');
    }
    res.writeHead(200, {
      'Content-Type': MIME[path.extname(file)] || 'application/octet-stream',
      'Cache-Control': 'no-store',
    });
    fs.createReadStream(file).pipe(res);
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

// The CLI on a scenario text, written as NAME in a temporary folder and run
// from there, so that its messages start with the same source as the page's.
export const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'adrc-web-'));
export function cli(args, name, text) {
  fs.mkdirSync(path.dirname(path.join(tmp, name)), { recursive: true });
  fs.writeFileSync(path.join(tmp, name), text);
  const r = spawnSync(CLI, [args[0], name, ...args.slice(1)], { cwd: tmp, encoding: 'utf8' });
  const error = (r.stderr.match(/^adrc: error: ([\s\S]*?)\n?$/m) || [])[1] || null;
  return { status: r.status, stdout: r.stdout, stderr: r.stderr, error };
}
export const rel = (a, b) => Math.abs(a - b) / Math.max(Math.abs(a), Math.abs(b), 1e-300);

// Two design JSONs agree: the same keys, texts (numbers in them aside) and
// flags; every gain matrix (K_lq, L, F, G, Gamma) to 1e-12 relative to its
// largest entry; poles and rates to 1e-7 relative to their set's largest
// (a repeated pole is ill-conditioned: wasm's portable numerics and the
// native SLICOT build round differently).
export function compareDesign(page, native, where = 'design') {
  const gains = new Set(['K_lq', 'L', 'F', 'G', 'Gamma', 'Gamma_effective', 'A', 'B_u', 'B_f', 'C']);
  const walk = (a, b, p, key, scale) => {
    if (typeof a === 'number' || typeof b === 'number') {
      assert.equal(typeof a, typeof b, `${p}: ${a} vs ${b}`);
      const tol = gains.has(key) ? 1e-12 : 1e-7;
      assert.ok(Math.abs(a - b) <= tol * Math.max(scale, Math.abs(a), Math.abs(b), 1e-300), `${p}: page ${a}, CLI ${b}`);
    } else if (Array.isArray(a)) {
      assert.ok(Array.isArray(b) && a.length === b.length, `${p}: array lengths`);
      const s = Math.max(0, ...a.flat(3).filter((x) => typeof x === 'number').map(Math.abs));
      a.forEach((x, i) => walk(x, b[i], `${p}[${i}]`, key, Math.max(s, scale)));
    } else if (a && typeof a === 'object') {
      assert.deepEqual(Object.keys(a), Object.keys(b), `${p}: keys`);
      for (const k of Object.keys(a)) walk(a[k], b[k], `${p}.${k}`, k, 0);
    } else if (typeof a === 'string') {
      const mask = (s) => s.replace(/[-+]?\d+(\.\d+)?(e[-+]?\d+)?/gi, '#');
      assert.equal(mask(a), mask(b), `${p}`);
    } else assert.equal(a, b, p);
  };
  walk(page, native, where, '', 0);
}

// The served site and a page of chromium at 1280x800: {page, base, pageErrors, close()}.
export async function openBrowser() {
  assert.ok(fs.existsSync(CLI), `${CLI} is missing: build it (cmake --build --preset release) or set ADRC_CLI`);
  fs.mkdirSync(ART, { recursive: true });
  const server = await serve(WEB);
  const base = `http://127.0.0.1:${server.address().port}/`;
  const browser = await chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
  });
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
  const page = await context.newPage();
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  page.on('console', (m) => m.type() === 'error' && pageErrors.push(m.text()));
  const close = async () => {
    await browser.close();
    await new Promise((r) => server.close(r));
    fs.rmSync(tmp, { recursive: true, force: true });
  };
  return { page, base, pageErrors, close };
}

// The page helpers of a playwright page.
export function helpers(page) {
  const h = {
    counters: () => page.evaluate(() => ({ results: +(document.body.dataset.results || 0), good: +(document.body.dataset.good || 0) })),
    metricsHtml: () => page.$eval('#metrics', (t) => t.innerHTML),
    iae: (gamma, d) => page.$eval(`#metrics [data-iae][data-case="${gamma}"][data-disturbance="${d}"]`, (e) => Number(e.dataset.iae)),
    visibleText: (sel) => page.$eval(sel, (e) => (e.hidden || e.offsetParent === null ? null : e.textContent)),
    // What a canvas drew (plot.js: canvas.dataset.plot).
    plot: (id) => page.$eval(`#${id}`, (c) => JSON.parse(c.dataset.plot || 'null')),
    // Waits until at least one more evaluate reply than `before` is applied and the worker is idle.
    settled: (before, key = 'results') =>
      page.waitForFunction(([n, k]) => +(document.body.dataset[k] || 0) > n && document.body.dataset.state === 'idle', [before[key], key], { polling: 20 }),
    // Types a value into a control's number field (Enter applies it).
    async type(p, value) {
      const field = page.locator(`input.num[data-path="${p}"]`);
      await field.fill(String(value));
      await field.press('Enter');
    },
    async typeAndSettle(p, value) {
      const c = await h.counters();
      await h.type(p, value);
      await h.settled(c);
    },
    // Loads the default scenario; resolves once everything is drawn.
    async load(base) {
      await page.goto(base, { waitUntil: 'commit' });
      await page.waitForSelector('#metrics [data-iae]', { timeout: 20000 });
      await page.waitForFunction(() => window.adrcTuner.result && window.adrcTuner.result.analysis && document.body.dataset.state === 'idle');
    },
  };
  return h;
}

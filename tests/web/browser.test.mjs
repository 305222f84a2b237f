// The web tuner in a real browser (issue 15): the page of build/wasm/web, served
// by a static server of its own, driven by playwright-core in Debian's
// chromium (harness.mjs). It checks that the page is interactive, that a
// slider's result equals the native CLI's on the exported TOML, the warnings
// and the error messages (the CLI's words), the exports, the sweep overlay's
// tables (read by the module's reader), and takes the screenshot of
// docs/web_tuner.md. reading.test.mjs checks the page as a control engineer
// reads it (labels, units, bounds, curves: issue 28).
//
//   node --test tests/web/browser.test.mjs      (from the repository root)
//
// Environment: harness.mjs's, and ADRC_WEB_LOAD_BUDGET_MS (default 10000),
// the bound on load to first metrics. It prints its timings: "# web tuner
// timings: {...}". Skipped, with the reason, without playwright-core
// (tests/web: npm ci), /usr/bin/chromium or the built site.
import { describe, it, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { WEB, ART, DEFAULTS, skip, tmp, cli, rel, compareDesign, openBrowser, helpers } from './harness.mjs';

let SCENARIO = null;
const GAMMA = 'compensator.Gamma[diag(1,10)].value[1][1]';

// A skip is one skipped test (counted as such), not a silently empty suite.
if (skip) it('web tuner in chromium', { skip }, () => {});
else describe('web tuner in chromium', { timeout: 120000 }, () => {
  let page, base, pageErrors, close;
  let original = null;
  const timings = {};
  let counters, metricsHtml, iae, visibleText, settled, type, typeAndSettle;

  before(async () => {
    ({ page, base, pageErrors, close } = await openBrowser());
    ({ counters, metricsHtml, iae, visibleText, settled, type, typeAndSettle } = helpers(page));
  });

  after(async () => {
    if (close) await close();
    console.log(`# web tuner timings: ${JSON.stringify(timings)}`);
  });

  it('loads the default scenario and is interactive', async () => {
    const t0 = Date.now();
    await page.goto(base, { waitUntil: 'commit' });
    await page.waitForSelector('#metrics [data-iae]', { timeout: 20000 });
    timings.load_to_metrics_ms = Date.now() - t0;
    // Then the loop analysis (the page shows the run first, then everything).
    await page.waitForFunction(() => window.adrcTuner.result && window.adrcTuner.result.analysis && document.body.dataset.state === 'idle');
    timings.load_to_complete_ms = Date.now() - t0;
    // The page's own milestones, from navigation start: the controls built, the first table, all drawn.
    const T = await page.evaluate(() => window.adrcTuner.timings);
    timings.page_controls_ms = Math.round(T.controls);
    timings.page_first_metrics_ms = Math.round(T.firstResult);
    timings.page_complete_ms = Math.round(T.firstComplete);
    timings.library_first_ms = Number(await page.$eval('#timing', (e) => e.dataset.ms));
    SCENARIO = await page.$eval('#scenario-select', (s) => s.value);
    assert.ok(DEFAULTS.includes(SCENARIO), SCENARIO);
    original = fs.readFileSync(path.join(WEB, 'scenarios', SCENARIO), 'utf8');
    const options = await page.$$eval('#scenario-select option', (o) => o.map((x) => x.value));
    assert.ok(options.includes('paper_case_study.toml') && options.includes('examples/dc_motor.toml'), options.join());
    // one row per Γ case, the sliders of the acting Γ entries, Q, R, Ts, ...
    const rows = await page.$$eval('#metrics tbody tr', (r) => r.length);
    assert.equal(rows, 4);
    for (const p of [GAMMA, 'lq.R[0][0]', 'lq.Q[0][0]', 'observer.poles[0]', 'sampling.Ts', 'limits.u_max[0]',
      'simulation.plant.b', 'simulation.disturbance[sin].terms[0].amp'])
      assert.equal(await page.locator(`input[type=range][data-path="${p}"]`).count(), 1, p);
    assert.equal(await page.locator('input[type=range][data-path="compensator.Gamma[diag(1,10)].value[0][0]"]').count(), 0,
      'a Γ entry that does not act is not offered');
    assert.equal(await visibleText('#error'), null);
    assert.equal(await visibleText('#warning'), null);
    // The page aims at 1 s; the bound is loose for a loaded machine (ADRC_WEB_LOAD_BUDGET_MS).
    const budget = Number(process.env.ADRC_WEB_LOAD_BUDGET_MS || 10000);
    assert.ok(timings.load_to_metrics_ms < budget, `the first metrics after ${timings.load_to_metrics_ms} ms (budget ${budget} ms)`);
  });

  let exported = null, moved = null;
  it('a slider move redraws, coalesced, and equals the native CLI on the exported TOML', async () => {
    await page.click('#pin'); // compare mode: the file's design stays drawn
    const range = page.locator(`input[type=range][data-path="${GAMMA}"]`);
    // A burst of input events, as a drag makes: only the newest waiting one is computed.
    let c = await counters();
    const t0 = Date.now();
    await range.evaluate((el) => {
      for (const p of [520, 560, 600, 640, 680, 700]) {
        el.value = p;
        el.dispatchEvent(new Event('input', { bubbles: true }));
      }
    });
    await settled(c, 'good');
    timings.slider_burst_ms = Date.now() - t0;
    const after = await counters();
    assert.ok(after.results - c.results <= 2, `6 input events computed ${after.results - c.results} times`);
    moved = Number(await page.inputValue(`input.num[data-path="${GAMMA}"]`));
    assert.ok(moved > 10 && moved < 100, `slider value ${moved}`);

    // One more move, timed from the event to the redrawn table.
    c = await counters();
    const t1 = Date.now();
    await range.evaluate((el) => {
      el.value = 720;
      el.dispatchEvent(new Event('input', { bubbles: true }));
    });
    await settled(c, 'good');
    timings.slider_redraw_ms = Date.now() - t1;
    timings.slider_library_ms = Number(await page.$eval('#timing', (e) => e.dataset.ms));
    timings.slider_draw_ms = Number(await page.$eval('#timing', (e) => e.dataset.drawMs));
    assert.ok(Number.isFinite(timings.slider_library_ms) && Number.isFinite(timings.slider_draw_ms), 'the compute time is shown');
    moved = Number(await page.inputValue(`input.num[data-path="${GAMMA}"]`));
    const shown = await iae('diag(1,10)', 'sin');
    assert.equal(await page.$eval('#metrics [data-iae][data-case="diag(1,10)"]', (e) => e.closest('td').title), String(shown));
    assert.ok(await page.locator('#metrics small.diff').count() > 0, 'the metrics diff against the pin');

    // Download TOML: the file's text with the one number changed.
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-toml')]);
    assert.equal(download.suggestedFilename(), path.basename(SCENARIO));
    exported = fs.readFileSync(await download.path(), 'utf8');
    const a = original.split('\n'), b = exported.split('\n');
    assert.equal(a.length, b.length);
    const changed = a.map((l, i) => [l, b[i]]).filter(([x, y]) => x !== y);
    assert.equal(changed.length, 1, JSON.stringify(changed));
    const expectLine = changed[0][0].replace('[0.0, 10.0]]', `[0.0, ${Number.isInteger(moved) ? moved.toFixed(1) : moved}]]`);
    assert.equal(changed[0][1], expectLine);

    // adrc run --json on it: the same IAE to 1e-9.
    const run = cli(['run', '--json'], SCENARIO, exported);
    assert.equal(run.status, 0, run.stderr);
    const row = JSON.parse(run.stdout).cases.find((x) => x.Gamma === 'diag(1,10)' && x.disturbance === 'sin');
    timings.iae_page = shown;
    timings.iae_cli = row.iae[0];
    assert.ok(rel(shown, row.iae[0]) <= 1e-9, `IAE page ${shown}, CLI ${row.iae[0]}`);
    // Every case of the table, too.
    for (const g of ['conventional', 'diag(1,1)', 'diag(1,100)']) {
      const r = JSON.parse(run.stdout).cases.find((x) => x.Gamma === g && x.disturbance === 'sin');
      assert.ok(rel(await iae(g, 'sin'), r.iae[0]) <= 1e-9, g);
    }
    // adrc design --json on it: the page's design reply.
    const design = cli(['design', '--json'], SCENARIO, exported);
    assert.equal(design.status, 0, design.stderr);
    const reply = await page.evaluate(() => window.adrcTuner.result);
    assert.equal(reply.resolved, exported);
    compareDesign(reply.design, JSON.parse(design.stdout));
  });

  it('takes the screenshot', async () => {
    await page.evaluate(() => document.activeElement && document.activeElement.blur());
    await page.mouse.move(640, 790);
    await page.waitForTimeout(100);
    await page.screenshot({ path: path.join(ART, 'web_tuner.png') });
    assert.ok(fs.statSync(path.join(ART, 'web_tuner.png')).size > 10000);
  });

  it('warns of a sampled loop with spectral radius >= 1', async () => {
    const before = await metricsHtml();
    await typeAndSettle('sampling.Ts', 0.01);
    await page.waitForSelector('#warning:not([hidden])', { timeout: 10000 });
    const w = await visibleText('#warning');
    assert.match(w, /spectral radius \S+ ≥ 1/);
    // The run diverges: the CLI's message, and the last good table stays.
    const native = cli(['run', '--json'], SCENARIO, original.replace('Ts = 0.001', 'Ts = 0.01'));
    assert.notEqual(native.status, 0);
    assert.equal(await visibleText('#error-text'), native.error);
    assert.equal(await metricsHtml(), before);
    await typeAndSettle('sampling.Ts', 0.001);
    assert.equal(await visibleText('#warning'), null);
    assert.equal(await visibleText('#error'), null);
  });

  it('switches the disturbance case', async () => {
    let c = await counters();
    await page.selectOption('#disturbance-select', 'pulse');
    await settled(c, 'good');
    const run = JSON.parse(cli(['run', '--json'], SCENARIO, exported).stdout);
    const shown = await page.$$eval('#metrics [data-iae]', (e) => e.map((x) => [x.dataset.case, x.dataset.disturbance, Number(x.dataset.iae)]));
    assert.equal(shown.length, 4);
    for (const [g, d, v] of shown) {
      assert.equal(d, 'pulse');
      assert.ok(rel(v, run.cases.find((r) => r.Gamma === g && r.disturbance === d).iae[0]) <= 1e-9, g);
    }
    c = await counters();
    await page.selectOption('#disturbance-select', 'sin');
    await settled(c, 'good');
  });

  it('a string setting (set_text): a ZOH ESO makes the conventional sampled loop unstable', async () => {
    const sel = 'select[data-path="sampling.discretization"]';
    assert.equal(await page.locator(sel).count(), 1, 'the discretization is offered');
    let c = await counters();
    await page.selectOption(sel, 'zoh');
    await settled(c, 'good');
    const w = await visibleText('#warning');
    assert.match(w || '', /conventional: the sampled loop is unstable \(spectral radius 1\.001\d* ≥ 1\)/);
    // The CLI's analysis of the exported file: the same spectral radius.
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-toml')]);
    const text = fs.readFileSync(await download.path(), 'utf8');
    assert.match(text, /discretization = "zoh"/);
    const native = cli(['analyze', '--json'], SCENARIO, text);
    assert.equal(native.status, 0, native.stderr);
    const reply = await page.evaluate(() => window.adrcTuner.result);
    const rho = (a) => a.cases.map((k) => k.sampled.spectral_radius);
    rho(reply.analysis).forEach((r, i) => assert.ok(rel(r, rho(JSON.parse(native.stdout))[i]) <= 1e-9, `case ${i}: ${r}`));
    c = await counters();
    await page.selectOption(sel, 'euler');
    await settled(c, 'good');
    assert.equal(await visibleText('#warning'), null);
  });

  it('shows a refused design with the CLI message', async () => {
    const before = await metricsHtml();
    await typeAndSettle('observer.poles[0]', 400);
    const native = cli(['design'], SCENARIO, original.replace('poles = [-400.0,', 'poles = [400.0,'));
    assert.notEqual(native.status, 0);
    assert.match(native.error, /observer: poles must be stable/);
    assert.equal(await visibleText('#error-text'), native.error);
    assert.equal(await visibleText('#warning'), null);
    assert.equal(await metricsHtml(), before);
    await typeAndSettle('observer.poles[0]', -400);
    assert.equal(await visibleText('#error'), null);
  });

  it('names the field of a non-numeric value and sends nothing', async () => {
    const before = await metricsHtml();
    const c = await counters();
    await type('lq.R[0][0]', 'abc');
    await page.waitForSelector('#error:not([hidden])');
    const e = await visibleText('#error-text');
    assert.match(e, /lq\.R\[0\]\[0\]/);
    assert.match(e, /"abc"/);
    assert.match(e, /number is expected/);
    await page.waitForTimeout(150);
    assert.deepEqual(await counters(), c, 'nothing was sent');
    assert.equal(await metricsHtml(), before);
  });

  it('shows the library message of an out-of-range value', async () => {
    const before = await metricsHtml();
    // R < 0: the design refuses it.
    await typeAndSettle('lq.R[0][0]', -1);
    let native = cli(['design'], SCENARIO, original.replace('R = [[100.0]]', 'R = [[-1.0]]'));
    assert.match(native.error, /R must be symmetric positive definite/);
    assert.equal(await visibleText('#error-text'), native.error);
    assert.equal(await metricsHtml(), before);
    await typeAndSettle('lq.R[0][0]', 100);
    // Γ not PSD: the scenario check refuses it.
    await typeAndSettle(GAMMA, -5);
    native = cli(['design'], SCENARIO, original.replace('[0.0, 10.0]]', '[0.0, -5.0]]'));
    assert.match(native.error, /Gamma \(symmetric part\) must be positive semidefinite/);
    assert.equal(await visibleText('#error-text'), native.error);
    assert.equal(await metricsHtml(), before);
    await typeAndSettle(GAMMA, moved);
    assert.equal(await visibleText('#error'), null);
    assert.equal(await metricsHtml(), before.replace(/data-rev="\d+"/, ''), 'the same result again');
  });

  it('shows the parse error of a malformed file and keeps the scenario', async () => {
    const before = await metricsHtml();
    const broken = 'name = "broken"\n[plant\nbuiltin = "case_study"\n';
    await page.setInputFiles('#file-input', { name: 'broken.toml', mimeType: 'text/plain', buffer: Buffer.from(broken) });
    await page.waitForSelector('#error:not([hidden])');
    const native = cli(['design'], 'broken.toml', broken);
    assert.match(native.error, /line 2/);
    assert.equal(await visibleText('#error-text'), native.error);
    assert.equal(await metricsHtml(), before);
    assert.equal(await page.$eval('#scenario-select', (s) => s.value), SCENARIO);
  });

  it('reads a sweep table (CSV and JSON of adrc sweep) with the library reader, and shows its message for a bad one', async () => {
    // A small sweep of the scenario's Γ entry, written by the CLI in both forms.
    const sweep = cli(['sweep', '--case', 'diag(1,10)', '--disturbance', 'sin', '--vary', `${GAMMA}=0..100:3`,
      '--csv', 'sweep.csv', '--json', 'sweep.json', '-q'], SCENARIO, original);
    assert.equal(sweep.status, 0, sweep.stderr);
    const table = JSON.parse(fs.readFileSync(path.join(tmp, 'sweep.json'), 'utf8'));
    assert.equal(table.rows.length, 3);
    await page.click('#sweep-panel summary');
    for (const file of ['sweep.csv', 'sweep.json']) {
      await page.setInputFiles('#sweep-file', path.join(tmp, file));
      await page.waitForFunction((t) => document.getElementById('sweep-info').textContent === t, `${file}: 3 rows`);
      // The page's table is the CLI's, read back by the module (numbers bit for bit).
      const shown = await page.evaluate(() => window.adrcTuner.sweep);
      assert.deepEqual(shown.columns, table.columns, file);
      assert.deepEqual(shown.rows, table.rows, file);
      if (file.endsWith('.json')) assert.deepEqual(shown.meta, table.meta);
      // x: the sweep's axis, y: the IAE; the number columns only.
      assert.equal(await page.$eval('#sweep-x', (s) => s.value), GAMMA);
      assert.equal(await page.$eval('#sweep-y', (s) => s.value), 'iae');
      const options = await page.$$eval('#sweep-x option', (o) => o.map((x) => x.value));
      assert.ok(!options.includes('case') && !options.includes('status') && options.includes('max_abs_u'), options.join());
    }
    // A bad table: the reader's message, as `adrc merge` prints it; the overlay keeps its table.
    const bad = [['bad.csv', `point,case,iae\n0,"diag(1,10)",1\n1,"diag(1,10)"\n`],
      ['bad.json', '{"columns": [{"name": "iae", "kind": "number"}], "rows": [{"iae": "abc"}]}']];
    for (const [name, text] of bad) {
      const native = cli(['merge'], name, text);
      assert.notEqual(native.status, 0);
      assert.ok(native.error && native.error.startsWith(`${name}:`), native.stderr);
      await page.setInputFiles('#sweep-file', { name, mimeType: 'text/plain', buffer: Buffer.from(text) });
      await page.waitForSelector('#error:not([hidden])');
      assert.equal(await visibleText('#error-text'), native.error);
      assert.equal(await page.$eval('#error-stage', (e) => e.textContent), ' (table)');
      assert.equal(await page.$eval('#sweep-info', (e) => e.textContent), 'sweep.json: 3 rows');
      await page.click('#error-close');
    }
    await page.click('#sweep-panel summary');
  });

  it('downloads a header, and shows why a continuous design has none', async () => {
    await page.selectOption('#header-case', 'diag(1,10)');
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-header')]);
    assert.equal(download.suggestedFilename(), `${path.basename(SCENARIO, '.toml')}_diag_1_10.h`);
    const header = fs.readFileSync(await download.path(), 'utf8');
    assert.match(header, /Generated by adrc/);
    // The continuous case study: the CLI's refusal.
    const c = await counters();
    await page.selectOption('#scenario-select', 'paper_case_study.toml');
    await settled(c, 'good');
    assert.equal(await page.$eval('#loop-kind', (s) => s.value), 'continuous');
    await page.selectOption('#header-case', 'diag(1,10)');
    await page.click('#export-header');
    await page.waitForSelector('#error:not([hidden])');
    const text = fs.readFileSync(path.join(WEB, 'scenarios', 'paper_case_study.toml'), 'utf8');
    const native = cli(['design', '--emit-header', 'out.h', '--case', 'diag(1,10)'], 'paper_case_study.toml', text);
    assert.match(native.error, /the design is continuous/);
    assert.equal(await visibleText('#error-text'), native.error);
  });

  it('loads a file dropped on the page', async () => {
    const text = fs.readFileSync(path.join(WEB, 'scenarios', 'paper_iwp.toml'), 'utf8');
    const c = await counters();
    const dt = await page.evaluateHandle((t) => {
      const d = new DataTransfer();
      d.items.add(new File([t], 'iwp.toml', { type: 'text/plain' }));
      return d;
    }, text);
    await page.dispatchEvent('body', 'drop', { dataTransfer: dt });
    await settled(c, 'good');
    assert.equal(await page.$eval('#scenario-select', (s) => s.value), 'file:iwp.toml');
    const run = JSON.parse(cli(['run', '--json'], 'iwp.toml', text).stdout);
    const shown = await page.$$eval('#metrics [data-iae]', (e) => e.map((x) => [x.dataset.case, x.dataset.disturbance, Number(x.dataset.iae)]));
    assert.equal(shown.length, run.cases.filter((r) => r.disturbance === shown[0][1]).length);
    for (const [g, d, v] of shown) assert.ok(rel(v, run.cases.find((r) => r.Gamma === g && r.disturbance === d).iae[0]) <= 1e-9, g);
    assert.deepEqual(pageErrors, []);
  });
});

// The web tuner as a control engineer reads it (issue 28, part 5), in
// Debian's headless chromium (harness.mjs): a symmetric pair of Q is one
// control; an off-diagonal slider spans what the library accepts, and follows
// the diagonal; labels are the paper's notation (Γ₂₂, Q₁₂, λ₁), the path a
// tooltip, none cut; units on the axes, the metric heads and the fields, and
// end values on the sliders; d(t) drawn against ê, the conventional case on
// top, the Bode magnitude in view, margin marks that show, the poles with a
// legend and a zoom near z = 1; every refusal in one place, naming the field;
// no settling column under a persistent disturbance.
//
//   node --test tests/web/reading.test.mjs      (from the repository root)
import { describe, it, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { WEB, skip, cli, compareDesign, openBrowser, helpers } from './harness.mjs';

const G21 = 'compensator.Gamma[diag(1,10)].value[1][0]';
const G22 = 'compensator.Gamma[diag(1,10)].value[1][1]';
const Q12 = 'lq.Q[0][1]';
// A bound as the slider's end shows it: four digits, rounded towards the inside.
const inward = (x) => {
  const d = Math.pow(10, Math.floor(Math.log10(Math.abs(x))) - 3);
  return Number((Math.sign(x) * Math.floor(Math.abs(x) / d) * d).toPrecision(4));
};

if (skip) it('the web tuner as a control engineer reads it', { skip }, () => {});
else describe('the web tuner as a control engineer reads it', { timeout: 120000 }, () => {
  let page, base, pageErrors, close, h, scenario, original;

  before(async () => {
    ({ page, base, pageErrors, close } = await openBrowser());
    h = helpers(page);
    await h.load(base);
    scenario = await page.$eval('#scenario-select', (s) => s.value);
    original = fs.readFileSync(path.join(WEB, 'scenarios', scenario), 'utf8');
  });
  after(async () => close && (await close()));

  const row = (p) => page.locator(`.ctl:has(input.num[data-path="${p}"])`);
  const label = (p) => row(p).locator('label').textContent();
  const ends = async (p) => [Number(await row(p).locator('.end.lo').textContent()), Number(await row(p).locator('.end.hi').textContent())];
  // The slider moved to a position (0 .. 1000), as a drag ends there.
  async function slide(p, position) {
    const c = await h.counters();
    await page.locator(`input[type=range][data-path="${p}"]`).evaluate((el, v) => {
      el.value = v;
      el.dispatchEvent(new Event('input', { bubbles: true }));
    }, position);
    await h.settled(c);
  }
  const exported = async () => page.evaluate(() => window.adrcTuner.result.resolved);
  async function reset() {
    const c = await h.counters();
    await page.click('#reset');
    await h.settled(c, 'good');
  }

  it('a symmetric pair of Q is one control, setting both entries', async () => {
    assert.equal(await page.locator('input[type=range][data-path="lq.Q[1][0]"]').count(), 0, 'no second control for Q₂₁');
    assert.equal(await label(Q12), 'Q₁₂ = Q₂₁');
    await h.typeAndSettle(Q12, 3);
    assert.equal(await h.visibleText('#error'), null);
    const set = new Map(await page.evaluate(() => window.adrcTuner.set));
    assert.equal(set.get('lq.Q[0][1]'), 3);
    assert.equal(set.get('lq.Q[1][0]'), 3);
    const text = await exported();
    assert.match(text, /Q = \[\[20\.0, 3\.0\], \[3\.0, 1\.0\]\]/);
    const native = cli(['design', '--json'], scenario, text);
    assert.equal(native.status, 0, native.stderr);
    compareDesign((await page.evaluate(() => window.adrcTuner.result)).design, JSON.parse(native.stdout));
    await reset();
  });

  it('an off-diagonal slider spans what the library accepts, and follows the diagonal', async () => {
    // Γ₁₁ = 1, Γ₂₂ = 10, Γ₁₂ = 0: the symmetric part is PSD for |Γ₂₁| ≤ 2√10.
    const r = 2 * Math.sqrt(10);
    assert.deepEqual(await ends(G21), [inward(-r), inward(r)]);
    const range = page.locator(`input[type=range][data-path="${G21}"]`);
    assert.ok(Math.abs(Number(await range.getAttribute('data-feasible-hi')) - r) < 1e-12);
    // Both ends are accepted, by the page's library and by the CLI; a step past one is refused.
    for (const [position, v] of [[1000, inward(r)], [0, inward(-r)]]) {
      await slide(G21, position);
      assert.equal(Number(await page.inputValue(`input.num[data-path="${G21}"]`)), v);
      assert.equal(await h.visibleText('#error'), null, `Γ₂₁ = ${v}`);
      assert.equal(cli(['design'], scenario, await exported()).status, 0);
    }
    const past = cli(['design'], scenario, original.replace('[[1.0, 0.0], [0.0, 10.0]]', `[[1.0, 0.0], [${inward(r) + 0.01}, 10.0]]`));
    assert.match(past.error || '', /Gamma \(symmetric part\) must be positive semidefinite/);
    // The diagonal moves: the span follows (2√40).
    await h.typeAndSettle(G22, 40);
    assert.deepEqual(await ends(G21), [inward(-2 * Math.sqrt(40)), inward(2 * Math.sqrt(40))]);
    // Q₁₂ = Q₂₁: |Q₁₂| ≤ √(Q₁₁ Q₂₂) = √20, its end accepted.
    assert.deepEqual(await ends(Q12), [inward(-Math.sqrt(20)), inward(Math.sqrt(20))]);
    await slide(Q12, 1000);
    assert.equal(await h.visibleText('#error'), null);
    // The conventional case's Γ₁₁ = Γ₂₂ = 0 leave Γ₂₁ nothing but 0: its slider is off.
    assert.ok(await page.locator('input[type=range][data-path="compensator.Gamma[conventional].value[1][0]"]').isDisabled());
    await reset();
  });

  it("labels are the paper's notation, the path a tooltip, none cut", async () => {
    assert.equal(await label(G22), 'Γ₂₂');
    assert.equal(await row(G22).locator('xpath=preceding-sibling::div[contains(@class, "case-head")][1]').textContent(), 'diag(1,10)');
    assert.match(await row(G22).locator('label').getAttribute('title'), /^compensator\.Gamma\[diag\(1,10\)\]\.value\[1\]\[1\]: /);
    assert.equal(await label('lq.R[0][0]'), 'R₁₁');
    const amp = 'simulation.disturbance[sin].terms[0].amp';
    assert.equal(await label(amp), 'amplitude (units of d)');
    assert.ok((await row(amp).locator('label').getAttribute('title')).startsWith(amp));
    const labels = await page.$$eval('#control-groups details[open] .ctl label', (ls) =>
      ls.map((l) => ({ text: l.textContent, cut: l.scrollWidth > l.clientWidth + 1 })));
    assert.ok(labels.length > 15, `${labels.length} labels`);
    for (const l of labels) {
      assert.ok(!l.cut, `the label "${l.text}" is cut`);
      assert.doesNotMatch(l.text, /\[\d+\]/, `"${l.text}" is a 0-based path`);
    }
  });

  it('units on the axes, the metric heads and the fields; end values on every slider', async () => {
    const ylabels = await Promise.all(['plot-y', 'plot-e', 'plot-u', 'plot-dhat'].map(async (id) => (await h.plot(id)).ylabel));
    assert.deepEqual(ylabels, ['y₀ (units of y)', 'e₀ (units of y)', 'u₀ (units of u)', 'ê₃ (units of ẋ₂)']);
    const unit = (name) => page.$eval(`#metrics th[data-column="${name}"] small.unit`, (e) => e.textContent);
    assert.equal(await unit('iae'), '(units of e)·s');
    assert.equal(await unit('max_abs_u'), '(units of u)');
    assert.equal(await label('sampling.Ts'), 'Ts [s]');
    assert.equal(await label('limits.u_max[0]'), 'u max (units of u)');
    assert.equal(await label('observer.poles[0]'), 'λ₁ [rad/s]');
    const bare = await page.$$eval('.ctl .track', (ts) => ts.filter((t) => {
      const [lo, hi] = [t.querySelector('.end.lo').textContent, t.querySelector('.end.hi').textContent];
      return !(lo !== '' && hi !== '' && Number.isFinite(Number(lo.replace(/^-?inf$/, '0'))));
    }).length);
    assert.equal(bare, 0, 'a slider without its end values');
    assert.deepEqual(await ends('observer.poles[0]'), [-4000, -40]);
  });

  it('d(t) against ê, the conventional case on top, toggles per case', async () => {
    const dhat = await h.plot('plot-dhat');
    assert.equal(dhat.series.at(-1), 'd(t) applied');
    assert.match(dhat.title, /d\(t\) applied/);
    // The d the page draws is the one the simulator applied: 2 sin t.
    const tr = (await page.evaluate(() => window.adrcTuner.result.traces)).find((t) => t.disturbance === 'sin');
    tr.t.forEach((t, i) => assert.ok(Math.abs(tr.d[i] - 2 * Math.sin(t)) < 1e-12, `d(${t})`));
    for (const id of ['plot-y', 'plot-u', 'plot-mag']) assert.equal((await h.plot(id)).series.at(-1), 'conventional', id);
    assert.equal(dhat.series.at(-2), 'conventional');
    await page.click('#legend button.key[data-case="diag(1,1)"]');
    assert.deepEqual((await h.plot('plot-u')).series, ['diag(1,10)', 'diag(1,100)', 'conventional']);
    assert.ok(!(await h.plot('plot-poles')).legend.includes('diag(1,1)'));
    await page.click('#legend button.key[data-case="diag(1,1)"]');
    assert.equal((await h.plot('plot-u')).series.length, 4);
  });

  it('the Bode magnitude in view, margin marks that show, the poles with a legend and a zoom', async () => {
    const reply = await page.evaluate(() => window.adrcTuner.result);
    const mag = await h.plot('plot-mag');
    let lo = Infinity, hi = -Infinity;
    for (const l of reply.loops.filter((x) => x.kind === 'sampled'))
      for (const v of l.columns['|L| [1]']) if (v > 0) lo = Math.min(lo, 20 * Math.log10(v)), hi = Math.max(hi, 20 * Math.log10(v));
    assert.ok(mag.yrange[0] <= lo && hi <= mag.yrange[1], `|L| spans ${lo} .. ${hi} dB, the plot ${mag.yrange}`);
    assert.equal(mag.note, '');
    const phase = await h.plot('plot-phase');
    for (const marks of [mag.marks, phase.marks]) {
      assert.equal(marks.length, 4);
      for (const m of marks) assert.ok(m.width >= 3, `${m.name}: width ${m.width}`);
    }
    const whole = await h.plot('plot-poles');
    assert.deepEqual(whole.legend, ['diag(1,1)', 'diag(1,10)', 'diag(1,100)', 'conventional']);
    await page.selectOption('#pole-view', 'slow');
    const zoom = await h.plot('plot-poles');
    assert.ok(zoom.xrange[0] < 1 && zoom.xrange[1] >= 1 && zoom.xrange[1] - zoom.xrange[0] < 0.02, `zoom ${zoom.xrange}`);
    // Each case's slowest pole (|z| = its spectral radius) is in the zoom.
    for (const c of reply.analysis.cases) {
      const p = c.sampled.poles.reduce((a, b) => (Math.hypot(...b) > Math.hypot(...a) ? b : a));
      assert.ok(p[0] >= zoom.xrange[0] && p[0] <= zoom.xrange[1] && Math.abs(p[1]) <= zoom.yrange[1], `${c.name}: ${p}`);
    }
    await page.selectOption('#pole-view', 'whole');
  });

  it('every refusal in one place, naming the field', async () => {
    // The design refuses R < 0; the scenario check refuses Γ not PSD: the same box.
    for (const [p, v, name, file] of [['lq.R[0][0]', -1, 'R₁₁', original.replace('R = [[100.0]]', 'R = [[-1.0]]')],
      [G22, -5, 'Γ₂₂', original.replace('[0.0, 10.0]]', '[0.0, -5.0]]')]]) {
      await h.typeAndSettle(p, v);
      assert.equal(await h.visibleText('#error-text'), cli(['design'], scenario, file).error);
      const field = await h.visibleText('#error-field');
      assert.ok(field && field.includes(name) && field.includes(p), `${p}: ${field}`);
      assert.equal(await h.visibleText('#warning'), null, p);
      await reset();
    }
  });

  it('no settling column under a persistent disturbance, and why', async () => {
    assert.equal(await page.locator('#metrics th[data-column="settling_time"]').count(), 0);
    assert.match(await h.visibleText('#table-note'), /"sin": a persistent disturbance/);
    assert.doesNotMatch(await h.metricsHtml(), /not settled/);
    const c = await h.counters();
    await page.selectOption('#disturbance-select', 'pulse');
    await h.settled(c, 'good');
    assert.equal(await page.locator('#metrics th[data-column="settling_time"]').count(), 1);
    assert.equal(await h.visibleText('#table-note'), null);
  });

  it("a plant with units (the DC motor): the registry's on the axes, the table and the fields", async () => {
    const c = await h.counters();
    await page.selectOption('#scenario-select', 'examples/dc_motor.toml');
    await h.settled(c, 'good');
    await page.waitForFunction(() => window.adrcTuner.result.analysis && document.body.dataset.state === 'idle');
    assert.equal((await h.plot('plot-y')).ylabel, 'y₀ [rad]');
    assert.equal((await h.plot('plot-u')).ylabel, 'u₀ [V]');
    assert.equal((await h.plot('plot-dhat')).ylabel, 'ê₃ [rad/s^2]');
    // d is a torque (N m), ê an acceleration: not drawn on its axis, and the title says so.
    assert.match((await h.plot('plot-dhat')).title, /d\(t\) not drawn \(in N m, ê in rad\/s\^2\)/);
    assert.equal(await page.$eval('#metrics th[data-column="iae"] small.unit', (e) => e.textContent), 'rad·s');
    assert.equal(await label('limits.u_max[0]'), 'u max [V]');
    assert.equal(await label('plant.parameters.J'), 'J [kg·m^2]');
    assert.deepEqual(pageErrors, []);
  });
});

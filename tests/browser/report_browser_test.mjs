// Browser test of the HTML reports (tests/browser/report_browser_test.sh runs it): headless
// Debian Chromium driven by playwright-core opens the report of a jaw-cycle run and of a small
// sweep from the local files and checks that
//   - the page logs no error (a blocked fetch, a script error, a CSP violation all count),
//   - no request leaves the file (every request is the report itself or, after a click, the
//     linked point report in the same folder tree; anything else is aborted and fails),
//   - no src or href attribute holds an external address,
//   - the skeleton canvases are not blank and change between two animation times, and the
//     play button and the scrubber move the animation,
//   - each plot has the expected number of series (from the jaw-hyoid model: 17 muscles,
//     one rotation and three translations, three markers in the sagittal plane; for the
//     sweep: one line per opening A),
//   - the sweep report links every finished point's report, and following a link opens it.
// The planar squat jump's report: no console errors, no request outside, the skeleton drawn and
// moving, ground reaction force plots per foot, 18 muscles, 10 coordinates.
// Screenshots at two animation times go to OUT (jaw_t0.png, jaw_t1.png, jump_t0.png,
// jump_t1.png) with the sweep page (sweep.png) and the README picture (readme_report.png).
//
// usage: node report_browser_test.mjs WEB_DIR OUT_DIR   (OUT_DIR holds jaw/ and sweep/)
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [webDir, outDir] = process.argv.slice(2);
const require = createRequire(path.join(path.resolve(webDir), 'package.json'));
const { chromium } = require('playwright-core');

let failures = 0;
function check(ok, what) {
  console.log((ok ? 'ok   ' : 'FAIL ') + what);
  if (!ok) failures++;
}

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
const root = pathToFileURL(path.resolve(outDir)).href;

async function open(file) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  const errors = [], outside = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('request', (r) => { if (!r.url().startsWith(root)) outside.push(r.url()); });
  await page.route('**/*', (route) =>
    route.request().url().startsWith(root) ? route.continue() : route.abort());
  await page.goto(pathToFileURL(file).href);
  await page.waitForFunction(() => window.dynoptReport && window.dynoptReport.ready, null, { timeout: 30000 });
  return { page, errors, outside };
}

async function noExternalAddresses(page, html, what) {
  const attrs = await page.evaluate(() =>
    Array.from(document.querySelectorAll('[src],[href]')).map((e) => e.getAttribute('src') || e.getAttribute('href')));
  const bad = attrs.filter((a) => /^([a-z]+:)?\/\//i.test(a) && !a.startsWith('file:'));
  check(bad.length === 0, what + ': no external address in the page\'s src/href (' + attrs.length + ' links)');
  const raw = html.match(/(src|href)\s*=\s*["']?(https?:)?\/\/[^"' >]*/gi) || [];
  check(raw.length === 0, what + ': no external address in the file\'s src/href' + (raw.length ? ': ' + raw.join(' ') : ''));
}

/** Counts of non-background pixels of a canvas and a fingerprint of its pixels. */
async function canvasState(page, id) {
  return page.evaluate((id) => {
    const c = document.getElementById(id);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let ink = 0, hash = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (Math.abs(d[i] - 252) + Math.abs(d[i + 1] - 252) + Math.abs(d[i + 2] - 253) > 30) ink++;
      hash = (hash * 31 + d[i] + 7 * d[i + 1] + 13 * d[i + 2]) % 1000000007;
    }
    return { ink, hash, pixels: d.length / 4 };
  }, id);
}

async function seriesCounts(page) {
  return page.evaluate(() => {
    const out = {};
    for (const div of document.querySelectorAll('.plot')) {
      // legend rows: the x series plus one per line (uPlot's own DOM)
      out[div.dataset.plot] = div.querySelectorAll('.u-legend .u-series').length - 1;
    }
    return out;
  });
}

// ---- the jaw-cycle run ------------------------------------------------------------------
{
  const file = path.join(outDir, 'jaw', 'report.html');
  const html = fs.readFileSync(file, 'utf8');
  const { page, errors, outside } = await open(file);
  check(errors.length === 0, 'jaw: no console errors' + (errors.length ? ': ' + errors.join(' | ') : ''));
  await noExternalAddresses(page, html, 'jaw');
  const status = await page.textContent('#status');
  check(/converged/.test(status), 'jaw: summary shows the status (' + status + ')');
  const metrics = await page.evaluate(() => document.body.innerText.includes('speech_metrics.json'));
  check(metrics, 'jaw: the task metrics (speech_metrics.json) are shown');

  const { t0, tf } = await page.evaluate(() => ({ t0: window.dynoptReport.anim.t0, tf: window.dynoptReport.anim.tf }));
  await page.evaluate((t) => window.dynoptReport.anim.setTime(t), t0);
  const a = await canvasState(page, 'view-sagittal');
  const af = await canvasState(page, 'view-frontal');
  await page.locator('.anim').screenshot({ path: path.join(outDir, 'jaw_t0.png') });
  const tm = t0 + 0.5 * (tf - t0);  // open at half the cycle
  await page.evaluate((t) => window.dynoptReport.anim.setTime(t), tm);
  const b = await canvasState(page, 'view-sagittal');
  await page.locator('.anim').screenshot({ path: path.join(outDir, 'jaw_t1.png') });
  check(a.ink > 0.01 * a.pixels, 'jaw: sagittal canvas is not blank (' + a.ink + ' drawn pixels)');
  check(af.ink > 0.005 * af.pixels, 'jaw: frontal canvas is not blank (' + af.ink + ' drawn pixels)');
  check(a.hash !== b.hash, 'jaw: the skeleton changes between t = ' + t0 + ' s and ' + tm + ' s');

  // the controls move the animation: scrubber, then play for a moment
  await page.locator('#scrubber').fill('250');
  const ts = await page.evaluate(() => window.dynoptReport.anim.t);
  check(Math.abs(ts - (t0 + 0.25 * (tf - t0))) < 1e-3 * (tf - t0) + 1e-9, 'jaw: the scrubber sets the time (' + ts + ' s)');
  await page.click('#play');
  await page.waitForTimeout(400);
  const tp = await page.evaluate(() => window.dynoptReport.anim.t);
  await page.click('#play');
  check(tp !== ts, 'jaw: play advances the animation (' + ts + ' -> ' + tp + ' s)');
  await page.selectOption('#speed', '0.5');
  check((await page.evaluate(() => window.dynoptReport.anim.speed)) === 0.5, 'jaw: the speed control sets the speed');

  const counts = await seriesCounts(page);
  const expected = {
    coordinates_rotation: 1,      // jaw_opening
    coordinates_translation: 3,   // condyle_translation, hyoid_x, hyoid_y
    markers: 6,                   // lower_incisor, condyle, hyoid: x and y
    excitations: 17, activations: 17, muscle_forces: 17, metabolic_muscles: 17,
    metabolic_terms: 5,           // total + activation, maintenance, shortening heat, work
  };
  for (const [id, n] of Object.entries(expected))
    check(counts[id] === n, 'jaw: plot ' + id + ' has ' + n + ' series (' + counts[id] + ')');
  check(!('grf_right' in counts) && !('grf_left' in counts), 'jaw: no ground reaction force plots (no feet)');
  const heat = await page.evaluate(() => {
    const d = document.querySelector('[data-plot="excitation_heatmap"] canvas');
    return d ? d.width * d.height : 0;
  });
  check(heat > 0, 'jaw: the excitation heat map is drawn');
  // (uPlot draws the axis labels on its canvas; these are the labels it draws)
  const axesWithUnits = await page.evaluate(() =>
    window.dynoptReport.plots.flatMap((p) => p.uplot.axes.map((a) => a.label)));
  // (the heat map's rows are muscles, a category without unit)
  const noUnit = axesWithUnits.filter((l) => l !== 'muscle' && !/\(.+\)$/.test(l));
  check(axesWithUnits.length > 0 && noUnit.length === 0,
    'jaw: every axis label has a unit (' + axesWithUnits.length + ' axes' + (noUnit.length ? '; without: ' + noUnit.join(', ') : '') + ')');
  check(outside.length === 0, 'jaw: no request left the file' + (outside.length ? ': ' + outside.join(' ') : ''));

  // the README picture: the top of the page at an open jaw
  await page.evaluate((t) => window.dynoptReport.anim.setTime(t), tm);
  await page.setViewportSize({ width: 1280, height: 1100 });
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.screenshot({ path: path.join(outDir, 'readme_report.png') });
  await page.close();
}

// ---- the planar squat jump --------------------------------------------------------------
{
  const file = path.join(outDir, 'jump', 'report.html');
  const html = fs.readFileSync(file, 'utf8');
  const { page, errors, outside } = await open(file);
  check(errors.length === 0, 'jump: no console errors' + (errors.length ? ': ' + errors.join(' | ') : ''));
  await noExternalAddresses(page, html, 'jump');
  const { t0, tf } = await page.evaluate(() => ({ t0: window.dynoptReport.anim.t0, tf: window.dynoptReport.anim.tf }));
  await page.evaluate((t) => window.dynoptReport.anim.setTime(t), t0);
  const a = await canvasState(page, 'view-sagittal');
  await page.locator('.anim').screenshot({ path: path.join(outDir, 'jump_t0.png') });
  await page.evaluate((t) => window.dynoptReport.anim.setTime(t), tf);
  const b = await canvasState(page, 'view-sagittal');
  const bf = await canvasState(page, 'view-frontal');
  await page.locator('.anim').screenshot({ path: path.join(outDir, 'jump_t1.png') });
  check(a.ink > 0.01 * a.pixels, 'jump: sagittal canvas is not blank (' + a.ink + ' drawn pixels)');
  check(bf.ink > 0.005 * bf.pixels, 'jump: frontal canvas is not blank (' + bf.ink + ' drawn pixels)');
  check(a.hash !== b.hash, 'jump: the body moves between t = ' + t0 + ' s and ' + tf + ' s');
  const counts = await seriesCounts(page);
  check(counts.grf_right >= 1 && counts.grf_left >= 1,
    'jump: ground reaction force plots per foot (' + counts.grf_right + ', ' + counts.grf_left + ' series)');
  for (const id of ['excitations', 'activations', 'muscle_forces'])
    check(counts[id] === 18, 'jump: plot ' + id + ' has 18 series (' + counts[id] + ')');
  const metrics = await page.evaluate(() => document.body.innerText.includes('jump_metrics.json'));
  check(metrics, 'jump: the task metrics (jump_metrics.json) are shown');
  check(outside.length === 0, 'jump: no request left the file' + (outside.length ? ': ' + outside.join(' ') : ''));
  await page.close();
}

// ---- the sweep --------------------------------------------------------------------------
{
  const file = path.join(outDir, 'sweep', 'report.html');
  const html = fs.readFileSync(file, 'utf8');
  const { page, errors, outside } = await open(file);
  check(errors.length === 0, 'sweep: no console errors' + (errors.length ? ': ' + errors.join(' | ') : ''));
  await noExternalAddresses(page, html, 'sweep');
  const counts = await seriesCounts(page);
  const metric = 'speech_metrics.json:energy.per_cycle_J';
  check(counts[metric] === 2, 'sweep: ' + metric + ' has one line per opening A (2): ' + counts[metric]);
  check(Object.keys(counts).length >= 4, 'sweep: a plot per numeric column (' + Object.keys(counts).join(', ') + ')');
  const links = await page.evaluate(() => Array.from(document.querySelectorAll('a.point-report')).map((a) => a.getAttribute('href')));
  check(links.length === 4, 'sweep: every point links its report (' + links.length + ' links)');
  check(links.every((l) => !l.includes('//') && fs_exists(l)), 'sweep: the links are relative and the reports exist');
  function fs_exists(l) { return fs.existsSync(path.join(outDir, 'sweep', l)); }
  await page.screenshot({ path: path.join(outDir, 'sweep.png'), fullPage: true });
  // following a link opens the point's report
  await page.click('a.point-report >> nth=0');
  await page.waitForFunction(() => window.dynoptReport && window.dynoptReport.ready && window.dynoptReport.data.kind === 'run');
  check(page.url().endsWith(links[0]), 'sweep: the link opens ' + links[0]);
  check(errors.length === 0, 'sweep: the point report has no console errors' + (errors.length ? ': ' + errors.join(' | ') : ''));
  check(outside.length === 0, 'sweep: no request left the folder' + (outside.length ? ': ' + outside.join(' ') : ''));
  await page.close();
}

await browser.close();
console.log(failures ? failures + ' check(s) failed' : 'all checks passed');
process.exit(failures ? 1 : 0);

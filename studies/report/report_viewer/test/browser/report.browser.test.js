// dhsim's report.html in Debian's Chromium, headless, opened from file:// as a user opens it.
//
// DHSIM_REPORT_GAIT: a `dhsim gait` result folder (with its report.html);
// DHSIM_REPORT_SWEEP: a `dhsim sweep` folder whose cases wrote their reports.
// ctest makes both (tests/studies/CMakeLists.txt) before it runs this file.

import assert from 'node:assert/strict';
import { readdirSync, statSync, existsSync } from 'node:fs';
import { join, relative } from 'node:path';
import { after, before, describe, test } from 'node:test';
import { pathToFileURL } from 'node:url';

import { launchChromium, openPage } from './chromium.js';

const GAIT = process.env.DHSIM_REPORT_GAIT;
const SWEEP = process.env.DHSIM_REPORT_SWEEP;
const BACKGROUND = [0xf4, 0xf6, 0xf8];

function filesUnder(dir, root = dir) {
  const files = [];
  for (const name of readdirSync(dir)) {
    if (name.startsWith('.')) continue;
    const path = join(dir, name);
    if (statSync(path).isDirectory()) files.push(...filesUnder(path, root));
    else files.push(relative(root, path));
  }
  return files;
}

/** The plots a report must show: every SVG, and every PNG without an SVG of the same name. */
function expectedPlots(dir) {
  const files = filesUnder(dir);
  const svg = new Set(files.filter((f) => f.endsWith('.svg')).map((f) => f.slice(0, -4)));
  return files.filter((f) => f.endsWith('.svg') || (f.endsWith('.png') && !svg.has(f.slice(0, -4))));
}

/** Loads `dir`/report.html with every request that is not a file:// one refused and recorded. */
async function openReport(browser, dir) {
  const url = pathToFileURL(join(dir, 'report.html')).href;
  const context = await browser.newContext({ viewport: { width: 1366, height: 768 } });
  const remote = [];
  await context.route('**/*', (route) => {
    if (route.request().url().startsWith('file:')) return route.continue();
    remote.push(route.request().url());
    return route.abort();
  });
  const opened = await openPage(context, url);
  return { ...opened, remote, context };
}

/** Pixels of the canvas that differ from the viewer's background, and those of the avatar's skin. */
function canvasPixels(page, selector) {
  return page.$eval(selector, (canvas, background) => {
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const context = copy.getContext('2d');
    context.drawImage(canvas, 0, 0);
    const { data } = context.getImageData(0, 0, copy.width, copy.height);
    let differing = 0;
    let skin = 0;
    for (let i = 0; i < data.length; i += 4) {
      const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
      if (Math.abs(r - background[0]) + Math.abs(g - background[1]) + Math.abs(b - background[2]) > 24) differing++;
      if (r > g + 12 && g > b + 8 && r - b > 40) skin++;
    }
    return { differing, skin, total: data.length / 4 };
  }, BACKGROUND);
}

/** Each of `plots` (files relative to the folder) is a figure of the page whose image decoded. */
async function assertPlotsShown(page, plots) {
  for (const plot of plots) {
    const width = await page
      .locator(`figure[data-file="${plot}"] img`)
      .evaluate((img) => (img.complete ? img.naturalWidth : 0));
    assert.ok(width > 0, `${plot} is not shown`);
  }
}

/** The page is no wider than its window. */
async function assertNoSidewaysScroll(page) {
  const { scroll, inner } = await page.evaluate(() => ({
    scroll: document.documentElement.scrollWidth,
    inner: window.innerWidth,
  }));
  assert.ok(scroll <= inner, `${scroll} px of page in a ${inner} px window`);
}

describe('the report of a gait', { skip: !GAIT && 'DHSIM_REPORT_GAIT is not set' }, () => {
  let browser;
  let report;
  before(async () => {
    browser = await launchChromium();
    report = await openReport(browser, GAIT);
    await report.page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  });
  after(async () => browser?.close());

  test('loads from file:// with no console error and asks no network', () => {
    assert.deepEqual(report.problems, []);
    assert.deepEqual(report.remote, []);
    assert.equal(
      report.page.url().startsWith('file://'), true);
  });

  test('the 3D canvas shows the person, not a blank background', async () => {
    await report.page.waitForTimeout(300);
    const pixels = await canvasPixels(report.page, '#motion-0 canvas');
    assert.ok(pixels.total > 100000, `canvas of ${pixels.total} pixels`);
    assert.ok(pixels.differing > 0.02 * pixels.total, `only ${pixels.differing} pixels differ from the background`);
    assert.ok(pixels.skin > 1000, `only ${pixels.skin} pixels of the avatar's colour`);
  });

  test('the animation advances: two screenshots apart in time differ, and so does its clock', async () => {
    const canvas = report.page.locator('#motion-0 canvas');
    const clock = report.page.locator('#motion-0 .clock');
    const first = await canvas.screenshot();
    const firstClock = await clock.textContent();
    await report.page.waitForTimeout(600);
    const second = await canvas.screenshot();
    assert.notEqual(await clock.textContent(), firstClock);
    assert.equal(first.equals(second), false, 'the canvas did not change in 0.6 s of playing');
  });

  test('pausing stops it, and the scrubber moves the avatar and the cursor of the plot', async () => {
    const { page } = report;
    const section = page.locator('#motion-0');
    await section.locator('button.play').click();
    assert.equal(await section.locator('button.play').textContent(), 'play');
    const scrub = async (t) => {
      await section.locator('input.scrubber').evaluate((input, value) => {
        input.value = String(value);
        input.dispatchEvent(new Event('input', { bubbles: true }));
      }, t);
      await page.waitForTimeout(150);
      const cursor = section.locator('.motion-plot line.cursor');
      return {
        x: Number(await cursor.getAttribute('x1')),
        plotX: Number(await cursor.getAttribute('data-x')),
        image: await section.locator('canvas').screenshot(),
      };
    };
    const early = await scrub(0.2);
    const later = await scrub(0.45);
    assert.ok(later.x > early.x, `cursor at ${early.x} px, then ${later.x} px`);
    // The plot's x is the stride's time: 0.25 s of the animation later is 0.25 s later on it.
    assert.ok(Math.abs(later.plotX - early.plotX - 0.25) < 1e-6, `${early.plotX} -> ${later.plotX}`);
    assert.equal(early.image.equals(later.image), false, 'the avatar did not move with the scrubber');
    // Paused: the picture holds still.
    await page.waitForTimeout(400);
    assert.equal((await section.locator('canvas').screenshot()).equals(later.image), true);
    // The speed control is there, with real time among its choices.
    assert.ok((await section.locator('select.speed option').allTextContents()).includes('1x'));
  });

  test('every plot of the folder is on the page, decoded', async () => {
    const plots = expectedPlots(GAIT);
    assert.ok(plots.length >= 5, `plots: ${plots}`);
    await assertPlotsShown(report.page, plots);
    assert.equal(await report.page.locator('figure').count(), plots.length);
  });

  test('fits a laptop screen without scrolling sideways', async () => {
    await assertNoSidewaysScroll(report.page);
  });
});

describe('the report of a sweep', { skip: !SWEEP && 'DHSIM_REPORT_SWEEP is not set' }, () => {
  let browser;
  let report;
  before(async () => {
    browser = await launchChromium();
    report = await openReport(browser, SWEEP);
    await report.page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  });
  after(async () => browser?.close());

  test('loads with no console error, its plots shown, within the laptop screen\'s width', async () => {
    assert.deepEqual(report.problems, []);
    assert.deepEqual(report.remote, []);
    const plots = expectedPlots(join(SWEEP, 'plots')).map((p) => `plots/${p}`);
    assert.ok(plots.length > 0);
    await assertPlotsShown(report.page, plots);
    await assertNoSidewaysScroll(report.page);
  });

  test('a click on a column sorts the cases by it, a second click the other way', async () => {
    const table = report.page.locator('table.sweep');
    const headers = await table.locator('thead th').allTextContents();
    const column = headers.findIndex((h) => h.startsWith('joint_displacement'));
    assert.ok(column >= 0, `columns: ${headers}`);
    const values = async () =>
      (await table.locator(`tbody tr td:nth-child(${column + 1})`).evaluateAll((cells) =>
        cells.map((c) => Number(c.dataset.sort))));
    const header = table.locator('thead th').nth(column);
    await header.click();
    const ascending = await values();
    assert.ok(ascending.length >= 2);
    assert.deepEqual(ascending, [...ascending].sort((a, b) => a - b));
    await header.click();
    const descending = await values();
    assert.deepEqual(descending, [...ascending].reverse());
    assert.equal(await header.getAttribute('aria-sort'), 'descending');
  });

  test("every case links to its own report, which opens without errors", async () => {
    const links = await report.page.locator('table.sweep tbody a').evaluateAll((as) =>
      as.map((a) => a.getAttribute('href')));
    const rows = await report.page.locator('table.sweep tbody tr').count();
    assert.equal(links.length, rows);
    for (const link of links) assert.ok(existsSync(join(SWEEP, link)), link);
    const first = await openReport(browser, join(SWEEP, links[0], '..'));
    await first.page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
    assert.deepEqual(first.problems, []);
    assert.equal(await first.page.locator('#motion-0 canvas').count(), 1);
    await first.context.close();
  });
});

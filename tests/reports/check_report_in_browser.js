#!/usr/bin/env node
// Opens generated perceptbench pages in headless Chromium (Debian `chromium`) through playwright-core
// and fails when a page logs a console error, throws, tries the network, or leaves a chart container
// (<div data-chart>) without a rendered <svg> or <canvas>.
//
// Usage: node check_report_in_browser.js [--assets DIR] [--chromium PATH] PAGE.html...
//   --assets    folder holding node_modules/playwright-core (default: reports/assets of this checkout)
//   --chromium  browser binary (default /usr/bin/chromium)
// Exit codes: 0 all pages fine, 1 a check failed, 77 skipped (no chromium or no playwright-core),
// 2 bad usage.
'use strict';

const fs = require('fs');
const os = require('os');
const path = require('path');
const { pathToFileURL } = require('url');

const SKIP = 77;

function parseArgs(argv) {
  const opts = { assets: path.resolve(__dirname, '../../reports/assets'), chromium: '/usr/bin/chromium', pages: [] };
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--assets') opts.assets = argv[++i];
    else if (argv[i] === '--chromium') opts.chromium = argv[++i];
    else opts.pages.push(argv[i]);
  }
  // CMake passes the node_modules folder itself; accept both.
  if (path.basename(opts.assets) === 'node_modules') opts.assets = path.dirname(opts.assets);
  return opts;
}

async function checkPage(context, file) {
  const problems = [];
  const page = await context.newPage();
  page.on('console', (msg) => {
    if (msg.type() === 'error') problems.push(`console error: ${msg.text()}`);
  });
  page.on('pageerror', (err) => problems.push(`page error: ${err.message}`));
  // The page must be self-contained: any request other than the page itself is a failure.
  const url = pathToFileURL(path.resolve(file)).href;
  await page.route('**/*', (route) => {
    const u = route.request().url();
    if (u === url) return route.continue();
    problems.push(`network request: ${u}`);
    return route.abort();
  });
  await page.goto(url, { waitUntil: 'load', timeout: 60000 });
  try {
    await page.waitForFunction(() => document.body && document.body.hasAttribute('data-charts'), null,
                               { timeout: 60000 });
  } catch (e) {
    problems.push('charts did not settle within 60 s (no data-charts attribute on <body>)');
  }
  const result = await page.evaluate(() => {
    const charts = Array.from(document.querySelectorAll('[data-chart]')).map((el) => {
      const g = el.querySelector('svg, canvas');
      const box = g ? g.getBoundingClientRect() : { width: 0, height: 0 };
      const marks = g && g.tagName.toLowerCase() === 'svg' ? g.querySelectorAll('path, rect, line, text').length : 1;
      return { id: el.id, kind: el.getAttribute('data-chart'), tag: g ? g.tagName.toLowerCase() : null,
               width: box.width, height: box.height, marks };
    });
    return { state: document.body.getAttribute('data-charts'), charts };
  });
  if (result.state === 'unavailable') {
    problems.push('the chart library was not embedded in pb_reports (npm ci in reports/assets, then rebuild)');
  } else if (result.state !== 'done') {
    problems.push(`chart driver finished with state "${result.state}"`);
  }
  for (const c of result.charts) {
    if (!c.tag) problems.push(`chart ${c.id} (${c.kind}) has no <svg> or <canvas>`);
    else if (!(c.width > 0 && c.height > 0)) problems.push(`chart ${c.id} (${c.kind}) rendered empty (${c.width}x${c.height})`);
    else if (c.marks === 0) problems.push(`chart ${c.id} (${c.kind}) has no marks`);
  }
  await page.close();
  return { problems, charts: result.charts.length };
}

async function main() {
  const opts = parseArgs(process.argv.slice(2));
  if (opts.pages.length === 0) {
    console.error('usage: check_report_in_browser.js [--assets DIR] [--chromium PATH] PAGE.html...');
    return 2;
  }
  if (!fs.existsSync(opts.chromium)) {
    console.log(`SKIPPED: no browser at ${opts.chromium} (install Debian chromium: scripts/setup.sh)`);
    return SKIP;
  }
  let chromium;
  try {
    ({ chromium } = require(path.join(opts.assets, 'node_modules', 'playwright-core')));
  } catch (e) {
    console.log(`SKIPPED: playwright-core not found under ${opts.assets}/node_modules (run npm ci there)`);
    return SKIP;
  }
  for (const p of opts.pages) {
    if (!fs.existsSync(p)) {
      console.error(`FAIL: ${p} does not exist`);
      return 1;
    }
  }
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'pb-chromium-'));
  let context;
  let failed = 0;
  try {
    context = await chromium.launchPersistentContext(userDataDir, {
      executablePath: opts.chromium,
      headless: true,
      args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
             '--disable-background-networking', '--disable-component-update', '--disable-sync'],
      timeout: 60000,
    });
    for (const p of opts.pages) {
      const { problems, charts } = await checkPage(context, p);
      if (problems.length) {
        failed++;
        console.log(`FAIL ${p}: ${charts} chart(s)`);
        for (const msg of problems) console.log(`  - ${msg}`);
      } else {
        console.log(`ok   ${p}: ${charts} chart(s) rendered, no errors`);
      }
    }
  } finally {
    if (context) await context.close();
    fs.rmSync(userDataDir, { recursive: true, force: true });
  }
  console.log(`${opts.pages.length - failed} passed, ${failed} failed`);
  return failed ? 1 : 0;
}

main().then((code) => process.exit(code), (err) => {
  console.error(`FAIL: ${err && err.stack ? err.stack : err}`);
  process.exit(1);
});

#!/usr/bin/env node
// Opens generated perceptbench pages in headless Chromium (Debian `chromium`) through playwright-core
// and fails when a page logs a console error, throws, tries the network, or leaves a chart container
// (<div data-chart>) without a rendered <svg> or <canvas>. A report.html or index.html must also state
// the run size in a banner (.size-banner[data-size]), show a verdict for every claim (index: a "claims"
// column of verdict badges; report: where its summary.json beside it lists claims, a Claims table with a
// "verdict" column holding one verdict per claim, and no Claims table where it lists none; without a
// summary.json, a Claims table on the page must have the column), grey and label every
// published-vs-ours row of a quick run, and print no number with more than four significant digits
// outside the raw records (<code>, <pre>, .raw: provenance, hashes, ids). A report with metrics shows
// them as method x metric tables (table.metric-grid, or table.metric-list for names without a method);
// a report with a head-to-head section (#head-to-head; required for a page under a folder named
// *head_to_head*) has a paired-tests table whose "p" and "p (Holm)" columns hold numbers in [0, 1].
// Images (a gallery's thumbnails) may load from the page's own folder and must load.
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
  const folder = url.slice(0, url.lastIndexOf('/') + 1);
  await page.route('**/*', (route) => {
    const u = route.request().url();
    if (u === url) return route.continue();
    if (route.request().resourceType() === 'image' && u.startsWith(folder)) return route.continue();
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
    const brokenImages = Array.from(document.images).filter((img) => !(img.complete && img.naturalWidth > 0))
                             .map((img) => img.getAttribute('src'));
    return { state: document.body.getAttribute('data-charts'), charts, brokenImages };
  });
  for (const src of result.brokenImages) problems.push(`image ${src} did not load`);
  const base = path.basename(file);
  if (base === 'report.html' || base === 'index.html') {
    for (const msg of await checkForPeople(page, base === 'index.html', claimsOf(file))) problems.push(msg);
  }
  if (base === 'report.html') {
    const wantHeadToHead = path.basename(path.dirname(path.resolve(file))).includes('head_to_head');
    for (const msg of await checkMetricTablesAndHeadToHead(page, wantHeadToHead)) problems.push(msg);
  }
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

// Significant digits of a number as printed: leading zeros never count, trailing zeros of a whole
// number neither ("19100" has 3).
function significantDigits(text) {
  const mantissa = text.replace(/^[-+\u2212]/, '').replace(/e[-+]?\d+$/i, '');
  let digits = mantissa.replace('.', '').replace(/^0+/, '');
  if (!mantissa.includes('.')) digits = digits.replace(/0+$/, '');
  return digits.length;
}

// How many claims the report's summary.json (beside report.html) lists; null without a summary.json.
function claimsOf(file) {
  const summary = path.join(path.dirname(path.resolve(file)), 'summary.json');
  if (path.basename(file) !== 'report.html' || !fs.existsSync(summary)) return null;
  const claims = JSON.parse(fs.readFileSync(summary, 'utf8')).claims;
  return Array.isArray(claims) ? claims.length : 0;
}

// The size banner, the verdicts, quick runs' greyed rows and numbers for people (see the header).
// expectedClaims: the report's claims per its summary.json, null when unknown (see the header).
async function checkForPeople(page, isIndex, expectedClaims) {
  const found = await page.evaluate((isIndex) => {
    const skip = 'script, style, code, pre, .raw';
    const numbers = [];
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      if (n.parentElement && n.parentElement.closest(skip)) continue;
      // A number not glued to letters or other digits (ids such as "view=17" or "e001" are not numbers).
      const re = /(?<![\w.])[-+\u2212]?\d+(?:\.\d+)?(?:e[-+]?\d+)?(?![\w.])/gi;
      for (const m of n.textContent.matchAll(re)) numbers.push(m[0]);
    }
    const banner = document.querySelector('.size-banner[data-size]');
    const size = banner ? banner.getAttribute('data-size') : null;
    let verdicts = [];
    let verdictColumn = false;
    let claimsTable = false;
    if (isIndex) {
      verdictColumn = Array.from(document.querySelectorAll('table.dashboard th'))
                          .some((th) => th.textContent.startsWith('claims'));
      verdicts = Array.from(document.querySelectorAll('[data-verdict]')).map((e) => e.textContent);
    } else {
      const table = document.querySelector('table.claims');
      claimsTable = table !== null;
      if (table) {
        const heads = Array.from(table.querySelectorAll('th')).map((th) => th.textContent);
        const col = heads.indexOf('verdict');
        verdictColumn = col >= 0;
        verdicts = Array.from(table.querySelectorAll('tr')).slice(1).map((tr) => tr.children[col].textContent);
      }
    }
    const published = Array.from(document.querySelectorAll('table.published tr')).slice(1);
    const ungreyed = published.filter((tr) => !tr.classList.contains('smoke') ||
                                              !tr.textContent.includes('smoke configuration, not comparable')).length;
    const smokeRows = document.querySelectorAll('tr.smoke').length;
    return { numbers, size, verdictColumn, claimsTable, verdicts, published: published.length, ungreyed, smokeRows };
  }, isIndex);
  const problems = [];
  if (!found.size) problems.push('no size banner (.size-banner[data-size])');
  if (isIndex) {
    if (!found.verdictColumn) problems.push('no verdict column');
  } else if (expectedClaims === null) {
    if (found.claimsTable && !found.verdictColumn) problems.push('a Claims table without a verdict column');
  } else if (expectedClaims > 0) {
    if (!found.verdictColumn) problems.push(`no verdict column for the ${expectedClaims} claim(s) of summary.json`);
    else if (found.verdicts.length !== expectedClaims) {
      problems.push(`${found.verdicts.length} verdict(s) for the ${expectedClaims} claim(s) of summary.json`);
    }
  } else if (found.claimsTable) {
    problems.push('a Claims table, but summary.json lists no claims');
  }
  for (const v of found.verdicts) {
    if (!['confirmed', 'refuted', 'inconclusive'].includes(v)) problems.push(`verdict "${v}" is not one of confirmed/refuted/inconclusive`);
  }
  if (found.verdictColumn && found.verdicts.length === 0) problems.push('the verdict column is empty');
  if (found.size === 'quick') {
    if (!isIndex && found.ungreyed > 0) problems.push(`${found.ungreyed} published-vs-ours row(s) of a quick run not greyed and labelled`);
    if (isIndex && found.smokeRows === 0) problems.push('a quick run\'s rows are not greyed in the index');
  }
  const long = found.numbers.filter((n) => significantDigits(n) > 4);
  if (long.length) problems.push(`${long.length} number(s) with more than four significant digits, e.g. ${long.slice(0, 5).join(', ')}`);
  return problems;
}

// The method x metric tables and the head-to-head's p-value columns (see the header).
async function checkMetricTablesAndHeadToHead(page, wantHeadToHead) {
  const found = await page.evaluate(() => {
    const metricRows = document.querySelectorAll('details.metric-details tr').length;
    const grids = document.querySelectorAll('table.metric-grid, table.metric-list').length;
    const section = document.getElementById('head-to-head') !== null;
    const table = document.querySelector('table.head-to-head-tests');
    let pColumns = [];
    let pCells = [];
    if (table) {
      const heads = Array.from(table.querySelectorAll('tr:first-child th')).map((th) => th.textContent.trim());
      pColumns = ['p', 'p (Holm)'].map((name) => heads.indexOf(name));
      for (const tr of Array.from(table.querySelectorAll('tr')).slice(1)) {
        for (const col of pColumns) if (col >= 0) pCells.push(tr.children[col].textContent.trim());
      }
    }
    return { metricRows, grids, section, hasTable: table !== null, pColumns, pCells };
  });
  const problems = [];
  if (found.metricRows > 1 && found.grids === 0) problems.push('metrics without a method x metric table');
  if (wantHeadToHead && !found.section) problems.push('no head-to-head section (#head-to-head)');
  if (found.section) {
    if (!found.hasTable) problems.push('head-to-head without a paired-tests table');
    else if (found.pColumns.some((c) => c < 0)) problems.push('head-to-head tests lack a "p" or "p (Holm)" column');
    else if (found.pCells.length === 0) problems.push('head-to-head tests table is empty');
    const bad = found.pCells.filter((t) => !(Number(t) >= 0 && Number(t) <= 1));
    if (bad.length) problems.push(`p-values that are not numbers in [0, 1]: ${bad.slice(0, 5).join(', ')}`);
  }
  return problems;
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

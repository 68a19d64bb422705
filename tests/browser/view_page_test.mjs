// The real-browser test of `rubble view` (ctest label `browser`): Debian's headless Chromium,
// driven by playwright-core, loads the page a real `rubble view RUN` serves, moves the slider,
// switches the colour mode, and checks the screenshots: the picture changed where it should, and
// in "large / small" mode every large grain is the colormap's blue where the server says it is,
// every small grain its red.
//
//   node view_page_test.mjs RUBBLE RUN OUT_DIR ASSET_DIR
//
// Writes OUT_DIR/view_size.png, view_last.png, view_population.png (the README's screenshot is
// one of these). Exits non-zero with the reason on the first failed check.

import {spawn} from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import {chromium} from 'playwright-core';
import {PNG} from 'pngjs';

const [rubble, run, outDir, assets] = process.argv.slice(2);
if (!rubble || !run || !outDir || !assets) {
  console.error('usage: node view_page_test.mjs RUBBLE RUN OUT_DIR ASSET_DIR');
  process.exit(2);
}
fs.mkdirSync(outDir, {recursive: true});

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures++;
}

// The server: a free port; its first line is the URL with the token.
const server = spawn(rubble, ['view', run, '--port', '0', '--out', path.join(outDir, 'saved')],
                     {stdio: ['ignore', 'pipe', 'inherit']});
const url = await new Promise((resolve, reject) => {
  let text = '';
  const timer = setTimeout(() => reject(new Error('rubble view printed no URL in 20 s')), 20000);
  server.stdout.on('data', (chunk) => {
    text += chunk;
    const m = text.match(/open (http:\/\/\S+)/);
    if (m) { clearTimeout(timer); resolve(m[1]); }
  });
  server.on('exit', (code) => reject(new Error(`rubble view exited with ${code}`)));
});

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  // This machine's network is closed: Chromium must not try to reach anything but the server.
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
try {
  const page = await browser.newPage({viewport: {width: 1280, height: 800}, deviceScaleFactor: 1});
  page.on('pageerror', (e) => check(false, `no script error on the page (${e.message})`));
  const ready = async (frame) => page.waitForFunction(
      (f) => document.body.dataset.frameState === 'ready' && (f === null || document.body.dataset.frame === String(f)),
      frame, {timeout: 20000});
  await page.goto(url);
  await ready(0);
  const stage = await page.locator('#stage').boundingBox();
  const shot = async (name) => {
    const file = path.join(outDir, name);
    await page.screenshot({path: file});
    return PNG.sync.read(fs.readFileSync(file));
  };
  const first = await shot('view_size.png');
  check(!page.url().includes('token='), 'the token is dropped from the address bar');
  check((await page.textContent('#where')).startsWith('quake 0'), 'the page starts at quake 0');
  // A reload (the address bar no longer holds the token): the cookie lets the page back in.
  await page.reload();
  await ready(0);
  check((await page.textContent('#where')).startsWith('quake 0'), 'a reloaded page shows its frame');

  // The slider to its end: the last recorded frame.
  const count = await page.evaluate(() => Number(document.getElementById('slider').max) + 1);
  await page.locator('#slider').focus();
  await page.keyboard.press('End');
  await ready(count - 1);
  const last = await shot('view_last.png');
  const where = await page.textContent('#where');
  check(/^quake [1-9]/.test(where), `the slider moved to a later quake ("${where}")`);
  check(changedPixels(first, last, stage) > 0.05, 'the picture changed with the frame');

  // The Ψ(n) plot: a click at quake 2 goes to quake 2's period end, and the plot marks it.
  const psiBox = await page.locator('#psi').boundingBox();
  const target = await page.evaluate(() => {
    const {c, x0, x1} = plotBox();
    const quake = 2, x = x0 + (x1 - x0) * quake / plotRange().qMax;
    const index = frames().findIndex((f) => f[0] === quake && f[2] === 1);
    return {x: x * c.getBoundingClientRect().width / c.width, index};
  });
  const psiBefore = await shot('view_psi_before.png');
  await page.mouse.click(psiBox.x + target.x, psiBox.y + psiBox.height / 2);
  await ready(target.index);
  check((await page.textContent('#where')).startsWith('quake 2 ·'),
        `a click on the Ψ plot at quake 2 shows quake 2's period end ("${await page.textContent('#where')}")`);
  const psiAfter = await shot('view_psi_after.png');
  // The orange marker (#e67e22, smoothed) moved to quake 2's column.
  const orange = (png) => {
    let n = 0;
    for (let y = Math.ceil(psiBox.y) + 10; y < psiBox.y + psiBox.height - 25; y++) {
      const p = pixel(png, Math.round(psiBox.x + target.x), y);
      if (p[0] > 200 && p[1] > 90 && p[1] < 190 && p[0] - p[2] > 100) n++;
    }
    return n;
  };
  check(orange(psiBefore) < 5 && orange(psiAfter) > 20,
        `the plot marks the quake shown in orange (quake 2's column: ${orange(psiBefore)} px before, ${orange(psiAfter)} after)`);
  check(changedPixels(psiBefore, psiAfter, stage) > 0.01, 'the picture changed with the click');
  await page.locator('#slider').focus();
  await page.keyboard.press('End');
  await ready(count - 1);

  // Colour by population: large grains blue, small red, where the server says they are.
  await page.selectOption('#color', 'population');
  await page.waitForFunction(() => document.body.dataset.frameState === 'loading' ||
                                   document.getElementById('frame').dataset.url, null);
  await ready(count - 1);
  const pop = await shot('view_population_jpeg.png');
  // Where the server put each grain in the frame shown: the same query, asked for positions.
  const grains = await page.evaluate(async () => {
    const r = await fetch('/api/grains?' + document.body.dataset.query);
    return r.json();
  });
  const [red, blue] = colormapEnds(path.join(assets, 'colormaps', 'redblue.txt'));
  // JPEG frames (the default): every grain centre nearer its population's colour than the other.
  let nearer = 0, largeBlueBefore = 0, large = 0;
  for (const [x, y, r, isLarge] of grains.frames[0].grains) {
    const p = pixel(pop, Math.floor(stage.x + x), Math.floor(stage.y + y));
    const [want, other] = isLarge ? [blue, red] : [red, blue];
    if (worst(p, want) < worst(p, other)) nearer++;
    if (isLarge) {
      large++;
      if (near(pixel(last, Math.floor(stage.x + x), Math.floor(stage.y + y)), blue, 12)) largeBlueBefore++;
    }
  }
  const n = grains.frames[0].grains.length;
  check(nearer === n, `JPEG frame: every grain takes its population's colour (${nearer}/${n})`);
  check(largeBlueBefore / large < 0.5,
        `coloured by size, most large grains were not that blue (${largeBlueBefore}/${large})`);
  // Lossless frames: the colours themselves, within 6/255, large blue and small red.
  await page.check('#lossless');
  await page.waitForFunction(() => document.body.dataset.query.includes('fmt=png'), null, {timeout: 20000});
  await ready(count - 1);
  const exact = await shot('view_population.png');
  let largeRight = 0, smallRight = 0, small = 0;
  for (const [x, y, r, isLarge] of grains.frames[0].grains) {
    if (!isLarge) small++;
    if (near(pixel(exact, Math.floor(stage.x + x), Math.floor(stage.y + y)), isLarge ? blue : red))
      isLarge ? largeRight++ : smallRight++;
  }
  check(largeRight / large > 0.98, `PNG frame: large grains are blue (${largeRight}/${large})`);
  check(smallRight / small > 0.98, `PNG frame: small grains are red (${smallRight}/${small})`);
  check(changedPixels(last, pop, stage) > 0.05, 'the colour mode changed the picture');
} finally {
  await browser.close();
  server.kill('SIGINT');
}
console.log(failures ? `${failures} check(s) failed` : 'all checks passed');
process.exit(failures ? 1 : 0);

// The sRGB bytes of a colormap table's first and last stops (t = 0 and t = 1).
function colormapEnds(file) {
  const stops = fs.readFileSync(file, 'utf8').split('\n')
      .filter((l) => /^[0-9.]+\s/.test(l.trim()))
      .map((l) => l.trim().split(/\s+/).slice(1, 4).map((v) => Math.round(255 * Number(v))));
  return [stops[0], stops[stops.length - 1]];
}

function pixel(png, x, y) {
  const i = 4 * (y * png.width + x);
  return [png.data[i], png.data[i + 1], png.data[i + 2]];
}
// Within `tolerance` in each channel.
function near(a, b, tolerance = 6) { return a.every((v, k) => Math.abs(v - b[k]) <= tolerance); }
function worst(a, b) { return Math.max(...a.map((v, k) => Math.abs(v - b[k]))); }
// Fraction of the stage's pixels that differ between two screenshots.
function changedPixels(a, b, box) {
  let changed = 0, all = 0;
  for (let y = Math.ceil(box.y); y < box.y + box.height; y += 2)
    for (let x = Math.ceil(box.x); x < box.x + box.width; x += 2) {
      all++;
      if (!near(pixel(a, x, y), pixel(b, x, y))) changed++;
    }
  return changed / all;
}

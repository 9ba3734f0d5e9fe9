// The web page in a real browser (headless Chromium driven by playwright-core): every
// command of a corpus, run through the page by its deep link, gives the bytes and exit
// status the native binary gives; the picture's axes are where the rotation puts them; a
// question typed with the keyboard runs, and its link reproduces it. Reports the page's
// load time and takes the README's screenshot.
//   node check_web.js WEB_DIR ORIENT PLAYWRIGHT_DIR
'use strict';
const http = require('http');
const fs = require('fs');
const path = require('path');
const { spawnSync } = require('child_process');
const [webDir, orient, playwrightDir] = process.argv.slice(2);
const { chromium } = require(path.join(playwrightDir, 'node_modules', 'playwright-core'));
const { words } = require(path.join(webDir, 'orient-web.js'));

// Every command, presets, a check verdict each way, explain, streams in each format,
// usage errors and bad records.
const csv = 'frame,alpha,beta,gamma\n1,0,0,90\n2,30,45,60\n3,x,0,0\n4,10,20,30\n';
const corpus = [
  ['--version', ''], ['euler2quat 30 45 60', ''], ['euler2quat 45 45 45', ''], ['quat2mat 1 0 0 0', ''],
  ['euler2mat --order XYZ 90 90 0', ''], ['mat2euler 0 -1 0 1 0 0 0 0 1', ''], ['quat2axis 0.7071 0 0 0.7071', ''],
  ['axis2rotvec 0 0 1 90', ''], ['rotvec2euler --radians 0 0 1.5707963267948966', ''],
  ['convert --from euler --to all 10 20 30', ''], ['convert --from euler --to quat --preset blender 0.5 0.2 0.1', ''],
  ['convert --from euler --to euler --preset blender --to-preset three 10 20 30', ''],
  ['convert --from quat --to mat --4x4 --row-vectors 0.5 0.5 0.5 0.5', ''],
  ['compose 0 1 0 0  0 0 1 0', ''], ['compose --from euler --to quat 0 0 90 90 0 0', ''],
  ['inverse --from euler 10 20 30', ''], ['rotate 0.7071067811865476 0 0 0.7071067811865476 1 0 0', ''],
  ['interp --from euler --to quat 0 0 0 90 90 0 --at 0.5', ''], ['interp --method euler --from euler 0 0 0 90 90 0 --at 0.25,0.5', ''],
  ['check --from quat 0.7071 0 0 0.7071 0.7071 0 0 0.7071', ''], ['check --from quat 1 0 0 0 0.7071 0 0 0.7071', ''],
  ['check --from mat 0 -1 0 1 0 0 0 0 1 0 1 0 -1 0 0 0 0 1', ''], ['identify --from quat 0.7071 0 0 0.7071 0.7071 0 0 -0.7071', ''],
  ['explain euler2quat 30 45 60', ''], ['explain convert --from quat --to euler 0.5 0.5 0.5 0.5', ''],
  ['presets', ''], ['mean', '1,0,0,0\n0.7071067811865476,0,0,0.7071067811865476\n'],
  ['distance 1 0 0 0 0.7071067811865476 0 0 0.7071067811865476', ''], ['random --seed 7 --count 3', ''],
  ['delta', '1,0,0,0\n0.7071067811865476,0,0,0.7071067811865476\n0,0,0,1\n'],
  ['align 1 0 0 0 1 0  0 1 0 -1 0 0', ''],
  ['euler2quat', csv], ['euler2quat --keep-going', csv], ['euler2quat --output-format jsonl --keep-going', csv],
  ['quat2euler', '{"w":1,"x":0,"y":0,"z":0}\n{"w":0.5,"x":0.5,"y":0.5,"z":0.5}\n'],
  ['euler2quat --header frame,alpha,beta,gamma --headerless-output', '7,0,0,90\n'],
  ['quat2mrp 0.7071067811865476 0 0 0.7071067811865476', ''], ['mrp2euler --order rzyx 0 0 0.5', ''],
  ['convert --from euler --to euler --preset blender --to-preset unreal 10 20 30', ''],
  ['swing-twist --axis z 0.5 0.5 0.5 0.5', ''], ['swing-twist --axis x --from euler --to-twist-angle 90 0 90', ''],
  ['lookat --preset ros 1 2 3', ''], ['lookat --preset ros', 'dx,dy,dz\n0,0,1\n1,1,0\n'],
  ['euler2quat 1 2', ''], ['euler2quat --bogus 1 2 3', ''], ['nope', ''], ['euler2quat --help', ''],
];

// Random rows through every elementary function orient uses (src/core/libm.hpp: sin and
// cos after the exact degree reduction, and in radians after the reduction by pi/2, up to
// 1e22 radians; atan2, hypot), where a system libm would round differently in the browser.
let seed = 12345;
const random = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
const rows = (n, f) => Array.from({ length: n }, f).map((r) => r.join(',')).join('\n') + '\n';
const angles = 'alpha,beta,gamma\n' +
  rows(200, () => [360 * random() - 180, 180 * random() - 90, 360 * random() - 180].map((v) => v.toFixed(4)));
const quats = 'w,x,y,z\n' + rows(200, () => [0, 0, 0, 0].map(() => (2 * random() - 1).toFixed(6)));
const radians = rows(100, (_, k) => [0, 0, 0].map(() => (2 * random() - 1) * 10 ** (k % 23)));
corpus.push(['euler2quat', angles], ['euler2mat --order ZYX', angles], ['euler2axis --order zxz', angles],
  ['quat2euler', quats], ['quat2euler --order ZXZ --radians', quats], ['quat2rotvec', quats],
  ['euler2quat --radians --exact', radians], ['rotvec2quat --exact', radians],
  ['interp --method squad --from euler --dt 0.25', 't,' + angles.split('\n').slice(0, 6).map((r, k) => (k ? k + ',' : '') + r).join('\n')],
  ['random --seed 11 --count 100 --to euler', ''],
  ['explain convert --from quat --to euler 0.1 0.2 0.3 0.927362', '']);

function serve(dir) {
  const types = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm',
    '.png': 'image/png' };
  const server = http.createServer((req, res) => {
    const file = path.join(dir, decodeURIComponent(new URL(req.url, 'http://x').pathname));
    if (!file.startsWith(dir) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) {
      res.writeHead(404);
      res.end();
      return;
    }
    res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
    fs.createReadStream(file).pipe(res);
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

async function result(page) {
  await page.waitForSelector('#output[data-status]', { timeout: 30000 });
  return page.evaluate(() => ({
    stdout: document.getElementById('output').textContent,
    stderr: document.getElementById('errors').textContent,
    status: Number(document.getElementById('output').dataset.status),
  }));
}

(async () => {
  const server = await serve(path.resolve(webDir));
  const base = 'http://127.0.0.1:' + server.address().port + '/index.html';
  const userData = fs.mkdtempSync('/tmp/orient-chromium-');
  const context = await chromium.launchPersistentContext(userData, {
    executablePath: '/usr/bin/chromium', headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--no-first-run'],
  });
  const page = context.pages()[0] || await context.newPage();
  const failures = [];
  const offPage = [];
  page.on('request', (r) => { if (!r.url().startsWith('http://127.0.0.1:') && !r.url().startsWith('data:')) offPage.push(r.url()); });
  page.on('pageerror', (e) => failures.push('page error: ' + e.message));

  // The corpus: the page against the binary, byte for byte.
  let loads = [];
  for (const [line, stdin] of corpus) {
    const native = spawnSync(orient, words(line), { input: stdin, encoding: 'utf8' });
    const url = base + '?args=' + encodeURIComponent(line) + (stdin ? '&stdin=' + encodeURIComponent(stdin) : '');
    const start = Date.now();
    await page.goto(url);
    const web = await result(page);
    loads.push(Number(await page.evaluate(() => document.body.dataset.loadMs)));
    const same = web.status === native.status && web.stderr === native.stderr && web.stdout === native.stdout;
    if (!same) {
      failures.push(`orient ${line}: page ${JSON.stringify(web)}\n  binary ${JSON.stringify({ stdout: native.stdout, stderr: native.stderr, status: native.status })}`);
    }
    if (Date.now() - start > 20000) failures.push(`orient ${line}: took ${Date.now() - start} ms`);
  }
  console.log(`corpus: ${corpus.length - failures.length} of ${corpus.length} commands give the binary's bytes and status`);

  // The picture: a quarter turn about z takes x to y and y to -x; about x, y to z.
  const project = ([x, y, z]) => [90 * (y - x) * Math.sqrt(3) / 2, -90 * (z - (x + y) / 2)];
  for (const [line, ends, axis] of [
    ['euler2quat 0 0 90', { x: [0, 1, 0], y: [-1, 0, 0], z: [0, 0, 1] }, [0, 0, 1]],
    ['euler2mat 90 0 0', { x: [1, 0, 0], y: [0, 0, 1], z: [0, -1, 0] }, [1, 0, 0]],
    ['compose --from euler 0 0 90 90 0 0', { x: [0, 1, 0], y: [0, 0, 1], z: [1, 0, 0] }, null]]) {
    await page.goto(base + '?args=' + encodeURIComponent(line));
    await result(page);
    for (const name of ['x', 'y', 'z']) {
      const drawn = await page.$eval('#axis-' + name, (e) => ({ end: e.dataset.end, x2: Number(e.getAttribute('x2')), y2: Number(e.getAttribute('y2')) }));
      const end = drawn.end.split(' ').map(Number);
      const [px, py] = project(ends[name]);
      const near = end.every((c, k) => Math.abs(c - ends[name][k]) < 1e-12) && Math.abs(drawn.x2 - px) < 1e-9 && Math.abs(drawn.y2 - py) < 1e-9;
      if (!near) failures.push(`${line}: axis ${name} drawn to ${JSON.stringify(drawn)}, expected ${ends[name]} at ${px},${py}`);
    }
    const drawnAxis = await page.$eval('#rotation-axis', (e) => ({ axis: e.dataset.axis, angle: e.dataset.angle }));
    if (axis && (drawnAxis.axis.split(' ').map(Number).some((c, k) => Math.abs(c - axis[k]) > 1e-12) || Number(drawnAxis.angle) !== 90)) {
      failures.push(`${line}: rotation axis ${JSON.stringify(drawnAxis)}, expected ${axis} and 90 degrees`);
    }
  }
  console.log('picture: the drawn axes end where the rotations put them');

  // By keyboard: the values field, Enter; the page's link runs the same question again.
  await page.goto(base);
  await result(page);
  await page.focus('#values');
  await page.keyboard.press('Control+A');
  await page.keyboard.type('0 0 90');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => document.getElementById('output').textContent.startsWith('0.7071067811865476 0 0 0.7071'));
  const typed = await result(page);
  const href = await page.$eval('#link', (e) => e.href);
  await page.goto(href);
  const linked = await result(page);
  if (JSON.stringify(typed) !== JSON.stringify(linked)) failures.push(`the link ${href} gives ${JSON.stringify(linked)}, not ${JSON.stringify(typed)}`);
  await page.screenshot({ path: path.join(webDir, 'screenshot.png'), fullPage: true });
  console.log('keyboard: typed values run on Enter; the page\'s link gives the same result');

  // The form's swing and twist: its axis field makes the command line, which runs as the binary does.
  await page.goto(base);
  await result(page);
  await page.selectOption('#command', 'swing-twist');
  await page.fill('#axis', 'x');
  await page.fill('#values', '0.5 0.5 0.5 0.5');
  await page.selectOption('#from', 'quat');
  await page.waitForFunction(() => document.getElementById('args').value === 'swing-twist --from quat --to quat --axis x 0.5 0.5 0.5 0.5');
  await page.waitForFunction(() => document.getElementById('output').textContent.startsWith('swing'));
  const formed = await result(page);
  const nativeSwing = spawnSync(orient, words('swing-twist --from quat --to quat --axis x 0.5 0.5 0.5 0.5'), { encoding: 'utf8' });
  if (formed.stdout !== nativeSwing.stdout || formed.status !== nativeSwing.status) {
    failures.push(`the form's swing-twist gives ${JSON.stringify(formed)}, the binary ${JSON.stringify(nativeSwing.stdout)}`);
  }
  if (await page.$eval('#axis-label', (e) => e.hidden)) failures.push('the axis field is hidden for swing-twist');
  console.log('form: swing and twist about the axis typed, as the binary writes it');

  if (offPage.length) failures.push('requests off the page: ' + offPage.join(', '));
  loads.sort((a, b) => a - b);
  console.log(`load (navigation to first result, wasm and scripts): median ${loads[loads.length >> 1]} ms, ` +
              `fastest ${loads[0]} ms, slowest ${loads[loads.length - 1]} ms over ${loads.length} loads; ` +
              `orient.wasm ${Math.round(fs.statSync(path.join(webDir, 'orient.wasm')).size / 1024)} KiB`);
  await context.close();
  server.close();
  fs.rmSync(userData, { recursive: true, force: true });
  if (failures.length) {
    console.log(failures.join('\n'));
    process.exit(1);
  }
})().catch((e) => { console.error(e); process.exit(1); });

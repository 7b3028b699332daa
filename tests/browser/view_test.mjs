// The live view in a real browser: Debian's chromium, headless (WebGL through
// SwiftShader), driven by playwright-core. Usage:
//   node view_test.mjs VHUMAN NODE_MODULES [SCREENSHOT.png]
// Exits 0 when every check passes, 1 when one fails, 77 (CTest's skip) when
// there is no chromium to run.
import {existsSync} from 'node:fs';
import {resolve} from 'node:path';
import {createRequire} from 'node:module';
import {startServe, until} from './serve.mjs';

const [vhuman, nodeModules, screenshot] = process.argv.slice(2);
const CHROMIUM = process.env.VH_CHROMIUM || '/usr/bin/chromium';
if (!existsSync(CHROMIUM)) {
  console.log(`skip: no chromium at ${CHROMIUM} (scripts/setup.sh installs Debian's)`);
  process.exit(77);
}
const {chromium} = createRequire(resolve(nodeModules) + '/')('playwright-core');

function check(ok, what) {
  if (!ok) throw new Error('failed: ' + what);
  console.log('ok: ' + what);
}

const dist = (a, b) => Math.hypot(a[0] - b[0], a[2] - b[2]);

const serve = await startServe(vhuman);
const browser = await chromium.launch({
  executablePath: CHROMIUM,
  headless: true,
  // Root in a container has no user namespace for the sandbox; WebGL runs
  // on SwiftShader, the CPU renderer chromium ships.
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
let failed = false;
try {
  const page = await browser.newPage({viewport: {width: 1100, height: 640}});
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(m.text()); });
  page.on('pageerror', (e) => problems.push(String(e)));
  await page.goto(serve.url + '/');

  const state = () => page.evaluate(() => window.vhState);
  await until(async () => { const s = await state(); return s && s.ready && s.frames > 3; }, 30, 'the scene and the first frames');
  let s = await state();
  check(s.errors.length === 0, 'the page started without errors');
  check(s.meshes.ava > 5 && s.meshes.ben > 5, `the scene has the agents' meshes (ava ${s.meshes.ava}, ben ${s.meshes.ben})`);
  check(s.skinned.ava > 0 && s.skinned.ben > 0, `the agents are skinned bodies (ava ${s.skinned.ava}, ben ${s.skinned.ben})`);
  check(s.objects.lamp !== undefined, 'the scene has the lamp');

  const lamp = s.objects.lamp;
  const before = dist(s.agents.ava.root, lamp);
  // The rendered image too: the colour at Ava's Hips on the canvas, now.
  const spot = await page.evaluate(() => window.vhProbe.screenOf('ava'));
  const avaColour = await page.evaluate((p) => window.vhProbe.pixelAt(p), spot);
  await page.fill('#text', 'ava, walk to the lamp');
  await page.press('#text', 'Enter');
  await until(async () => dist((await state()).agents.ava.root, lamp) < before - 1.0, 15,
              'ava to come a metre closer to the lamp');
  s = await state();
  check(true, `ava walks to the lamp (${before.toFixed(2)} m → ${dist(s.agents.ava.root, lamp).toFixed(2)} m)`);
  const colours = await page.evaluate((p) => {
    const now = window.vhProbe.screenOf('ava');
    return {now, there: window.vhProbe.pixelAt(now), left: window.vhProbe.pixelAt(p)};
  }, spot);
  const diff = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  // Where she is now looks like her, where she was looks like something else.
  check(diff(colours.left, avaColour) > diff(colours.there, avaColour) + 30 &&
        Math.hypot(colours.now[0] - spot[0], colours.now[1] - spot[1]) > 20,
        `in the rendered image ava's colour (${avaColour}) moved from pixel ${spot} (now ${colours.left}) ` +
        `to ${colours.now} (${colours.there})`);
  check(s.log.some((l) => l.kind === 'instruction' && l.text.includes('walk to the lamp')), 'the instruction is in the log');
  check(s.log.some((l) => l.agent === 'ava' && /walk to the lamp/.test(l.text)), "ava's narration is in the log");

  await page.fill('#text', 'ava, pick up the cup');
  await page.press('#text', 'Enter');
  const question = await until(async () => (await state()).log.find((l) => l.agent === 'ava' && /Which cup/.test(l.text)), 10,
                               'the clarification question in the log');
  check(true, `ava asks: ${question.text}`);
  await page.fill('#text', 'the blue one');
  await page.press('#text', 'Enter');
  await until(async () => (await state()).log.some((l) => l.agent === 'ava' && /blue cup/.test(l.text)), 10,
              'ava to act on the answer');
  check(true, 'the answer is taken: ava goes for the blue cup');

  // The speed and pause controls reach the simulation.
  await page.selectOption('#speed', '2');
  await until(async () => (await state()).speed === 2, 5, 'speed ×2 in the frames');
  await page.click('#pause');
  await until(async () => (await state()).paused, 5, 'the run to pause');
  // The frame that says "paused" may be drawn a moment after it comes.
  await new Promise((r) => setTimeout(r, 300));
  const t0 = (await state()).t;
  await new Promise((r) => setTimeout(r, 500));
  check((await state()).t === t0, 'paused, the simulated time stands still');
  await page.click('#pause');
  await until(async () => (await state()).t > t0, 5, 'the run to resume');
  check(true, 'resumed, the time moves on');

  if (screenshot) {
    await page.screenshot({path: screenshot});
    console.log('wrote ' + screenshot);
  }
  check(problems.length === 0, 'no console errors' + (problems.length ? ': ' + problems.join(' | ') : ''));
} catch (e) {
  console.log(e.message);
  failed = true;
} finally {
  await browser.close();
  const code = await serve.stop();
  if (code !== 0) {
    console.log(`failed: vhuman serve exited with ${code} on Ctrl-C; stderr: ${serve.errors()}`);
    failed = true;
  } else {
    console.log('ok: vhuman serve stops cleanly on Ctrl-C');
  }
}
process.exit(failed ? 1 : 0);

// A finished run played back in chromium (vhuman serve --replay OUT/):
//   node replay_test.mjs VHUMAN NODE_MODULES STORY WORKDIR [SCREENSHOT.png]
// Runs STORY into WORKDIR, serves the replay and checks: no console errors,
// every agent's meshes, the gaze shifts marked on the timeline, scrubbing
// moves the agents and rebuilds the log, Play plays. 77 without chromium.
import {execFileSync} from 'node:child_process';
import {existsSync} from 'node:fs';
import {resolve} from 'node:path';
import {createRequire} from 'node:module';
import {startServe, until} from './serve.mjs';

const [vhuman, nodeModules, story, work, screenshot] = process.argv.slice(2);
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

execFileSync(vhuman, ['run', story, '--out', work], {stdio: 'ignore'});
const serve = await startServe(vhuman, ['--replay', work]);
const browser = await chromium.launch({
  executablePath: CHROMIUM,
  headless: true,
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
  await until(async () => { const s = await state(); return s && s.ready && s.mode === 'replay'; }, 30, 'the replay to load');
  let s = await state();
  check(s.errors.length === 0, 'the page started without errors');
  for (const name of ['ava', 'ben', 'cleo']) check(s.meshes[name] > 5, `${name}'s meshes are in the scene (${s.meshes[name]})`);
  check(s.marks > 0, `the timeline marks ${s.marks} gaze shifts`);

  const scrub = (t) => page.$eval('#scrub', (el, v) => { el.value = String(v); el.dispatchEvent(new Event('input')); }, t);
  const dist = (a, b) => Math.hypot(a[0] - b[0], a[2] - b[2]);
  await scrub(s.duration);
  await until(async () => (await state()).t === s.duration, 5, 'the end of the run to be drawn');
  const end = await state();
  await scrub(0);
  await until(async () => (await state()).t === 0, 5, 'the start of the run to be drawn');
  const start = await state();
  check(dist(start.agents.ava.root, end.agents.ava.root) > 1,
        `scrubbing moves ava (${dist(start.agents.ava.root, end.agents.ava.root).toFixed(2)} m from start to end)`);
  check(end.log.some((l) => l.kind === 'instruction' && /walk to the table/.test(l.text)) &&
        !start.log.some((l) => l.t > 0.01), 'the log holds the events up to the time shown');

  // The address `vhuman test` prints for a failure opens the run at its time.
  const at = Math.round(s.duration * 50) / 100;
  await page.goto(serve.url + `/#t=${at}`);
  await page.reload();
  await until(async () => { const x = await state(); return x && x.ready && x.mode === 'replay'; }, 30, 'the replay to load again');
  await until(async () => Math.abs((await state()).t - at) < 1e-6, 5, `the run to open at ${at} s`);
  check(true, `#t=${at} opens the run at ${at} s`);

  await page.click('#pause');
  await until(async () => (await state()).t > 0.5, 10, 'Play to move the time on');
  check(true, 'Play plays');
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
    console.log(`failed: vhuman serve --replay exited with ${code} on Ctrl-C`);
    failed = true;
  } else {
    console.log('ok: vhuman serve --replay stops cleanly on Ctrl-C');
  }
}
process.exit(failed ? 1 : 0);

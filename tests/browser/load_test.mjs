// Load test of `vhuman serve` (docs/reliability.md): N viewers stream the
// poses over loopback while K more connect and never read, for a bounded
// time; then the run's real-time figures, each viewer's frame rate and the
// server's resident memory are printed, and the server is stopped with
// Ctrl-C. Usage:
//   node load_test.mjs VHUMAN [--clients 50] [--seconds 30] [--stalled 5]
// Exits 1 if a viewer got no frames or no log lines, the server stopped
// answering, or it did not stop cleanly; the figures themselves are printed,
// not judged (they are wall-clock ones and depend on the machine).
import http from 'node:http';
import net from 'node:net';
import {readFileSync} from 'node:fs';
import {startServe} from './serve.mjs';

const args = process.argv.slice(2);
const vhuman = args[0];
const opt = (name, def) => {
  const i = args.indexOf('--' + name);
  return i > 0 ? Number(args[i + 1]) : def;
};
const CLIENTS = opt('clients', 50);
const SECONDS = opt('seconds', 30);
const STALLED = opt('stalled', 5);

function rssMB(pid) {
  const m = /VmRSS:\s+(\d+) kB/.exec(readFileSync(`/proc/${pid}/status`, 'utf8'));
  return m ? Number(m[1]) / 1024 : NaN;
}

// User + system CPU seconds the process has used (clock ticks of 1/100 s).
function cpuSeconds(pid) {
  const fields = readFileSync(`/proc/${pid}/stat`, 'utf8').split(') ')[1].split(' ');
  return (Number(fields[11]) + Number(fields[12])) / 100;
}

function getJSON(url, body) {
  return new Promise((resolve, reject) => {
    const req = http.request(url, {method: body ? 'POST' : 'GET', headers: {'Content-Type': 'application/json'}}, (res) => {
      let data = '';
      res.on('data', (d) => { data += d; });
      res.on('end', () => resolve({status: res.statusCode, json: JSON.parse(data)}));
    });
    req.on('error', reject);
    req.setTimeout(5000, () => req.destroy(new Error('no answer in 5 s')));
    req.end(body ? JSON.stringify(body) : undefined);
  });
}

const serve = await startServe(vhuman, ['--demo']);
const viewers = [];
for (let i = 0; i < CLIENTS; ++i) {
  const v = {frames: 0, logs: 0, bytes: 0, first: 0, last: 0, tail: ''};
  v.req = http.get(serve.url + '/api/stream', (res) => {
    res.setEncoding('utf8');
    res.on('data', (chunk) => {
      v.bytes += chunk.length;
      // Count event lines; a line split across chunks is joined first.
      const text = v.tail + chunk;
      const cut = text.lastIndexOf('\n');
      v.tail = text.slice(cut + 1);
      for (const line of text.slice(0, cut).split('\n')) {
        if (line === 'event: frame') {
          if (!v.frames) v.first = performance.now();
          ++v.frames;
          v.last = performance.now();
        } else if (line === 'event: log') ++v.logs;
      }
    });
  });
  v.req.on('error', () => {});
  viewers.push(v);
}
// Viewers that ask for the stream and then never read a byte.
const stalled = [];
for (let i = 0; i < STALLED; ++i) {
  const s = net.connect(serve.port, '127.0.0.1', () => s.write('GET /api/stream HTTP/1.1\r\nHost: x\r\n\r\n'));
  s.pause();
  s.on('error', () => {});
  stalled.push(s);
}

const rss = [];
let answered = true;
const start = performance.now();
const cpu0 = cpuSeconds(serve.pid);
for (let s = 0; s < SECONDS; ++s) {
  await new Promise((r) => setTimeout(r, 1000));
  rss.push(rssMB(serve.pid));
  if (s === 1) await getJSON(serve.url + '/api/instruct', {text: 'ben, walk to the lamp'});
  try {
    await getJSON(serve.url + '/api/state');
  } catch {
    answered = false;
  }
}
const wall = (performance.now() - start) / 1000;
const cpu = cpuSeconds(serve.pid) - cpu0;
const {json: st} = await getJSON(serve.url + '/api/state');
for (const v of viewers) v.req.destroy();
for (const s of stalled) s.destroy();
const code = await serve.stop();

const rates = viewers.map((v) => (v.frames > 1 ? (v.frames - 1) / ((v.last - v.first) / 1000) : 0));
const mean = rates.length ? rates.reduce((a, b) => a + b, 0) / rates.length : 0;
const min = rates.length ? Math.min(...rates) : 0;
const rt = st.running_sim / st.scheduled_sim;
const half = rss.slice(Math.floor(rss.length / 2));
console.log(`${CLIENTS} viewers + ${STALLED} stalled for ${wall.toFixed(1)} s (demo story, speed ${st.speed}):`);
console.log(`  simulation: ${st.running_sim.toFixed(2)} s simulated in ${st.scheduled_sim.toFixed(2)} s scheduled ` +
            `(real-time factor ${rt.toFixed(3)}), ${st.slipped.toFixed(2)} s slipped; viewers at the end: ${st.viewers}`);
console.log(`  frames per viewer per second: mean ${mean.toFixed(1)}, min ${min.toFixed(1)}; ` +
            `frames published ${st.frames}; MB received per viewer ${((viewers[0]?.bytes ?? 0) / 1e6).toFixed(1)}`);
console.log(`  server CPU: ${cpu.toFixed(1)} s in ${wall.toFixed(1)} s (${(100 * cpu / wall).toFixed(0)} % of a core)`);
console.log(`  resident memory: ${rss[0].toFixed(1)} MB after 1 s, ${Math.min(...half).toFixed(1)}–${Math.max(...half).toFixed(1)} MB ` +
            `over the second half, ${rss[rss.length - 1].toFixed(1)} MB at the end`);

let ok = true;
const fail = (what) => { console.log('failed: ' + what); ok = false; };
if (viewers.some((v) => v.frames === 0)) fail(`${viewers.filter((v) => v.frames === 0).length} viewers got no frames`);
if (viewers.some((v) => v.logs === 0)) fail('a viewer got no log lines');
if (!answered) fail('the server stopped answering /api/state');
if (code !== 0) fail(`vhuman serve exited with ${code} on Ctrl-C`);
if (ok) console.log('ok: every viewer streamed, the server answered throughout and stopped cleanly on Ctrl-C');
process.exit(ok ? 0 : 1);

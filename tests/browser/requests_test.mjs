// What `vhuman serve` answers to requests a page would not send: paths
// outside its table of assets, malformed or oversized bodies, values out of
// range, commands a page may not run, too many instructions. Each gets a 4xx
// with a message, the file system is never reached, and the server goes on.
//   node requests_test.mjs VHUMAN
import net from 'node:net';
import {existsSync, rmSync} from 'node:fs';
import {startServe} from './serve.mjs';

const serve = await startServe(process.argv[2]);
let ok = true;
function check(cond, what) {
  console.log((cond ? 'ok: ' : 'failed: ') + what);
  ok &&= cond;
}

// A request as raw bytes, so paths reach the server exactly as written.
function raw(text) {
  return new Promise((resolve) => {
    const s = net.connect(serve.port, '127.0.0.1', () => s.write(text));
    let data = '';
    s.on('data', (d) => { data += d; });
    s.on('end', () => resolve(data));
    s.on('error', () => resolve(data));
  });
}
const get = async (path) => {
  const r = await raw(`GET ${path} HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n`);
  return {status: Number(r.split(' ')[1]), body: r.slice(r.indexOf('\r\n\r\n') + 4)};
};
async function post(path, body, headers = {}) {
  const res = await fetch(serve.url + path, {method: 'POST', headers: {'Content-Type': 'application/json', ...headers}, body});
  return {status: res.status, body: await res.text()};
}

try {
  for (const path of ['/../../etc/passwd', '/%2e%2e/%2e%2e/etc/passwd', '/three/../../../../etc/passwd',
                      '/three/build/three.cjs', '/three/package.json', '/web/index.html', '//etc/passwd',
                      '/scene.glb/../../etc/passwd']) {
    const r = await get(path);
    check(r.status === 404 && !r.body.includes('root:') && r.body.includes('"error"'), `GET ${path}: ${r.status}`);
  }
  check((await get('/')).status === 200, 'GET /: 200');
  check((await get('/three/three.core.js')).status === 200, 'GET /three/three.core.js: 200');

  let r = await post('/api/instruct', '{"text": ');
  check(r.status === 400 && r.body.includes('JSON'), `malformed JSON: ${r.status} ${r.body}`);
  r = await post('/api/instruct', '[1, 2]');
  check(r.status === 400, `a JSON array: ${r.status}`);
  r = await post('/api/instruct', '{"text": 5}');
  check(r.status === 400 && r.body.includes('text'), `"text" not a string: ${r.status}`);
  r = await post('/api/instruct', '{"text": "walk to the door", "agent": "zed"}');
  check(r.status === 400 && r.body.includes('zed'), `an unknown agent: ${r.status} ${r.body}`);
  r = await post('/api/instruct', JSON.stringify({text: 'x'.repeat(100000)}));
  check(r.status === 413, `a 100 kB body: ${r.status}`);
  r = await post('/api/instruct', JSON.stringify({text: 'walk '.repeat(4000)}));
  check(r.status === 400 && r.body.includes('bytes long'), `a 20 kB instruction: ${r.status}`);
  const file = `/tmp/vh_requests_test_${process.pid}.json`;
  r = await post('/api/instruct', JSON.stringify({text: `:trace ${file}`}));
  check(r.status === 400 && !existsSync(file), `:trace from the page: ${r.status}, no file written`);
  rmSync(file, {force: true});
  r = await post('/api/instruct', JSON.stringify({text: ':quit'}));
  check(r.status === 400, `:quit from the page: ${r.status}`);
  r = await post('/api/instruct', JSON.stringify({text: ':agents'}));
  check(r.status === 200 && r.body.includes('ava at'), ':agents from the page: 200');
  // BML over HTTP: the body is the block; errors are located in it; its
  // feedback streams with the log.
  const bml = async (body, query = '') => {
    const res = await fetch(serve.url + '/api/bml' + query, {method: 'POST', headers: {'Content-Type': 'application/xml'}, body});
    return {status: res.status, body: await res.text()};
  };
  r = await bml('<bml id="hb"><gaze id="g1" target="lamp" start="0" end="0.5"/></bml>', '?agent=ben');
  check(r.status === 200 && r.body.includes("posted BML block 'hb'"), `BML block: ${r.status} ${r.body}`);
  r = await bml('<bml id="x"><gaze id="g" target="lamp"');
  check(r.status === 400 && r.body.includes('<bml>:1:') && r.body.includes('malformed XML'), `malformed BML: ${r.status} ${r.body}`);
  r = await bml('<bml id="x"/>', '?agent=zed');
  check(r.status === 400 && r.body.includes('zed'), `BML for an unknown agent: ${r.status}`);
  r = await bml('');
  check(r.status === 400, `an empty BML body: ${r.status}`);
  {
    const stream = await fetch(serve.url + '/api/stream');
    const reader = stream.body.getReader();
    const until = Date.now() + 10000;
    let seen = '';
    while (Date.now() < until && !seen.includes('hb:end')) {
      const {value, done} = await reader.read();
      if (done) break;
      seen += new TextDecoder().decode(value);
    }
    await reader.cancel();
    check(seen.includes('hb:start') && seen.includes('hb:g1:end') && seen.includes('hb:end'),
          'the BML block\'s feedback is in the stream');
  }
  for (const body of ['{"speed": 10}', '{"speed": 0.1}', '{"speed": "fast"}', '{"paused": "yes"}', '{}']) {
    r = await post('/api/control', body);
    check(r.status === 400, `control ${body}: ${r.status}`);
  }
  r = await post('/api/control', '{"speed": 0.25}');
  check(r.status === 200 && JSON.parse(r.body).speed === 0.25, 'control {"speed": 0.25}: 200');
  r = await post('/api/nothing', '{}');
  check(r.status === 404, `POST /api/nothing: ${r.status}`);

  // The bucket holds 8 instructions and refills at 4 a second: 30 at once
  // cannot all pass.
  const codes = await Promise.all(Array.from({length: 30}, () =>
    post('/api/instruct', JSON.stringify({text: 'ben, look at the lamp'})).then((x) => x.status)));
  check(codes.includes(429) && codes.includes(200), `30 instructions at once: ${codes.filter((c) => c === 429).length} refused with 429`);

  const state = await (await fetch(serve.url + '/api/state')).json();
  check(state.agents.includes('ava'), 'the server still answers');
} catch (e) {
  check(false, String(e));
}
const code = await serve.stop();
check(code === 0, `stops cleanly on Ctrl-C (exit ${code})`);
process.exit(ok ? 0 : 1);

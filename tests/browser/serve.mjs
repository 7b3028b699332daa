// Starts `vhuman serve` on a free port for a test and stops it with Ctrl-C
// (SIGINT), as a user would; stop() resolves with the exit code.
import {spawn} from 'node:child_process';

export async function startServe(vhuman, args = []) {
  const proc = spawn(vhuman, ['serve', '--port', '0', ...args], {stdio: ['ignore', 'pipe', 'pipe']});
  let out = '';
  let err = '';
  proc.stderr.on('data', (d) => { err += d; });
  const port = await new Promise((resolve, reject) => {
    proc.stdout.on('data', (d) => {
      out += d;
      const m = /(?:live view|replay) on http:\/\/[^:]+:(\d+)\//.exec(out);
      if (m) resolve(Number(m[1]));
    });
    proc.on('exit', (code) => reject(new Error(`vhuman serve exited with ${code} before listening: ${err}`)));
  });
  const exited = new Promise((resolve) => proc.on('exit', (code, signal) => resolve(code ?? signal)));
  return {
    port,
    url: `http://127.0.0.1:${port}`,
    output: () => out,
    errors: () => err,
    pid: proc.pid,
    async stop() {
      proc.kill('SIGINT');
      return exited;
    },
  };
}

// Polls fn() until it returns a truthy value or `seconds` pass (then throws
// with `what`).
export async function until(fn, seconds, what) {
  const end = Date.now() + seconds * 1000;
  for (;;) {
    const v = await fn();
    if (v) return v;
    if (Date.now() > end) throw new Error(`timed out after ${seconds} s waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 100));
  }
}

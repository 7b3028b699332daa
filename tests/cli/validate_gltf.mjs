// validate_gltf.mjs NODE_MODULES FILE.glb: runs the Khronos glTF validator on a
// file; prints its summary and every error or warning; exits 1 on any error.
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import path from 'node:path';

const [modules, file] = process.argv.slice(2);
const require = createRequire(path.join(path.resolve(modules), 'noop.js'));
let validator;
try {
  validator = require('gltf-validator');
} catch (e) {
  console.error(`gltf-validator is not installed in ${modules} (scripts/setup.sh installs it): ${e.message}`);
  process.exit(1);
}
const report = await validator.validateBytes(new Uint8Array(readFileSync(file)), { maxIssues: 0 });
const issues = report.issues;
for (const m of issues.messages) {
  if (m.severity <= 1) console.log(`${m.severity === 0 ? 'error' : 'warning'}: ${m.code} at ${m.pointer ?? ''}: ${m.message}`);
}
console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ${issues.numInfos} infos; ` +
            `${report.info?.animationCount ?? 0} animations, ${report.info?.drawCallCount ?? 0} draw calls`);
process.exit(issues.numErrors > 0 ? 1 : 0);

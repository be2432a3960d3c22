// The page's type check (docs/web.md, "Types") catches drift from the C++: uses of the module
// that disagree with web/wasm/exports.def or the shapes of what it returns (api_shape.def, the
// compiler's interface.def) are refused by tsc, each at its line, and the same uses written as
// the C++ declares them pass. Runs tsc over web/src and one more file, against the declarations
// this wasm build generated (lightshop.d.ts) and the tsconfig.json scripts/web.sh wrote beside them.
// usage: node types.test.mjs WASM_BUILD OUT
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';

const [wasm, out] = process.argv.slice(2);
if (!wasm || !out) {
  console.error('usage: node types.test.mjs WASM_BUILD OUT');
  process.exit(2);
}
const root = path.resolve(new URL('../..', import.meta.url).pathname);
const tsc = path.join(root, 'web/node_modules/.bin/tsc');
fs.mkdirSync(out, { recursive: true });
let passed = 0, failed = 0;
const check = (name, ok, detail = '') => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? ` — ${detail}` : ''}`);
  ok ? ++passed : ++failed;
};

// Each case: a use as the C++ declares it, and the same use drifted.
const cases = [
  ['an argument of the wrong type', `c.scene('[camera]', 1.5);`, `c.scene('[camera]', '1.5');`],
  ['an argument too many for the C function', `m._ls_map_driver_log(0, 1);`, `m._ls_map_driver_log(0, 1, 2);`],
  ['a key the C++ does not write', `c.compile('').interface?.uses_time;`, `c.compile('').interface?.uses_clock;`],
  ['a string the C++ never writes', `c.compile('').diagnostics[0]?.severity === 'warning';`, `c.compile('').diagnostics[0]?.severity === 'fatal';`],
  ['a nullable result used as present', `c.hover('', '', {}, { line: 0, character: 0 })?.markdown;`, `c.hover('', '', {}, { line: 0, character: 0 }).markdown;`],
  ['a tuple read past its end', `c.scene('', 1).scene?.cameras[0]?.position[2];`, `c.scene('', 1).scene?.cameras[0]?.position[3];`],
];
const source = (drifted) => [
  `import type { LightShopModule } from 'lightshop-wasm';`,
  `import type { Compiler } from '${path.join(root, 'web/src/compiler')}';`,
  `export function uses(c: Compiler, m: LightShopModule) {`,
  ...cases.map(([, good, bad]) => `  ${drifted ? bad : good}`),
  `}`,
  '',
].join('\n');
const firstCaseLine = 4;

const run = (drifted) => {
  const dir = path.join(out, drifted ? 'drifted' : 'declared');
  fs.mkdirSync(dir, { recursive: true });
  fs.writeFileSync(path.join(dir, 'uses.ts'), source(drifted));
  fs.writeFileSync(path.join(dir, 'tsconfig.json'), JSON.stringify({
    extends: path.resolve(wasm, 'tsconfig.json'),
    include: [path.join(root, 'web/src/**/*.ts'), path.join(dir, 'uses.ts')],
  }, null, 2));
  const r = spawnSync(tsc, ['-p', path.join(dir, 'tsconfig.json'), '--pretty', 'false'], { encoding: 'utf8' });
  if (r.error) throw r.error;
  return { status: r.status, output: r.stdout + r.stderr };
};

const declared = run(false);
check('the uses as the C++ declares them type-check', declared.status === 0, declared.output.trim());
const drifted = run(true);
check('tsc fails on the drifted uses', drifted.status !== 0);
cases.forEach(([name], i) => {
  const line = firstCaseLine + i;
  const reported = drifted.output.split('\n').some((l) => l.includes(`uses.ts(${line},`) && l.includes('error TS'));
  check(`refused: ${name}`, reported, reported ? '' : drifted.output.trim());
});
const elsewhere = drifted.output.split('\n').filter((l) => l.includes('error TS') && !l.includes('uses.ts('));
check('no error outside the drifted lines', elsewhere.length === 0, elsewhere.join('\n'));

console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);

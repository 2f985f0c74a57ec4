// pixelmatch's count of differing pixels for one pair of PNG files, for every threshold given,
// with includeAA false (anti-aliasing skipped: `dqanim diff --ignore-aa`) and true:
//
//   node pixelmatch_count.mjs NODE_MODULES EXPECTED.png ACTUAL.png T1 [T2 ...]
//
// prints "pixelmatch VERSION" and then one line "THRESHOLD INCLUDE_AA COUNT" per run (INCLUDE_AA
// is true or false). The PNGs are decoded with pngjs (always RGBA), as pixelmatch's CLI does.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

const [modules, expectedPath, actualPath, ...thresholds] = process.argv.slice(2);
const require = createRequire(import.meta.url);
const { PNG } = require(join(modules, 'pngjs'));
const pixelmatch = (await import(pathToFileURL(join(modules, 'pixelmatch', 'index.js')).href)).default;
const { version } = JSON.parse(readFileSync(join(modules, 'pixelmatch', 'package.json'), 'utf8'));

const expected = PNG.sync.read(readFileSync(expectedPath));
const actual = PNG.sync.read(readFileSync(actualPath));
const lines = [`pixelmatch ${version}`];
for (const text of thresholds) {
  const threshold = Number(text);
  for (const includeAA of [false, true]) {
    const count = pixelmatch(expected.data, actual.data, null, expected.width, expected.height,
                             { threshold, includeAA });
    lines.push(`${text} ${includeAA} ${count}`);
  }
}
process.stdout.write(lines.join('\n') + '\n');

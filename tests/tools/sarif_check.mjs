// Checks SARIF logs against the SARIF 2.1.0 JSON Schema with ajv, independently of reefc.
//   node sarif_check.mjs FILE...
// The schema is the one Microsoft's SARIF SDK ships in the npm package
// @microsoft/sarif-multitool-linux (sarif-2.1.0.json, JSON Schema draft 2020-12), so
// nothing is fetched at test time. Formats (uri, uri-reference, date-time, uuid) are
// checked too, with ajv-formats. One JSON line per file:
//   {"file": ..., "valid": true|false, "errors": [...]}
// Exits 0 unless the script itself fails (bad arguments, unreadable schema).
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import Ajv2020 from 'ajv/dist/2020.js';
import addFormats from 'ajv-formats';

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node sarif_check.mjs FILE...');
  process.exit(2);
}

const require = createRequire(import.meta.url);
const schemaPath = require.resolve('@microsoft/sarif-multitool-linux/sarif-2.1.0.json');
const ajv = new Ajv2020({ strict: false, allErrors: true });
addFormats(ajv);
const validate = ajv.compile(JSON.parse(readFileSync(schemaPath, 'utf8')));

for (const file of files) {
  const line = { file, valid: false, errors: [] };
  try {
    line.valid = validate(JSON.parse(readFileSync(file, 'utf8'))) === true;
    if (!line.valid) line.errors = validate.errors.map(({ instancePath, keyword, message, params }) => ({ instancePath, keyword, message, params }));
  } catch (e) {
    line.errors.push({ parse: String(e && e.message ? e.message : e).split('\n')[0] });
  }
  console.log(JSON.stringify(line));
}

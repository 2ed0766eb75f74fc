// Checks spec files against the JSON Schema with ajv, independently of reefc.
//   node ajv_check.mjs SCHEMA FILE...
// Each file is parsed with the `yaml` package (YAML 1.2 core schema, which reads JSON
// too; duplicate keys, several documents, unknown aliases and alias bombs throw), then
// validated with ajv (draft-07, allErrors). One JSON line per file:
//   {"file": ..., "valid": true|false, "parsed": true|false, "errors": [...]}
// A file that does not parse is "parsed": false, "valid": false, with the parse error in
// "errors". Exits 0 unless the script itself fails (bad arguments, unreadable schema).
import { readFileSync } from 'node:fs';
import Ajv from 'ajv';
import YAML from 'yaml';

const [schemaPath, ...files] = process.argv.slice(2);
if (!schemaPath) {
  console.error('usage: node ajv_check.mjs SCHEMA FILE...');
  process.exit(2);
}

const ajv = new Ajv({ strict: false, allErrors: true });
const validate = ajv.compile(JSON.parse(readFileSync(schemaPath, 'utf8')));

for (const file of files) {
  const line = { file, valid: false, parsed: false, errors: [] };
  let data;
  try {
    const text = readFileSync(file, 'utf8');
    data = YAML.parse(text, { schema: 'core', version: '1.2', uniqueKeys: true, merge: false, logLevel: 'error' });
    line.parsed = true;
  } catch (e) {
    line.errors.push({ parse: String(e && e.message ? e.message : e).split('\n')[0] });
  }
  if (line.parsed) {
    line.valid = validate(data) === true;
    if (!line.valid) line.errors = validate.errors.map(({ instancePath, keyword, message, params }) => ({ instancePath, keyword, message, params }));
  }
  console.log(JSON.stringify(line));
}

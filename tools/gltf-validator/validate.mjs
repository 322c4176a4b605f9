// Validates a .gltf (with its external buffers) or .glb file with the Khronos glTF validator.
// usage: node validate.mjs FILE
// Prints the issues and a one-line summary; exits 1 if the report has any error, 2 if the file cannot be validated.
// Install the validator first: `npm ci` in this folder (scripts/install-deps.sh does it).
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import validator from 'gltf-validator';

const file = process.argv[2];
if (!file) {
  console.error('usage: node validate.mjs FILE.gltf|FILE.glb');
  process.exit(2);
}
try {
  const bytes = new Uint8Array(await readFile(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 100,
    // External buffers (the .bin of a .gltf) are read from beside the file.
    externalResourceFunction: (uri) =>
      readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))).then((data) => new Uint8Array(data)),
  });
  for (const message of report.issues.messages)
    console.log(`${['error', 'warning', 'info', 'hint'][message.severity]} ${message.code} at ${message.pointer ?? ''}: ${message.message}`);
  const { numErrors, numWarnings, numInfos, numHints } = report.issues;
  console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos, ${numHints} hints`);
  process.exit(numErrors > 0 ? 1 : 0);
} catch (error) {
  console.error(`error: cannot validate ${file}: ${error}`);
  process.exit(2);
}

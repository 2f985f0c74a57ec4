// Validates glTF files with the Khronos glTF validator (the npm package gltf-validator):
//   NODE_PATH=BUILD/npm/node_modules node validate_gltf.js FILE...
// Prints each file's error, warning, info and hint counts and its errors; exits 1 when any file
// has an error, 2 on unusable arguments.
const fs = require("fs");
const path = require("path");
const validator = require("gltf-validator");

async function validate(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 100,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.join(path.dirname(file), decodeURIComponent(uri)), (error, data) =>
          error ? reject(error.toString()) : resolve(new Uint8Array(data)));
      }),
  });
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
              `${issues.numInfos} infos, ${issues.numHints} hints`);
  for (const message of issues.messages) {
    if (message.severity <= 1) {
      console.log(`  ${message.severity === 0 ? "error" : "warning"} ${message.code} ` +
                  `${message.pointer || ""}: ${message.message}`);
    }
  }
  return issues.numErrors;
}

(async () => {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    console.error("usage: node validate_gltf.js FILE...");
    process.exit(2);
  }
  let errors = 0;
  for (const file of files) errors += await validate(file);
  process.exit(errors > 0 ? 1 : 0);
})().catch((error) => {
  console.error(String(error));
  process.exit(2);
});

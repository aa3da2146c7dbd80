// files.js split by job (files-plan, files-export, files-import, files-clipboard): every name
// files.js exported is still exported from it, as the same function; and the stored export
// choices (files-plan.js choicesFrom) fall back field by field to the defaults.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import * as files from '../../../src/editor/files.js';
import * as plan from '../../../src/editor/files-plan.js';
import * as exporting from '../../../src/editor/files-export.js';
import * as importing from '../../../src/editor/files-import.js';

describe('files.js: the split keeps its exports', () => {
  test('every name files.js exported before the split is exported from it still', () => {
    const before = ['MIME', 'AREAS', 'MAX_PNG_SIDE', 'EXPORT_DEFAULTS', 'sceneBox', 'curvesBox', 'exportPlan', 'pngSize', 'documentToSvg',
      'documentToCanvas', 'baseName', 'exportFileName', 'parseImport', 'download', 'installFiles'];
    assert.deepEqual(before.filter((n) => !(n in files)), []);
    assert.equal(typeof files.installFiles, 'function');
  });
  test('each re-export is the very function of the module that does the job', () => {
    for (const n of ['AREAS', 'MAX_PNG_SIDE', 'EXPORT_DEFAULTS', 'sceneBox', 'curvesBox', 'exportPlan', 'pngSize', 'baseName', 'exportFileName', 'EXPORT_KINDS']) assert.equal(files[n], plan[n], n);
    for (const n of ['MIME', 'documentToSvg', 'documentToCanvas', 'download']) assert.equal(files[n], exporting[n], n);
    assert.equal(files.parseImport, importing.parseImport);
  });
});

describe('files-plan: choicesFrom (the remembered export choices)', () => {
  const D = plan.EXPORT_DEFAULTS;
  test('nothing stored, or text that is not JSON, or not an object: the defaults', () => {
    for (const text of [null, undefined, '', '{', 'null', '42', '"png"']) assert.deepEqual(plan.choicesFrom(text), { ...D }, String(text));
  });
  test('good choices are kept as they are', () => {
    const c = { format: 'svg', area: 'selection', scale: 0.5, transparent: true };
    assert.deepEqual(plan.choicesFrom(JSON.stringify(c)), c);
  });
  test('each bad field alone falls back to its default; the good ones stay', () => {
    const good = { format: 'svg', area: 'content', scale: 3, transparent: true };
    // JSON text of each bad value (1e400 parses as Infinity, which is not a scale).
    const bad = { format: ['"gif"', '"PNG"', '1'], area: ['"everything"', 'null'], scale: ['0', '-1', '"2"', 'null', '1e400'], transparent: ['"yes"', '1', 'null'] };
    for (const [field, values] of Object.entries(bad)) {
      for (const v of values) {
        const text = JSON.stringify({ ...good, [field]: 0 }).replace(`"${field}":0`, `"${field}":${v}`);
        assert.deepEqual(plan.choicesFrom(text), { ...good, [field]: D[field] }, `${field} = ${v}`);
      }
    }
  });
});

// Every export is named by one function after the document's name (issue 15, defect 16):
// files-plan.js exportFileName(doc, kind, { area }), over doc/name.js's documentName.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { exportFileName, fileStem, EXPORT_KINDS, baseName } from '../../../src/editor/files-plan.js';
import { documentName, setDocumentName, readDocumentName, normalName } from '../../../src/doc/name.js';
import { restore } from '../../../src/doc/restore.js';

const fish = { format: 'spline-studio', version: 2, name: 'fish', curves: [] };

describe('exportFileName: one name for every export', () => {
  test('each kind after the document\'s name', () => {
    const table = {
      png: 'fish.png', svg: 'fish.svg', json: 'fish.spline.json', video: 'fish.webm', frames: 'fish.zip',
      lottie: 'fish.lottie.json', 'animated-svg': 'fish.animated.svg', webpage: 'fish.html',
      mp4: 'fish.mp4', gif: 'fish.gif', apng: 'fish.animated.png', sprites: 'fish.sprites.zip', dotlottie: 'fish.lottie',
    };
    assert.deepEqual(Object.keys(table).sort(), Object.keys(EXPORT_KINDS).sort(), 'the table covers every kind');
    for (const [kind, name] of Object.entries(table)) assert.equal(exportFileName(fish, kind), name, kind);
  });
  test('an unnamed document is "drawing" for every kind (no "animation" for some and "drawing" for others)', () => {
    const bare = { format: 'spline-studio', version: 2, curves: [] };
    for (const kind of Object.keys(EXPORT_KINDS)) assert.match(exportFileName(bare, kind), /^drawing\./, kind);
    assert.equal(exportFileName(null, 'video'), 'drawing.webm');
  });
  test('the area of a PNG or SVG is said when it is not the page; other kinds have no area', () => {
    assert.equal(exportFileName(fish, 'png', { area: 'selection' }), 'fish-selection.png');
    assert.equal(exportFileName(fish, 'svg', { area: 'content' }), 'fish-content.svg');
    assert.equal(exportFileName(fish, 'svg', { area: 'page' }), 'fish.svg');
    assert.equal(exportFileName(fish, 'lottie', { area: 'selection' }), 'fish.lottie.json');
  });
  test('what file systems refuse becomes a space; dots cannot hide the file; long names are cut to 100', () => {
    assert.equal(exportFileName({ name: 'koi/pond: v2?' }, 'png'), 'koi pond v2.png');
    assert.equal(exportFileName({ name: '..hidden' }, 'video'), 'hidden.webm');
    assert.equal(exportFileName({ name: '  ***  ' }, 'frames'), 'drawing.zip');
    assert.equal(fileStem('a'.repeat(150)).length, 100);
    assert.equal(exportFileName({ name: 'Ünïcode 鱼' }, 'svg'), 'Ünïcode 鱼.svg');
  });
  test('an unknown kind is an error, not a silent "undefined" ending', () => {
    assert.throws(() => exportFileName(fish, 'tiff'), /unknown export kind "tiff"/);
  });
  test('a file name gives the document name without folders and its extension', () => {
    assert.equal(baseName('/home/x/drawing.spline.json'), 'drawing');
    assert.equal(baseName('C:\\art\\Koi pond.svg'), 'Koi pond');
  });
});

describe('the document name (doc/name.js, restore)', () => {
  test('documentName: its own, else "drawing"', () => {
    assert.equal(documentName(fish), 'fish');
    assert.equal(documentName({ curves: [] }), 'drawing');
  });
  test('restore keeps a name, normalises it and round-trips; none stays none', () => {
    const a = restore({ format: 'spline-studio', version: 2, name: '  Koi\tpond ', curves: [] });
    assert.equal(a.name, 'Koi pond');
    assert.deepEqual(restore(JSON.stringify(a)), a);
    assert.equal('name' in restore({ format: 'spline-studio', version: 2, curves: [] }), false);
    assert.equal('name' in restore({ format: 'spline-studio', version: 2, name: '   ', curves: [] }), false);
    assert.equal('name' in restore({ format: 'spline-studio', version: 2, name: null, curves: [] }), false);
    assert.equal(restore({ format: 'spline-studio', version: 1, name: 'old', curves: [] }).name, 'old', 'a version 1 document keeps its name');
    assert.deepEqual(Object.keys(a).slice(0, 3), ['format', 'version', 'name']);
  });
  test('restore refuses a name that is not a string or is too long, naming the field', () => {
    assert.throws(() => restore({ format: 'spline-studio', version: 2, name: 3, curves: [] }), /^DocumentError: name: expected a string$|name: expected a string/);
    assert.throws(() => restore({ format: 'spline-studio', version: 2, name: 'x'.repeat(201), curves: [] }), /name: longer than 200 characters/);
    assert.equal(readDocumentName('x'.repeat(200)).length, 200);
  });
  test('setDocumentName: a new document, the same one for the same name, none for an empty name', () => {
    const a = setDocumentName(fish, 'Koi');
    assert.equal(a.name, 'Koi');
    assert.equal(fish.name, 'fish', 'the input is not changed');
    assert.equal(a.curves, fish.curves, 'curves are shared');
    assert.equal(setDocumentName(fish, ' fish '), fish);
    assert.equal('name' in setDocumentName(fish, '  '), false);
    assert.throws(() => setDocumentName(fish, 'x'.repeat(201)), /at most 200 characters/);
    assert.equal(normalName('a\nb'), 'a b');
  });
});

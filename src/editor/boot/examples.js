// The Examples menu: an example opens like a file, undoable, the current drawing one Ctrl+Z away.
// The last example chosen wins: choosing another aborts the fetch of the one before, and a reply
// that arrives after a newer choice is dropped. An animation is shown moving: it plays at once.
import { restore } from '../../doc/restore.js';
import { namedIfUnnamed } from '../../doc/name.js';
import { createDocument } from '../../doc/document.js';
import { lifetime } from '../lifetime.js';

/** The document shown when nothing was saved: the welcome example, else an empty drawing. */
export async function exampleDocument() {
  try {
    const res = await fetch('examples/welcome.json');
    if (res.ok) return restore(await res.text());
  } catch { /* offline or missing: start empty */ }
  return createDocument();
}

export function installExamples(select, { editor, animator, toasts, stage }) {
  const life = lifetime();
  let exampleFetch = null, exampleSeq = 0;
  life.listen(select, 'change', async () => {
    const name = select.value;
    select.value = '';
    stage.focus({ preventScroll: true });
    exampleFetch?.abort();
    const seq = ++exampleSeq, controller = exampleFetch = new AbortController();
    try {
      const res = await fetch(`examples/${name}.json`, { signal: controller.signal });
      if (!res.ok) throw new Error(`the server answered ${res.status}`);
      const text = await res.text();
      if (seq !== exampleSeq) return;
      // An example without a name of its own is named after itself, and so are its exports.
      const doc = editor.load(namedIfUnnamed(restore(text), name), `Open example "${name}"`);
      editor.fitAll();
      const moving = doc.animation.tracks.length > 0;
      if (moving) animator.play();
      toasts.show(`Example opened${moving ? ' and playing (Space pauses)' : ''}. Undo (Ctrl+Z) returns to your drawing.`);
    } catch (err) {
      if (seq !== exampleSeq) return; // a newer choice aborted this one
      toasts.show(`The example could not be opened: ${err.message}`, 'error');
    }
  });
  // Taken down: a fetch on its way is dropped.
  life.add(() => { exampleSeq++; exampleFetch?.abort(); });
  return { dispose: life.dispose };
}

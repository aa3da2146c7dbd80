// A lifetime: what a mounted panel or an installed behaviour added to things that outlive it (the
// window, the document, the page's elements, the editor, the animator, observers), undone at once
// by dispose(). DOM listeners take the lifetime's AbortSignal (addEventListener removes them
// itself when it aborts); subscriptions and observers are kept as the functions that end them.
// Every mount* and install* of the studio returns its lifetime's dispose, so a panel can be taken
// down (or mounted again) without leaving a listener behind.
export function lifetime() {
  const controller = new AbortController();
  const ends = [];
  return {
    signal: controller.signal,
    get disposed() { return controller.signal.aborted; },
    /** target.addEventListener(type, fn, options) for as long as the lifetime lasts. */
    listen(target, type, fn, options = {}) {
      target.addEventListener(type, fn, { ...(typeof options === 'boolean' ? { capture: options } : options), signal: controller.signal });
    },
    /** Run `end` at dispose (an unsubscribe, an observer's disconnect, a child's dispose); returns it. */
    add(end) {
      if (typeof end === 'function') {
        if (controller.signal.aborted) end(); else ends.push(end);
      }
      return end;
    },
    /** Remove every listener and end every subscription, the last added first; twice is once. */
    dispose() {
      if (controller.signal.aborted) return;
      controller.abort();
      for (const end of ends.splice(0).reverse()) end();
    },
  };
}

/**
 * What an install defined on `editor` since `before` (a copy of editor.actions taken as it began):
 * returns the function that puts back what each of those names did before. An action that a later
 * install replaced again is left to that one.
 */
export function actionsSince(editor, before) {
  const mine = [...editor.actions].filter(([name, fn]) => before.get(name) !== fn);
  return () => {
    for (const [name, fn] of mine) {
      if (editor.actions.get(name) !== fn) continue;
      if (before.has(name)) editor.actions.set(name, before.get(name)); else editor.actions.delete(name);
    }
  };
}

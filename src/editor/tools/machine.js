// Tools are small state machines: { id, initial, states: { name: { enter, exit, down, move, up,
// cancel, key, leave } } }. A handler receives (editor, event, memory) and returns the name of
// the next state (or nothing to stay). `memory` is per tool and holds the interaction in progress;
// it is the tool's own: nothing outside the tool reads it.
// What the editor and the view may ask of a tool, each optional, through its machine:
//   overlay(ctx, editor, dpr, memory, state)  draw over the scene while it is the editor's tool
//                                             (the pen's rubber band, the select box, a stroke)
//   drawingCurveId(editor, memory)            the id of the curve it is in the middle of drawing,
//                                             or null (undo keeps that curve's first key)
//   reset(editor, memory)                     the document was replaced: forget what referred to it
export function createMachine(tool, editor) {
  const machine = {
    tool, state: tool.initial, memory: {},
    /** Whether the tool is in the middle of something (any state but its initial one). */
    get busy() { return machine.state !== tool.initial; },
    send(type, e) {
      const handler = tool.states[machine.state]?.[type];
      if (!handler) return false;
      const next = handler(editor, e, machine.memory);
      if (next && next !== machine.state) machine.go(next, e);
      return next !== false;
    },
    go(next, e) {
      if (!tool.states[next]) throw new Error(`${tool.id}: no state "${next}"`);
      tool.states[machine.state].exit?.(editor, e, machine.memory);
      machine.state = next;
      tool.states[next].enter?.(editor, e, machine.memory);
      editor.emit({ tool: true, overlay: true });
    },
    overlay(ctx, dpr) { tool.overlay?.(ctx, editor, dpr, machine.memory, machine.state); },
    drawingCurveId() { return tool.drawingCurveId?.(editor, machine.memory) ?? null; },
    reset() { tool.reset?.(editor, machine.memory); },
  };
  return machine;
}

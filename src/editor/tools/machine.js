// Tools are small state machines: { id, initial, states: { name: { enter, exit, down, move, up,
// cancel, key, leave } } }. A handler receives (editor, event, memory) and returns the name of
// the next state (or nothing to stay). `memory` is per tool and holds the interaction in progress.
export function createMachine(tool, editor) {
  const machine = {
    tool, state: tool.initial, memory: {},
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
  };
  return machine;
}

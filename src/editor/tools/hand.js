// Hand tool (H), also borrowed while Space is held or with the middle button: drag to pan.
export const handTool = {
  id: 'hand', initial: 'idle',
  states: {
    idle: {
      down(ed, e, m) { m.last = e.screen; return 'panning'; },
    },
    panning: {
      move(ed, e, m) {
        ed.panBy([e.screen[0] - m.last[0], e.screen[1] - m.last[1]]);
        m.last = e.screen;
      },
      up: () => 'idle',
      cancel: () => 'idle',
      leave: () => 'idle',
    },
  },
};

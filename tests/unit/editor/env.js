// A headless editor for tool tests: the Editor with its actions, a camera, a tool, and a trace of
// the tool's state path and of the messages it gave.
import { Editor } from '../../../src/editor/editor.js';
import { installEditActions } from '../../../src/editor/actions.js';

export const docOf = (...curves) => ({ format: 'spline-studio', version: 1, curves });

export function editorWith(tool, doc = docOf(), camera = { x: 0, y: 0, zoom: 1 }) {
  const ed = new Editor({ doc, width: 800, height: 600 });
  ed.setCamera(camera);
  installEditActions(ed);
  ed.setTool(tool);
  const trace = [ed.toolPath()];
  const messages = [];
  ed.on((what) => {
    const p = ed.toolPath();
    if (p !== trace[trace.length - 1]) trace.push(p);
    if (what.message) messages.push(what.message);
  });
  return { ed, trace, messages };
}

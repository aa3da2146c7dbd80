// The studio's one element maker: h(tag, props, ...children) is document.createElement with its
// properties assigned and its children appended (text goes in as textContent or text nodes, never
// as HTML); `ariaHidden: true` sets aria-hidden. Every panel, the timeline, the graph editor and
// the dialogs build their DOM with it.
export const h = (tag, props = {}, ...children) => {
  const { ariaHidden, ...rest } = props;
  const el = Object.assign(document.createElement(tag), rest);
  if (ariaHidden) el.setAttribute('aria-hidden', 'true');
  el.append(...children);
  return el;
};

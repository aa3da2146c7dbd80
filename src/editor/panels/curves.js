// Curves panel (to be completed): lists the curves; click selects.
export function mountCurvesPanel(root, ed) {
  function render() {
    const list = document.createElement('ul');
    for (const c of ed.doc.curves) {
      const li = document.createElement('li');
      li.textContent = c.name;
      li.addEventListener('click', () => ed.select(c.id, []));
      list.append(li);
    }
    root.replaceChildren(list);
  }
  ed.on((what) => { if (!what.preview) render(); });
  render();
}

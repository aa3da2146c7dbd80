// A menu button (aria-haspopup="menu") and its list of items, each running the editor action named
// by its data-action (the toolbar's click handler runs data-action buttons; this closes the menu). Keyboard as the ARIA menu pattern: Enter, Space or ArrowDown opens it on the
// first item, arrows move, Home/End jump, Esc closes back to the button, Tab closes; a click outside
// closes it. An item whose action is not defined is disabled.
import { lifetime } from '../lifetime.js';

export function mountMenu(root, ed) {
  const life = lifetime();
  const button = root.querySelector('.menu-button'), list = root.querySelector('[role="menu"]');
  const items = () => [...list.querySelectorAll('[role="menuitem"]')];
  const place = () => {
    const r = button.getBoundingClientRect();
    list.style.left = `${Math.max(4, Math.min(r.left, innerWidth - 200))}px`;
    list.style.top = `${r.bottom + 4}px`;
  };
  function open(focusFirst = false) {
    for (const it of items()) it.disabled = !ed.actions.has(it.dataset.action);
    place();
    list.hidden = false;
    button.setAttribute('aria-expanded', 'true');
    if (focusFirst) items().find((i) => !i.disabled)?.focus();
  }
  function close(focusButton = false) {
    if (list.hidden) return;
    list.hidden = true;
    button.setAttribute('aria-expanded', 'false');
    if (focusButton) button.focus();
  }
  life.listen(button, 'click', () => (list.hidden ? open(false) : close()));
  life.listen(button, 'keydown', (e) => {
    if (e.key === 'ArrowDown' || e.key === 'Enter' || e.key === ' ') { e.preventDefault(); e.stopPropagation(); open(true); }
  });
  life.listen(list, 'click', (e) => {
    const it = e.target.closest('[role="menuitem"]');
    if (!it || it.disabled) return;
    close(false);
  });
  life.listen(list, 'keydown', (e) => {
    const all = items().filter((i) => !i.disabled), i = all.indexOf(document.activeElement);
    const go = (k) => { e.preventDefault(); e.stopPropagation(); all[(k + all.length) % all.length]?.focus(); };
    if (e.key === 'ArrowDown') go(i + 1);
    else if (e.key === 'ArrowUp') go(i - 1);
    else if (e.key === 'Home') go(0);
    else if (e.key === 'End') go(all.length - 1);
    else if (e.key === 'Escape') { e.preventDefault(); e.stopPropagation(); close(true); }
    else if (e.key === 'Tab') close(false);
    else if (e.key === ' ' || e.key === 'Enter') e.stopPropagation(); // the item's own activation
  });
  life.listen(document, 'pointerdown', (e) => { if (!root.contains(e.target)) close(false); });
  life.listen(window, 'resize', () => close(false));
  life.add(() => close(false));
  return { open, close, dispose: life.dispose };
}

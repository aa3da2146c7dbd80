// The element's parts that can come after its first frame. The control bar of <spline-player controls> (player-element.js loads it only for an element
// that has the attribute; the bundle keeps it in dist/spline-player-extras.min.js): Play/Pause
// (a button named "Play" or "Pause"), a Time slider in frames (arrows step a frame, Home and End)
// and the time, over the bottom of the animation, shown while paused, hovered or focused (as a
// video's controls). It works through the element's public API only.
//   mountControls(element, shadowRoot) -> { update(shown) }
//   showError(shadowRoot, message): the element's error message at the bottom ('' takes it away).
//   watchSight(element, seen) -> unwatch: seen(true | false) whenever the element comes into or
//     goes out of view (IntersectionObserver) or the tab is shown or hidden.
const ICONS = { Play: 'M4 2v12l10-6z', Pause: 'M4 2h3v12H4zm5 0h3v12H9z' };
const STYLE = `#b{position:absolute;inset:auto 0 0;display:flex;align-items:center;gap:8px;padding:6px 10px;color:#fff;
background:linear-gradient(#0000,#0f172abb);font:12px system-ui,sans-serif;opacity:0;transition:opacity .2s}
:host(:hover) #b,:host(:focus-within) #b,#b.p{opacity:1}
#b[hidden]{display:none}
button{all:unset;width:28px;height:28px;display:grid;place-items:center;border-radius:50%;cursor:pointer}
button:hover{background:#fff3}
svg{width:16px;fill:#fff}
input{flex:1;min-width:40px;margin:0;accent-color:#fff;cursor:pointer}
:focus-visible{outline:2px solid #93c5fd}
span{font-variant-numeric:tabular-nums}`;

export function mountControls(el, root) {
  const bar = root.ownerDocument.createElement('div');
  bar.id = 'b';
  bar.setAttribute('part', 'controls');
  bar.innerHTML = `<style>${STYLE}</style><button type="button"><svg viewBox="0 0 16 16" aria-hidden="true"><path/></svg></button><input type="range" aria-label="Time" min="0" max="0" step="1" value="0"><span></span>`;
  const $ = (s) => bar.querySelector(s);
  const button = $('button'), icon = $('path'), slider = $('input'), label = $('span');
  button.addEventListener('click', () => el.togglePause());
  slider.addEventListener('input', () => { if (el.isLoaded) el.player.seek(slider.valueAsNumber / el.frameRate); });
  root.append(bar);
  return {
    update(shown) {
      bar.hidden = !shown;
      if (!shown) return;
      const ok = el.isLoaded, name = el.isPaused ? 'Play' : 'Pause';
      button.setAttribute('aria-label', name);
      icon.setAttribute('d', ICONS[name]);
      bar.classList.toggle('p', el.isPaused);
      button.disabled = slider.disabled = !ok;
      slider.max = String(Math.max(0, el.totalFrames - 1));
      slider.value = String(el.currentFrame);
      const t = ok ? `${el.currentTime.toFixed(2)} / ${el.duration.toFixed(2)} s` : '';
      slider.setAttribute('aria-valuetext', t);
      label.textContent = t;
    },
  };
}

export function showError(root, message) {
  let box = root.getElementById('e');
  if (!box) {
    box = Object.assign(root.ownerDocument.createElement('div'), { id: 'e', role: 'alert' });
    box.setAttribute('part', 'error');
    box.setAttribute('style', 'position:absolute;inset:auto 0 0;padding:8px;font:12px system-ui,sans-serif;background:#fef2f2;color:#7f1d1d');
    root.append(box);
  }
  box.hidden = !message;
  box.textContent = message ? `The animation could not be played: ${message}` : '';
}

export function watchSight(el, seen) {
  let onScreen = true;
  const tell = () => seen(onScreen && document.visibilityState !== 'hidden');
  const io = new IntersectionObserver((entries) => { onScreen = entries.at(-1).isIntersecting; tell(); });
  io.observe(el);
  document.addEventListener('visibilitychange', tell);
  return () => { io.disconnect(); document.removeEventListener('visibilitychange', tell); };
}

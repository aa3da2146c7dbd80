// The player bundle's entry (npm run build: scripts/build.js -> dist/spline-player.js, an ES
// module, and dist/spline-player.min.js, a classic script that also sets the global
// `SplinePlayer`). Loading it registers <spline-player> (player-element.js). createPlayer (the
// module API on any element or canvas, player.js) is not in it: its canvas target and listener
// lists would cost the bundle bytes that the element never uses; pages import it from
// src/anim/player.js.
import { SplinePlayerElement } from './player-element.js';

export { SplinePlayerElement };

if (globalThis.customElements && !customElements.get('spline-player')) customElements.define('spline-player', SplinePlayerElement);

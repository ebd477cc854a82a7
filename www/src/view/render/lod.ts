// The level of detail: what the panes draw of each thing, decided from the size it has on the
// screen. A crowd seen whole is a dot per drone with a tick along its heading and one filled
// lobe level; the rings, the dashes, the waypoints and the labels come back as there is room
// for them (zooming in spreads the drones apart on the screen) and for the selected drone
// always. A pure function of sizes in pixels, so that a test can check what is drawn at which
// size, and the one place the thresholds live. No DOM here.

/** The sizes on the screen the choice rests on, CSS px. */
export interface Sizes {
  /** The typical distance between two drones on the screen: the square root of the pane's area
   * per drone in view. */
  spacingPx: number;
  /** The collision distance's circle, radius. */
  safetyPx: number;
  /** The full-repulsion disc (fr_dist), radius. */
  fieldPx: number;
  /** Where the field ends (fr_dist + alpha), radius. */
  ringPx: number;
  /** Drones in the scenario: past the page's cap everything is drawn at the lowest detail. */
  drones: number;
  /** The page's cap on the drones it flies live (MAX_PAGE_DRONES). */
  cap: number;
}

/** What is drawn of every drone but the selected one (drawn in full whatever the zoom). */
export interface Detail {
  /** 'icon': the arrowhead, outlined; 'dot': a filled dot with a tick along the heading. */
  drone: 'icon' | 'dot';
  /** The lobes' iso-lines: every level, the filled one with its line, the filled one alone (no
   * line), or none. */
  lobes: 'all' | 'one' | 'fill' | 'none';
  /** The full-repulsion discs. */
  discs: boolean;
  /** The rings where the fields end, and whether dashed. */
  rings: boolean;
  ringDash: boolean;
  /** The clear collision-distance circles (violated ones are always drawn: they are the danger). */
  safety: boolean;
  /** Routes dashed, and their waypoints' circles (the routes themselves are kept unless shorter
   * than ROUTE_MIN_PX, see routeShown). */
  routeDash: boolean;
  waypoints: boolean;
  /** Each drone's name and altitude beside it. */
  labels: boolean;
  /** The per-drone vectors, when ticked. */
  vectors: boolean;
}

/** Drones closer than this on the screen are a crowd: dots, not arrowheads (an arrowhead needs
 * about 20 px to read, and two overlapping ones read as neither). */
export const CROWD_SPACING_PX = 24;
/** Labels need this much room per drone (a name and altitude is 40 to 60 px wide). */
export const LABEL_SPACING_PX = 64;
/** A ring or circle smaller than this radius is a smudge round the dot: not drawn. */
export const RING_MIN_PX = 4;
/** In a crowd the clear collision circles are drawn from this radius up (zoomed in on a crowd
 * until the circles stand clear of the dots). */
export const CROWD_SAFETY_PX = 8;
/** A disc or lobe smaller than this radius is not drawn. */
export const FILL_MIN_PX = 1.5;
/** A route shorter than this on the screen is not drawn. */
export const ROUTE_MIN_PX = 3;
/** The dot's radius and the heading tick's length beyond it, CSS px (times the projector's
 * scale). */
export const DOT_RADIUS_PX = 2.5;
export const TICK_PX = 4;

/** Everything at full detail: the renderer as it was before the level of detail (`?lod=off`,
 * the bench's "before" column). */
export const FULL: Detail = {
  drone: 'icon',
  lobes: 'all',
  discs: true,
  rings: true,
  ringDash: true,
  safety: true,
  routeDash: true,
  waypoints: true,
  labels: true,
  vectors: true,
};

/** What to draw at these sizes. */
export function detailFor(s: Sizes): Detail {
  const over = s.drones > s.cap;
  const crowd = over || s.spacingPx < CROWD_SPACING_PX;
  // Room for words between the drones is room for the nested lobe levels and the rings' dashes
  // too (a few hundred overlapping dashed rings are noise, and the dearest thing to raster).
  const roomy = !over && s.spacingPx >= LABEL_SPACING_PX;
  return {
    drone: crowd ? 'dot' : 'icon',
    lobes: s.fieldPx < FILL_MIN_PX || over ? 'none' : crowd ? 'fill' : !roomy ? 'one' : 'all',
    discs: s.fieldPx >= FILL_MIN_PX && !over,
    rings: s.ringPx >= RING_MIN_PX && !crowd,
    ringDash: roomy,
    // With room, drawn at any size (never under 3 px, safety.ts), as before; in a crowd only
    // once wider than a dot's surroundings.
    safety: !crowd || s.safetyPx >= CROWD_SAFETY_PX,
    routeDash: !crowd,
    waypoints: !crowd,
    labels: roomy,
    vectors: !crowd,
  };
}

/** The typical spacing of `inView` drones over a `width` x `height` px pane (Infinity for
 * none). */
export function spacingOf(width: number, height: number, inView: number): number {
  return inView > 0 ? Math.sqrt((width * height) / inView) : Number.POSITIVE_INFINITY;
}

/** Whether a route whose points span `spanPx` on the screen is drawn. */
export const routeShown = (spanPx: number) => spanPx >= ROUTE_MIN_PX;

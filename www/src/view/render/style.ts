// How the panes look: the palette, the drone colours, the styles of the vectors and of the lines
// to what a drone heard, the drawing options. The help's legend and the scenario editor draw
// with the same values, so no picture can drift from another.
//
// The palette is Okabe and Ito's, safe for the common colour-vision deficiencies, and no meaning
// rests on colour alone: the vectors differ in dash and label, a violated 10 m circle is thick,
// dashed and marked "!", and the lines to the obstacles a drone hears differ in dash by what
// caught them.

import { t } from '../../i18n';
import type { Catch } from '../../types';

/** Okabe-Ito colours by name. */
export const OI = {
  blue: '#0072B2',
  orange: '#E69F00',
  sky: '#56B4E9',
  green: '#009E73',
  yellow: '#F0E442',
  vermillion: '#D55E00',
  purple: '#CC79A7',
  black: '#000000',
  grey: '#7a7a7a',
} as const;

/** One colour per drone, in scenario order (Okabe-Ito, then Tol's muted extras). */
export const COLOURS = [OI.blue, OI.vermillion, OI.green, OI.purple, OI.orange, OI.sky, '#332288', '#999933', '#882255', '#44AA99'];

/** The colour index of drone i (drones i, i + 10, i + 20 … share a colour). */
export const colourOf = (i: number) => i % COLOURS.length;

/** The ground under the plan and the side view. */
export const GROUND = '#fbfbf8';

export const VECTOR_M_PER_MPS = 3; // a 10 m/s vector is drawn 30 m long

export interface DrawOptions {
  vectors: boolean;
  fields: boolean;
  trails: boolean;
  routes: boolean;
  /** The field view (render/fieldmap.ts): the plans shaded by the repulsion felt. */
  fieldMap: boolean;
  /** Line widths and type are multiplied by this (projector mode draws larger). */
  scale: number;
  /** Each thing at the detail its size on the screen allows (false, `?lod=off`: every drone at
   * full detail, the renderer before the level of detail, for comparison). */
  lod: boolean;
}

/** Levels drawn: three inside the lobe (above the 0.2 floor) and one omnidirectional ring. */
export const ISO_LEVELS = [0.9, 0.6, 0.3, 0.1];
/** The lobe is filled down to this level, the level the pixel test looks for. */
export const LOBE_FILL_LEVEL = 0.3;
export const LOBE_FILL = 'rgba(230, 159, 0, 0.30)';
/** The square round a stalled drone. */
export const STALL_COLOUR = '#d98c00';

/** How each kind of catch is drawn from the inspected drone to the obstacle. */
export const CATCH_STYLE: Record<Catch, { colour: string; dash: number[]; label: string }> = {
  own: { colour: OI.orange, dash: [], label: t('catch.own') },
  other: { colour: OI.purple, dash: [10, 5], label: t('catch.other') },
  floor: { colour: OI.sky, dash: [2, 4], label: t('catch.floor') },
  omni: { colour: OI.blue, dash: [], label: t('catch.omni') },
  none: { colour: OI.grey, dash: [1, 6], label: t('catch.none') },
};

/** The three vectors: colour, dash and the letter at the tip. */
export const VECTOR_STYLE = {
  attraction: { colour: OI.blue, dash: [6, 4], letter: 'A', name: 'attraction' },
  repulsion: { colour: OI.vermillion, dash: [], letter: 'R', name: 'repulsion' },
  command: { colour: OI.black, dash: [], letter: 'C', name: 'command' },
} as const;

/** A font of `px` CSS pixels (rounded), the panes' face. */
export const font = (px: number, bold = false) => `${bold ? 'bold ' : ''}${Math.round(px)}px system-ui, sans-serif`;

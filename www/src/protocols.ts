// The protocols a pane can fly, by name: what the page calls them and what it draws for them.

import type { ProtocolName } from './types';

/** Every protocol, in the picker's order. */
export const PROTOCOLS: readonly ProtocolName[] = ['none', 'ffp', 'dffp', 'sdffp', 'orca'];

/** Short names, for the metrics and the chart. */
export const SHORT: Record<ProtocolName, string> = {
  none: 'No avoidance',
  ffp: 'FFP',
  dffp: 'D-FFP',
  sdffp: 'SD-FFP',
  orca: 'ORCA',
};

/** The pane titles. */
export const TITLES: Record<ProtocolName, string> = {
  none: 'No avoidance',
  ffp: 'FFP — omnidirectional',
  dffp: 'D-FFP — directional',
  sdffp: 'SD-FFP — safe variant (ours)',
  orca: 'ORCA — velocity obstacles',
};

/** The parameter section of the field drawn round each drone, or null when the protocol has
 * none to draw (SD-FFP flies D-FFP's field; ORCA and no avoidance have no field). */
export function fieldSection(p: ProtocolName): 'ffp' | 'dffp' | null {
  return p === 'ffp' ? 'ffp' : p === 'dffp' || p === 'sdffp' ? 'dffp' : null;
}

/** Whether the pane draws D-FFP's lobe. */
export function drawsLobe(p: ProtocolName): boolean {
  return fieldSection(p) === 'dffp';
}

/** The short name of a protocol, for labels and sentences (a name this page does not know, from
 * a newer core, is shown as it is). */
export function shortName(protocol: string): string {
  return SHORT[protocol as ProtocolName] ?? protocol.toUpperCase();
}

/** The pane title of a protocol. */
export function title(protocol: string): string {
  return TITLES[protocol as ProtocolName] ?? protocol.toUpperCase();
}

// Shapes of what crosses from the WASM core (serde JSON-compatible objects).

export type Vec3 = [number, number, number];

export interface DroneSpec {
  id: string;
  route: Vec3[];
  avoids: boolean;
  depart_s: number;
  land: boolean;
}

export interface Scenario {
  format: string;
  name: string;
  description: string;
  drones: DroneSpec[];
  time_limit_s: number;
}

export interface ScenarioInfo {
  name: string;
  description: string;
  drones: number;
}

export type Params = Record<string, Record<string, number> | string | undefined>;

export interface SliderInfo {
  path: string;
  label: string;
  unit: string;
  min: number;
  max: number;
  step: number;
  default: number;
}

export interface DroneReport {
  id: string;
  time_s: number | null;
  path_length_m: number;
  min_separation_m: number | null;
}

export interface RunReport {
  scenario: string;
  protocol: string;
  seed: number;
  completed: boolean;
  mission_time_s: number | null;
  baseline_time_s: number | null;
  overhead_s: number | null;
  min_separation_m: number | null;
  possible_collisions: number;
  drones: DroneReport[];
}

export interface Layout {
  stride: number;
  x: number;
  vx: number;
  heading: number;
  status: number;
  held: number;
  floor: number;
  ceiling: number;
  attraction: number;
  repulsion: number;
  command: number;
  waypoint: number;
  min_sep: number;
  avoids: number;
  violating: number;
  nearest: number;
}

export type ProtocolName = 'none' | 'ffp' | 'dffp';

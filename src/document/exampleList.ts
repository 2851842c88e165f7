// The examples as the "Example" select and the empty canvas offer them: each one's id (stable, for tests and
// links) and name. What each one shows (its description) comes with its document in examples.ts, loaded after
// the first frame or when one is first chosen: the names are all the first frame shows.

/** One example as it is offered: its id and the name the "Example" select shows. */
export interface ExampleInfo {
  readonly id: string;
  readonly name: string;
}

export const EXAMPLE_LIST = [
  { id: 'tension', name: 'Tension experiment' },
  { id: 'coarse-grain', name: 'Coarse grain on a sharp turn' },
  { id: 'uneven-spacing', name: 'Uneven spacing (arc length off)' },
  { id: 'race-track', name: 'Closed race track' },
  { id: 'figure-eight', name: 'Figure-eight' },
  { id: 'bezier-s', name: 'Bézier S-curve with handles' },
] as const satisfies readonly ExampleInfo[];

export type ExampleId = (typeof EXAMPLE_LIST)[number]['id'];

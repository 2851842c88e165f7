// The examples as the "Example" select and the empty canvas offer them: each one's id (stable, for tests and
// links), name and what to try. Their documents are examples.ts, loaded when one is first chosen.

/** One example as it is offered: its id, the name the "Example" select shows, and what to try. */
export interface ExampleInfo {
  readonly id: string;
  readonly name: string;
  /** One or two sentences: what the example shows and what to change to see it. */
  readonly description: string;
}

export const EXAMPLE_LIST = [
  {
    id: 'tension',
    name: 'Tension experiment',
    description:
      'One wave at τ = 0.5 (Catmull-Rom). Move the Tension slider to 0.2 and then 1.2: the same points give ' +
      'a tight, almost straight curve and then wide swings.',
  },
  {
    id: 'coarse-grain',
    name: 'Coarse grain on a sharp turn',
    description:
      'Grain 8: each segment is drawn with only eight straight pieces, so the hairpin shows its corners. ' +
      'Raise Grain to smooth it; the car’s speed does not change, because arc length is exact.',
  },
  {
    id: 'uneven-spacing',
    name: 'Uneven spacing (arc length off)',
    description:
      'Points close together, then far apart, with arc-length parameterisation off: the markers bunch on ' +
      'the short segments and the car rushes along the long ones. Tick Arc-length parameterisation to space ' +
      'them evenly.',
  },
  {
    id: 'race-track',
    name: 'Closed race track',
    description:
      'A closed Cardinal loop with a chicane: the car laps it forever. Try Motion “Ease in–out” or the ' +
      'B-spline curve.',
  },
  {
    id: 'figure-eight',
    name: 'Figure-eight',
    description:
      'A closed curve that crosses itself: the walker keeps to the road and turns the shortest way at the ' +
      'crossing.',
  },
  {
    id: 'bezier-s',
    name: 'Bézier S-curve with handles',
    description:
      'Every third point is an anchor the curve passes through; the two between are its handles, joined by ' +
      'the control polygon. Drag a handle to bend the S.',
  },
] as const satisfies readonly ExampleInfo[];

export type ExampleId = (typeof EXAMPLE_LIST)[number]['id'];

// The panel's "Compare" fieldset: the same points under other kinds and tensions, a car moving by equal
// steps of u beside the exact one, and the arc-length methods side by side. Only the controls are built at
// start; what they do (compareView.ts) is loaded with the first use.
import type { SpriteAnchor, SpriteKind, Store } from '../document';
import { createAnimationState, type AnimationState, type StepInput } from '../motion';
import type { PathModel } from '../path';
import type { Ctx2D } from '../render/context';
import { checkboxControl, el, group, hint } from './controls';
import type { Plots } from './plots';

/** What the compare tools need from the app. */
export interface CompareHost {
  readonly store: Store;
  readonly model: PathModel;
  readonly plots: Plots;
  /** The static layer must be redrawn: the curves drawn under the path changed. */
  invalidate(): void;
  /** Asks for a frame. */
  requestRender(): void;
  /** Shows an error in the alert region. */
  onError(error: unknown): void;
}

/** The controls of the section, for compareView to wire. */
export interface CompareControls {
  readonly ghosts: HTMLInputElement;
  readonly ghostLegend: HTMLElement;
  readonly sweep: HTMLInputElement;
  readonly sweepLegend: HTMLElement;
  readonly uniformCar: HTMLInputElement;
  readonly uniformCarNote: HTMLElement;
  readonly methods: HTMLButtonElement;
  readonly methodsOutput: HTMLElement;
}

/** What the loaded compare tools do each frame and for the static layer. */
export interface CompareTools {
  /** Draws the ghost and sweep curves (world transform set), or null when neither is on. */
  readonly underlay: ((ctx: Ctx2D, scale: number) => void) | null;
  /** Steps the uniform-u car beside `leader` (call before the leader's own step, with its input). */
  step(leader: Readonly<AnimationState>, input: StepInput): void;
  /** Draws the uniform-u car, when on and visible (world transform set). */
  drawCar(ctx: Ctx2D, sprite: SpriteKind, scale: number, anchor: SpriteAnchor): void;
}

/** The section as the app sees it: no-ops until the tools are loaded. */
export interface Compare extends CompareTools {
  readonly element: HTMLFieldSetElement;
  /** The uniform-u car's animation state (stepped only while "Uniform-u car" is on). */
  readonly animation: Readonly<AnimationState>;
}

const IDLE: CompareTools = {
  underlay: null,
  step: () => undefined,
  drawCar: () => undefined,
};

/** Builds the "Compare" fieldset at the end of the panel's body and loads its tools on first use. */
export function setupCompare(root: HTMLElement, host: CompareHost): Compare {
  const element = group('Compare', 'pl-compare');
  const ghosts = checkboxControl('Ghost curves');
  const ghostLegend = el('ul', 'pl-compare-legend');
  ghostLegend.hidden = true;
  const sweep = checkboxControl('Tension sweep');
  const sweepLegend = el('ul', 'pl-compare-legend');
  sweepLegend.hidden = true;
  const uniformCar = checkboxControl('Uniform-u car');
  const uniformCarNote = hint(
    uniformCar.input,
    'A translucent car moving by equal steps of u at the same average speed: the path before arc-length parameterisation.',
  );
  const methods = el('button', 'pl-button', 'Compare arc-length methods');
  methods.type = 'button';
  const methodsOutput = el('div', 'pl-compare-methods');
  element.append(
    ghosts.row,
    ghostLegend,
    sweep.row,
    sweepLegend,
    uniformCar.row,
    uniformCarNote,
    methods,
    methodsOutput,
  );
  (root.querySelector('.pl-body') ?? root).append(element);

  const animation = createAnimationState();
  let tools: CompareTools = IDLE;
  let loading: Promise<void> | null = null;
  /** The methods button was pressed before the tools arrived: they measure once loaded. */
  let measureOnLoad = false;
  const controls: CompareControls = {
    ghosts: ghosts.input,
    ghostLegend,
    sweep: sweep.input,
    sweepLegend,
    uniformCar: uniformCar.input,
    uniformCarNote,
    methods,
    methodsOutput,
  };
  const load = (): void => {
    loading ??= import('./compareView').then(
      (module) => {
        tools = module.setupCompareView(controls, host, animation, measureOnLoad);
      },
      (error: unknown) => {
        // Nothing is drawn: the boxes go back to unchecked, and the next use tries again.
        loading = null;
        measureOnLoad = false;
        for (const control of toggles) control.checked = false;
        host.onError(new Error(`The compare tools could not be loaded (${String(error)}). Try again when online.`));
      },
    );
  };
  // The first use loads the tools, which then read the controls' state and wire them.
  const toggles = [ghosts.input, sweep.input, uniformCar.input];
  const firstUse = (): void => {
    if (tools === IDLE) load();
  };
  for (const control of toggles) control.addEventListener('change', firstUse);
  methods.addEventListener('click', () => {
    if (tools !== IDLE) return;
    measureOnLoad = true;
    load();
  });

  return {
    element,
    animation,
    get underlay() {
      return tools.underlay;
    },
    step(leader, input) {
      tools.step(leader, input);
    },
    drawCar(ctx, sprite, scale, anchor) {
      tools.drawCar(ctx, sprite, scale, anchor);
    },
  };
}

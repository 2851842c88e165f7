// Starting from something: the "Example" select at the top of the panel, and the same examples offered on
// the empty canvas. Every load goes through loadExample, one undoable step. The examples' documents and
// descriptions come with the part of the page built after the first frame (useExamples), or as a chunk of
// their own when an example is chosen, or the offer hovered or focused, without them.
import './examples.css';
import type { Example } from '../document/examples';
import { EXAMPLE_LIST, type ExampleInfo } from '../document/exampleList';
import type { PathDocument, Store } from '../document';
import { el, uid } from './controls';
import { onFirstUse } from './onFirstUse';

export interface ExamplesDeps {
  /** The store all commits go through. */
  readonly store: Store;
  /** Called before an example replaces `current`: where the work in hand can be kept. */
  readonly beforeLoad?: (current: PathDocument, example: Example) => void;
  /** Called after the example became the document (e.g. to frame it in the view). */
  readonly onLoad?: (example: Example) => void;
  /**
   * Null when a choice can be loaded at once, else what it waits for first (what `beforeLoad` needs, while
   * it is still loading).
   */
  readonly ready?: () => Promise<unknown> | null;
  /** Shows an error: the examples' documents could not be fetched. */
  readonly say?: (text: string) => void;
}

/**
 * Makes `example` the document as one undoable step (Undo brings back what was there). False when the
 * store refused it (a guarded store says why).
 */
export function loadExample(example: Example, deps: ExamplesDeps): boolean {
  const { store } = deps;
  deps.beforeLoad?.(store.doc, example);
  // A fresh record, so that loading the same example again is still a commit.
  const doc: PathDocument = { points: example.doc.points, settings: example.doc.settings };
  store.endMerge();
  store.commit(doc, { change: { kind: 'all' } });
  store.endMerge();
  if (store.doc !== doc) return false;
  deps.onLoad?.(example);
  return true;
}

export interface ExamplesUi {
  /** The examples with their documents (document/examples.ts), once they are loaded. */
  readonly useExamples: (examples: readonly Example[]) => void;
  /** Removes the listeners and the store subscription. */
  destroy(): void;
}

/**
 * Builds the "Example" select (with the chosen example's description below it) after the panel's action
 * bar in `panelRoot`, and the offer of the examples on the empty canvas in `stage`, shown while the document
 * has no points.
 */
export function setupExamples(panelRoot: HTMLElement, stage: HTMLElement, deps: ExamplesDeps): ExamplesUi {
  const listening = new AbortController();
  const signal = listening.signal;

  // --- the select
  const row = el('div', 'pl-row pl-row-select pl-examples');
  const select = el('select', 'pl-select');
  select.id = uid('sel');
  const label = el('label', 'pl-label', 'Example');
  label.htmlFor = select.id;
  const none = el('option', undefined, 'Choose…');
  none.value = '';
  select.append(none);
  for (const e of EXAMPLE_LIST) {
    const opt = el('option', undefined, e.name);
    opt.value = e.id;
    select.append(opt);
  }
  const about = el('p', 'pl-hint pl-example-about');
  about.id = uid('hint');
  about.setAttribute('aria-live', 'polite');
  select.setAttribute('aria-describedby', about.id);
  row.append(label, select, about);
  const actions = panelRoot.querySelector('.pl-actions');
  if (actions) actions.after(row);
  else panelRoot.append(row);

  let examples: readonly Example[] | null = null;
  /** The offer's buttons, by example id: their titles (the descriptions) come with the examples. */
  const offered = new Map<string, HTMLButtonElement>();
  const know = (all: readonly Example[]): void => {
    examples = all;
    for (const e of all) {
      const b = offered.get(e.id);
      if (b) b.title = e.description;
    }
  };
  const fetchExamples = onFirstUse(
    async () => (await import('../document/examples')).EXAMPLES,
    'The examples',
    (text) => deps.say?.(text),
  );
  const choose = (info: ExampleInfo, all: readonly Example[]): void => {
    const example = all.find((e) => e.id === info.id);
    if (!example || signal.aborted || !loadExample(example, deps)) return;
    select.value = example.id;
    about.textContent = example.description;
  };
  const load = (info: ExampleInfo): void => {
    const wait = deps.ready?.();
    if (wait) {
      void wait.then(() => {
        load(info);
      });
      return;
    }
    if (examples) {
      choose(info, examples);
      return;
    }
    void fetchExamples().then((all) => {
      if (!all) return;
      know(all);
      choose(info, all);
    });
  };
  select.addEventListener(
    'change',
    () => {
      const info = EXAMPLE_LIST.find((e) => e.id === select.value);
      if (info) load(info);
    },
    { signal },
  );

  // --- the offer on the empty canvas
  const offer = el('div', 'pl-offer');
  offer.setAttribute('role', 'group');
  offer.setAttribute('aria-label', 'Start from an example');
  const list = el('ul', 'pl-offer-list');
  for (const e of EXAMPLE_LIST) {
    const b = el('button', 'pl-button', e.name);
    b.type = 'button';
    offered.set(e.id, b);
    b.addEventListener(
      'click',
      () => {
        load(e);
      },
      { signal },
    );
    const item = el('li');
    item.append(b);
    list.append(item);
  }
  offer.append(el('p', 'pl-offer-lead', 'Click to add points, or start from an example:'), list);
  // A pointer over the offer, or the focus in it, before the examples are here: their descriptions (the
  // buttons' titles) are fetched then, so that a tooltip has its text. Failing, they come with a choice.
  const prefetch = (): void => {
    if (examples) return;
    import('../document/examples').then(
      (m) => {
        if (!examples) know(m.EXAMPLES);
      },
      () => undefined,
    );
  };
  for (const type of ['pointerover', 'focusin']) offer.addEventListener(type, prefetch, { once: true, signal });
  stage.append(offer);

  const show = (doc: PathDocument): void => {
    const empty = doc.points.length === 0;
    if (offer.hidden === empty) offer.hidden = !empty;
  };
  const unsubscribe = deps.store.subscribe(show);
  show(deps.store.doc);

  return {
    useExamples: know,
    destroy() {
      listening.abort();
      unsubscribe();
      row.remove();
      offer.remove();
    },
  };
}

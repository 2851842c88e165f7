// Small builders for the panel's native, labelled controls. Each returns the row to place and the control.

let nextId = 0;
/** A document-unique id with a readable stem. */
export function uid(stem: string): string {
  nextId += 1;
  return `pl-${stem}-${nextId}`;
}

export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  className?: string,
  text?: string,
): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

/** A fieldset with a visible legend. */
export function group(legend: string, className = ''): HTMLFieldSetElement {
  const fs = el('fieldset', `pl-group ${className}`.trim());
  fs.append(el('legend', undefined, legend));
  return fs;
}

/** A hint paragraph tied to `control` by aria-describedby. */
export function hint(control: HTMLElement, text: string): HTMLParagraphElement {
  const h = el('p', 'pl-hint', text);
  h.id = uid('hint');
  const prev = control.getAttribute('aria-describedby');
  control.setAttribute('aria-describedby', prev ? `${prev} ${h.id}` : h.id);
  return h;
}

function labelFor(control: HTMLElement, text: string): HTMLLabelElement {
  const label = el('label', 'pl-label', text);
  label.htmlFor = control.id;
  return label;
}

export interface NumberControl {
  row: HTMLDivElement;
  input: HTMLInputElement;
  /** The range input mirroring it, when asked for. */
  slider?: HTMLInputElement;
}

export interface NumberOptions {
  label: string;
  min: number;
  max: number;
  step: number;
  /** Unit shown after the input, e.g. "px/s". */
  unit?: string;
  /** Adds a range input named "<label> slider" beside the number input. */
  slider?: boolean;
}

/** A labelled number input (accessible name = `label`), optionally with a mirroring range slider. */
export function numberControl(o: NumberOptions): NumberControl {
  const row = el('div', 'pl-row pl-row-number');
  const input = el('input', 'pl-number');
  input.type = 'number';
  input.id = uid('num');
  input.min = String(o.min);
  input.max = String(o.max);
  input.step = String(o.step);
  input.inputMode = Number.isInteger(o.step) && o.min >= 0 ? 'numeric' : 'decimal';
  const field = el('span', 'pl-number-wrap');
  field.append(input);
  if (o.unit) field.append(el('span', 'pl-unit', o.unit));
  row.append(labelFor(input, o.label), field);
  if (!o.slider) return { row, input };
  const slider = el('input', 'pl-slider');
  slider.type = 'range';
  slider.id = uid('range');
  slider.min = String(o.min);
  slider.max = String(o.max);
  slider.step = String(o.step);
  slider.setAttribute('aria-label', `${o.label} slider`);
  row.classList.add('has-slider');
  row.append(slider);
  return { row, input, slider };
}

export interface SelectControl<T extends string> {
  row: HTMLDivElement;
  select: HTMLSelectElement;
  /** The chosen option's value, one of the values the select was built with. */
  value(): T;
}

/** A labelled select offering `values` in their order, each shown as `labels[value]`. */
export function selectControl<T extends string>(
  label: string,
  values: readonly T[],
  labels: Readonly<Record<T, string>>,
): SelectControl<T> {
  const row = el('div', 'pl-row pl-row-select');
  const select = el('select', 'pl-select');
  select.id = uid('sel');
  for (const value of values) {
    const opt = el('option', undefined, labels[value]);
    opt.value = value;
    select.append(opt);
  }
  row.append(labelFor(select, label), select);
  // The select holds only the options built above, so its value is always one of `values`.
  return { row, select, value: () => select.value as T };
}

/** A checkbox with its label after it. */
export function checkboxControl(label: string): { row: HTMLDivElement; input: HTMLInputElement } {
  const row = el('div', 'pl-row pl-row-check');
  const input = el('input', 'pl-check');
  input.type = 'checkbox';
  input.id = uid('chk');
  row.append(input, labelFor(input, label));
  return { row, input };
}

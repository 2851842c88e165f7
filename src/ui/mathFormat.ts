// Text of the math view's numbers: decimals with the ASCII minus (parseFloat reads them back), never "-0".
import type { Continuity } from '../spline/jointContinuity';
import type { WindowPoint } from '../spline/segmentWindow';

/** `value` with `digits` decimals; a value that rounds to zero shows as zero. Non-finite: "—". */
export function fixed(value: number, digits: number): string {
  if (!Number.isFinite(value)) return '—';
  const s = value.toFixed(digits);
  return Number(s) === 0 ? (0).toFixed(digits) : s;
}

/** A matrix entry as a short decimal: at most 4 decimals, trailing zeros dropped ("0.1667", "-2.5", "1"). */
export function matrixEntry(value: number): string {
  if (!Number.isFinite(value)) return '—';
  const rounded = Number(value.toFixed(4));
  return String(rounded === 0 ? 0 : rounded);
}

/** The factor a basis matrix is usually written with: "½", "⅙", or "" for none. */
export function factorText(divisor: number): string {
  return divisor === 1 ? '' : divisor === 2 ? '½' : divisor === 6 ? '⅙' : `1/${divisor}`;
}

const SUB = ['₀', '₁', '₂', '₃', '₄', '₅', '₆', '₇', '₈', '₉'] as const;

/** A subscript number: 12 → "₁₂". */
export function subscript(n: number): string {
  return String(n).replace(/\d/g, (d) => SUB[Number(d)]!);
}

/**
 * What a window point is, for the row header of the "Control points B" table: "W₁ = P₀",
 * "W₀ phantom 2P₀ − P₁", "W₀ phantom = P₀", "W₀ anchor P₃", "W₁ handle P₄", "W₂ from the coefficients".
 * @param ends the open-end rule, which says how a phantom was made.
 */
export function windowLabel(w: WindowPoint, slot: number, ends: string): string {
  const name = `W${subscript(slot)}`;
  const p = (i: number): string => `P${subscript(i)}`;
  switch (w.role) {
    case 'point':
      return `${name} = ${p(w.index)}`;
    case 'phantom':
      return ends === 'reflect'
        ? `${name} phantom 2${p(w.index)} − ${p(w.index === 0 ? 1 : w.index - 1)}`
        : `${name} phantom = ${p(w.index)}`;
    case 'anchor':
      return `${name} anchor ${p(w.index)}`;
    case 'handle':
      return `${name} handle ${p(w.index)}`;
    case 'derived':
      return `${name} from the coefficients`;
  }
}

/** The "Joint continuity" text: the class first (C², C¹, G¹, C⁰), then what it means. */
export const CONTINUITY_TEXT: Readonly<Record<Continuity, string>> = {
  C2: 'C²: P′ and P″ agree',
  C1: 'C¹: P′ agrees, P″ jumps',
  G1: 'G¹: P′ keeps its direction, not its length',
  C0: 'C⁰: P′ turns (a kink)',
  none: 'not continuous',
};

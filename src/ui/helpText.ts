// The text of the panel's short help: what each curve kind does and what τ means, with the three.js and d3
// equivalents. Loaded when the help is first opened (see help.ts).

function p(...parts: (string | Node)[]): HTMLParagraphElement {
  const el = document.createElement('p');
  el.append(...parts);
  return el;
}

function strong(text: string): HTMLElement {
  const el = document.createElement('strong');
  el.textContent = text;
  return el;
}

function code(text: string): HTMLElement {
  const el = document.createElement('code');
  el.textContent = text;
  return el;
}

/** The help's paragraphs. */
export function helpParagraphs(): HTMLParagraphElement[] {
  return [
    p(
      strong('Cardinal'),
      ' passes through every point. Tension τ scales the tangents: τ = 0 gives straight segments that stop at ' +
        'each point, τ = 0.5 is Catmull-Rom, larger τ swings wider. Our τ is three.js ',
      code('CatmullRomCurve3'),
      '’s ',
      code('tension'),
      '; d3-shape’s ',
      code('curveCardinal.tension(t)'),
      ' is τ = (1 − t) / 2, so d3’s t = 0 is τ = 0.5.',
    ),
    p(
      strong('Blended Parabolas'),
      ' also passes through every point, blending the parabolas through each three neighbours. On evenly ' +
        'spaced knots this is exactly Catmull-Rom (Cardinal with τ = 0.5).',
    ),
    p(
      strong('B-spline (uniform cubic)'),
      ' approximates: it is pulled towards the points but does not pass through them, and it is the ' +
        'smoothest of the four (its curvature is continuous).',
    ),
    p(
      strong('Bézier'),
      ' uses every third point as an anchor the curve passes through; the two points between anchors are ' +
        'handles that set the direction and pull.',
    ),
    p(
      strong('Ends'),
      ' decide how open Cardinal, Blended Parabola and B-spline curves reach their first and last points: ' +
        'reflect a phantom point past the end, repeat the end point, or add nothing and stop one segment ' +
        'short of each end (none).',
    ),
    p(
      strong('Arc-length parameterisation'),
      ' makes the car cover equal distances in equal times; without it the car moves evenly in the spline ' +
        'parameter and speeds up on long segments.',
    ),
  ];
}

// The panel's short help: what each curve kind does and what τ means, with the three.js and d3 equivalents.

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

/** A collapsed `<details>` "About the curves". */
export function createHelp(): HTMLDetailsElement {
  const details = document.createElement('details');
  details.className = 'pl-help';
  const summary = document.createElement('summary');
  summary.textContent = 'About the curves';
  details.append(
    summary,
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
      strong('Catmull-Rom (α)'),
      ' passes through every point with knots spaced by distance to the power α, for unevenly clicked ' +
        'points: α = 0 is uniform (Cardinal τ = 0.5), α = 0.5 centripetal (no cusps or loops inside a ' +
        'segment), α = 1 chordal. d3-shape: ',
      code('curveCatmullRom.alpha(α)'),
      '; three.js: ',
      code("CatmullRomCurve3(points, closed, 'centripetal')"),
      ' or ',
      code("'chordal'"),
      '.',
    ),
    p(
      strong('Kochanek–Bartels'),
      ' (TCB) is the keyframe animator’s spline: through every point, with tension (tighter), continuity ' +
        '(corners) and bias (overshoot before or after) for the whole curve or per selected point; all 0 is ' +
        'Catmull-Rom. Neither d3-shape nor three.js has it; with T = C = B = 0 it equals d3’s ',
      code('curveCardinal.tension(0)'),
      ' and three.js’s ',
      code("CatmullRomCurve3(points, closed, 'catmullrom', 0.5)"),
      '.',
    ),
    p(
      strong('Natural cubic'),
      ' passes through every point with continuous curvature (C²), the draughtsman’s flexible spline; ' +
        'moving one point moves the whole curve a little, and open ends are straight (zero curvature), so ' +
        'Ends do not apply. d3-shape: ',
      code('curveNatural'),
      '; three.js has no equivalent.',
    ),
    p(
      strong('Ends'),
      ' decide how open Cardinal, Blended Parabola, B-spline, Catmull-Rom (α) and Kochanek–Bartels curves reach their first and last points: ' +
        'reflect a phantom point past the end, repeat the end point, or add nothing and stop one segment ' +
        'short of each end (none).',
    ),
    p(
      strong('Arc-length parameterisation'),
      ' makes the car cover equal distances in equal times; without it the car moves evenly in the spline ' +
        'parameter and speeds up on long segments.',
    ),
  );
  return details;
}
